//! The closed-form Lommel-Seeliger ellipsoid (`tumble::ls_ellipsoid`) against analytic limits,
//! an independent surface quadrature, the tessellated render, series at small phase angles and
//! central differences of its gradient.
//!
//! `I = Int mu0 mu/(mu0 + mu) dA` over the lit and visible surface; the references never use the
//! closed form's affine map or its `H(x)`.

use std::f64::consts::PI;

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;
use tumble::dynamics::{Body, Mode, SpinState};
use tumble::geometry::Geometry;
use tumble::ls_ellipsoid::{
    ls_flux, ls_integral_and_gradient, ls_integral_km2, render_ls_ellipsoid,
};
use tumble::progress::NoProgress;
use tumble::rendering::{Lightcurve, RenderError, RenderPath, Scene, render};
use tumble::scattering::ScatteringLaw;
use tumble::shapes::{Mesh, ShapeError};
use tumble::tolerances::EPS;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

fn dot(p: [f64; 3], q: [f64; 3]) -> f64 {
    p[0] * q[0] + p[1] * q[1] + p[2] * q[2]
}

fn unit(v: [f64; 3]) -> [f64; 3] {
    let n = dot(v, v).sqrt();
    v.map(|x| x / n)
}

fn cross(p: [f64; 3], q: [f64; 3]) -> [f64; 3] {
    [
        p[1] * q[2] - p[2] * q[1],
        p[2] * q[0] - p[0] * q[2],
        p[0] * q[1] - p[1] * q[0],
    ]
}

fn random_unit(rng: &mut Pcg64) -> [f64; 3] {
    let z: f64 = rng.random_range(-1.0..1.0);
    let phi: f64 = rng.random_range(0.0..2.0 * PI);
    let s = (1.0 - z * z).sqrt();
    [s * phi.cos(), s * phi.sin(), z]
}

/// A unit vector at `angle_rad` from the unit vector `e`, in a random plane through it.
fn at_angle(rng: &mut Pcg64, e: [f64; 3], angle_rad: f64) -> [f64; 3] {
    let v = unit(cross(e, random_unit(rng)));
    let (s, c) = angle_rad.sin_cos();
    unit([0, 1, 2].map(|k| c * e[k] + s * v[k]))
}

/// Semi-axes a >= b >= c with c/a >= 0.3 (the quadrature's subdivision cost grows with a/c).
fn random_shape(rng: &mut Pcg64) -> [f64; 3] {
    let a: f64 = rng.random_range(0.5..10.0);
    let b = a * rng.random_range(0.55..1.0);
    let c = (b * rng.random_range(0.55..1.0)).max(0.3 * a);
    [a, b, c]
}

/// The classical Lommel-Seeliger phase law of a sphere, normalised to 1 at zero phase
/// (derived in `tests/scattering_laws.rs`; with the module doc's `x = cos(alpha/2)`):
/// `1 - sin(alpha/2) tan(alpha/2) ln cot(alpha/4)`.
fn sphere_phase_law(alpha_rad: f64) -> f64 {
    let h = alpha_rad / 2.0;
    1.0 - h.sin() * h.tan() * (1.0 / (alpha_rad / 4.0).tan()).ln()
}

/// Gauss-Legendre nodes and weights on [-1, 1], Newton on P_n from Tricomi's guess.
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    (1..=n)
        .map(|k| {
            let mut x = (PI * (k as f64 - 0.25) / (n as f64 + 0.5)).cos();
            let mut dp = 1.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for j in 2..=n {
                    let jf = j as f64;
                    let p2 = ((2.0 * jf - 1.0) * x * p1 - (jf - 1.0) * p0) / jf;
                    p0 = p1;
                    p1 = p2;
                }
                dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                let dx = p1 / dp;
                x -= dx;
                if dx.abs() <= 1e-16 {
                    break;
                }
            }
            (x, 2.0 / ((1.0 - x * x) * dp * dp))
        })
        .collect()
}

// ---------------------------------------------------------------------------------------------
// Analytic limits and symmetries

/// Relative error of a few-operation evaluation: ~30 roundings (norms, divisions, products),
/// each at most eps/2, most partly cancelling; measured at most 2.5 eps below.
const FEW_ROUNDINGS_REL: f64 = 16.0 * EPS;

/// Zero phase: the lit, visible half of a sphere of radius R has `mu0 = mu`, the integrand is
/// `mu/2`, and `Int mu dA` is the projected disk `pi R^2`: `I = pi R^2/2`.
#[test]
fn sphere_at_zero_phase_is_half_the_disk() {
    let mut rng = Pcg64::seed_from_u64(1);
    let mut worst: f64 = 0.0;
    for radius_km in [0.37, 1.0, 2.5, 1234.5] {
        let mut dirs = vec![[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]];
        dirs.extend((0..20).map(|_| random_unit(&mut rng)));
        for e in dirs {
            let i = ls_integral_km2([radius_km; 3], e, e);
            let want = PI * radius_km * radius_km / 2.0;
            worst = worst.max(rel(i, want));
            assert!(
                rel(i, want) <= FEW_ROUNDINGS_REL,
                "R {radius_km} e {e:?}: {i} vs {want}"
            );
        }
    }
    eprintln!("sphere at zero phase: worst relative error {worst:.2e}");
}

/// The classical law is evaluated as `1 - X`, `X = sin(alpha/2) tan(alpha/2) ln cot(alpha/4)`.
/// `ln` of its argument (near 1 at large phase) has an absolute error of about eps (the relative
/// rounding of `cot`), which `sin tan` multiplies (115 at 179 deg); the other factors are good to
/// a relative eps, and the closed form's directions at `alpha`, rounded to eps, move the law by
/// at most `eps |phi'| < eps`. So the difference (in units of `pi R^2/2`) is bounded by
/// `CLASSICAL_LAW_ABS (1 + sin(alpha/2) tan(alpha/2))`; measured at most ~0.5 of it.
const CLASSICAL_LAW_ABS: f64 = 8.0 * EPS;

#[test]
fn sphere_follows_the_classical_phase_law() {
    let radius_km = 1.7;
    let disk_half = PI * radius_km * radius_km / 2.0;
    let mut worst: f64 = 0.0;
    for deg in [
        0.001, 0.1, 1.0, 5.0, 10.0, 30.0, 60.0, 90.0, 120.0, 150.0, 170.0, 175.0, 179.0,
    ] {
        let alpha = f64::to_radians(deg);
        let e = [1.0, 0.0, 0.0];
        let e0 = [alpha.cos(), alpha.sin(), 0.0];
        let got = ls_integral_km2([radius_km; 3], e0, e) / disk_half;
        let want = sphere_phase_law(alpha);
        let bound = CLASSICAL_LAW_ABS * (1.0 + (alpha / 2.0).sin() * (alpha / 2.0).tan());
        worst = worst.max((got - want).abs() / bound);
        assert!(
            (got - want).abs() <= bound,
            "alpha {deg} deg: {got} vs {want}"
        );
    }
    eprintln!("sphere phase law: worst error {worst:.2} of the bound");
}

/// Near 180 deg, relative accuracy against a reference without cancellation: with
/// `alpha = pi - beta`, `lambda = alpha/2 + t` and `B = beta/2`, the sphere's
/// `I/(pi R^2/2) = (2/pi) Int_{-B}^{B} (sin B - sin t)(sin B + sin t)/(2 sin B cos t) dt` (the
/// product form of `cos^2(alpha/2) - sin^2 t`), a smooth positive integrand on a short
/// interval: 32-point Gauss-Legendre is exact to rounding (the nearest singularity, of
/// `1/cos t`, is at `pi/2 >> B`). The directions are built from beta (`e0 = (-cos beta, sin beta,
/// 0)`), so their angle is `pi - beta` to a relative eps of beta; the closed form's error there
/// is its own rounding, ~15 operations (measured 2.6 eps).
const NEAR_OPPOSITION_REL: f64 = 16.0 * EPS;

#[test]
fn sphere_near_180_deg_keeps_relative_accuracy() {
    let gl = gauss_legendre(32);
    let mut worst: f64 = 0.0;
    for beta in [1.0, 0.3, 0.1, 1e-2, 1e-3, 1e-4, 1e-6, 1e-9] {
        let half = beta / 2.0;
        let sb = f64::sin(half);
        let integral: f64 = gl
            .iter()
            .map(|&(x, wt)| {
                let t = half * x;
                let st = t.sin();
                wt * half * (sb - st) * (sb + st) / (2.0 * sb * t.cos())
            })
            .sum();
        let want = 2.0 / PI * integral * (PI / 2.0);
        let e0 = [-beta.cos(), beta.sin(), 0.0];
        let got = ls_integral_km2([1.0; 3], e0, [1.0, 0.0, 0.0]) / (PI / 2.0);
        worst = worst.max(rel(got, want));
        assert!(
            rel(got, want) <= NEAR_OPPOSITION_REL,
            "beta {beta}: {got} vs {want}"
        );
    }
    eprintln!("sphere near 180 deg: worst relative error {worst:.2e}");
}

/// Swapping Sun and observer, and the mirror symmetries of the ellipsoid (flipping a component,
/// or all, of both vectors), leave `I` unchanged. The closed form is arranged so that these hold
/// bit for bit (commutative operations on swapped operands, exact sign flips), so the test asks
/// for equality: no tolerance is needed.
#[test]
fn symmetries_of_the_integral() {
    let mut rng = Pcg64::seed_from_u64(2);
    for _ in 0..500 {
        let axes = random_shape(&mut rng);
        let e0 = random_unit(&mut rng);
        let e = random_unit(&mut rng);
        let i = ls_integral_km2(axes, e0, e);
        assert_eq!(ls_integral_km2(axes, e, e0), i, "swap");
        for flip in 1..8usize {
            let m = |v: [f64; 3]| [0, 1, 2].map(|k| if flip >> k & 1 == 1 { -v[k] } else { v[k] });
            assert_eq!(ls_integral_km2(axes, m(e0), m(e)), i, "mirror {flip}");
        }
    }
}

/// `I` is an area: `I(lambda a) = lambda^2 I`. With lambda a power of two the scaling is exact;
/// otherwise the scaled axes round, which moves `I` by a few eps.
#[test]
fn scales_as_an_area() {
    let mut rng = Pcg64::seed_from_u64(3);
    for _ in 0..200 {
        let axes = random_shape(&mut rng);
        let e0 = random_unit(&mut rng);
        let e = random_unit(&mut rng);
        let i = ls_integral_km2(axes, e0, e);
        for lambda in [0.25, 4.0, 1.7, 13.1] {
            let scaled = ls_integral_km2(axes.map(|a| lambda * a), e0, e);
            assert!(
                rel(scaled, lambda * lambda * i) <= FEW_ROUNDINGS_REL,
                "lambda {lambda}: {scaled} vs {}",
                lambda * lambda * i
            );
        }
        // Only the directions count.
        let scaled_dirs = ls_integral_km2(axes, e0.map(|x| 3.0 * x), e.map(|x| 0.01 * x));
        assert!(rel(scaled_dirs, i) <= FEW_ROUNDINGS_REL);
    }
}

// ---------------------------------------------------------------------------------------------
// Independent surface quadrature

/// 4-point Gauss-Legendre on [-1, 1].
const GL4: [(f64, f64); 4] = [
    (-0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
    (-0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
];

/// `I` by quadrature over the ellipsoid's parametrisation
/// `r = (a sin th cos ph, b sin th sin ph, c cos th)`, with `N = r_th x r_ph =
/// (bc sin^2 th cos ph, ac sin^2 th sin ph, ab sin th cos th)` and `dA = |N| dth dph`: the
/// integrand `mu0 mu/(mu0 + mu) dA` is `(N.e0)(N.e)/(N.e0 + N.e) dth dph` where both are
/// positive. Cells of a `base x 2 base` grid get tensor 4-point Gauss-Legendre; a cell where
/// `mu0` or `mu` may change sign is split in four, down to `depth` levels. "May": the unit normal
/// turns by at most `(a_max/a_min)` times the angle on the parameter sphere, which from the cell
/// centre to its corners is at most half the cell's `dth + dph`.
fn surface_quadrature(axes: [f64; 3], e0: [f64; 3], e: [f64; 3], base: usize, depth: u32) -> f64 {
    let quad = SurfaceQuadrature {
        axes,
        e0,
        e,
        depth,
        lipschitz: axes[0].max(axes[1]).max(axes[2]) / axes[0].min(axes[1]).min(axes[2]),
    };
    let (dth, dph) = (PI / base as f64, PI / base as f64);
    let mut total = 0.0;
    for i in 0..base {
        for j in 0..2 * base {
            total += quad.cell(
                (i as f64 * dth, (i + 1) as f64 * dth),
                (j as f64 * dph, (j + 1) as f64 * dph),
                0,
            );
        }
    }
    total
}

struct SurfaceQuadrature {
    axes: [f64; 3],
    e0: [f64; 3],
    e: [f64; 3],
    depth: u32,
    lipschitz: f64,
}

impl SurfaceQuadrature {
    fn normal(&self, th: f64, ph: f64) -> [f64; 3] {
        let [a, b, c] = self.axes;
        let (st, ct) = th.sin_cos();
        let (sp, cp) = ph.sin_cos();
        [b * c * st * st * cp, a * c * st * st * sp, a * b * st * ct]
    }

    fn integrand(&self, n: [f64; 3]) -> f64 {
        let (p, q) = (dot(n, self.e0), dot(n, self.e));
        if p > 0.0 && q > 0.0 {
            p * q / (p + q)
        } else {
            0.0
        }
    }

    fn gauss(&self, th: (f64, f64), ph: (f64, f64)) -> f64 {
        let (tm, tr) = ((th.0 + th.1) / 2.0, (th.1 - th.0) / 2.0);
        let (pm, pr) = ((ph.0 + ph.1) / 2.0, (ph.1 - ph.0) / 2.0);
        let mut s = 0.0;
        for &(xt, wt) in &GL4 {
            for &(xp, wp) in &GL4 {
                s += wt * wp * self.integrand(self.normal(tm + tr * xt, pm + pr * xp));
            }
        }
        s * tr * pr
    }

    fn cell(&self, th: (f64, f64), ph: (f64, f64), level: u32) -> f64 {
        let (tm, pm) = ((th.0 + th.1) / 2.0, (ph.0 + ph.1) / 2.0);
        let n = self.normal(tm, pm);
        let len = dot(n, n).sqrt();
        let (mu0, mu) = (dot(n, self.e0) / len, dot(n, self.e) / len);
        // 5 % safety on the bound (the centre normal is itself rounded).
        let margin = 1.05 * self.lipschitz * ((th.1 - th.0) + (ph.1 - ph.0)) / 2.0;
        let settled = mu0.abs() > margin && mu.abs() > margin;
        if settled && !(mu0 > 0.0 && mu > 0.0) {
            return 0.0;
        }
        if settled || level == self.depth {
            return self.gauss(th, ph);
        }
        let mut s = 0.0;
        for t in [(th.0, tm), (tm, th.1)] {
            for p in [(ph.0, pm), (pm, ph.1)] {
                s += self.cell(t, p, level + 1);
            }
        }
        s
    }
}

/// The quadrature's error comes from the cells cut by the terminator or the limb at the finest
/// level: there the integrand is continuous with a jump in its gradient, so each such cell errs
/// by O(h^3) and there are O(1/h) of them: O(h^2) in all, h = pi/(base 2^depth). Measured
/// (base 32, depths 7 to 11, against the closed form): the difference falls by a factor 3-5 per
/// level, from <= 3.7e-9 at depth 7 to <= 1.2e-10 at depth 10 and <= 6e-12 at depth 11, and the
/// step from depth 9 to 10 is at most 1.2e-10; so at depth 10 the quadrature itself is good to
/// ~1e-10, and the tolerance is four times that measured step.
const QUADRATURE_REL: f64 = 5e-10;

#[test]
fn agrees_with_an_independent_surface_quadrature() {
    let mut rng = Pcg64::seed_from_u64(4);
    let mut worst: f64 = 0.0;
    let mut worst_step: f64 = 0.0;
    for case in 0..8 {
        let axes = random_shape(&mut rng);
        let e = random_unit(&mut rng);
        for phase_deg in [0.0, rng.random_range(0.0..150.0), 150.0] {
            let e0 = at_angle(&mut rng, e, f64::to_radians(phase_deg));
            let closed = ls_integral_km2(axes, e0, e);
            let coarse = surface_quadrature(axes, e0, e, 32, 9);
            let fine = surface_quadrature(axes, e0, e, 32, 10);
            worst = worst.max(rel(closed, fine));
            worst_step = worst_step.max(rel(coarse, fine));
            eprintln!(
                "case {case} axes {axes:.3?} phase {phase_deg:6.2} deg: closed {closed:.12e}, \
                 quadrature {fine:.12e} (rel {:.1e}; depth 9 -> 10 changes it by {:.1e})",
                rel(closed, fine),
                rel(coarse, fine)
            );
            assert!(
                rel(closed, fine) <= QUADRATURE_REL,
                "axes {axes:?} phase {phase_deg}: closed {closed} vs quadrature {fine}"
            );
        }
    }
    eprintln!(
        "quadrature: worst relative difference {worst:.2e}, worst depth step {worst_step:.2e}"
    );
}

// ---------------------------------------------------------------------------------------------
// The tessellated render

fn render_lc(
    mesh: &Mesh,
    state: &SpinState,
    geometry: &Geometry,
    w: f64,
    times: &[f64],
    path: RenderPath,
) -> Lightcurve {
    render(
        &Scene {
            mesh,
            state,
            geometry,
            law: &ScatteringLaw::LommelSeeliger { w },
        },
        times,
        path,
        &NoProgress,
    )
    .expect("render")
}

/// The paper's LAM case 1 (6 x 5 x 3 km), a fixed geometry and times spread over several
/// rotations.
fn lam_case() -> (SpinState, Geometry, Vec<f64>) {
    let body = Body::from_semi_axes_km([6.0, 5.0, 3.0]).unwrap();
    let state = SpinState::from_periods_l(&body, Mode::Lam, 0.171, 0.493).unwrap();
    let geometry = Geometry::from_angles(1.1, f64::to_radians(35.0), 0.4).unwrap();
    let times = vec![0.0, 0.037, 0.113, 0.26, 0.39, 0.58, 0.71, 0.94];
    (state, geometry, times)
}

/// Observed order of the facet render's error, from the worst relative error over the times at
/// n = 16, 32, ..., 256. The inscribed tessellation's area and the facet-midpoint sum converge at
/// second order; the facets cut by the terminator or the limb add an O(h^2) term whose
/// coefficient depends on how the curve crosses the lattice, so the order is second only on
/// average. Measured: successive orders 1.81, 2.20, 1.94, 2.01 and a least-squares slope of
/// 2.01. The fitted order must lie in the narrow band, each step's in the wide one.
const RENDER_FITTED_ORDER_BAND: (f64, f64) = (1.9, 2.1);
const RENDER_STEP_ORDER_BAND: (f64, f64) = (1.6, 2.4);

/// Richardson extrapolation `(4 F_2n - F_n)/3` from n = 128 and 256 removes the h^2 term; what is
/// left is the jitter of that term between the two resolutions plus higher orders. Measured:
/// <= 2.7e-7 relative at every time, against 1.4e-5 for the n = 256 render itself.
const RICHARDSON_REL: f64 = 1e-6;

#[test]
fn render_converges_to_the_closed_form_at_second_order() {
    let axes = [6.0, 5.0, 3.0];
    let w = 0.3;
    let (state, geometry, times) = lam_case();
    let closed = render_ls_ellipsoid(axes, w, &state, &geometry, &times).unwrap();
    let resolutions = [8usize, 16, 32, 64, 128, 256];
    let renders: Vec<Lightcurve> = resolutions
        .iter()
        .map(|&n| {
            let mesh = Mesh::ellipsoid(axes, n).unwrap();
            render_lc(&mesh, &state, &geometry, w, &times, RenderPath::Exact)
        })
        .collect();
    let worst_err = |lc: &Lightcurve| {
        lc.flux
            .iter()
            .zip(&closed.flux)
            .map(|(f, c)| rel(*f, *c))
            .fold(0.0, f64::max)
    };
    let errors: Vec<f64> = renders.iter().map(worst_err).collect();
    for (k, n) in resolutions.iter().enumerate() {
        eprintln!(
            "n = {n:4} ({:7} facets): worst relative error {:.3e}",
            8 * n * n,
            errors[k]
        );
    }
    for k in 1..resolutions.len() - 1 {
        let order = (errors[k] / errors[k + 1]).log2();
        eprintln!(
            "order {} -> {}: {order:.3}",
            resolutions[k],
            resolutions[k + 1]
        );
        assert!(
            (RENDER_STEP_ORDER_BAND.0..=RENDER_STEP_ORDER_BAND.1).contains(&order),
            "observed order {order} from n = {} to {}",
            resolutions[k],
            resolutions[k + 1]
        );
    }
    // Least-squares slope of ln(error) against ln(n) over n >= 16 (n = 8 is pre-asymptotic).
    let pts: Vec<(f64, f64)> = (1..resolutions.len())
        .map(|k| ((resolutions[k] as f64).ln(), errors[k].ln()))
        .collect();
    let m = pts.len() as f64;
    let (mx, my) = (
        pts.iter().map(|p| p.0).sum::<f64>() / m,
        pts.iter().map(|p| p.1).sum::<f64>() / m,
    );
    let slope = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum::<f64>()
        / pts.iter().map(|p| (p.0 - mx).powi(2)).sum::<f64>();
    eprintln!("fitted order {:.3}", -slope);
    assert!(
        (RENDER_FITTED_ORDER_BAND.0..=RENDER_FITTED_ORDER_BAND.1).contains(&-slope),
        "fitted order {}",
        -slope
    );
    // The facet sum is low: the inscribed polyhedron has less area than the ellipsoid.
    let (coarse, fine) = (&renders[4], &renders[5]);
    let mut worst: f64 = 0.0;
    for (k, c) in closed.flux.iter().enumerate() {
        assert!(
            fine.flux[k] < *c,
            "t {}: render above the closed form",
            times[k]
        );
        let extrapolated = (4.0 * fine.flux[k] - coarse.flux[k]) / 3.0;
        worst = worst.max(rel(extrapolated, *c));
        assert!(
            rel(extrapolated, *c) <= RICHARDSON_REL,
            "t {}: Richardson {extrapolated} vs closed {c}",
            times[k]
        );
    }
    eprintln!("Richardson (128, 256): worst relative error {worst:.2e}");
}

/// `render_ls_ellipsoid` is `render` in the limit: the same times and phase angles (bit for bit:
/// the same geometry code), fluxes within the n = 256 render's discretisation error (measured
/// 1.4e-5, so 3e-5), and magnitudes (relative to each curve's mean) within the error's variation
/// over the curve, at most 2.5 log10(e) x 3e-5 ~ 3e-5 mag (measured 1.4e-5 and 2e-6 mag).
const RENDER_256_REL: f64 = 3e-5;
const RENDER_256_MAG: f64 = 3e-5;

#[test]
fn lightcurve_mirrors_render() {
    let axes = [6.0, 5.0, 3.0];
    let w = 0.3;
    let (state, geometry, times) = lam_case();
    let closed = render_ls_ellipsoid(axes, w, &state, &geometry, &times).unwrap();
    let mesh = Mesh::ellipsoid(axes, 256).unwrap();
    for path in [RenderPath::Exact, RenderPath::Fast] {
        let facets = render_lc(&mesh, &state, &geometry, w, &times, path);
        assert_eq!(closed.time_days, facets.time_days);
        assert_eq!(closed.phase_rad, facets.phase_rad);
        let (mut worst_flux, mut worst_mag): (f64, f64) = (0.0, 0.0);
        for k in 0..times.len() {
            worst_flux = worst_flux.max(rel(facets.flux[k], closed.flux[k]));
            worst_mag = worst_mag.max((facets.mag[k] - closed.mag[k]).abs());
        }
        eprintln!(
            "{path:?} render at n = 256: flux {worst_flux:.2e} relative, mag {worst_mag:.2e}"
        );
        assert!(worst_flux <= RENDER_256_REL);
        assert!(worst_mag <= RENDER_256_MAG);
    }
    // The flux is (w/4 pi) I of the body-frame directions at each time.
    for (k, &t) in times.iter().enumerate() {
        let d = geometry.at(t).unwrap();
        let att = state.attitude(d.emission_time_days);
        let (s, o) = (
            att.inertial_to_body(d.sun),
            att.inertial_to_body(d.observer),
        );
        let f = ls_flux(axes, w, s, o);
        assert!(rel(f, closed.flux[k]) <= FEW_ROUNDINGS_REL);
        assert!(rel(f, w / (4.0 * PI) * ls_integral_km2(axes, s, o)) <= FEW_ROUNDINGS_REL);
    }
}

#[test]
fn lightcurve_errors_mirror_render() {
    let (state, geometry, times) = lam_case();
    let axes = [6.0, 5.0, 3.0];
    assert_eq!(
        render_ls_ellipsoid(axes, 0.3, &state, &geometry, &[]),
        Err(RenderError::NoTimes)
    );
    assert!(matches!(
        render_ls_ellipsoid(axes, 0.3, &state, &geometry, &[0.0, f64::NAN]),
        Err(RenderError::InvalidTime { index: 1, .. })
    ));
    assert!(matches!(
        render_ls_ellipsoid(axes, 0.0, &state, &geometry, &times),
        Err(RenderError::Scattering(_))
    ));
    assert!(matches!(
        render_ls_ellipsoid([6.0, -5.0, 3.0], 0.3, &state, &geometry, &times),
        Err(RenderError::Shape(ShapeError::InvalidSemiAxis {
            index: 1,
            ..
        }))
    ));
    // Exactly opposite Sun and observer: dark at every time, as for the facet render.
    let opposite = Geometry::fixed([0.3, 0.4, 0.5], [-0.3, -0.4, -0.5]).unwrap();
    assert_eq!(
        render_ls_ellipsoid(axes, 0.3, &state, &opposite, &times),
        Err(RenderError::NoFlux)
    );
    let mesh = Mesh::ellipsoid(axes, 16).unwrap();
    let law = ScatteringLaw::LommelSeeliger { w: 0.3 };
    let scene = Scene {
        mesh: &mesh,
        state: &state,
        geometry: &opposite,
        law: &law,
    };
    assert_eq!(
        render(&scene, &times, RenderPath::Exact, &NoProgress),
        Err(RenderError::NoFlux)
    );
}

// ---------------------------------------------------------------------------------------------
// Small phase angles

/// References at small phase: directions built on the mapped sphere at an exact angle alpha'
/// (`e' `, `e0'` unit; `e = A e'/|A e'|`, so `T = 1/|A e'|`). Then `S^2 = T0^2 + T^2 + 2 T0 T cos
/// alpha'`, `p = atan2(T0 sin alpha', T + T0 cos alpha')`, `q` likewise and
/// `I = (pi/2) abc T0 T K/S` with
/// - the spec's form `K = cos p + cos q - sin p sin q ln(cot(p/2) cot(q/2))`, which at small p, q
///   is an O(1) sum plus a small log correction (no cancellation), and
/// - its series `K = 2 - s/2 + (p^4 + q^4)/24 - pq L (1 - s/6) + pq s/12`, `s = p^2 + q^2`,
///   `L = ln(4/(pq))`, whose remainder is O(alpha'^6 ln) (6e-21 relative at 1e-3, checked with
///   mpmath at 40 digits).
///
/// Both round at a few eps, and the rounding of the constructed directions changes I by
/// O(eps alpha' ln(1/alpha')); so the closed form must match both to a few roundings.
const SMALL_PHASE_REL: f64 = 8.0 * EPS;

#[test]
fn small_phase_angles_keep_full_relative_accuracy() {
    let mut rng = Pcg64::seed_from_u64(5);
    let mut worst: f64 = 0.0;
    for _ in 0..40 {
        let axes = random_shape(&mut rng);
        let [a, b, c] = axes;
        let f = random_unit(&mut rng);
        for alpha in [1e-8, 3e-8, 1e-7, 1e-6, 1e-5, 1e-4, 3e-4, 1e-3] {
            let f0 = at_angle(&mut rng, f, alpha);
            let map = |v: [f64; 3]| {
                let m = [a * v[0], b * v[1], c * v[2]];
                let len = dot(m, m).sqrt();
                (m.map(|x| x / len), 1.0 / len)
            };
            let (e, t) = map(f);
            let (e0, t0) = map(f0);
            let (sa, ca) = alpha.sin_cos();
            let s = (t0 * t0 + t * t + 2.0 * t0 * t * ca).sqrt();
            let p = (t0 * sa).atan2(t + t0 * ca);
            let q = (t * sa).atan2(t0 + t * ca);
            let k_trig = p.cos() + q.cos()
                - p.sin() * q.sin() * ((1.0 / (p / 2.0).tan()).ln() + (1.0 / (q / 2.0).tan()).ln());
            let s2 = p * p + q * q;
            let k_series = 2.0 - s2 / 2.0 + (p.powi(4) + q.powi(4)) / 24.0
                - p * q * (4.0 / (p * q)).ln() * (1.0 - s2 / 6.0)
                + p * q * s2 / 12.0;
            let scale = PI / 2.0 * a * b * c * t0 * t / s;
            let got = ls_integral_km2(axes, e0, e);
            for (name, k) in [("trig", k_trig), ("series", k_series)] {
                worst = worst.max(rel(got, scale * k));
                assert!(
                    rel(got, scale * k) <= SMALL_PHASE_REL,
                    "alpha' {alpha:e}, {name}: {got} vs {}",
                    scale * k
                );
            }
        }
    }
    eprintln!("small phase: worst relative error {worst:.2e}");
}

/// Continuity at zero phase, through the gradient there: moving the Sun direction by `d` from
/// the observer's changes I by `grad . d` plus a remainder of the size of the second-order terms,
/// `|d|^2 (ln(1/|d|) + 1) I` up to a shape factor (here at most (a/c)^2 < 12), plus rounding.
#[test]
fn continuous_at_zero_phase() {
    let mut rng = Pcg64::seed_from_u64(6);
    for _ in 0..40 {
        let axes = random_shape(&mut rng);
        let e = random_unit(&mut rng);
        let at_zero = ls_integral_and_gradient(axes, e, e);
        assert_eq!(at_zero.integral_km2, ls_integral_km2(axes, e, e));
        for alpha in [1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8] {
            let e0 = at_angle(&mut rng, e, alpha);
            let d = [0, 1, 2].map(|k| e0[k] - e[k]);
            let i = ls_integral_km2(axes, e0, e);
            let linear = at_zero.integral_km2 + dot(at_zero.d_sun_body_km2, d);
            let bound = (12.0 * alpha * alpha * ((1.0 / alpha).ln() + 1.0) + FEW_ROUNDINGS_REL)
                * at_zero.integral_km2;
            let miss = (i - linear).abs();
            assert!(
                miss <= bound,
                "alpha {alpha:e}: {i} vs linear {linear}, bound {bound:e}"
            );
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Edge inputs

#[test]
fn no_nan_at_edge_inputs() {
    let axes_list = [
        [6.0, 5.0, 3.0],
        [2.0, 2.0, 2.0],
        [3.0, 1.0, 1.0],
        [3.0, 3.0, 1.0],
        [1.0, 1.0, 1.0 - 1e-15],
        [1e3, 1.0, 1e-3],
        [1e-3, 1e-3, 1e-3],
    ];
    let mut rng = Pcg64::seed_from_u64(7);
    let mut dirs: Vec<[f64; 3]> = Vec::new();
    for k in 0..3 {
        for s in [1.0, -1.0] {
            let mut v = [0.0; 3];
            v[k] = s;
            dirs.push(v);
        }
    }
    dirs.push(unit([1.0, 1.0, 1.0]));
    dirs.extend((0..6).map(|_| random_unit(&mut rng)));
    for axes in axes_list {
        for &e in &dirs {
            // Every pair, each direction with itself and with its exact opposite, a hair off
            // both, and unnormalised copies.
            let mut partners = dirs.clone();
            partners.push(e.map(|x| -x));
            partners.push(e.map(|x| 1e-3 * x));
            partners.push(e.map(|x| 1e3 * x));
            partners.push(at_angle(&mut rng, e, 1e-300));
            partners.push(at_angle(&mut rng, e, 1e-12));
            partners.push(at_angle(&mut rng, e, PI - 1e-12));
            partners.push(at_angle(&mut rng, e, PI - 1e-300));
            for e0 in partners {
                let i = ls_integral_km2(axes, e0, e);
                let g = ls_integral_and_gradient(axes, e0, e);
                let all = [i, g.integral_km2]
                    .into_iter()
                    .chain(g.d_semi_axes_km)
                    .chain(g.d_sun_body_km2)
                    .chain(g.d_obs_body_km2);
                for v in all {
                    assert!(v.is_finite(), "axes {axes:?} e0 {e0:?} e {e:?}: {g:?}");
                }
                assert!(i >= 0.0);
                assert_eq!(i, g.integral_km2);
                if e0 == e.map(|x| -x) {
                    assert_eq!(i, 0.0, "opposite vectors");
                }
            }
        }
    }
    // Sphere at exactly 180 deg, and flux with the albedo.
    assert_eq!(
        ls_integral_km2([1.0; 3], [0.0, 0.0, 1.0], [0.0, 0.0, -1.0]),
        0.0
    );
    assert_eq!(
        ls_flux([1.0; 3], 0.5, [1.0, 0.0, 0.0], [-1.0, 0.0, 0.0]),
        0.0
    );
}

// ---------------------------------------------------------------------------------------------
// Gradient

/// Central differences with step h: truncation `h^2 |I'''|/6`, rounding `~eps |I|/h` per ulp of
/// I's own error, balanced at `h ~ eps^(1/3) = 6e-6` (relative to the variable's scale: 1 for
/// directions, `a_i` for the semi-axes). I is good to a few ulps, so the rounding part is
/// ~1.5e-10 of `|I|/scale` (measured 1-2e-10 from 5 to 130 deg). Towards 180 deg
/// `I ~ cos^2(alpha'/2)`, each derivative gains a factor ~`1/cos(alpha'/2)` relative to I, and
/// the truncation part grows like `h^2/(6 cos^3(alpha'/2))`: ~1e-8 at 170 deg (cos = 0.087);
/// measured worst 2.0e-9 over this test's samples (3.2e-9 in a 3000-sample scan). Phase angles 5-170 deg (the third derivative is log-singular at
/// zero phase).
const FD_STEP_REL: f64 = 6e-6;
const FD_REL: f64 = 1e-8;

#[test]
fn gradient_matches_central_differences() {
    let mut rng = Pcg64::seed_from_u64(8);
    let mut worst: f64 = 0.0;
    for _ in 0..300 {
        let axes = random_shape(&mut rng);
        let e = random_unit(&mut rng);
        let phase_rad = f64::to_radians(rng.random_range(5.0..170.0));
        let e0 = at_angle(&mut rng, e, phase_rad);
        let g = ls_integral_and_gradient(axes, e0, e);
        let i = g.integral_km2;
        let mut check = |got: f64, plus: f64, minus: f64, h: f64, scale: f64, what: &str| {
            let fd = (plus - minus) / (2.0 * h);
            let err = (got - fd).abs() / (i / scale);
            worst = worst.max(err);
            assert!(
                err <= FD_REL,
                "{what}: analytic {got} vs fd {fd} (axes {axes:?})"
            );
        };
        for k in 0..3 {
            let h = FD_STEP_REL * axes[k];
            let (mut up, mut dn) = (axes, axes);
            up[k] += h;
            dn[k] -= h;
            check(
                g.d_semi_axes_km[k],
                ls_integral_km2(up, e0, e),
                ls_integral_km2(dn, e0, e),
                h,
                axes[k],
                "semi-axis",
            );
            let h = FD_STEP_REL;
            let (mut up, mut dn) = (e0, e0);
            up[k] += h;
            dn[k] -= h;
            check(
                g.d_sun_body_km2[k],
                ls_integral_km2(axes, up, e),
                ls_integral_km2(axes, dn, e),
                h,
                1.0,
                "sun",
            );
            let (mut up, mut dn) = (e, e);
            up[k] += h;
            dn[k] -= h;
            check(
                g.d_obs_body_km2[k],
                ls_integral_km2(axes, e0, up),
                ls_integral_km2(axes, e0, dn),
                h,
                1.0,
                "observer",
            );
        }
    }
    eprintln!("gradient: worst |analytic - central difference| = {worst:.2e} of I/scale");
}

/// Identities of the gradient, to a few roundings of its O(I) terms: Euler's theorem
/// `sum a_i dI/da_i = 2 I` (I is an area), tangency (`dI/de . e = 0`: only directions count),
/// `1/|v|` scaling for unnormalised vectors, and zero at exactly opposite vectors.
const GRADIENT_IDENTITY_REL: f64 = 64.0 * EPS;

#[test]
fn gradient_identities() {
    let mut rng = Pcg64::seed_from_u64(9);
    for _ in 0..300 {
        let axes = random_shape(&mut rng);
        let e = random_unit(&mut rng);
        let e0 = random_unit(&mut rng);
        let g = ls_integral_and_gradient(axes, e0, e);
        let i = g.integral_km2;
        let euler: f64 = (0..3).map(|k| axes[k] * g.d_semi_axes_km[k]).sum();
        assert!(
            (euler - 2.0 * i).abs() <= GRADIENT_IDENTITY_REL * i,
            "{euler} vs {}",
            2.0 * i
        );
        assert!(dot(g.d_sun_body_km2, e0).abs() <= GRADIENT_IDENTITY_REL * i);
        assert!(dot(g.d_obs_body_km2, e).abs() <= GRADIENT_IDENTITY_REL * i);
        let long = ls_integral_and_gradient(axes, e0.map(|x| 2.0 * x), e);
        for k in 0..3 {
            assert!(
                (2.0 * long.d_sun_body_km2[k] - g.d_sun_body_km2[k]).abs()
                    <= GRADIENT_IDENTITY_REL * i
            );
        }
        let opposite = ls_integral_and_gradient(axes, e.map(|x| -x), e);
        assert_eq!(opposite.integral_km2, 0.0);
        for v in opposite
            .d_semi_axes_km
            .into_iter()
            .chain(opposite.d_sun_body_km2)
            .chain(opposite.d_obs_body_km2)
        {
            assert_eq!(v, 0.0);
        }
    }
}

//! Disk integration of a scattering law over a sphere by Gauss-Legendre quadrature.

use std::f64::consts::{FRAC_PI_2, PI};

use super::ScatteringLaw;

/// Nodes per panel of [`disk_integrated_phase_function`]. With the kink of the Hapke law on its
/// own panel edge, 48 x 48 nodes per panel reproduce the analytic Lambert and Lommel-Seeliger
/// results to about 1e-15 and rough Hapke to better than 1e-6 (doubling changes the result by
/// less than that; see `tests/scattering_disk.rs`).
pub(crate) const DISK_NODES: usize = 48;

/// Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n from the Tricomi first guess).
pub(crate) fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(n);
    for k in 1..=n {
        let mut x = (PI * (k as f64 - 0.25) / (n as f64 + 0.5)).cos();
        let mut dp = 1.0;
        // Quadratic convergence from this guess: 100 iterations is a bound never reached.
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, x);
            for j in 2..=n {
                let jf = j as f64;
                let p2 = ((2.0 * jf - 1.0) * x * p1 - (jf - 1.0) * p0) / jf;
                p0 = p1;
                p1 = p2;
            }
            let pn = if n == 0 { 1.0 } else { p1 };
            let pnm1 = if n == 0 { 0.0 } else { p0 };
            dp = n as f64 * (x * pn - pnm1) / (x * x - 1.0);
            let dx = pn / dp;
            x -= dx;
            if dx.abs() <= 1e-16 {
                break;
            }
        }
        out.push((x, 2.0 / ((1.0 - x * x) * dp * dp)));
    }
    out
}

/// Disk-integrated phase function `p(alpha)` of a unit sphere with this law, by quadrature:
/// photometric latitude `b` and longitude `l` (from the sub-observer meridian towards the Sun),
/// `mu = cos b cos l`, `mu0 = cos b cos(alpha - l)`, lit and visible for
/// `alpha - pi/2 <= l <= pi/2`, and
///
/// `p(alpha) = Int Int r(mu0, mu) mu cos b db dl = (1/pi) Int (pi r) mu dA`,
///
/// so `p(0)` is the geometric albedo and `p(alpha)/p(0)` the usual normalised phase function.
/// The longitude range is split at `l = alpha/2` (where `i = e`, the kink of the rough Hapke law)
/// and, for small phase angles, at a distance alpha from the terminator and the limb; the
/// latitude integral uses the north-south symmetry. `alpha_rad` is taken as `|alpha_rad|`
/// clamped to `[0, pi]`.
pub fn disk_integrated_phase_function(law: &ScatteringLaw, alpha_rad: f64) -> f64 {
    disk_integrated_phase_function_with_nodes(law, alpha_rad, DISK_NODES)
}

/// [`disk_integrated_phase_function`] with `nodes` Gauss-Legendre nodes per panel and axis (for
/// convergence checks); `nodes = 0` gives 0.
pub fn disk_integrated_phase_function_with_nodes(
    law: &ScatteringLaw,
    alpha_rad: f64,
    nodes: usize,
) -> f64 {
    let phase = law.at_phase(alpha_rad);
    let alpha = phase.alpha_rad();
    let gl = gauss_legendre(nodes);
    let map = |a: f64, b: f64| -> Vec<(f64, f64)> {
        let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
        gl.iter()
            .map(|&(x, wt)| (mid + half * x, half * wt))
            .collect()
    };
    let lat = map(0.0, FRAC_PI_2);
    // Near the terminator and the limb, mu0/(mu0 + mu) turns over on a longitude scale alpha
    // (both cosines vanish together as alpha -> 0); panels of that width there resolve it.
    let (l_min, l_kink, l_max) = (alpha - FRAC_PI_2, 0.5 * alpha, FRAC_PI_2);
    let mut edges = vec![l_min];
    if alpha > 0.0 && 1.5 * alpha < FRAC_PI_2 {
        edges.extend([l_min + alpha, l_kink, l_max - alpha]);
    } else {
        edges.push(l_kink);
    }
    edges.push(l_max);
    let mut total = 0.0;
    for (l_lo, l_hi) in edges.windows(2).map(|w| (w[0], w[1])) {
        for (l, wl) in map(l_lo, l_hi) {
            let (cos_l, cos_al) = (l.cos(), (alpha - l).cos());
            let mut inner = 0.0;
            for &(b, wb) in &lat {
                let cos_b = b.cos();
                let (mu0, mu) = (cos_b * cos_al, cos_b * cos_l);
                inner += wb * phase.reflectance(mu0, mu) * mu * cos_b;
            }
            total += wl * inner;
        }
    }
    2.0 * total
}

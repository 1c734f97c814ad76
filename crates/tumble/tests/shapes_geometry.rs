//! Mass properties against analytic boxes (plain, offset and rotated), the principal frame, and
//! the convergence of the tessellated ellipsoid (area, volume, moments) with resolution.
// Component loops over 3x3 tensors read like the formulas they check.
#![allow(clippy::needless_range_loop)]

mod support;

use std::f64::consts::PI;

use tumble::dynamics::Body;
use tumble::shapes::{Mesh, ellipsoid_area_km2, ellipsoid_moments_km2, ellipsoid_volume_km3};

fn mat_vec(m: [[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|r| m[r][0] * v[0] + m[r][1] * v[1] + m[r][2] * v[2])
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn rel(x: f64, y: f64) -> f64 {
    (x - y).abs() / y.abs()
}

/// A box with the given full side lengths centred at the origin, as 12 outward triangles.
fn box_mesh(sides_km: [f64; 3]) -> Mesh {
    let h = sides_km.map(|s| s / 2.0);
    let vertices: Vec<[f64; 3]> = (0..8)
        .map(|k| [0, 1, 2].map(|d| if k >> d & 1 == 1 { h[d] } else { -h[d] }))
        .collect();
    // Vertex k has bit d set when coordinate d is +h; quads counter-clockwise seen from outside.
    let quads = [
        [0, 2, 3, 1], // z = -h
        [4, 5, 7, 6], // z = +h
        [0, 1, 5, 4], // y = -h
        [2, 6, 7, 3], // y = +h
        [0, 4, 6, 2], // x = -h
        [1, 3, 7, 5], // x = +h
    ];
    let facets = quads
        .iter()
        .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
        .collect();
    Mesh::new(vertices, facets).unwrap()
}

/// Principal moments of a box per unit mass: `I_x = (Ly^2 + Lz^2)/12`, ...
fn box_moments(sides_km: [f64; 3]) -> [f64; 3] {
    let [x, y, z] = sides_km.map(|s| s * s);
    [(y + z) / 12.0, (x + z) / 12.0, (x + y) / 12.0]
}

/// Sums of a dozen products of numbers ~10-40 km (the offset box) round at ~1e-15 relative;
/// 1e-12 leaves room for the eigensolver (its residual is ~eps |I|) and is still sharp enough to
/// catch any formula error, which would be O(1).
const BOX_TOL: f64 = 1e-12;

#[test]
fn box_volume_area_and_moments_are_analytic() {
    let sides = [6.0, 4.0, 2.0];
    let mesh = box_mesh(sides);
    assert!(rel(mesh.volume_km3(), 48.0) < BOX_TOL);
    assert!(rel(mesh.total_area_km2(), 2.0 * (24.0 + 12.0 + 8.0)) < BOX_TOL);
    let mp = mesh.mass_properties();
    let want = box_moments(sides); // x: 20/12, y: 40/12, z: 52/12: already ascending
    for d in 0..3 {
        assert!(rel(mp.principal_moments_km2[d], want[d]) < BOX_TOL);
        assert!(rel(mp.inertia_per_unit_mass_km2[d][d], want[d]) < BOX_TOL);
        assert!(mp.centre_of_mass_km[d].abs() < BOX_TOL);
    }
    assert!(mesh.is_convex());
}

#[test]
fn offset_rotated_box_recovers_rotation_and_moments() {
    let sides = [6.0, 4.0, 2.0];
    let q = {
        let q: [f64; 4] = [0.9, 0.3, -0.2, 0.25];
        let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
        q.map(|x| x / n)
    };
    let rotation = support::quat_to_matrix(q);
    let offset_km = [10.0, -20.0, 35.0];
    let moved = box_mesh(sides).transformed(rotation, offset_km);
    let mp = moved.mass_properties();
    let want = box_moments(sides);
    for d in 0..3 {
        assert!(rel(mp.principal_moments_km2[d], want[d]) < BOX_TOL);
        assert!((mp.centre_of_mass_km[d] - offset_km[d]).abs() < BOX_TOL * 40.0);
        // Principal axis d is the rotated body axis d, up to sign.
        let axis = [0, 1, 2].map(|r| mp.principal_axes[r][d]);
        let body_axis = [0, 1, 2].map(|r| rotation[r][d]);
        assert!((dot(axis, body_axis).abs() - 1.0).abs() < BOX_TOL);
    }
    let (aligned, frame) = moved.to_principal_frame();
    let r = frame.rotation;
    let det = dot(r[0], cross(r[1], r[2]));
    assert!((det - 1.0).abs() < BOX_TOL, "det {det}");
    assert_eq!(frame.moments_km2, mp.principal_moments_km2);
    // The aligned box is the original up to axis signs: every vertex at (+-3, +-2, +-1).
    for v in aligned.vertices_km() {
        for d in 0..3 {
            assert!(
                (v[d].abs() - sides[d] / 2.0).abs() < BOX_TOL * 40.0,
                "{v:?}"
            );
        }
    }
    // ... and the reported motion is the one applied.
    for (v, w) in moved.vertices_km().iter().zip(aligned.vertices_km()) {
        let d = [0, 1, 2].map(|k| v[k] - frame.centre_of_mass_km[k]);
        let mapped = mat_vec(r, d);
        assert!((0..3).all(|k| (mapped[k] - w[k]).abs() < BOX_TOL * 40.0));
    }
    // In the principal frame the inertia is diagonal and ascending.
    let ap = aligned.mass_properties();
    let i = ap.inertia_per_unit_mass_km2;
    for a in 0..3 {
        assert!(ap.centre_of_mass_km[a].abs() < BOX_TOL * 40.0);
        assert!(rel(i[a][a], want[a]) < BOX_TOL);
        for b in 0..3 {
            if a != b {
                assert!(i[a][b].abs() < BOX_TOL * want[2]);
            }
        }
    }
    assert!(aligned.volume_km3() > 0.0 && rel(aligned.volume_km3(), 48.0) < BOX_TOL);
}

#[test]
fn reflection_keeps_the_mesh_outward() {
    let mirror = [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let mesh = Mesh::ellipsoid([3.0, 2.0, 1.0], 4)
        .unwrap()
        .transformed(mirror, [0.5, 0.0, 0.0]);
    assert!(mesh.volume_km3() > 0.0);
    // Re-validation from the raw lists accepts it.
    let facets = mesh
        .facets()
        .iter()
        .map(|f| f.map(|k| k as usize))
        .collect();
    let again = Mesh::new(mesh.vertices_km().to_vec(), facets).unwrap();
    assert_eq!(again, mesh);
}

#[test]
fn non_convex_shape_is_detected() {
    // The unit cube with its (1,1,1) corner pushed in to (0.7, 0.7, 0.7): still a valid closed
    // mesh, but the dented facets tilt so that neighbouring corners lie in front of their planes.
    let mut v: Vec<[f64; 3]> = (0..8)
        .map(|k| [0, 1, 2].map(|d| if k >> d & 1 == 1 { 1.0 } else { 0.0 }))
        .collect();
    let quads = [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ];
    let facets: Vec<[usize; 3]> = quads
        .iter()
        .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
        .collect();
    let cube = Mesh::new(v.clone(), facets.clone()).unwrap();
    assert!(cube.is_convex());
    v[7] = [0.7, 0.7, 0.7];
    let dented = Mesh::new(v, facets).unwrap();
    assert!(!dented.is_convex());
    assert!(dented.volume_km3() < 1.0);
}

/// Independent exact area: `S = int_0^2pi dphi int_-1^1 du |r_u x r_phi|` over
/// `r = (a s cos phi, b s sin phi, c u)`, `s = sqrt(1-u^2)`, whose integrand
/// `sqrt(b^2c^2 s^2 cos^2 + a^2c^2 s^2 sin^2 + a^2b^2 u^2)` is smooth: trapezoid in phi
/// (periodic: exponential convergence) and composite Simpson in u (error ~ h^4 ~ 1e-14 here).
fn area_by_quadrature(semi_axes_km: [f64; 3]) -> f64 {
    let [a, b, c] = semi_axes_km;
    let (n_phi, n_u) = (256, 4000);
    let mut total = 0.0;
    for p in 0..n_phi {
        let phi = 2.0 * PI * p as f64 / n_phi as f64;
        let (sp, cp) = phi.sin_cos();
        let f = |u: f64| {
            let s2 = 1.0 - u * u;
            (b * b * c * c * s2 * cp * cp + a * a * c * c * s2 * sp * sp + a * a * b * b * u * u)
                .sqrt()
        };
        let h = 2.0 / n_u as f64;
        let mut sum = f(-1.0) + f(1.0);
        for k in 1..n_u {
            sum += f(-1.0 + k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 };
        }
        total += sum * h / 3.0;
    }
    total * 2.0 * PI / n_phi as f64
}

#[test]
fn exact_area_agrees_with_quadrature() {
    // 1e-11: Simpson's h^4 term with h = 5e-4 and derivatives ~ a^2 (< 1e-12 relative), plus
    // the elliptic integrals' few-eps error.
    for axes in [
        [6.0, 5.0, 3.0],
        [3.0, 6.0, 5.0],
        [10.0, 1.0, 0.5],
        [2.0, 2.0, 1.0],
        [4.0, 1.0, 1.0],
    ] {
        let legendre = ellipsoid_area_km2(axes).unwrap();
        let quad = area_by_quadrature(axes);
        assert!(
            rel(legendre, quad) < 1e-11,
            "{axes:?}: {legendre} vs {quad}"
        );
    }
}

/// Relative errors of the tessellated ellipsoid against the exact values, at each resolution.
struct Errors {
    area: f64,
    volume: f64,
    moments: [f64; 3],
}

fn ellipsoid_errors(axes: [f64; 3], n: usize) -> Errors {
    let mesh = Mesh::ellipsoid(axes, n).unwrap();
    let mp = mesh.mass_properties();
    let mut exact = ellipsoid_moments_km2(axes);
    exact.sort_by(f64::total_cmp);
    Errors {
        area: (mesh.total_area_km2() - ellipsoid_area_km2(axes).unwrap())
            / ellipsoid_area_km2(axes).unwrap(),
        volume: (mp.volume_km3 - ellipsoid_volume_km3(axes)) / ellipsoid_volume_km3(axes),
        moments: [0, 1, 2].map(|k| (mp.principal_moments_km2[k] - exact[k]) / exact[k]),
    }
}

#[test]
fn ellipsoid_converges_at_second_order() {
    let axes = [6.0, 5.0, 3.0];
    let resolutions = [8, 16, 32, 64];
    let errors: Vec<Errors> = resolutions
        .iter()
        .map(|&n| ellipsoid_errors(axes, n))
        .collect();
    println!("n  facets  area_rel  volume_rel  I_l_rel  I_i_rel  I_s_rel");
    for (n, e) in resolutions.iter().zip(&errors) {
        println!(
            "{n} {} {:.3e} {:.3e} {:.3e} {:.3e} {:.3e}",
            8 * n * n,
            e.area,
            e.volume,
            e.moments[0],
            e.moments[1],
            e.moments[2]
        );
    }
    for (w, e) in errors.windows(2).zip(resolutions.windows(2)) {
        let order = |x: f64, y: f64| (x / y).abs().log2();
        let orders = [
            order(w[0].area, w[1].area),
            order(w[0].volume, w[1].volume),
            order(w[0].moments[0], w[1].moments[0]),
            order(w[0].moments[1], w[1].moments[1]),
            order(w[0].moments[2], w[1].moments[2]),
        ];
        println!("order {} -> {}: {orders:.3?}", e[0], e[1]);
        // Second order: the leading error is C h^2 and the next term is O(h^4), so by n = 8 the
        // observed order is within a few percent of 2.
        for p in orders {
            assert!((p - 2.0).abs() < 0.1, "observed order {p}");
        }
    }
    for e in &errors {
        // Inscribed convex polyhedron: area and volume both from below.
        assert!(e.area < 0.0 && e.volume < 0.0);
    }
    // Absolute level at n = 64 (32768 facets), ~1.5x above the measured 2.0e-4, 3.7e-4, 2.5e-4:
    // catches a change of scheme or constant, not only of order.
    let last = &errors[3];
    assert!(last.area.abs() < 3e-4 && last.volume.abs() < 5.5e-4);
    assert!(last.moments.iter().all(|m| m.abs() < 3.7e-4));
}

#[test]
fn ellipsoid_principal_frame_feeds_the_dynamics() {
    // Axes given out of order: y is the long axis, so the principal frame turns y onto x.
    let axes = [3.0, 6.0, 5.0];
    let mesh = Mesh::ellipsoid(axes, 48).unwrap();
    let mp = mesh.mass_properties();
    // Exact mirror symmetry: the centre of mass is the origin to rounding (values ~6 km, 18432
    // facets: sums of ~1e4 terms cancel to ~1e-12 km).
    assert!(mp.centre_of_mass_km.iter().all(|x| x.abs() < 1e-12));
    let (aligned, frame) = mesh.to_principal_frame();
    let extent = |d: usize| {
        aligned
            .vertices_km()
            .iter()
            .map(|v| v[d].abs())
            .fold(0.0, f64::max)
    };
    for (d, want) in [6.0, 5.0, 3.0].into_iter().enumerate() {
        assert!((extent(d) - want).abs() < 1e-12, "axis {d}: {}", extent(d));
    }
    let from_mesh = Body::from_moments_km2(frame.moments_km2).unwrap();
    let exact = Body::from_semi_axes_km(axes).unwrap();
    for k in 0..3 {
        // Discretisation error at n = 48: 2.5e-4 (64/48)^2 = 4.4e-4 by second order.
        assert!(rel(from_mesh.moments_km2()[k], exact.moments_km2()[k]) < 7e-4);
    }
}

#[test]
fn offset_rotated_tetrahedron_is_analytic() {
    // Corner simplex (0,0,0), (a,0,0), (0,b,0), (0,0,c): centroid (a,b,c)/4 and, from
    // int x^p y^q z^r = p! q! r! V 3!/(p+q+r+3)!, central second moments
    // C_xx = 3a^2/80, C_xy = -ab/80 (likewise for the other pairs); I = tr(C) 1 - C.
    // Moved by v -> R v + t, the centre goes to R c + t and the tensor to R I R^T. Unlike a box,
    // its centre of mass is far from its bounding-box centre in every orientation, so this
    // checks the parallel-axis shift.
    let s = [3.0, 2.0, 1.5];
    let vertices = vec![
        [0.0, 0.0, 0.0],
        [s[0], 0.0, 0.0],
        [0.0, s[1], 0.0],
        [0.0, 0.0, s[2]],
    ];
    let tetra = Mesh::new(vertices, vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]).unwrap();
    let mut cov = [[0.0; 3]; 3];
    for a in 0..3 {
        for b in 0..3 {
            cov[a][b] = if a == b { 3.0 } else { -1.0 } * s[a] * s[b] / 80.0;
        }
    }
    let trace = cov[0][0] + cov[1][1] + cov[2][2];
    let inertia =
        [0, 1, 2].map(|a| [0, 1, 2].map(|b| if a == b { trace } else { 0.0 } - cov[a][b]));

    let rotation = support::quat_to_matrix({
        let q: [f64; 4] = [0.2, -0.7, 0.4, 0.5];
        let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
        q.map(|x| x / n)
    });
    let offset_km = [100.0, -60.0, 80.0];
    let moved = tetra.transformed(rotation, offset_km).mass_properties();
    // Coordinates ~100 km holding a ~1 km body: each product loses ~1e-14 relative to the
    // offset, i.e. ~1e-12 of the moments; 1e-10 leaves room and still catches any O(1) slip.
    let tol = 1e-10;
    assert!(rel(moved.volume_km3, s[0] * s[1] * s[2] / 6.0) < tol);
    let c = mat_vec(rotation, s.map(|x| x / 4.0));
    for d in 0..3 {
        assert!((moved.centre_of_mass_km[d] - (c[d] + offset_km[d])).abs() < tol * 100.0);
    }
    let scale = trace;
    for a in 0..3 {
        for b in 0..3 {
            let mut want = 0.0;
            for p in 0..3 {
                for q in 0..3 {
                    want += rotation[a][p] * inertia[p][q] * rotation[b][q];
                }
            }
            let got = moved.inertia_per_unit_mass_km2[a][b];
            assert!(
                (got - want).abs() < tol * scale,
                "I[{a}][{b}] {got} vs {want}"
            );
        }
    }
}

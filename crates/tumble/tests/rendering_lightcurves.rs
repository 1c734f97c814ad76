//! Rendering against analytic results, symmetries, and the fast path against the exact one.

use std::f64::consts::PI;

use tumble::dynamics::{Body, Mode, SpinState};
use tumble::geometry::Geometry;
use tumble::progress::NoProgress;
use tumble::rendering::{Lightcurve, RenderPath, Scene, TABULATED_REL_TOL, even_times, render};
use tumble::scattering::{HapkeParams, ScatteringLaw};
use tumble::shapes::Mesh;

fn lc(
    mesh: &Mesh,
    state: &SpinState,
    geometry: &Geometry,
    law: &ScatteringLaw,
    times: &[f64],
    path: RenderPath,
) -> Lightcurve {
    render(
        &Scene {
            mesh,
            state,
            geometry,
            law,
        },
        times,
        path,
        &NoProgress,
    )
    .expect("render")
}

/// Principal-axis rotation about the short axis (SAM, x = 0) of an ellipsoid.
fn pa_rotator(body: &Body) -> SpinState {
    let [_, _, i_s] = body.moments_km2();
    SpinState::from_m2e(body, i_s, 1000.0).unwrap()
}

/// Rotation period of a principal-axis rotator about the short axis, 2 pi I_s / M (at x = 0 this is
/// P_phi_L; P_phi_S is not the rotation period there, since theta_S = 0 and phi_S, psi_S share the
/// rotation).
fn rotation_period(state: &SpinState) -> f64 {
    2.0 * PI * state.body().moments_km2()[2] / state.momentum_km2_per_day()
}

fn amplitude(mag: &[f64]) -> f64 {
    let (lo, hi) = mag
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &m| {
            (a.min(m), b.max(m))
        });
    hi - lo
}

/// A Lambert sphere's disk-integrated phase function is `(sin a + (pi - a) cos a)/pi` (normalised
/// to 1 at zero phase). The tessellation's error falls with resolution; at the resolution used
/// here the measured error is below the tolerance, which is set from the convergence study in
/// the shapes tests (area error ~ 1/resolution^2).
#[test]
fn lambert_sphere_phase_function() {
    let sphere = Mesh::ellipsoid([1.0, 1.0, 1.0], 64).unwrap();
    // Any rotation state: a sphere looks the same in every attitude; use a PA rotator of a
    // slightly triaxial body for the dynamics only.
    let body = Body::from_semi_axes_km([1.2, 1.1, 1.0]).unwrap();
    let state = pa_rotator(&body);
    let law = ScatteringLaw::Lambert { albedo: 0.5 };
    let flux_at = |alpha: f64| {
        let g = Geometry::from_angles(1.0, alpha, 0.3).unwrap();
        lc(&sphere, &state, &g, &law, &[0.0, 0.37], RenderPath::Exact).flux
    };
    let f0 = flux_at(0.0);
    // At zero phase the flux is (A/pi) sum A mu^2 = (A/pi) (2 pi R^2/3): p(0) = 2A/3 of pi R^2.
    let exact0 = 0.5 / PI * 2.0 * PI / 3.0;
    assert!(
        (f0[0] - exact0).abs() / exact0 < 2e-3,
        "{} vs {exact0}",
        f0[0]
    );
    for alpha_deg in [10.0f64, 30.0, 60.0, 90.0, 120.0, 150.0] {
        let a = alpha_deg.to_radians();
        let f = flux_at(a);
        let expected = (a.sin() + (PI - a) * a.cos()) / PI;
        let got = f[0] / f0[0];
        assert!(
            (got - expected).abs() < 3e-3,
            "alpha {alpha_deg}: {got} vs {expected}"
        );
        // Rotation does not change a sphere's brightness.
        assert!((f[0] - f[1]).abs() < 1e-3 * f[0]);
    }
}

/// Lommel-Seeliger at zero phase: r = w/(8 pi) for every lit facet, so the flux is proportional to
/// the projected area; an ellipsoid spinning about c seen equator-on has projected area
/// pi c sqrt(a^2 sin^2 + b^2 cos^2), amplitude 2.5 log10(a/b) exactly. The tessellated body's
/// projected area converges with resolution; the tolerance is the measured convergence at 64.
#[test]
fn lommel_seeliger_ellipsoid_amplitude() {
    let axes = [6.0, 4.0, 3.0];
    let mesh = Mesh::ellipsoid(axes, 64).unwrap();
    let body = Body::from_semi_axes_km(axes).unwrap();
    let state = pa_rotator(&body);
    let p_rot = rotation_period(&state);
    let g = Geometry::fixed([1.0, 0.0, 0.0], [1.0, 0.0, 0.0]).unwrap();
    let law = ScatteringLaw::LommelSeeliger { w: 0.3 };
    let times = even_times(0.0, p_rot, p_rot / 720.0);
    let out = lc(&mesh, &state, &g, &law, &times, RenderPath::Exact);
    let expected = 2.5 * (6.0f64 / 4.0).log10();
    assert!(
        (amplitude(&out.mag) - expected).abs() < 2e-3,
        "{} vs {expected}",
        amplitude(&out.mag)
    );
}

/// A principal-axis rotator's lightcurve has half its rotation period (the ellipsoid is symmetric
/// under a half turn about its spin axis), for every law and geometry.
#[test]
fn pa_rotator_half_period() {
    let axes = [5.0, 3.0, 2.0];
    let mesh = Mesh::ellipsoid(axes, 24).unwrap();
    let body = Body::from_semi_axes_km(axes).unwrap();
    let state = pa_rotator(&body);
    let p_rot = rotation_period(&state);
    let g = Geometry::from_angles(1.1, 0.35, 0.7).unwrap();
    for law in [
        ScatteringLaw::Lambert { albedo: 1.0 },
        ScatteringLaw::Hapke(HapkeParams::c_type()),
    ] {
        let times = even_times(0.0, 2.0 * p_rot, p_rot / 50.0);
        let shifted: Vec<f64> = times.iter().map(|t| t + 0.5 * p_rot).collect();
        let a = lc(&mesh, &state, &g, &law, &times, RenderPath::Exact);
        let b = lc(&mesh, &state, &g, &law, &shifted, RenderPath::Exact);
        for (fa, fb) in a.flux.iter().zip(&b.flux) {
            // The tessellation is symmetric under the half turn up to rounding of its vertices.
            assert!((fa - fb).abs() < 1e-10 * fa, "{fa} vs {fb}");
        }
        // and not with a quarter period (it is a real lightcurve with an amplitude)
        assert!(amplitude(&a.mag) > 0.1);
    }
}

/// An ellipsoid's lightcurve is unchanged by its symmetries: the mesh turned by pi about any
/// principal axis renders the same lightcurve of an NPA state.
#[test]
fn ellipsoid_symmetries() {
    let axes = [6.0, 5.0, 3.0];
    let mesh = Mesh::ellipsoid(axes, 24).unwrap();
    let body = Body::from_semi_axes_km(axes).unwrap();
    let state = SpinState::from_periods_l(&body, Mode::Lam, 0.171, 0.493).unwrap();
    let g = Geometry::from_angles(1.2, 0.035, 0.4).unwrap();
    let law = ScatteringLaw::Hapke(HapkeParams::c_type());
    let times = even_times(0.0, 2.0, 0.01);
    let base = lc(&mesh, &state, &g, &law, &times, RenderPath::Exact);
    let half_turns = [
        [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]],
        [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]],
        [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]],
    ];
    for r in half_turns {
        let turned = mesh.transformed(r, [0.0; 3]);
        let out = lc(&turned, &state, &g, &law, &times, RenderPath::Exact);
        for (a, b) in base.flux.iter().zip(&out.flux) {
            assert!((a - b).abs() < 1e-9 * a, "{a} vs {b}");
        }
    }
}

/// The same state and geometry from the ellipsoid and from its OBJ export agree.
#[test]
fn ellipsoid_and_obj_export_agree() {
    let axes = [6.0, 3.5, 3.0];
    let mesh = Mesh::ellipsoid(axes, 20).unwrap();
    let reread = Mesh::from_obj(&mesh.to_obj()).unwrap();
    let (aligned, frame) = reread.to_principal_frame();
    let body = Body::from_semi_axes_km(axes).unwrap();
    // The tessellated body's own moments are close to the analytic ones.
    let analytic = body.moments_km2();
    for (tess, exact) in frame.moments_km2.iter().zip(&analytic) {
        assert!((tess - exact).abs() / exact < 0.02);
    }
    let state = SpinState::from_periods_l(&body, Mode::Sam, 0.171, 0.613).unwrap();
    let g = Geometry::from_angles(0.7, 0.035, 1.0).unwrap();
    let law = ScatteringLaw::Lambert { albedo: 1.0 };
    let times = even_times(0.0, 1.0, 0.005);
    let a = lc(&mesh, &state, &g, &law, &times, RenderPath::Exact);
    let b = lc(&aligned, &state, &g, &law, &times, RenderPath::Exact);
    // The principal frame of a symmetric tessellation is the input frame up to axis signs,
    // which the ellipsoid's symmetry makes irrelevant; rounding of the OBJ text (full precision)
    // and of the eigen-decomposition leaves ~1e-12.
    for (fa, fb) in a.mag.iter().zip(&b.mag) {
        assert!((fa - fb).abs() < 1e-8, "{fa} vs {fb}");
    }
}

/// The fast path against the exact path: Lambert and Lommel-Seeliger differ by rounding and
/// summation order only (a few eps times sqrt(facets), relative); Hapke at a fixed phase angle is
/// tabulated, within TABULATED_REL_TOL.
#[test]
fn fast_path_matches_exact() {
    let axes = [6.0, 5.0, 3.0];
    let mesh = Mesh::ellipsoid(axes, 40).unwrap();
    let body = Body::from_semi_axes_km(axes).unwrap();
    let state = SpinState::from_periods_l(&body, Mode::Lam, 0.171, 0.493).unwrap();
    let g = Geometry::from_angles(1.3, 0.6, 2.0).unwrap();
    let times = even_times(0.0, 3.0, 0.003);
    let tol = 64.0 * f64::EPSILON * (mesh.len() as f64).sqrt();
    for law in [
        ScatteringLaw::Lambert { albedo: 0.2 },
        ScatteringLaw::LommelSeeliger { w: 0.1 },
        ScatteringLaw::Hapke(HapkeParams::c_type()),
    ] {
        let exact = lc(&mesh, &state, &g, &law, &times, RenderPath::Exact);
        let fast = lc(&mesh, &state, &g, &law, &times, RenderPath::Fast);
        let tol = if matches!(law, ScatteringLaw::Hapke(_)) {
            TABULATED_REL_TOL
        } else {
            tol
        };
        let worst = exact
            .flux
            .iter()
            .zip(&fast.flux)
            .map(|(e, f)| (e - f).abs() / e)
            .fold(0.0, f64::max);
        eprintln!("{law:?}: fast vs exact, max relative flux difference {worst:e}");
        assert!(worst <= tol, "{law:?}: {worst:e} > {tol:e}");
        // Deterministic: the fast path gives the same bits twice (parallel over times only).
        let again = lc(&mesh, &state, &g, &law, &times, RenderPath::Fast);
        assert_eq!(fast.flux, again.flux);
    }
}

/// The tabulated Hapke path over phase angles and presets (both modes).
#[test]
fn tabulated_hapke_accuracy() {
    let axes = [6.0, 3.5, 3.0];
    let mesh = Mesh::ellipsoid(axes, 24).unwrap();
    let body = Body::from_semi_axes_km(axes).unwrap();
    let times = even_times(0.0, 1.0, 0.01);
    let mut worst = 0.0f64;
    for (mode, p_phi, p_psi) in [(Mode::Lam, 0.317, 0.377), (Mode::Sam, 0.171, 0.613)] {
        let state = SpinState::from_periods_l(&body, mode, p_phi, p_psi).unwrap();
        for phase_deg in [0.0f64, 0.55, 1.0, 2.0, 10.0, 35.0, 80.0] {
            let g = Geometry::from_angles(1.1, phase_deg.to_radians(), 0.8).unwrap();
            for hp in [HapkeParams::c_type(), HapkeParams::s_type()] {
                let law = ScatteringLaw::Hapke(hp);
                let exact = lc(&mesh, &state, &g, &law, &times, RenderPath::Exact);
                let fast = lc(&mesh, &state, &g, &law, &times, RenderPath::Fast);
                let w = exact
                    .flux
                    .iter()
                    .zip(&fast.flux)
                    .map(|(e, f)| (e - f).abs() / e)
                    .fold(0.0, f64::max);
                eprintln!(
                    "{mode} phase {phase_deg} deg w = {}: max relative flux error {w:e}",
                    law_w(&law)
                );
                worst = worst.max(w);
            }
        }
    }
    eprintln!("tabulated Hapke: max relative flux error {worst:e}");
    assert!(worst <= TABULATED_REL_TOL, "{worst:e}");
}

fn law_w(law: &ScatteringLaw) -> f64 {
    match law {
        ScatteringLaw::Hapke(h) => h.w,
        _ => f64::NAN,
    }
}

#[test]
fn bad_times_are_errors() {
    let mesh = Mesh::ellipsoid([2.0, 1.5, 1.0], 8).unwrap();
    let body = Body::from_semi_axes_km([2.0, 1.5, 1.0]).unwrap();
    let state = pa_rotator(&body);
    let g = Geometry::from_angles(1.0, 0.1, 0.0).unwrap();
    let law = ScatteringLaw::Lambert { albedo: 1.0 };
    let scene = Scene {
        mesh: &mesh,
        state: &state,
        geometry: &g,
        law: &law,
    };
    assert!(render(&scene, &[], RenderPath::Fast, &NoProgress).is_err());
    // Near 180 deg phase a coarse body is dark at some or all times: an error, never inf magnitudes.
    let back = Geometry::from_angles(1.0, 179.5f64.to_radians(), 0.0).unwrap();
    let coarse = Mesh::ellipsoid([2.0, 1.5, 1.0], 1).unwrap();
    let dark = Scene {
        mesh: &coarse,
        state: &state,
        geometry: &back,
        law: &law,
    };
    let times = even_times(0.0, 1.0, 0.01);
    match render(&dark, &times, RenderPath::Exact, &NoProgress) {
        Err(
            tumble::rendering::RenderError::DarkTimes { .. }
            | tumble::rendering::RenderError::NoFlux,
        ) => {}
        Ok(lc) => assert!(lc.mag.iter().all(|m| m.is_finite())),
        Err(e) => panic!("unexpected {e}"),
    }
    assert!(render(&scene, &[0.0, f64::NAN], RenderPath::Fast, &NoProgress).is_err());
}

//! The Fourier content on the (phi, psi) torus against the time domain: the lines, summed at
//! arbitrary times, reproduce the rendered lightcurve; the ellipsoid's selection rule emerges; the
//! cached sampler gives the same coefficients.

use std::f64::consts::TAU;

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64Mcg;
use tumble::content::{ContentOptions, TorusSampler, torus_content};
use tumble::dynamics::{Body, Mode, SpinState};
use tumble::geometry::Geometry;
use tumble::ls_ellipsoid::{ls_integral_km2, render_ls_ellipsoid};

const SEMI_AXES_KM: [f64; 3] = [6.0, 5.0, 3.0];

fn states() -> Vec<(&'static str, SpinState)> {
    let body = Body::from_semi_axes_km(SEMI_AXES_KM).unwrap();
    vec![
        (
            "LAM",
            SpinState::from_periods_l(&body, Mode::Lam, 0.171, 0.493).unwrap(),
        ),
        (
            "SAM",
            SpinState::from_periods_l(&body, Mode::Sam, 0.3, 1.9).unwrap(),
        ),
    ]
}

fn geometry() -> ([f64; 3], [f64; 3], Geometry) {
    let g = Geometry::from_angles(55f64.to_radians(), 25f64.to_radians(), 1.1).unwrap();
    let Geometry::Fixed { observer, sun } = g.clone() else {
        unreachable!()
    };
    (observer, sun, g)
}

/// Lines down to 1e-10 of the strongest and a converged grid (1e-9): the closed-form
/// Lommel-Seeliger flux is analytic in the attitude, so the omitted lines and the aliasing add up
/// to a few 1e-9 mag. The line sum must match the rendered magnitudes (relative to the torus mean
/// flux) to `LINE_SUM_TOL_MAG` at arbitrary times over 40 psi periods: the time domain knows
/// nothing of the torus, so a wrong factorisation `R = Rz(2 pi f t) Q(t)`, a sign of a phase or a
/// mislabelled line would show at the level of the lines themselves (0.01-0.3 mag).
const LINE_SUM_TOL_MAG: f64 = 1e-7;

#[test]
fn line_sum_reproduces_the_rendered_lightcurve() {
    let (observer, sun, geom) = geometry();
    let opts = ContentOptions {
        rel_tol: 1e-9,
        min_rel_amplitude: 1e-10,
        max_samples: 4096,
        ..ContentOptions::default()
    };
    let mut rng = Pcg64Mcg::seed_from_u64(11);
    for (name, state) in states() {
        let flux = |s: [f64; 3], o: [f64; 3]| ls_integral_km2(SEMI_AXES_KM, s, o);
        let c = torus_content(&state, observer, sun, &flux, &opts).unwrap();
        let p_psi = state.periods().psi_days;
        let times: Vec<f64> = (0..300)
            .map(|_| rng.random::<f64>() * 40.0 * p_psi)
            .collect();
        // ls_flux = (w/4 pi) I: the torus used I, so compare fluxes in the same units.
        let w = 0.5;
        let lc = render_ls_ellipsoid(SEMI_AXES_KM, w, &state, &geom, &times).unwrap();
        let k = w / (4.0 * std::f64::consts::PI);
        let mut worst = 0.0f64;
        for (i, &t) in times.iter().enumerate() {
            let reference = -2.5 * (lc.flux[i] / (k * c.mean_flux)).log10();
            let lines: f64 = c
                .lines
                .iter()
                .map(|l| l.amplitude_mag * (TAU * l.freq_cpd * t + l.phase_rad).cos())
                .sum();
            let sum = c.mean_mag + lines;
            worst = worst.max((sum - reference).abs());
        }
        eprintln!(
            "{name}: {} lines on {:?}, edge {:.1e}, worst |sum - render| = {worst:.2e} mag",
            c.lines.len(),
            c.grid,
            c.edge_rel
        );
        assert!(worst < LINE_SUM_TOL_MAG, "{name}: {worst}");
        // The frequencies are the combinations they claim.
        for l in &c.lines {
            let f = l.n_l as f64 * c.f_phi_l_cpd + l.m_l as f64 * c.f_psi_cpd;
            assert!((f - l.freq_cpd).abs() <= 1e-12 * f.abs().max(1.0));
        }
    }
}

/// A triaxial ellipsoid shows only even `m_L` in LAM and even `n_L + m_L` in SAM (the proof in
/// `signatures`); the torus must put no power elsewhere beyond rounding of the FFT (~1e-15 of the
/// strongest line; the test allows 1e-12).
#[test]
fn selection_rule_emerges_on_the_torus() {
    let (observer, sun, _) = geometry();
    let opts = ContentOptions {
        min_rel_amplitude: 1e-14,
        ..ContentOptions::default()
    };
    for (name, state) in states() {
        let flux = |s: [f64; 3], o: [f64; 3]| ls_integral_km2(SEMI_AXES_KM, s, o);
        let c = torus_content(&state, observer, sun, &flux, &opts).unwrap();
        let top = c.lines[0].amplitude_mag;
        let forbidden = c
            .lines
            .iter()
            .filter(|l| tumble::signatures::ellipsoid_forbids(state.mode(), l.n_l, l.m_l))
            .map(|l| l.amplitude_mag)
            .fold(0.0, f64::max);
        eprintln!("{name}: strongest {top:.4} mag, largest forbidden {forbidden:.2e}");
        assert!(forbidden < 1e-12 * top, "{name}: {forbidden}");
        assert!(c.lines.len() > 10, "{name}: a rich spectrum");
    }
}

/// The cached sampler and `torus_content` compute the same FFT on the same grid.
#[test]
fn sampler_matches_torus_content() {
    let (observer, sun, _) = geometry();
    let opts = ContentOptions {
        n_phi: 16,
        n_psi: 64,
        max_samples: 64,
        rel_tol: 0.5,
        min_rel_amplitude: 1e-12,
    };
    for (_, state) in states() {
        let flux = |s: [f64; 3], o: [f64; 3]| ls_integral_km2(SEMI_AXES_KM, s, o);
        let c = torus_content(&state, observer, sun, &flux, &opts).unwrap();
        let sampler = TorusSampler::new(&state, 16, 64).unwrap();
        let coef = sampler
            .coefficients(observer, sun, |s, o| ls_integral_km2(SEMI_AXES_KM, s, o))
            .unwrap();
        for l in c
            .lines
            .iter()
            .filter(|l| l.n_l.abs() < 4 && l.m_l.abs() < 16)
        {
            let z = 2.0 * sampler.coef(&coef, l.n_l, l.m_l);
            assert!((z.norm() - l.amplitude_mag).abs() < 1e-12, "{l:?} {z}");
            let dphi = (z.arg() - l.phase_rad + std::f64::consts::PI).rem_euclid(TAU)
                - std::f64::consts::PI;
            assert!(dphi.abs() < 1e-9 || l.amplitude_mag < 1e-9, "{l:?} {z}");
        }
    }
}

#[test]
fn bad_options_are_typed_errors() {
    let (observer, sun, _) = geometry();
    let (_, state) = states().remove(0);
    let flux = |s: [f64; 3], o: [f64; 3]| ls_integral_km2(SEMI_AXES_KM, s, o);
    let bad = ContentOptions {
        n_phi: 12,
        ..ContentOptions::default()
    };
    assert!(torus_content(&state, observer, sun, &flux, &bad).is_err());
    let dark = |_: [f64; 3], _: [f64; 3]| 0.0;
    assert!(torus_content(&state, observer, sun, &dark, &ContentOptions::default()).is_err());
    assert!(TorusSampler::new(&state, 6, 64).is_err());
}

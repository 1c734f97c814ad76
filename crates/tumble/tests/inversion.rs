//! The physical-model inversion (`tumble::inversion`): its forward model against the tessellated
//! render, a local fit that returns to the truth from noiseless data, the mirror pole, the
//! global search from the blind analysis on a simulated campaign, and bad input.

use tumble::analysis::{AnalysisOptions, analyze};
use tumble::dynamics::Mode;
use tumble::fitting::FitData;
use tumble::inversion::{
    InversionData, InversionError, InversionOptions, ModelParams, RotationModel, Seed,
    equivalent_poles, invert, model_mag, pole_angles_deg, pole_separation_deg, seeds_from_report,
};
use tumble::progress::NoProgress;
use tumble::rendering::{RenderPath, Scene, render};
use tumble::scattering::ScatteringLaw;
use tumble::shapes::Mesh;

fn truth_lam() -> ModelParams {
    ModelParams {
        model: RotationModel::Tumbler(Mode::Lam),
        p_phi_l_days: 0.31,
        p_psi_days: 0.47,
        b_over_a: 0.72,
        c_over_a: 0.48,
        phi0_rad: 1.1,
        t0_days: 0.13,
        aspect_deg: 63.0,
        phase_deg: 22.0,
        sun_position_angle_deg: 140.0,
    }
}

/// Nightly windows of `hours` hours on `nights` nights, `cadence_min` apart.
fn nightly(nights: usize, every_days: f64, hours: f64, cadence_min: f64) -> (Vec<f64>, Vec<usize>) {
    let mut t = Vec::new();
    let mut g = Vec::new();
    for n in 0..nights {
        let t0 = n as f64 * every_days;
        let k = (hours * 60.0 / cadence_min) as usize;
        for i in 0..k {
            t.push(t0 + i as f64 * cadence_min / 1440.0);
            g.push(n);
        }
    }
    (t, g)
}

/// The facet render of the same ellipsoid (an independent route to the brightness: a sum over
/// facets, not the closed form), magnitudes relative to their mean.
fn facet_mag(p: &ModelParams, t: &[f64], resolution: usize) -> Vec<f64> {
    let mesh = Mesh::ellipsoid([1.0, p.b_over_a, p.c_over_a], resolution).unwrap();
    let state = p.state().unwrap();
    let geometry = p.geometry().unwrap();
    let law = ScatteringLaw::LommelSeeliger { w: 1.0 };
    let scene = Scene {
        mesh: &mesh,
        state: &state,
        geometry: &geometry,
        law: &law,
    };
    let shifted: Vec<f64> = t.iter().map(|t| t + p.t0_days).collect();
    render(&scene, &shifted, RenderPath::Exact, &NoProgress)
        .unwrap()
        .mag
}

fn centred(v: &[f64]) -> Vec<f64> {
    let m = v.iter().sum::<f64>() / v.len() as f64;
    v.iter().map(|x| x - m).collect()
}

/// The closed-form model against the facet render at resolution n: the render's relative flux
/// error is ~0.9/n^2 (`tests/ls_ellipsoid.rs`), 1.0857 mag per unit relative flux, and the mean
/// is removed from both, so they agree to `2 * 1.0857 * 0.9 / n^2` at most (plus a margin of 2
/// for the error's variation with the geometry).
#[test]
fn model_matches_the_facet_render_to_its_convergence_order() {
    let p = truth_lam();
    let (t, _) = nightly(3, 1.0, 6.0, 20.0);
    let closed = centred(&model_mag(&p, &t).unwrap());
    for n in [24usize, 48] {
        let facet = centred(&facet_mag(&p, &t, n));
        let worst = closed
            .iter()
            .zip(&facet)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        let tol = 2.0 * 2.0 * 1.0857 * 0.9 / (n * n) as f64;
        eprintln!("n = {n}: worst {worst:.2e} mag, tolerance {tol:.2e}");
        assert!(worst <= tol, "n = {n}: {worst} > {tol}");
    }
    // A principal-axis rotator too.
    let pa = ModelParams {
        model: RotationModel::PrincipalAxis,
        p_psi_days: f64::NAN,
        ..p
    };
    let closed = centred(&model_mag(&pa, &t).unwrap());
    let facet = centred(&facet_mag(&pa, &t, 48));
    let worst = closed
        .iter()
        .zip(&facet)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(worst <= 2.0 * 2.0 * 1.0857 * 0.9 / (48.0 * 48.0), "{worst}");
}

fn data_from(p: &ModelParams, t: &[f64], g: &[usize], relative: bool, sigma: f64) -> FitData {
    let m = model_mag(p, t).unwrap();
    let n_blocks = g.iter().max().unwrap() + 1;
    // Block zero points of relative photometry (known pattern, not random).
    let mag: Vec<f64> = m
        .iter()
        .zip(g)
        .map(|(m, &b)| {
            m + if relative {
                0.3 * (b as f64).sin()
            } else {
                0.0
            }
        })
        .collect();
    let err = vec![sigma; t.len()];
    FitData::new(t, &mag, Some(&err))
        .unwrap()
        .with_groups(g, &vec![relative; n_blocks])
        .unwrap()
}

/// Noiseless data, relative photometry: from a start 1% off in the periods and some way off in
/// the shape and angles, the search's local fits return to the truth (chi^2 at rounding level,
/// periods to 1e-7 relative: the finite-difference Jacobian limits the last digits, not the
/// model).
#[test]
fn local_fit_returns_to_the_truth_on_noiseless_data() {
    let p = truth_lam();
    let (t, g) = nightly(5, 1.0, 6.0, 10.0);
    let fd = data_from(&p, &t, &g, true, 0.01);
    let data = InversionData::from_fit_data(&fd).unwrap();
    // The inversion's times run from the data's reference time.
    let p = ModelParams {
        t0_days: p.t0_days + fd.t_ref_days(),
        ..p
    };
    assert!(data.chi2(&p) < 1e-16, "the truth fits: {}", data.chi2(&p));
    let seed = Seed {
        model: p.model,
        p_phi_l_days: p.p_phi_l_days * 1.0005,
        p_psi_days: p.p_psi_days * 0.9995,
        b_over_a: 0.65,
        c_over_a: 0.45,
        aspect_deg: 55.0,
        sun_position_angle_deg: 150.0,
    };
    let opts = InversionOptions {
        phase_deg: Some(p.phase_deg),
        phase_grid: 8,
        random_starts: 8,
        ..InversionOptions::default()
    };
    let inv = invert(&data, &[seed], &opts, &NoProgress).unwrap();
    let best = &inv.solutions[0];
    eprintln!("{best:?}");
    assert!(best.chi2 < 1e-6, "chi2 {}", best.chi2);
    let rel = |a: f64, b: f64| (a / b - 1.0).abs();
    assert!(rel(best.params.p_phi_l_days, p.p_phi_l_days) < 1e-7);
    assert!(rel(best.params.p_psi_days, p.p_psi_days) < 1e-7);
    assert!((best.params.b_over_a - p.b_over_a).abs() < 1e-5);
    assert!((best.params.c_over_a - p.c_over_a).abs() < 1e-5);
    let (d, m) = pole_separation_deg(&best.params, &p).unwrap();
    assert!(m < 1e-3, "pole {d} / nearest equivalent {m}");
}

/// The mirror image of a motion in the scattering plane, and the pole turned about the bisector
/// of the phase angle (observer and Sun exchanged), make the same lightcurve for a fixed geometry
/// (`inversion::equivalent_poles`): fits started at each equivalent pole reach chi^2 ~ 0 there.
#[test]
fn the_equivalent_poles_fit_as_well() {
    let p = truth_lam();
    let (t, g) = nightly(4, 1.0, 6.0, 10.0);
    let data = InversionData::from_fit_data(&data_from(&p, &t, &g, false, 0.01)).unwrap();
    let q = p.pole_in_scattering_frame().unwrap();
    let eq = equivalent_poles(q, p.phase_deg);
    for (k, e) in eq.iter().enumerate().skip(1) {
        let (aspect_deg, sun_position_angle_deg) = pole_angles_deg(*e);
        let seed = Seed {
            model: p.model,
            p_phi_l_days: p.p_phi_l_days,
            p_psi_days: p.p_psi_days,
            b_over_a: p.b_over_a,
            c_over_a: p.c_over_a,
            aspect_deg,
            sun_position_angle_deg,
        };
        let opts = InversionOptions {
            phase_deg: Some(p.phase_deg),
            phase_grid: 8,
            random_starts: 0,
            fits_per_seed: 6,
            ..InversionOptions::default()
        };
        let inv = invert(&data, &[seed], &opts, &NoProgress).unwrap();
        let best = &inv.solutions[0];
        let at = best.params.pole_in_scattering_frame().unwrap();
        let sep = (at[0] * e[0] + at[1] * e[1] + at[2] * e[2])
            .clamp(-1.0, 1.0)
            .acos()
            .to_degrees();
        let (direct, _) = pole_separation_deg(&best.params, &p).unwrap();
        eprintln!(
            "equivalent {k}: chi2 {:.2e}, {sep:.4} deg from it, {direct:.1} deg from the truth",
            best.chi2
        );
        assert!(best.chi2 < 1e-6, "equivalent {k}: chi2 {}", best.chi2);
        assert!(sep < 1e-2, "equivalent {k}: the fit left it ({sep} deg)");
        assert!(direct > 5.0, "equivalent {k} is a different pole");
    }
}

#[test]
fn bad_input_is_a_typed_error() {
    let p = truth_lam();
    let (t, g) = nightly(1, 1.0, 2.0, 10.0);
    let few = data_from(&p, &t[..10], &g[..10], false, 0.01);
    assert!(matches!(
        InversionData::from_fit_data(&few),
        Err(InversionError::TooFewPoints { n: 10, .. })
    ));
    let (t, g) = nightly(3, 1.0, 4.0, 10.0);
    let data = InversionData::from_fit_data(&data_from(&p, &t, &g, false, 0.01)).unwrap();
    let opts = InversionOptions::default();
    assert!(matches!(
        invert(&data, &[], &opts, &NoProgress),
        Err(InversionError::NoSeeds)
    ));
    let bad = Seed {
        model: p.model,
        p_phi_l_days: -1.0,
        p_psi_days: 0.4,
        b_over_a: 0.7,
        c_over_a: 0.5,
        aspect_deg: 60.0,
        sun_position_angle_deg: 0.0,
    };
    assert!(matches!(
        invert(&data, &[bad], &opts, &NoProgress),
        Err(InversionError::InvalidSeed { index: 0, .. })
    ));
    let o = InversionOptions {
        phase_deg: Some(170.0),
        ..InversionOptions::default()
    };
    let good = Seed {
        p_phi_l_days: 0.31,
        ..bad
    };
    assert!(matches!(
        invert(&data, &[good], &o, &NoProgress),
        Err(InversionError::InvalidOption { .. })
    ));
}

/// From the blind analysis to the physical model: a simulated LAM observed on 12 nights (facet
/// render with noise is not used here: the closed form makes the data, a seeded noise of
/// 0.01 mag), the analysis's ranked readings seed the search, and the best solution is the truth
/// to within 3 sigma in both periods, 0.05 in the axis ratios and 10 deg in the pole (or its
/// mirror). A principal-axis model is worse by the BIC.
#[test]
fn analysis_seeds_lead_to_the_true_state() {
    use rand::SeedableRng;
    use rand_distr::{Distribution, StandardNormal};
    let p = truth_lam();
    let (t, _) = nightly(12, 1.0, 6.0, 8.0);
    let m = model_mag(&p, &t).unwrap();
    let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(3);
    let sigma = 0.01;
    let mag: Vec<f64> = m
        .iter()
        .map(|m| {
            let z: f64 = StandardNormal.sample(&mut rng);
            m + sigma * z
        })
        .collect();
    let err = vec![sigma; t.len()];
    let fd = FitData::new(&t, &mag, Some(&err)).unwrap();
    let report = analyze(&fd, &AnalysisOptions::default(), &NoProgress).unwrap();
    let seeds = seeds_from_report(&report, 4);
    assert!(!seeds.is_empty());
    let data = InversionData::from_fit_data(&fd).unwrap();
    let opts = InversionOptions {
        phase_deg: Some(p.phase_deg),
        ..InversionOptions::default()
    };
    let inv = invert(&data, &seeds, &opts, &NoProgress).unwrap();
    let best = &inv.solutions[0];
    eprintln!(
        "best {:?} P_phi_L {:.6} +- {:?} P_psi {:.6} +- {:?} b {:.3} c {:.3} chi2r {:.3}; {} solutions; tumbler - PA BIC {:?}",
        best.params.model,
        best.params.p_phi_l_days,
        best.sigma_p_phi_l_days,
        best.params.p_psi_days,
        best.sigma_p_psi_days,
        best.params.b_over_a,
        best.params.c_over_a,
        best.reduced_chi2,
        inv.solutions.len(),
        inv.tumbler_minus_principal_axis_bic
    );
    assert_eq!(best.params.model, p.model);
    let s_phi = best.sigma_p_phi_l_days.unwrap();
    let s_psi = best.sigma_p_psi_days.unwrap();
    assert!((best.params.p_phi_l_days - p.p_phi_l_days).abs() <= 3.0 * s_phi);
    assert!((best.params.p_psi_days - p.p_psi_days).abs() <= 3.0 * s_psi);
    assert!((best.params.b_over_a - p.b_over_a).abs() <= 0.05);
    assert!((best.params.c_over_a - p.c_over_a).abs() <= 0.05);
    let (d, equivalent) = pole_separation_deg(&best.params, &p).unwrap();
    assert!(
        equivalent <= 10.0,
        "pole {d} / nearest equivalent {equivalent}"
    );
    assert!(inv.tumbler_minus_principal_axis_bic.unwrap() < -100.0);
}

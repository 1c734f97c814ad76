//! The physical-model inversion (`tumble::inversion`): its forward model against the tessellated
//! render, a local fit that returns to the truth from noiseless data, the mirror pole, the
//! global search from the blind analysis on a simulated campaign, and bad input.

use tumble::analysis::{AnalysisOptions, analyze};
use tumble::dynamics::Mode;
use tumble::fitting::FitData;
use tumble::inversion::{
    InversionData, InversionError, InversionOptions, ModelParams, RotationModel, Seed,
    equivalent_poles, invert, model_mag, pole_angles_deg, pole_separation_deg, seeds_from_report,
    time_zero_jd,
};
use tumble::progress::NoProgress;
use tumble::rendering::{RenderPath, Scene, render};
use tumble::scattering::ScatteringLaw;
use tumble::shapes::Mesh;
use tumble::vec3::dot;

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
        lambda_deg: f64::NAN,
        beta_deg: f64::NAN,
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
    facet_mag_law(p, t, resolution, &ScatteringLaw::LommelSeeliger { w: 1.0 })
}

fn facet_mag_law(p: &ModelParams, t: &[f64], resolution: usize, law: &ScatteringLaw) -> Vec<f64> {
    let mesh = Mesh::ellipsoid([1.0, p.b_over_a, p.c_over_a], resolution).unwrap();
    let state = p.state().unwrap();
    let geometry = p.geometry().unwrap();
    let scene = Scene {
        mesh: &mesh,
        state: &state,
        geometry: &geometry,
        law,
    };
    let shifted: Vec<f64> = t.iter().map(|t| t + p.t0_days).collect();
    render(&scene, &shifted, RenderPath::Exact, &NoProgress)
        .unwrap()
        .mag
}

/// A seed with the periods of `p` 0.05% off (opposite ways), and the shape `[b/a, c/a]` and sky
/// angles `[aspect, Sun position angle]` given.
fn seed_near(p: &ModelParams, shape: [f64; 2], sky_deg: [f64; 2]) -> Seed {
    Seed {
        model: p.model,
        p_phi_l_days: p.p_phi_l_days * 1.0005,
        p_psi_days: p.p_psi_days * 0.9995,
        b_over_a: shape[0],
        c_over_a: shape[1],
        aspect_deg: sky_deg[0],
        sun_position_angle_deg: sky_deg[1],
    }
}

/// `m` plus seeded Gaussian noise of `sigma` (a portable generator: the same bytes everywhere).
fn noisy(m: &[f64], sigma: f64, seed: u64) -> Vec<f64> {
    use rand::SeedableRng;
    use rand_distr::{Distribution, StandardNormal};
    let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(seed);
    m.iter()
        .map(|m| {
            let z: f64 = StandardNormal.sample(&mut rng);
            m + sigma * z
        })
        .collect()
}

fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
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
        let worst = max_abs_diff(&closed, &facet);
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
    let worst = max_abs_diff(&closed, &facet);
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
    let seed = seed_near(&p, [0.65, 0.45], [55.0, 150.0]);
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
/// (`inversion::equivalent_poles`): a search started at each equivalent pole reaches chi^2 ~ 0 at
/// an equivalent pole, far from the truth.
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
        // The search also tries the other hemisphere of the seed, which may reach another
        // equivalent: the best is at one of the truth's equivalents, not at the truth.
        let at = best.params.pole_in_scattering_frame().unwrap();
        let ang = |e: &[f64; 3]| dot(at, *e).clamp(-1.0, 1.0).acos().to_degrees();
        let sep = eq[1..].iter().map(ang).fold(f64::INFINITY, f64::min);
        let (direct, _) = pole_separation_deg(&best.params, &p).unwrap();
        eprintln!(
            "equivalent {k}: chi2 {:.2e}, {:.4} deg from it, {sep:.4} deg from the nearest \
             equivalent, {direct:.1} deg from the truth",
            best.chi2,
            ang(e)
        );
        assert!(best.chi2 < 1e-6, "equivalent {k}: chi2 {}", best.chi2);
        assert!(
            sep < 1e-2,
            "equivalent {k}: the fit left the equivalents ({sep} deg)"
        );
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
    let p = truth_lam();
    let (t, _) = nightly(12, 1.0, 6.0, 8.0);
    let m = model_mag(&p, &t).unwrap();
    let sigma = 0.01;
    let mag = noisy(&m, sigma, 3);
    let err = vec![sigma; t.len()];
    let fd = FitData::new(&t, &mag, Some(&err)).unwrap();
    let report = analyze(&fd, &AnalysisOptions::default(), &NoProgress).unwrap();
    let seeds = seeds_from_report(&report, 4);
    assert!(!seeds.is_empty());
    // Every small reading of the best pair is a lattice seed, the truth's among them.
    let lattice = tumble::inversion::lattice_seeds(&report, fd.span_days());
    eprintln!(
        "{} lattice seeds from {:?}",
        lattice.len(),
        report.fit.two.as_ref().map(|f| f.freqs_cpd.clone())
    );
    assert!(lattice.iter().any(|s| s.model == p.model
        && (s.p_phi_l_days / p.p_phi_l_days - 1.0).abs() < 0.01
        && (s.p_psi_days / p.p_psi_days - 1.0).abs() < 0.01));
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
    // Both pole angles of the fixed geometry carry a standard error; the ecliptic ones do not.
    for s in [best.sigma_aspect_deg, best.sigma_sun_position_angle_deg] {
        assert!(s.is_some_and(|s| s.is_finite() && s > 0.0), "{s:?}");
    }
    assert!(best.sigma_lambda_deg.is_none() && best.sigma_beta_deg.is_none());
    assert!(inv.tumbler_minus_principal_axis_bic.unwrap() < -100.0);
}

/// A synthetic apparition, one epoch a day: the Sun at the origin, the Earth on a circular
/// 1 AU orbit in the ecliptic, the body on a straight line outside it (phase angles 20-40 deg).
fn apparition(jd0: f64, days: usize) -> [tumble::geometry::PositionTable; 3] {
    use tumble::geometry::PositionTable;
    let jd: Vec<f64> = (0..=days).map(|d| jd0 + d as f64).collect();
    let w = 2.0 * std::f64::consts::PI / 365.25;
    let earth: Vec<[f64; 3]> = (0..=days)
        .map(|d| {
            let a = w * d as f64;
            [a.cos(), a.sin(), 0.0]
        })
        .collect();
    let body: Vec<[f64; 3]> = (0..=days)
        .map(|d| {
            let d = d as f64;
            [1.45 + 0.004 * d, 0.35 + 0.012 * d, 0.25 - 0.002 * d]
        })
        .collect();
    let sun = vec![[0.0; 3]; days + 1];
    [
        PositionTable::new("body", jd.clone(), body).unwrap(),
        PositionTable::new("earth", jd.clone(), earth).unwrap(),
        PositionTable::new("sun", jd, sun).unwrap(),
    ]
}

/// The truth of the ephemeris tests: a SAM with its pole at ecliptic (40, 25) deg.
fn truth_sam_ecliptic() -> ModelParams {
    ModelParams {
        model: RotationModel::Tumbler(Mode::Sam),
        p_phi_l_days: 0.37,
        p_psi_days: 1.9,
        b_over_a: 0.7,
        c_over_a: 0.5,
        phi0_rad: 0.6,
        t0_days: 0.21,
        aspect_deg: f64::NAN,
        phase_deg: f64::NAN,
        sun_position_angle_deg: f64::NAN,
        lambda_deg: 40.0,
        beta_deg: 25.0,
    }
}

/// The facet render through `Geometry::Ephemeris` (the geometry module's own rotation to M, its
/// light time and distances): an independent route to the inversion's per-point geometry.
/// Times `t` are from the reference time `ref_jd`.
fn facet_mag_ephemeris(p: &ModelParams, t: &[f64], ref_jd: f64, resolution: usize) -> Vec<f64> {
    use tumble::geometry::{EphemerisGeometry, Geometry};
    let [body, observer, sun] = apparition(2_460_000.5, 40);
    let mesh = Mesh::ellipsoid([1.0, p.b_over_a, p.c_over_a], resolution).unwrap();
    let state = p.state().unwrap();
    // The motion is shifted by t0, the geometry is not: the epoch moves back by t0.
    let geometry = Geometry::Ephemeris(Box::new(EphemerisGeometry {
        body,
        observer,
        sun,
        epoch_jd: ref_jd - p.t0_days,
        m_lambda_rad: p.lambda_deg.to_radians(),
        m_beta_rad: p.beta_deg.to_radians(),
        light_time: true,
    }));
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

/// Ten nights over 30 days of the apparition, as `FitData` (times in days from JD 2460000.5),
/// magnitudes from the facet render (plus seeded noise if `sigma > 0`).
fn ephemeris_data(p: &ModelParams, sigma: f64, resolution: usize) -> (FitData, f64) {
    let (t, _) = nightly(10, 3.0, 5.0, 10.0);
    let t: Vec<f64> = t.iter().map(|t| t + 2.0).collect();
    let lo = t[0];
    let hi = t[t.len() - 1];
    let t_ref = lo + 0.5 * (hi - lo);
    let ref_jd = 2_460_000.5 + t_ref;
    let rel: Vec<f64> = t.iter().map(|x| x - t_ref).collect();
    let m = facet_mag_ephemeris(p, &rel, ref_jd, resolution);
    let mag = noisy(&m, sigma, 11);
    let err = vec![sigma.max(0.01); t.len()];
    let fd = FitData::new(&t, &mag, Some(&err)).unwrap();
    assert!((fd.t_ref_days() - t_ref).abs() < 1e-12);
    (fd, ref_jd)
}

fn with_apparition(fd: &FitData, ref_jd: f64, reduced: bool) -> InversionData {
    let [body, observer, sun] = apparition(2_460_000.5, 40);
    InversionData::from_fit_data(fd)
        .unwrap()
        .with_ephemeris(tumble::inversion::EphemerisInput {
            body,
            observer,
            sun,
            reference_jd: ref_jd,
            light_time: true,
            reduced_magnitudes: reduced,
        })
        .unwrap()
}

/// A time column is placed on the JD scale by its scale (JD 0 and MJD 2 400 000.5 as defined;
/// plain days only with their zero given), and the blind analysis sees magnitudes reduced by the
/// distance term exactly when the ephemeris gives one: `5 log10(r Delta)` goes from about -0.1
/// to +0.6 mag over this apparition (r from 1.5 to 1.7 AU, Delta from 0.6 to 0.8 AU).
#[test]
fn the_data_are_placed_on_the_ephemeris() {
    assert_eq!(time_zero_jd("JD", None), Ok(0.0));
    assert_eq!(time_zero_jd("MJD", None), Ok(2_400_000.5));
    assert_eq!(time_zero_jd("days", Some(2_460_000.5)), Ok(2_460_000.5));
    for (scale, given) in [
        ("days", None),
        ("days", Some(f64::NAN)),
        ("JD", Some(1.0)),
        ("UTC", None),
    ] {
        assert!(
            matches!(
                time_zero_jd(scale, given),
                Err(InversionError::TimeScale { .. })
            ),
            "{scale} {given:?}"
        );
    }
    let (fd, ref_jd) = ephemeris_data(&truth_sam_ecliptic(), 0.0, 8);
    let mag = fd.mag();
    let raw = with_apparition(&fd, ref_jd, false);
    let dm = raw.distance_mag().unwrap();
    let reduced = raw.distance_reduced_mag(&mag).unwrap();
    assert!(
        dm.iter().any(|d| d.abs() > 0.3),
        "a distance term of tenths of a mag"
    );
    for i in 0..mag.len() {
        assert_eq!(reduced[i], mag[i] - dm[i]);
    }
    assert_eq!(
        with_apparition(&fd, ref_jd, true).distance_reduced_mag(&mag),
        None
    );
    assert_eq!(
        InversionData::from_fit_data(&fd)
            .unwrap()
            .distance_reduced_mag(&mag),
        None
    );
}

/// The inversion's geometry from an ephemeris (directions computed once in ecliptic coordinates
/// and turned to each trial pole, emission times, distances) against the facet render through
/// the geometry module: at the truth, the residuals are the render's discretisation,
/// `2 * 1.0857 * 0.9 / n^2` at most with a margin of 2 (as for the fixed geometry), at n = 48.
/// Without the distance term the residuals are the distance trend, far larger (so the term is
/// needed and tested).
#[test]
fn ephemeris_model_matches_the_render_through_the_geometry_module() {
    let p = truth_sam_ecliptic();
    let n = 48;
    let (fd, ref_jd) = ephemeris_data(&p, 0.0, n);
    let data = with_apparition(&fd, ref_jd, false);
    let fitted = data.fitted_mag(&p).unwrap();
    let worst = max_abs_diff(data.mag(), &fitted);
    let tol = 2.0 * 2.0 * 1.0857 * 0.9 / (n * n) as f64;
    eprintln!("worst {worst:.2e} mag, tolerance {tol:.2e}");
    assert!(worst <= tol, "{worst} > {tol}");
    let phases = data.phase_deg().unwrap();
    let (lo, hi) = phases
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)));
    eprintln!("phase angles {lo:.1} to {hi:.1} deg");
    assert!(hi - lo > 3.0, "the geometry changes over the run");
    let no_distances = with_apparition(&fd, ref_jd, true);
    let fitted = no_distances.fitted_mag(&p).unwrap();
    let worst_nd = max_abs_diff(data.mag(), &fitted);
    assert!(worst_nd > 100.0 * tol, "distance term: {worst_nd}");
    // A pole 2 deg away is visibly worse.
    let off = ModelParams {
        beta_deg: p.beta_deg + 2.0,
        ..p
    };
    assert!(data.chi2(&off) > 100.0 * data.chi2(&p).max(1.0));
}

/// With an ephemeris the pole is fitted as ecliptic (lambda, beta), and the changing geometry
/// tells the pole from its fixed-geometry equivalents: from a seed with periods 0.1% off and the
/// sky angles of a pole 20 deg away, the search returns to the true pole within 2 deg, the
/// periods within 3 sigma, and the true pole's equivalents fit worse.
#[test]
fn ephemeris_search_recovers_the_ecliptic_pole() {
    let p = truth_sam_ecliptic();
    let (fd, ref_jd) = ephemeris_data(&p, 0.01, 32);
    let data = with_apparition(&fd, ref_jd, false);
    // The seed's sky angles: the true pole turned by 20 deg, seen at the reference time.
    let near = ModelParams {
        lambda_deg: p.lambda_deg + 15.0,
        beta_deg: p.beta_deg - 13.0,
        ..p
    };
    let sky = data.sky_angles_deg(&near).unwrap();
    let seed = Seed {
        model: p.model,
        p_phi_l_days: p.p_phi_l_days * 1.001,
        p_psi_days: p.p_psi_days * 0.999,
        b_over_a: 0.65,
        c_over_a: 0.45,
        aspect_deg: sky.0,
        sun_position_angle_deg: sky.1,
    };
    let opts = InversionOptions {
        phase_grid: 6,
        random_starts: 4,
        fits_per_seed: 4,
        profiled: 1,
        ..InversionOptions::default()
    };
    let inv = invert(&data, &[seed], &opts, &NoProgress).unwrap();
    let best = &inv.solutions[0];
    let (direct, _) = data.pole_separation_deg(&best.params, &p).unwrap();
    eprintln!(
        "best lambda {:.2} beta {:.2} ({direct:.2} deg from the truth), P_phi_L {:.6} +- {:?}, P_psi {:.5} +- {:?}, chi2r {:.3}; {} solutions",
        best.params.lambda_deg,
        best.params.beta_deg,
        best.params.p_phi_l_days,
        best.sigma_p_phi_l_days,
        best.params.p_psi_days,
        best.sigma_p_psi_days,
        best.reduced_chi2,
        inv.solutions.len()
    );
    assert!(direct < 2.0, "pole {direct} deg from the truth");
    assert!(
        (best.params.p_phi_l_days - p.p_phi_l_days).abs() <= 3.0 * best.sigma_p_phi_l_days.unwrap()
    );
    assert!((best.params.p_psi_days - p.p_psi_days).abs() <= 3.0 * best.sigma_p_psi_days.unwrap());
    assert_eq!(best.equivalent_poles_ecliptic_deg.len(), 4);
    // The profiles reach their one-sigma level on both sides, around the best periods.
    let prof = best.profiles.as_ref().expect("profiles");
    let (lo, hi) = prof.interval_p_phi_l_days.expect("P_phi_L interval");
    assert!(lo < best.params.p_phi_l_days && best.params.p_phi_l_days < hi);
    let (lo, hi) = prof.interval_p_psi_days.expect("P_psi interval");
    assert!(lo < best.params.p_psi_days && best.params.p_psi_days < hi);
}

/// Lambert and Hapke bodies are fitted with their law rendered on facets (after the closed-form
/// Lommel-Seeliger search): data rendered by the rendering module (its own attitude and geometry
/// path; the facet sum is shared and checked against quadrature in `tests/scattering_laws.rs`),
/// seeded noise of 0.01 mag. With the right law the fit reaches the noise (reduced chi^2 below
/// 1.3) and the truth (periods within 3 sigma, axis ratios within 0.05); the Lommel-Seeliger
/// closed form, the wrong law, fits worse.
#[test]
fn lambert_and_hapke_bodies_are_fitted_with_their_law_on_facets() {
    use tumble::scattering::HapkeParams;
    let p = truth_lam();
    let (t, g) = nightly(6, 1.0, 6.0, 10.0);
    let resolution = 16;
    for law in [
        ScatteringLaw::Lambert { albedo: 0.2 },
        ScatteringLaw::Hapke(HapkeParams::s_type()),
    ] {
        let m = facet_mag_law(&p, &t, resolution, &law);
        let sigma = 0.01;
        let mag = noisy(&m, sigma, 5);
        let fd = FitData::new(&t, &mag, Some(&vec![sigma; t.len()]))
            .unwrap()
            .with_groups(&g, &[false; 6])
            .unwrap();
        let data = InversionData::from_fit_data(&fd).unwrap();
        let seed = seed_near(&p, [0.68, 0.45], [58.0, 145.0]);
        let base = InversionOptions {
            phase_deg: Some(p.phase_deg),
            phase_grid: 6,
            random_starts: 4,
            polished_per_model: 2,
            profiled: 0,
            ..InversionOptions::default()
        };
        let ls = invert(&data, &[seed], &base, &NoProgress).unwrap();
        let opts = InversionOptions {
            law: law.clone(),
            facet_resolution: resolution,
            ..base
        };
        let inv = invert(&data, &[seed], &opts, &NoProgress).unwrap();
        let best = &inv.solutions[0];
        eprintln!(
            "{law:?}: chi2r {:.3} (Lommel-Seeliger {:.3}), P_phi_L {:.6} +- {:?}, P_psi {:.6} +- {:?}, b {:.3} c {:.3}; {} facet evaluations",
            best.reduced_chi2,
            ls.solutions[0].reduced_chi2,
            best.params.p_phi_l_days,
            best.sigma_p_phi_l_days,
            best.params.p_psi_days,
            best.sigma_p_psi_days,
            best.params.b_over_a,
            best.params.c_over_a,
            inv.facet_model_evaluations_estimate
        );
        assert!(best.reduced_chi2 < 1.3);
        assert!(ls.solutions[0].chi2 > best.chi2, "the law matters");
        assert!(inv.facet_model_evaluations_estimate > 0);
        let s_phi = best.sigma_p_phi_l_days.unwrap();
        let s_psi = best.sigma_p_psi_days.unwrap();
        assert!((best.params.p_phi_l_days - p.p_phi_l_days).abs() <= 3.0 * s_phi);
        assert!((best.params.p_psi_days - p.p_psi_days).abs() <= 3.0 * s_psi);
        assert!((best.params.b_over_a - p.b_over_a).abs() <= 0.05);
        assert!((best.params.c_over_a - p.c_over_a).abs() <= 0.05);
    }
}

/// When the analysis adopts an alias of the truth's pair, neither its ranked readings nor the
/// lattice seeds of its pair hold the truth, and the alternative lattices' readings do. The case is
/// the recovery harness's campaign 25 of seed 3 (a LAM whose best two-period fit pairs a line
/// with a slow alias: `(0.086, 0.578)` c/d against the truth's `(0.347, 0.228)`), found so in
/// the inversion's injection and recovery run. The truth's reading counts as seeded within 1% in
/// both periods (readings of one lattice differ by integer combinations, far more than that).
#[test]
fn alternative_lattices_seed_the_truth_when_the_adopted_pair_is_an_alias() {
    use tumble::inversion::{alternative_seeds, lattice_seeds};
    use tumble::recovery::{LawKind, Pattern, Photometry, RecoveryOptions, draw_case, observe};
    let opts = RecoveryOptions {
        seed: 3,
        patterns: vec![Pattern::Campaign],
        noise_mag: [0.02, 0.02],
        ..RecoveryOptions::default()
    };
    let mut c = draw_case(&opts, 25);
    c.law = LawKind::LommelSeeliger;
    c.photometry = Photometry::Calibrated;
    let mode = c.mode.expect("case 25 of seed 3 is a tumbler");
    let fd = observe(&c).unwrap().fit_data().unwrap();
    let report = analyze(&fd, &AnalysisOptions::default(), &NoProgress).unwrap();
    let is_truth = |s: &Seed| {
        s.model == RotationModel::Tumbler(mode)
            && (s.p_phi_l_days / c.p_phi_l_days - 1.0).abs() < 0.01
            && (s.p_psi_days / c.p_psi_days - 1.0).abs() < 0.01
    };
    let main = seeds_from_report(&report, 400);
    let lattice = lattice_seeds(&report, fd.span_days());
    assert!(
        !main.iter().chain(&lattice).any(is_truth),
        "the premise: the adopted pair {:?} is an alias, none of its readings is the truth",
        report.fit.two.as_ref().map(|f| f.freqs_cpd.clone())
    );
    // The alternatives, with the conditional scans: none is the adopted pair, the refined
    // readings of each best first.
    let adopted = report.fit.two.as_ref().unwrap().freqs_cpd.clone();
    let alts = tumble::analysis::alternative_readings(
        &fd,
        &report,
        &AnalysisOptions::default(),
        &tumble::analysis::AlternativeOptions {
            scan_minima: 2,
            ..Default::default()
        },
        &NoProgress,
    )
    .unwrap();
    assert!(!alts.is_empty() && alts.len() <= tumble::analysis::MAX_ALTERNATIVE_LATTICES);
    for a in &alts {
        let (f, readings) = (&a.pair_cpd, &a.readings);
        assert!(
            (f[0] / adopted[0] - 1.0).abs() > 1e-3 || (f[1] / adopted[1] - 1.0).abs() > 1e-3,
            "{f:?} repeats the adopted pair {adopted:?}"
        );
        let refined: Vec<f64> = readings
            .iter()
            .filter(|r| r.refined)
            .map(|r| r.score)
            .collect();
        assert!(refined.windows(2).all(|w| w[0] <= w[1]));
    }
    let per_lattice = 12;
    let alt = alternative_seeds(
        &fd,
        &report,
        &AnalysisOptions::default(),
        per_lattice,
        &NoProgress,
    )
    .unwrap();
    eprintln!("{} alternative seeds", alt.len());
    assert!(alt.len() <= per_lattice * tumble::analysis::MAX_ALTERNATIVE_LATTICES);
    assert!(alt.iter().any(is_truth), "no alternative seed is the truth");
    // Off means off.
    assert!(
        alternative_seeds(&fd, &report, &AnalysisOptions::default(), 0, &NoProgress)
            .unwrap()
            .is_empty()
    );
}

/// Relative tolerance for two line frequencies to be one: the lines are sums of at most 48
/// products of O(1) frequencies (rounding ~1e-14), while two distinct lines of these incommensurate
/// pairs with coefficients up to 24 lie at least ~1e-6 apart.
const SAME_LINE_REL: f64 = 1e-9;

/// The positive allowed lines of a reading (by the selection rule as `signatures` states it) with
/// coefficients up to `k`.
fn allowed_lines(mode: Mode, f_phi: f64, f_psi: f64, k: i32) -> Vec<f64> {
    let mut v = Vec::new();
    for n in -k..=k {
        for m in -k..=k {
            let f = n as f64 * f_phi + m as f64 * f_psi;
            if f > 0.0 && !tumble::signatures::ellipsoid_forbids(mode, n, m) {
                v.push(f);
            }
        }
    }
    v
}

/// `same_line_pairs`: every reading it returns has exactly the allowed lines of the reading it
/// came from: each of its lines up to order 4 is an allowed line of the other (found up to order
/// 24), both ways, so neither set is a subset of the other. It holds the reading itself first,
/// the LAM half-shift `(f_phi, f_psi + f_phi / 2)`, readings in the other mode, and not the
/// sublattice `(f_phi, 2 f_psi)`.
#[test]
fn same_line_pairs_have_the_same_allowed_lines() {
    let covers = |lines: &[f64], of: &[f64]| {
        lines
            .iter()
            .all(|f| of.iter().any(|g| (f / g - 1.0).abs() < SAME_LINE_REL))
    };
    for (mode, f_phi, f_psi) in [
        (Mode::Lam, 0.53602, 0.38645),
        (Mode::Sam, 0.86743, 0.127182),
    ] {
        let pairs = tumble::inversion::same_line_pairs(mode, f_phi, f_psi, 60.0);
        assert_eq!(pairs[0], (mode, f_phi, f_psi));
        assert!(pairs.len() > 4, "{pairs:?}");
        assert!(
            pairs.iter().any(|p| p.0 != mode),
            "the other mode: {pairs:?}"
        );
        let base_small = allowed_lines(mode, f_phi, f_psi, 4);
        let base_wide = allowed_lines(mode, f_phi, f_psi, 24);
        for &(m, fp, fs) in &pairs {
            assert!(fp > 0.0 && fs * 60.0 >= 0.5);
            let small = allowed_lines(m, fp, fs, 4);
            let wide = allowed_lines(m, fp, fs, 24);
            assert!(
                covers(&small, &base_wide),
                "{m:?} ({fp}, {fs}) has a line {mode:?} lacks"
            );
            assert!(
                covers(&base_small, &wide),
                "{m:?} ({fp}, {fs}) lacks a line of {mode:?}"
            );
        }
        let has = |m: Mode, fp: f64, fs: f64| {
            pairs.iter().any(|&(q, x, y)| {
                q == m
                    && (x / fp - 1.0).abs() < SAME_LINE_REL
                    && (y / fs - 1.0).abs() < SAME_LINE_REL
            })
        };
        assert!(
            !has(mode, f_phi, 2.0 * f_psi),
            "a sublattice is not the same lines"
        );
        if mode == Mode::Lam {
            assert!(has(Mode::Lam, f_phi, f_psi + f_phi / 2.0));
        }
    }
}

/// The restart: seeded only with the LAM half-shift of the truth (the same allowed lines, other
/// amplitudes), the first pass ends in a poor fit (reduced chi^2 above the restart level); with
/// the restart on, the search restarts from the readings with the same lines and reaches the
/// truth's minimum: chi^2 no worse than at the true parameters (plus 1, rounding of a minimum's
/// depth), reduced chi^2 within 5 sqrt(2 / nu) of 1, and both periods within 5 of their stated
/// sigmas.
#[test]
fn a_poor_fit_restarts_from_the_readings_with_the_same_lines() {
    let p = truth_lam();
    let (t, _) = nightly(5, 1.0, 6.0, 10.0);
    let m = model_mag(&p, &t).unwrap();
    let sigma = 0.01;
    let fd = FitData::new(&t, &noisy(&m, sigma, 7), Some(&vec![sigma; t.len()])).unwrap();
    let data = InversionData::from_fit_data(&fd).unwrap();
    let (f_phi, f_psi) = (1.0 / p.p_phi_l_days, 1.0 / p.p_psi_days);
    let wrong = Seed {
        p_psi_days: 1.0 / (f_psi - f_phi / 2.0),
        ..seed_near(&p, [0.6, 0.4], [60.0, 90.0])
    };
    let opts = InversionOptions {
        phase_deg: Some(p.phase_deg),
        random_starts: 8,
        restart_above_reduced_chi2: None,
        ..InversionOptions::default()
    };
    let first = invert(&data, &[wrong], &opts, &NoProgress).unwrap();
    let b = &first.solutions[0];
    eprintln!(
        "without the restart: {:?} chi2r {}",
        b.params, b.reduced_chi2
    );
    assert!(first.restart_seeds.is_empty());
    assert!(b.reduced_chi2 > tumble::inversion::RESTART_REDUCED_CHI2);
    let inv = invert(
        &data,
        &[wrong],
        &InversionOptions {
            restart_above_reduced_chi2: Some(tumble::inversion::RESTART_REDUCED_CHI2),
            ..opts
        },
        &NoProgress,
    )
    .unwrap();
    let b = &inv.solutions[0];
    eprintln!(
        "with it: {:?} chi2r {} from {} restart seeds",
        b.params,
        b.reduced_chi2,
        inv.restart_seeds.len()
    );
    assert!(!inv.restart_seeds.is_empty());
    assert!(b.seed_index >= 1, "the minimum comes from a restart seed");
    let nu = (data.len() - b.n_parameters) as f64;
    assert!(
        (b.reduced_chi2 - 1.0).abs() < 5.0 * (2.0 / nu).sqrt(),
        "{}",
        b.reduced_chi2
    );
    assert_eq!(b.params.model, p.model);
    let at_truth = data.chi2(&ModelParams {
        t0_days: p.t0_days + fd.t_ref_days(),
        ..p
    });
    assert!(
        b.chi2 <= at_truth + 1.0,
        "{} against {at_truth} at the truth",
        b.chi2
    );
    let z = |x: f64, y: f64, s: Option<f64>| (x - y).abs() / s.unwrap();
    let z_phi = z(b.params.p_phi_l_days, p.p_phi_l_days, b.sigma_p_phi_l_days);
    let z_psi = z(b.params.p_psi_days, p.p_psi_days, b.sigma_p_psi_days);
    eprintln!("z {z_phi:.2} {z_psi:.2}");
    assert!(z_phi < 5.0 && z_psi < 5.0, "z {z_phi} {z_psi}");
}

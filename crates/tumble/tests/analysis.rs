//! The blind analysis on the hard cases, made by the harness's own observing code: a
//! one-night fast tumbler (2008 TC3-like), an Apophis-like SAM in relative photometry, a
//! principal-axis control, and data that cannot answer.

use tumble::analysis::{AnalysisOptions, Verdict, analyze};
use tumble::dynamics::{Body, Mode, SpinState};
use tumble::progress::NoProgress;
use tumble::recovery::{Case, LawKind, Pattern, Photometry, observe};

/// A case with the given state and sampling (the harness's renderer, frame losses and noise).
#[allow(clippy::too_many_arguments)]
fn case(
    mode: Option<Mode>,
    semi: [f64; 2],
    periods_days: [f64; 2],
    windows_days: Vec<(f64, f64)>,
    cadence_days: f64,
    photometry: Photometry,
    noise_mag: f64,
    seed: u64,
) -> Case {
    let body = Body::from_semi_axes_km([1.0, semi[0], semi[1]]).unwrap();
    let (x, energy, p) = match mode {
        Some(m) => {
            let st = SpinState::from_periods_l(&body, m, periods_days[0], periods_days[1]).unwrap();
            let p = st.periods();
            (
                st.x(),
                st.energy_km2_per_day2(),
                [p.phi_l_days, p.phi_s_days, p.psi_days],
            )
        }
        None => (0.0, f64::NAN, [periods_days[0], f64::NAN, f64::NAN]),
    };
    Case {
        index: 0,
        pattern: Pattern::Week,
        photometry,
        mode,
        x,
        b_over_a: semi[0],
        c_over_a: semi[1],
        aspect_deg: 60.0,
        phase_deg: 25.0,
        sun_position_angle_deg: 40.0,
        law: LawKind::LommelSeeliger,
        noise_mag,
        p_phi_l_days: p[0],
        p_phi_s_days: p[1],
        p_psi_days: p[2],
        energy_km2_per_day2: energy,
        phi0_rad: 0.7,
        t_offset_days: 0.0,
        windows_days,
        cadence_days,
        observing_seed: seed,
    }
}

fn nights(n: usize, every_days: f64, hours: f64) -> Vec<(f64, f64)> {
    (0..n)
        .map(|k| {
            let t = k as f64 * every_days;
            (t, t + hours / 24.0)
        })
        .collect()
}

/// The true reading's rank among the ranked readings (mode, P_phi_L and P_psi within 1%).
fn rank_of(report: &tumble::analysis::Report, c: &Case) -> Option<usize> {
    let rel = |a: f64, b: f64| ((a - b) / b).abs();
    report
        .readings_ranked
        .iter()
        .position(|r| {
            Some(r.reading.mode) == c.mode
                && rel(r.reading.p_phi_l_days, c.p_phi_l_days) < 0.01
                && rel(r.reading.p_psi_days, c.p_psi_days) < 0.01
        })
        .map(|i| i + 1)
}

fn run(c: &Case) -> tumble::analysis::Report {
    let data = observe(c).unwrap().fit_data().unwrap();
    analyze(&data, &AnalysisOptions::default(), &NoProgress).unwrap()
}

/// 2008 TC3-like: a fast LAM (P_phi_L 99.2 s, P_psi 97.0 s) in one 2-hour run at 10 s cadence.
/// Spans under a day used to be refused outright (a fixed 2 c/d noise window); now the search
/// range and the windows follow the span and the cadence.
#[test]
fn one_night_fast_tumbler() {
    let s = 86_400.0;
    let c = case(
        Some(Mode::Lam),
        [0.55, 0.45],
        [99.2 / s, 97.0 / s],
        vec![(0.0, 2.0 / 24.0)],
        10.0 / s,
        Photometry::Calibrated,
        0.02,
        5,
    );
    let r = run(&c);
    eprintln!(
        "TC3-like: verdict {:?}, true reading rank {:?}, notes {:?}",
        r.verdict,
        rank_of(&r, &c),
        r.notes
    );
    assert_eq!(r.verdict, Verdict::Tumbling);
    assert!(rank_of(&r, &c).is_some_and(|k| k <= 3));
}

/// Apophis-like SAM (P_phi_S 27.38 h, P_psi 263 h, so P_phi_L 30.56 h) in relative photometry:
/// 30 nights of 8 h over 60 days, a zero point per night.
#[test]
fn apophis_like_sam_relative_photometry() {
    let p_psi = 263.0 / 24.0;
    let p_phi_s = 27.38 / 24.0;
    let p_phi_l = 1.0 / (1.0 / p_phi_s - 1.0 / p_psi);
    let c = case(
        Some(Mode::Sam),
        [0.8, 0.65],
        [p_phi_l, p_psi],
        nights(30, 2.0, 8.0),
        5.0 / 1440.0,
        Photometry::Relative,
        0.02,
        9,
    );
    let r = run(&c);
    eprintln!(
        "Apophis-like: verdict {:?}, rank {:?}, notes {:?}, top {:?}",
        r.verdict,
        rank_of(&r, &c),
        r.notes,
        r.readings_ranked.first().map(|x| &x.reading.description)
    );
    assert_eq!(r.verdict, Verdict::Tumbling);
    assert!(rank_of(&r, &c).is_some(), "the true reading is listed");
}

/// A principal-axis rotator (7.3 h, 8 nights): one period, not a tumbler.
#[test]
fn principal_axis_control_keeps_one_period() {
    let c = case(
        None,
        [0.7, 0.5],
        [7.3 / 24.0, f64::NAN],
        nights(8, 1.0, 7.0),
        5.0 / 1440.0,
        Photometry::Calibrated,
        0.02,
        3,
    );
    let r = run(&c);
    assert_eq!(r.verdict, Verdict::OnePeriod, "{:?}", r.notes);
    let p = r.fit.single.period_days(0);
    assert!((p / c.p_phi_l_days - 1.0).abs() < 0.01, "{p}");
}

/// Relative photometry of a slow rotator: 5-hour nights of a 6-day principal-axis rotation. The
/// blocks cannot test the period, and the analysis must say so rather than report a tumbler.
#[test]
fn short_blocks_cannot_test_a_slow_period() {
    let c = case(
        None,
        [0.6, 0.5],
        [6.0, f64::NAN],
        nights(20, 1.0, 5.0),
        10.0 / 1440.0,
        Photometry::Relative,
        0.01,
        4,
    );
    let r = run(&c);
    eprintln!("slow relative: {:?} {:?}", r.verdict, r.notes);
    assert_ne!(r.verdict, Verdict::Tumbling);
    assert!(!r.notes.is_empty(), "the analysis says why");
}

/// Pure noise: no line, and the analysis says the data show nothing to analyse.
#[test]
fn noise_alone_cannot_answer() {
    let c = case(
        None,
        [0.999, 0.998],
        [0.3, f64::NAN],
        nights(5, 1.0, 6.0),
        5.0 / 1440.0,
        Photometry::Calibrated,
        0.02,
        8,
    );
    let r = run(&c);
    assert_eq!(r.verdict, Verdict::CannotAnswer, "{:?}", r.notes);
    assert!(r.notes.iter().any(|n| n.contains("no line is detected")));
}

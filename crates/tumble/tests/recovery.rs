//! The injection-recovery harness: reproducible draws, the statistics it reports, and (heavy, run
//! by CI) a reduced harness whose recovery rates must meet the thresholds.

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64Mcg;
use tumble::dynamics::Mode;
use tumble::progress::NoProgress;
use tumble::recovery::{
    CaseResult, LatticeMatch, Pattern, Rate, RecoveryOptions, draw_case, lattice_match,
    logistic_snr_curve, observe, recognition_curves, run, summarize,
};

#[test]
fn cases_are_reproducible_and_independent_of_order() {
    let opts = RecoveryOptions {
        cases: 8,
        seed: 42,
        ..RecoveryOptions::default()
    };
    let a: Vec<_> = (0..8).map(|i| draw_case(&opts, i)).collect();
    let b: Vec<_> = (0..8).rev().map(|i| draw_case(&opts, i)).collect();
    // Compared as JSON: a control's undefined periods are NaN, which never equals itself.
    let json = |c: &tumble::recovery::Case| serde_json::to_string(c).unwrap();
    for (x, y) in a.iter().zip(b.iter().rev()) {
        assert_eq!(json(x), json(y));
    }
    // The observation (frames, noise, zero points) is the same bits twice.
    let o1 = observe(&a[3]).unwrap();
    let o2 = observe(&a[3]).unwrap();
    assert_eq!(o1, o2);
    // Another seed draws other cases.
    let other = draw_case(
        &RecoveryOptions {
            seed: 43,
            ..opts.clone()
        },
        3,
    );
    assert_ne!(json(&other), json(&a[3]));
}

/// Wilson 95% intervals against values computed independently (Python, double precision) from the
/// closed form
/// `(p + z^2/2n +- z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n)`, z = 1.959964.
#[test]
fn wilson_intervals() {
    let r = Rate::new(0, 10);
    assert!((r.hi - 0.277_533).abs() < 1e-5 && r.lo == 0.0, "{r:?}");
    let r = Rate::new(5, 10);
    assert!(
        (r.lo - 0.236_593).abs() < 1e-5 && (r.hi - 0.763_407).abs() < 1e-5,
        "{r:?}"
    );
    let r = Rate::new(98, 100);
    assert!(
        (r.lo - 0.929_988).abs() < 1e-5 && (r.hi - 0.994_498).abs() < 1e-5,
        "{r:?}"
    );
}

/// The logistic fit recovers a known curve: 4000 draws from p = 1/(1 + exp(-(a + b log10 SNR)))
/// with SNR50 = 5 and a slope of 4 per decade. The MLE's standard error for this design is about
/// 3% in SNR50 (the Fisher factor it reports); the test allows four of them.
#[test]
fn logistic_fit_recovers_a_known_curve() {
    let (b, snr50) = (4.0f64, 5.0f64);
    let a = -b * snr50.log10();
    let mut rng = Pcg64Mcg::seed_from_u64(3);
    let pts: Vec<(f64, bool)> = (0..4000)
        .map(|_| {
            let snr = 10f64.powf(rng.random::<f64>() * 2.0);
            let p = 1.0 / (1.0 + (-(a + b * snr.log10())).exp());
            (snr, rng.random::<f64>() < p)
        })
        .collect();
    let c = logistic_snr_curve(&pts).unwrap();
    let want90 = 10f64.powf(((0.9f64 / 0.1).ln() - a) / b);
    eprintln!("fit {c:?}, truth SNR50 {snr50}, SNR90 {want90:.3}");
    let tol50 = 4.0 * c.snr50_factor.ln();
    assert!(
        (c.snr50 / snr50).ln().abs() < tol50,
        "{} vs {snr50}",
        c.snr50
    );
    let tol90 = 4.0 * c.snr90_factor.ln();
    assert!(
        (c.snr90 / want90).ln().abs() < tol90,
        "{} vs {want90}",
        c.snr90
    );
}

/// The recognition curves of hand-made results: each bin's fraction counted by hand, controls
/// and failed cases left out, and the fitted curve 1/2 at the fit's own SNR50.
#[test]
fn recognition_curves_count_by_hand() {
    let opts = RecoveryOptions {
        cases: 60,
        seed: 9,
        control_fraction: 0.0,
        patterns: vec![Pattern::Week],
        ..RecoveryOptions::default()
    };
    let result = |i: usize, snr: f64, recognised: bool| CaseResult {
        n_points: 100,
        weakest_needed_snr: snr,
        single_period_rejected: recognised,
        ..CaseResult::unscored(draw_case(&opts, i))
    };
    // log10 SNR bins [0, 0.5), [0.5, 1), [1, 1.5): SNR 2 (1 of 4 recognised), 5 (2 of 4),
    // 20 (3 of 4); none in the higher bins.
    let mut results = Vec::new();
    for (b, snr) in [2.0, 5.0, 20.0].into_iter().enumerate() {
        for k in 0..4 {
            results.push(result(results.len(), snr, k <= b));
        }
    }
    let mut failed = result(results.len(), 2.0, true);
    failed.error = Some("render failed".into());
    results.push(failed);
    let mut control = result(results.len(), 2.0, true);
    control.case.mode = None;
    assert!(control.case.is_control());
    results.push(control);

    let curves = recognition_curves(&results);
    assert_eq!(curves.len(), 1, "one pattern drawn");
    let c = &curves[0];
    assert_eq!(c.pattern, Pattern::Week);
    assert_eq!(c.binned_log10_snr, vec![0.25, 0.75, 1.25]);
    assert_eq!(c.binned_fraction, vec![0.25, 0.5, 0.75]);
    assert_eq!(c.fit_log10_snr.len(), 61);
    assert_eq!(c.fit_log10_snr[0], -0.5);
    // 12 tumblers: the logistic fit runs, and its curve passes 1/2 at its SNR50 (within the
    // grid's step of 0.06 in log10 SNR, where the slope is at most b/4 per unit).
    let pts: Vec<(f64, bool)> = results[..12]
        .iter()
        .map(|r| (r.weakest_needed_snr, r.single_period_rejected))
        .collect();
    let fit = logistic_snr_curve(&pts).unwrap();
    let at = fit.snr50.log10();
    let i = c
        .fit_log10_snr
        .iter()
        .position(|&x| x >= at)
        .expect("SNR50 on the grid");
    let tol = fit.b / 4.0 * 0.06;
    assert!(
        (c.fit_fraction[i] - 0.5).abs() <= tol + 1e-12,
        "{} at {at}",
        c.fit_fraction[i]
    );
}

#[test]
fn lattice_match_tells_the_allowed_sublattice() {
    let e = [0.31, 0.117];
    let tol = [1e-9, 1e-9];
    // The true lattice itself, and a unimodular change of it.
    assert_eq!(lattice_match(e, tol, e, Mode::Lam), LatticeMatch::True);
    let f = [e[0] + e[1], e[1]];
    assert_eq!(lattice_match(f, tol, e, Mode::Sam), LatticeMatch::True);
    // LAM allows (f_phi_L, 2 f_psi); SAM (f_phi_S, 2 f_psi) = (f_phi_L + f_psi, 2 f_psi).
    let lam = [e[0], 2.0 * e[1]];
    let sam = [e[0] + e[1], 2.0 * e[1]];
    assert_eq!(lattice_match(lam, tol, e, Mode::Lam), LatticeMatch::Allowed);
    assert_eq!(lattice_match(sam, tol, e, Mode::Sam), LatticeMatch::Allowed);
    // Each mode's sublattice is not the other's.
    assert_eq!(lattice_match(lam, tol, e, Mode::Sam), LatticeMatch::None);
    assert_eq!(lattice_match(sam, tol, e, Mode::Lam), LatticeMatch::None);
    // A superlattice (a base at half a true frequency) is not the lattice.
    assert_eq!(
        lattice_match([0.5 * e[0], e[1]], tol, e, Mode::Lam),
        LatticeMatch::None
    );
}

/// The reduced harness CI runs: 100 cases, seed 1 (about 50 tumblers with SNR >= 10, 25
/// controls). The targets are 98% single period rejected, 95% true lattice, 70% true
/// reading first and 90% in the top 3, at most 1% of controls called tumblers; this run measured
/// 96%, 70%, 68%, 72% and 0% (the README's recovery section has the 1000-case table). The asserted
/// floors sit two to three cases below the measured values (each case is 2% of 50): a regression
/// guard, not the target, which the blind analysis does not yet meet.
#[test]
#[ignore = "heavy: 100 blind analyses (about 4 minutes on 2 cores); CI runs it"]
fn reduced_harness_holds_its_measured_rates() {
    let opts = RecoveryOptions {
        cases: 100,
        seed: 1,
        ..RecoveryOptions::default()
    };
    let results = run(&opts, &NoProgress).unwrap();
    let s = summarize(&results);
    let a = &s.all;
    let show = |name: &str, r: &Rate| {
        eprintln!(
            "{name}: {}/{} = {:.3} [{:.3}, {:.3}]",
            r.k, r.n, r.fraction, r.lo, r.hi
        )
    };
    show("single period rejected", &a.single_rejected);
    show("true lattice (top candidate)", &a.lattice_from_fit);
    show("true reading first", &a.reading_first);
    show("true reading in the top 3", &a.reading_top3);
    show("controls called tumblers", &a.controls_called_tumblers);
    for p in &s.by_pattern {
        eprintln!(
            "  {} {}: {} strong of {} tumblers, rejected {:.2}, lattice {:.2}, first {:.2}, top3 {:.2}; controls {}/{}",
            p.pattern,
            p.photometry,
            p.strong_tumblers,
            p.tumblers,
            p.single_rejected.fraction,
            p.lattice_from_fit.fraction,
            p.reading_first.fraction,
            p.reading_top3.fraction,
            p.controls_called_tumblers.k,
            p.controls_called_tumblers.n
        );
    }
    assert!(a.strong_tumblers >= 40, "too few strong tumblers to judge");
    assert_eq!(a.errors, 0, "every case ran");
    assert!(a.single_rejected.fraction >= FLOOR_REJECTED);
    assert!(a.lattice_from_fit.fraction >= FLOOR_LATTICE);
    assert!(a.reading_first.fraction >= FLOOR_FIRST);
    assert!(a.reading_top3.fraction >= FLOOR_TOP3);
    assert!(a.controls_called_tumblers.fraction <= CEILING_CONTROLS);
}

/// Floors of the reduced harness (see the test's doc): measured 0.96, 0.70, 0.68, 0.72, 0.
const FLOOR_REJECTED: f64 = 0.92;
const FLOOR_LATTICE: f64 = 0.66;
const FLOOR_FIRST: f64 = 0.62;
const FLOOR_TOP3: f64 = 0.66;
const CEILING_CONTROLS: f64 = 0.04;

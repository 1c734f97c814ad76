//! `tumble::batch`: a row does not depend on the thread schedule, nor on the objects beside it.

use tumble::batch::{Objects, Preset, analyze_many, synthetic_survey};
use tumble::progress::NoProgress;

/// The survey's object 140 (seed 1) has two single-period seeds that converge to one BIC with
/// frequency errors apart in the last bits: the pick between them once depended on rayon's
/// reduction order; and a shared FFT planner made it depend on the transforms planned before.
/// Rows on 1 and 4 threads, three times each, after another object, and beside two others, must
/// be the same bits.
#[test]
fn rows_do_not_depend_on_threads_or_neighbours() {
    let one = synthetic_survey(1, 140, 300, 1, &NoProgress);
    let objects = one.objects();
    let opts = Preset::Screen.options();
    let mut rows = Vec::new();
    for threads in [1, 4, 1, 4, 1, 4] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        rows.push(pool.install(|| analyze_many(&objects, &opts, &NoProgress).unwrap()));
    }
    for r in &rows[1..] {
        assert_eq!(r, &rows[0]);
    }
    // Object 122 analysed first once changed object 140's errors in the last bits (a shared FFT
    // planner's cache): the row must not depend on what the process computed before.
    let before = synthetic_survey(1, 122, 300, 1, &NoProgress);
    analyze_many(&before.objects(), &opts, &NoProgress).unwrap();
    let after = analyze_many(&objects, &opts, &NoProgress).unwrap();
    assert_eq!(after, rows[0]);
    let three = synthetic_survey(3, 139, 300, 1, &NoProgress);
    let beside = analyze_many(&three.objects(), &opts, &NoProgress).unwrap();
    assert_eq!(three.truth[1].case, 140);
    assert_eq!(beside[1], rows[0][0]);
    // The columns are the survey's own (no object borrowed from another).
    let o = Objects::new(
        &one.offsets,
        &one.t_days,
        &one.mag,
        Some(&one.mag_err),
        None,
    )
    .unwrap();
    assert_eq!(o.len(), 1);
}

/// The quick preset reads nothing, and that changes no flag or period: the same search with
/// the readings on gives the same fit and verdict, and a lattice and readings besides.
#[test]
fn the_quick_preset_flags_and_measures_without_reading() {
    let survey = synthetic_survey(6, 0, 300, 1, &NoProgress);
    let objects = survey.objects();
    let quick = Preset::Quick.options();
    assert!(!quick.readings);
    let mut read = quick.clone();
    read.readings = true;
    let rows = analyze_many(&objects, &quick, &NoProgress).unwrap();
    let read_rows = analyze_many(&objects, &read, &NoProgress).unwrap();
    let mut tumblers = 0;
    for (q, r) in rows.iter().zip(&read_rows) {
        assert!(q.error.is_none(), "{:?}", q.error);
        assert_eq!(q.reading_mode, None);
        assert_eq!(q.p_phi_l_days, None);
        assert_eq!(q.readings, 0);
        assert_eq!(q.tumbling, r.tumbling);
        assert_eq!(q.cannot_answer, r.cannot_answer);
        assert_eq!(q.delta_bic, r.delta_bic);
        assert_eq!((q.f1_cpd, q.f2_cpd), (r.f1_cpd, r.f2_cpd));
        assert_eq!(
            (q.sigma_f1_cpd, q.sigma_f2_cpd),
            (r.sigma_f1_cpd, r.sigma_f2_cpd)
        );
        if r.tumbling {
            tumblers += 1;
            assert!(r.readings > 0 && r.reading_mode.is_some());
        }
    }
    assert!(
        tumblers >= 3,
        "the first six objects hold at least three flagged tumblers"
    );
}

/// Controls 106 and 290 of the survey (seed 1) are principal-axis rotators with strong even
/// harmonics. A search that refined its candidates at order 2 and reported them at order 3
/// once flagged them as tumbling with the pair (4f, 6f): at order 3 that pair is degenerate
/// (3 (4f) - 2 (6f) = 0) and spans the harmonics of 2f, one period. The quick preset refuses
/// pairs degenerate at the highest order it may report.
#[test]
fn the_quick_preset_does_not_flag_harmonic_pairs_of_one_period() {
    let opts = Preset::Quick.options();
    for case in [106, 290] {
        let one = synthetic_survey(1, case, 300, 1, &NoProgress);
        assert_eq!(one.truth[0].mode, None, "case {case} is a control");
        let row = &analyze_many(&one.objects(), &opts, &NoProgress).unwrap()[0];
        assert!(!row.tumbling, "case {case}: {row:?}");
        let f = 1.0 / one.truth[0].p_phi_l_days;
        let single = row.single_freq_cpd.unwrap();
        assert!(
            (single - f).abs() < 1e-3 * f,
            "case {case}: {single} vs {f}"
        );
    }
}

/// The quick rows do not depend on the thread schedule either.
#[test]
fn quick_rows_do_not_depend_on_threads() {
    let survey = synthetic_survey(4, 138, 300, 1, &NoProgress);
    let objects = survey.objects();
    let opts = Preset::Quick.options();
    let run = |threads| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| analyze_many(&objects, &opts, &NoProgress).unwrap())
    };
    let one = run(1);
    assert_eq!(run(4), one);
    assert_eq!(run(2), one);
}

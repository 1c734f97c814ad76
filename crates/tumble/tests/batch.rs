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

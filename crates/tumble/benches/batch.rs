//! `tumble::batch::analyze_many` on the synthetic survey's 300-point objects, on one thread: the
//! issue's target is at least 50 objects per second per core. Criterion reports the rate
//! (`Throughput::Elements`, objects per second) for each preset; one rayon thread makes it the
//! rate of one core.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use tumble::batch::{Preset, analyze_many, synthetic_survey};
use tumble::progress::NoProgress;

/// Objects per measured call: the first of the survey (seed 1), tumblers and controls.
const QUICK_OBJECTS: usize = 40;
const SCREEN_OBJECTS: usize = 8;
const FULL_OBJECTS: usize = 2;

fn bench(c: &mut Criterion) {
    let survey = synthetic_survey(QUICK_OBJECTS, 0, 300, 1, &NoProgress);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("one-thread pool");
    let mut g = c.benchmark_group("batch_300_points_one_core");
    g.sample_size(10);
    for (preset, n) in [
        (Preset::Quick, QUICK_OBJECTS),
        (Preset::Screen, SCREEN_OBJECTS),
        (Preset::Full, FULL_OBJECTS),
    ] {
        let sub = tumble::batch::Objects::new(
            &survey.offsets[..=n],
            &survey.t_days[..survey.offsets[n]],
            &survey.mag[..survey.offsets[n]],
            Some(&survey.mag_err[..survey.offsets[n]]),
            None,
        )
        .expect("objects");
        let opts = preset.options();
        g.throughput(Throughput::Elements(n as u64));
        g.bench_function(preset.name(), |b| {
            b.iter(|| pool.install(|| analyze_many(&sub, &opts, &NoProgress).expect("rows")))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

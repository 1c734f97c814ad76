//! The whole analysis of the 'Oumuamua compilation (Fraser et al. 2018, H_r; 339 points over
//! 5.25 d): seed periodogram, one- and two-period searches with Levenberg-Marquardt, the readings
//! of the best pair in its bases (`interpret_bases`), and CLEAN of the corrected data. Target: under 5 s on 2 cores.
//! (`tumble analyze` adds reading the CSV, plots and the report.)

use criterion::{Criterion, criterion_group, criterion_main};
use tumble::fitting::{FitData, SearchOptions, analyze};
use tumble::interpretation::{InterpretOptions, interpret_bases};
use tumble::progress::NoProgress;
use tumble::spectra::{CleanOptions, clean};
use tumble::timeseries::TimeSeries;

fn load() -> Option<(Vec<f64>, Vec<f64>, Vec<f64>)> {
    let path = format!(
        "{}/../../../shared/real-data/oumuamua/fraser2018/fraser2018_suppl_table1.csv",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(path).ok()?;
    let (mut t, mut m, mut e) = (Vec::new(), Vec::new(), Vec::new());
    for line in text.lines().skip(1) {
        let c: Vec<&str> = line.split(',').collect();
        t.push(c[0].parse().ok()?);
        m.push(c[5].parse().ok()?);
        e.push(c[6].parse().ok()?);
    }
    Some((t, m, e))
}

fn whole(t: &[f64], m: &[f64], e: &[f64]) -> usize {
    let data = FitData::new(t, m, Some(e)).expect("valid data");
    let a = analyze(&data, &SearchOptions::default(), &NoProgress).expect("analysis");
    let two = a.two.as_ref().expect("a two-period fit");
    let terms: Vec<(i32, i32)> = two.significant_terms().iter().map(|t| (t.j, t.k)).collect();
    let readings = interpret_bases(
        two.freqs_cpd[0],
        two.freqs_cpd[1],
        &terms,
        a.fmin_cpd,
        &InterpretOptions::default(),
    )
    .expect("readings");
    let t0 = t[0];
    let series = TimeSeries::new(
        t.iter().map(|x| x - t0).collect(),
        two.corrected_mag(&data),
        Some(e.to_vec()),
    )
    .expect("series");
    let cl = clean(
        &series,
        &CleanOptions {
            fmax_cpd: 48.0,
            ..CleanOptions::default()
        },
        &NoProgress,
    )
    .expect("clean");
    readings.len() + cl.components.len() + a.candidates.len()
}

fn bench(c: &mut Criterion) {
    let Some((t, m, e)) = load() else {
        eprintln!("skipped: ../shared/real-data is absent");
        return;
    };
    let mut g = c.benchmark_group("analyze_oumuamua");
    g.sample_size(10);
    g.bench_function("whole_analysis", |b| b.iter(|| whole(&t, &m, &e)));
    let data = FitData::new(&t, &m, Some(&e)).expect("valid data");
    g.bench_function("search_only", |b| {
        b.iter(|| analyze(&data, &SearchOptions::default(), &NoProgress).expect("analysis"))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

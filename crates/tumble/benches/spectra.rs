//! Spectra on the benchmark data (`../shared/bench-data/`, the grid: f = 0.01 + k df,
//! df = 0.1/T, up to 20 c/d): exact dirty spectrum, spectral window, the fast path at 1e-6, and
//! CLEAN (window over 0..40 c/d included, 500 iterations) with direct and fast sums.
//!
//! Run with `cargo bench -p tumble --bench spectra`.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use tumble::progress::NoProgress;
use tumble::spectra::{CleanOptions, FreqGrid, SumMethod, clean, dirty_spectrum, spectral_window};

#[path = "support/bench_data.rs"]
mod bench_data;

fn bench(c: &mut Criterion) {
    for name in ["small", "large"] {
        let Some(s) = bench_data::load(name, false) else {
            eprintln!("SKIP: bench-data/{name}.csv not found");
            continue;
        };
        let grid = FreqGrid::from_range(0.01, 20.0, 0.1 / s.span_days()).expect("grid");
        eprintln!("{name}: N = {}, Nf = {}", s.len(), grid.n());
        let fast = SumMethod::Fast { rel_tol: 1e-6 };
        let mut g = c.benchmark_group(format!("spectra/{name}"));
        g.sample_size(10);
        g.bench_function("dirty_direct", |b| {
            b.iter(|| dirty_spectrum(black_box(&s), &grid, SumMethod::Direct).unwrap())
        });
        g.bench_function("window_direct", |b| {
            b.iter(|| spectral_window(black_box(&s), &grid, SumMethod::Direct).unwrap())
        });
        g.bench_function("dirty_fast_1e-6", |b| {
            b.iter(|| dirty_spectrum(black_box(&s), &grid, fast).unwrap())
        });
        g.bench_function("window_fast_1e-6", |b| {
            b.iter(|| spectral_window(black_box(&s), &grid, fast).unwrap())
        });
        let opts = CleanOptions {
            fmax_cpd: 20.0,
            oversampling: 10.0,
            max_iterations: 500,
            ..CleanOptions::default()
        };
        g.bench_function("clean_direct_500", |b| {
            b.iter(|| clean(black_box(&s), &opts, &NoProgress).unwrap())
        });
        let opts_fast = CleanOptions {
            method: fast,
            ..opts
        };
        g.bench_function("clean_fast_1e-6_500", |b| {
            b.iter(|| clean(black_box(&s), &opts_fast, &NoProgress).unwrap())
        });
        g.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);

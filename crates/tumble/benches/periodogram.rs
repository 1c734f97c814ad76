//! Lomb-Scargle on the benchmark data (`../shared/bench-data/`, the grid: f = 0.01 + k df,
//! df = 0.1/T, up to 20 c/d; Nf 5863 for `small`, 23871 for `large`): the exact direct sums and the
//! fast path at rel_tol 1e-6, default options (floating mean, weights 1/err^2, standard power).
//!
//! Run with `cargo bench -p tumble --bench periodogram`; `scripts/bench_periodograms.py` runs it
//! beside astropy and nifty-ls and reads criterion's medians from `target/criterion/`.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use tumble::spectra::{FreqGrid, LombScargleOptions, LsMethod, lomb_scargle};

#[path = "support/bench_data.rs"]
mod bench_data;

fn bench(c: &mut Criterion) {
    for name in ["small", "large"] {
        let Some(s) = bench_data::load(name, true) else {
            eprintln!("SKIP: bench-data/{name}.csv not found");
            continue;
        };
        let grid = FreqGrid::from_range(0.01, 20.0, 0.1 / s.span_days()).expect("grid");
        eprintln!("{name}: N = {}, Nf = {}", s.len(), grid.n());
        let direct = LombScargleOptions::default();
        let fast = LombScargleOptions {
            method: LsMethod::Fast { rel_tol: 1e-6 },
            ..direct
        };
        let mut g = c.benchmark_group(format!("periodogram/{name}"));
        g.sample_size(if name == "large" { 20 } else { 50 });
        g.bench_function("ls_direct", |b| {
            b.iter(|| lomb_scargle(black_box(&s), &grid, &direct).unwrap())
        });
        g.bench_function("ls_fast_1e-6", |b| {
            b.iter(|| lomb_scargle(black_box(&s), &grid, &fast).unwrap())
        });
        g.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);

//! Per-call cost of the Jacobi functions and the continuous-amplitude integrals.
//!
//! Run with `cargo bench -p tumble --bench elliptic`.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use tumble::elliptic::Jacobi;

/// Arguments spread over [0, 8K) so that every quadrant and the reflections are exercised.
fn arguments(jac: &Jacobi) -> Vec<f64> {
    let k = jac.quarter_period();
    (0..256)
        .map(|i| (i as f64 + 0.37) * 8.0 * k / 256.0)
        .collect()
}

fn bench(c: &mut Criterion) {
    for (label, jac) in [
        ("m=0.5", Jacobi::new(0.5).unwrap()),
        ("mc=1e-12", Jacobi::from_mc(1e-12).unwrap()),
    ] {
        let us = arguments(&jac);
        let n = -2.5;
        let pin = jac.complete_pi(n).unwrap();
        let mut g = c.benchmark_group(format!("elliptic/{label}"));
        g.throughput(criterion::Throughput::Elements(us.len() as u64));
        g.bench_function("sn_cn_dn", |b| {
            b.iter(|| {
                let mut acc = 0.0;
                for &u in &us {
                    let f = jac.sn_cn_dn(black_box(u));
                    acc += f.sn + f.cn + f.dn;
                }
                acc
            })
        });
        g.bench_function("am", |b| {
            b.iter(|| us.iter().map(|&u| jac.am(black_box(u))).sum::<f64>())
        });
        g.bench_function("pi_am", |b| {
            b.iter(|| {
                us.iter()
                    .map(|&u| jac.pi_am(n, pin, black_box(u)))
                    .sum::<f64>()
            })
        });
        g.bench_function("e_am", |b| {
            b.iter(|| us.iter().map(|&u| jac.e_am(black_box(u))).sum::<f64>())
        });
        g.finish();
    }
    c.bench_function("elliptic/Jacobi::from_mc", |b| {
        b.iter(|| Jacobi::from_mc(black_box(1e-7)).unwrap())
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().measurement_time(std::time::Duration::from_secs(2)).warm_up_time(std::time::Duration::from_millis(500));
    targets = bench
}
criterion_main!(benches);

//! Per-call cost of `PhaseLaw::reflectance`, the inner loop of rendering.
//!
//! Run with `cargo bench -p tumble --bench scattering`. Facets are the lit and visible cells of a
//! latitude-longitude grid on a sphere at 20 deg phase, so the (mu0, mu) pairs (and the i <= e /
//! i >= e branches) are distributed as a renderer sees them.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use tumble::scattering::{HapkeParams, ScatteringLaw};

fn facets(alpha_rad: f64) -> Vec<(f64, f64)> {
    let (sun, obs) = ([alpha_rad.cos(), alpha_rad.sin(), 0.0], [1.0, 0.0, 0.0]);
    let mut out = Vec::new();
    for a in 0..128 {
        let lat = -1.5 + 3.0 * (a as f64 + 0.5) / 128.0;
        for b in 0..256 {
            let lon = std::f64::consts::TAU * (b as f64 + 0.5) / 256.0;
            let n = [lat.cos() * lon.cos(), lat.cos() * lon.sin(), lat.sin()];
            let dot = |v: [f64; 3]| n[0] * v[0] + n[1] * v[1] + n[2] * v[2];
            let (mu0, mu) = (dot(sun), dot(obs));
            if mu0 > 0.0 && mu > 0.0 {
                out.push((mu0, mu));
            }
        }
    }
    out
}

fn bench(c: &mut Criterion) {
    let alpha = 20f64.to_radians();
    let pairs = facets(alpha);
    let mut g = c.benchmark_group("scattering/reflectance");
    g.throughput(Throughput::Elements(pairs.len() as u64));
    for (label, law) in [
        ("lambert", ScatteringLaw::Lambert { albedo: 0.1 }),
        ("lommel_seeliger", ScatteringLaw::LommelSeeliger { w: 0.1 }),
        (
            "hapke_c_smooth",
            ScatteringLaw::Hapke(HapkeParams {
                theta_bar_rad: 0.0,
                ..HapkeParams::c_type()
            }),
        ),
        ("hapke_c_type", ScatteringLaw::Hapke(HapkeParams::c_type())),
    ] {
        let at = law.at_phase(alpha);
        g.bench_function(label, |b| {
            b.iter(|| {
                let at = black_box(&at);
                pairs
                    .iter()
                    .map(|&(mu0, mu)| mu * at.reflectance(mu0, mu))
                    .sum::<f64>()
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

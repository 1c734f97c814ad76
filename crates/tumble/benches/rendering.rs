//! Rendering throughput in facet-evaluations per second (criterion's elements/s), Lambert,
//! Lommel-Seeliger and Hapke C-type, at 5,000 and 20,000 facets (ellipsoid resolutions 25 and 50:
//! 8 n^2 facets) and 8,640 times (30 days at 5 minutes), LAM case 1 of the paper at 2 deg phase.
//! The numpy reference of the same Lambert sum is `benches/lambert_numpy.py`; run both in one
//! session for the side-by-side numbers (see the script's docstring).

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;
use tumble::dynamics::{Body, Mode, SpinState};
use tumble::geometry::Geometry;
use tumble::progress::NoProgress;
use tumble::rendering::{RenderPath, Scene, even_times, render};
use tumble::scattering::{HapkeParams, ScatteringLaw};
use tumble::shapes::Mesh;

fn bench_rendering(c: &mut Criterion) {
    let body = Body::from_semi_axes_km([6.0, 5.0, 3.0]).expect("body");
    let state = SpinState::from_periods_l(&body, Mode::Lam, 0.171, 0.493).expect("state");
    let geometry = Geometry::from_angles(1.5, 2f64.to_radians(), 0.3).expect("geometry");
    let times = even_times(0.0, 30.0 - 5.0 / 1440.0, 5.0 / 1440.0);
    assert_eq!(times.len(), 8640);
    let mut g = c.benchmark_group("render_8640_times");
    g.sample_size(10)
        .measurement_time(Duration::from_secs(8))
        .warm_up_time(Duration::from_secs(1));
    for resolution in [25usize, 50] {
        let mesh = Mesh::ellipsoid([6.0, 5.0, 3.0], resolution).expect("mesh");
        let laws = [
            ("lambert", ScatteringLaw::Lambert { albedo: 0.1 }),
            ("lommel_seeliger", ScatteringLaw::LommelSeeliger { w: 0.1 }),
            ("hapke_c", ScatteringLaw::Hapke(HapkeParams::c_type())),
        ];
        for (name, law) in &laws {
            for path in [RenderPath::Fast, RenderPath::Exact] {
                // The slow route renders a tenth of the times (throughput is per evaluation).
                let slow = path == RenderPath::Exact;
                let ts = if slow { &times[..864] } else { &times[..] };
                g.throughput(Throughput::Elements((mesh.len() * ts.len()) as u64));
                let scene = Scene {
                    mesh: &mesh,
                    state: &state,
                    geometry: &geometry,
                    law,
                };
                g.bench_function(format!("{name}/{path:?}/{}_facets", mesh.len()), |b| {
                    b.iter(|| black_box(render(&scene, ts, path, &NoProgress).expect("render")))
                });
            }
        }
    }
    g.finish();
}

criterion_group!(benches, bench_rendering);
criterion_main!(benches);

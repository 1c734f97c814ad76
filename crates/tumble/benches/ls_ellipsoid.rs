//! Cost per model point of the closed-form Lommel-Seeliger ellipsoid against the facet render.
//!
//! - `ls_lightcurve_8640_times`: whole lightcurves (attitude, geometry, flux, magnitudes; both
//!   parallel over times) of LAM case 1 of the paper (6 x 5 x 3 km) at 35 deg phase, 8,640 times
//!   (30 days at 5 minutes): `render_ls_ellipsoid` against `render` on the fast path at 512,
//!   5,000, 20,000 and 80,000 facets (ellipsoid resolutions 8, 25, 50, 100: 8 n^2 facets).
//! - `ls_kernel`: the closed form alone on precomputed body-frame directions (one thread):
//!   `ls_integral_km2`, `ls_integral_and_gradient`, and the attitude-plus-geometry step that a
//!   lightcurve adds per time.
//!
//! Throughput is in model points (times) per second.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;
use tumble::dynamics::{Body, Mode, SpinState};
use tumble::geometry::Geometry;
use tumble::ls_ellipsoid::{ls_integral_and_gradient, ls_integral_km2, render_ls_ellipsoid};
use tumble::progress::NoProgress;
use tumble::rendering::{RenderPath, Scene, even_times, render};
use tumble::scattering::ScatteringLaw;
use tumble::shapes::Mesh;

const AXES_KM: [f64; 3] = [6.0, 5.0, 3.0];
const W: f64 = 0.3;

fn setup() -> (SpinState, Geometry, Vec<f64>) {
    let body = Body::from_semi_axes_km(AXES_KM).expect("body");
    let state = SpinState::from_periods_l(&body, Mode::Lam, 0.171, 0.493).expect("state");
    let geometry = Geometry::from_angles(1.1, 35f64.to_radians(), 0.4).expect("geometry");
    let times = even_times(0.0, 30.0 - 5.0 / 1440.0, 5.0 / 1440.0);
    assert_eq!(times.len(), 8640);
    (state, geometry, times)
}

fn bench_lightcurves(c: &mut Criterion) {
    let (state, geometry, times) = setup();
    let mut g = c.benchmark_group("ls_lightcurve_8640_times");
    g.sample_size(10)
        .measurement_time(Duration::from_secs(4))
        .warm_up_time(Duration::from_secs(1))
        .throughput(Throughput::Elements(times.len() as u64));
    g.bench_function("closed_form", |b| {
        b.iter(|| {
            black_box(render_ls_ellipsoid(AXES_KM, W, &state, &geometry, &times).expect("closed"))
        })
    });
    let law = ScatteringLaw::LommelSeeliger { w: W };
    for resolution in [8usize, 25, 50, 100] {
        let mesh = Mesh::ellipsoid(AXES_KM, resolution).expect("mesh");
        let scene = Scene {
            mesh: &mesh,
            state: &state,
            geometry: &geometry,
            law: &law,
        };
        g.bench_function(format!("render_fast/{}_facets", mesh.len()), |b| {
            b.iter(|| {
                black_box(render(&scene, &times, RenderPath::Fast, &NoProgress).expect("render"))
            })
        });
    }
    g.finish();
}

fn bench_kernel(c: &mut Criterion) {
    let (state, geometry, times) = setup();
    let frames: Vec<([f64; 3], [f64; 3])> = times
        .iter()
        .map(|&t| {
            let d = geometry.at(t).expect("geometry");
            let att = state.attitude(d.emission_time_days);
            (
                att.inertial_to_body(d.sun),
                att.inertial_to_body(d.observer),
            )
        })
        .collect();
    let mut g = c.benchmark_group("ls_kernel");
    g.sample_size(20)
        .measurement_time(Duration::from_secs(3))
        .warm_up_time(Duration::from_secs(1))
        .throughput(Throughput::Elements(frames.len() as u64));
    g.bench_function("integral", |b| {
        b.iter(|| {
            frames
                .iter()
                .map(|&(s, o)| ls_integral_km2(black_box(AXES_KM), s, o))
                .sum::<f64>()
        })
    });
    g.bench_function("integral_and_gradient", |b| {
        b.iter(|| {
            frames
                .iter()
                .map(|&(s, o)| ls_integral_and_gradient(black_box(AXES_KM), s, o).d_sun_body_km2[0])
                .sum::<f64>()
        })
    });
    g.bench_function("attitude_and_geometry", |b| {
        b.iter(|| {
            times
                .iter()
                .map(|&t| {
                    let d = geometry.at(black_box(t)).expect("geometry");
                    state.attitude(d.emission_time_days).inertial_to_body(d.sun)[0]
                })
                .sum::<f64>()
        })
    });
    g.finish();
}

criterion_group!(benches, bench_lightcurves, bench_kernel);
criterion_main!(benches);

//! Dynamics benchmarks: the closed form against numerical integration for the same lightcurve.
//!
//! Case: LAM case 1 of the paper (semi-axes 6, 5, 3 km, P_phi_L = 0.171 d, P_psi_L = 0.493 d),
//! a 30-day lightcurve at 5-minute cadence = 8640 attitudes.
//!
//! Groups (read the ratios off one group):
//! - `attitude_30d_5min/*`: the 8640 attitudes by `attitude(t)` in a loop, by `attitude_batch`, by
//!   a fixed-step RK4 and by adaptive Dop853 (rtol = atol = 1e-12) on Euler's equations plus
//!   `dR/dt = R hat(W)`, both integrators producing the same 8640 samples. Per-evaluation time of
//!   the closed form = reported time / 8640 (criterion also prints elements/s).
//! - `inverse_problem/from_periods_l+periods`: solving case 1 from its periods, plus `periods()`.
//!
//! Before timing, the max attitude error of each integrator against the closed form is printed
//! (max element of R difference ~ rad), to show that both meet the 1e-8 target.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;
use tumble::dynamics::{Body, Mode, SpinState};

#[allow(dead_code)] // shared with the tests; the bench uses the integrator subset
#[path = "../tests/support/ode.rs"]
mod ode;

/// 30 days at 5-minute cadence.
const N_SAMPLES: usize = 8640;
const CADENCE_DAYS: f64 = 5.0 / 1440.0;

/// RK4 substeps per 5-minute sample, i.e. h = 300 s / 32 = 9.375 s: the largest power-of-two step
/// whose max attitude error over the 30 days stays below 1e-8. Determined once (case 1, max element
/// of R_rk4 - R_closed_form): h = 75 s 3.3e-5, 37.5 s 2.0e-6, 18.75 s 1.3e-7, 9.375 s 7.9e-9,
/// 4.69 s 5.2e-10 (clean 4th order, x16 per halving). Dop853 at 1e-12: 6.4e-10.
const RK4_SUBSTEPS: usize = 32;

fn case1_body() -> Body {
    Body::from_semi_axes_km([6.0, 5.0, 3.0]).expect("body")
}

fn case1() -> SpinState {
    SpinState::from_periods_l(&case1_body(), Mode::Lam, 0.171, 0.493).expect("case 1")
}

fn times() -> Vec<f64> {
    (0..N_SAMPLES).map(|k| k as f64 * CADENCE_DAYS).collect()
}

fn initial(state: &SpinState) -> (ode::TorqueFree, ode::State) {
    let sys = ode::TorqueFree {
        moments: case1_body().moments_km2(),
    };
    let y0 = ode::pack(
        state.omega_body_rad_per_day(0.0),
        &state.attitude(0.0).matrix,
    );
    (sys, y0)
}

/// Fixed-step classical RK4, one sample every `substeps` steps.
fn rk4_samples(sys: &ode::TorqueFree, y0: ode::State, substeps: usize) -> Vec<ode::Mat3> {
    let h = CADENCE_DAYS / substeps as f64;
    let mut y = y0;
    let mut out = Vec::with_capacity(N_SAMPLES);
    let (mut k1, mut k2, mut k3, mut k4) = (
        ode::State::zeros(),
        ode::State::zeros(),
        ode::State::zeros(),
        ode::State::zeros(),
    );
    out.push(ode::matrix_of(&y));
    for _ in 1..N_SAMPLES {
        for _ in 0..substeps {
            sys.rhs(&y, &mut k1);
            sys.rhs(&(y + k1 * (0.5 * h)), &mut k2);
            sys.rhs(&(y + k2 * (0.5 * h)), &mut k3);
            sys.rhs(&(y + k3 * h), &mut k4);
            y += (k1 + (k2 + k3) * 2.0 + k4) * (h / 6.0);
        }
        out.push(ode::matrix_of(&y));
    }
    out
}

/// Adaptive Dop853 at rtol = atol = 1e-12 with dense output at the 8640 sample times.
fn dop853_samples(sys: &ode::TorqueFree, y0: ode::State) -> Vec<ode::Mat3> {
    let t_end = (N_SAMPLES - 1) as f64 * CADENCE_DAYS;
    let traj = ode::integrate(*sys, y0, t_end, CADENCE_DAYS);
    traj.y.iter().map(ode::matrix_of).collect()
}

fn max_err(state: &SpinState, t: &[f64], mats: &[ode::Mat3]) -> f64 {
    let mut e: f64 = 0.0;
    for (k, m) in mats.iter().enumerate() {
        let r = state.attitude(t[k]).matrix;
        for i in 0..3 {
            for j in 0..3 {
                e = e.max((r[i][j] - m[i][j]).abs());
            }
        }
    }
    e
}

/// Print the accuracy of both integrators against the closed form (not timed).
fn accuracy_report(state: &SpinState, t: &[f64]) {
    let (sys, y0) = initial(state);
    let d = dop853_samples(&sys, y0);
    assert_eq!(d.len(), N_SAMPLES, "Dop853 dense output count");
    eprintln!(
        "accuracy over 30 d vs closed form: dop853(1e-12) max |dR| = {:.2e}",
        max_err(state, t, &d)
    );
    for n in [RK4_SUBSTEPS / 2, RK4_SUBSTEPS] {
        let r = rk4_samples(&sys, y0, n);
        eprintln!(
            "accuracy over 30 d vs closed form: rk4 h = {:.3} s max |dR| = {:.2e}",
            300.0 / n as f64,
            max_err(state, t, &r)
        );
    }
}

fn bench_attitude(c: &mut Criterion) {
    let state = case1();
    let t = times();
    accuracy_report(&state, &t);
    let (sys, y0) = initial(&state);

    let mut g = c.benchmark_group("attitude_30d_5min");
    g.throughput(Throughput::Elements(N_SAMPLES as u64));
    g.sample_size(10);
    g.warm_up_time(Duration::from_secs(1));
    g.measurement_time(Duration::from_secs(5));
    g.bench_function("closed_form_attitude_loop", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for &ti in &t {
                acc += state.attitude(black_box(ti)).matrix[2][2];
            }
            acc
        })
    });
    g.bench_function("closed_form_attitude_batch", |b| {
        b.iter(|| state.attitude_batch(black_box(&t)))
    });
    g.bench_function("dop853_rtol1e-12", |b| {
        b.iter(|| dop853_samples(&sys, black_box(y0)))
    });
    g.bench_function(
        format!("rk4_fixed_h{:.2}s", 300.0 / RK4_SUBSTEPS as f64),
        |b| b.iter(|| rk4_samples(&sys, black_box(y0), RK4_SUBSTEPS)),
    );
    g.finish();
}

fn bench_inverse(c: &mut Criterion) {
    let body = case1_body();
    let mut g = c.benchmark_group("inverse_problem");
    g.bench_function("from_periods_l+periods", |b| {
        b.iter(|| {
            SpinState::from_periods_l(
                black_box(&body),
                Mode::Lam,
                black_box(0.171),
                black_box(0.493),
            )
            .expect("case 1")
            .periods()
        })
    });
    g.finish();
}

criterion_group!(benches, bench_attitude, bench_inverse);
criterion_main!(benches);

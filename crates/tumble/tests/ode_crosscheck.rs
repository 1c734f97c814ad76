//! Cross-check of the closed-form torque-free solution against an independent numerical reference.
//!
//! For each state, Euler's equations and `dR/dt = R hat(W)` are integrated with Dop853
//! (`tests/support/ode.rs`) from `W(0)` and `R(0)` of the state: that is the only input taken from
//! the code under test. Body rates, the attitude matrix, Euler angles and rates in both
//! conventions and the component periods (measured from the integrated trajectory) are then
//! compared with the library at every dense sample over at least `N_PSI_PERIODS` periods P_psi.
//!
//! The default tests run a few representative states; `ode_crosscheck_full_grid` (ignored, run with
//! `--ignored`) runs five shapes x both modes x x in [0.02, 0.98] plus more random `from_omega`
//! states. Run with `--nocapture` to see the error tables.

mod support;

use rand::{RngExt, SeedableRng};
use std::f64::consts::PI;
use support::ode::{self, Conv, Mat3, TorqueFree, Trajectory};
use tumble::dynamics::{Body, Convention, Mode, SpinState};

// ---------------------------------------------------------------------------------------------
// Tolerances. The reference runs Dop853 at rtol = atol = INTEGRATOR_TOL = 1e-12; over 20 P_psi it
// takes ~100 steps per P_psi, i.e. ~2e3 steps. Its error is dominated by a phase drift that grows
// linearly in time; the self checks below measure it at ~1e-10 in R after 20 periods (axisymmetric
// closed form) and ~1e-14 in the invariants. Each tolerance leaves >= 10x margin above that.
// ---------------------------------------------------------------------------------------------

/// Every reference run spans at least this many whole P_psi.
const N_PSI_PERIODS: usize = 20;

/// Body rates, max component error relative to |W|: W follows Euler's equations alone, whose
/// phase error after ~2e3 steps at tol 1e-12 is <~ 2e3 * 1e-12 * O(1) = 2e-9 in the worst linear
/// accumulation, ~1e-11 in practice.
const OMEGA_REL_TOL: f64 = 1e-9;

/// Attitude matrix, absolute per element: the phase error of W times the angle travelled
/// (~2 pi * 20 * (1 + P_psi/P_phi) <~ 1e3 rad) at ~1e-12 per rad, plus R's own kinematic error.
const MATRIX_TOL: f64 = 1e-8;

/// Euler angles, rad: O(1) functions of the elements of R, so the same budget as MATRIX_TOL where
/// the extraction is well conditioned (sin theta >= SIN_THETA_WELL_CONDITIONED).
const ANGLE_TOL: f64 = 1e-8;

/// phi and psi (and phidot, psidot) come from R with condition number 1/sin(theta) (they are
/// individually undefined at theta = 0, CONVENTIONS "Pitfalls"). Below this sin(theta) their
/// tolerance grows as SIN_THETA_WELL_CONDITIONED / sin(theta); no other quantity is relaxed.
const SIN_THETA_WELL_CONDITIONED: f64 = 0.1;

/// Below this sin(theta), phi and psi are skipped (only their sum is defined); counted and printed.
const SIN_THETA_SKIP: f64 = 1e-6;

/// Euler rates, error relative to M/I_l (the upper bound of phidot in both conventions): rates
/// combine W (OMEGA_REL_TOL) with the angles (ANGLE_TOL), so the larger of the two.
const EULER_RATE_REL_TOL: f64 = 1e-8;

/// Periods, relative: crossing times carry the reference's phase error (~1e-10 of a period) and
/// are divided by >= 20 periods; 1e-9 is the brief's target and ~100x above that.
const PERIOD_REL_TOL: f64 = 1e-9;

/// W(0) of a `from_omega` state against the input: elliptic inversion and Jacobi functions cost
/// O(10) ulp each, amplified near the turning points of sn/cn; 1e-12 is ~5000 ulp.
const OMEGA0_REL_TOL: f64 = 1e-12;

/// R(0) orthonormality and Z along M at t = 0: a closed form evaluated once, O(10) ulp.
const INITIAL_FRAME_TOL: f64 = 1e-13;

/// Self check of the reference: relative drift of 2E and |M| (Dop853 conserves them to ~1e-14;
/// the brief's bound).
const INVARIANT_REL_TOL: f64 = 1e-11;
/// Self check: R^T R - 1 after 20 periods (measured ~5e-11; errors in R are not projected).
const ORTHONORMALITY_TOL: f64 = 1e-9;

// ---------------------------------------------------------------------------------------------
// Error bookkeeping: the worst sample per quantity, with its details for the report.
// ---------------------------------------------------------------------------------------------

#[derive(Clone, Copy, Debug)]
struct Worst {
    ratio: f64,
    err: f64,
    tol: f64,
    t: f64,
    expected: f64,
    got: f64,
}

#[derive(Default)]
struct Errors {
    entries: Vec<(&'static str, Worst, String)>,
    skipped: usize,
}

impl Errors {
    /// Record one comparison; keeps the sample with the largest err/tol per quantity.
    #[allow(clippy::too_many_arguments)]
    fn record(
        &mut self,
        label: &str,
        name: &'static str,
        err: f64,
        tol: f64,
        t: f64,
        expected: f64,
        got: f64,
    ) {
        // NaN must never pass: it becomes an infinite ratio.
        let ratio = if err.is_nan() {
            f64::INFINITY
        } else {
            err / tol
        };
        let w = Worst {
            ratio,
            err,
            tol,
            t,
            expected,
            got,
        };
        match self.entries.iter_mut().find(|(n, _, _)| *n == name) {
            Some((_, old, l)) => {
                if ratio > old.ratio {
                    *old = w;
                    *l = label.to_string();
                }
            }
            None => self.entries.push((name, w, label.to_string())),
        }
    }

    fn merge(&mut self, other: &Errors) {
        for (name, w, label) in &other.entries {
            self.record(label, name, w.err, w.tol, w.t, w.expected, w.got);
        }
        self.skipped += other.skipped;
    }

    fn worst(&self) -> Option<&(&'static str, Worst, String)> {
        self.entries
            .iter()
            .max_by(|a, b| a.1.ratio.total_cmp(&b.1.ratio))
    }

    fn failures(&self) -> Vec<String> {
        self.entries
            .iter()
            .filter(|(_, w, _)| w.ratio.is_nan() || w.ratio > 1.0)
            .map(|(name, w, label)| {
                format!(
                    "{label}: {name} at t = {:.9} d: expected {:.15e}, got {:.15e}, err {:.3e} > tol {:.3e}",
                    w.t, w.expected, w.got, w.err, w.tol
                )
            })
            .collect()
    }

    fn print_table(&self, title: &str) {
        println!(
            "---- {title}: max error per quantity (skipped phi/psi samples: {})",
            self.skipped
        );
        for (name, w, label) in &self.entries {
            println!(
                "  {name:<22} max err {:>10.3e}  tol {:>9.2e}  ({:>6.3} of tol)  at t = {:.4} d in {label}",
                w.err, w.tol, w.ratio, w.t
            );
        }
    }
}

// ---------------------------------------------------------------------------------------------
// States
// ---------------------------------------------------------------------------------------------

const SHAPES: [(&str, [f64; 3]); 5] = [
    ("6x5x3", [6.0, 5.0, 3.0]),
    ("6x3.5x3", [6.0, 3.5, 3.0]),
    ("3x2x1", [3.0, 2.0, 1.0]),
    ("5x4.9x2 near-oblate", [5.0, 4.9, 2.0]),
    ("6x2.1x2 near-prolate", [6.0, 2.1, 2.0]),
];

/// x of the full grid: the brief's 0.02..0.98 plus 0.001 and 0.999. Closer to the separatrix
/// (x = 0.99999) the reference itself is not converged: the passage near the unstable
/// intermediate axis amplifies its error, and runs at tol 1e-12 and 1e-14 differ by ~2e-7 rad.
const X_GRID: [f64; 9] = [0.001, 0.02, 0.1, 0.25, 0.5, 0.75, 0.9, 0.98, 0.999];

/// Angular scale of the test states: M = m2e * OMEGA_SCALE (a ~6 h rotation).
const OMEGA_SCALE: f64 = 2.0 * PI / 0.25;

fn body(semi_axes: [f64; 3]) -> Body {
    Body::from_semi_axes_km(semi_axes).expect("valid body")
}

/// x of docs/CONVENTIONS.md from the moments and m2e (computed here, not by the library).
fn x_of(moments: [f64; 3], m2e: f64) -> (Mode, f64) {
    let [il, ii, is] = moments;
    if m2e < ii {
        (Mode::Lam, (m2e - il) / (ii - il))
    } else {
        (Mode::Sam, (is - m2e) / (is - ii))
    }
}

fn state_at_x(body: &Body, mode: Mode, x: f64) -> SpinState {
    let [il, ii, is] = body.moments_km2();
    let m2e = match mode {
        Mode::Lam => il + x * (ii - il),
        Mode::Sam => is - x * (is - ii),
    };
    let energy = 0.5 * m2e * OMEGA_SCALE * OMEGA_SCALE;
    let state = SpinState::from_m2e(body, m2e, energy).expect("valid state");
    assert_eq!(state.mode(), mode, "mode of m2e = {m2e} (x = {x})");
    state
}

fn to_convention(c: Conv) -> Convention {
    match c {
        Conv::S => Convention::S,
        Conv::L => Convention::L,
    }
}

fn mat_err(a: &Mat3, b: &Mat3) -> (f64, f64, f64) {
    let mut worst = (0.0, 0.0, 0.0);
    for i in 0..3 {
        for j in 0..3 {
            let e = (a[i][j] - b[i][j]).abs();
            if e > worst.0 || e.is_nan() {
                worst = (e, a[i][j], b[i][j]);
            }
        }
    }
    worst
}

/// Integrate the reference from `w0` and the state's own R(0), over >= N_PSI_PERIODS P_psi.
fn reference(
    body: &Body,
    state: &SpinState,
    w0: [f64; 3],
    errors: &mut Errors,
    label: &str,
) -> Trajectory {
    let sys = TorqueFree {
        moments: body.moments_km2(),
    };
    let r0 = state.attitude(0.0).matrix;
    // The reference is only meaningful if R(0) is a rotation with Z along M.
    errors.record(
        label,
        "R(0) orthonormal",
        ode::orthonormality_defect(&r0),
        INITIAL_FRAME_TOL,
        0.0,
        0.0,
        ode::orthonormality_defect(&r0),
    );
    let m_in = sys.momentum_inertial(&ode::pack(w0, &r0));
    let m = sys.momentum(w0);
    let off_z = (m_in[0].hypot(m_in[1]) / m).max((m_in[2] / m - 1.0).abs());
    errors.record(
        label,
        "R(0) Z along M",
        off_z,
        INITIAL_FRAME_TOL,
        0.0,
        1.0,
        m_in[2] / m,
    );
    // N + 1 upward W_i crossings bracket >= N whole periods (t = 0 itself is not counted).
    ode::integrate_crossings(
        sys,
        ode::pack(w0, &r0),
        N_PSI_PERIODS + 1,
        ode::default_dx(&sys, w0),
    )
}

/// Compare one state with its reference at every sample; returns the worst errors.
fn crosscheck(label: &str, body: &Body, state: &SpinState, w0: [f64; 3]) -> Errors {
    let mut e = Errors::default();
    let traj = reference(body, state, w0, &mut e, label);
    let moments = body.moments_km2();
    let sys = TorqueFree { moments };
    let phidot_scale = sys.momentum(w0) / moments[0];

    // Body rates, attitude (single, batch, quaternion).
    let batch = state.attitude_batch(&traj.t);
    assert_eq!(batch.len(), traj.t.len(), "attitude_batch length");
    for (k, &t) in traj.t.iter().enumerate() {
        let w_ref = traj.omega(k);
        let w = state.omega_body_rad_per_day(t);
        let wn = (w_ref[0].powi(2) + w_ref[1].powi(2) + w_ref[2].powi(2)).sqrt();
        for j in 0..3 {
            e.record(
                label,
                "W body",
                (w[j] - w_ref[j]).abs() / wn,
                OMEGA_REL_TOL,
                t,
                w_ref[j],
                w[j],
            );
        }
        let r_ref = traj.matrix(k);
        let att = state.attitude(t);
        let (err, ex, got) = mat_err(&r_ref, &att.matrix);
        e.record(label, "R", err, MATRIX_TOL, t, ex, got);
        let (err, ex, got) = mat_err(&r_ref, &batch[k].matrix);
        e.record(label, "R (attitude_batch)", err, MATRIX_TOL, t, ex, got);
        let q = att.quaternion();
        let (err, ex, got) = mat_err(&r_ref, &support::quat_to_matrix(q));
        e.record(label, "R from quaternion", err, MATRIX_TOL, t, ex, got);
        e.record(
            label,
            "quaternion w >= 0",
            (-q[0]).max(0.0),
            f64::MIN_POSITIVE,
            t,
            0.0,
            q[0],
        );
    }

    // Euler angles and rates in both conventions.
    for conv in [Conv::S, Conv::L] {
        let c = to_convention(conv);
        let (n_phi, n_theta, n_psi, n_phid, n_thd, n_psid) = match conv {
            Conv::S => (
                "phi_S",
                "theta_S",
                "psi_S",
                "phidot_S",
                "thetadot_S",
                "psidot_S",
            ),
            Conv::L => (
                "phi_L",
                "theta_L",
                "psi_L",
                "phidot_L",
                "thetadot_L",
                "psidot_L",
            ),
        };
        let ang = traj.angles(conv);
        let rates = traj.rates(conv);
        // phi is continuous in both; they may differ by a constant 2 pi j fixed at t = 0.
        let phi0 = state.euler_angles(traj.t[0], c).phi_rad;
        let turns = 2.0 * PI * ((phi0 - ang[0][0]) / (2.0 * PI)).round();
        for (k, &t) in traj.t.iter().enumerate() {
            let a = state.euler_angles(t, c);
            let [phi_r, th_r, psi_r] = ang[k];
            let sin_th = th_r.sin();
            let relax = (SIN_THETA_WELL_CONDITIONED / sin_th).max(1.0);
            e.record(
                label,
                n_theta,
                (a.theta_rad - th_r).abs(),
                ANGLE_TOL,
                t,
                th_r,
                a.theta_rad,
            );
            let in_range = (0.0..=PI).contains(&a.theta_rad) && a.psi_rad > -PI && a.psi_rad <= PI;
            e.record(
                label,
                "theta/psi range",
                if in_range { 0.0 } else { 1.0 },
                0.5,
                t,
                0.0,
                a.psi_rad,
            );
            if sin_th < SIN_THETA_SKIP {
                e.skipped += 1;
            } else {
                e.record(
                    label,
                    n_phi,
                    (a.phi_rad - turns - phi_r).abs(),
                    ANGLE_TOL * relax,
                    t,
                    phi_r + turns,
                    a.phi_rad,
                );
                e.record(
                    label,
                    n_psi,
                    ode::wrap_pi(a.psi_rad - psi_r).abs(),
                    ANGLE_TOL * relax,
                    t,
                    psi_r,
                    a.psi_rad,
                );
            }
            let r = state.euler_rates(t, c);
            let [pd, td, sd] = rates[k];
            let rate_tol = EULER_RATE_REL_TOL * phidot_scale;
            e.record(
                label,
                n_thd,
                (r.theta_dot_rad_per_day - td).abs(),
                rate_tol,
                t,
                td,
                r.theta_dot_rad_per_day,
            );
            if sin_th >= SIN_THETA_SKIP {
                e.record(
                    label,
                    n_phid,
                    (r.phi_dot_rad_per_day - pd).abs(),
                    rate_tol * relax,
                    t,
                    pd,
                    r.phi_dot_rad_per_day,
                );
                e.record(
                    label,
                    n_psid,
                    (r.psi_dot_rad_per_day - sd).abs(),
                    rate_tol * relax,
                    t,
                    sd,
                    r.psi_dot_rad_per_day,
                );
            }
        }
    }

    // Periods measured from the trajectory.
    let m = traj.measure_periods();
    assert!(
        m.n_psi_periods >= N_PSI_PERIODS,
        "only {} periods",
        m.n_psi_periods
    );
    let p = state.periods();
    let t_end = *traj.t.last().expect("samples");
    for (name, measured, got) in [
        ("P_psi", m.psi, p.psi_days),
        ("P_theta_S", m.theta_s, p.theta_s_days),
        ("P_theta_L", m.theta_l, p.theta_l_days),
        ("P_phi_S", m.phi_s, p.phi_s_days),
        ("P_phi_L", m.phi_l, p.phi_l_days),
    ] {
        e.record(
            label,
            name,
            (got / measured - 1.0).abs(),
            PERIOD_REL_TOL,
            t_end,
            measured,
            got,
        );
    }
    println!(
        "{label}: mode {} k2 {:.6} samples {} span {:.1} P_psi; worst {}",
        state.mode(),
        state.k2(),
        traj.t.len(),
        t_end / m.psi,
        e.worst()
            .map(|(n, w, _)| format!("{n} {:.2e} ({:.3} of tol)", w.err, w.ratio))
            .unwrap_or_default()
    );
    e
}

/// A state built with `from_m2e` must start on the documented branch with phi_S(0) = 0.
fn check_time_origin(label: &str, state: &SpinState, e: &mut Errors) {
    let w = state.omega_body_rad_per_day(0.0);
    let wn = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
    e.record(
        label,
        "W_i(0) = 0",
        (w[1] / wn).abs(),
        INITIAL_FRAME_TOL,
        0.0,
        0.0,
        w[1],
    );
    let lead = match state.mode() {
        Mode::Lam => w[0],
        Mode::Sam => w[2],
    };
    e.record(
        label,
        "W_l|W_s(0) > 0",
        if lead > 0.0 { 0.0 } else { 1.0 },
        0.5,
        0.0,
        1.0,
        lead,
    );
    let phi0 = state.euler_angles(0.0, Convention::S).phi_rad;
    e.record(
        label,
        "phi_S(0) = 0",
        phi0.abs(),
        INITIAL_FRAME_TOL,
        0.0,
        0.0,
        phi0,
    );
}

fn run_m2e_states(cases: &[(&str, [f64; 3], Mode, f64)]) -> Errors {
    let mut all = Errors::default();
    for &(name, axes, mode, x) in cases {
        let b = body(axes);
        let state = state_at_x(&b, mode, x);
        let label = format!("{name} {mode} x={x}");
        let w0 = state.omega_body_rad_per_day(0.0);
        let mut e = crosscheck(&label, &b, &state, w0);
        check_time_origin(&label, &state, &mut e);
        all.merge(&e);
    }
    all
}

/// LAM case 1 of the paper: semi-axes 6, 5, 3 km, P_phi_L = 0.171 d, P_psi_L = 0.493 d.
fn run_case1() -> Errors {
    let b = body([6.0, 5.0, 3.0]);
    let state = SpinState::from_periods_l(&b, Mode::Lam, 0.171, 0.493).expect("case 1");
    let label = "LAM case 1 (from_periods_l)";
    let mut e = crosscheck(label, &b, &state, state.omega_body_rad_per_day(0.0));
    check_time_origin(label, &state, &mut e);
    all_input_periods(label, &state, &mut e);
    e
}

/// The inverse problem must return the input periods (checked by the reference above too).
fn all_input_periods(label: &str, state: &SpinState, e: &mut Errors) {
    let p = state.periods();
    e.record(
        label,
        "case 1 P_phi_L input",
        (p.phi_l_days / 0.171 - 1.0).abs(),
        PERIOD_REL_TOL,
        0.0,
        0.171,
        p.phi_l_days,
    );
    e.record(
        label,
        "case 1 P_psi input",
        (p.psi_days / 0.493 - 1.0).abs(),
        PERIOD_REL_TOL,
        0.0,
        0.493,
        p.psi_days,
    );
}

/// Random angular velocities of any sign: the state from W(0) must follow the ODE from W(0).
fn run_from_omega(shapes: &[(&str, [f64; 3])], per_shape: usize, seed: u64) -> Errors {
    let mut rng = rand_pcg::Pcg64::seed_from_u64(seed);
    let mut all = Errors::default();
    for &(name, axes) in shapes {
        let b = body(axes);
        let moments = b.moments_km2();
        let mut accepted = 0;
        while accepted < per_shape {
            let w0: [f64; 3] = [0, 1, 2].map(|_| rng.random_range(-30.0..30.0));
            let sys = TorqueFree { moments };
            let m2e = sys.momentum(w0).powi(2) / sys.two_energy(w0);
            let (mode, x) = x_of(moments, m2e);
            // Same x range as the grid; the separatrix and principal axis have their own tests.
            if !(0.02..=0.98).contains(&x) {
                continue;
            }
            accepted += 1;
            let label = format!(
                "{name} from_omega [{:.3}, {:.3}, {:.3}] ({mode} x={x:.3})",
                w0[0], w0[1], w0[2]
            );
            let state = SpinState::from_omega(&b, w0).expect("from_omega");
            let mut e = crosscheck(&label, &b, &state, w0);
            assert_eq!(state.mode(), mode, "{label}: mode");
            let w = state.omega_body_rad_per_day(0.0);
            let wn = (w0[0] * w0[0] + w0[1] * w0[1] + w0[2] * w0[2]).sqrt();
            for j in 0..3 {
                e.record(
                    &label,
                    "from_omega W(0)",
                    (w[j] - w0[j]).abs() / wn,
                    OMEGA0_REL_TOL,
                    0.0,
                    w0[j],
                    w[j],
                );
            }
            all.merge(&e);
        }
    }
    all
}

fn finish(title: &str, e: &Errors) {
    e.print_table(title);
    let failures = e.failures();
    assert!(
        failures.is_empty(),
        "{} comparisons out of tolerance:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

// ---------------------------------------------------------------------------------------------
// Tests of the closed form
// ---------------------------------------------------------------------------------------------

/// A few representative states: both modes, near-principal and near-separatrix, all shapes.
#[test]
fn ode_crosscheck_default() {
    let mut e = run_case1();
    e.merge(&run_m2e_states(&[
        ("6x5x3", [6.0, 5.0, 3.0], Mode::Sam, 0.5),
        ("6x3.5x3", [6.0, 3.5, 3.0], Mode::Lam, 0.02),
        ("3x2x1", [3.0, 2.0, 1.0], Mode::Lam, 0.9),
        ("5x4.9x2 near-oblate", [5.0, 4.9, 2.0], Mode::Sam, 0.02),
        ("6x2.1x2 near-prolate", [6.0, 2.1, 2.0], Mode::Lam, 0.98),
        ("6x2.1x2 near-prolate", [6.0, 2.1, 2.0], Mode::Sam, 0.25),
    ]));
    finish("default states", &e);
}

#[test]
fn ode_crosscheck_from_omega() {
    let e = run_from_omega(&SHAPES[..3], 2, 0x5eed_0001);
    finish("from_omega (random W)", &e);
}

/// Case 1, five shapes x both modes x X_GRID, plus 5 random from_omega states per shape.
#[test]
#[ignore = "full grid (91 states + 25 random); CI runs it with --ignored"]
fn ode_crosscheck_full_grid() {
    let mut cases = Vec::new();
    for &(name, axes) in &SHAPES {
        for mode in [Mode::Lam, Mode::Sam] {
            for &x in &X_GRID {
                cases.push((name, axes, mode, x));
            }
        }
    }
    let mut e = run_case1();
    e.merge(&run_m2e_states(&cases));
    e.merge(&run_from_omega(&SHAPES, 5, 0x5eed_0002));
    finish("full grid", &e);
}

// ---------------------------------------------------------------------------------------------
// Self checks of the reference (no library code involved)
// ---------------------------------------------------------------------------------------------

fn moments_of_semi_axes(a: f64, b: f64, c: f64) -> [f64; 3] {
    [
        (b * b + c * c) / 5.0,
        (a * a + c * c) / 5.0,
        (a * a + b * b) / 5.0,
    ]
}

/// A body-to-inertial matrix with inertial Z along M (third row = unit M in body axes).
fn aligned_frame(sys: &TorqueFree, w: [f64; 3]) -> Mat3 {
    let m = sys.momentum(w);
    let z = [0, 1, 2].map(|k| sys.moments[k] * w[k] / m);
    let a = if z[0].abs() < 0.9 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let d = a[0] * z[0] + a[1] * z[1] + a[2] * z[2];
    let x = [a[0] - d * z[0], a[1] - d * z[1], a[2] - d * z[2]];
    let n = (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt();
    let x = x.map(|v| v / n);
    let y = [
        z[1] * x[2] - z[2] * x[1],
        z[2] * x[0] - z[0] * x[2],
        z[0] * x[1] - z[1] * x[0],
    ];
    [x, y, z]
}

/// Rotation by `angle` about the unit vector `u` (Rodrigues).
fn rodrigues(u: [f64; 3], angle: f64) -> Mat3 {
    let (s, c) = angle.sin_cos();
    let k = [[0.0, -u[2], u[1]], [u[2], 0.0, -u[0]], [-u[1], u[0], 0.0]];
    let k2 = ode::matmul(&k, &k);
    [0, 1, 2].map(|i| {
        [0, 1, 2].map(|j| f64::from(u8::from(i == j)) + s * k[i][j] + (1.0 - c) * k2[i][j])
    })
}

/// Invariants, orthonormality and eq (10) on the measured periods, in both modes.
#[test]
fn reference_integrator_self_check() {
    let sys = TorqueFree {
        moments: moments_of_semi_axes(6.0, 5.0, 3.0),
    };
    for w0 in [[20.0, 5.0, -15.0], [25.0, -3.0, 8.0]] {
        let y0 = ode::pack(w0, &aligned_frame(&sys, w0));
        let traj = ode::integrate_crossings(sys, y0, N_PSI_PERIODS + 1, ode::default_dx(&sys, w0));
        let (e0, m0) = (sys.two_energy(w0), sys.momentum(w0));
        let (mut de, mut dm, mut dmi, mut orth) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
        for y in &traj.y {
            let w = ode::omega_of(y);
            de = de.max((sys.two_energy(w) / e0 - 1.0).abs());
            dm = dm.max((sys.momentum(w) / m0 - 1.0).abs());
            let mi = sys.momentum_inertial(y);
            dmi = dmi.max(mi[0].hypot(mi[1]).max((mi[2] - m0).abs()) / m0);
            orth = orth.max(ode::orthonormality_defect(&ode::matrix_of(y)));
        }
        let p = traj.measure_periods();
        let eq10 = (p.psi / p.phi_s - p.psi / p.phi_l - 1.0).abs();
        println!(
            "self check W0 {w0:?}: dE {de:.2e} d|M| {dm:.2e} dM_inertial {dmi:.2e} orth {orth:.2e} eq10 {eq10:.2e} {p:?}"
        );
        assert!(
            de < INVARIANT_REL_TOL && dm < INVARIANT_REL_TOL,
            "invariants drift: {de:e} {dm:e}"
        );
        // M stays along Z: R and W errors together, same budget as the matrix comparison.
        assert!(dmi < MATRIX_TOL, "inertial M drifts: {dmi:e}");
        assert!(orth < ORTHONORMALITY_TOL, "R not orthonormal: {orth:e}");
        assert!(
            eq10 < PERIOD_REL_TOL,
            "eq (10) on measured periods: {eq10:e}"
        );
    }
}

/// Axisymmetric body, where R(t) = Rot(M, M t/I_1) R(0) Rz((W_3 (I_1 - I_3)/I_1) t) exactly.
#[test]
fn reference_matches_axisymmetric_closed_form() {
    let (i1, i3) = (4.0, 7.0);
    let sys = TorqueFree {
        moments: [i1, i1, i3],
    };
    let w0 = [12.0, -5.0, 9.0];
    let r0 = ode::zxz(0.4, 0.9, 2.0);
    let mb = [i1 * w0[0], i1 * w0[1], i3 * w0[2]];
    let m = sys.momentum(w0);
    let u = [0, 1, 2].map(|i| (0..3).map(|k| r0[i][k] * mb[k]).sum::<f64>() / m);
    let b = w0[2] * (i1 - i3) / i1;
    let t_end = N_PSI_PERIODS as f64 * 2.0 * PI / b.abs();
    let traj = ode::integrate(sys, ode::pack(w0, &r0), t_end, t_end / 2000.0);
    let (mut er, mut ew) = (0.0f64, 0.0f64);
    for (k, &t) in traj.t.iter().enumerate() {
        let r = ode::matmul(
            &ode::matmul(&rodrigues(u, m / i1 * t), &r0),
            &ode::rot_z(b * t),
        );
        er = er.max(mat_err(&r, &traj.matrix(k)).0);
        let (s, c) = (-b * t).sin_cos();
        let w = [w0[0] * c - w0[1] * s, w0[0] * s + w0[1] * c, w0[2]];
        let wr = traj.omega(k);
        ew = ew.max((0..3).map(|j| (w[j] - wr[j]).abs()).fold(0.0, f64::max) / 15.0);
    }
    println!("axisymmetric: max |dR| {er:.2e}, max |dW|/|W| {ew:.2e}");
    assert!(er < MATRIX_TOL / 10.0, "R error {er:e}");
    assert!(ew < OMEGA_REL_TOL / 10.0, "W error {ew:e}");
}

/// Extraction inverts Rz Rx Rz in both conventions, and the kinematic rates match finite
/// differences of the extracted angles.
#[test]
fn reference_euler_extraction_and_rates() {
    for (phi, th, psi) in [(0.3, 1.1, -0.7), (-2.9, 0.2, 3.0), (1.0, 2.8, 1.6)] {
        let r = ode::zxz(phi, th, psi);
        let s = ode::euler_from_matrix(&r, Conv::S);
        let l = ode::euler_from_matrix(&ode::matmul(&r, &ode::transpose(&ode::P_L)), Conv::L);
        for a in [s, l] {
            let err = (a[0] - phi)
                .abs()
                .max((a[1] - th).abs())
                .max((a[2] - psi).abs());
            assert!(err < 1e-14, "extraction of {:?}: {a:?}", (phi, th, psi));
        }
    }
    let sys = TorqueFree {
        moments: moments_of_semi_axes(6.0, 5.0, 3.0),
    };
    let w0 = [20.0, 5.0, -15.0];
    let traj = ode::integrate(sys, ode::pack(w0, &aligned_frame(&sys, w0)), 2.0, 0.05);
    // Central differences with h = 1e-4 d: truncation h^2 |f'''|/6 ~ 1e-8 * 30^3/6 ~ 5e-5 rad/d
    // at most, i.e. ~1e-6 of the rates; 1e-5 relative leaves margin.
    let h = 1e-4;
    for conv in [Conv::S, Conv::L] {
        let rates = traj.rates(conv);
        for (k, (&t, rate)) in traj.t.iter().zip(&rates).enumerate() {
            let at = |dt: f64| {
                ode::euler_from_matrix(
                    &ode::matrix_of(&ode::propagate(sys, t, &traj.y[k], t + dt)),
                    conv,
                )
            };
            let (ap, am) = (at(h), at(-h));
            for j in 0..3 {
                let fd = ode::wrap_pi(ap[j] - am[j]) / (2.0 * h);
                let err = (fd - rate[j]).abs() / (1.0 + rate[j].abs());
                assert!(
                    err < 1e-5,
                    "{conv:?} rate {j} at t = {t}: fd {fd} vs {}",
                    rate[j]
                );
            }
        }
    }
}

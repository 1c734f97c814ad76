//! Independent numerical reference for torque-free rotation.
//!
//! Euler's equations for the body rates plus the attitude kinematics `dR/dt = R hat(W)` (all nine
//! elements of the body-to-inertial matrix R) are integrated with ode_solvers' Dop853. Nothing here
//! uses the library: the only inputs are the principal moments, W(0) and R(0). Euler angles and
//! component periods are extracted from the integrated trajectory exactly as docs/CONVENTIONS.md
//! prescribes, so that the closed form can be compared against them.

use ode_solvers::{Dop853, OutputType, SVector, System};
use std::f64::consts::PI;

/// Integrator state: `[W_l, W_i, W_s, R11, R12, R13, R21, ..., R33]` (R row-major).
pub type State = SVector<f64, 12>;
/// Row-major 3x3 matrix, `m[row][col]`.
pub type Mat3 = [[f64; 3]; 3];

/// Relative and absolute tolerance of every reference integration. 1e-12 keeps the local error
/// ~1e4 ulp above round-off, so the global error is truncation-dominated and predictable.
pub const INTEGRATOR_TOL: f64 = 1e-12;

/// Index of W_i in [`State`].
pub const IDX_WI: usize = 1;
/// Index of R33 (= cos theta_S = M_s/M when Z is along M) in [`State`].
pub const IDX_R33: usize = 11;
/// Index of R31 (= (R P)_33 = cos theta_L = M_l/M) in [`State`].
pub const IDX_R31: usize = 9;

/// The cyclic permutation of docs/CONVENTIONS.md: `R P` has columns (i, s, l).
pub const P_L: Mat3 = [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];

/// Euler-angle convention, mirrored locally so this module stays independent of the library.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Conv {
    /// zxz on R, body (x, y, z) = (l, i, s).
    S,
    /// zxz on R P, body (x, y, z) = (i, s, l).
    L,
}

/// Torque-free rigid body with principal moments (I_l, I_i, I_s) per unit mass.
#[derive(Clone, Copy, Debug)]
pub struct TorqueFree {
    pub moments: [f64; 3],
}

impl TorqueFree {
    /// Right-hand side: Euler's equations and `dR/dt = R hat(W)`.
    pub fn rhs(&self, y: &State, dy: &mut State) {
        let [il, ii, is] = self.moments;
        let (w1, w2, w3) = (y[0], y[1], y[2]);
        dy[0] = (ii - is) / il * w2 * w3;
        dy[1] = (is - il) / ii * w3 * w1;
        dy[2] = (il - ii) / is * w1 * w2;
        // Row r of R hat(W) is (row r of R) x W.
        for r in 0..3 {
            let (a, b, c) = (y[3 + 3 * r], y[4 + 3 * r], y[5 + 3 * r]);
            dy[3 + 3 * r] = b * w3 - c * w2;
            dy[4 + 3 * r] = c * w1 - a * w3;
            dy[5 + 3 * r] = a * w2 - b * w1;
        }
    }

    /// 2E per unit mass.
    pub fn two_energy(&self, w: [f64; 3]) -> f64 {
        (0..3).map(|k| self.moments[k] * w[k] * w[k]).sum()
    }

    /// |M| per unit mass.
    pub fn momentum(&self, w: [f64; 3]) -> f64 {
        (0..3)
            .map(|k| (self.moments[k] * w[k]).powi(2))
            .sum::<f64>()
            .sqrt()
    }

    /// Angular momentum in inertial coordinates, R (I W).
    pub fn momentum_inertial(&self, y: &State) -> [f64; 3] {
        let r = matrix_of(y);
        let m = [
            self.moments[0] * y[0],
            self.moments[1] * y[1],
            self.moments[2] * y[2],
        ];
        [0, 1, 2].map(|i| r[i][0] * m[0] + r[i][1] * m[1] + r[i][2] * m[2])
    }
}

/// Adapter for ode_solvers; optionally stops after a number of upward W_i zero crossings.
struct Runner {
    sys: TorqueFree,
    stop_after_crossings: Option<usize>,
    crossings: usize,
    prev_wi: f64,
}

impl System<f64, State> for Runner {
    fn system(&self, _t: f64, y: &State, dy: &mut State) {
        self.sys.rhs(y, dy);
    }

    fn solout(&mut self, _t: f64, y: &State, _dy: &State) -> bool {
        if self.prev_wi < 0.0 && y[IDX_WI] >= 0.0 {
            self.crossings += 1;
        }
        self.prev_wi = y[IDX_WI];
        self.stop_after_crossings
            .is_some_and(|n| self.crossings >= n)
    }
}

/// Pack W and R into a [`State`].
pub fn pack(w: [f64; 3], r: &Mat3) -> State {
    let mut y = State::zeros();
    y[0] = w[0];
    y[1] = w[1];
    y[2] = w[2];
    for i in 0..3 {
        for j in 0..3 {
            y[3 + 3 * i + j] = r[i][j];
        }
    }
    y
}

/// Body rates (W_l, W_i, W_s) of a state.
pub fn omega_of(y: &State) -> [f64; 3] {
    [y[0], y[1], y[2]]
}

/// Attitude matrix R of a state.
pub fn matrix_of(y: &State) -> Mat3 {
    let mut r = [[0.0; 3]; 3];
    for (i, row) in r.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            *v = y[3 + 3 * i + j];
        }
    }
    r
}

pub fn matmul(a: &Mat3, b: &Mat3) -> Mat3 {
    let mut c = [[0.0; 3]; 3];
    for (i, row) in c.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            *v = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

pub fn transpose(a: &Mat3) -> Mat3 {
    [0, 1, 2].map(|i| [0, 1, 2].map(|j| a[j][i]))
}

/// Active right-handed rotation about z.
pub fn rot_z(a: f64) -> Mat3 {
    let (s, c) = a.sin_cos();
    [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
}

/// Active right-handed rotation about x.
pub fn rot_x(a: f64) -> Mat3 {
    let (s, c) = a.sin_cos();
    [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]
}

/// `Rz(phi) Rx(theta) Rz(psi)`.
pub fn zxz(phi: f64, theta: f64, psi: f64) -> Mat3 {
    matmul(&matmul(&rot_z(phi), &rot_x(theta)), &rot_z(psi))
}

/// Max |A^T A - 1| element-wise.
pub fn orthonormality_defect(r: &Mat3) -> f64 {
    let g = matmul(&transpose(r), r);
    let mut d: f64 = 0.0;
    for (i, row) in g.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            d = d.max((v - if i == j { 1.0 } else { 0.0 }).abs());
        }
    }
    d
}

/// Wrap an angle to (-pi, pi].
pub fn wrap_pi(a: f64) -> f64 {
    let w = a - 2.0 * PI * (a / (2.0 * PI)).round();
    if w <= -PI { w + 2.0 * PI } else { w }
}

/// The matrix the zxz extraction is applied to: R (S) or R P (L).
pub fn convention_matrix(r: &Mat3, conv: Conv) -> Mat3 {
    match conv {
        Conv::S => *r,
        Conv::L => matmul(r, &P_L),
    }
}

/// (phi, theta, psi) from R exactly as docs/CONVENTIONS.md: theta = acos(R33), psi = atan2(R31, R32),
/// phi = atan2(R13, -R23); phi and psi in (-pi, pi].
pub fn euler_from_matrix(r: &Mat3, conv: Conv) -> [f64; 3] {
    let q = convention_matrix(r, conv);
    let theta = q[2][2].clamp(-1.0, 1.0).acos();
    let psi = q[2][0].atan2(q[2][1]);
    let phi = q[0][2].atan2(-q[1][2]);
    [phi, theta, psi]
}

/// Body rates in the convention's body frame (x, y, z): S = (l, i, s), L = (i, s, l).
pub fn omega_in_convention(w: [f64; 3], conv: Conv) -> [f64; 3] {
    match conv {
        Conv::S => w,
        Conv::L => [w[1], w[2], w[0]],
    }
}

/// zxz kinematics inverted: (phidot, thetadot, psidot) from the angles and the body rates in the
/// convention's frame. From `W = (phidot sin th sin psi + thetadot cos psi,
/// phidot sin th cos psi - thetadot sin psi, phidot cos th + psidot)`.
pub fn euler_rates_from(angles: [f64; 3], w_conv: [f64; 3]) -> [f64; 3] {
    let [_, theta, psi] = angles;
    let (sp, cp) = psi.sin_cos();
    let phidot = (w_conv[0] * sp + w_conv[1] * cp) / theta.sin();
    let thetadot = w_conv[0] * cp - w_conv[1] * sp;
    let psidot = w_conv[2] - phidot * theta.cos();
    [phidot, thetadot, psidot]
}

/// A densely sampled reference trajectory.
pub struct Trajectory {
    pub sys: TorqueFree,
    pub t: Vec<f64>,
    pub y: Vec<State>,
}

#[allow(clippy::too_many_arguments)] // a thin wrapper over Dop853::from_param
fn solver(
    sys: TorqueFree,
    t0: f64,
    t1: f64,
    dx: f64,
    y0: State,
    h_max: f64,
    stop_after_crossings: Option<usize>,
    out: OutputType,
) -> Dop853<f64, State, Runner> {
    let runner = Runner {
        sys,
        stop_after_crossings,
        crossings: 0,
        prev_wi: y0[IDX_WI],
    };
    Dop853::from_param(
        runner,
        t0,
        t1,
        dx,
        y0,
        INTEGRATOR_TOL,
        INTEGRATOR_TOL,
        0.9,   // safety factor (Hairer's default)
        0.0,   // no PI-controller memory: the problem is smooth, not stiff
        0.333, // fac_min
        6.0,   // fac_max
        h_max,
        0.0, // automatic initial step
        10_000_000,
        1000,
        out,
    )
}

/// Largest step allowed: a quarter of the fastest rotation time 2 pi I_l/M (>= 2 pi/|W| and
/// >= the nutation time scale), so the controller can never step over a feature.
fn h_max_for(sys: &TorqueFree, y0: &State) -> f64 {
    let w = omega_of(y0);
    0.25 * 2.0 * PI * sys.moments[0] / sys.momentum(w)
}

/// Default sample spacing: phi changes by at most pi/8 between samples (phidot <= M/I_l in both
/// conventions), which is also >= 16 samples per P_psi (P_psi >= 2 pi I_l/M since the nutation
/// frequency never exceeds |W| <= M/I_l).
pub fn default_dx(sys: &TorqueFree, w0: [f64; 3]) -> f64 {
    PI / 8.0 * sys.moments[0] / sys.momentum(w0)
}

/// Integrate from t = 0 to t_end with dense samples every dx (the last one at or below t_end).
pub fn integrate(sys: TorqueFree, y0: State, t_end: f64, dx: f64) -> Trajectory {
    // ode_solvers 0.6.2 pushes the sample nearest x_end as soon as it is within 1e-9 of x_end,
    // extrapolating the current step's interpolant far beyond it (an error of 1e-3 seen here).
    // Ending half a spacing past the last wanted sample keeps that branch from ever firing.
    let mut s = solver(
        sys,
        0.0,
        t_end + 0.5 * dx,
        dx,
        y0,
        h_max_for(&sys, &y0),
        None,
        OutputType::Dense,
    );
    s.integrate().expect("reference integration failed");
    let keep = s
        .x_out()
        .iter()
        .take_while(|&&t| t <= t_end + 1e-9 * dx)
        .count();
    Trajectory {
        sys,
        t: s.x_out()[..keep].to_vec(),
        y: s.y_out()[..keep].to_vec(),
    }
}

/// Integrate from t = 0 until `n` upward W_i zero crossings have been passed (so at least n - 1
/// full P_psi lie inside), with dense samples every dx.
pub fn integrate_crossings(sys: TorqueFree, y0: State, n: usize, dx: f64) -> Trajectory {
    let mut s = solver(
        sys,
        0.0,
        f64::MAX / 4.0,
        dx,
        y0,
        h_max_for(&sys, &y0),
        Some(n),
        OutputType::Dense,
    );
    s.integrate().expect("reference integration failed");
    Trajectory {
        sys,
        t: s.x_out().clone(),
        y: s.y_out().clone(),
    }
}

/// The state at t1 from the state y0 at t0 (re-integrated, so at full integrator accuracy).
pub fn propagate(sys: TorqueFree, t0: f64, y0: &State, t1: f64) -> State {
    let dt = t1 - t0;
    if dt.abs() <= 1e-13 * (1.0 + t0.abs()) {
        // Below Dop853's step-underflow guard: one Euler step is exact to O(dt^2) ~ 1e-26.
        let mut dy = State::zeros();
        sys.rhs(y0, &mut dy);
        return y0 + dy * dt;
    }
    let mut s = solver(
        sys,
        t0,
        t1,
        dt,
        *y0,
        h_max_for(&sys, y0).min(dt.abs()),
        None,
        OutputType::Sparse,
    );
    s.integrate().expect("reference propagation failed");
    *s.y_out().last().expect("no output")
}

/// A located crossing: the time, the full state there and the index of the sample just before.
pub struct Crossing {
    pub t: f64,
    pub y: State,
    pub sample: usize,
}

impl Trajectory {
    pub fn omega(&self, k: usize) -> [f64; 3] {
        omega_of(&self.y[k])
    }

    pub fn matrix(&self, k: usize) -> Mat3 {
        matrix_of(&self.y[k])
    }

    /// Euler angles at every sample, phi unwrapped along the samples (continuous in time).
    pub fn angles(&self, conv: Conv) -> Vec<[f64; 3]> {
        let mut out: Vec<[f64; 3]> = Vec::with_capacity(self.y.len());
        for y in &self.y {
            let mut a = euler_from_matrix(&matrix_of(y), conv);
            if let Some(prev) = out.last() {
                a[0] = prev[0] + wrap_pi(a[0] - prev[0]);
            }
            out.push(a);
        }
        out
    }

    /// Euler rates at every sample, from the kinematics of the integrated R and W.
    pub fn rates(&self, conv: Conv) -> Vec<[f64; 3]> {
        self.y
            .iter()
            .map(|y| {
                let a = euler_from_matrix(&matrix_of(y), conv);
                euler_rates_from(a, omega_in_convention(omega_of(y), conv))
            })
            .collect()
    }

    /// Upward crossings of state component `idx` through `level`, each refined by Newton's method
    /// on re-integrations from the bracketing sample (dg/dt is the exact right-hand side).
    pub fn upward_crossings(&self, idx: usize, level: f64) -> Vec<Crossing> {
        let mut out = Vec::new();
        for k in 0..self.y.len().saturating_sub(1) {
            let (ga, gb) = (self.y[k][idx] - level, self.y[k + 1][idx] - level);
            if !(ga < 0.0 && gb >= 0.0) {
                continue;
            }
            let (ta, tb) = (self.t[k], self.t[k + 1]);
            let mut lo = 0.0;
            let mut hi = tb - ta;
            let mut tau = hi * (-ga) / (gb - ga);
            let mut y = propagate(self.sys, ta, &self.y[k], ta + tau);
            for _ in 0..50 {
                let g = y[idx] - level;
                if g < 0.0 {
                    lo = tau;
                } else {
                    hi = tau;
                }
                let mut dy = State::zeros();
                self.sys.rhs(&y, &mut dy);
                let mut next = tau - g / dy[idx];
                if !(next > lo && next < hi) {
                    next = 0.5 * (lo + hi);
                }
                let step = (next - tau).abs();
                tau = next;
                y = propagate(self.sys, ta, &self.y[k], ta + tau);
                if step <= 4.0 * f64::EPSILON * (ta + tau).abs().max(tb - ta) {
                    break;
                }
            }
            out.push(Crossing {
                t: ta + tau,
                y,
                sample: k,
            });
        }
        out
    }

    /// Component periods measured from the trajectory (needs >= 2 upward W_i crossings).
    pub fn measure_periods(&self) -> MeasuredPeriods {
        let cross = self.upward_crossings(IDX_WI, 0.0);
        assert!(cross.len() >= 2, "need two W_i crossings to measure P_psi");
        let (first, last) = (&cross[0], &cross[cross.len() - 1]);
        let span = last.t - first.t;
        let n_psi = cross.len() - 1;
        let psi = span / n_psi as f64;

        // phi over an integer number of P_psi (an even number of P_psi/2 periods of phidot).
        let phi_period = |conv: Conv| {
            let ang = self.angles(conv);
            let phi_at = |c: &Crossing| {
                let raw = euler_from_matrix(&matrix_of(&c.y), conv)[0];
                let base = ang[c.sample][0];
                base + wrap_pi(raw - base)
            };
            2.0 * PI * span / (phi_at(last) - phi_at(first))
        };

        // theta: upward crossings of cos(theta) through the middle of its sampled range.
        let theta_period = |idx: usize| {
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for y in &self.y {
                lo = lo.min(y[idx]);
                hi = hi.max(y[idx]);
            }
            let c = self.upward_crossings(idx, 0.5 * (lo + hi));
            assert!(c.len() >= 2, "need two theta crossings");
            (c[c.len() - 1].t - c[0].t) / (c.len() - 1) as f64
        };

        MeasuredPeriods {
            psi,
            theta_s: theta_period(IDX_R33),
            theta_l: theta_period(IDX_R31),
            phi_s: phi_period(Conv::S),
            phi_l: phi_period(Conv::L),
            n_psi_periods: n_psi,
        }
    }
}

/// Periods measured from an integrated trajectory, days; phi periods positive (2 pi/<phidot>).
#[derive(Clone, Copy, Debug)]
pub struct MeasuredPeriods {
    pub psi: f64,
    pub theta_s: f64,
    pub theta_l: f64,
    pub phi_s: f64,
    pub phi_l: f64,
    /// Number of whole P_psi the measurement spans.
    pub n_psi_periods: usize,
}

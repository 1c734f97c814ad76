//! Spin states: construction, evaluation at any time, component periods.

use std::f64::consts::TAU;

use super::{Body, Convention, DynamicsError, Mode};
use crate::elliptic::{Jacobi, ellipf_inc_mc};
use crate::tolerances::{M2E_RANGE_SLACK, MC_SWITCH};
use crate::vec3::unit_by_reciprocal;

/// Distances of `M^2/2E` from the three moments (km^2), each computed without cancellation where
/// the constructor allows it. `mid = |I_i - M^2/2E| > 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Gaps {
    pub low: f64,
    pub mid: f64,
    pub high: f64,
}

/// One convention's closed form of phi: `phidot = rate (1 + c/(1 + n sn^2 tau))`.
#[derive(Debug, Clone)]
struct PhiForm {
    /// `M/Ia`, rad/day.
    rate: f64,
    /// The dimensionless `c` of the table in docs/CONVENTIONS.md.
    c: f64,
    /// `c / taudot`, days.
    c_over_taudot: f64,
    /// The table's `n` (Pi is called with characteristic `-n`).
    n: f64,
    /// `Pi(-n | m)`.
    pi_complete: f64,
    /// `Pi(-n; am tau0 | m)`, the value at t = 0.
    pi_at_tau0: f64,
    /// Fast path for `Pi(-n; am tau | m)`, when its Fourier series converges quickly.
    series: Option<PiSeries>,
}

impl PhiForm {
    fn new(
        jac: &Jacobi,
        rate: f64,
        c: f64,
        n: f64,
        taudot: f64,
        tau0: f64,
    ) -> Result<Self, DynamicsError> {
        let pi_complete = jac.complete_pi(-n)?;
        let pi_at_tau0 = jac.pi_am(-n, pi_complete, tau0);
        Ok(PhiForm {
            rate,
            c,
            c_over_taudot: c / taudot,
            n,
            pi_complete,
            pi_at_tau0,
            series: None,
        })
    }

    /// `Pi(-n; am tau | m)`, by the series when there is one, else by Carlson's R_J.
    #[inline]
    fn pi_at(&self, jac: &Jacobi, tau: f64) -> f64 {
        match &self.series {
            Some(series) => series.eval(tau),
            None => jac.pi_am(-self.n, self.pi_complete, tau),
        }
    }

    /// `phi(t) - phi(0)`.
    #[inline]
    fn advance(&self, jac: &Jacobi, t_days: f64, tau: f64) -> f64 {
        let pi = self.pi_at(jac, tau);
        self.rate * (t_days + self.c_over_taudot * (pi - self.pi_at_tau0))
    }

    #[inline]
    fn rate_at(&self, sn: f64) -> f64 {
        self.rate * (1.0 + self.c / (1.0 + self.n * sn * sn))
    }

    fn mean_rate(&self, quarter_period: f64) -> f64 {
        self.rate * (1.0 + self.c * self.pi_complete / quarter_period)
    }
}

/// `Pi(-n; am tau | m) = (Pi(-n|m)/K) tau + sum_{j=1}^{J} b_j sin(j pi tau / K)`.
///
/// The integrand `h(tau) = 1/(1 + n sn^2 tau)` is even, 2K-periodic and analytic in a strip about the
/// real axis, so its cosine coefficients `a_j` decay geometrically; integrating term by term gives
/// `b_j = a_j K/(j pi)`. The `a_j` come from a discrete cosine transform of h at N equispaced points
/// (aliasing error below the last retained coefficient, which the construction checks); the secular
/// slope is the exact `Pi(-n|m)/K`. The series is tested against the Carlson route in
/// `tests/dynamics_fast_path.rs`.
#[derive(Debug, Clone)]
struct PiSeries {
    slope: f64,
    two_k: f64,
    omega: f64,
    coef: Vec<f64>,
}

impl PiSeries {
    /// Largest number of samples tried; beyond it (long periods near the separatrix, or very
    /// peaked integrands of extreme shapes) the exact route is as fast.
    const MAX_SAMPLES: usize = 512;
    /// The DFT's own rounding leaves a noise floor of a few eps on every `a_j` (h has scale 1), so
    /// the series has converged when its last quarter is at that floor; coefficients below it are
    /// noise and are dropped (their sum, times K/(j pi), is far below an ulp of phi).
    const TRUNCATION: f64 = 4.0 * f64::EPSILON;

    fn build(jac: &Jacobi, n: f64, pi_complete: f64) -> Option<PiSeries> {
        let k = jac.quarter_period();
        let mut samples = 32;
        while samples <= Self::MAX_SAMPLES {
            let h: Vec<f64> = (0..samples)
                .map(|i| {
                    let sn = jac.sn_cn_dn(2.0 * k * i as f64 / samples as f64).sn;
                    1.0 / (1.0 + n * sn * sn)
                })
                .collect();
            let cos_table: Vec<f64> = (0..samples)
                .map(|i| (std::f64::consts::TAU * i as f64 / samples as f64).cos())
                .collect();
            let half = samples / 2;
            let a: Vec<f64> = (1..half)
                .map(|j| {
                    let sum: f64 = h
                        .iter()
                        .enumerate()
                        .map(|(i, v)| v * cos_table[(i * j) % samples])
                        .sum();
                    2.0 * sum / samples as f64
                })
                .collect();
            // h lies in (1/(1+n), 1], so its scale is 1.
            let tail = a[(3 * half) / 4..]
                .iter()
                .fold(0.0f64, |acc, v| acc.max(v.abs()));
            if tail < Self::TRUNCATION {
                let last = a
                    .iter()
                    .rposition(|v| v.abs() >= Self::TRUNCATION)
                    .map_or(0, |p| p + 1);
                let coef = a[..last]
                    .iter()
                    .enumerate()
                    .map(|(j, aj)| aj * k / ((j + 1) as f64 * std::f64::consts::PI))
                    .collect();
                return Some(PiSeries {
                    slope: pi_complete / k,
                    two_k: 2.0 * k,
                    omega: std::f64::consts::PI / k,
                    coef,
                });
            }
            samples *= 2;
        }
        None
    }

    #[inline]
    fn eval(&self, tau: f64) -> f64 {
        let r = tau - self.two_k * (tau / self.two_k).round();
        let (s, c) = (self.omega * r).sin_cos();
        // Clenshaw's recurrence for sum b_j sin(j theta).
        let two_c = 2.0 * c;
        let (mut y1, mut y2) = (0.0, 0.0);
        for &b in self.coef.iter().rev() {
            let y0 = b + two_c * y1 - y2;
            y2 = y1;
            y1 = y0;
        }
        self.slope * tau + y1 * s
    }
}

/// A torque-free rotation state of a rigid body.
///
/// Built from any of: `(E, M)`, `(M^2/2E, E)`, the body angular velocity at t = 0, or the mode and
/// two component periods in either convention ([`SpinState::from_periods_l`],
/// [`SpinState::from_periods_s`]). Internally the state sits on the paper's branch
/// (`W_l > 0` in LAM, `W_s > 0` in SAM) or its mirror, with a time offset `tau0` so that any initial
/// angular velocity is reproduced at t = 0. The attitude at t = 0 has `phi_S(0) = 0` unless set with
/// [`SpinState::with_initial_phi`].
#[derive(Debug, Clone)]
pub struct SpinState {
    body: Body,
    mode: Mode,
    moments: [f64; 3],
    energy: f64,
    momentum: f64,
    m2e: f64,
    gaps: Gaps,
    jac: Jacobi,
    taudot: f64,
    tau0: f64,
    /// +1 on the paper's branch, -1 on its mirror.
    sign: f64,
    /// Amplitudes (A, B, C) of the body rates, rad/day.
    amp: [f64; 3],
    /// Direction coefficients of the convention whose psi is ill-conditioned near the principal
    /// limit (L in LAM, S in SAM), with the vanishing common factor removed (eqs 1 and A66).
    psi_coef: [f64; 2],
    phi_s: PhiForm,
    phi_l: PhiForm,
    phi0_s: f64,
    phi0_l: f64,
}

/// The attitude: the body-to-inertial rotation matrix (columns are the body axes l, i, s in
/// inertial coordinates, inertial Z along M).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Attitude {
    /// Row-major: `matrix[row][col]`.
    pub matrix: [[f64; 3]; 3],
}

impl Attitude {
    /// The unit quaternion `(w, x, y, z)` of the same rotation, with `w >= 0`.
    pub fn quaternion(&self) -> [f64; 4] {
        let r = &self.matrix;
        let trace = r[0][0] + r[1][1] + r[2][2];
        // Shepperd's choice of the largest pivot keeps the division well conditioned.
        let q = if trace > r[0][0].max(r[1][1]).max(r[2][2]) {
            let s = 2.0 * (1.0 + trace).sqrt();
            [
                0.25 * s,
                (r[2][1] - r[1][2]) / s,
                (r[0][2] - r[2][0]) / s,
                (r[1][0] - r[0][1]) / s,
            ]
        } else if r[0][0] >= r[1][1] && r[0][0] >= r[2][2] {
            let s = 2.0 * (1.0 + r[0][0] - r[1][1] - r[2][2]).sqrt();
            [
                (r[2][1] - r[1][2]) / s,
                0.25 * s,
                (r[0][1] + r[1][0]) / s,
                (r[0][2] + r[2][0]) / s,
            ]
        } else if r[1][1] >= r[2][2] {
            let s = 2.0 * (1.0 + r[1][1] - r[0][0] - r[2][2]).sqrt();
            [
                (r[0][2] - r[2][0]) / s,
                (r[0][1] + r[1][0]) / s,
                0.25 * s,
                (r[1][2] + r[2][1]) / s,
            ]
        } else {
            let s = 2.0 * (1.0 + r[2][2] - r[0][0] - r[1][1]).sqrt();
            [
                (r[1][0] - r[0][1]) / s,
                (r[0][2] + r[2][0]) / s,
                (r[1][2] + r[2][1]) / s,
                0.25 * s,
            ]
        };
        let norm = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
        let sign = if q[0] < 0.0 { -1.0 } else { 1.0 };
        q.map(|v| sign * v / norm)
    }

    /// Apply the rotation to a body-frame vector (result in inertial coordinates).
    pub fn body_to_inertial(&self, v: [f64; 3]) -> [f64; 3] {
        let r = &self.matrix;
        [0, 1, 2].map(|j| r[j][0] * v[0] + r[j][1] * v[1] + r[j][2] * v[2])
    }

    /// Apply the inverse rotation to an inertial vector (result in body coordinates).
    pub fn inertial_to_body(&self, v: [f64; 3]) -> [f64; 3] {
        let r = &self.matrix;
        [0, 1, 2].map(|j| r[0][j] * v[0] + r[1][j] * v[1] + r[2][j] * v[2])
    }
}

/// Euler angles of one convention, radians.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct EulerAngles {
    /// Precession angle about M; continuous in time (not wrapped).
    pub phi_rad: f64,
    /// Nutation angle in `[0, pi]`.
    pub theta_rad: f64,
    /// Rotation angle about the body z axis of the convention, wrapped to `(-pi, pi]`.
    pub psi_rad: f64,
}

/// Time derivatives of the Euler angles of one convention, rad/day.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct EulerRates {
    pub phi_dot_rad_per_day: f64,
    pub theta_dot_rad_per_day: f64,
    pub psi_dot_rad_per_day: f64,
}

/// Component periods of a state, days (all positive).
///
/// `psi_days` is the same in both conventions (eq 9); `phi_*` are time-averaged periods
/// `2 pi / <phidot>`; eq (10) `1/P_phi_S = 1/P_phi_L + 1/P_psi` holds exactly.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Periods {
    pub psi_days: f64,
    pub theta_l_days: f64,
    pub theta_s_days: f64,
    pub phi_l_days: f64,
    pub phi_s_days: f64,
}

impl Periods {
    /// `P_phi` of a convention.
    pub fn phi_days(&self, convention: Convention) -> f64 {
        match convention {
            Convention::L => self.phi_l_days,
            Convention::S => self.phi_s_days,
        }
    }
    /// `P_theta` of a convention.
    pub fn theta_days(&self, convention: Convention) -> f64 {
        match convention {
            Convention::L => self.theta_l_days,
            Convention::S => self.theta_s_days,
        }
    }
}

/// Classify `m2e` for a body: the mode and the gaps, or why no state exists.
pub(crate) fn classify(body: &Body, m2e: f64) -> Result<(Mode, Gaps), DynamicsError> {
    let [i_l, i_i, i_s] = body.moments_km2();
    if body.is_spherical() {
        return Err(DynamicsError::Sphere { moment: i_l });
    }
    if !(m2e.is_finite() && m2e > 0.0) {
        return Err(DynamicsError::InvalidM2e { value: m2e });
    }
    let slack = M2E_RANGE_SLACK * i_s;
    if m2e < i_l - slack || m2e > i_s + slack {
        let excess = if m2e < i_l { i_l - m2e } else { m2e - i_s };
        return Err(DynamicsError::ImpossibleState {
            m2e,
            i_l,
            i_s,
            excess,
        });
    }
    let m2e = m2e.clamp(i_l, i_s);
    let gaps = |mid: f64| Gaps {
        low: m2e - i_l,
        mid: mid.abs(),
        high: i_s - m2e,
    };
    let mid = i_i - m2e;
    if mid > 0.0 {
        Ok((Mode::Lam, gaps(mid)))
    } else if mid < 0.0 {
        Ok((Mode::Sam, gaps(mid)))
    } else if i_i == i_l || i_i == i_s {
        Err(DynamicsError::DegeneratePlane { m2e })
    } else {
        Err(DynamicsError::Separatrix { m2e })
    }
}

/// Gaps of the state at `x` (see docs/CONVENTIONS.md), with `one_minus_x` given separately so that states
/// near the separatrix keep full precision.
pub(crate) fn gaps_from_x(body: &Body, mode: Mode, x: f64, one_minus_x: f64) -> (f64, Gaps) {
    let [i_l, i_i, i_s] = body.moments_km2();
    match mode {
        Mode::Lam => {
            let d = i_i - i_l;
            let mid = one_minus_x * d;
            let g = Gaps {
                low: x * d,
                mid,
                high: (i_s - i_i) + mid,
            };
            (i_l + g.low, g)
        }
        Mode::Sam => {
            let d = i_s - i_i;
            let mid = one_minus_x * d;
            let g = Gaps {
                low: (i_i - i_l) + mid,
                mid,
                high: x * d,
            };
            (i_s - g.high, g)
        }
    }
}

/// Check that a mode exists for the body.
pub(crate) fn check_mode_exists(body: &Body, mode: Mode) -> Result<(), DynamicsError> {
    let [i_l, i_i, i_s] = body.moments_km2();
    if body.is_spherical() {
        return Err(DynamicsError::Sphere { moment: i_l });
    }
    match mode {
        Mode::Lam if i_l == i_i => Err(DynamicsError::ModeUnavailable {
            mode,
            reason: "I_l = I_i (an oblate body has no long-axis modes)",
        }),
        Mode::Sam if i_i == i_s => Err(DynamicsError::ModeUnavailable {
            mode,
            reason: "I_i = I_s (a prolate body has no short-axis modes)",
        }),
        _ => Ok(()),
    }
}

fn check_positive(value: f64, make: impl Fn(f64) -> DynamicsError) -> Result<f64, DynamicsError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(make(value))
    }
}

impl SpinState {
    /// From the energy `E/mu` (km^2/day^2) and angular momentum `M/mu` (km^2/day).
    pub fn from_energy_momentum(
        body: &Body,
        energy_km2_per_day2: f64,
        momentum_km2_per_day: f64,
    ) -> Result<SpinState, DynamicsError> {
        let e = check_positive(energy_km2_per_day2, |value| DynamicsError::InvalidEnergy {
            value,
        })?;
        let m = check_positive(momentum_km2_per_day, |value| {
            DynamicsError::InvalidMomentum { value }
        })?;
        SpinState::from_m2e(body, m * m / (2.0 * e), e)
    }

    /// From `M^2/(2E)` (km^2) and the energy `E/mu` (km^2/day^2).
    pub fn from_m2e(
        body: &Body,
        m2e_km2: f64,
        energy_km2_per_day2: f64,
    ) -> Result<SpinState, DynamicsError> {
        let e = check_positive(energy_km2_per_day2, |value| DynamicsError::InvalidEnergy {
            value,
        })?;
        let (mode, gaps) = classify(body, m2e_km2)?;
        let [i_l, _, i_s] = body.moments_km2();
        SpinState::build(body, mode, m2e_km2.clamp(i_l, i_s), gaps, e, 1.0, 0.0)
    }

    /// From the body angular velocity `(W_l, W_i, W_s)` at t = 0 (rad/day), any signs.
    ///
    /// The state is mapped onto the paper's branch or its mirror
    /// (`(W_l, W_i, W_s) -> (-W_l, W_i, -W_s)` in LAM, `(W_l, -W_i, -W_s)` in SAM) and a time offset,
    /// see [`SpinState::branch_sign`] and [`SpinState::time_offset_days`].
    pub fn from_omega(
        body: &Body,
        omega_rad_per_day: [f64; 3],
    ) -> Result<SpinState, DynamicsError> {
        let [w_l, w_i, w_s] = omega_rad_per_day;
        let bad = || DynamicsError::InvalidOmega { w_l, w_i, w_s };
        if !omega_rad_per_day.iter().all(|w| w.is_finite())
            || omega_rad_per_day.iter().all(|&w| w == 0.0)
        {
            return Err(bad());
        }
        let moments = body.moments_km2();
        let [i_l, i_i, i_s] = moments;
        if body.is_spherical() {
            return Err(DynamicsError::Sphere { moment: i_l });
        }
        let w2 = [w_l * w_l, w_i * w_i, w_s * w_s];
        let two_e: f64 = (0..3).map(|k| moments[k] * w2[k]).sum();
        if !(two_e.is_finite() && two_e > 0.0) {
            return Err(bad());
        }
        // Gaps as weighted sums of squares: no cancellation between M^2/2E and a moment.
        let gap_to = |i_ref: f64| -> f64 {
            (0..3)
                .map(|k| moments[k] * (moments[k] - i_ref) * w2[k])
                .sum::<f64>()
                / two_e
        };
        let low = gap_to(i_l).max(0.0);
        let high = (-gap_to(i_s)).max(0.0);
        let mid_signed = -gap_to(i_i);
        let m2e = (0..3).map(|k| moments[k] * moments[k] * w2[k]).sum::<f64>() / two_e;
        let (mode, _) = classify(body, m2e)?;
        // classify decided on m2e; the sign of mid_signed agrees except within rounding of the
        // separatrix, where the weighted form is the more accurate.
        let mode = if mid_signed > 0.0 {
            Mode::Lam
        } else if mid_signed < 0.0 {
            Mode::Sam
        } else {
            mode
        };
        check_mode_exists(body, mode)?;
        let gaps = Gaps {
            low,
            mid: mid_signed.abs(),
            high,
        };
        let energy = 0.5 * two_e;
        let m2e = m2e.clamp(i_l, i_s);
        // Provisional state on the paper's branch, to get the amplitudes A, B, C.
        let probe = SpinState::build_core(body, mode, m2e, gaps, energy, 1.0, 0.0)?;
        let [a, b, c] = probe.amp;
        let (sign, sn_over, cn_over) = match mode {
            // LAM: W_l = s A dn (dn > 0), W_i = B sn, W_s = s C cn.
            Mode::Lam => {
                let s = if w_l < 0.0 { -1.0 } else { 1.0 };
                (s, safe_ratio(w_i, b), safe_ratio(s * w_s, c))
            }
            // SAM: W_s = s C dn, W_l = A cn, W_i = s B sn.
            Mode::Sam => {
                let s = if w_s < 0.0 { -1.0 } else { 1.0 };
                (s, safe_ratio(s * w_i, b), safe_ratio(w_l, a))
            }
        };
        let amplitude = if sn_over == 0.0 && cn_over == 0.0 {
            0.0
        } else {
            sn_over.atan2(cn_over)
        };
        let tau0 = ellipf_inc_mc(amplitude, probe.jac.mc())?;
        SpinState::build(body, mode, m2e, gaps, energy, sign, tau0)
    }

    /// From the mode and the L-convention periods `P_phi_L`, `P_psi_L` (days): the inverse problem.
    ///
    /// Fails with [`DynamicsError::RatioBelowBound`] when `P_psi/P_phi_L` is below the minimum this
    /// shape admits in this mode (A57 or A83 with eq 12). See also [`super::solve_periods_l`] for the
    /// solutions in both modes.
    pub fn from_periods_l(
        body: &Body,
        mode: Mode,
        p_phi_l_days: f64,
        p_psi_l_days: f64,
    ) -> Result<SpinState, DynamicsError> {
        super::inverse::solve(body, mode, Convention::L, p_phi_l_days, p_psi_l_days)
    }

    /// From the mode and the S-convention periods `P_phi_S`, `P_psi` (days).
    pub fn from_periods_s(
        body: &Body,
        mode: Mode,
        p_phi_s_days: f64,
        p_psi_days: f64,
    ) -> Result<SpinState, DynamicsError> {
        super::inverse::solve(body, mode, Convention::S, p_phi_s_days, p_psi_days)
    }

    /// The same motion with the initial precession angle of one convention set to `phi_rad`
    /// (the other convention's follows from the attitude).
    pub fn with_initial_phi(mut self, convention: Convention, phi_rad: f64) -> SpinState {
        let delta = self.phi_l_minus_phi_s(self.tau0);
        match convention {
            Convention::S => {
                self.phi0_s = phi_rad;
                self.phi0_l = phi_rad + delta;
            }
            Convention::L => {
                self.phi0_l = phi_rad;
                self.phi0_s = phi_rad - delta;
            }
        }
        self
    }

    /// The same state (mode, M^2/2E, branch, phase) with another energy.
    pub(crate) fn with_energy(&self, energy: f64) -> Result<SpinState, DynamicsError> {
        SpinState::build(
            &self.body, self.mode, self.m2e, self.gaps, energy, self.sign, self.tau0,
        )
    }

    /// A copy that evaluates phi by Carlson's R_J at every call (the exact reference route),
    /// without the Fourier fast path.
    pub fn exact_reference(&self) -> SpinState {
        let mut st = self.clone();
        for form in [&mut st.phi_s, &mut st.phi_l] {
            form.series = None;
            form.pi_at_tau0 = form.pi_at(&self.jac, self.tau0);
        }
        st
    }

    /// True when phi is evaluated by the Fourier fast path (in either convention).
    pub fn uses_fast_path(&self) -> bool {
        self.phi_s.series.is_some() || self.phi_l.series.is_some()
    }

    /// Number of Fourier terms of the phi fast path in (S, L), 0 where the exact route is used.
    pub fn fast_path_terms(&self) -> (usize, usize) {
        let len = |f: &PhiForm| f.series.as_ref().map_or(0, |s| s.coef.len());
        (len(&self.phi_s), len(&self.phi_l))
    }

    /// A full state, with the fast path for phi where it converges.
    pub(crate) fn build(
        body: &Body,
        mode: Mode,
        m2e: f64,
        gaps: Gaps,
        energy: f64,
        sign: f64,
        tau0: f64,
    ) -> Result<SpinState, DynamicsError> {
        let mut st = SpinState::build_core(body, mode, m2e, gaps, energy, sign, tau0)?;
        for form in [&mut st.phi_s, &mut st.phi_l] {
            form.series = PiSeries::build(&st.jac, form.n, form.pi_complete);
            // The offset at t = 0 from the same route as every later value.
            form.pi_at_tau0 = form.pi_at(&st.jac, tau0);
        }
        Ok(st)
    }

    /// A state without the fast path (cheaper to build; used inside the inverse problem's search).
    pub(crate) fn build_core(
        body: &Body,
        mode: Mode,
        m2e: f64,
        gaps: Gaps,
        energy: f64,
        sign: f64,
        tau0: f64,
    ) -> Result<SpinState, DynamicsError> {
        check_mode_exists(body, mode)?;
        let moments = body.moments_km2();
        let [i_l, i_i, i_s] = moments;
        let Gaps { low, mid, high } = gaps;
        let two_e = 2.0 * energy;
        let d_sl = i_s - i_l;
        let d_il = i_i - i_l;
        let d_si = i_s - i_i;
        let prod = i_l * i_i * i_s;
        let (k2, mc, taudot, amp, psi_coef, n_s, n_l) = match mode {
            Mode::Lam => (
                d_si * low / (d_il * high),
                mid * d_sl / (d_il * high),
                (two_e * d_il * high / prod).sqrt(),
                [
                    (two_e * high / (i_l * d_sl)).sqrt(),
                    (two_e * low / (i_i * d_il)).sqrt(),
                    (two_e * low / (i_s * d_sl)).sqrt(),
                ],
                // psi_L = atan2(sqrt(I_i/(I_i-I_l)) sn, sqrt(I_s/(I_s-I_l)) cn), eq (1)
                [(i_i / d_il).sqrt(), (i_s / d_sl).sqrt()],
                i_s * low / (i_l * high),
                i_l * d_si / (i_s * d_il),
            ),
            Mode::Sam => (
                d_il * high / (d_si * low),
                mid * d_sl / (d_si * low),
                (two_e * d_si * low / prod).sqrt(),
                [
                    (two_e * high / (i_l * d_sl)).sqrt(),
                    (two_e * high / (i_i * d_si)).sqrt(),
                    (two_e * low / (i_s * d_sl)).sqrt(),
                ],
                // psi_S = atan2(sqrt(I_l/(I_s-I_l)) cn, sqrt(I_i/(I_s-I_i)) sn), eq (A66)
                [(i_l / d_sl).sqrt(), (i_i / d_si).sqrt()],
                i_s * d_il / (i_l * d_si),
                i_l * high / (i_s * low),
            ),
        };
        // Carry the complementary parameter into the elliptic routines near the separatrix.
        let jac = if mc < MC_SWITCH {
            Jacobi::from_mc(mc)?
        } else {
            Jacobi::new(k2)?
        };
        let momentum = (two_e * m2e).sqrt();
        let phi_s = PhiForm::new(&jac, momentum / i_s, d_sl / i_l, n_s, taudot, tau0)?;
        let phi_l = PhiForm::new(&jac, momentum / i_l, -d_sl / i_s, n_l, taudot, tau0)?;
        let mut state = SpinState {
            body: *body,
            mode,
            moments,
            energy,
            momentum,
            m2e,
            gaps,
            jac,
            taudot,
            tau0,
            sign,
            amp,
            psi_coef,
            phi_s,
            phi_l,
            phi0_s: 0.0,
            phi0_l: 0.0,
        };
        state.phi0_l = state.phi_l_minus_phi_s(tau0);
        Ok(state)
    }

    /// The body.
    pub fn body(&self) -> &Body {
        &self.body
    }
    /// LAM or SAM.
    pub fn mode(&self) -> Mode {
        self.mode
    }
    /// The elliptic parameter m = k^2 of the motion.
    pub fn k2(&self) -> f64 {
        self.jac.m()
    }
    /// The complementary parameter 1 - k^2, computed without cancellation.
    pub fn k2_complement(&self) -> f64 {
        self.jac.mc()
    }
    /// `M^2/(2E)` per unit mass, km^2.
    pub fn m2e_km2(&self) -> f64 {
        self.m2e
    }
    /// `E/mu`, km^2/day^2.
    pub fn energy_km2_per_day2(&self) -> f64 {
        self.energy
    }
    /// `M/mu`, km^2/day.
    pub fn momentum_km2_per_day(&self) -> f64 {
        self.momentum
    }
    /// The state variable x of docs/CONVENTIONS.md: 0 at principal-axis rotation, -> 1 at the separatrix.
    pub fn x(&self) -> f64 {
        let g = self.gaps;
        match self.mode {
            Mode::Lam => g.low / (g.low + g.mid),
            Mode::Sam => g.high / (g.high + g.mid),
        }
    }
    /// `d tau / dt`, 1/day.
    pub fn taudot_per_day(&self) -> f64 {
        self.taudot
    }
    /// +1 on the paper's branch (`W_l > 0` in LAM, `W_s > 0` in SAM), -1 on its mirror.
    pub fn branch_sign(&self) -> f64 {
        self.sign
    }
    /// Time offset: this state at time t is the branch's reference solution at `t + offset`.
    pub fn time_offset_days(&self) -> f64 {
        self.tau0 / self.taudot
    }
    /// True at exact principal-axis rotation (k^2 = 0 and no nutation).
    pub fn is_principal_axis(&self) -> bool {
        match self.mode {
            Mode::Lam => self.gaps.low == 0.0,
            Mode::Sam => self.gaps.high == 0.0,
        }
    }

    #[inline]
    fn tau(&self, t_days: f64) -> f64 {
        self.taudot * t_days + self.tau0
    }

    #[inline]
    fn omega_at_tau(&self, tau: f64) -> ([f64; 3], f64) {
        let j = self.jac.sn_cn_dn(tau);
        let [a, b, c] = self.amp;
        let s = self.sign;
        let w = match self.mode {
            Mode::Lam => [s * a * j.dn, b * j.sn, s * c * j.cn],
            Mode::Sam => [a * j.cn, s * b * j.sn, s * c * j.dn],
        };
        (w, j.sn)
    }

    /// Body angular velocity `(W_l, W_i, W_s)` at time t, rad/day.
    pub fn omega_body_rad_per_day(&self, t_days: f64) -> [f64; 3] {
        self.omega_at_tau(self.tau(t_days)).0
    }

    /// `phi_L - phi_S` at tau, from the attitude (both conventions describe one rotation matrix),
    /// principal value. Uses direction coefficients that stay finite at the principal limit.
    fn phi_l_minus_phi_s(&self, tau: f64) -> f64 {
        // phi_L = phi_S + atan2(B11, -B21) with B = Rx(theta_S) Rz(psi_S):
        // B11 = cos psi_S, B21 = cos theta_S sin psi_S.
        let (m_b, _) = self.momentum_body_at_tau(tau);
        let n = unit_by_reciprocal(m_b);
        let (sin_psi, cos_psi) = self.psi_s_direction(tau, n);
        cos_psi.atan2(-n[2] * sin_psi)
    }

    /// (sin psi_S, cos psi_S) up to a common positive factor.
    fn psi_s_direction(&self, tau: f64, n: [f64; 3]) -> (f64, f64) {
        match self.mode {
            Mode::Lam => (n[0], n[1]),
            Mode::Sam => {
                let j = self.jac.sn_cn_dn(tau);
                (self.psi_coef[0] * j.cn, self.sign * self.psi_coef[1] * j.sn)
            }
        }
    }

    /// (sin psi_L, cos psi_L) up to a common positive factor: psi_L = atan2(M_i, M_s).
    fn psi_l_direction(&self, tau: f64, n: [f64; 3]) -> (f64, f64) {
        match self.mode {
            Mode::Sam => (n[1], n[2]),
            Mode::Lam => {
                let j = self.jac.sn_cn_dn(tau);
                (self.psi_coef[0] * j.sn, self.sign * self.psi_coef[1] * j.cn)
            }
        }
    }

    #[inline]
    fn momentum_body_at_tau(&self, tau: f64) -> ([f64; 3], f64) {
        let (w, sn) = self.omega_at_tau(tau);
        let [i_l, i_i, i_s] = self.moments;
        ([i_l * w[0], i_i * w[1], i_s * w[2]], sn)
    }

    /// The attitude at time t.
    pub fn attitude(&self, t_days: f64) -> Attitude {
        let tau = self.tau(t_days);
        let (m_b, _) = self.momentum_body_at_tau(tau);
        let n = unit_by_reciprocal(m_b);
        match self.mode {
            // LAM: the S-convention is regular (theta_S stays away from 0): R = Rz(phi_S) B(n).
            Mode::Lam => {
                let phi = self.phi0_s + self.phi_s.advance(&self.jac, t_days, tau);
                Attitude {
                    matrix: rotate_z(phi, frame_from_z(n)),
                }
            }
            // SAM: the L-convention is regular: R P = Rz(phi_L) B(n'), n' = (n_i, n_s, n_l).
            Mode::Sam => {
                let phi = self.phi0_l + self.phi_l.advance(&self.jac, t_days, tau);
                let q = rotate_z(phi, frame_from_z([n[1], n[2], n[0]]));
                // R = (R P) P^T: body l, i, s are the z, x, y columns of R P.
                Attitude {
                    matrix: [0, 1, 2].map(|j| [q[j][2], q[j][0], q[j][1]]),
                }
            }
        }
    }

    /// Attitudes at many times.
    pub fn attitude_batch(&self, times_days: &[f64]) -> Vec<Attitude> {
        times_days.iter().map(|&t| self.attitude(t)).collect()
    }

    /// Body angular velocities at many times, rad/day.
    pub fn omega_batch(&self, times_days: &[f64]) -> Vec<[f64; 3]> {
        times_days
            .iter()
            .map(|&t| self.omega_body_rad_per_day(t))
            .collect()
    }

    /// Euler angles of a convention at time t; phi is continuous in time.
    pub fn euler_angles(&self, t_days: f64, convention: Convention) -> EulerAngles {
        let tau = self.tau(t_days);
        let (m_b, _) = self.momentum_body_at_tau(tau);
        let n = unit_by_reciprocal(m_b);
        match convention {
            Convention::S => {
                let (sp, cp) = self.psi_s_direction(tau, n);
                EulerAngles {
                    phi_rad: self.phi0_s + self.phi_s.advance(&self.jac, t_days, tau),
                    theta_rad: n[0].hypot(n[1]).atan2(n[2]),
                    psi_rad: sp.atan2(cp),
                }
            }
            Convention::L => {
                let (sp, cp) = self.psi_l_direction(tau, n);
                EulerAngles {
                    phi_rad: self.phi0_l + self.phi_l.advance(&self.jac, t_days, tau),
                    theta_rad: n[1].hypot(n[2]).atan2(n[0]),
                    psi_rad: sp.atan2(cp),
                }
            }
        }
    }

    /// Euler-angle rates of a convention at time t, rad/day.
    ///
    /// `phidot` from the closed form `(M/Ia)(1 + c/(1 + n sn^2))` (A20, A38, A68), `thetadot` from
    /// (A22) and `psidot = W_z - phidot cos theta` (A23), with the convention's body axes.
    pub fn euler_rates(&self, t_days: f64, convention: Convention) -> EulerRates {
        let tau = self.tau(t_days);
        let (w, sn) = self.omega_at_tau(tau);
        let [i_l, i_i, i_s] = self.moments;
        let n = unit_by_reciprocal([i_l * w[0], i_i * w[1], i_s * w[2]]);
        // (x, y, z) body axes of the convention and its psi direction.
        let (form, wx, wy, wz, cos_theta, (sp, cp)) = match convention {
            Convention::S => (
                &self.phi_s,
                w[0],
                w[1],
                w[2],
                n[2],
                self.psi_s_direction(tau, n),
            ),
            Convention::L => (
                &self.phi_l,
                w[1],
                w[2],
                w[0],
                n[0],
                self.psi_l_direction(tau, n),
            ),
        };
        let r = sp.hypot(cp);
        let (sin_psi, cos_psi) = if r > 0.0 {
            (sp / r, cp / r)
        } else {
            (0.0, 1.0)
        };
        let phi_dot = form.rate_at(sn);
        EulerRates {
            phi_dot_rad_per_day: phi_dot,
            theta_dot_rad_per_day: wx * cos_psi - wy * sin_psi,
            psi_dot_rad_per_day: wz - phi_dot * cos_theta,
        }
    }

    /// Component periods in closed form.
    pub fn periods(&self) -> Periods {
        let k = self.jac.quarter_period();
        let psi = 4.0 * k / self.taudot;
        let (theta_l, theta_s) = match self.mode {
            Mode::Lam => (0.5 * psi, psi),
            Mode::Sam => (psi, 0.5 * psi),
        };
        Periods {
            psi_days: psi,
            theta_l_days: theta_l,
            theta_s_days: theta_s,
            phi_l_days: TAU / self.phi_l.mean_rate(k),
            phi_s_days: TAU / self.phi_s.mean_rate(k),
        }
    }

    /// The bounds of Appendix A (and their L-convention counterparts) at this state's M.
    pub fn bounds(&self) -> super::PeriodBounds {
        super::PeriodBounds::new(&self.body, self.mode, self.momentum)
    }

    /// Mean precession rate `<phidot>` of a convention, rad/day.
    pub fn mean_phi_rate_rad_per_day(&self, convention: Convention) -> f64 {
        let k = self.jac.quarter_period();
        match convention {
            Convention::L => self.phi_l.mean_rate(k),
            Convention::S => self.phi_s.mean_rate(k),
        }
    }
}

#[inline]
fn safe_ratio(num: f64, den: f64) -> f64 {
    if den > 0.0 { num / den } else { 0.0 }
}

/// `B = Rx(theta) Rz(psi)` from its third row, the unit vector `n = (sin th sin psi, sin th cos psi,
/// cos th)`, for `sin theta > 0` (the callers pick the convention where it stays away from 0).
/// n is a unit vector, so `sqrt` of the sum of squares cannot overflow and `hypot` is not needed.
#[inline]
fn frame_from_z(n: [f64; 3]) -> [[f64; 3]; 3] {
    let rho = (n[0] * n[0] + n[1] * n[1]).sqrt();
    let inv = 1.0 / rho;
    let (sp, cp) = (n[0] * inv, n[1] * inv);
    [[cp, -sp, 0.0], [n[2] * sp, n[2] * cp, -rho], n]
}

/// `Rz(phi) B` for a row-major B.
#[inline]
fn rotate_z(phi: f64, b: [[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let (s, c) = phi.sin_cos();
    [
        [0, 1, 2].map(|k| c * b[0][k] - s * b[1][k]),
        [0, 1, 2].map(|k| s * b[0][k] + c * b[1][k]),
        b[2],
    ]
}

//! The inverse problem: from two component periods and the shape to the rotation state.
//!
//! The ratio `P_psi/P_phi` depends only on `M^2/2E`, i.e. on the state variable x of
//! docs/CONVENTIONS.md, and grows monotonically from its principal-axis minimum (x = 0) to infinity at
//! the separatrix (x -> 1). We solve for x by bisection in `s = ln(x/(1-x))`, which keeps full
//! relative precision in both x (near principal-axis rotation) and `1 - x` (near the separatrix);
//! the energy then follows from `P_psi`, since every period scales as `E^{-1/2}` at fixed `M^2/2E`.

use super::state::{SpinState, gaps_from_x};
use super::{Body, Convention, DynamicsError, Mode, ratio_bound};
use crate::tolerances::RATIO_BOUND_SLACK;

/// Smallest and largest logit searched: x down to ~1e-304 and 1 - x down to ~1e-300, beyond which
/// the state is principal-axis rotation or the separatrix to double precision.
const LOGIT_MIN: f64 = -700.0;
const LOGIT_MAX: f64 = 690.0;

/// The solutions of a period request in both modes.
#[derive(Debug, Clone)]
pub struct PeriodSolutions {
    pub lam: Result<SpinState, DynamicsError>,
    pub sam: Result<SpinState, DynamicsError>,
}

impl PeriodSolutions {
    /// The solution of one mode.
    pub fn get(&self, mode: Mode) -> &Result<SpinState, DynamicsError> {
        match mode {
            Mode::Lam => &self.lam,
            Mode::Sam => &self.sam,
        }
    }
    /// Number of modes that admit the request.
    pub fn count(&self) -> usize {
        usize::from(self.lam.is_ok()) + usize::from(self.sam.is_ok())
    }
}

/// Solve `P_phi_L`, `P_psi` (days) in both modes.
pub fn solve_periods_l(body: &Body, p_phi_l_days: f64, p_psi_days: f64) -> PeriodSolutions {
    PeriodSolutions {
        lam: solve(body, Mode::Lam, Convention::L, p_phi_l_days, p_psi_days),
        sam: solve(body, Mode::Sam, Convention::L, p_phi_l_days, p_psi_days),
    }
}

/// Solve `P_phi_S`, `P_psi` (days) in both modes.
pub fn solve_periods_s(body: &Body, p_phi_s_days: f64, p_psi_days: f64) -> PeriodSolutions {
    PeriodSolutions {
        lam: solve(body, Mode::Lam, Convention::S, p_phi_s_days, p_psi_days),
        sam: solve(body, Mode::Sam, Convention::S, p_phi_s_days, p_psi_days),
    }
}

fn state_at_logit(
    body: &Body,
    mode: Mode,
    s: f64,
    energy: f64,
) -> Result<SpinState, DynamicsError> {
    let x = 1.0 / (1.0 + (-s).exp());
    let one_minus_x = 1.0 / (1.0 + s.exp());
    let (m2e, gaps) = gaps_from_x(body, mode, x, one_minus_x);
    SpinState::build_core(body, mode, m2e, gaps, energy, 1.0, 0.0)
}

fn ratio_of(state: &SpinState, convention: Convention) -> f64 {
    let p = state.periods();
    p.psi_days / p.phi_days(convention)
}

pub(crate) fn solve(
    body: &Body,
    mode: Mode,
    convention: Convention,
    p_phi_days: f64,
    p_psi_days: f64,
) -> Result<SpinState, DynamicsError> {
    let (phi_name, psi_name) = match convention {
        Convention::L => ("P_phi_L", "P_psi_L"),
        Convention::S => ("P_phi_S", "P_psi"),
    };
    for (name, value) in [(phi_name, p_phi_days), (psi_name, p_psi_days)] {
        if !(value.is_finite() && value > 0.0) {
            return Err(DynamicsError::InvalidPeriod { name, value });
        }
    }
    let bound = ratio_bound(body, mode, convention)?;
    let ratio = p_psi_days / p_phi_days;
    let shortfall = bound.min_ratio - ratio;
    if shortfall > RATIO_BOUND_SLACK * bound.min_ratio {
        return Err(DynamicsError::RatioBelowBound {
            mode,
            convention,
            ratio,
            min_ratio: bound.min_ratio,
            shortfall,
            bound: bound.bound,
        });
    }
    let (mut lo, mut hi) = (LOGIT_MIN, LOGIT_MAX);
    let unit = if shortfall >= 0.0 {
        // At (or within rounding of) the bound: principal-axis rotation.
        let [i_l, _, i_s] = body.moments_km2();
        let m2e = if mode == Mode::Lam { i_l } else { i_s };
        SpinState::from_m2e(body, m2e, 1.0)?
    } else {
        let f = |s: f64| -> Result<f64, DynamicsError> {
            Ok(ratio_of(&state_at_logit(body, mode, s, 1.0)?, convention) - ratio)
        };
        if f(hi)? < 0.0 {
            // Closer to the separatrix than double precision can represent.
            return Err(DynamicsError::NoConvergence { mode, ratio });
        }
        if f(lo)? >= 0.0 {
            hi = lo;
        }
        // Bisection to the last bit: about 71 halvings of [-700, 690].
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if f(mid)? < 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        // Of the two bracketing logits, keep the one whose ratio is closer.
        let s = if f(lo)?.abs() < f(hi)?.abs() { lo } else { hi };
        state_at_logit(body, mode, s, 1.0)?
    };
    // Every period scales as E^{-1/2} at fixed M^2/2E.
    let p_unit = unit.periods().psi_days;
    let energy = (p_unit / p_psi_days).powi(2);
    if !(energy.is_finite() && energy > 0.0) {
        return Err(DynamicsError::InvalidEnergy { value: energy });
    }
    unit.with_energy(energy)
}

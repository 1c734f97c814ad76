//! Exact torque-free rotation of a rigid triaxial body.
//!
//! The solution follows Samarasinha & A'Hearn (1991) and Appendix A of Samarasinha & Mueller, with
//! the frames and conventions of `docs/CONVENTIONS.md`:
//!
//! - body axes `(l, i, s)` with `I_l <= I_i <= I_s`, inertial `Z` along the angular momentum `M`;
//! - everything per unit mass: `I` in km^2, `E` in km^2/day^2, `M` in km^2/day, time in days;
//! - long-axis modes (LAM, `I_l <= M^2/2E < I_i`) and short-axis modes (SAM, `I_i < M^2/2E <= I_s`);
//! - the body rates are Jacobi elliptic functions of `tau = taudot t` with parameter **m = k^2**:
//!   LAM `W = (A dn, B sn, C cn)`, SAM `W = (A cn, B sn, C dn)` (eqs A33-A35, A63-A65);
//! - Euler angles in the S-convention (`R = Rz(phi_S) Rx(theta_S) Rz(psi_S)`, body z = short axis)
//!   and the L-convention (`R P = Rz(phi_L) Rx(theta_L) Rz(psi_L)`, body z = long axis).
//!
//! `phi` has the closed form `phi(t) = phi(0) + (M/Ia) (t + (c/taudot) [Pi(-n; am tau | m)]_{tau0}^{tau})`
//! with the constants of the table in `docs/CONVENTIONS.md`, so it is continuous in time and exact at any
//! `t` (no step-by-step quadrature). Its time average gives the component period
//! `P_phi = 2 pi / <phidot>`, `<phidot> = (M/Ia)(1 + c Pi(-n|m)/K(m))`.
//!
//! [`report`] is a state as front ends write it (`tumble spin --json`).
//!
//! ```
//! use tumble::dynamics::{Body, Convention, Mode, SpinState};
//! let body = Body::from_semi_axes_km([6.0, 5.0, 3.0]).unwrap();
//! let state = SpinState::from_periods_l(&body, Mode::Lam, 0.171, 0.493).unwrap();
//! let p = state.periods();
//! assert!((p.phi_l_days - 0.171).abs() < 1e-12 && (p.psi_days - 0.493).abs() < 1e-12);
//! // eq (10): 1/P_phi_S = 1/P_phi_L + 1/P_psi
//! assert!((1.0 / p.phi_s_days - (1.0 / p.phi_l_days + 1.0 / p.psi_days)).abs() < 1e-12);
//! let angles = state.euler_angles(1.5, Convention::S);
//! assert!(angles.theta_rad > 0.0 && angles.theta_rad < std::f64::consts::PI);
//! ```

mod body;
mod bounds;
mod error;
mod inverse;
pub mod report;
mod state;

pub use body::Body;
pub use bounds::{PeriodBounds, RatioBound, ratio_bound};
pub use error::DynamicsError;
pub use inverse::{PeriodSolutions, solve_periods_l, solve_periods_s};
pub use state::{Attitude, EulerAngles, EulerRates, Periods, SpinState};

use std::fmt;
use std::str::FromStr;

/// The mode of NPA rotation: which principal axis circulates about `M`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum Mode {
    /// Long-axis mode, `I_l <= M^2/2E < I_i`: the long axis circulates about `M`.
    #[serde(rename = "LAM")]
    Lam,
    /// Short-axis mode, `I_i < M^2/2E <= I_s`: the short axis circulates about `M`.
    #[serde(rename = "SAM")]
    Sam,
}

impl Mode {
    /// `"LAM"` or `"SAM"`, as serde writes it.
    pub fn name(self) -> &'static str {
        match self {
            Mode::Lam => "LAM",
            Mode::Sam => "SAM",
        }
    }

    /// The other mode.
    pub fn other(self) -> Mode {
        match self {
            Mode::Lam => Mode::Sam,
            Mode::Sam => Mode::Lam,
        }
    }
}

impl fmt::Display for Mode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Mode {
    type Err = DynamicsError;
    fn from_str(s: &str) -> Result<Mode, DynamicsError> {
        match s.trim().to_ascii_uppercase().as_str() {
            "LAM" => Ok(Mode::Lam),
            "SAM" => Ok(Mode::Sam),
            _ => Err(DynamicsError::UnknownMode(s.to_string())),
        }
    }
}

/// The Euler-angle convention: L (SA91, body z = long axis) or S (zxz, body z = short axis).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum Convention {
    /// L-convention: body (x, y, z) = (i, s, l).
    L,
    /// S-convention: body (x, y, z) = (l, i, s).
    S,
}

impl fmt::Display for Convention {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Convention::L => "L",
            Convention::S => "S",
        })
    }
}

impl FromStr for Convention {
    type Err = DynamicsError;
    fn from_str(s: &str) -> Result<Convention, DynamicsError> {
        match s.trim().to_ascii_uppercase().as_str() {
            "L" => Ok(Convention::L),
            "S" => Ok(Convention::S),
            _ => Err(DynamicsError::UnknownConvention(s.to_string())),
        }
    }
}

//! Bounds of Appendix A on the component periods, and the admissible period ratios.

use std::f64::consts::TAU;

use super::{Body, Convention, DynamicsError, Mode, state::check_mode_exists};

/// The extreme values of the component periods of one mode at a fixed angular momentum `M`
/// (days). Lower limits are reached at principal-axis rotation (k^2 = 0); the upper limits at the
/// separatrix are approached only logarithmically and never reached.
///
/// | quantity | LAM | SAM |
/// |---|---|---|
/// | `P_psi` min | (A49) `2 pi I_l/M sqrt(I_i I_s/((I_i-I_l)(I_s-I_l)))` | (A75) `2 pi I_s/M sqrt(I_l I_i/((I_s-I_i)(I_s-I_l)))` |
/// | `P_phi_S` | (A54) `[2 pi I_l/M, 2 pi I_i/M]` | (A80) `[2 pi I_s sqrt(I_l I_i)/(M (sqrt(I_l I_i) + sqrt((I_s-I_i)(I_s-I_l)))), 2 pi I_i/M]` |
/// | `P_phi_L` (eq 10) | `(2 pi I_i/M, 1/(M/(2 pi I_l) - 1/P_psi,min)]` | `(2 pi I_i/M, 2 pi I_s/M]` |
/// | `P_psi/P_phi_S` min | (A57) `sqrt(I_i I_s/((I_i-I_l)(I_s-I_l)))` > 1 (A59) | (A83) `1 + sqrt(I_l I_i/((I_s-I_i)(I_s-I_l)))` > 2 (A85) |
/// | `P_psi/P_phi_L` min | (A57) - 1, by eq (12) | (A83) - 1, by eq (12) |
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PeriodBounds {
    pub mode: Mode,
    pub momentum_km2_per_day: f64,
    pub psi_min_days: f64,
    pub phi_s_min_days: f64,
    pub phi_s_max_days: f64,
    /// Infimum of P_phi_L (approached at the separatrix, not reached).
    pub phi_l_inf_days: f64,
    pub phi_l_max_days: f64,
    pub ratio_s_min: f64,
    pub ratio_l_min: f64,
}

impl PeriodBounds {
    /// Bounds for a body, a mode and `M/mu` (km^2/day). The mode must exist for the body.
    pub fn new(body: &Body, mode: Mode, momentum_km2_per_day: f64) -> PeriodBounds {
        let [i_l, i_i, i_s] = body.moments_km2();
        let m = momentum_km2_per_day;
        let d_sl = i_s - i_l;
        match mode {
            Mode::Lam => {
                let root = (i_i * i_s / ((i_i - i_l) * d_sl)).sqrt();
                let psi_min = TAU * i_l / m * root;
                let phi_s_min = TAU * i_l / m;
                PeriodBounds {
                    mode,
                    momentum_km2_per_day: m,
                    psi_min_days: psi_min,
                    phi_s_min_days: phi_s_min,
                    phi_s_max_days: TAU * i_i / m,
                    phi_l_inf_days: TAU * i_i / m,
                    phi_l_max_days: 1.0 / (1.0 / phi_s_min - 1.0 / psi_min),
                    ratio_s_min: root,
                    ratio_l_min: root - 1.0,
                }
            }
            Mode::Sam => {
                let g = (i_l * i_i).sqrt();
                let h = ((i_s - i_i) * d_sl).sqrt();
                PeriodBounds {
                    mode,
                    momentum_km2_per_day: m,
                    psi_min_days: TAU * i_s / m * g / h,
                    phi_s_min_days: TAU * i_s * g / (m * (g + h)),
                    phi_s_max_days: TAU * i_i / m,
                    phi_l_inf_days: TAU * i_i / m,
                    phi_l_max_days: TAU * i_s / m,
                    ratio_s_min: (g + h) / h,
                    ratio_l_min: g / h,
                }
            }
        }
    }
}

/// The admissible range of `P_psi/P_phi` for a shape, a mode and a convention: `[min, infinity)`.
/// The ratio depends only on `M^2/2E` and grows monotonically from `min` (principal-axis rotation)
/// to infinity (the separatrix).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct RatioBound {
    pub mode: Mode,
    pub convention: Convention,
    pub min_ratio: f64,
    /// The paper's equation behind the bound.
    pub bound: &'static str,
}

/// The minimum of `P_psi/P_phi` for a shape, mode and convention (A57, A83 and eq 12).
pub fn ratio_bound(
    body: &Body,
    mode: Mode,
    convention: Convention,
) -> Result<RatioBound, DynamicsError> {
    check_mode_exists(body, mode)?;
    // The bounds on the ratio do not depend on M.
    let b = PeriodBounds::new(body, mode, 1.0);
    let (min_ratio, bound) = match (mode, convention) {
        (Mode::Lam, Convention::S) => (b.ratio_s_min, "A57"),
        (Mode::Lam, Convention::L) => (b.ratio_l_min, "A57 with eq 12"),
        (Mode::Sam, Convention::S) => (b.ratio_s_min, "A83"),
        (Mode::Sam, Convention::L) => (b.ratio_l_min, "A83 with eq 12"),
    };
    Ok(RatioBound {
        mode,
        convention,
        min_ratio,
        bound,
    })
}

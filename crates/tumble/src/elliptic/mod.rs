//! Jacobi elliptic functions and complete / incomplete elliptic integrals.
//!
//! # Conventions
//! - The **parameter** is `m = k^2` (never the modulus k), `0 <= m < 1`. Every function also has a
//!   form taking the **complementary parameter** `mc = 1 - m`, `0 < mc <= 1`, which is carried
//!   exactly: near the separatrix of the rotation problem m is within 1e-12 (or less) of 1, where
//!   `1 - m` computed from a rounded m would have lost most of its digits.
//! - The characteristic n enters as `Pi(n | m) = int_0^{pi/2} dt / ((1 - n sin^2 t) sqrt(1 - m sin^2 t))`
//!   (so the torque-free dynamics calls it with n < 0). Only n < 1 is supported; n >= 1 (infinite
//!   or Cauchy principal value) is an error.
//! - Incomplete integrals take any real amplitude phi with the quasi-periodic extension
//!   `F(phi + pi) = F(phi) + 2K`, `E(phi + pi) = E(phi) + 2E`, `Pi(n; phi + pi) = Pi(n; phi) + 2 Pi(n)`.
//!
//! # Jacobi functions: what is computed
//! [`Jacobi`] holds the data for one m. For u it
//! 1. reduces `u = q K + w`, `|w| <= K/2`, with K in double-double and the remainder in
//!    double-double, so w has full relative accuracy even next to a zero of sn or cn;
//! 2. maps w to the bottom of a descending Landen (Gauss) ladder (DLMF 22.7.1-22.7.3):
//!    `k_{i+1} = (1 - k'_i)/(1 + k'_i)`, `t = w / prod(1 + k_i)`, iterated until `m_N <= 2^-30`;
//!    the complementary moduli `k'_{i+1} = 2 sqrt(k'_i)/(1 + k'_i)` are carried directly, so no
//!    step cancels as m -> 1 (at most 13 steps even for mc = 1e-323, typically 3-7);
//! 3. evaluates sn, cn, dn at `(t | m_N)` by the first-order small-parameter formulas
//!    (DLMF 22.10.1-22.10.3, truncation error O(m_N^2) <= 2^-60) from one `sin_cos`, and applies the
//!    quarter-period shift `sn(t + K) = cn/dn`, `cn(t + K) = -k' sn/dn`, `dn(t + K) = k'/dn` there;
//! 4. climbs the ladder with `sn = (1+k) s/(1 + k s^2)`, `cn = c d/(1 + k s^2)`,
//!    `dn = ((1 - k) + k c^2)/(1 + k s^2)`. Every step is a ratio of products and sums of
//!    positive terms, so relative errors add (they do not get amplified by cancellation) and the
//!    zeros of sn and cn are reproduced with relative accuracy; `dn` near its minimum `sqrt(mc)`
//!    keeps relative accuracy as m -> 1.
//!
//! The continuous amplitude is `am(u) = j pi + atan2(sn r, cn r)` with `u = 2K j + r`, `|r| <= K`.
//!
//! # Integrals
//! Complete and incomplete integrals are built from Carlson's symmetric forms (via `ellip`) in
//! terms of `c^2 = cos^2 phi` and `dn^2 = c^2 + mc sin^2 phi`, never `1 - m sin^2 phi`:
//! `F = s R_F(c^2, dn^2, 1)`, `E = mc s R_F + (m mc/3) s^3 R_D(c^2, 1, dn^2) + m s c/dn`
//! (all terms positive), `Pi = s R_F + (n/3) s^3 R_J(c^2, dn^2, 1, (1 - n) + n c^2)` for
//! `0 <= n < 1`. For n < 0 that form subtracts, so Pi is mapped (A&S 17.7.17 and its incomplete
//! form) to `N = (m - n)/(1 - n)` in (m, 1): `Pi(n) = (-n/(m-n)) (mc/(1-n)) Pi(N) + (m/(m-n)) F
//! + (rho/(m-n)) atan(rho s c/dn)`, `rho = sqrt(-n (m-n)/(1-n))`, every term of one sign.
//! [`Jacobi::pi_am`] and [`Jacobi::e_am`] take s, c, dn straight from the Jacobi functions.
//!
//! # Error measure
//! Errors are relative, in units of `eps = 2^-52`, against 40-digit mpmath tables for the exact
//! double inputs (see `tests/data/elliptic/ACCURACY.md`). A relative error is meaningful at zeros
//! only because the reduced argument is exact to ~2^-100; the remaining limit is the
//! conditioning `|u f'(u)/f(u)|`, which for u up to 8K grows like K, i.e. like ln(4/sqrt(mc)).

mod carlson;
mod dd;
mod integrals;
mod jacobi;

pub use integrals::{
    ellipe, ellipe_inc_mc, ellipe_mc, ellipf_inc_mc, ellipk, ellipk_mc, ellippi, ellippi_inc_mc,
    ellippi_mc,
};
pub use jacobi::Jacobi;

pub(crate) use integrals::{complete_e_mc, complete_pi_mc};

/// Errors of the elliptic functions: out-of-range or non-finite inputs.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EllipticError {
    /// The parameter m = k^2 must satisfy 0 <= m < 1.
    #[error("elliptic parameter m = {m} is outside [0, 1)")]
    ParameterOutOfRange { m: f64 },
    /// The complementary parameter mc = 1 - m must satisfy 0 < mc <= 1.
    #[error("complementary parameter mc = {mc} is outside (0, 1]")]
    ComplementOutOfRange { mc: f64 },
    /// The characteristic must satisfy n < 1.
    #[error("characteristic n = {n} is not below 1")]
    CharacteristicOutOfRange { n: f64 },
    /// An input was NaN or infinite.
    #[error("{what} = {value} is not finite")]
    NonFinite { what: &'static str, value: f64 },
    /// The result overflowed (only for amplitudes or arguments of order 1e300).
    #[error("{what} overflowed")]
    Overflow { what: &'static str },
}

/// The three Jacobi elliptic functions at one argument.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SnCnDn {
    pub sn: f64,
    pub cn: f64,
    pub dn: f64,
}

pub(crate) fn check_finite(what: &'static str, value: f64) -> Result<(), EllipticError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(EllipticError::NonFinite { what, value })
    }
}

pub(crate) fn check_m(m: f64) -> Result<(), EllipticError> {
    check_finite("m", m)?;
    if (0.0..1.0).contains(&m) {
        Ok(())
    } else {
        Err(EllipticError::ParameterOutOfRange { m })
    }
}

pub(crate) fn check_mc(mc: f64) -> Result<(), EllipticError> {
    check_finite("mc", mc)?;
    if mc > 0.0 && mc <= 1.0 {
        Ok(())
    } else {
        Err(EllipticError::ComplementOutOfRange { mc })
    }
}

/// sn, cn, dn of u at parameter m = k^2 (builds a [`Jacobi`]; reuse one for many u).
pub fn sn_cn_dn(u: f64, m: f64) -> Result<SnCnDn, EllipticError> {
    check_finite("u", u)?;
    Ok(Jacobi::new(m)?.sn_cn_dn(u))
}

/// sn, cn, dn of u at complementary parameter mc = 1 - m.
pub fn sn_cn_dn_mc(u: f64, mc: f64) -> Result<SnCnDn, EllipticError> {
    check_finite("u", u)?;
    Ok(Jacobi::from_mc(mc)?.sn_cn_dn(u))
}

#[cfg(test)]
mod tests;

//! Complete and incomplete elliptic integrals in complementary-parameter form.

use super::carlson::{rd, rj};
use super::jacobi::{e_from_scd, pi_from_scd};
use super::{EllipticError, Jacobi, check_finite, check_m, check_mc};

/// Below this mc, E(m) = 1 + (mc/4)(ln(16/mc) - 1) + O(mc^2 ln mc) is exact to rounding, and
/// R_D(0, 1, mc) ~ 3/mc would overflow for subnormal mc.
const E_ASYMPTOTIC_MC: f64 = 1e-30;

/// E(m) from mc without cancellation: E = (mc/3)(R_D(0, mc, 1) + R_D(0, 1, mc)) (DLMF 19.25.1),
/// a sum of positive terms.
pub(crate) fn complete_e_mc(m: f64, mc: f64) -> f64 {
    if m == 0.0 {
        return std::f64::consts::FRAC_PI_2;
    }
    if mc < E_ASYMPTOTIC_MC {
        return 1.0 + 0.25 * mc * (16f64.ln() - mc.ln() - 1.0);
    }
    (mc / 3.0) * (rd(0.0, mc, 1.0) + rd(0.0, 1.0, mc))
}

/// Pi(n | m) given K(m); n < 1 is checked here.
pub(crate) fn complete_pi_mc(n: f64, m: f64, mc: f64, k: f64) -> Result<f64, EllipticError> {
    check_finite("n", n)?;
    if n >= 1.0 {
        return Err(EllipticError::CharacteristicOutOfRange { n });
    }
    let val = if n == 0.0 {
        k
    } else if n > 0.0 {
        // DLMF 19.25.2 with R_F(0, mc, 1) = K; both terms positive.
        k + (n / 3.0) * rj(0.0, mc, 1.0, 1.0 - n)
    } else {
        // n < 0: the direct form K + (n/3) R_J cancels. A&S 17.7.17 maps n to
        // N = (m - n)/(1 - n) in (m, 1) with 1 - N = mc/(1 - n), and
        // Pi(n) = (-n/(m - n)) (mc/(1 - n)) Pi(N) + (m/(m - n)) K, all terms positive.
        let omn = 1.0 - n;
        let mmn = m - n;
        let one_minus_big_n = mc / omn;
        if one_minus_big_n < 1e-300 {
            // The first term is O(sqrt(mc/(1 - n))) relative to the second; dropping it avoids
            // R_J at an underflowed p.
            return finite_or_overflow("Pi(n | m)", (m / mmn) * k);
        }
        let big_n = mmn / omn;
        let pi_big = k + (big_n / 3.0) * rj(0.0, mc, 1.0, one_minus_big_n);
        (-n / mmn) * one_minus_big_n * pi_big + (m / mmn) * k
    };
    finite_or_overflow("Pi(n | m)", val)
}

fn finite_or_overflow(what: &'static str, v: f64) -> Result<f64, EllipticError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(EllipticError::Overflow { what })
    }
}

/// K(m), m = k^2 in [0, 1).
pub fn ellipk(m: f64) -> Result<f64, EllipticError> {
    Ok(Jacobi::new(m)?.quarter_period())
}

/// K from mc = 1 - m in (0, 1].
pub fn ellipk_mc(mc: f64) -> Result<f64, EllipticError> {
    Ok(Jacobi::from_mc(mc)?.quarter_period())
}

/// E(m), m = k^2 in [0, 1).
pub fn ellipe(m: f64) -> Result<f64, EllipticError> {
    check_m(m)?;
    Ok(complete_e_mc(m, 1.0 - m))
}

/// E from mc = 1 - m in (0, 1].
pub fn ellipe_mc(mc: f64) -> Result<f64, EllipticError> {
    check_mc(mc)?;
    Ok(complete_e_mc(1.0 - mc, mc))
}

/// Pi(n | m) = int_0^{pi/2} dt / ((1 - n sin^2 t) sqrt(1 - m sin^2 t)), n < 1, 0 <= m < 1.
pub fn ellippi(n: f64, m: f64) -> Result<f64, EllipticError> {
    check_finite("n", n)?;
    let j = Jacobi::new(m)?;
    j.complete_pi(n)
}

/// Pi(n | m) from mc = 1 - m in (0, 1], n < 1.
pub fn ellippi_mc(n: f64, mc: f64) -> Result<f64, EllipticError> {
    check_finite("n", n)?;
    let j = Jacobi::from_mc(mc)?;
    j.complete_pi(n)
}

/// Amplitude reduction phi = j pi + phi_r, |phi_r| <= pi/2: returns (j, sin phi_r, cos phi_r >= 0).
///
/// sin and cos are taken of the original phi (libm reduces exactly), and j is corrected so that
/// cos phi_r >= 0 holds exactly: a wrong j next to phi_r = +-pi/2 would reflect the amplitude
/// about pi/2, which costs ~delta/sqrt(mc) when mc is tiny.
fn reduce_amplitude(phi: f64) -> (f64, f64, f64) {
    let mut j = (phi * std::f64::consts::FRAC_1_PI).round();
    let (s0, c0) = phi.sin_cos();
    let odd = (j * 0.5).fract() != 0.0;
    let (mut s, mut c) = if odd { (-s0, -c0) } else { (s0, c0) };
    if c < 0.0 {
        if s > 0.0 {
            j += 1.0;
        } else {
            j -= 1.0;
        }
        s = -s;
        c = -c;
    }
    (j, s, c)
}

/// Incomplete F(phi | m) from mc, any real phi (F(phi + pi) = F(phi) + 2K).
pub fn ellipf_inc_mc(phi: f64, mc: f64) -> Result<f64, EllipticError> {
    check_finite("phi", phi)?;
    check_mc(mc)?;
    let (j, s, c) = reduce_amplitude(phi);
    let d = (c * c + mc * s * s).sqrt();
    let mut v = if s == 0.0 {
        s
    } else {
        s * super::carlson::rf_sq(c, d)
    };
    if j != 0.0 {
        v += 2.0 * j * ellipk_mc(mc)?;
    }
    finite_or_overflow("F(phi | m)", v)
}

/// Incomplete E(phi | m) from mc, any real phi (E(phi + pi) = E(phi) + 2E).
pub fn ellipe_inc_mc(phi: f64, mc: f64) -> Result<f64, EllipticError> {
    check_finite("phi", phi)?;
    check_mc(mc)?;
    let m = 1.0 - mc;
    let (j, s, c) = reduce_amplitude(phi);
    let d = (c * c + mc * s * s).sqrt();
    let mut v = e_from_scd(m, mc, s, c, d);
    if j != 0.0 {
        v += 2.0 * j * complete_e_mc(m, mc);
    }
    finite_or_overflow("E(phi | m)", v)
}

/// Incomplete Pi(n; phi | m) from mc, n < 1, any real phi (Pi(n; phi + pi) = Pi(n; phi) + 2 Pi(n)).
pub fn ellippi_inc_mc(n: f64, phi: f64, mc: f64) -> Result<f64, EllipticError> {
    check_finite("n", n)?;
    check_finite("phi", phi)?;
    check_mc(mc)?;
    if n >= 1.0 {
        return Err(EllipticError::CharacteristicOutOfRange { n });
    }
    let m = 1.0 - mc;
    let (j, s, c) = reduce_amplitude(phi);
    let d = (c * c + mc * s * s).sqrt();
    let mut v = pi_from_scd(n, m, mc, s, c, d);
    if j != 0.0 {
        v += 2.0 * j * ellippi_mc(n, mc)?;
    }
    finite_or_overflow("Pi(n; phi | m)", v)
}

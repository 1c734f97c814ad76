//! Thin wrappers over the Carlson symmetric integrals of the `ellip` crate.
//!
//! Every call site passes arguments that `ellip` accepts (non-negative, at most one zero, finite),
//! so an `Err` cannot occur for valid input; it is mapped to NaN so that the public functions,
//! which check their results, turn it into a typed error instead of panicking.

#[inline]
pub(crate) fn rf(x: f64, y: f64, z: f64) -> f64 {
    ellip::elliprf(x, y, z).unwrap_or(f64::NAN)
}

#[inline]
pub(crate) fn rd(x: f64, y: f64, z: f64) -> f64 {
    ellip::elliprd(x, y, z).unwrap_or(f64::NAN)
}

#[inline]
pub(crate) fn rj(x: f64, y: f64, z: f64, p: f64) -> f64 {
    ellip::elliprj(x, y, z, p).unwrap_or(f64::NAN)
}

/// Below this value of c^2 + d^2 the squares may underflow (only for mc below ~1e-200), and the
/// leading asymptotic forms used instead are exact to O((c^2 + d^2) ln) relative.
pub(crate) const TINY_SQ: f64 = 1e-200;

/// Offset used to evaluate the constant term of R_J(x, y, 1, p) as x, y -> 0.
const RJ_EPS: f64 = 1e-100;

/// R_F(c^2, d^2, 1) for c, d >= 0, not both zero.
#[inline]
pub(crate) fn rf_sq(c: f64, d: f64) -> f64 {
    let (x, y) = (c * c, d * d);
    if x + y < TINY_SQ {
        // R_F(x, y, 1) = ln(4/(sqrt x + sqrt y)) + O((x + y) ln(x + y)).
        return (4.0 / (c + d)).ln();
    }
    rf(x, y, 1.0)
}

/// R_D(c^2, 1, d^2) for c >= 0, d > 0.
#[inline]
pub(crate) fn rd_sq(c: f64, d: f64) -> f64 {
    let (x, y) = (c * c, d * d);
    if x + y < TINY_SQ {
        // For x, z -> 0: R_D(x, 1, z) = 3/(sqrt z (sqrt x + sqrt z)) (1 + O(z ln z)).
        return 3.0 / (d * (c + d));
    }
    rd(x, 1.0, y)
}

/// R_J(c^2, d^2, 1, p) for c, d >= 0 not both zero, p > 0.
#[inline]
pub(crate) fn rj_sq(c: f64, d: f64, p: f64) -> f64 {
    let (x, y) = (c * c, d * d);
    if x + y < TINY_SQ {
        // As x, y -> 0 the only singular part is (3/p) ln(1/(sqrt x + sqrt y)); match it to a
        // value at x = y = RJ_EPS where nothing underflows.
        let sq = RJ_EPS.sqrt();
        return rj(RJ_EPS, RJ_EPS, 1.0, p) + (3.0 / p) * (2.0 * sq / (c + d)).ln();
    }
    rj(x, y, 1.0, p)
}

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

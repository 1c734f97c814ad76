//! Named numerical tolerances used across the library and its tests.
//!
//! Each constant says what it bounds and why it has the value it has.

/// Machine epsilon of `f64` (2^-52), the unit of the accuracy statements in this crate.
pub const EPS: f64 = f64::EPSILON;

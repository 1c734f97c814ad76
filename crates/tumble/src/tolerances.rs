//! Named numerical tolerances used across the library and its tests.
//!
//! Each constant says what it bounds and why it has the value it has.

/// Machine epsilon of `f64` (2^-52), the unit of the accuracy statements in this crate.
pub const EPS: f64 = f64::EPSILON;

/// Relative slack (of `I_s`) allowed when `M^2/2E` computed from rounded inputs falls just outside
/// `[I_l, I_s]`: a handful of roundings in `M^2/(2E)` or in a sum of three squares.
pub const M2E_RANGE_SLACK: f64 = 8.0 * EPS;

/// Relative slack (of `I_s`) on the triangle inequality `I_l + I_i >= I_s`: a flat plate meets it
/// with equality, and moments typed to 16 digits can miss it by a few roundings.
pub const MOMENT_TRIANGLE_SLACK: f64 = 8.0 * EPS;

/// Below this complementary parameter `1 - k^2`, the dynamics hands `mc` (computed from the gaps
/// without cancellation) to the elliptic routines instead of `m`.
pub const MC_SWITCH: f64 = 0.5;

/// Relative slack on the minimum period ratio of a mode: a requested ratio below the bound by at
/// most this much (rounding of the inputs) is taken as principal-axis rotation.
pub const RATIO_BOUND_SLACK: f64 = 64.0 * EPS;

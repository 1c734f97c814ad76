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

/// Levenberg-Marquardt of the Fourier fits stops when an accepted step lowers chi-square by less
/// than this fraction: far below any chi-square difference that changes a model choice
/// (BIC differences of order 1 in chi-square ~ N).
pub const FIT_LM_REL_CHI2_CHANGE: f64 = 1e-12;

/// Iteration cap of the Fourier-fit Levenberg-Marquardt; started from a grid optimum it converges
/// in 3-10 iterations (quadratically near the minimum).
pub const FIT_LM_MAX_ITERATIONS: usize = 100;

/// A Fourier term is "significant" when its amplitude exceeds this many standard errors: for a
/// term that is really absent, `A/sigma_A` is Rayleigh-distributed and exceeds 3 with probability
/// `exp(-9/2) = 1.1%`.
pub const FIT_SIGNIFICANT_TERM_SNR: f64 = 3.0;

/// The second period is called for when the BIC of the best single-period fit exceeds that of the
/// best two-period fit by more than this: 10 is "very strong" evidence on the scale of Kass &
/// Raftery (1995), a likelihood ratio of ~150.
pub const FIT_BIC_STRONG_EVIDENCE: f64 = 10.0;

/// Two-period designs whose base frequencies combine (`|a f1 + b f2|`, `|a| + |b| <= 2 order`) to
/// less than this fraction of the resolution `1/T` are degenerate (two columns are one sinusoid
/// over the span) and are not fitted.
pub const FIT_MIN_COMBINATION_RESOLUTIONS: f64 = 0.5;

/// A single-period fit with one maximum per cycle and a peak-to-peak amplitude above this is read
/// as half of a double-peaked rotation lightcurve: an elongated body gives two maxima per
/// rotation, while albedo markings on a near-spheroid rarely vary the brightness by more than
/// ~0.1 mag (Ceres: 0.04 mag, single-peaked). Between the two the choice is ambiguous and the
/// fitted period is kept.
pub const MONOMODAL_MAX_AMPLITUDE_MAG: f64 = 0.15;

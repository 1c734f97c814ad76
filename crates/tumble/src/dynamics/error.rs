//! Errors of the dynamics module.

use super::{Convention, Mode};
use crate::elliptic::EllipticError;

/// Everything that can be wrong with a body, a spin state or a period request.
///
/// Each variant carries the offending values, so a front end can say what was wrong and by how much.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum DynamicsError {
    /// A semi-axis is zero, negative or not finite.
    #[error("semi-axis {index} must be a positive finite length in km, got {value}")]
    InvalidSemiAxis { index: usize, value: f64 },
    /// A principal moment is zero, negative or not finite.
    #[error("principal moment {index} must be a positive finite value in km^2, got {value}")]
    InvalidMoment { index: usize, value: f64 },
    /// The moments violate the triangle inequality `I_l + I_i >= I_s` of every rigid body.
    #[error(
        "moments (I_l, I_i, I_s) = ({i_l}, {i_i}, {i_s}) km^2 violate the triangle inequality \
         I_l + I_i >= I_s by {excess} km^2: no rigid body has them"
    )]
    TriangleInequality {
        i_l: f64,
        i_i: f64,
        i_s: f64,
        excess: f64,
    },
    /// The body is a sphere (all moments equal): every rotation is about a principal axis and
    /// there is no precession, so the component periods are undefined.
    #[error(
        "the body is a sphere (I_l = I_i = I_s = {moment} km^2): it can only spin uniformly, \
         with period 2 pi I/M, and has no NPA component periods"
    )]
    Sphere { moment: f64 },
    /// A state on an axis of a degenerate principal plane (e.g. an oblate body spinning about an
    /// axis in its equatorial plane): uniform rotation, no P_psi.
    #[error(
        "M^2/2E = {m2e} km^2 equals a doubly degenerate moment: this is uniform rotation about \
         an axis of a symmetry plane and has no NPA component periods"
    )]
    DegeneratePlane { m2e: f64 },
    /// Energy per unit mass must be positive and finite.
    #[error("rotational energy E/mu must be a positive finite value in km^2/day^2, got {value}")]
    InvalidEnergy { value: f64 },
    /// Angular momentum per unit mass must be positive and finite.
    #[error("angular momentum M/mu must be a positive finite value in km^2/day, got {value}")]
    InvalidMomentum { value: f64 },
    /// `M^2/2E` must be positive and finite.
    #[error("M^2/2E must be a positive finite value in km^2, got {value}")]
    InvalidM2e { value: f64 },
    /// A period must be positive and finite.
    #[error("period {name} must be a positive finite value in days, got {value}")]
    InvalidPeriod { name: &'static str, value: f64 },
    /// The angular velocity vector has a non-finite component or is zero.
    #[error("body angular velocity must be finite and non-zero, got ({w_l}, {w_i}, {w_s}) rad/day")]
    InvalidOmega { w_l: f64, w_i: f64, w_s: f64 },
    /// `M^2/2E` lies outside `[I_l, I_s]`: no state of this body has these E and M.
    #[error(
        "M^2/2E = {m2e} km^2 lies outside [I_l, I_s] = [{i_l}, {i_s}] km^2 by {excess} km^2: \
         no rotation of this body has this energy and angular momentum"
    )]
    ImpossibleState {
        m2e: f64,
        i_l: f64,
        i_s: f64,
        excess: f64,
    },
    /// The state is exactly on the separatrix `M^2/2E = I_i`: the motion is asymptotic and its
    /// periods are infinite.
    #[error(
        "M^2/2E = I_i = {m2e} km^2: the state is on the separatrix, where P_psi is infinite \
         (the motion is asymptotic to rotation about the intermediate axis)"
    )]
    Separatrix { m2e: f64 },
    /// The requested mode does not exist for this body (e.g. LAM of an oblate body with I_l = I_i).
    #[error("{mode} does not exist for this body: {reason}")]
    ModeUnavailable { mode: Mode, reason: &'static str },
    /// A requested period ratio is below the minimum that the mode admits for this shape.
    #[error(
        "{mode}: P_psi/P_phi_{convention} = {ratio:.9} is below the minimum {min_ratio:.9} that this \
         shape admits ({bound}) by {shortfall:.3e} (the minimum is principal-axis rotation)"
    )]
    RatioBelowBound {
        mode: Mode,
        convention: Convention,
        ratio: f64,
        min_ratio: f64,
        shortfall: f64,
        bound: &'static str,
    },
    /// The mode name was not recognised.
    #[error("unknown rotation mode {0:?}: expected \"LAM\" or \"SAM\"")]
    UnknownMode(String),
    /// The convention name was not recognised.
    #[error("unknown Euler-angle convention {0:?}: expected \"L\" or \"S\"")]
    UnknownConvention(String),
    /// The root finder of the inverse problem did not converge (should not happen; report it).
    #[error("inverse problem did not converge for P_psi/P_phi = {ratio} in {mode}")]
    NoConvergence { mode: Mode, ratio: f64 },
    /// An elliptic routine refused its input.
    #[error(transparent)]
    Elliptic(#[from] EllipticError),
}

//! Physical readings of two fitted lightcurve base frequencies.
//!
//! A two-period Fourier fit of a lightcurve gives two base frequencies `f1`, `f2` (c/d) and the
//! significant terms `(j, k)` of `j f1 + k f2`. [`interpret`] lists every way these can be the
//! component frequencies of a torque-free triaxial ellipsoid, and says for each whether some shape
//! in a range of axis ratios admits it, which state it is, and which fitted terms the ellipsoid
//! could never produce under it.
//!
//! # Readings
//!
//! A reading chooses
//! - which base is the precession frequency `f_phi` ([`Reading::phi_from`]); the other is `f_psi`
//!   or a multiple of it;
//! - the **psi multiplier** `q` (1 or 2): the base is `q f_psi`, i.e. `P_psi = q / f_base`. A
//!   triaxial ellipsoid's lightcurve contains psi, in the convention where psi circulates (L for
//!   LAM, S for SAM), only at even multiples (the selection rule of [`crate::signatures`]), so the
//!   lowest psi-like frequency a fit finds is often `2/P_psi`;
//! - the mode (LAM or SAM) and the convention (L or S) in which `f_phi` is measured.
//!
//! With both bases and the multiplier, 2 x 2 x 2 x 2 = 16 readings (8 without multiplier 2,
//! [`InterpretOptions::psi_harmonics`]).
//!
//! # Eq (10) and the signs
//!
//! `P_psi` is the same in both conventions (eq 9), and with **all periods positive**
//! `1/P_phi_S = 1/P_phi_L + 1/P_psi` (eq 10) in both modes. This was checked against the dynamics
//! code (tests/interpretation.rs, `sign_facts_of_the_dynamics`): in LAM `psi_L` circulates forward
//! (+1 turn per `P_psi`) and eq (11) holds as a signed rate sum; in SAM `psi_S` circulates
//! *backwards* (-1 turn per `P_psi`), `psi_L` librates, and yet `phi_S` still gains exactly one turn
//! per `P_psi` on `phi_L`, so eq (10) holds with the positive `P_psi` while the signed eq (11) does
//! not. Hence
//! - an L reading gives `P_phi_S = 1/(f_phi + f_psi)`;
//! - an S reading gives `P_phi_L = 1/(f_phi - f_psi)`, which needs `f_phi > f_psi`. Otherwise the
//!   reading is impossible for every shape (its `P_phi_L` would be negative or infinite, and its
//!   ratio `P_psi/P_phi_S <= 1` lies below every minimum: > 1 in LAM (A59), > 2 in SAM (A85)); it is
//!   still listed, with `p_phi_l_days = NaN` (`null` in JSON) and the reason.
//!
//! # Ratio bounds and admissibility
//!
//! At fixed shape the ratio `P_psi/P_phi` depends only on `M^2/2E` and grows monotonically from its
//! principal-axis minimum to infinity at the separatrix ([`crate::dynamics::ratio_bound`]):
//!
//! | mode, convention | minimum of `P_psi/P_phi` |
//! |---|---|
//! | LAM, S | (A57) `R = sqrt(I_i I_s / ((I_i - I_l)(I_s - I_l)))` |
//! | LAM, L | `R - 1` (A57 with eq 12) |
//! | SAM, S | (A83) `Q = 1 + sqrt(I_l I_i / ((I_s - I_i)(I_s - I_l)))` |
//! | SAM, L | `Q - 1` (A83 with eq 12) |
//!
//! So a reading (mode, convention, `P_phi`, `P_psi`) is admissible for a shape iff
//! `P_psi/P_phi >= min_ratio(shape)`; the energy then only sets the absolute periods (at fixed
//! `M^2/2E` every period scales as `E^{-1/2}`). The test uses the solver's own rounding slack,
//! [`crate::tolerances::RATIO_BOUND_SLACK`], so that every admitted shape also solves.
//!
//! **Shapes.** With `a = 1 >= b >= c` and `beta = b/a`, `gamma = c/a`, the moments are
//! `(I_l, I_i, I_s) = (beta^2 + gamma^2, 1 + gamma^2, 1 + beta^2)/5`, and
//! - `R^2 = (1 + beta^2)(1 + gamma^2) / ((1 - beta^2)(1 - gamma^2))` grows with both `beta` and
//!   `gamma`: the LAM minimum over a range is at its smallest `b/a` and `c/a`;
//! - `(Q - 1)^2 = (beta^2 + gamma^2)(1 + gamma^2) / ((beta^2 - gamma^2)(1 - gamma^2))` falls with
//!   `beta` (its only `beta`-dependent part is `(beta^2 + gamma^2)/(beta^2 - gamma^2) =
//!   1 + 2 gamma^2/(beta^2 - gamma^2)`) and grows with `gamma` (every factor does): the SAM minimum
//!   is at the largest `b/a` and the smallest `c/a`.
//!
//! (These are the paper's A58 and A84 in axis lengths.) The L-convention minima are one less and
//! have the same minimisers.
//!
//! The scan uses a uniform grid of `n = grid_points` values per axis, `lo + (hi - lo) (i/(n - 1))`
//! for `i < n - 1` and exactly `hi` last (one value if `lo = hi`), over the part of the range where
//! `c <= b` is possible (`b/a` from `max(b_lo, c_lo)`, `c/a` up to `min(c_hi, b_hi)`), and keeps the
//! shapes with `c <= b`. Both extremal corners are grid points, so the smallest minimum over the grid
//! ([`Reading::min_ratio_over_range`]) is the infimum over the whole continuous range, and
//! [`Reading::admissible`] is exact for the range, not an artefact of the grid. Shapes on which the
//! mode does not exist (spheres; oblate `b = a` for LAM, prolate `c = b` for SAM) are skipped: the
//! [`Reading::admissible_fraction`] is over the grid shapes that have the mode. A reading is also
//! admissible when the nominal shape, if given, admits it (even outside the range).
//!
//! # The solved state
//!
//! For an admissible reading the state is solved ([`SpinState::from_periods_l`] /
//! [`SpinState::from_periods_s`], the single-mode route of `solve_periods_l` / `solve_periods_s`)
//! at the nominal shape if one is given and admits the reading, else at the admissible grid shape
//! nearest (in `(b/a, c/a)`) to the centroid of the admissible grid shapes, with `a = 1 km`.
//! Absolute size does not matter for what is reported: scaling the body by `lambda` scales the
//! moments per unit mass by `lambda^2`, and the same periods are met with the same `M^2/2E / I`
//! (so the same x, k^2 and nutation) and `E, M` scaled by `lambda^2` (the body rates are unchanged).
//! Only [`SolvedReading::energy_km2_per_day2`] and [`SolvedReading::momentum_km2_per_day`] depend on
//! it. The solved state's periods must reproduce the input to `SOLVE_CHECK_REL_TOL` = 1e-9, else the
//! reading carries [`Reading::solve_error`] and no state.
//!
//! The nutation range is the closed form of `theta` in the reading's convention: with
//! `u = I_l (I_s - M^2/2E)` and `v = I_s (M^2/2E - I_l)` (`u + v = (M^2/2E)(I_s - I_l)`),
//! `cos theta_L = sqrt(u/(u+v)) dn` (LAM, eq 2) or `cn` (SAM, eq 5), and `cos theta_S =
//! sqrt(v/(u+v)) cn` (LAM, A37) or `dn` (SAM, A67), with `dn` in `[sqrt(1 - k^2), 1]` and `cn` in
//! `[-1, 1]`; on the mirror branch the `dn` cases are reflected to `pi - theta`.
//!
//! # Forbidden terms
//!
//! Under a reading the fitted term `j f1 + k f2` is `n f_phi + m f_psi` in the reading's convention
//! (`(n, m) = (j, q k)` if `f_phi = f1`, `(k, q j)` if `f_phi = f2`). Eq (10) turns an S-convention
//! pair into L: `n_L = n_S`, `m_L = m_S + n_S` (the inverse of `m_S = m_L - n_L` in
//! [`crate::signatures`]). A term is forbidden when
//! [`crate::signatures::ellipsoid_forbids`]`(mode, n_L, m_L)`: a triaxial ellipsoid in that mode
//! cannot produce it (LAM: odd `m_L`; SAM: odd `m_S`).
//!
//! # Order
//!
//! Admissible readings first; then fewer forbidden terms; then multiplier 1 before 2; then larger
//! admissible fraction (a stable sort, so ties keep the enumeration order F1 before F2, LAM before
//! SAM, L before S).
//!
//! See [`interpret`] for an example.

use std::f64::consts::PI;
use std::fmt::Write as _;

use crate::dynamics::{Body, Convention, DynamicsError, Mode, Periods, SpinState, ratio_bound};
use crate::signatures::ellipsoid_forbids;
use crate::tolerances::RATIO_BOUND_SLACK;

/// Relative agreement required between a solved state's periods (`P_phi` of the reading's
/// convention and `P_psi`) and the reading's. The inverse problem bisects to the last bit of the
/// state variable and then rescales the energy exactly, so it recovers its inputs to ~1e-13 even
/// for ratios a few units above the bound (tests/dynamics_properties.rs uses 1e-12); 1e-9 leaves
/// three decades for states close to the separatrix, where the ratio is logarithmically
/// insensitive to x, and still flags a solver that returns a wrong root.
pub(crate) const SOLVE_CHECK_REL_TOL: f64 = 1e-9;

/// Default number of grid values per axis of the shape scan.
pub(crate) const DEFAULT_GRID_POINTS: usize = 25;

/// Largest accepted `grid_points`: the scan holds up to `grid_points^2` shapes with four bounds each
/// (400 -> 160 000 shapes, ~20 MB, tens of ms), enough to resolve axis ratios to 0.25 %.
pub const MAX_GRID_POINTS: usize = 400;

/// A range of axis ratios of an ellipsoid `a >= b >= c`: `b/a` and `c/a` each in `[lo, hi]`, both in
/// `(0, 1]`; only shapes with `c <= b` are considered.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct AxisRatioRange {
    pub b_over_a: [f64; 2],
    pub c_over_a: [f64; 2],
}

impl Default for AxisRatioRange {
    /// `[0.1, 1.0]` for both ratios.
    fn default() -> Self {
        AxisRatioRange {
            b_over_a: [0.1, 1.0],
            c_over_a: [0.1, 1.0],
        }
    }
}

/// Options of [`interpret`].
#[derive(Debug, Clone, PartialEq)]
pub struct InterpretOptions {
    /// Shapes scanned for admissibility (default `[0.1, 1]` for both ratios).
    pub axis_ratios: AxisRatioRange,
    /// Grid values per axis, `2..=MAX_GRID_POINTS` (default 25).
    pub grid_points: usize,
    /// A shape believed in (semi-axes in km, any order): checked for every reading, and used for the
    /// solved state when it admits the reading.
    pub nominal_semi_axes_km: Option<[f64; 3]>,
    /// Also list the readings with psi multiplier 2 (`P_psi = 2/f_base`), default true.
    pub psi_harmonics: bool,
}

impl Default for InterpretOptions {
    fn default() -> Self {
        InterpretOptions {
            axis_ratios: AxisRatioRange::default(),
            grid_points: DEFAULT_GRID_POINTS,
            nominal_semi_axes_km: None,
            psi_harmonics: true,
        }
    }
}

/// One of the two fitted base frequencies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum Base {
    F1,
    F2,
}

impl Base {
    fn name(self) -> &'static str {
        match self {
            Base::F1 => "f1",
            Base::F2 => "f2",
        }
    }
    fn other(self) -> Base {
        match self {
            Base::F1 => Base::F2,
            Base::F2 => Base::F1,
        }
    }
}

/// Where the shape of a [`SolvedReading`] came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum ShapeSource {
    /// [`InterpretOptions::nominal_semi_axes_km`], which admits the reading.
    Nominal,
    /// The admissible grid shape nearest the centroid of the admissible grid shapes (a = 1 km).
    GridCentroid,
}

/// One physical reading of the two base frequencies (see the module docs).
#[derive(Debug, Clone, serde::Serialize)]
pub struct Reading {
    pub mode: Mode,
    /// Convention of `p_phi_days` (and of `ratio`).
    pub convention: Convention,
    /// The base read as `f_phi`; the other base is `psi_multiplier * f_psi`.
    pub phi_from: Base,
    /// 1: the other base is `f_psi`; 2: it is `2 f_psi`.
    pub psi_multiplier: u32,
    /// `P_phi` in `convention`, days.
    pub p_phi_days: f64,
    pub p_psi_days: f64,
    /// `P_phi_L`, days; NaN (JSON `null`) for an S reading with `f_phi <= f_psi` (impossible).
    pub p_phi_l_days: f64,
    pub p_phi_s_days: f64,
    /// `P_psi / P_phi` in `convention`.
    pub ratio: f64,
    /// The paper's equation behind the minimum ratio, e.g. "A57 with eq 12".
    pub bound: &'static str,
    /// True if some shape of the range, or the nominal shape, admits the reading.
    pub admissible: bool,
    /// Fraction of the grid shapes that have the mode and admit the reading.
    pub admissible_fraction: f64,
    /// Number of grid shapes on which the mode exists (the fraction's denominator).
    pub grid_shapes: usize,
    /// Number of those that admit the reading.
    pub admissible_shapes: usize,
    /// `[min, max]` of `b/a` over the admissible grid shapes.
    pub admissible_b_over_a: Option<[f64; 2]>,
    /// `[min, max]` of `c/a` over the admissible grid shapes.
    pub admissible_c_over_a: Option<[f64; 2]>,
    /// Smallest minimum ratio over the range (the infimum over the continuous range, attained at a
    /// corner; see the module docs); `None` if the mode exists on no shape of the range.
    pub min_ratio_over_range: Option<f64>,
    /// `(b/a, c/a)` where `min_ratio_over_range` is attained.
    pub min_ratio_at: Option<[f64; 2]>,
    /// Minimum ratio of the nominal shape (`None` without one, or if the mode does not exist there).
    pub nominal_min_ratio: Option<f64>,
    /// Whether the nominal shape admits the reading (`None` without a nominal shape).
    pub nominal_admissible: Option<bool>,
    /// Why the reading is inadmissible.
    pub reason: Option<String>,
    /// The solved state, for an admissible reading whose solve succeeded.
    pub state: Option<SolvedReading>,
    /// Why an admissible reading has no state (solver error or periods not reproduced).
    pub solve_error: Option<String>,
    /// The significant terms `(j, k)` a triaxial ellipsoid in this mode cannot produce.
    pub forbidden_terms: Vec<(i32, i32)>,
    /// e.g. "LAM, L: P_phi_L = 1/f1 = 4.10 h, P_psi = 2/f2 = 11.8 h, P_phi_S = 3.05 h".
    pub description: String,
}

impl Reading {
    /// The full [`SpinState`] of the solved reading (solved again from its shape and periods), for
    /// simulation; `None` if the reading has no solved state.
    pub fn spin_state(&self) -> Option<Result<SpinState, DynamicsError>> {
        let solved = self.state.as_ref()?;
        Some(
            Body::from_semi_axes_km(solved.semi_axes_km).and_then(|body| {
                solve_one(
                    &body,
                    self.mode,
                    self.convention,
                    self.p_phi_days,
                    self.p_psi_days,
                )
            }),
        )
    }
}

/// The rotation state of an admissible reading.
#[derive(Debug, Clone, serde::Serialize)]
pub struct SolvedReading {
    /// Sorted semi-axes `a >= b >= c`, km (a = 1 km for a grid shape).
    pub semi_axes_km: [f64; 3],
    pub shape_source: ShapeSource,
    /// State variable of docs/CONVENTIONS.md: 0 principal-axis rotation, -> 1 the separatrix.
    pub x: f64,
    /// Elliptic parameter m = k^2 (not the modulus).
    pub k2: f64,
    /// `1 - k^2`, computed without cancellation.
    pub k2_complement: f64,
    /// `M^2/2E` per unit mass, km^2 (scales with size^2).
    pub m2e_km2: f64,
    /// `E/mu`, km^2/day^2 (scales with size^2).
    pub energy_km2_per_day2: f64,
    /// `M/mu`, km^2/day (scales with size^2).
    pub momentum_km2_per_day: f64,
    /// `P_theta` in the reading's convention, days.
    pub p_theta_days: f64,
    /// Nutation range of theta in the reading's convention, degrees.
    pub theta_min_deg: f64,
    pub theta_max_deg: f64,
    /// All component periods of the state, both conventions.
    pub periods: Periods,
}

/// Bad input to [`interpret`].
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum InterpretError {
    /// A base frequency is not positive and finite.
    #[error("base frequency {name} = {value} c/d must be positive and finite")]
    InvalidFrequency { name: &'static str, value: f64 },
    /// The two bases are equal: not a two-period fit.
    #[error(
        "the base frequencies are equal (f1 = f2 = {f_cpd} c/d): a two-period reading needs two"
    )]
    EqualFrequencies { f_cpd: f64 },
    /// An axis-ratio interval is out of `(0, 1]` or reversed.
    #[error("axis-ratio range {name} = [{lo}, {hi}]: {reason}")]
    InvalidAxisRatioRange {
        name: &'static str,
        lo: f64,
        hi: f64,
        reason: &'static str,
    },
    /// No shape of the range has `c <= b`.
    #[error("no shape of the range has c <= b: c/a starts at {c_lo}, above the largest b/a {b_hi}")]
    EmptyShapeRange { b_hi: f64, c_lo: f64 },
    /// `grid_points` outside `2..=MAX_GRID_POINTS`.
    #[error("grid_points = {grid_points} must be in {min}..={max}")]
    InvalidGridPoints {
        grid_points: usize,
        min: usize,
        max: usize,
    },
    /// The nominal shape is not a valid ellipsoid, or is a sphere (which has no NPA rotation).
    #[error("nominal semi-axes {semi_axes_km:?} km: {source}")]
    InvalidNominalShape {
        semi_axes_km: [f64; 3],
        source: DynamicsError,
    },
    /// A significant term's image `(n_L, m_L)` does not fit in i32.
    #[error("term ({j}, {k}) is too large: its L-convention image overflows i32")]
    TermOutOfRange { j: i32, k: i32 },
    /// An unexpected failure of the bounds (should not happen; report it).
    #[error(transparent)]
    Dynamics(#[from] DynamicsError),
}

fn mode_index(mode: Mode) -> usize {
    match mode {
        Mode::Lam => 0,
        Mode::Sam => 1,
    }
}

fn conv_index(convention: Convention) -> usize {
    match convention {
        Convention::L => 0,
        Convention::S => 1,
    }
}

const MODES: [Mode; 2] = [Mode::Lam, Mode::Sam];
const CONVENTIONS: [Convention; 2] = [Convention::L, Convention::S];

/// Minimum ratio of a body for a mode and convention; `None` where the mode does not exist.
fn min_ratio_of(
    body: &Body,
    mode: Mode,
    convention: Convention,
) -> Result<Option<f64>, DynamicsError> {
    match ratio_bound(body, mode, convention) {
        Ok(b) => Ok(Some(b.min_ratio)),
        Err(DynamicsError::Sphere { .. } | DynamicsError::ModeUnavailable { .. }) => Ok(None),
        Err(e) => Err(e),
    }
}

/// The solver's admission test: the ratio may fall short of the bound by rounding only.
fn admits(ratio: f64, min_ratio: f64) -> bool {
    min_ratio - ratio <= RATIO_BOUND_SLACK * min_ratio
}

/// One shape of the scan with its cached bounds `[mode][convention]`.
struct GridShape {
    b: f64,
    c: f64,
    min_ratio: [[Option<f64>; 2]; 2],
}

struct ShapeScan {
    b_range: [f64; 2],
    c_range: [f64; 2],
    shapes: Vec<GridShape>,
}

fn grid_values(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    if lo == hi {
        return vec![lo];
    }
    let last = (n - 1) as f64;
    (0..n)
        .map(|i| {
            if i + 1 == n {
                hi
            } else {
                lo + (hi - lo) * (i as f64 / last)
            }
        })
        .collect()
}

fn validate_range(name: &'static str, [lo, hi]: [f64; 2]) -> Result<(), InterpretError> {
    let bad = |reason| {
        Err(InterpretError::InvalidAxisRatioRange {
            name,
            lo,
            hi,
            reason,
        })
    };
    if !(lo.is_finite() && hi.is_finite()) {
        return bad("limits must be finite");
    }
    if !(lo > 0.0 && hi <= 1.0) {
        return bad("limits must lie in (0, 1]");
    }
    if lo > hi {
        return bad("lower limit above upper limit");
    }
    Ok(())
}

impl ShapeScan {
    fn new(range: &AxisRatioRange, n: usize) -> Result<ShapeScan, InterpretError> {
        let [b_lo, b_hi] = range.b_over_a;
        let [c_lo, c_hi] = range.c_over_a;
        // Only c <= b is wanted: trim both intervals to where it is possible, so that the corners
        // holding the smallest bounds (module docs) are grid points.
        let b_range = [b_lo.max(c_lo), b_hi];
        let c_range = [c_lo, c_hi.min(b_hi)];
        let (bs, cs) = (
            grid_values(b_range[0], b_range[1], n),
            grid_values(c_range[0], c_range[1], n),
        );
        let mut shapes = Vec::with_capacity(bs.len() * cs.len());
        for &b in &bs {
            for &c in cs.iter().filter(|&&c| c <= b) {
                let body = Body::from_semi_axes_km([1.0, b, c])?;
                let mut min_ratio = [[None; 2]; 2];
                for mode in MODES {
                    for conv in CONVENTIONS {
                        min_ratio[mode_index(mode)][conv_index(conv)] =
                            min_ratio_of(&body, mode, conv)?;
                    }
                }
                shapes.push(GridShape { b, c, min_ratio });
            }
        }
        Ok(ShapeScan {
            b_range,
            c_range,
            shapes,
        })
    }
}

/// What the scan says about one ratio.
struct ScanResult {
    grid_shapes: usize,
    admitted: usize,
    min: Option<(f64, [f64; 2])>,
    b_span: Option<[f64; 2]>,
    c_span: Option<[f64; 2]>,
    /// Admissible grid shape nearest the centroid of the admissible shapes.
    central: Option<[f64; 2]>,
}

fn scan(shapes: &ShapeScan, mode: Mode, convention: Convention, ratio: f64) -> ScanResult {
    let (mi, ci) = (mode_index(mode), conv_index(convention));
    let mut out = ScanResult {
        grid_shapes: 0,
        admitted: 0,
        min: None,
        b_span: None,
        c_span: None,
        central: None,
    };
    let widen = |span: &mut Option<[f64; 2]>, v: f64| {
        *span = Some(match *span {
            None => [v, v],
            Some([lo, hi]) => [lo.min(v), hi.max(v)],
        });
    };
    let (mut sum_b, mut sum_c) = (0.0, 0.0);
    for s in &shapes.shapes {
        let Some(min_ratio) = s.min_ratio[mi][ci] else {
            continue;
        };
        out.grid_shapes += 1;
        if out.min.is_none_or(|(m, _)| min_ratio < m) {
            out.min = Some((min_ratio, [s.b, s.c]));
        }
        if admits(ratio, min_ratio) {
            out.admitted += 1;
            widen(&mut out.b_span, s.b);
            widen(&mut out.c_span, s.c);
            sum_b += s.b;
            sum_c += s.c;
        }
    }
    if out.admitted > 0 {
        let n = out.admitted as f64;
        let (cb, cc) = (sum_b / n, sum_c / n);
        let mut best: Option<(f64, [f64; 2])> = None;
        for s in &shapes.shapes {
            if s.min_ratio[mi][ci].is_some_and(|m| admits(ratio, m)) {
                let d2 = (s.b - cb).powi(2) + (s.c - cc).powi(2);
                if best.is_none_or(|(d, _)| d2 < d) {
                    best = Some((d2, [s.b, s.c]));
                }
            }
        }
        out.central = best.map(|(_, p)| p);
    }
    out
}

/// The single-mode inverse problem in a convention (`solve_periods_l` / `solve_periods_s` solve
/// both modes by the same routine).
fn solve_one(
    body: &Body,
    mode: Mode,
    convention: Convention,
    p_phi_days: f64,
    p_psi_days: f64,
) -> Result<SpinState, DynamicsError> {
    match convention {
        Convention::L => SpinState::from_periods_l(body, mode, p_phi_days, p_psi_days),
        Convention::S => SpinState::from_periods_s(body, mode, p_phi_days, p_psi_days),
    }
}

/// Closed-form nutation range of theta in a convention, radians (module docs).
fn theta_range_rad(state: &SpinState, convention: Convention) -> (f64, f64) {
    let [i_l, i_i, i_s] = state.body().moments_km2();
    let x = state.x();
    // (M^2/2E - I_l, I_s - M^2/2E) from x without cancellation at its own end.
    let (low, high) = match state.mode() {
        Mode::Lam => {
            let low = x * (i_i - i_l);
            (low, (i_s - i_l) - low)
        }
        Mode::Sam => {
            let high = x * (i_s - i_i);
            ((i_s - i_l) - high, high)
        }
    };
    let u = i_l * high; // cos^2 theta_L amplitude times (u + v)
    let v = i_s * low; // cos^2 theta_S amplitude times (u + v)
    let (p, q) = match convention {
        Convention::L => (u, v),
        Convention::S => (v, u),
    };
    let theta_at_one = q.sqrt().atan2(p.sqrt());
    let dn_case = matches!(
        (state.mode(), convention),
        (Mode::Lam, Convention::L) | (Mode::Sam, Convention::S)
    );
    if dn_case {
        // cos theta = sign sqrt(p/(p+q)) dn, dn in [sqrt(1 - k^2), 1].
        let theta_far = (q + p * state.k2())
            .sqrt()
            .atan2((p * state.k2_complement()).sqrt());
        if state.branch_sign() < 0.0 {
            (PI - theta_far, PI - theta_at_one)
        } else {
            (theta_at_one, theta_far)
        }
    } else {
        // cos theta = sqrt(p/(p+q)) cn, cn in [-1, 1].
        (theta_at_one, PI - theta_at_one)
    }
}

/// `v` with three significant digits (e.g. 7.94, 14.8, 148).
fn sig3(v: f64) -> String {
    if !v.is_finite() || v == 0.0 {
        return format!("{v}");
    }
    let decimals = (2 - v.abs().log10().floor() as i32).max(0) as usize;
    format!("{v:.decimals$}")
}

/// `a` and `b` with the fewest decimals (3 to 12) that tell them apart.
fn distinct_pair(a: f64, b: f64) -> (String, String) {
    for d in 3..=12 {
        let (sa, sb) = (format!("{a:.d$}"), format!("{b:.d$}"));
        if sa != sb || d == 12 {
            return (sa, sb);
        }
    }
    unreachable!()
}

fn rel_diff(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Map a fitted term into L-convention `(n_L, m_L)` under a reading (module docs).
///
/// The fitted bases are `f_phi = f_{phi_from}` and `f_other = psi_num/psi_den * f_psi`; the readings
/// have `psi_den = 1`, so the image is always an integer pair, but a fractional relation would make
/// some terms non-integer: those are not a combination of `f_phi` and `f_psi` at all, so no
/// torque-free rotation produces them, and they are reported as forbidden (`Ok(None)`).
fn term_to_l(
    (j, k): (i32, i32),
    phi_from: Base,
    (psi_num, psi_den): (i64, i64),
    convention: Convention,
) -> Result<Option<(i32, i32)>, InterpretError> {
    let (j64, k64) = (i64::from(j), i64::from(k));
    let (n, other) = match phi_from {
        Base::F1 => (j64, k64),
        Base::F2 => (k64, j64),
    };
    let scaled = other * psi_num;
    if scaled % psi_den != 0 {
        return Ok(None);
    }
    let m = scaled / psi_den;
    let (n_l, m_l) = match convention {
        Convention::L => (n, m),
        Convention::S => (n, m + n),
    };
    match (i32::try_from(n_l), i32::try_from(m_l)) {
        (Ok(a), Ok(b)) => Ok(Some((a, b))),
        _ => Err(InterpretError::TermOutOfRange { j, k }),
    }
}

/// The checked options of [`interpret`]: the nominal shape's bounds, the body that names the
/// bounds, and the shape grid.
struct Prepared {
    nominal: Option<(Body, [[Option<f64>; 2]; 2])>,
    reference: Body,
    shapes: ShapeScan,
}

fn prepare(opts: &InterpretOptions) -> Result<Prepared, InterpretError> {
    validate_range("b_over_a", opts.axis_ratios.b_over_a)?;
    validate_range("c_over_a", opts.axis_ratios.c_over_a)?;
    let (b_hi, c_lo) = (opts.axis_ratios.b_over_a[1], opts.axis_ratios.c_over_a[0]);
    if c_lo > b_hi {
        return Err(InterpretError::EmptyShapeRange { b_hi, c_lo });
    }
    if !(2..=MAX_GRID_POINTS).contains(&opts.grid_points) {
        return Err(InterpretError::InvalidGridPoints {
            grid_points: opts.grid_points,
            min: 2,
            max: MAX_GRID_POINTS,
        });
    }
    let nominal = match opts.nominal_semi_axes_km {
        None => None,
        Some(semi_axes_km) => {
            let invalid = |source| InterpretError::InvalidNominalShape {
                semi_axes_km,
                source,
            };
            let body = Body::from_semi_axes_km(semi_axes_km).map_err(invalid)?;
            if body.is_spherical() {
                return Err(invalid(DynamicsError::Sphere {
                    moment: body.moments_km2()[0],
                }));
            }
            let mut bounds = [[None; 2]; 2];
            for mode in MODES {
                for conv in CONVENTIONS {
                    bounds[mode_index(mode)][conv_index(conv)] = min_ratio_of(&body, mode, conv)?;
                }
            }
            Some((body, bounds))
        }
    };
    // Any body with both modes names the bounds.
    let reference = Body::from_semi_axes_km([3.0, 2.0, 1.0])?;
    let shapes = ShapeScan::new(&opts.axis_ratios, opts.grid_points)?;
    Ok(Prepared {
        nominal,
        reference,
        shapes,
    })
}

impl InterpretOptions {
    /// Check the options as [`interpret`] does, without reading anything (the readings' states
    /// are solved by the inverse problem, most of a reading's cost).
    pub fn validate(&self) -> Result<(), InterpretError> {
        prepare(self).map(|_| ())
    }
}

/// Every physical reading of the fitted base frequencies `f1_cpd`, `f2_cpd` (c/d) with the fit's
/// significant terms `(j, k)` of `j f1 + k f2`, ordered as in the module docs.
///
/// Errors: non-finite, non-positive or equal frequencies; axis-ratio limits outside `(0, 1]` or
/// reversed, or no shape with `c <= b`; `grid_points` outside `2..=MAX_GRID_POINTS`; an invalid or
/// spherical nominal shape; a term whose image overflows i32.
///
/// # Example
///
/// ```
/// use tumble::dynamics::{Body, Convention, Mode, SpinState};
/// use tumble::interpretation::{interpret, Base, InterpretOptions};
/// // The paper's LAM case 1 (6x5x3 km, P_phi_L = 0.171 d, P_psi = 0.493 d), fitted as
/// // f1 = 1/P_phi_L and f2 = 2/P_psi, with the terms of Table 2 (A, B, C, E) found in the fit.
/// let (f1, f2) = (1.0 / 0.171, 2.0 / 0.493);
/// let terms = [(1, 0), (2, 0), (0, 1), (2, 1)];
/// let opts = InterpretOptions {
///     nominal_semi_axes_km: Some([6.0, 5.0, 3.0]),
///     ..InterpretOptions::default()
/// };
/// let readings = interpret(f1, f2, &terms, &opts).unwrap();
/// assert_eq!(readings.len(), 16);
/// let truth = readings
///     .iter()
///     .find(|r| r.mode == Mode::Lam && r.convention == Convention::L
///         && r.phi_from == Base::F1 && r.psi_multiplier == 2)
///     .unwrap();
/// assert!(truth.admissible && truth.forbidden_terms.is_empty());
/// let solved = truth.state.as_ref().unwrap();
/// let body = Body::from_semi_axes_km([6.0, 5.0, 3.0]).unwrap();
/// let exact = SpinState::from_periods_l(&body, Mode::Lam, 0.171, 0.493).unwrap();
/// assert!((solved.x - exact.x()).abs() < 1e-9);
/// assert!((solved.periods.phi_s_days - exact.periods().phi_s_days).abs() < 1e-12);
/// // Read with multiplier 1, the same LAM would have to make the odd term f2 = 1/P_psi.
/// let m1 = readings
///     .iter()
///     .find(|r| r.mode == Mode::Lam && r.convention == Convention::L
///         && r.phi_from == Base::F1 && r.psi_multiplier == 1)
///     .unwrap();
/// assert!(m1.forbidden_terms.contains(&(0, 1)));
/// ```
pub fn interpret(
    f1_cpd: f64,
    f2_cpd: f64,
    significant_terms: &[(i32, i32)],
    opts: &InterpretOptions,
) -> Result<Vec<Reading>, InterpretError> {
    for (name, value) in [("f1", f1_cpd), ("f2", f2_cpd)] {
        if !(value.is_finite() && value > 0.0) {
            return Err(InterpretError::InvalidFrequency { name, value });
        }
    }
    if f1_cpd == f2_cpd {
        return Err(InterpretError::EqualFrequencies { f_cpd: f1_cpd });
    }
    let Prepared {
        nominal,
        reference,
        shapes,
    } = prepare(opts)?;

    let multipliers: &[u32] = if opts.psi_harmonics { &[1, 2] } else { &[1] };
    let mut readings = Vec::with_capacity(8 * multipliers.len());
    for phi_from in [Base::F1, Base::F2] {
        for &multiplier in multipliers {
            for mode in MODES {
                for convention in CONVENTIONS {
                    let bound = ratio_bound(&reference, mode, convention)?.bound;
                    readings.push(reading(
                        [f1_cpd, f2_cpd],
                        significant_terms,
                        phi_from,
                        multiplier,
                        mode,
                        convention,
                        bound,
                        &shapes,
                        nominal.as_ref(),
                    )?);
                }
            }
        }
    }
    readings.sort_by(|a, b| {
        (!a.admissible)
            .cmp(&!b.admissible)
            .then(a.forbidden_terms.len().cmp(&b.forbidden_terms.len()))
            .then(a.psi_multiplier.cmp(&b.psi_multiplier))
            .then(b.admissible_fraction.total_cmp(&a.admissible_fraction))
    });
    Ok(readings)
}

#[allow(clippy::too_many_arguments)]
fn reading(
    [f1, f2]: [f64; 2],
    terms: &[(i32, i32)],
    phi_from: Base,
    multiplier: u32,
    mode: Mode,
    convention: Convention,
    bound: &'static str,
    shapes: &ShapeScan,
    nominal: Option<&(Body, [[Option<f64>; 2]; 2])>,
) -> Result<Reading, InterpretError> {
    let (f_phi, f_other) = match phi_from {
        Base::F1 => (f1, f2),
        Base::F2 => (f2, f1),
    };
    let q = f64::from(multiplier);
    let f_psi = f_other / q;
    let p_phi = 1.0 / f_phi;
    let p_psi = q / f_other;
    // Eq (10) with all periods positive: f_phi_S = f_phi_L + f_psi.
    let (p_phi_l, p_phi_s) = match convention {
        Convention::L => (p_phi, 1.0 / (f_phi + f_psi)),
        Convention::S => {
            let f_phi_l = f_phi - f_psi;
            (
                if f_phi_l > 0.0 {
                    1.0 / f_phi_l
                } else {
                    f64::NAN
                },
                p_phi,
            )
        }
    };
    let ratio = p_psi / p_phi;

    let mut forbidden_terms = Vec::new();
    for &term in terms {
        let forbidden = match term_to_l(term, phi_from, (i64::from(multiplier), 1), convention)? {
            None => true,
            Some((n_l, m_l)) => ellipsoid_forbids(mode, n_l, m_l),
        };
        if forbidden {
            forbidden_terms.push(term);
        }
    }

    let hours = |d: f64| sig3(24.0 * d);
    let mut description = format!(
        "{mode}, {convention}: P_phi_{convention} = 1/{} = {} h, P_psi = {multiplier}/{} = {} h",
        phi_from.name(),
        hours(p_phi),
        phi_from.other().name(),
        hours(p_psi),
    );
    match convention {
        Convention::L => write!(description, ", P_phi_S = {} h", hours(p_phi_s)),
        Convention::S if p_phi_l.is_finite() => {
            write!(description, ", P_phi_L = {} h", hours(p_phi_l))
        }
        Convention::S => write!(description, ", no P_phi_L (f_phi_S <= f_psi)"),
    }
    .expect("writing to a String");

    let impossible = convention == Convention::S && f_phi <= f_psi;
    let res = scan(shapes, mode, convention, ratio);
    let (mi, ci) = (mode_index(mode), conv_index(convention));
    let nominal_min_ratio = nominal.and_then(|(_, b)| b[mi][ci]);
    let nominal_admissible =
        nominal.map(|_| !impossible && nominal_min_ratio.is_some_and(|m| admits(ratio, m)));
    let admissible = !impossible && (res.admitted > 0 || nominal_admissible == Some(true));

    let [b0, b1] = shapes.b_range;
    let [c0, c1] = shapes.c_range;
    let range_text = format!(
        "b/a in [{}, {}], c/a in [{}, {}]",
        sig3(b0),
        sig3(b1),
        sig3(c0),
        sig3(c1)
    );
    let reason = if admissible {
        None
    } else {
        let mut text = if impossible {
            format!(
                "P_phi_S = {} h is not shorter than P_psi = {} h, so eq 10 (1/P_phi_L = 1/P_phi_S \
                 - 1/P_psi) would need P_phi_L <= 0 or infinite: P_psi/P_phi_S = {} <= 1 is below \
                 every shape's minimum ({bound}{})",
                hours(p_phi_s),
                hours(p_psi),
                sig3(ratio),
                if mode == Mode::Lam {
                    ", above 1 by A59"
                } else {
                    ", above 2 by A85"
                }
            )
        } else if let Some((min, [mb, mc])) = res.min {
            let (r, m) = distinct_pair(ratio, min);
            format!(
                "P_psi/P_phi_{convention} = {r} is below {m}, the smallest minimum ({bound}) over \
                 {range_text} (at b/a = {}, c/a = {})",
                sig3(mb),
                sig3(mc)
            )
        } else {
            format!("{mode} does not exist for any shape with {range_text}")
        };
        if impossible && res.min.is_none() {
            write!(
                text,
                "; {mode} does not exist for any shape with {range_text} either"
            )
            .expect("writing to a String");
        }
        if let Some((body, _)) = nominal {
            let axes = body.semi_axes_km().unwrap_or([f64::NAN; 3]);
            let shape = format!("{}x{}x{} km", sig3(axes[0]), sig3(axes[1]), sig3(axes[2]));
            match nominal_min_ratio {
                Some(m) if !impossible => {
                    let (r, m) = distinct_pair(ratio, m);
                    write!(
                        text,
                        "; the nominal shape {shape} needs P_psi/P_phi_{convention} >= {m}, not {r}"
                    )
                }
                Some(_) => Ok(()),
                None => write!(
                    text,
                    "; {mode} does not exist for the nominal shape {shape}"
                ),
            }
            .expect("writing to a String");
        }
        Some(text)
    };

    let (mut state, mut solve_error) = (None, None);
    if admissible {
        let (body, shape_source) = match (nominal, nominal_admissible) {
            (Some((body, _)), Some(true)) => (*body, ShapeSource::Nominal),
            _ => {
                let [b, c] = res
                    .central
                    .expect("an admissible reading without an admissible nominal shape has one");
                (
                    Body::from_semi_axes_km([1.0, b, c])?,
                    ShapeSource::GridCentroid,
                )
            }
        };
        match solve_one(&body, mode, convention, p_phi, p_psi) {
            Err(e) => solve_error = Some(e.to_string()),
            Ok(st) => {
                let p = st.periods();
                let (e_phi, e_psi) = (
                    rel_diff(p.phi_days(convention), p_phi),
                    rel_diff(p.psi_days, p_psi),
                );
                if st.mode() != mode {
                    solve_error = Some(format!("the solver returned a {} state", st.mode()));
                } else if !(e_phi <= SOLVE_CHECK_REL_TOL && e_psi <= SOLVE_CHECK_REL_TOL) {
                    solve_error = Some(format!(
                        "the solved state has P_phi_{convention} = {} d, P_psi = {} d: relative \
                         errors {e_phi:.2e}, {e_psi:.2e} exceed {SOLVE_CHECK_REL_TOL:e}",
                        p.phi_days(convention),
                        p.psi_days
                    ));
                } else {
                    let (th_min, th_max) = theta_range_rad(&st, convention);
                    state = Some(SolvedReading {
                        semi_axes_km: body.semi_axes_km().expect("an ellipsoid"),
                        shape_source,
                        x: st.x(),
                        k2: st.k2(),
                        k2_complement: st.k2_complement(),
                        m2e_km2: st.m2e_km2(),
                        energy_km2_per_day2: st.energy_km2_per_day2(),
                        momentum_km2_per_day: st.momentum_km2_per_day(),
                        p_theta_days: p.theta_days(convention),
                        theta_min_deg: th_min.to_degrees(),
                        theta_max_deg: th_max.to_degrees(),
                        periods: p,
                    });
                }
            }
        }
    }

    Ok(Reading {
        mode,
        convention,
        phi_from,
        psi_multiplier: multiplier,
        p_phi_days: p_phi,
        p_psi_days: p_psi,
        p_phi_l_days: p_phi_l,
        p_phi_s_days: p_phi_s,
        ratio,
        bound,
        admissible,
        admissible_fraction: if res.grid_shapes > 0 && !impossible {
            res.admitted as f64 / res.grid_shapes as f64
        } else {
            0.0
        },
        grid_shapes: res.grid_shapes,
        admissible_shapes: if impossible { 0 } else { res.admitted },
        admissible_b_over_a: if impossible { None } else { res.b_span },
        admissible_c_over_a: if impossible { None } else { res.c_span },
        min_ratio_over_range: res.min.map(|(m, _)| m),
        min_ratio_at: res.min.map(|(_, at)| at),
        nominal_min_ratio,
        nominal_admissible,
        reason,
        state,
        solve_error,
        forbidden_terms,
        description,
    })
}

/// A reading of the fitted frequency lattice in one of its bases (see [`interpret_bases`]).
#[derive(Debug, Clone, serde::Serialize)]
pub struct BasisReading {
    /// The basis `(g1, g2)` read, in terms of the fitted `(f1, f2)`, e.g. `"f1, f2 - 2 f1"`.
    pub basis: String,
    pub g1_cpd: f64,
    pub g2_cpd: f64,
    /// The reading of `(g1, g2)`; its description names them in the fitted terms.
    #[serde(flatten)]
    pub reading: Reading,
}

/// [`interpret`] of the whole lattice `j f1 + k f2`, not just of the basis `(f1, f2)` a fit
/// happened to choose: `(f1, f2 - a f1)` and `(f1 - a f2, f2)` span the same frequencies, and a
/// base of a lightcurve is often a combination such as `2/P_phi_S = 2/P_phi_L + 2/P_psi`. Every
/// such change of basis with `a = 1, 2` is read too,
/// with the significant terms mapped to it (`j f1 + k f2 = (j + a k) f1 + k (f2 - a f1)
/// = j (f1 - a f2) + (k + a j) f2`); a base that comes out negative is flipped (with its terms'
/// coefficients), never dropped, and bases below `fmin_cpd` are kept (they are lattice vectors,
/// not fitted periods; `fmin_cpd` is kept in the signature for callers). Admissible readings
/// first, then fewer forbidden terms. (The blind analysis reads the whole lattice instead:
/// [`crate::analysis`].)
pub fn interpret_bases(
    f1_cpd: f64,
    f2_cpd: f64,
    significant_terms: &[(i32, i32)],
    fmin_cpd: f64,
    opts: &InterpretOptions,
) -> Result<Vec<BasisReading>, InterpretError> {
    // (label, name of g1, name of g2, g1, g2, the terms in that basis)
    let mut bases = vec![(
        "f1, f2".to_string(),
        "f1".to_string(),
        "f2".to_string(),
        f1_cpd,
        f2_cpd,
        significant_terms.to_vec(),
    )];
    for a in 1..=2 {
        let af = f64::from(a);
        bases.push((
            format!("f1, f2 - {a} f1"),
            "f1".to_string(),
            format!("(f2 - {a} f1)"),
            f1_cpd,
            f2_cpd - af * f1_cpd,
            significant_terms
                .iter()
                .map(|&(j, k)| (j + a * k, k))
                .collect(),
        ));
        bases.push((
            format!("f1 - {a} f2, f2"),
            format!("(f1 - {a} f2)"),
            "f2".to_string(),
            f1_cpd - af * f2_cpd,
            f2_cpd,
            significant_terms
                .iter()
                .map(|&(j, k)| (j, k + a * j))
                .collect(),
        ));
    }
    let _ = fmin_cpd;
    let mut out = Vec::new();
    for (basis, n1, n2, mut g1, mut g2, mut terms) in bases {
        // A negative base is flipped, never dropped: -g spans the same lattice, and its terms'
        // coefficients change sign. A base below the search's fmin is kept: it is a lattice
        // vector, not a fitted period (the terms may require it).
        let (mut n1, mut n2) = (n1, n2);
        if g1 < 0.0 {
            g1 = -g1;
            n1 = format!("-{n1}");
            for t in &mut terms {
                t.0 = -t.0;
            }
        }
        if g2 < 0.0 {
            g2 = -g2;
            n2 = format!("-{n2}");
            for t in &mut terms {
                t.1 = -t.1;
            }
        }
        if !(g1 > 0.0 && g2 > 0.0) || (g1 - g2).abs() <= 1e-9 * g1.max(g2) {
            continue;
        }
        for mut reading in interpret(g1, g2, &terms, opts)? {
            // `interpret` names the basis f1, f2: say what it is in the fitted terms.
            reading.description = reading
                .description
                .replace("/f1", "/\u{1}")
                .replace("/f2", &format!("/{n2}"))
                .replace("/\u{1}", &format!("/{n1}"));
            out.push(BasisReading {
                basis: basis.clone(),
                g1_cpd: g1,
                g2_cpd: g2,
                reading,
            });
        }
    }
    // Stable: within equal keys the fitted basis stays first.
    out.sort_by_key(|r| (!r.reading.admissible, r.reading.forbidden_terms.len()));
    Ok(out)
}

//! Ranking the readings by the Fourier content their ellipsoids would produce.
//!
//! A reading (mode, `P_phi_L`, `P_psi`) says which lattice frequencies are which component
//! combinations `n f_phi_L + m f_psi`. A triaxial ellipsoid in that state puts its power into a
//! characteristic pattern of those lines (the long axis's precession at `2 f_phi`, the roll at
//! `2 f_psi`, and their combinations, with weights set by the nutation), and none into the lines
//! its selection rule forbids. The pattern is computed exactly on the (phi, psi) torus
//! ([`crate::content::torus_content`]) with the closed-form Lommel-Seeliger ellipsoid
//! ([`crate::ls_ellipsoid`]) over the unknowns that do not change the frequencies: the shape (each
//! with its own `x`, from the inverse problem), the aspect of M, the phase angle and the Sun's
//! position angle; a grid of them, then a Nelder-Mead refinement of the best nodes. The initial
//! attitude (the precession angle and the time origin) only translates the torus,
//! `c_nm -> c_nm e^{i(n alpha + m beta)}`: the lines' complex amplitudes are compared with the best
//! translation, so the relative phases of the lines count as well as their amplitudes.
//!
//! # One set of lines for every reading
//!
//! The data's amplitudes come from one weighted linear fit ([`CommonLines::fit`]) at the points of
//! the term lattice up to order [`COMMON_ORDER`] in its reduced basis and at the half-lattice
//! points up to order [`COMMON_HALF_ORDER`] (where the index-2 readings put lines), with the zero
//! points; lines closer than [`COMMON_MIN_SEPARATION_RESOLUTIONS`] resolution elements to a
//! lower-order one are dropped, and the set is cut to one line per [`COMMON_POINTS_PER_LINE`]
//! points. Every reading is compared on this same set: a frequency
//! that is not on the reading's allowed lattice (or beyond its lines) is predicted dark. The misfit
//!
//! `chi2 = min over the nuisances and a scale s in [1/SCALE_RANGE, SCALE_RANGE] of
//!         sum_lines (a_data - s A_model)^2 / (sigma^2 + (eps (sqrt(a_data s A_model) + floor))^2)`
//!
//! has `eps =` [`RankOptions::model_error`] (relative to the geometric mean of the two amplitudes,
//! so that a factor-k mismatch costs the same whichever side is larger) for what the model leaves out (the true scattering law,
//! a shape or geometry between grid nodes) and a floor of [`MODEL_FLOOR`] of the strongest
//! predicted line. The data's errors are scaled by the reduced chi-square of the adopted fit.
//! Lower is better; readings within [`INDISTINGUISHABLE_DCHI2`] of the best are not told apart.

use std::f64::consts::TAU;

use nalgebra::DMatrix;

use num_complex::Complex64;

use crate::content::TorusSampler;
use crate::dynamics::{Body, Mode, SpinState};
use crate::fitting::FitData;
use crate::geometry::Geometry;
use crate::lattice::{self, IVec};
use crate::ls_ellipsoid::ls_integral_km2;

/// Readings whose misfits differ by less than this are not told apart (a 2-sigma difference for
/// one parameter).
pub const INDISTINGUISHABLE_DCHI2: f64 = 4.0;
/// Range of the free amplitude scale (what the grid of shapes and aspects and the
/// Lommel-Seeliger model cannot match: Lambert and Hapke bodies have larger amplitudes).
pub(crate) const SCALE_RANGE: f64 = 2.0;
/// Floor of a predicted line's width, relative to the strongest predicted line (what a smooth
/// ellipsoid model leaves out: facets, albedo variegation, a slightly tilted inertia frame).
pub(crate) const MODEL_FLOOR: f64 = 0.05;
/// Highest order of the lattice points in the common line set.
pub(crate) const COMMON_ORDER: i64 = 6;
/// Highest order (in units of the half basis) of the half-lattice points.
pub(crate) const COMMON_HALF_ORDER: i64 = 3;
/// Misfit added to a reading of an index-2 superlattice of the term lattice when no half-lattice
/// line is detected (Occam: the reading needs every one of its extra lines to be below detection);
/// the BIC's "very strong" threshold.
pub(crate) const SUPERLATTICE_PENALTY: f64 = 10.0;
/// A half-lattice line counts as detected at this many standard errors.
pub(crate) const HALF_LINE_SNR: f64 = 4.0;
/// Lines of the common set are at least this many resolution elements apart (closer lines are
/// one line over the span, and the fit of the pair is ill-conditioned).
pub(crate) const COMMON_MIN_SEPARATION_RESOLUTIONS: f64 = 1.0;
/// At most one line per this many points (the fit has two coefficients per line).
pub(crate) const COMMON_POINTS_PER_LINE: usize = 6;

/// Options of the ranking.
#[derive(Debug, Clone, PartialEq)]
pub struct RankOptions {
    /// `(b/a, c/b)` of the grid shapes.
    pub shapes: Vec<[f64; 2]>,
    /// `(b/a, c/b)` of the coarse first stage's shapes.
    pub coarse_shapes: Vec<[f64; 2]>,
    pub aspects_deg: Vec<f64>,
    pub phases_deg: Vec<f64>,
    pub sun_position_angles_deg: Vec<f64>,
    /// Relative model error of a predicted amplitude.
    pub model_error: f64,
    /// Readings refined (full grid and local refinement) after the coarse stage.
    pub refined_readings: usize,
}

impl Default for RankOptions {
    fn default() -> Self {
        let mut shapes = Vec::new();
        // b/a from elongated to near-oblate, c/b from flat to near-prolate.
        for b in [0.45, 0.65, 0.85, 0.95] {
            for cb in [0.35, 0.6, 0.85] {
                shapes.push([b, cb]);
            }
        }
        let mut coarse_shapes = Vec::new();
        for b in [0.5, 0.75, 0.95] {
            for cb in [0.4, 0.8] {
                coarse_shapes.push([b, cb]);
            }
        }
        RankOptions {
            shapes,
            coarse_shapes,
            aspects_deg: vec![10.0, 30.0, 50.0, 70.0, 90.0],
            phases_deg: vec![10.0, 35.0],
            sun_position_angles_deg: vec![0.0, 90.0],
            model_error: 0.3,
            refined_readings: 12,
        }
    }
}

/// The data's lines at the common set (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct CommonLines {
    pub freqs_cpd: Vec<f64>,
    /// Amplitude and its standard error (scaled), mag; infinite where undetermined.
    pub amps: Vec<(f64, f64)>,
    /// `C - i S` of the line `C cos 2 pi f t + S sin 2 pi f t` (t from the data's reference time).
    pub complex: Vec<Complex64>,
    /// Whether the line is a half-lattice point (not on the term lattice).
    pub half: Vec<bool>,
}

impl CommonLines {
    /// Whether some half-lattice line is detected at `snr` standard errors: the term lattice then
    /// misses lines, and the readings of its index-2 superlattices stand on an equal footing.
    pub fn half_line_detected(&self, snr: f64) -> bool {
        self.amps
            .iter()
            .zip(&self.half)
            .any(|(&(a, s), &h)| h && s.is_finite() && a > snr * s)
    }
}

impl CommonLines {
    /// The common set of the lattice with reduced basis frequencies `g_cpd`, fitted to `data`
    /// (errors scaled by `noise_scale`, the reduced chi-square of the adopted fit).
    pub fn fit(
        data: &FitData,
        g_cpd: [f64; 2],
        fmin_cpd: f64,
        fmax_cpd: f64,
        noise_scale: f64,
    ) -> CommonLines {
        let res = 1.0 / data.span_days();
        // Points in doubled coordinates (p, q)/2 of the reduced basis: lattice points of order
        // <= COMMON_ORDER (p, q even) and half points of order <= COMMON_HALF_ORDER / 2.
        let mut pts: Vec<(i64, f64, bool)> = Vec::new();
        let lim = 2 * COMMON_ORDER;
        for p in -lim..=lim {
            for q in -lim..=lim {
                let order2 = p.abs() + q.abs();
                let whole = p % 2 == 0 && q % 2 == 0;
                let ok = if whole {
                    order2 <= 2 * COMMON_ORDER
                } else {
                    order2 <= COMMON_HALF_ORDER
                };
                if !ok || (p == 0 && q == 0) {
                    continue;
                }
                let f = 0.5 * (p as f64 * g_cpd[0] + q as f64 * g_cpd[1]);
                if f >= fmin_cpd && f <= fmax_cpd {
                    // Half points sort after every lattice point.
                    pts.push((if whole { order2 } else { 100 + order2 }, f, !whole));
                }
            }
        }
        // Lattice points first (by order), then the half points: a half point never displaces a
        // lattice line.
        pts.sort_by(|a, b| a.0.cmp(&b.0).then(a.1.total_cmp(&b.1)));
        let mut freqs: Vec<f64> = Vec::new();
        let mut half = Vec::new();
        for (_, f, h) in pts {
            if freqs
                .iter()
                .all(|g| (g - f).abs() >= COMMON_MIN_SEPARATION_RESOLUTIONS * res)
            {
                freqs.push(f);
                half.push(h);
            }
        }
        let max_lines = (data.len().saturating_sub(1 + data.n_offsets())) / COMMON_POINTS_PER_LINE;
        freqs.truncate(max_lines);
        half.truncate(max_lines);
        let (amps, complex) = data_amplitudes(data, &freqs, noise_scale);
        CommonLines {
            freqs_cpd: freqs,
            amps,
            complex,
            half,
        }
    }
}

/// Amplitudes and standard errors of the data at `freqs` (linear fit with the zero points, SVD;
/// undetermined lines get an infinite error), errors scaled by `sqrt(noise_scale)`.
fn data_amplitudes(
    data: &FitData,
    freqs: &[f64],
    noise_scale: f64,
) -> (Vec<(f64, f64)>, Vec<Complex64>) {
    let t = data.centered_t();
    let y = data.centered_mag();
    let w = data.weights();
    let groups = data.groups();
    let cols = data.offset_columns();
    let n_off = 1 + data.n_offsets();
    let p = n_off + 2 * freqs.len();
    let n = t.len();
    let undetermined_all = (
        vec![(0.0, f64::INFINITY); freqs.len()],
        vec![Complex64::new(0.0, 0.0); freqs.len()],
    );
    if n <= p + 1 || freqs.is_empty() {
        return undetermined_all;
    }
    let mut a = DMatrix::<f64>::zeros(n, p);
    let mut b = nalgebra::DVector::<f64>::zeros(n);
    for i in 0..n {
        let sw = w[i].sqrt();
        a[(i, 0)] = sw;
        if let Some(c) = cols[groups[i]] {
            a[(i, 1 + c)] = sw;
        }
        for (k, f) in freqs.iter().enumerate() {
            let (s, c) = (TAU * f * t[i]).sin_cos();
            a[(i, n_off + 2 * k)] = sw * c;
            a[(i, n_off + 2 * k + 1)] = sw * s;
        }
        b[i] = sw * y[i];
    }
    let svd = a.svd(true, true);
    let smax = svd.singular_values.max();
    let tol = smax * 1e-9;
    let Ok(coef) = svd.solve(&b, tol) else {
        return undetermined_all;
    };
    // Covariance V S^-2 V^T on the determined subspace; a coefficient touched by an undetermined
    // direction gets an infinite variance.
    let v_t = svd.v_t.as_ref().expect("requested");
    let mut var = vec![0.0; p];
    let mut undetermined = vec![false; p];
    for (k, &s) in svd.singular_values.iter().enumerate() {
        for c in 0..p {
            let v = v_t[(k, c)];
            if s <= tol {
                if v.abs() > 1e-6 {
                    undetermined[c] = true;
                }
            } else {
                var[c] += v * v / (s * s);
            }
        }
    }
    let scale = noise_scale.max(f64::MIN_POSITIVE);
    let amps = (0..freqs.len())
        .map(|k| {
            let (ic, is) = (n_off + 2 * k, n_off + 2 * k + 1);
            let amp = coef[ic].hypot(coef[is]);
            if undetermined[ic] || undetermined[is] {
                (amp, f64::INFINITY)
            } else {
                (amp, (0.5 * (var[ic] + var[is]) * scale).sqrt())
            }
        })
        .collect();
    let complex = (0..freqs.len())
        .map(|k| Complex64::new(coef[n_off + 2 * k], -coef[n_off + 2 * k + 1]))
        .collect();
    (amps, complex)
}

/// One common line under a reading: `(n_L, m_L)` (`None`: not on the reading's allowed lattice
/// or beyond its coefficients), frequency (c/d), data amplitude and its error, model amplitude
/// (after the scale), mag.
pub type LineComparison = (Option<(i32, i32)>, f64, f64, f64, f64);

/// The best match of a state's predicted lines to the data (see [`state_misfit`]).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct MisfitDetail {
    pub chi2: f64,
    /// `[b/a, c/a]` of the best shape.
    pub shape: [f64; 2],
    pub aspect_deg: f64,
    pub phase_deg: f64,
    pub sun_position_angle_deg: f64,
    pub scale: f64,
    /// Per common line (see `LineComparison`).
    pub lines: Vec<LineComparison>,
}

/// Nuisance parameters of a prediction: `b/a`, `c/b`, aspect, phase and Sun position angle (deg).
type Nuisance = [f64; 5];

/// Bounds of the nuisances in the refinement.
const NUISANCE_LO: Nuisance = [0.3, 0.3, 0.0, 1.0, -720.0];
const NUISANCE_HI: Nuisance = [0.98, 0.98, 90.0, 70.0, 720.0];

/// Largest `|n|` and `|m|` of a common line's label under a reading.
const LABEL_MAX_N: i64 = 8;
const LABEL_MAX_M: i64 = 16;

/// Whether a state can plausibly make the data's strongest lines: each of the
/// `PLAUSIBLE_LINES` = 3 strongest detected common lines must be one of the state's allowed lines of
/// low order in the convention where psi circulates (the limits below). An ellipsoid puts its
/// power into low orders (the long axis at `2 f_phi`, the roll at `2 f_psi`, and their near
/// combinations); a reading that needs a high harmonic for one of the strongest lines is not worth
/// simulating.
pub fn plausible(common: &CommonLines, mode: Mode, p_phi_l_days: f64, p_psi_days: f64) -> bool {
    let (f_phi_l, f_psi) = (1.0 / p_phi_l_days, 1.0 / p_psi_days);
    let mut idx: Vec<usize> = (0..common.freqs_cpd.len())
        .filter(|&k| {
            let (a, s) = common.amps[k];
            s.is_finite() && a > PLAUSIBLE_SNR * s
        })
        .collect();
    idx.sort_by(|&a, &b| common.amps[b].0.total_cmp(&common.amps[a].0));
    idx.truncate(PLAUSIBLE_LINES);
    let freqs: Vec<f64> = idx.iter().map(|&k| common.freqs_cpd[k]).collect();
    labels(mode, f_phi_l, f_psi, &freqs)
        .iter()
        .enumerate()
        .all(|(i, l)| match l {
            None => false,
            Some((n, m)) => {
                // m in the circulating convention: m_L (LAM) or m_S = m_L - n_L (SAM).
                let mc = match mode {
                    Mode::Lam => *m,
                    Mode::Sam => m - n,
                };
                let (max_n, max_m) = if i == 0 {
                    (PLAUSIBLE_FIRST_MAX_N, PLAUSIBLE_FIRST_MAX_M)
                } else {
                    (PLAUSIBLE_MAX_N, PLAUSIBLE_MAX_M)
                };
                n.abs() <= max_n && mc.abs() <= max_m
            }
        })
}

/// Strongest lines checked by [`plausible`], their detection threshold and the largest orders:
/// the strongest line within `|n| <= 2`, `|m| <= 4` (the long axis's `2 f_phi`, the roll's
/// `2 f_psi`, their sums, or `f_phi` at a large phase angle), the next ones within 4 and 8.
pub(crate) const PLAUSIBLE_LINES: usize = 3;
pub(crate) const PLAUSIBLE_SNR: f64 = 5.0;
pub(crate) const PLAUSIBLE_FIRST_MAX_N: i32 = 2;
pub(crate) const PLAUSIBLE_FIRST_MAX_M: i32 = 4;
pub(crate) const PLAUSIBLE_MAX_N: i32 = 4;
pub(crate) const PLAUSIBLE_MAX_M: i32 = 8;

/// The `(n_L, m_L)` of each common line under a state: the combination `n f_phi_L + m f_psi`
/// equal to the line's frequency (to rounding: both are exact combinations of the fitted bases),
/// if the mode allows it.
fn labels(mode: Mode, f_phi_l: f64, f_psi: f64, freqs: &[f64]) -> Vec<Option<(i32, i32)>> {
    freqs
        .iter()
        .map(|&f| {
            let tol = 1e-7 * f.abs().max(f_phi_l).max(f_psi);
            let (c, _) = lattice::nearest_combination(
                f,
                [f_phi_l, f_psi],
                LABEL_MAX_N.max(LABEL_MAX_M),
                tol,
            )?;
            let [n, m]: IVec = c;
            if n.abs() > LABEL_MAX_N || m.abs() > LABEL_MAX_M {
                return None;
            }
            let (n, m) = (n as i32, m as i32);
            (!crate::signatures::ellipsoid_forbids(mode, n, m)).then_some((n, m))
        })
        .collect()
}

/// A shape with its solved state and torus attitudes.
struct ShapeState {
    b: f64,
    cb: f64,
    sampler: TorusSampler,
}

fn shape_state(
    mode: Mode,
    p_phi_l_days: f64,
    p_psi_days: f64,
    b: f64,
    cb: f64,
) -> Option<ShapeState> {
    if !(NUISANCE_LO[0]..=NUISANCE_HI[0]).contains(&b)
        || !(NUISANCE_LO[1]..=NUISANCE_HI[1]).contains(&cb)
    {
        return None;
    }
    let body = Body::from_semi_axes_km([1.0, b, b * cb]).ok()?;
    let state = SpinState::from_periods_l(&body, mode, p_phi_l_days, p_psi_days).ok()?;
    let sampler = TorusSampler::new(&state, PREDICT_N_PHI, PREDICT_N_PSI).ok()?;
    Some(ShapeState { b, cb, sampler })
}

/// The model's complex line `2 c_nm` at each common line (0 where the reading puts no line), for
/// a geometry `(aspect, phase, Sun position angle)` in degrees.
fn predict(
    shape: &ShapeState,
    labels: &[Option<(i32, i32)>],
    geom: [f64; 3],
) -> Option<Vec<Complex64>> {
    let [asp, ph, pa] = geom;
    if !(NUISANCE_LO[2]..=NUISANCE_HI[2]).contains(&asp)
        || !(NUISANCE_LO[3]..=NUISANCE_HI[3]).contains(&ph)
    {
        return None;
    }
    let Geometry::Fixed { observer, sun } =
        Geometry::from_angles(asp.to_radians(), ph.to_radians(), pa.to_radians()).ok()?
    else {
        return None;
    };
    let semi = [1.0, shape.b, shape.b * shape.cb];
    let c = shape
        .sampler
        .coefficients(observer, sun, |s, o| ls_integral_km2(semi, s, o))?;
    Some(
        labels
            .iter()
            .map(|l| match l {
                None => Complex64::new(0.0, 0.0),
                Some((n, m)) => 2.0 * shape.sampler.coef(&c, *n, *m),
            })
            .collect(),
    )
}

/// Torus grid of the predictions: lines up to `|n| = 7`, `|m| = 31`; not refined (the comparison
/// allows for the model error anyway).
const PREDICT_N_PHI: usize = 16;
const PREDICT_N_PSI: usize = 64;

/// Nelder-Mead evaluations of the local refinement of each refined grid node (160 evaluations at
/// three nodes gave the same reduced-harness rates as 100 at two).
const REFINE_EVALUATIONS: usize = 100;
/// Initial Nelder-Mead steps in `(b/a, c/b, aspect, phase, Sun position angle)`.
const REFINE_STEPS: Nuisance = [0.08, 0.08, 12.0, 10.0, 30.0];
/// Grid nodes refined.
const REFINE_NODES: usize = 2;
/// Grid of the torus translation `(alpha, beta)` of the phase comparison, per axis.
const PHASE_GRID: usize = 32;

/// Per-line variance of the comparison at scale `s` (module docs).
fn variances(common: &CommonLines, model_abs: &[f64], s: f64, eps: f64) -> Vec<f64> {
    let m_max = model_abs.iter().copied().fold(0.0, f64::max);
    common
        .amps
        .iter()
        .zip(model_abs)
        .map(|(&(a, sig), &m)| {
            let m = s * m;
            let e = eps * ((a * m).sqrt() + MODEL_FLOOR * s * m_max);
            sig * sig + e * e
        })
        .collect()
}

/// Complex misfit with the best torus translation `(alpha, beta)` and scale: the model's lines
/// `s M e^{i(n alpha + m beta)}` against the data's `C - i S`. The variances are those of the
/// amplitude-only best scale.
fn phase_chi2(
    common: &CommonLines,
    labels: &[Option<(i32, i32)>],
    model: &[Complex64],
    eps: f64,
) -> (f64, f64) {
    let m_abs: Vec<f64> = model.iter().map(|c| c.norm()).collect();
    let (_, s0) = best_scale_chi2(&common.amps, &m_abs, eps);
    let v = variances(common, &m_abs, s0, eps);
    let idx: Vec<usize> = (0..model.len())
        .filter(|&k| common.amps[k].1.is_finite())
        .collect();
    let dd: f64 = idx
        .iter()
        .map(|&k| common.complex[k].norm_sqr() / v[k])
        .sum();
    let q: f64 = idx.iter().map(|&k| model[k].norm_sqr() / v[k]).sum();
    if q <= 0.0 {
        return (dd, s0);
    }
    let w: Vec<(i32, i32, Complex64)> = idx
        .iter()
        .filter_map(|&k| {
            let (n, m) = labels[k]?;
            Some((n, m, model[k].conj() * common.complex[k] / v[k]))
        })
        .collect();
    // chi2(alpha, beta, s) = dd - 2 s Re z + s^2 q, z = sum w e^{-i(n alpha + m beta)}.
    let eval = |al: f64, be: f64| -> (f64, f64) {
        let z: f64 = w
            .iter()
            .map(|&(n, m, wk)| {
                let ph = -(f64::from(n) * al + f64::from(m) * be);
                let (sn, cs) = ph.sin_cos();
                wk.re * cs - wk.im * sn
            })
            .sum();
        let s = (z / q).clamp(1.0 / SCALE_RANGE, SCALE_RANGE);
        (dd - 2.0 * s * z + s * s * q, s)
    };
    // On the grid, z is separable: z(i, j) = sum_n A_n(i) G_n(j) with A_n(i) = e^{-i n alpha_i}
    // and G_n(j) = sum_{k: n_k = n} w_k e^{-i m_k beta_j}, from phasor tables (no sin_cos per
    // point and line).
    let step = TAU / PHASE_GRID as f64;
    let n_max = w.iter().map(|t| t.0.unsigned_abs()).max().unwrap_or(0) as i64;
    let m_max = w.iter().map(|t| t.1.unsigned_abs()).max().unwrap_or(0) as i64;
    let phasor = |k: i64, j: usize| -> Complex64 {
        let idx = (k * j as i64).rem_euclid(PHASE_GRID as i64) as f64;
        Complex64::from_polar(1.0, -idx * step)
    };
    let nn = (2 * n_max + 1) as usize;
    let mut g = vec![Complex64::new(0.0, 0.0); nn * PHASE_GRID];
    let b_tab: Vec<Vec<Complex64>> = (-m_max..=m_max)
        .map(|m| (0..PHASE_GRID).map(|j| phasor(m, j)).collect())
        .collect();
    for &(n, m, wk) in &w {
        let row = (i64::from(n) + n_max) as usize * PHASE_GRID;
        let bt = &b_tab[(i64::from(m) + m_max) as usize];
        for j in 0..PHASE_GRID {
            g[row + j] += wk * bt[j];
        }
    }
    let a_tab: Vec<Vec<Complex64>> = (-n_max..=n_max)
        .map(|n| (0..PHASE_GRID).map(|i| phasor(n, i)).collect())
        .collect();
    let mut best = (f64::INFINITY, 0.0, 0.0, s0);
    for i in 0..PHASE_GRID {
        for j in 0..PHASE_GRID {
            let mut z = 0.0;
            for (r, at) in a_tab.iter().enumerate() {
                let gv = g[r * PHASE_GRID + j];
                let av = at[i];
                z += av.re * gv.re - av.im * gv.im;
            }
            let s = (z / q).clamp(1.0 / SCALE_RANGE, SCALE_RANGE);
            let c = dd - 2.0 * s * z + s * s * q;
            if c < best.0 {
                best = (c, i as f64 * step, j as f64 * step, s);
            }
        }
    }
    // Local refinement: a shrinking pattern search.
    let mut h = 0.5 * step;
    for _ in 0..12 {
        let (_, al, be, _) = best;
        for (da, db) in [(h, 0.0), (-h, 0.0), (0.0, h), (0.0, -h)] {
            let (c, s) = eval(al + da, be + db);
            if c < best.0 {
                best = (c, al + da, be + db, s);
            }
        }
        h *= 0.5;
    }
    (best.0, best.3)
}

/// The best match of a state's predicted lines (module docs): the complex lines compared with
/// the best torus translation. With `refine`, on the full grid of [`RankOptions`] with a local
/// refinement of the best nodes; without, on a coarse grid of aspects and one phase angle (the
/// cheap first stage of the ranking).
pub fn state_misfit(
    common: &CommonLines,
    mode: Mode,
    p_phi_l_days: f64,
    p_psi_days: f64,
    opts: &RankOptions,
    refine: bool,
) -> Option<MisfitDetail> {
    let f_phi_l = 1.0 / p_phi_l_days;
    let f_psi = 1.0 / p_psi_days;
    if !(f_phi_l.is_finite() && f_phi_l > 0.0 && f_psi.is_finite() && f_psi > 0.0) {
        return None;
    }
    let labels = labels(mode, f_phi_l, f_psi, &common.freqs_cpd);
    let eps = opts.model_error;
    let score = |model: &[Complex64]| -> (f64, f64) { phase_chi2(common, &labels, model, eps) };
    let (aspects, phs, pas): (&[f64], &[f64], &[f64]) = if refine {
        (
            &opts.aspects_deg,
            &opts.phases_deg,
            &opts.sun_position_angles_deg,
        )
    } else {
        (&COARSE_ASPECTS_DEG, &COARSE_PHASES_DEG, &COARSE_SUN_PA_DEG)
    };
    let mut nodes: Vec<(f64, Nuisance)> = Vec::new();
    let shapes = if refine {
        &opts.shapes
    } else {
        &opts.coarse_shapes
    };
    for &[b, cb] in shapes {
        let Some(shape) = shape_state(mode, p_phi_l_days, p_psi_days, b, cb) else {
            continue;
        };
        for &asp in aspects {
            for &ph in phs {
                for &pa in pas {
                    if let Some(model) = predict(&shape, &labels, [asp, ph, pa]) {
                        nodes.push((score(&model).0, [b, cb, asp, ph, pa]));
                    }
                }
            }
        }
    }
    nodes.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut best: Option<(f64, Nuisance)> = nodes.first().copied();
    if refine {
        // The shape is refined with the geometry (measured on the reduced harness: refining the
        // geometry alone at the grid's shapes ranks the truth first in 56% of tumblers, with the
        // shape 68%).
        for &(c0, nu0) in nodes.iter().take(REFINE_NODES) {
            let f = |nu: &Nuisance| {
                shape_state(mode, p_phi_l_days, p_psi_days, nu[0], nu[1])
                    .and_then(|sh| predict(&sh, &labels, [nu[2], nu[3], nu[4]]))
                    .map_or(f64::INFINITY, |m| score(&m).0)
            };
            let (c, nu) = nelder_mead(f, nu0, c0, REFINE_STEPS, REFINE_EVALUATIONS);
            if best.is_none_or(|b| c < b.0) {
                best = Some((c, nu));
            }
        }
    }
    let (_, nu) = best?;
    let shape = shape_state(mode, p_phi_l_days, p_psi_days, nu[0], nu[1])?;
    let model = predict(&shape, &labels, [nu[2], nu[3], nu[4]])?;
    let (chi2, s) = score(&model);
    Some(MisfitDetail {
        chi2,
        shape: [nu[0], nu[0] * nu[1]],
        aspect_deg: nu[2],
        phase_deg: nu[3],
        sun_position_angle_deg: nu[4].rem_euclid(360.0),
        scale: s,
        lines: labels
            .iter()
            .zip(&common.freqs_cpd)
            .zip(&common.amps)
            .zip(&model)
            .map(|(((l, f), o), m)| (*l, *f, o.0, o.1, s * m.norm()))
            .collect(),
    })
}

/// The coarse grid of the first stage.
const COARSE_ASPECTS_DEG: [f64; 3] = [20.0, 50.0, 80.0];
const COARSE_PHASES_DEG: [f64; 1] = [25.0];
const COARSE_SUN_PA_DEG: [f64; 1] = [45.0];

/// A plain Nelder-Mead minimisation from `x0` (value `f0`) with initial steps `step`.
fn nelder_mead<const D: usize>(
    f: impl Fn(&[f64; D]) -> f64,
    x0: [f64; D],
    f0: f64,
    step: [f64; D],
    max_evals: usize,
) -> (f64, [f64; D]) {
    let mut simplex: Vec<(f64, [f64; D])> = vec![(f0, x0)];
    for k in 0..D {
        let mut x = x0;
        x[k] += step[k];
        simplex.push((f(&x), x));
    }
    let mut evals = D;
    while evals < max_evals {
        simplex.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut centroid = [0.0; D];
        for (_, x) in &simplex[..D] {
            for k in 0..D {
                centroid[k] += x[k] / D as f64;
            }
        }
        let worst = simplex[D];
        let along = |t: f64| -> [f64; D] {
            let mut y = [0.0; D];
            for k in 0..D {
                y[k] = centroid[k] + t * (worst.1[k] - centroid[k]);
            }
            y
        };
        let xr = along(-1.0);
        let fr = f(&xr);
        evals += 1;
        if fr < simplex[0].0 {
            let xe = along(-2.0);
            let fe = f(&xe);
            evals += 1;
            simplex[D] = if fe < fr { (fe, xe) } else { (fr, xr) };
        } else if fr < simplex[D - 1].0 {
            simplex[D] = (fr, xr);
        } else {
            let xc = along(0.5);
            let fc = f(&xc);
            evals += 1;
            if fc < worst.0 {
                simplex[D] = (fc, xc);
            } else {
                let best = simplex[0].1;
                for v in simplex.iter_mut().skip(1) {
                    let mut y = [0.0; D];
                    for k in 0..D {
                        y[k] = best[k] + 0.5 * (v.1[k] - best[k]);
                    }
                    *v = (f(&y), y);
                    evals += 1;
                }
            }
        }
    }
    simplex.sort_by(|a, b| a.0.total_cmp(&b.0));
    simplex[0]
}

/// The line misfit at the best scale in `[1/SCALE_RANGE, SCALE_RANGE]` (golden-section search in
/// log scale), and that scale.
fn best_scale_chi2(obs: &[(f64, f64)], model: &[f64], eps: f64) -> (f64, f64) {
    let m_max = model.iter().copied().fold(0.0, f64::max);
    let chi2 = |s: f64| -> f64 {
        obs.iter()
            .zip(model)
            .filter(|(o, _)| o.1.is_finite())
            .map(|(&(a, sig), &m)| {
                let m = s * m;
                let d = a - m;
                // Geometric mean: a factor-k mismatch costs the same whichever side is larger.
                let e = eps * ((a * m).sqrt() + MODEL_FLOOR * s * m_max);
                d * d / (sig * sig + e * e)
            })
            .sum()
    };
    let (mut lo, mut hi) = ((1.0 / SCALE_RANGE).ln(), SCALE_RANGE.ln());
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let mut x1 = hi - g * (hi - lo);
    let mut x2 = lo + g * (hi - lo);
    let (mut f1, mut f2) = (chi2(x1.exp()), chi2(x2.exp()));
    for _ in 0..30 {
        if f1 < f2 {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - g * (hi - lo);
            f1 = chi2(x1.exp());
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + g * (hi - lo);
            f2 = chi2(x2.exp());
        }
    }
    if f1 < f2 {
        (f1, x1.exp())
    } else {
        (f2, x2.exp())
    }
}

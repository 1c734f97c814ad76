//! Physical-model inversion: the photometry fitted directly by a torque-free triaxial ellipsoid
//! (after Kaasalainen 2001), on a CPU.
//!
//! # The model
//!
//! A uniform triaxial ellipsoid with semi-axes `(1, b/a, c/a)` (the inertia follows from the
//! shape), in the torque-free state of mode LAM or SAM with the L-convention periods
//! `(P_phi_L, P_psi)` (solved for the shape by the inverse problem,
//! [`SpinState::from_periods_l`]), or a principal-axis rotator about its short axis with period `P`
//! ([`RotationModel::PrincipalAxis`]). The initial attitude is the precession angle `phi_L(0)`
//! and a time shift `t0` of the motion (the body is evaluated at `t + t0`): with `M` fixed, the
//! torque-free orbit is the `(phi, psi)` torus and these are its two phases. (The mirror branch,
//! the body turned end over end, is the same lightcurve for an ellipsoid, which is centrally
//! symmetric, so it is not a parameter.) The geometry is fixed, the directions of the observer and
//! the Sun relative to `M` by [`Geometry::from_angles`]: the aspect of `M`, the Sun's position
//! angle about the line of sight and the phase angle (known from the ephemeris, or free).
//!
//! The scattering law is Lommel-Seeliger, in the closed form of [`crate::ls_ellipsoid`]: one
//! model point costs one attitude and one O(1) integral. The magnitudes are
//! `-2.5 log10 I(t) + z`, with a zero point `z` for the calibrated blocks together and one for each
//! block of relative photometry; the zero points are solved exactly at every step (they enter
//! linearly: variable projection), so the search is over the rotation and the geometry only.
//!
//! # The fit and the search
//!
//! Levenberg-Marquardt with a forward-difference Jacobian (steps sized so that the phase of the
//! longest lever arm, `2 pi f T`, moves by ~1e-5 rad), bounds by projection. The global search
//! ([`invert`]) starts from seeds (the blind analysis's ranked readings with the shape and
//! geometry its ranking found, [`seeds_from_report`]; or any the caller gives), tries a grid of
//! the two torus phases and both hemispheres of `M` at each, and runs Levenberg-Marquardt from
//! the best starts, in parallel (deterministic: the starts are fixed by the seeds and the search
//! seed, and results are sorted). It returns every distinct minimum whose chi^2 is within
//! [`InversionOptions::noise_widths`] widths `sqrt(2 nu)` (scaled by the reduced chi^2) of the
//! best, each with standard errors from the covariance.
//!
//! A fixed geometry leaves four poles that make the same lightcurve ([`equivalent_poles`]); each
//! solution lists them, and two solutions that differ only by them are one minimum.
//!
//! Left for later: geometry from an ephemeris (the pole as ecliptic lambda, beta), Lambert and
//! Hapke ellipsoids (no closed form: a quadrature), free moment ratios, a convex mesh, chi^2
//! profiles of the periods.

use nalgebra::{DMatrix, DVector};
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64Mcg;
use rayon::prelude::*;
use std::f64::consts::PI;

use crate::dynamics::{Body, Convention, Mode, SpinState};
use crate::fitting::FitData;
use crate::geometry::Geometry;
use crate::ls_ellipsoid::ls_integral_km2;
use crate::progress::Progress;

/// Errors of the inversion.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum InversionError {
    #[error("too few points for the inversion: {n}, need at least {need}")]
    TooFewPoints { n: usize, need: usize },
    #[error("no seed to start the search from")]
    NoSeeds,
    #[error("seed {index}: {reason}")]
    InvalidSeed { index: usize, reason: String },
    #[error("invalid option {name} = {value}: {reason}")]
    InvalidOption {
        name: &'static str,
        value: f64,
        reason: &'static str,
    },
    #[error("the model cannot be evaluated: {0}")]
    Model(String),
    #[error("no start converged to a finite chi^2")]
    NoSolution,
}

/// What rotates: a tumbler in a mode, or a principal-axis rotator about the short axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RotationModel {
    Tumbler(Mode),
    PrincipalAxis,
}

impl RotationModel {
    pub fn name(self) -> &'static str {
        match self {
            RotationModel::Tumbler(Mode::Lam) => "LAM",
            RotationModel::Tumbler(Mode::Sam) => "SAM",
            RotationModel::PrincipalAxis => "PA",
        }
    }
}

/// One model: rotation, shape, initial attitude and geometry.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ModelParams {
    pub model: RotationModel,
    /// `P_phi_L` of a tumbler; the rotation period of a principal-axis rotator.
    pub p_phi_l_days: f64,
    /// `P_psi` of a tumbler (not used by a principal-axis rotator).
    pub p_psi_days: f64,
    pub b_over_a: f64,
    pub c_over_a: f64,
    /// `phi_L` at `t = -t0`, rad.
    pub phi0_rad: f64,
    /// The time shift of the motion: the body is evaluated at `t + t0` (`t` from the data's
    /// reference time).
    pub t0_days: f64,
    /// Angle between `M` and the line of sight, deg.
    pub aspect_deg: f64,
    pub phase_deg: f64,
    /// The Sun's position angle about the line of sight (see [`Geometry::from_angles`]), deg.
    pub sun_position_angle_deg: f64,
}

/// Bounds of the fitted shape (`b/a` and `c/b`): away from the spheroids, whose inertia is
/// degenerate for a tumbler, and from needles.
pub const SHAPE_RATIO_BOUNDS: [f64; 2] = [0.2, 0.99];
/// Largest fitted phase angle, deg (the closed form is ill-conditioned towards 180 deg).
pub const PHASE_MAX_DEG: f64 = 150.0;

impl ModelParams {
    /// The spin state (an error when the periods are not admissible for the shape and mode).
    pub fn state(&self) -> Result<SpinState, InversionError> {
        Ok(self
            .unphased_state()?
            .with_initial_phi(Convention::L, self.phi0_rad))
    }

    /// The state before its precession angle is set: what the rotation and the shape fix (the
    /// inverse problem), shared by models that differ only in the attitude or the geometry.
    fn unphased_state(&self) -> Result<SpinState, InversionError> {
        let body = Body::from_semi_axes_km([1.0, self.b_over_a, self.c_over_a])
            .map_err(|e| InversionError::Model(e.to_string()))?;
        match self.model {
            RotationModel::Tumbler(mode) => {
                SpinState::from_periods_l(&body, mode, self.p_phi_l_days, self.p_psi_days)
            }
            RotationModel::PrincipalAxis => {
                SpinState::from_omega(&body, [0.0, 0.0, 2.0 * PI / self.p_phi_l_days])
            }
        }
        .map_err(|e| InversionError::Model(e.to_string()))
    }

    /// The fixed geometry.
    pub fn geometry(&self) -> Result<Geometry, InversionError> {
        Geometry::from_angles(
            self.aspect_deg.to_radians(),
            self.phase_deg.to_radians(),
            self.sun_position_angle_deg.to_radians(),
        )
        .map_err(|e| InversionError::Model(e.to_string()))
    }

    /// `P_phi_S` of a tumbler (from the state), days.
    pub fn p_phi_s_days(&self) -> Option<f64> {
        match self.model {
            RotationModel::Tumbler(_) => self.state().ok().map(|s| s.periods().phi_s_days),
            RotationModel::PrincipalAxis => None,
        }
    }

    /// `M` in the frame fixed by the observer and the Sun: z to the observer, x towards the Sun's
    /// direction across the line of sight, y = z x x. `None` for a degenerate geometry.
    pub fn pole_in_scattering_frame(&self) -> Option<[f64; 3]> {
        let Ok(Geometry::Fixed {
            observer: o,
            sun: s,
        }) = self.geometry()
        else {
            return None;
        };
        let so = s[0] * o[0] + s[1] * o[1] + s[2] * o[2];
        let ex = [0, 1, 2].map(|k| s[k] - so * o[k]);
        let len = (ex[0] * ex[0] + ex[1] * ex[1] + ex[2] * ex[2]).sqrt();
        if len < 1e-9 {
            // Zero phase: no scattering plane; only the aspect counts.
            return Some([self.aspect_deg.to_radians().sin(), 0.0, o[2]]);
        }
        let ex = ex.map(|v| v / len);
        let ey = [
            o[1] * ex[2] - o[2] * ex[1],
            o[2] * ex[0] - o[0] * ex[2],
            o[0] * ex[1] - o[1] * ex[0],
        ];
        // M is the inertial Z.
        Some([ex[2], ey[2], o[2]])
    }
}

/// The poles a fixed geometry cannot tell apart, in the scattering frame
/// ([`ModelParams::pole_in_scattering_frame`]): `M` itself; its mirror image in the scattering
/// plane (the whole scene reflected, the rotation reversed: the angular momentum, an axial vector,
/// goes to `(-x, y, -z)`); and both turned by 180 deg about the bisector of the phase angle, which
/// exchanges the observer and the Sun, and the Lommel-Seeliger (like the Lambert) brightness is
/// symmetric in the two (reciprocity, `I(e0, e) = I(e, e0)`). Measured: fits from the true pole and
/// from its bisector image reach the same chi^2 (to 0.1 in 1600 points). A geometry that changes
/// over the run breaks these; a fixed one leaves four.
pub fn equivalent_poles(pole: [f64; 3], phase_deg: f64) -> [[f64; 3]; 4] {
    let h = 0.5 * phase_deg.to_radians();
    // The bisector of the observer (z) and the Sun (in the x-z plane at the phase angle).
    let bis = [h.sin(), 0.0, h.cos()];
    let d = pole[0] * bis[0] + pole[1] * bis[1] + pole[2] * bis[2];
    let swapped = [0, 1, 2].map(|k| 2.0 * d * bis[k] - pole[k]);
    let mirror = |v: [f64; 3]| [-v[0], v[1], -v[2]];
    [pole, mirror(pole), swapped, mirror(swapped)]
}

/// `(aspect, Sun position angle)` in degrees of a pole given in the scattering frame.
pub fn pole_angles_deg(pole: [f64; 3]) -> (f64, f64) {
    let aspect = pole[2].clamp(-1.0, 1.0).acos().to_degrees();
    let pa = (-pole[1]).atan2(pole[0]).to_degrees().rem_euclid(360.0);
    (aspect, pa)
}

/// Angle between the pole (`M`) of `a` and that of `b`, deg, and the smallest angle between
/// `a`'s pole and any of `b`'s fixed-geometry equivalents ([`equivalent_poles`]): `(direct,
/// nearest equivalent)`. `None` for a degenerate geometry.
pub fn pole_separation_deg(a: &ModelParams, b: &ModelParams) -> Option<(f64, f64)> {
    let p = a.pole_in_scattering_frame()?;
    let q = b.pole_in_scattering_frame()?;
    let ang = |u: [f64; 3], v: [f64; 3]| {
        (u[0] * v[0] + u[1] * v[1] + u[2] * v[2])
            .clamp(-1.0, 1.0)
            .acos()
            .to_degrees()
    };
    let nearest = equivalent_poles(q, b.phase_deg)
        .iter()
        .map(|&e| ang(p, e))
        .fold(f64::INFINITY, f64::min);
    Some((ang(p, q), nearest))
}

/// Model magnitudes `-2.5 log10 I` (no zero point) at times `t_days` (from the data's reference
/// time), closed-form Lommel-Seeliger. An error where the body is dark (no lit and visible area).
pub fn model_mag(params: &ModelParams, t_days: &[f64]) -> Result<Vec<f64>, InversionError> {
    model_mag_in(params, &params.state()?, t_days)
}

/// [`model_mag`] with the state given (it must be `params.state()`).
fn model_mag_in(
    params: &ModelParams,
    state: &SpinState,
    t_days: &[f64],
) -> Result<Vec<f64>, InversionError> {
    let Geometry::Fixed { observer, sun } = params.geometry()? else {
        return Err(InversionError::Model("not a fixed geometry".into()));
    };
    let semi = [1.0, params.b_over_a, params.c_over_a];
    t_days
        .iter()
        .map(|&t| {
            let r = state.attitude(t + params.t0_days).matrix;
            let sb = mat_t_vec(&r, sun);
            let ob = mat_t_vec(&r, observer);
            let i = ls_integral_km2(semi, sb, ob);
            if i > 0.0 && i.is_finite() {
                Ok(-2.5 * i.log10())
            } else {
                Err(InversionError::Model(format!(
                    "the body is dark at t = {t} d"
                )))
            }
        })
        .collect()
}

fn mat_t_vec(r: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|j| r[0][j] * v[0] + r[1][j] * v[1] + r[2][j] * v[2])
}

/// The photometry the inversion fits: times from the reference time, magnitudes, weights and the
/// zero-point class of each point (0: the calibrated blocks together; `1 + g`: block `g` of
/// relative photometry).
#[derive(Debug, Clone)]
pub struct InversionData {
    t_days: Vec<f64>,
    mag: Vec<f64>,
    weight: Vec<f64>,
    class: Vec<usize>,
    n_classes: usize,
    span_days: f64,
}

/// Fewest points the inversion accepts.
pub const MIN_POINTS: usize = 30;

impl InversionData {
    /// From the fitting module's data (its blocks and which have free zero points).
    pub fn from_fit_data(data: &FitData) -> Result<InversionData, InversionError> {
        if data.len() < MIN_POINTS {
            return Err(InversionError::TooFewPoints {
                n: data.len(),
                need: MIN_POINTS,
            });
        }
        let fitted = data.zero_point_fitted();
        let class: Vec<usize> = data
            .groups()
            .iter()
            .map(|&g| if fitted[g] { 1 + g } else { 0 })
            .collect();
        Ok(InversionData {
            t_days: data.t_rel_days().to_vec(),
            mag: data.centred_mag().to_vec(),
            weight: data.weights().to_vec(),
            n_classes: 1 + fitted.len(),
            class,
            span_days: data.span_days(),
        })
    }

    pub fn len(&self) -> usize {
        self.t_days.len()
    }

    pub fn is_empty(&self) -> bool {
        self.t_days.is_empty()
    }

    /// Number of zero points fitted (classes with points).
    pub fn n_zero_points(&self) -> usize {
        let mut seen = vec![false; self.n_classes];
        for &c in &self.class {
            seen[c] = true;
        }
        seen.iter().filter(|&&s| s).count()
    }

    /// Whitened residuals with the zero points solved exactly; `None` if the model fails.
    fn residuals(&self, p: &ModelParams) -> Option<Vec<f64>> {
        self.residuals_in(p, &p.state().ok()?)
    }

    /// [`InversionData::residuals`] with the state given (it must be `p.state()`).
    fn residuals_in(&self, p: &ModelParams, state: &SpinState) -> Option<Vec<f64>> {
        let m = model_mag_in(p, state, &self.t_days).ok()?;
        let mut sw = vec![0.0; self.n_classes];
        let mut swr = vec![0.0; self.n_classes];
        for (((&c, &w), &y), &mm) in self.class.iter().zip(&self.weight).zip(&self.mag).zip(&m) {
            sw[c] += w;
            swr[c] += w * (y - mm);
        }
        let z: Vec<f64> = sw
            .iter()
            .zip(&swr)
            .map(|(w, r)| if *w > 0.0 { r / w } else { 0.0 })
            .collect();
        Some(
            (0..self.len())
                .map(|n| self.weight[n].sqrt() * (self.mag[n] - m[n] - z[self.class[n]]))
                .collect(),
        )
    }

    /// Times from the reference time, days.
    pub fn t_days(&self) -> &[f64] {
        &self.t_days
    }

    /// The magnitudes fitted (centred by block, as [`FitData::centred_mag`]).
    pub fn mag(&self) -> &[f64] {
        &self.mag
    }

    /// The model's magnitudes with its zero points solved, on the scale of [`InversionData::mag`].
    pub fn fitted_mag(&self, p: &ModelParams) -> Result<Vec<f64>, InversionError> {
        let r = self
            .residuals(p)
            .ok_or_else(|| InversionError::Model("the model cannot be evaluated".into()))?;
        Ok((0..self.len())
            .map(|n| self.mag[n] - r[n] / self.weight[n].sqrt())
            .collect())
    }

    /// chi^2 of a model (zero points solved), infinite if it cannot be evaluated.
    pub fn chi2(&self, p: &ModelParams) -> f64 {
        self.residuals(p)
            .map_or(f64::INFINITY, |r| r.iter().map(|x| x * x).sum())
    }
}

/// Which of the model's quantities are fitted, as an index list into the parameter vector
/// `[f_phi_L (or f), f_psi, b/a, c/b, phi0, t0, aspect, Sun PA, phase]`.
fn free_indices(model: RotationModel, fit_phase: bool) -> Vec<usize> {
    let mut v = match model {
        RotationModel::Tumbler(_) => vec![0, 1, 2, 3, 4, 5, 6, 7],
        // The phase along the spin and the time shift are the same for a principal-axis rotator.
        RotationModel::PrincipalAxis => vec![0, 2, 3, 4, 6, 7],
    };
    if fit_phase {
        v.push(8);
    }
    v
}

fn to_vector(p: &ModelParams) -> [f64; 9] {
    [
        1.0 / p.p_phi_l_days,
        if p.p_psi_days.is_finite() {
            1.0 / p.p_psi_days
        } else {
            0.0
        },
        p.b_over_a,
        p.c_over_a / p.b_over_a,
        p.phi0_rad,
        p.t0_days,
        p.aspect_deg,
        p.sun_position_angle_deg,
        p.phase_deg,
    ]
}

fn from_vector(model: RotationModel, x: &[f64; 9]) -> ModelParams {
    ModelParams {
        model,
        p_phi_l_days: 1.0 / x[0],
        p_psi_days: match model {
            RotationModel::Tumbler(_) => 1.0 / x[1],
            RotationModel::PrincipalAxis => f64::NAN,
        },
        b_over_a: x[2],
        c_over_a: x[2] * x[3],
        phi0_rad: x[4],
        t0_days: x[5],
        aspect_deg: x[6],
        sun_position_angle_deg: x[7],
        phase_deg: x[8],
    }
}

/// Keep a parameter vector inside the bounds (shape ratios, aspect in [0, 180] by reflection,
/// phase, angles wrapped).
fn project(x: &mut [f64; 9]) {
    let [lo, hi] = SHAPE_RATIO_BOUNDS;
    x[2] = x[2].clamp(lo, hi);
    x[3] = x[3].clamp(lo, hi);
    x[4] = x[4].rem_euclid(2.0 * PI);
    let mut a = x[6].rem_euclid(360.0);
    if a > 180.0 {
        a = 360.0 - a;
    }
    x[6] = a;
    x[7] = x[7].rem_euclid(360.0);
    x[8] = x[8].clamp(0.0, PHASE_MAX_DEG);
}

/// A local fit's outcome.
#[derive(Debug, Clone)]
struct LocalFit {
    params: ModelParams,
    chi2: f64,
    /// Covariance of the free parameters (unscaled, `(J^T J)^-1`), in the order of `free`.
    covariance: Option<DMatrix<f64>>,
    free: Vec<usize>,
    iterations: usize,
}

/// Levenberg-Marquardt iterations at most (of the screening fits, and of the polished ones), and
/// the relative chi^2 decrease that ends them.
const LM_SCREEN_ITERATIONS: usize = 12;
const LM_MAX_ITERATIONS: usize = 80;
const LM_RELATIVE_TOLERANCE: f64 = 1e-9;

fn fd_steps(x: &[f64; 9], span_days: f64) -> [f64; 9] {
    // Phase of the longest lever arm moved by ~1e-5 rad (frequencies, time shift); 1e-5 in the
    // ratios; 1e-4 deg in the angles.
    let f_fast = x[0].abs().max(x[1].abs()).max(1e-9);
    [
        1e-5 / (2.0 * PI * span_days.max(1e-6)),
        1e-5 / (2.0 * PI * span_days.max(1e-6)),
        1e-5,
        1e-5,
        1e-5,
        1e-5 / (2.0 * PI * f_fast),
        1e-4,
        1e-4,
        1e-4,
    ]
}

/// Forward-difference Jacobian of the whitened residuals `r` at `x` in the free parameters.
fn jacobian(
    data: &InversionData,
    model: RotationModel,
    x: &[f64; 9],
    r: &[f64],
    free: &[usize],
    jac: &mut DMatrix<f64>,
) -> Option<()> {
    let h = fd_steps(x, data.span_days);
    // Steps in the rotation or the shape (indices 0-3) solve the inverse problem again; steps in
    // the attitude and the geometry share the state of `x` (only its precession angle is set).
    let base = from_vector(model, x).unphased_state().ok()?;
    for (col, &k) in free.iter().enumerate() {
        let mut xp = *x;
        xp[k] += h[k];
        let p = from_vector(model, &xp);
        let rp = if k <= 3 {
            data.residuals(&p)?
        } else {
            let state = base.clone().with_initial_phi(Convention::L, p.phi0_rad);
            data.residuals_in(&p, &state)?
        };
        for (i, (a, b)) in rp.iter().zip(r).enumerate() {
            jac[(i, col)] = (a - b) / h[k];
        }
    }
    Some(())
}

fn local_fit(
    data: &InversionData,
    start: &ModelParams,
    fit_phase: bool,
    max_iterations: usize,
) -> Option<LocalFit> {
    let model = start.model;
    let free = free_indices(model, fit_phase);
    let np = free.len();
    let mut x = to_vector(start);
    project(&mut x);
    let mut r = data.residuals(&from_vector(model, &x))?;
    let mut chi2: f64 = r.iter().map(|v| v * v).sum();
    let mut lambda = 1e-3;
    let mut iterations = 0;
    let n = data.len();
    let mut jac = DMatrix::<f64>::zeros(n, np);
    let mut jac_ok = false;
    while iterations < max_iterations {
        iterations += 1;
        if !jac_ok {
            jacobian(data, model, &x, &r, &free, &mut jac)?;
            jac_ok = true;
        }
        let jt = jac.transpose();
        let a = &jt * &jac;
        let g = &jt * DVector::from_column_slice(&r);
        let mut improved = false;
        for _ in 0..12 {
            let mut aa = a.clone();
            for k in 0..np {
                aa[(k, k)] += lambda * a[(k, k)].max(1e-12);
            }
            let Some(ch) = aa.cholesky() else {
                lambda *= 10.0;
                continue;
            };
            let delta = ch.solve(&(-&g));
            let mut xn = x;
            for (col, &k) in free.iter().enumerate() {
                xn[k] += delta[col];
            }
            project(&mut xn);
            if let Some(rn) = data.residuals(&from_vector(model, &xn)) {
                let c: f64 = rn.iter().map(|v| v * v).sum();
                if c < chi2 {
                    let rel = (chi2 - c) / chi2.max(1e-300);
                    x = xn;
                    r = rn;
                    chi2 = c;
                    lambda = (lambda / 3.0).max(1e-9);
                    improved = true;
                    jac_ok = false;
                    if rel < LM_RELATIVE_TOLERANCE {
                        iterations = max_iterations;
                    }
                    break;
                }
            }
            lambda *= 4.0;
        }
        if !improved {
            break;
        }
    }
    // The covariance at the end point.
    jacobian(data, model, &x, &r, &free, &mut jac)?;
    let a = jac.transpose() * &jac;
    let covariance = a.try_inverse();
    Some(LocalFit {
        params: from_vector(model, &x),
        chi2,
        covariance,
        free,
        iterations,
    })
}

/// A starting point of the search: a rotation and the shape and geometry to try first.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Seed {
    pub model: RotationModel,
    pub p_phi_l_days: f64,
    /// Not used by a principal-axis seed.
    pub p_psi_days: f64,
    pub b_over_a: f64,
    pub c_over_a: f64,
    pub aspect_deg: f64,
    pub sun_position_angle_deg: f64,
}

/// Options of [`invert`].
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct InversionOptions {
    /// The phase angle, deg, when known (fixed in the fit); `None` fits it.
    pub phase_deg: Option<f64>,
    /// Grid of each torus phase (`phi0` and `t0`) tried at every seed.
    pub phase_grid: usize,
    /// Random starts (shape, geometry and phases drawn uniformly) per seed, beside the grid.
    pub random_starts: usize,
    /// Short Levenberg-Marquardt runs per seed (screening), from its best starts.
    pub fits_per_seed: usize,
    /// Screening fits polished to convergence, per model kind (LAM, SAM, principal axis).
    pub polished_per_model: usize,
    /// Solutions kept within this many noise widths `sqrt(2 nu)` (times the reduced chi^2) of
    /// the best chi^2.
    pub noise_widths: f64,
    pub seed: u64,
}

impl Default for InversionOptions {
    fn default() -> Self {
        InversionOptions {
            phase_deg: None,
            phase_grid: 6,
            random_starts: 24,
            fits_per_seed: 3,
            polished_per_model: 4,
            noise_widths: 1.0,
            seed: 1,
        }
    }
}

impl InversionOptions {
    pub fn validate(&self) -> Result<(), InversionError> {
        if let Some(p) = self.phase_deg
            && !(p.is_finite() && (0.0..=PHASE_MAX_DEG).contains(&p))
        {
            return Err(InversionError::InvalidOption {
                name: "phase_deg",
                value: p,
                reason: "must be in [0, 150]",
            });
        }
        for (name, v) in [
            ("phase_grid", self.phase_grid),
            ("fits_per_seed", self.fits_per_seed),
            ("polished_per_model", self.polished_per_model),
        ] {
            if v == 0 {
                return Err(InversionError::InvalidOption {
                    name,
                    value: 0.0,
                    reason: "must be at least 1",
                });
            }
        }
        if !(self.noise_widths.is_finite() && self.noise_widths > 0.0) {
            return Err(InversionError::InvalidOption {
                name: "noise_widths",
                value: self.noise_widths,
                reason: "must be positive",
            });
        }
        Ok(())
    }
}

/// One minimum of the search.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Solution {
    /// 1 = best chi^2.
    pub rank: usize,
    pub params: ModelParams,
    pub p_phi_s_days: Option<f64>,
    /// Standard errors (covariance scaled by the reduced chi^2); `None` where singular.
    pub sigma_p_phi_l_days: Option<f64>,
    pub sigma_p_psi_days: Option<f64>,
    pub sigma_p_phi_s_days: Option<f64>,
    pub sigma_b_over_a: Option<f64>,
    pub sigma_c_over_a: Option<f64>,
    pub sigma_aspect_deg: Option<f64>,
    /// The `(aspect, Sun position angle)` pairs, deg, of the poles that the fixed geometry cannot
    /// tell from this one ([`equivalent_poles`]), the solution's own first.
    pub equivalent_poles_deg: Vec<(f64, f64)>,
    pub chi2: f64,
    pub reduced_chi2: f64,
    pub delta_chi2: f64,
    /// `chi2 + k ln N` (free parameters and zero points).
    pub bic: f64,
    pub n_parameters: usize,
    pub iterations: usize,
    /// The seed the minimum came from.
    pub seed_index: usize,
}

/// The outcome of [`invert`].
#[derive(Debug, Clone, serde::Serialize)]
pub struct Inversion {
    /// The distinct minima within the threshold, best first.
    pub solutions: Vec<Solution>,
    /// The best principal-axis minimum, if principal-axis seeds were given, and the best
    /// tumbler's BIC minus it (negative: the tumbler is preferred).
    pub best_principal_axis: Option<Solution>,
    pub tumbler_minus_principal_axis_bic: Option<f64>,
    /// chi^2 threshold used (absolute).
    pub chi2_threshold: f64,
    pub starts_evaluated: usize,
    pub local_fits: usize,
    pub model_evaluations_estimate: usize,
}

/// The blind analysis's ranked readings (best first, at most `max`) as seeds, each with the shape
/// and geometry its ranking found, and the single period as a principal-axis seed.
pub fn seeds_from_report(report: &crate::analysis::Report, max: usize) -> Vec<Seed> {
    let mut out: Vec<Seed> = report
        .readings_ranked
        .iter()
        .take(max)
        .map(|r| {
            let m = r.model.as_ref();
            Seed {
                model: RotationModel::Tumbler(r.reading.mode),
                p_phi_l_days: r.reading.p_phi_l_days,
                p_psi_days: r.reading.p_psi_days,
                b_over_a: m.map_or(0.7, |m| m.b_over_a),
                c_over_a: m.map_or(0.45, |m| m.c_over_a),
                aspect_deg: m.map_or(60.0, |m| m.aspect_deg),
                sun_position_angle_deg: m.map_or(0.0, |m| m.sun_position_angle_deg),
            }
        })
        .collect();
    // The single period and its double: a single Fourier fit of an ellipsoid's double-peaked
    // lightcurve often settles on half the rotation period.
    let single = &report.fit.single;
    if let Some(&f) = single.freqs_cpd.first()
        && f > 0.0
    {
        for p in [1.0 / f, 2.0 / f] {
            out.push(Seed {
                model: RotationModel::PrincipalAxis,
                p_phi_l_days: p,
                p_psi_days: f64::NAN,
                b_over_a: 0.7,
                c_over_a: 0.5,
                aspect_deg: 60.0,
                sun_position_angle_deg: 0.0,
            });
        }
    }
    out
}

fn check_seed(index: usize, s: &Seed) -> Result<(), InversionError> {
    let bad = |reason: &str| {
        Err(InversionError::InvalidSeed {
            index,
            reason: reason.to_string(),
        })
    };
    if !(s.p_phi_l_days.is_finite() && s.p_phi_l_days > 0.0) {
        return bad("P_phi_L must be positive and finite");
    }
    if matches!(s.model, RotationModel::Tumbler(_))
        && !(s.p_psi_days.is_finite() && s.p_psi_days > 0.0)
    {
        return bad("P_psi must be positive and finite");
    }
    if !(s.b_over_a > 0.0 && s.b_over_a <= 1.0 && s.c_over_a > 0.0 && s.c_over_a <= s.b_over_a) {
        return bad("the shape must have 0 < c/a <= b/a <= 1");
    }
    if !(s.aspect_deg.is_finite() && s.sun_position_angle_deg.is_finite()) {
        return bad("the geometry angles must be finite");
    }
    Ok(())
}

/// The global search (module docs).
pub fn invert(
    data: &InversionData,
    seeds: &[Seed],
    opts: &InversionOptions,
    progress: &dyn Progress,
) -> Result<Inversion, InversionError> {
    opts.validate()?;
    if seeds.is_empty() {
        return Err(InversionError::NoSeeds);
    }
    for (i, s) in seeds.iter().enumerate() {
        check_seed(i, s)?;
    }
    let fit_phase = opts.phase_deg.is_none();
    let phase0 = opts.phase_deg.unwrap_or(20.0);
    progress.start((seeds.len() * opts.fits_per_seed) as u64);
    // Starts per seed: the grid of the two torus phases at the seed's geometry and its other
    // hemisphere, and random starts.
    let per_seed: Vec<(usize, Vec<(f64, ModelParams)>)> = seeds
        .par_iter()
        .enumerate()
        .map(|(si, s)| {
            let [lo, hi] = SHAPE_RATIO_BOUNDS;
            let base = ModelParams {
                model: s.model,
                p_phi_l_days: s.p_phi_l_days,
                p_psi_days: s.p_psi_days,
                b_over_a: s.b_over_a.clamp(lo, hi),
                c_over_a: s.c_over_a.clamp(lo * lo, hi * s.b_over_a.clamp(lo, hi)),
                phi0_rad: 0.0,
                t0_days: 0.0,
                aspect_deg: s.aspect_deg.clamp(0.0, 180.0),
                phase_deg: phase0,
                sun_position_angle_deg: s.sun_position_angle_deg,
            };
            let t_period = match s.model {
                RotationModel::Tumbler(_) => s.p_psi_days,
                RotationModel::PrincipalAxis => s.p_phi_l_days,
            };
            let n = opts.phase_grid;
            let mut starts = Vec::new();
            for hemi in [false, true] {
                for i in 0..n {
                    for j in 0..n {
                        let mut p = base;
                        if hemi {
                            p.aspect_deg = 180.0 - base.aspect_deg;
                        }
                        p.phi0_rad = 2.0 * PI * i as f64 / n as f64;
                        if matches!(s.model, RotationModel::Tumbler(_)) {
                            p.t0_days = t_period * j as f64 / n as f64;
                        } else if j > 0 {
                            continue;
                        }
                        starts.push(p);
                    }
                }
            }
            let mut rng = Pcg64Mcg::seed_from_u64(opts.seed ^ (si as u64).wrapping_mul(0x9E37));
            for _ in 0..opts.random_starts {
                let mut p = base;
                let b = rng.random_range(0.35..0.97);
                p.b_over_a = b;
                p.c_over_a = b * rng.random_range(0.3..0.97);
                p.aspect_deg = rng.random_range(-1.0f64..1.0).acos().to_degrees();
                p.sun_position_angle_deg = rng.random_range(0.0..360.0);
                p.phi0_rad = rng.random_range(0.0..2.0 * PI);
                p.t0_days = rng.random_range(0.0..1.0) * t_period;
                starts.push(p);
            }
            let mut scored: Vec<(f64, ModelParams)> =
                starts.into_iter().map(|p| (data.chi2(&p), p)).collect();
            scored.sort_by(|a, b| a.0.total_cmp(&b.0));
            (si, scored)
        })
        .collect();
    let starts_evaluated: usize = per_seed.iter().map(|(_, s)| s.len()).sum();
    let jobs: Vec<(usize, ModelParams)> = per_seed
        .iter()
        .flat_map(|(si, scored)| {
            scored
                .iter()
                .filter(|(c, _)| c.is_finite())
                .take(opts.fits_per_seed)
                .map(move |(_, p)| (*si, *p))
        })
        .collect();
    // Screening: a short fit from each start, then the best distinct ones polished to convergence.
    let screened: Vec<(usize, LocalFit)> = jobs
        .par_iter()
        .filter_map(|(si, p)| {
            let r = local_fit(data, p, fit_phase, LM_SCREEN_ITERATIONS).map(|f| (*si, f));
            progress.advance(1);
            r
        })
        .collect();
    let mut order: Vec<&(usize, LocalFit)> = screened
        .iter()
        .filter(|(_, f)| f.chi2.is_finite())
        .collect();
    order.sort_by(|a, b| a.1.chi2.total_cmp(&b.1.chi2).then(a.0.cmp(&b.0)));
    // The best screening fits of each model kind are polished (a principal-axis rotator and each
    // mode compete on their own).
    let mut polish: Vec<(usize, ModelParams)> = Vec::new();
    for kind in [
        RotationModel::Tumbler(Mode::Lam),
        RotationModel::Tumbler(Mode::Sam),
        RotationModel::PrincipalAxis,
    ] {
        polish.extend(
            order
                .iter()
                .filter(|(_, f)| f.params.model == kind)
                .take(opts.polished_per_model)
                .map(|(si, f)| (*si, f.params)),
        );
    }
    let fits: Vec<(usize, LocalFit)> = polish
        .par_iter()
        .filter_map(|(si, p)| local_fit(data, p, fit_phase, LM_MAX_ITERATIONS).map(|f| (*si, f)))
        .collect();
    let local_fits = jobs.len() + polish.len();
    let evals: usize = fits
        .iter()
        .chain(screened.iter())
        .map(|(_, f)| f.iterations * (f.free.len() + 2))
        .sum::<usize>()
        + starts_evaluated;
    let n = data.len();
    let n_zero = data.n_zero_points();
    let mut sols: Vec<Solution> = fits
        .into_iter()
        .filter(|(_, f)| f.chi2.is_finite())
        .map(|(si, f)| solution(si, &f, n, n_zero))
        .collect();
    if sols.is_empty() {
        return Err(InversionError::NoSolution);
    }
    sols.sort_by(|a, b| {
        a.chi2
            .total_cmp(&b.chi2)
            .then(a.seed_index.cmp(&b.seed_index))
    });
    let best_pa = sols
        .iter()
        .find(|s| s.params.model == RotationModel::PrincipalAxis)
        .cloned();
    let best_tumbler_bic = sols
        .iter()
        .filter(|s| s.params.model != RotationModel::PrincipalAxis)
        .map(|s| s.bic)
        .min_by(f64::total_cmp);
    let best = sols[0].chi2;
    let nu = (n.saturating_sub(sols[0].n_parameters)).max(1) as f64;
    let threshold = best + opts.noise_widths * (2.0 * nu).sqrt() * (best / nu).max(1.0);
    let mut kept: Vec<Solution> = Vec::new();
    for s in sols.into_iter().filter(|s| s.chi2 <= threshold) {
        if !kept.iter().any(|k| same_minimum(k, &s)) {
            kept.push(s);
        }
    }
    for (i, s) in kept.iter_mut().enumerate() {
        s.rank = i + 1;
        s.delta_chi2 = s.chi2 - best;
    }
    let diff = match (&best_pa, best_tumbler_bic) {
        (Some(pa), Some(t)) => Some(t - pa.bic),
        _ => None,
    };
    Ok(Inversion {
        solutions: kept,
        best_principal_axis: best_pa,
        tumbler_minus_principal_axis_bic: diff,
        chi2_threshold: threshold,
        starts_evaluated,
        local_fits,
        model_evaluations_estimate: evals,
    })
}

fn solution(seed_index: usize, f: &LocalFit, n: usize, n_zero: usize) -> Solution {
    let k = f.free.len() + n_zero;
    let nu = n.saturating_sub(k).max(1) as f64;
    let red = f.chi2 / nu;
    let p = f.params;
    let var = |idx: usize| -> Option<f64> {
        let col = f.free.iter().position(|&k| k == idx)?;
        let c = f.covariance.as_ref()?;
        let v = c[(col, col)] * red.max(1.0);
        (v.is_finite() && v >= 0.0).then_some(v)
    };
    let cov = |i: usize, j: usize| -> Option<f64> {
        let a = f.free.iter().position(|&k| k == i)?;
        let b = f.free.iter().position(|&k| k == j)?;
        Some(f.covariance.as_ref()?[(a, b)] * red.max(1.0))
    };
    let f_phi = 1.0 / p.p_phi_l_days;
    let sigma_p_phi_l = var(0).map(|v| v.sqrt() / (f_phi * f_phi));
    let (mut sigma_psi, mut p_phi_s, mut sigma_phi_s) = (None, None, None);
    if let RotationModel::Tumbler(_) = p.model {
        let f_psi = 1.0 / p.p_psi_days;
        sigma_psi = var(1).map(|v| v.sqrt() / (f_psi * f_psi));
        p_phi_s = p.p_phi_s_days();
        if let Some(ps) = p_phi_s {
            // f_phi_S = f_phi_L + s f_psi with s = +-1 (from the state's periods).
            let s = ((1.0 / ps - f_phi) / f_psi).round();
            if let (Some(a), Some(b), Some(c)) = (var(0), var(1), cov(0, 1)) {
                let v = a + s * s * b + 2.0 * s * c;
                sigma_phi_s = (v >= 0.0).then(|| v.sqrt() * ps * ps);
            }
        }
    }
    // c/a = b (c/b): propagate.
    let sigma_c = match (var(2), var(3), cov(2, 3)) {
        (Some(vb), Some(vq), Some(c)) => {
            let q = p.c_over_a / p.b_over_a;
            let v = q * q * vb + p.b_over_a * p.b_over_a * vq + 2.0 * q * p.b_over_a * c;
            (v >= 0.0).then(|| v.sqrt())
        }
        _ => None,
    };
    Solution {
        rank: 0,
        params: p,
        p_phi_s_days: p_phi_s,
        sigma_p_phi_l_days: sigma_p_phi_l,
        sigma_p_psi_days: sigma_psi,
        sigma_p_phi_s_days: sigma_phi_s,
        sigma_b_over_a: var(2).map(f64::sqrt),
        sigma_c_over_a: sigma_c,
        sigma_aspect_deg: var(6).map(f64::sqrt),
        equivalent_poles_deg: p
            .pole_in_scattering_frame()
            .map(|q| {
                equivalent_poles(q, p.phase_deg)
                    .iter()
                    .map(|&e| pole_angles_deg(e))
                    .collect()
            })
            .unwrap_or_default(),
        chi2: f.chi2,
        reduced_chi2: red,
        delta_chi2: 0.0,
        bic: f.chi2 + k as f64 * (n as f64).ln(),
        n_parameters: k,
        iterations: f.iterations,
        seed_index,
    }
}

/// Two solutions are one minimum when the model, the periods (to 2 sigma, or 1e-6 relative), the
/// shape (0.02) and the pole (5 deg, to it or one of its fixed-geometry equivalents) agree.
fn same_minimum(a: &Solution, b: &Solution) -> bool {
    if a.params.model != b.params.model {
        return false;
    }
    let close = |x: f64, y: f64, sx: Option<f64>, sy: Option<f64>| {
        let s = sx.unwrap_or(0.0).max(sy.unwrap_or(0.0));
        (x - y).abs() <= (2.0 * s).max(1e-6 * x.abs())
    };
    if !close(
        a.params.p_phi_l_days,
        b.params.p_phi_l_days,
        a.sigma_p_phi_l_days,
        b.sigma_p_phi_l_days,
    ) {
        return false;
    }
    if matches!(a.params.model, RotationModel::Tumbler(_))
        && !close(
            a.params.p_psi_days,
            b.params.p_psi_days,
            a.sigma_p_psi_days,
            b.sigma_p_psi_days,
        )
    {
        return false;
    }
    if (a.params.b_over_a - b.params.b_over_a).abs() > 0.02
        || (a.params.c_over_a - b.params.c_over_a).abs() > 0.02
    {
        return false;
    }
    pole_separation_deg(&a.params, &b.params).is_some_and(|(d, m)| d.min(m) <= 5.0)
}

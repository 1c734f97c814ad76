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
//! symmetric, so it is not a parameter.)
//!
//! The geometry is either fixed, the directions of the observer and the Sun relative to `M` by
//! [`Geometry::from_angles`] (the aspect of `M`, the Sun's position angle about the line of
//! sight and the phase angle, known or free), or comes from an ephemeris
//! ([`InversionData::with_ephemeris`]: JPL Horizons position tables of the body, the observer and
//! the Sun). With an ephemeris the directions of every point are computed once in ecliptic
//! coordinates, with the light time (the body is evaluated at the emission time) and the
//! distances (`5 log10(r Delta)`, unless the magnitudes are already reduced), and each trial pole
//! `M = (lambda, beta)` only turns them ([`crate::geometry::ecliptic_to_inertial`], the frame of
//! the simulator); the phase angle of every point is known.
//!
//! The scattering law is Lommel-Seeliger, in the closed form of [`crate::ls_ellipsoid`]: one
//! model point costs one attitude and one O(1) integral. Other laws (Lambert, the Hapke presets)
//! have no closed form: they are rendered on the facets of a tessellated ellipsoid
//! ([`InversionData::with_facet_law`], `8 n^2` facets), which costs a sum over the facets per
//! point, so the search runs on the closed form and the law refits its minima
//! ([`InversionOptions::law`]). The magnitudes are
//! `-2.5 log10 I(t) + z`, with a zero point `z` for the calibrated blocks together and one for each
//! block of relative photometry; the zero points are solved exactly at every step (they enter
//! linearly: variable projection), so the search is over the rotation and the geometry only.
//!
//! # The fit and the search
//!
//! Levenberg-Marquardt with a forward-difference Jacobian (steps sized so that the phase of the
//! longest lever arm, `2 pi f T`, moves by ~1e-5 rad), bounds by projection. The global search
//! ([`invert`]) starts from seeds (the blind analysis's ranked readings with the shape and
//! geometry its ranking found, [`seeds_from_report`]; every small reading of its best frequency
//! pair, [`lattice_seeds`]; or any the caller gives), tries a grid of the two torus phases at
//! each of the seed's poles (with a fixed geometry the seed's and its other hemisphere; with an
//! ephemeris the seed's sky angles turned to ecliptic at the reference time, and their three
//! fixed-geometry equivalents, which the changing geometry tells apart) and random starts, and
//! runs Levenberg-Marquardt from the best starts, in parallel (deterministic: the starts are
//! fixed by the seeds and the search seed, and results are sorted). It returns every distinct
//! minimum whose chi^2 is within [`InversionOptions::noise_widths`] widths `sqrt(2 nu)` (scaled by
//! the reduced chi^2) of the best, each with standard errors from the covariance, and for the
//! best ([`InversionOptions::profiled`]) chi^2 profiles of the two periods: each frequency held on
//! a grid of its standard error, everything else refitted (a check of the covariance where the
//! minimum is not quadratic).
//!
//! When the best fit is poor (reduced chi^2 above
//! [`InversionOptions::restart_above_reduced_chi2`]), the search has often stopped in a wrong
//! minimum: at the right lines read wrongly (in a LAM, `(f_phi, f_psi)` and
//! `(f_phi, f_psi + f_phi / 2)` allow the same lines, [`same_line_pairs`]), or at the right periods
//! with a wrong shape and pole. It then runs once more from the best tumblers' periods and every
//! reading with the same allowed lines, with more short fits per seed, and the minima of both
//! passes compete.
//!
//! A fixed geometry leaves four poles that make the same lightcurve ([`equivalent_poles`]); each
//! solution lists them, and two solutions that differ only by them are one minimum. With an
//! ephemeris they are listed too (as ecliptic `lambda, beta`), but they are distinct minima.
//!
//! # Around the search
//!
//! Seeds come from the blind analysis ([`seeds_from_analysis`]) or from text: `MODE:P1[,P2]` in
//! hours and a prior analysis's summary JSON ([`parse_seed_hours`], [`seeds_from_summary_json`]).
//! An [`Inversion`] becomes the report of `tumble invert` (`solutions.json`) through
//! [`InversionReport::new`]: periods in hours, undefined values `None`.
//!
//! Left for later: free moment ratios (a non-uniform body), a convex mesh, torques.

use nalgebra::{DMatrix, DVector};
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64Mcg;
use rayon::prelude::*;
use std::f64::consts::PI;

use crate::dynamics::{Body, Convention, Mode, SpinState};
use crate::fitting::FitData;
use crate::geometry::{EphemerisGeometry, Geometry, PositionTable, ecliptic_to_inertial};
use crate::ls_ellipsoid::ls_integral_km2;
use crate::progress::Progress;
use crate::rendering::flux_at_attitude;
use crate::scattering::ScatteringLaw;
use crate::shapes::Mesh;
use crate::vec3::{cross, dot, mat_t_vec, norm, unit};

mod law_preset;
mod report;
mod seed_text;
pub use law_preset::LawPreset;
pub use report::{
    EclipticPoleReport, HOURS_PER_DAY, InversionReport, PoleAnglesReport, ProfilePointReport,
    ProfilesReport, SeedReport, SolutionReport,
};
pub use seed_text::{SeedTextError, parse_seed_hours, seeds_from_summary_json};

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
    #[error("geometry: {0}")]
    Geometry(String),
    /// The data's time column cannot be placed on the ephemeris's JD scale ([`time_zero_jd`]).
    #[error("the time column ({time_scale}) cannot be placed on the ephemeris: {reason}")]
    TimeScale {
        time_scale: String,
        reason: &'static str,
    },
    /// The best model is no better (by the BIC) than constant magnitudes: nothing to invert.
    #[error(
        "the data show no variation the model explains: chi^2 {chi2_best:.1} against {chi2_constant:.1} for constant magnitudes (BIC better by only {bic_gain:.1}, need {need})"
    )]
    NoSignal {
        chi2_best: f64,
        chi2_constant: f64,
        bic_gain: f64,
        need: f64,
    },
}

/// BIC by which the best model must beat constant magnitudes (the zero points alone).
pub(crate) const MIN_BIC_GAIN_OVER_CONSTANT: f64 = 10.0;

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
    /// With an ephemeris ([`InversionData::with_ephemeris`]) these three sky angles are not
    /// fitted: a solution reports them at the data's reference time, for information.
    pub sun_position_angle_deg: f64,
    /// Ecliptic longitude and latitude (J2000) of `M`, deg, with an ephemeris geometry; `NaN`
    /// with a fixed one.
    pub lambda_deg: f64,
    pub beta_deg: f64,
}

/// Largest fitted `b/a` and `c/b`: away from the spheroids, whose inertia is degenerate for a
/// tumbler.
pub(crate) const SHAPE_RATIO_MAX: f64 = 0.99;
/// Default smallest fitted `b/a` and `c/b` ([`InversionOptions::min_axis_ratio`]): away from
/// needles and sheets, where most asteroids are not ('Oumuamua may be).
pub const DEFAULT_MIN_AXIS_RATIO: f64 = 0.2;
/// Largest fitted phase angle, deg (the closed form is ill-conditioned towards 180 deg).
pub(crate) const PHASE_MAX_DEG: f64 = 150.0;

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
        let Some([ex, ey, o]) = scattering_frame(o, s) else {
            // Zero phase: no scattering plane; only the aspect counts.
            return Some([self.aspect_deg.to_radians().sin(), 0.0, o[2]]);
        };
        // M is the inertial Z.
        Some([ex[2], ey[2], o[2]])
    }
}

/// The scattering frame of an observer and a Sun direction (unit vectors): `z` to the observer,
/// `x` towards the Sun across the line of sight, `y = z x x`, as rows `[x, y, z]`; `None` at
/// zero phase, where there is no scattering plane.
fn scattering_frame(observer: [f64; 3], sun: [f64; 3]) -> Option<[[f64; 3]; 3]> {
    let o = observer;
    let so = dot(sun, o);
    let ex = [0, 1, 2].map(|k| sun[k] - so * o[k]);
    let len = norm(ex);
    if len < 1e-9 {
        return None;
    }
    let ex = ex.map(|v| v / len);
    Some([ex, cross(o, ex), o])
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
    let d = dot(pole, bis);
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
/// nearest equivalent)`. `None` for a degenerate geometry, and for ecliptic poles (an
/// ephemeris: [`InversionData::pole_separation_deg`]).
pub fn pole_separation_deg(a: &ModelParams, b: &ModelParams) -> Option<(f64, f64)> {
    // Ecliptic solutions carry sky angles for information only: their equivalents are not
    // exact (use `InversionData::pole_separation_deg`).
    if a.lambda_deg.is_finite() || b.lambda_deg.is_finite() {
        return None;
    }
    let p = a.pole_in_scattering_frame()?;
    let q = b.pole_in_scattering_frame()?;
    let ang = |u: [f64; 3], v: [f64; 3]| dot(u, v).clamp(-1.0, 1.0).acos().to_degrees();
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

/// The photometry the inversion fits: times from the reference time, magnitudes, weights and the
/// zero-point class of each point (0: the calibrated blocks together; `1 + g`: block `g` of
/// relative photometry); optionally the geometry of each point from an ephemeris, and a
/// scattering law rendered on facets instead of the closed-form Lommel-Seeliger.
#[derive(Debug, Clone)]
pub struct InversionData {
    t_days: Vec<f64>,
    mag: Vec<f64>,
    weight: Vec<f64>,
    class: Vec<usize>,
    n_classes: usize,
    span_days: f64,
    ephemeris: Option<EphemerisPoints>,
    facets: Option<FacetLaw>,
}

/// The geometry of every point from an ephemeris, in ecliptic coordinates: it does not depend on
/// the pole, so it is computed once and each trial pole only turns it.
#[derive(Debug, Clone)]
struct EphemerisPoints {
    /// Unit vectors from the body to the Sun and to the observer, ecliptic J2000.
    sun: Vec<[f64; 3]>,
    observer: Vec<[f64; 3]>,
    /// Emission times from the reference time, days (observation minus light time).
    emission_days: Vec<f64>,
    /// `5 log10(r Delta)` (AU), or zero for magnitudes already reduced to unit distances.
    distance_mag: Vec<f64>,
    phase_deg: Vec<f64>,
    /// The scattering frame at the reference time in ecliptic coordinates, rows `[x, y, z]`
    /// ([`scattering_frame`]; for seeds and the near-equivalent poles).
    axes_ref: [[f64; 3]; 3],
    phase_ref_deg: f64,
}

/// A scattering law evaluated on the facets of a tessellated ellipsoid ([`Mesh::ellipsoid`]).
#[derive(Debug, Clone)]
struct FacetLaw {
    law: ScatteringLaw,
    resolution: usize,
}

/// Fewest points the inversion accepts.
pub(crate) const MIN_POINTS: usize = 30;

/// The geometry of an apparition for [`InversionData::with_ephemeris`].
#[derive(Debug, Clone)]
pub struct EphemerisInput {
    pub body: PositionTable,
    pub observer: PositionTable,
    pub sun: PositionTable,
    /// JD (TDB) of the data's reference time ([`FitData::t_ref_days`] on the JD scale).
    pub reference_jd: f64,
    /// Correct for light time (the body seen as it was when the light left it).
    pub light_time: bool,
    /// The magnitudes are already reduced to unit distances (e.g. absolute magnitudes); else
    /// `5 log10(r Delta)` is part of the model.
    pub reduced_magnitudes: bool,
}

/// The JD of the zero of a time column in `time_scale` (`JD`, `MJD` or plain `days`), for
/// [`EphemerisInput::reference_jd`]: 0 for JD, 2 400 000.5 for MJD, and `given` (which only
/// plain days take, and need) for days. TDB is taken as the data's scale: the ~69 s of TT - UTC
/// move the geometry by a negligible amount, and the rotation phase is fitted.
pub fn time_zero_jd(time_scale: &str, given: Option<f64>) -> Result<f64, InversionError> {
    let refuse = |reason| {
        Err(InversionError::TimeScale {
            time_scale: time_scale.to_string(),
            reason,
        })
    };
    match (time_scale, given) {
        ("JD", None) => Ok(0.0),
        ("MJD", None) => Ok(2_400_000.5),
        ("days", Some(z)) if z.is_finite() => Ok(z),
        ("days", _) => refuse("plain days need the JD of their zero"),
        ("JD" | "MJD", Some(_)) => refuse("a JD of the time zero is only for plain days"),
        _ => refuse("unknown time scale"),
    }
}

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
            ephemeris: None,
            facets: None,
        })
    }

    /// The geometry of every point from position tables (the pole is then fitted as ecliptic
    /// `lambda`, `beta` and the phase angle is known). An error names the first point outside
    /// the tables.
    pub fn with_ephemeris(mut self, e: EphemerisInput) -> Result<InversionData, InversionError> {
        if !e.reference_jd.is_finite() {
            return Err(InversionError::Geometry(format!(
                "the reference time JD {} is not finite",
                e.reference_jd
            )));
        }
        let g = EphemerisGeometry {
            body: e.body,
            observer: e.observer,
            sun: e.sun,
            epoch_jd: e.reference_jd,
            m_lambda_rad: 0.0,
            m_beta_rad: 0.0,
            light_time: e.light_time,
        };
        let at = |t: f64, what: &str| {
            g.ecliptic_directions_at(t)
                .map_err(|err| InversionError::Geometry(format!("{what}: {err}")))
        };
        let n = self.len();
        let mut pts = EphemerisPoints {
            sun: Vec::with_capacity(n),
            observer: Vec::with_capacity(n),
            emission_days: Vec::with_capacity(n),
            distance_mag: Vec::with_capacity(n),
            phase_deg: Vec::with_capacity(n),
            axes_ref: [[0.0; 3]; 3],
            phase_ref_deg: 0.0,
        };
        for (k, &t) in self.t_days.iter().enumerate() {
            let d = at(
                t,
                &format!("point {} (JD {:.6})", k + 1, e.reference_jd + t),
            )?;
            pts.sun.push(d.sun);
            pts.observer.push(d.observer);
            pts.emission_days.push(d.emission_time_days);
            pts.distance_mag.push(if e.reduced_magnitudes {
                0.0
            } else {
                5.0 * (d.sun_distance_au * d.observer_distance_au).log10()
            });
            pts.phase_deg.push(d.phase_rad.to_degrees());
        }
        let r = at(0.0, "the reference time")?;
        pts.axes_ref = scattering_frame(r.observer, r.sun).unwrap_or_else(|| {
            // Zero phase: any direction across the line of sight.
            let o = r.observer;
            let t = if o[2].abs() < 0.9 {
                [0.0, 0.0, 1.0]
            } else {
                [1.0, 0.0, 0.0]
            };
            let d = dot(t, o);
            let v = [0, 1, 2].map(|k| t[k] - d * o[k]);
            let ex = unit(v);
            [ex, cross(o, ex), o]
        });
        pts.phase_ref_deg = r.phase_rad.to_degrees();
        if pts.phase_deg.iter().any(|&a| a > PHASE_MAX_DEG) {
            return Err(InversionError::Geometry(format!(
                "the phase angle exceeds {PHASE_MAX_DEG} deg, where the model is ill-conditioned"
            )));
        }
        self.ephemeris = Some(pts);
        Ok(self)
    }

    /// Whether the geometry comes from an ephemeris.
    pub fn has_ephemeris(&self) -> bool {
        self.ephemeris.is_some()
    }

    /// The distance term `5 log10(r Delta)` of each point (zero for reduced magnitudes), with an
    /// ephemeris: what a period search on the raw magnitudes should remove first.
    pub fn distance_mag(&self) -> Option<&[f64]> {
        self.ephemeris.as_ref().map(|e| e.distance_mag.as_slice())
    }

    /// `mag` (the data's magnitudes, as given) reduced to unit distances, `mag - 5 log10(r
    /// Delta)`, when the ephemeris gives a distance term that is not zero everywhere: what a
    /// period search should see (a distance trend is no period). `None` otherwise.
    pub fn distance_reduced_mag(&self, mag: &[f64]) -> Option<Vec<f64>> {
        let dm = self.distance_mag()?;
        dm.iter()
            .any(|&d| d != 0.0)
            .then(|| mag.iter().zip(dm).map(|(m, d)| m - d).collect())
    }

    /// Phase angles of the points, deg, with an ephemeris.
    pub fn phase_deg(&self) -> Option<&[f64]> {
        self.ephemeris.as_ref().map(|e| e.phase_deg.as_slice())
    }

    /// The same data with the brightness rendered by `law` on a tessellated ellipsoid of
    /// `resolution` ([`Mesh::ellipsoid`]) instead of the closed-form Lommel-Seeliger integral.
    pub fn with_facet_law(
        &self,
        law: ScatteringLaw,
        resolution: usize,
    ) -> Result<InversionData, InversionError> {
        law.validate()
            .map_err(|e| InversionError::Model(e.to_string()))?;
        Mesh::ellipsoid([1.0, 0.8, 0.6], resolution)
            .map_err(|e| InversionError::Model(e.to_string()))?;
        let mut d = self.clone();
        d.facets = Some(FacetLaw { law, resolution });
        Ok(d)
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
        let m = self.model_mags(p, state)?;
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

    /// Model magnitudes without zero points at the data's points: the fixed geometry or the
    /// ephemeris turned to the pole; closed-form Lommel-Seeliger or the facet law.
    fn model_mags(&self, p: &ModelParams, state: &SpinState) -> Option<Vec<f64>> {
        let semi = [1.0, p.b_over_a, p.c_over_a];
        let mesh = match &self.facets {
            Some(f) => Some(Mesh::ellipsoid(semi, f.resolution).ok()?),
            None => None,
        };
        let brightness = |s_in: [f64; 3], o_in: [f64; 3], t: f64, law: Option<&_>| -> f64 {
            let r = state.attitude(t + p.t0_days).matrix;
            let sb = mat_t_vec(&r, s_in);
            let ob = mat_t_vec(&r, o_in);
            match (&mesh, law) {
                (Some(m), Some(law)) => flux_at_attitude(m, law, sb, ob),
                _ => ls_integral_km2(semi, sb, ob),
            }
        };
        let mag = |i: f64| (i > 0.0 && i.is_finite()).then(|| -2.5 * i.log10());
        match &self.ephemeris {
            None => {
                let Geometry::Fixed { observer, sun } = p.geometry().ok()? else {
                    return None;
                };
                let law = self
                    .facets
                    .as_ref()
                    .map(|f| f.law.at_phase(dot(observer, sun).clamp(-1.0, 1.0).acos()));
                self.t_days
                    .iter()
                    .map(|&t| mag(brightness(sun, observer, t, law.as_ref())))
                    .collect()
            }
            Some(e) => {
                if !(p.lambda_deg.is_finite() && p.beta_deg.is_finite()) {
                    return None;
                }
                let rot = ecliptic_to_inertial(p.lambda_deg.to_radians(), p.beta_deg.to_radians());
                let turn = |v: [f64; 3]| [dot(rot[0], v), dot(rot[1], v), dot(rot[2], v)];
                (0..self.len())
                    .map(|k| {
                        let law = self
                            .facets
                            .as_ref()
                            .map(|f| f.law.at_phase(e.phase_deg[k].to_radians()));
                        mag(brightness(
                            turn(e.sun[k]),
                            turn(e.observer[k]),
                            e.emission_days[k],
                            law.as_ref(),
                        ))
                        .map(|m| m + e.distance_mag[k])
                    })
                    .collect()
            }
        }
    }

    /// chi^2 of constant magnitudes (the zero points alone; with an ephemeris, after the
    /// distance term, which the model has too).
    pub fn chi2_constant(&self) -> f64 {
        let y: Vec<f64> = match self.distance_mag() {
            Some(d) => self.mag.iter().zip(d).map(|(m, d)| m - d).collect(),
            None => self.mag.clone(),
        };
        let mut sw = vec![0.0; self.n_classes];
        let mut swy = vec![0.0; self.n_classes];
        for ((&c, &w), &y) in self.class.iter().zip(&self.weight).zip(&y) {
            sw[c] += w;
            swy[c] += w * y;
        }
        (0..self.len())
            .map(|n| {
                let c = self.class[n];
                let r = y[n] - if sw[c] > 0.0 { swy[c] / sw[c] } else { 0.0 };
                self.weight[n] * r * r
            })
            .sum()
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

/// The parameter vector of a model; with an ephemeris (`ecliptic`) indices 6 and 7 hold the
/// pole's colatitude `90 - beta` and longitude `lambda` instead of the aspect and the Sun's
/// position angle.
/// How the parameter vector is read: the pole's frame and the smallest axis ratio.
#[derive(Debug, Clone, Copy)]
struct Space {
    ecliptic: bool,
    min_ratio: f64,
}

fn to_vector(p: &ModelParams, ecliptic: bool) -> [f64; 9] {
    let (a6, a7) = if ecliptic {
        (90.0 - p.beta_deg, p.lambda_deg)
    } else {
        (p.aspect_deg, p.sun_position_angle_deg)
    };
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
        a6,
        a7,
        p.phase_deg,
    ]
}

fn from_vector(model: RotationModel, x: &[f64; 9], ecliptic: bool) -> ModelParams {
    let (aspect, pa, lambda, beta) = if ecliptic {
        (f64::NAN, f64::NAN, x[7], 90.0 - x[6])
    } else {
        (x[6], x[7], f64::NAN, f64::NAN)
    };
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
        aspect_deg: aspect,
        sun_position_angle_deg: pa,
        phase_deg: if ecliptic { f64::NAN } else { x[8] },
        lambda_deg: lambda,
        beta_deg: beta,
    }
}

/// Keep a parameter vector inside the bounds (shape ratios, the pole's polar angle in
/// [0, 180] by reflection through the pole, phase, angles wrapped). Reflection keeps the model:
/// with an ephemeris the pole's longitude turns by 180 deg (the same direction); with a fixed
/// geometry the observer goes to the other side of `M`, which is the scene turned by 180 deg
/// about `M`, undone by turning the precession angle by 180 deg.
fn project(x: &mut [f64; 9], space: Space) {
    let ecliptic = space.ecliptic;
    let (lo, hi) = (space.min_ratio, SHAPE_RATIO_MAX);
    x[2] = x[2].clamp(lo, hi);
    x[3] = x[3].clamp(lo, hi);
    let mut a = x[6].rem_euclid(360.0);
    if a > 180.0 {
        a = 360.0 - a;
        if ecliptic {
            x[7] += 180.0;
        } else {
            x[4] += PI;
        }
    }
    x[6] = a;
    x[4] = x[4].rem_euclid(2.0 * PI);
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
    space: Space,
) -> Option<()> {
    let ecl = space.ecliptic;
    let h = fd_steps(x, data.span_days);
    // Steps in the rotation or the shape (indices 0-3) solve the inverse problem again; steps in
    // the attitude and the geometry share the state of `x` (only its precession angle is set).
    let base = from_vector(model, x, ecl).unphased_state().ok()?;
    for (col, &k) in free.iter().enumerate() {
        let mut xp = *x;
        xp[k] += h[k];
        let p = from_vector(model, &xp, ecl);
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

/// Levenberg-Marquardt from `start` in the parameters `free` (indices into the vector).
fn local_fit(
    data: &InversionData,
    start: &ModelParams,
    free: &[usize],
    max_iterations: usize,
    space: Space,
) -> Option<LocalFit> {
    let model = start.model;
    let ecl = space.ecliptic;
    let free = free.to_vec();
    let np = free.len();
    let mut x = to_vector(start, ecl);
    project(&mut x, space);
    let mut r = data.residuals(&from_vector(model, &x, ecl))?;
    let mut chi2: f64 = r.iter().map(|v| v * v).sum();
    let mut lambda = 1e-3;
    let mut iterations = 0;
    let n = data.len();
    let mut jac = DMatrix::<f64>::zeros(n, np);
    let mut jac_ok = false;
    while iterations < max_iterations {
        iterations += 1;
        if !jac_ok {
            jacobian(data, model, &x, &r, &free, &mut jac, space)?;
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
            project(&mut xn, space);
            if let Some(rn) = data.residuals(&from_vector(model, &xn, ecl)) {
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
    jacobian(data, model, &x, &r, &free, &mut jac, space)?;
    let a = jac.transpose() * &jac;
    let covariance = a.try_inverse();
    Some(LocalFit {
        params: from_vector(model, &x, ecl),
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
    /// The phase angle, deg, when known (fixed in the fit); `None` fits it. Not used with an
    /// ephemeris, which gives the phase angle of every point.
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
    /// Smallest `b/a` and `c/b` fitted (at most `SHAPE_RATIO_MAX` = 0.99).
    pub min_axis_ratio: f64,
    /// The scattering law of the final fits. Lommel-Seeliger is the closed form throughout; any
    /// other law (Lambert, Hapke) is rendered on the facets of a tessellated ellipsoid of
    /// [`InversionOptions::facet_resolution`] in the polishing and the profiles, after a search
    /// with the closed form (the minima of the two laws lie close: the law changes the
    /// lightcurve's contrast and phase dependence, not its timing).
    pub law: ScatteringLaw,
    pub facet_resolution: usize,
    /// Solutions (best first) given chi^2 profiles of their two periods.
    pub profiled: usize,
    /// When the best fit's reduced chi^2 exceeds this, the search restarts from the best
    /// `RESTART_SOLUTIONS` = 2 tumblers' periods and every reading with the same allowed lines
    /// ([`same_line_pairs`]), with at least `RESTART_FITS_PER_SEED` = 12 short fits per seed;
    /// `None` never restarts.
    pub restart_above_reduced_chi2: Option<f64>,
    pub seed: u64,
}

/// Default of [`InversionOptions::restart_above_reduced_chi2`]. A model that fits, with the
/// stated errors, has a reduced chi^2 of `1 +- sqrt(2 / nu)` (0.045 at 1000 points): 1.5 is more
/// than 10 of those widths, a fit that misses real structure (a wrong local minimum, or a body
/// that is not an ellipsoid; then the restart only costs time).
pub const RESTART_REDUCED_CHI2: f64 = 1.5;
/// Distinct tumbler minima whose periods seed the restart.
pub(crate) const RESTART_SOLUTIONS: usize = 2;
/// Short fits per restart seed, at least (or [`InversionOptions::fits_per_seed`] if more): a
/// wrong minimum at the right periods is a wrong shape or pole, which more starts reach.
pub(crate) const RESTART_FITS_PER_SEED: usize = 12;

impl Default for InversionOptions {
    fn default() -> Self {
        InversionOptions {
            phase_deg: None,
            phase_grid: 6,
            random_starts: 24,
            fits_per_seed: 3,
            polished_per_model: 4,
            noise_widths: 1.0,
            min_axis_ratio: DEFAULT_MIN_AXIS_RATIO,
            law: ScatteringLaw::LommelSeeliger { w: 0.1 },
            facet_resolution: 12,
            profiled: 1,
            restart_above_reduced_chi2: Some(RESTART_REDUCED_CHI2),
            seed: 1,
        }
    }
}

/// Points of each period's chi^2 profile: the period held at the best value plus
/// `j PROFILE_STEP_SIGMAS sigma`, `|j| <= PROFILE_HALF_POINTS`, the rest refitted.
pub(crate) const PROFILE_HALF_POINTS: usize = 4;
pub(crate) const PROFILE_STEP_SIGMAS: f64 = 1.0;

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
            ("facet_resolution", self.facet_resolution),
        ] {
            if v == 0 {
                return Err(InversionError::InvalidOption {
                    name,
                    value: 0.0,
                    reason: "must be at least 1",
                });
            }
        }
        if let Some(r) = self.restart_above_reduced_chi2
            && !(r.is_finite() && r > 1.0)
        {
            return Err(InversionError::InvalidOption {
                name: "restart_above_reduced_chi2",
                value: r,
                reason: "must be finite and above 1",
            });
        }
        if !(self.noise_widths.is_finite() && self.noise_widths > 0.0) {
            return Err(InversionError::InvalidOption {
                name: "noise_widths",
                value: self.noise_widths,
                reason: "must be positive",
            });
        }
        if !(self.min_axis_ratio.is_finite()
            && self.min_axis_ratio >= 0.02
            && self.min_axis_ratio < SHAPE_RATIO_MAX)
        {
            return Err(InversionError::InvalidOption {
                name: "min_axis_ratio",
                value: self.min_axis_ratio,
                reason: "must be in [0.02, 0.99)",
            });
        }
        self.law
            .validate()
            .map_err(|e| InversionError::Model(e.to_string()))?;
        if self.facet_resolution > crate::shapes::MAX_ELLIPSOID_RESOLUTION {
            return Err(InversionError::InvalidOption {
                name: "facet_resolution",
                value: self.facet_resolution as f64,
                reason: "exceeds the largest ellipsoid resolution",
            });
        }
        Ok(())
    }

    /// Whether the final fits render the law on facets (any law but Lommel-Seeliger).
    fn uses_facets(&self) -> bool {
        !matches!(self.law, ScatteringLaw::LommelSeeliger { .. })
    }
}

/// One point of a chi^2 profile.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ProfilePoint {
    pub period_days: f64,
    /// chi^2 with the period held here and the rest refitted, minus the solution's chi^2.
    pub delta_chi2: f64,
}

/// chi^2 profiles of a solution's periods.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct PeriodProfiles {
    pub p_phi_l: Vec<ProfilePoint>,
    /// Empty for a principal-axis rotator.
    pub p_psi: Vec<ProfilePoint>,
    /// The `delta chi^2 = max(reduced chi^2, 1)` intervals (one standard error), interpolated
    /// on the profiles; `None` where the profile does not reach the level on both sides.
    pub interval_p_phi_l_days: Option<(f64, f64)>,
    pub interval_p_psi_days: Option<(f64, f64)>,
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
    /// Of the aspect and the Sun's position angle (fixed geometry) or of the pole's `lambda`
    /// and `beta` (ephemeris). At small phase angles the Sun's position angle is weakly bound
    /// (the Sun is nearly behind the observer, and turning the pole about the line of sight
    /// changes little), so its sigma can be tens of degrees while the aspect's is one.
    pub sigma_aspect_deg: Option<f64>,
    pub sigma_sun_position_angle_deg: Option<f64>,
    pub sigma_lambda_deg: Option<f64>,
    pub sigma_beta_deg: Option<f64>,
    /// The `(aspect, Sun position angle)` pairs, deg, of the poles that the fixed geometry cannot
    /// tell from this one ([`equivalent_poles`]), the solution's own first. With an ephemeris,
    /// the same at the reference time's geometry.
    pub equivalent_poles_deg: Vec<(f64, f64)>,
    /// With an ephemeris: those poles as ecliptic `(lambda, beta)`, deg. The changing geometry
    /// tells them apart, often weakly: each is a start of the search, and any that fits within
    /// the threshold is a solution of its own.
    pub equivalent_poles_ecliptic_deg: Vec<(f64, f64)>,
    pub chi2: f64,
    pub reduced_chi2: f64,
    pub delta_chi2: f64,
    /// `chi2 + k ln N` (free parameters and zero points).
    pub bic: f64,
    pub n_parameters: usize,
    pub iterations: usize,
    /// The seed the minimum came from.
    pub seed_index: usize,
    /// chi^2 profiles of the periods (the best [`InversionOptions::profiled`] solutions).
    pub profiles: Option<PeriodProfiles>,
}

/// BIC difference that decides between a tumbler and a principal-axis rotator ("very strong"
/// evidence); within it the data do not tell them apart, and the simpler model stands.
pub const MODEL_CHOICE_DELTA_BIC: f64 = 10.0;

/// Which kind of rotation the data prefer ([`Inversion::verdict`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ModelVerdict {
    /// The best tumbler's BIC is lower than the best principal-axis rotator's by more than
    /// [`MODEL_CHOICE_DELTA_BIC`].
    Tumbler,
    /// The principal-axis rotator's BIC is lower by more than [`MODEL_CHOICE_DELTA_BIC`].
    PrincipalAxis,
    /// Within [`MODEL_CHOICE_DELTA_BIC`]: the data do not tell them apart.
    Undecided,
    /// Only one kind was searched (no principal-axis seed, or no tumbler seed).
    OneKindSearched,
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
    /// The seeds of the restart ([`InversionOptions::restart_above_reduced_chi2`]), empty when
    /// the first pass fitted well; a solution's `seed_index` counts the given seeds first, then
    /// these.
    pub restart_seeds: Vec<Seed>,
    pub starts_evaluated: usize,
    pub local_fits: usize,
    pub model_evaluations_estimate: usize,
    /// Of those, model evaluations with the facet law (each costs its facets per point).
    pub facet_model_evaluations_estimate: usize,
}

/// The blind analysis's ranked readings (best first, at most `max`) as seeds, each with the shape
/// and geometry its ranking found, and the single period as a principal-axis seed.
pub fn seeds_from_report(report: &crate::analysis::Report, max: usize) -> Vec<Seed> {
    let mut out: Vec<Seed> = report
        .readings_ranked
        .iter()
        .take(max)
        .map(seed_of_reading)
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

/// Which seeds [`seeds_from_analysis`] draws from the blind analysis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeedChoice {
    /// Ranked readings, best first ([`seeds_from_report`]).
    pub ranked: usize,
    /// Every small reading of the best pair too ([`lattice_seeds`]).
    pub lattice: bool,
    /// The best readings of each neighbouring lattice ([`alternative_seeds`]); 0 for none.
    pub alternative_per_lattice: usize,
}

/// The seeds of the blind analysis `report` of `data` (run with `opts`): its ranked readings and
/// single period, then the lattice seeds and the neighbouring lattices' readings as `choice`
/// asks; `progress` follows the neighbours' ranking (the slow part).
pub fn seeds_from_analysis(
    data: &crate::fitting::FitData,
    report: &crate::analysis::Report,
    opts: &crate::analysis::AnalysisOptions,
    choice: SeedChoice,
    progress: &dyn Progress,
) -> Result<Vec<Seed>, crate::analysis::AnalysisError> {
    let mut seeds = seeds_from_report(report, choice.ranked);
    if choice.lattice {
        seeds.extend(lattice_seeds(report, data.span_days()));
    }
    seeds.extend(alternative_seeds(
        data,
        report,
        opts,
        choice.alternative_per_lattice,
        progress,
    )?);
    Ok(seeds)
}

/// A ranked reading as a seed, with the shape and geometry its ranking found.
fn seed_of_reading(r: &crate::analysis::RankedReading) -> Seed {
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
}

/// Seeds from the lattices next to the analysis's adopted one
/// ([`crate::analysis::alternative_readings`] with its default neighbours: the next two
/// two-period candidates and the pairs of the four strongest lines), ranked with `opts` (those
/// the analysis ran with), the best `per_lattice` readings of each. When the adopted pair is an
/// alias of the truth, none of its readings (nor its [`lattice_seeds`]) is the truth; the
/// physical model then judges the neighbours' best readings too. Readings that repeat one
/// another are seeded once (not checked against other seeds: the screening merges those).
pub fn alternative_seeds(
    data: &crate::fitting::FitData,
    report: &crate::analysis::Report,
    opts: &crate::analysis::AnalysisOptions,
    per_lattice: usize,
    progress: &dyn Progress,
) -> Result<Vec<Seed>, crate::analysis::AnalysisError> {
    if per_lattice == 0 {
        return Ok(Vec::new());
    }
    let alts = crate::analysis::alternative_readings(
        data,
        report,
        opts,
        &crate::analysis::AlternativeOptions::default(),
        progress,
    )?;
    let mut kept: Vec<&crate::analysis::RankedReading> = Vec::new();
    for lattice in &alts {
        for r in lattice.readings.iter().take(per_lattice) {
            if !kept
                .iter()
                .any(|k| crate::analysis::same_state(&k.reading, &r.reading))
            {
                kept.push(r);
            }
        }
    }
    Ok(kept.into_iter().map(seed_of_reading).collect())
}

/// Largest integer coefficient of the bases of [`same_line_pairs`].
pub(crate) const SAME_LINE_MAX_COEFFICIENT: i64 = 1;

/// The readings `(mode, f_phi_L, f_psi)`, in either mode, whose allowed lines are the same set of
/// frequencies as those of `(mode, f_phi_cpd, f_psi_cpd)`, the reading itself first.
///
/// An ellipsoid's lightcurve holds only the lines that its selection rule allows
/// ([`crate::signatures::ellipsoid_forbids`]): `n f_phi + m f_psi` with `m` even in a LAM, with
/// `n + m` even in a SAM. Those lines form the lattice `<g1, g2>` with `(g1, g2)` =
/// `(f_phi, 2 f_psi)` (LAM) or `(f_phi + f_psi, f_phi - f_psi)` (SAM), so every basis `(u, v)` of
/// it, `(u, v) = (a g1 + b g2, c g1 + d g2)` with `|ad - bc| = 1`, is a reading with the same
/// lines: LAM `(u, v / 2)`, SAM `((u + v) / 2, (u - v) / 2)`. A spectrum cannot tell these apart
/// (in a LAM, `(f_phi, f_psi)` and `(f_phi, f_psi + f_phi / 2)` have the same lines); their
/// amplitudes, which the physical model predicts, can. Coefficients up to
/// `SAME_LINE_MAX_COEFFICIENT` = 1 in size, both frequencies positive, `f_psi` at least half a cycle
/// over the span.
pub fn same_line_pairs(
    mode: Mode,
    f_phi_cpd: f64,
    f_psi_cpd: f64,
    span_days: f64,
) -> Vec<(Mode, f64, f64)> {
    let (g1, g2) = match mode {
        Mode::Lam => (f_phi_cpd, 2.0 * f_psi_cpd),
        Mode::Sam => (f_phi_cpd + f_psi_cpd, f_phi_cpd - f_psi_cpd),
    };
    let k = SAME_LINE_MAX_COEFFICIENT;
    let mut out: Vec<(Mode, f64, f64)> = vec![(mode, f_phi_cpd, f_psi_cpd)];
    for a in -k..=k {
        for b in -k..=k {
            for c in -k..=k {
                for d in -k..=k {
                    if (a * d - b * c).abs() != 1 {
                        continue;
                    }
                    let u = a as f64 * g1 + b as f64 * g2;
                    let v = c as f64 * g1 + d as f64 * g2;
                    for (m, fp, fs) in [
                        (Mode::Lam, u, v / 2.0),
                        (Mode::Sam, (u + v) / 2.0, (u - v) / 2.0),
                    ] {
                        let dup = out.iter().any(|&(q, x, y)| {
                            q == m && (x / fp - 1.0).abs() < 1e-9 && (y / fs - 1.0).abs() < 1e-9
                        });
                        if fp > 0.0 && fs > 0.0 && fs * span_days >= 0.5 && !dup {
                            out.push((m, fp, fs));
                        }
                    }
                }
            }
        }
    }
    out
}

/// Largest integer coefficient of the lattice seeds ([`lattice_seeds`]).
pub(crate) const LATTICE_SEED_MAX_COEFFICIENT: i64 = 2;

/// Seeds from the blind analysis's best two-period fit `(f1, f2)` read every small way: each
/// `(f_phi_L, f_psi)` a basis of the lattice `<f1, f2>` or of a lattice of index 2 next to it,
/// that is
/// - `(a f1 + b f2, c f1 + d f2)` with integer coefficients up to
///   `LATTICE_SEED_MAX_COEFFICIENT` = 2 in size and `|ad - bc|` of 1 or 2 (the lattice, or an
///   index-2 sublattice: `f2` may be a harmonic or a sum the fit took for a base frequency);
/// - `((a f1 + b f2) / 2, (c f1 + d f2) / 2)` with `|a|, |b|, |c|, |d| <= 2` and `|ad - bc| = 2`
///   (an index-2 superlattice: a line at half a base frequency, as `f_psi` in `2 f_phi + 2 f_psi`
///   when the fit's pair is `(f_phi, 2 f_phi + 2 f_psi)`);
///
/// both frequencies positive and `f_psi` making at least half a cycle over the span, in both
/// modes, with a generic shape and pole (the search's grid and random starts cover them): about
/// 120 pairs, 240 seeds. The ranked readings are the analysis's judgement of these; the lattice
/// seeds let the physical model judge them all, at the cost of more seeds.
pub fn lattice_seeds(report: &crate::analysis::Report, span_days: f64) -> Vec<Seed> {
    let Some(two) = &report.fit.two else {
        return Vec::new();
    };
    let (Some(&f1), Some(&f2)) = (two.freqs_cpd.first(), two.freqs_cpd.get(1)) else {
        return Vec::new();
    };
    let m = LATTICE_SEED_MAX_COEFFICIENT;
    let vectors = |divisor: f64| {
        let mut v = Vec::new();
        for a in -m..=m {
            for b in -m..=m {
                let f = (a as f64 * f1 + b as f64 * f2) / divisor;
                if (a, b) != (0, 0) && f > 0.0 {
                    v.push((a, b, f));
                }
            }
        }
        v
    };
    let mut pairs: Vec<(f64, f64)> = Vec::new();
    for (divisor, dets) in [(1.0, [1, 2]), (2.0, [2, 2])] {
        let vs = vectors(divisor);
        for &(a, b, fp) in &vs {
            for &(c, d, fs) in &vs {
                let det = (a * d - b * c).abs();
                if !dets.contains(&det) || fs * span_days < 0.5 {
                    continue;
                }
                let dup = pairs
                    .iter()
                    .any(|&(x, y)| (x - fp).abs() < 1e-9 * fp && (y - fs).abs() < 1e-9 * fs);
                if !dup {
                    pairs.push((fp, fs));
                }
            }
        }
    }
    let mut out = Vec::with_capacity(2 * pairs.len());
    for mode in [Mode::Lam, Mode::Sam] {
        for &(fp, fs) in &pairs {
            out.push(Seed {
                model: RotationModel::Tumbler(mode),
                p_phi_l_days: 1.0 / fp,
                p_psi_days: 1.0 / fs,
                b_over_a: 0.6,
                c_over_a: 0.35,
                aspect_deg: 60.0,
                sun_position_angle_deg: 90.0,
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

/// Starts of one seed: the grid of the two torus phases at each of the seed's poles, and random
/// starts. A fixed geometry tries the seed's pole and its other hemisphere; an ephemeris tries
/// the seed's pole (from the sky angles at the reference time) and its three near-equivalents.
fn seed_starts(
    data: &InversionData,
    s: &Seed,
    si: usize,
    opts: &InversionOptions,
    space: Space,
) -> Vec<ModelParams> {
    let (lo, hi) = (space.min_ratio, SHAPE_RATIO_MAX);
    let b = s.b_over_a.clamp(lo, hi);
    let phase0 = opts.phase_deg.unwrap_or(20.0);
    let base = ModelParams {
        model: s.model,
        p_phi_l_days: s.p_phi_l_days,
        p_psi_days: s.p_psi_days,
        b_over_a: b,
        c_over_a: s.c_over_a.clamp(lo * lo, hi * b),
        phi0_rad: 0.0,
        t0_days: 0.0,
        aspect_deg: s.aspect_deg.clamp(0.0, 180.0),
        phase_deg: phase0,
        sun_position_angle_deg: s.sun_position_angle_deg,
        lambda_deg: f64::NAN,
        beta_deg: f64::NAN,
    };
    let poles: Vec<ModelParams> = match &data.ephemeris {
        None => vec![
            base,
            ModelParams {
                aspect_deg: 180.0 - base.aspect_deg,
                ..base
            },
        ],
        Some(e) => {
            let q = sky_to_scattering(base.aspect_deg, base.sun_position_angle_deg);
            equivalent_poles(q, e.phase_ref_deg)
                .iter()
                .map(|&v| {
                    let (lambda, beta) = ecliptic_angles_deg(e.scattering_to_ecliptic(v));
                    ModelParams {
                        lambda_deg: lambda,
                        beta_deg: beta,
                        ..base
                    }
                })
                .collect()
        }
    };
    let t_period = match s.model {
        RotationModel::Tumbler(_) => s.p_psi_days,
        RotationModel::PrincipalAxis => s.p_phi_l_days,
    };
    let n = opts.phase_grid;
    let mut starts = Vec::new();
    for pole in &poles {
        for i in 0..n {
            for j in 0..n {
                let mut p = *pole;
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
    // Random shapes over the usual range; over the whole range when the caller lowers the
    // bound below the default (needles and sheets are then expected).
    let (b_lo, q_lo) = if lo >= DEFAULT_MIN_AXIS_RATIO {
        (0.35, 0.3)
    } else {
        (lo, lo)
    };
    for _ in 0..opts.random_starts {
        let mut p = base;
        let b = rng.random_range(b_lo..0.97);
        p.b_over_a = b;
        p.c_over_a = b * rng.random_range(q_lo..0.97);
        let cos_polar = rng.random_range(-1.0f64..1.0);
        let azimuth = rng.random_range(0.0..360.0);
        if data.ephemeris.is_some() {
            p.beta_deg = 90.0 - cos_polar.acos().to_degrees();
            p.lambda_deg = azimuth;
        } else {
            p.aspect_deg = cos_polar.acos().to_degrees();
            p.sun_position_angle_deg = azimuth;
        }
        p.phi0_rad = rng.random_range(0.0..2.0 * PI);
        p.t0_days = rng.random_range(0.0..1.0) * t_period;
        starts.push(p);
    }
    starts
}

/// What one pass of the search found, and what it cost.
struct Pass {
    fits: Vec<(usize, LocalFit)>,
    starts_evaluated: usize,
    local_fits: usize,
    evals: usize,
    facet_evals: usize,
}

/// One pass of the search (module docs): the starts of every seed scored, short fits from the
/// best of each, the best distinct ones of each model kind polished (and refitted with the facet
/// law when it is not the closed form's). Seed `i` is reported as `first_index + i`.
#[allow(clippy::too_many_arguments)]
fn search_pass(
    search: &InversionData,
    final_data: &InversionData,
    seeds: &[Seed],
    first_index: usize,
    opts: &InversionOptions,
    space: Space,
    fit_phase: bool,
    progress: &dyn Progress,
) -> Pass {
    let polishing = usize::from(opts.uses_facets());
    progress.start((seeds.len() * opts.fits_per_seed) as u64);
    let per_seed: Vec<(usize, Vec<(f64, ModelParams)>)> = seeds
        .par_iter()
        .enumerate()
        .map(|(i, s)| {
            let si = first_index + i;
            let mut scored: Vec<(f64, ModelParams)> = seed_starts(search, s, si, opts, space)
                .into_iter()
                .map(|p| (search.chi2(&p), p))
                .collect();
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
            let free = free_indices(p.model, fit_phase);
            let r = local_fit(search, p, &free, LM_SCREEN_ITERATIONS, space).map(|f| (*si, f));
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
    // Screening fits that have reached the same place (periods to 1e-3, shape to 0.03, pole to
    // 10 deg) are polished once: the budget goes to distinct minima. Poles that differ are kept
    // apart (the hemispheres; an ephemeris's near-equivalents are minima of their own).
    let pole_vector = |p: &ModelParams| {
        if space.ecliptic {
            Some(ecliptic_vector(p.lambda_deg, p.beta_deg))
        } else {
            p.pole_in_scattering_frame()
        }
    };
    let near = |a: &ModelParams, b: &ModelParams| {
        let rel = |x: f64, y: f64| (x / y - 1.0).abs() < 1e-3 || (x.is_nan() && y.is_nan());
        let same_pole = match (pole_vector(a), pole_vector(b)) {
            (Some(u), Some(v)) => dot(u, v) >= 10f64.to_radians().cos(),
            _ => false,
        };
        rel(a.p_phi_l_days, b.p_phi_l_days)
            && rel(a.p_psi_days, b.p_psi_days)
            && (a.b_over_a - b.b_over_a).abs() < 0.03
            && (a.c_over_a - b.c_over_a).abs() < 0.03
            && same_pole
    };
    let mut polish: Vec<(usize, ModelParams)> = Vec::new();
    for kind in [
        RotationModel::Tumbler(Mode::Lam),
        RotationModel::Tumbler(Mode::Sam),
        RotationModel::PrincipalAxis,
    ] {
        let mut chosen: Vec<(usize, ModelParams)> = Vec::new();
        for (si, f) in order.iter().filter(|(_, f)| f.params.model == kind) {
            if chosen.len() == opts.polished_per_model {
                break;
            }
            if !chosen.iter().any(|(_, c)| near(c, &f.params)) {
                chosen.push((*si, f.params));
            }
        }
        polish.extend(chosen);
    }
    let mut fits: Vec<(usize, LocalFit)> = polish
        .par_iter()
        .filter_map(|(si, p)| {
            let free = free_indices(p.model, fit_phase);
            local_fit(search, p, &free, LM_MAX_ITERATIONS, space).map(|f| (*si, f))
        })
        .collect();
    let mut facet_evals = 0;
    if opts.uses_facets() {
        // The closed-form minima refitted with the law on facets.
        fits = fits
            .par_iter()
            .filter_map(|(si, f)| {
                let free = free_indices(f.params.model, fit_phase);
                local_fit(final_data, &f.params, &free, LM_MAX_ITERATIONS, space).map(|g| (*si, g))
            })
            .collect();
        facet_evals = fits
            .iter()
            .map(|(_, f)| f.iterations * (f.free.len() + 2))
            .sum::<usize>();
    }
    let local_fits = jobs.len() + polish.len() * (1 + polishing);
    let evals: usize = fits
        .iter()
        .chain(screened.iter())
        .map(|(_, f)| f.iterations * (f.free.len() + 2))
        .sum::<usize>()
        + starts_evaluated;
    Pass {
        fits,
        starts_evaluated,
        local_fits,
        evals,
        facet_evals,
    }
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
    let space = Space {
        ecliptic: data.ephemeris.is_some(),
        min_ratio: opts.min_axis_ratio,
    };
    let fit_phase = opts.phase_deg.is_none() && !space.ecliptic;
    // The search runs on the closed form; the final fits on the chosen law.
    let mut search_data = data.clone();
    search_data.facets = None;
    let final_data = if opts.uses_facets() {
        data.with_facet_law(opts.law.clone(), opts.facet_resolution)?
    } else {
        search_data.clone()
    };
    let first = search_pass(
        &search_data,
        &final_data,
        seeds,
        0,
        opts,
        space,
        fit_phase,
        progress,
    );
    let n = data.len();
    let n_zero = data.n_zero_points();
    let to_solutions = |fits: Vec<(usize, LocalFit)>| -> Vec<Solution> {
        fits.into_iter()
            .filter(|(_, f)| f.chi2.is_finite())
            .map(|(si, f)| solution(si, &f, n, n_zero, final_data.ephemeris.as_ref()))
            .collect()
    };
    let by_chi2 = |a: &Solution, b: &Solution| {
        a.chi2
            .total_cmp(&b.chi2)
            .then(a.seed_index.cmp(&b.seed_index))
    };
    let mut sols = to_solutions(first.fits);
    sols.sort_by(by_chi2);
    let (mut starts_evaluated, mut local_fits, mut evals, mut facet_evals) = (
        first.starts_evaluated,
        first.local_fits,
        first.evals,
        first.facet_evals,
    );
    // A poor best fit: the search restarts, deeper, from the best tumblers' periods and every
    // pair whose allowed lines are the same.
    let mut restart_seeds = Vec::new();
    if let Some(limit) = opts.restart_above_reduced_chi2
        && sols.first().is_some_and(|s| s.reduced_chi2 > limit)
    {
        let mut from: Vec<&Solution> = Vec::new();
        for s in sols
            .iter()
            .filter(|s| matches!(s.params.model, RotationModel::Tumbler(_)))
        {
            if from.len() == RESTART_SOLUTIONS {
                break;
            }
            if !from.iter().any(|k| same_minimum(k, s)) {
                from.push(s);
            }
        }
        for s in from {
            let RotationModel::Tumbler(mode) = s.params.model else {
                continue;
            };
            let (f_phi, f_psi) = (1.0 / s.params.p_phi_l_days, 1.0 / s.params.p_psi_days);
            for (m, fp, fs) in same_line_pairs(mode, f_phi, f_psi, data.span_days) {
                let dup = restart_seeds.iter().any(|q: &Seed| {
                    q.model == RotationModel::Tumbler(m)
                        && (q.p_phi_l_days * fp - 1.0).abs() < 1e-9
                        && (q.p_psi_days * fs - 1.0).abs() < 1e-9
                });
                if !dup {
                    restart_seeds.push(Seed {
                        model: RotationModel::Tumbler(m),
                        p_phi_l_days: 1.0 / fp,
                        p_psi_days: 1.0 / fs,
                        b_over_a: s.params.b_over_a,
                        c_over_a: s.params.c_over_a,
                        aspect_deg: s.params.aspect_deg,
                        sun_position_angle_deg: s.params.sun_position_angle_deg,
                    });
                }
            }
        }
        let deeper = InversionOptions {
            fits_per_seed: opts.fits_per_seed.max(RESTART_FITS_PER_SEED),
            ..opts.clone()
        };
        let second = search_pass(
            &search_data,
            &final_data,
            &restart_seeds,
            seeds.len(),
            &deeper,
            space,
            fit_phase,
            progress,
        );
        starts_evaluated += second.starts_evaluated;
        local_fits += second.local_fits;
        evals += second.evals;
        facet_evals += second.facet_evals;
        sols.extend(to_solutions(second.fits));
        sols.sort_by(by_chi2);
    }
    if sols.is_empty() {
        return Err(InversionError::NoSolution);
    }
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
    let chi2_constant = data.chi2_constant();
    let best_bic = sols.iter().map(|s| s.bic).fold(f64::INFINITY, f64::min);
    let bic_gain = chi2_constant + n_zero as f64 * (n as f64).ln() - best_bic;
    if bic_gain < MIN_BIC_GAIN_OVER_CONSTANT {
        return Err(InversionError::NoSignal {
            chi2_best: best,
            chi2_constant,
            bic_gain,
            need: MIN_BIC_GAIN_OVER_CONSTANT,
        });
    }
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
    // chi^2 profiles of the periods of the best solutions.
    let profiles: Vec<Option<PeriodProfiles>> = kept
        .par_iter()
        .take(opts.profiled)
        .map(|s| period_profiles(&final_data, s, fit_phase, space))
        .collect();
    for (s, p) in kept.iter_mut().zip(profiles) {
        s.profiles = p;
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
        restart_seeds,
        starts_evaluated,
        local_fits,
        model_evaluations_estimate: evals,
        facet_model_evaluations_estimate: facet_evals,
    })
}

impl Inversion {
    /// Tumbler or principal-axis rotator, by the BIC ([`MODEL_CHOICE_DELTA_BIC`]).
    pub fn verdict(&self) -> ModelVerdict {
        match self.tumbler_minus_principal_axis_bic {
            Some(d) if d < -MODEL_CHOICE_DELTA_BIC => ModelVerdict::Tumbler,
            Some(d) if d > MODEL_CHOICE_DELTA_BIC => ModelVerdict::PrincipalAxis,
            Some(_) => ModelVerdict::Undecided,
            None => ModelVerdict::OneKindSearched,
        }
    }
}

/// Refit iterations at each profile point (from the solution, a small step away).
const PROFILE_ITERATIONS: usize = 30;

/// chi^2 profiles of a solution's periods: each frequency held on a grid of its standard error
/// about the best value, everything else refitted. `None` without a covariance.
fn period_profiles(
    data: &InversionData,
    s: &Solution,
    fit_phase: bool,
    space: Space,
) -> Option<PeriodProfiles> {
    let p = s.params;
    let free_all = free_indices(p.model, fit_phase);
    let level = s.reduced_chi2.max(1.0);
    let profile = |k: usize, sigma_period: Option<f64>| -> Vec<ProfilePoint> {
        let Some(sp) = sigma_period.filter(|v| v.is_finite() && *v > 0.0) else {
            return Vec::new();
        };
        let x0 = to_vector(&p, space.ecliptic);
        let f0 = x0[k];
        // sigma of the frequency from that of the period: sigma_f = sigma_P f^2.
        let sf = sp * f0 * f0;
        let free: Vec<usize> = free_all.iter().copied().filter(|&i| i != k).collect();
        let h = PROFILE_HALF_POINTS as i64;
        (-h..=h)
            .into_par_iter()
            .filter_map(|j| {
                let mut x = x0;
                x[k] = f0 + j as f64 * PROFILE_STEP_SIGMAS * sf;
                let start = from_vector(p.model, &x, space.ecliptic);
                let f = if j == 0 {
                    None
                } else {
                    local_fit(data, &start, &free, PROFILE_ITERATIONS, space)
                };
                let chi2 = f.as_ref().map_or(s.chi2, |f| f.chi2);
                chi2.is_finite().then(|| ProfilePoint {
                    period_days: 1.0 / x[k],
                    delta_chi2: chi2 - s.chi2,
                })
            })
            .collect()
    };
    let tumbler = matches!(p.model, RotationModel::Tumbler(_));
    let p_phi_l = profile(0, s.sigma_p_phi_l_days);
    let p_psi = if tumbler {
        profile(1, s.sigma_p_psi_days)
    } else {
        Vec::new()
    };
    if p_phi_l.is_empty() && p_psi.is_empty() {
        return None;
    }
    Some(PeriodProfiles {
        interval_p_phi_l_days: profile_interval(&p_phi_l, level),
        interval_p_psi_days: profile_interval(&p_psi, level),
        p_phi_l,
        p_psi,
    })
}

/// Where a profile (sorted by period) crosses `level` on each side of its minimum, by linear
/// interpolation.
fn profile_interval(points: &[ProfilePoint], level: f64) -> Option<(f64, f64)> {
    let mut pts = points.to_vec();
    pts.sort_by(|a, b| a.period_days.total_cmp(&b.period_days));
    let imin = (0..pts.len()).min_by(|&a, &b| pts[a].delta_chi2.total_cmp(&pts[b].delta_chi2))?;
    let cross = |a: &ProfilePoint, b: &ProfilePoint| {
        let t = (level - a.delta_chi2) / (b.delta_chi2 - a.delta_chi2);
        a.period_days + t * (b.period_days - a.period_days)
    };
    let lo = (0..imin)
        .rev()
        .find(|&i| pts[i].delta_chi2 >= level)
        .map(|i| cross(&pts[i + 1], &pts[i]))?;
    let hi = (imin + 1..pts.len())
        .find(|&i| pts[i].delta_chi2 >= level)
        .map(|i| cross(&pts[i - 1], &pts[i]))?;
    Some((lo, hi))
}

/// A pole given by its sky angles `(aspect, Sun position angle)`, deg, in the scattering frame
/// (the inverse of [`pole_angles_deg`]).
fn sky_to_scattering(aspect_deg: f64, sun_pa_deg: f64) -> [f64; 3] {
    let (sa, ca) = aspect_deg.to_radians().sin_cos();
    let (sq, cq) = sun_pa_deg.to_radians().sin_cos();
    [sa * cq, -sa * sq, ca]
}

/// Ecliptic `(lambda, beta)` of a unit vector, deg, `lambda` in [0, 360).
pub fn ecliptic_angles_deg(v: [f64; 3]) -> (f64, f64) {
    (
        v[1].atan2(v[0]).to_degrees().rem_euclid(360.0),
        v[2].clamp(-1.0, 1.0).asin().to_degrees(),
    )
}

/// The unit vector of ecliptic `(lambda, beta)`, deg.
pub fn ecliptic_vector(lambda_deg: f64, beta_deg: f64) -> [f64; 3] {
    let (sl, cl) = lambda_deg.to_radians().sin_cos();
    let (sb, cb) = beta_deg.to_radians().sin_cos();
    [cb * cl, cb * sl, sb]
}

impl EphemerisPoints {
    fn scattering_to_ecliptic(&self, v: [f64; 3]) -> [f64; 3] {
        let [ex, ey, ez] = self.axes_ref;
        [0, 1, 2].map(|k| v[0] * ex[k] + v[1] * ey[k] + v[2] * ez[k])
    }

    fn ecliptic_to_scattering(&self, v: [f64; 3]) -> [f64; 3] {
        let [ex, ey, ez] = self.axes_ref;
        [dot(v, ex), dot(v, ey), dot(v, ez)]
    }
}

impl InversionData {
    /// The sky angles `(aspect, Sun position angle)`, deg, of a model's ecliptic pole at the
    /// reference time; `None` without an ephemeris or an ecliptic pole.
    pub fn sky_angles_deg(&self, p: &ModelParams) -> Option<(f64, f64)> {
        let e = self.ephemeris.as_ref()?;
        if !(p.lambda_deg.is_finite() && p.beta_deg.is_finite()) {
            return None;
        }
        Some(pole_angles_deg(e.ecliptic_to_scattering(ecliptic_vector(
            p.lambda_deg,
            p.beta_deg,
        ))))
    }

    /// Angle between the poles of `a` and `b`, deg, and the smallest angle between `a`'s pole and
    /// any of `b`'s equivalents (exact for a fixed geometry, [`equivalent_poles`]; at the
    /// reference time's geometry with an ephemeris): `(direct, nearest equivalent)`.
    pub fn pole_separation_deg(&self, a: &ModelParams, b: &ModelParams) -> Option<(f64, f64)> {
        let Some(e) = &self.ephemeris else {
            return pole_separation_deg(a, b);
        };
        if !(a.lambda_deg.is_finite() && b.lambda_deg.is_finite()) {
            return None;
        }
        let p = ecliptic_vector(a.lambda_deg, a.beta_deg);
        let q = ecliptic_vector(b.lambda_deg, b.beta_deg);
        let ang = |u: [f64; 3], v: [f64; 3]| dot(u, v).clamp(-1.0, 1.0).acos().to_degrees();
        let nearest = equivalent_poles(e.ecliptic_to_scattering(q), e.phase_ref_deg)
            .iter()
            .map(|&v| ang(p, e.scattering_to_ecliptic(v)))
            .fold(f64::INFINITY, f64::min);
        Some((ang(p, q), nearest))
    }
}

fn solution(
    seed_index: usize,
    f: &LocalFit,
    n: usize,
    n_zero: usize,
    ephemeris: Option<&EphemerisPoints>,
) -> Solution {
    let k = f.free.len() + n_zero;
    let nu = n.saturating_sub(k).max(1) as f64;
    let red = f.chi2 / nu;
    let mut p = f.params;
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
    let (equivalent_poles_deg, equivalent_ecl, sigma_aspect, sigma_pa, sigma_lambda, sigma_beta) =
        match ephemeris {
            None => (
                p.pole_in_scattering_frame()
                    .map(|q| {
                        equivalent_poles(q, p.phase_deg)
                            .iter()
                            .map(|&e| pole_angles_deg(e))
                            .collect()
                    })
                    .unwrap_or_default(),
                Vec::new(),
                var(6).map(f64::sqrt),
                var(7).map(f64::sqrt),
                None,
                None,
            ),
            Some(e) => {
                // The sky angles at the reference time, for information.
                let q = e.ecliptic_to_scattering(ecliptic_vector(p.lambda_deg, p.beta_deg));
                let (aspect, pa) = pole_angles_deg(q);
                p.aspect_deg = aspect;
                p.sun_position_angle_deg = pa;
                p.phase_deg = e.phase_ref_deg;
                let eq = equivalent_poles(q, e.phase_ref_deg);
                (
                    eq.iter().map(|&v| pole_angles_deg(v)).collect(),
                    eq.iter()
                        .map(|&v| ecliptic_angles_deg(e.scattering_to_ecliptic(v)))
                        .collect(),
                    None,
                    None,
                    var(7).map(f64::sqrt),
                    var(6).map(f64::sqrt),
                )
            }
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
        sigma_aspect_deg: sigma_aspect,
        sigma_sun_position_angle_deg: sigma_pa,
        sigma_lambda_deg: sigma_lambda,
        sigma_beta_deg: sigma_beta,
        equivalent_poles_deg,
        equivalent_poles_ecliptic_deg: equivalent_ecl,
        chi2: f.chi2,
        reduced_chi2: red,
        delta_chi2: 0.0,
        bic: f.chi2 + k as f64 * (n as f64).ln(),
        n_parameters: k,
        iterations: f.iterations,
        seed_index,
        profiles: None,
    }
}

/// Two solutions are one minimum when the model, the periods (to 2 sigma, or 1e-6 relative), the
/// shape (0.02) and the pole agree: within 5 deg, directly or (for a fixed geometry, where they
/// are exact) through one of its equivalents.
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
    if a.params.lambda_deg.is_finite() && b.params.lambda_deg.is_finite() {
        let u = ecliptic_vector(a.params.lambda_deg, a.params.beta_deg);
        let v = ecliptic_vector(b.params.lambda_deg, b.params.beta_deg);
        return dot(u, v).clamp(-1.0, 1.0).acos().to_degrees() <= 5.0;
    }
    pole_separation_deg(&a.params, &b.params).is_some_and(|(d, m)| d.min(m) <= 5.0)
}

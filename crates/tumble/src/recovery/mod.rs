//! Injection and recovery: random tumblers (and principal-axis controls), observed the way
//! observers do, analysed blind by [`crate::analysis::analyze`], and scored against the truth.
//!
//! # What is drawn
//!
//! Each case is drawn from its own generator, seeded from `(seed, index)` by SplitMix64, so a case
//! does not depend on the others or on the order in which threads run them ([`draw_case`]):
//! - **state**: LAM or SAM with equal odds and `x` uniform in `[X_MIN, X_MAX]`
//!   (docs/CONVENTIONS.md's state variable); or, for a fraction [`RecoveryOptions::control_fraction`] of
//!   the cases, principal-axis rotation about the short axis (a control);
//! - **shape**: an ellipsoid `1 : b/a : c/a` with `b/a` uniform in `[0.35, 0.97]` and `c/a` uniform
//!   in `[0.25, 0.97 b/a]`: from near-prolate (`c ~ b`) to near-oblate (`b ~ a`);
//! - **geometry** (fixed over the run): aspect angle of M with `cos` uniform in `[-1, 1]`, phase
//!   angle uniform in `[2, 50]` deg, the Sun's position angle uniform;
//! - **scattering**: Lambert, Lommel-Seeliger, Hapke C-type or Hapke S-type with equal odds;
//! - **sampling** ([`Pattern`]): one dense night (4-10 h, 200-800 frames), a week of nightly runs
//!   (7 nights each kept with probability 0.8, 6-10 h, 3-10 min cadence), or a campaign of months
//!   (45-100 d, each night kept with probability 0.35, 4-8 h, 800-2000 frames); 10% of the frames
//!   lost at random; Gaussian noise with sigma log-uniform in `[0.005, 0.05]` mag;
//! - **photometry** (week and campaign): calibrated (one zero point) or relative (a zero point per
//!   night, offset at random by up to 1 mag, fitted by the analysis) with equal odds;
//! - **periods**: the state's energy is scaled so that the slower base, `max(P_phi_L, P_psi)`,
//!   completes a log-uniform number of cycles over the span (1.5-8 for a night, 3-40 for a week,
//!   4-40 for a campaign); a draw whose fastest line `2/P_phi_S` is sampled by fewer than
//!   `MIN_FRAMES_PER_FAST_CYCLE` = 6.0 frames is redrawn.
//!
//! The lightcurve is rendered from a tessellated ellipsoid (`Mesh::ellipsoid`) with
//! [`crate::rendering::render`].
//!
//! # What is scored
//!
//! - (i) single period rejected ([`crate::fitting::Analysis::single_period_rejected`]);
//! - (ii) the top two-period candidate's `(f1, f2)` generate the true lattice `(f_phi_L, f_psi)`
//!   or the sublattice a triaxial ellipsoid allows (LAM `(f_phi_L, 2 f_psi)`, SAM
//!   `(f_phi_S, 2 f_psi)`): each frequency is an integer combination of the true bases within
//!   `LATTICE_TOL_SIGMAS` = 5.0 standard errors (plus `LATTICE_TOL_RESOLUTIONS` = 0.05`/T`), with a
//!   determinant of 1, or of 2 on the allowed sublattice;
//! - (iii) the rank of the true reading (mode, `P_phi_L` and `P_psi` within `READING_REL_TOL` = 0.01)
//!   among [`crate::analysis::Report::readings_ranked`];
//! - (iv) controls: a single period kept.
//!
//! # The SNR of the weakest needed line
//!
//! A case's difficulty is the signal-to-noise ratio of the weakest line the reading needs. The
//! true lines are the exact Fourier content of the rendered body on the (phi, psi) torus
//! ([`crate::content::torus_content`]). Each line's amplitude error is what the data give it: the
//! covariance of a weighted linear least-squares fit at the observed times, with the true noise,
//! of the `SNR_DESIGN_LINES` = 24 strongest lines together and the zero points the analysis fits
//! (so unresolved lines and lines absorbed by nightly zero points get a low SNR). Lines are taken
//! by decreasing SNR until their integer span is the lattice the ellipsoid allows; the last one
//! taken is the weakest needed line. For a control it is the second harmonic of the rotation.

mod summary;

pub use summary::{
    Bin, PatternSummary, Rate, RecognitionCurve, SnrCurve, Summary, logistic_snr_curve,
    recognition_curves, snr_curve, summarize,
};

use std::f64::consts::PI;

use nalgebra::DMatrix;
use rand::{RngExt, SeedableRng};
use rand_distr::StandardNormal;
use rand_pcg::Pcg64Mcg;
use rayon::prelude::*;

use crate::analysis::{self, AnalysisOptions};
use crate::content::{ContentOptions, torus_content};
use crate::dynamics::{Body, Convention, Mode, SpinState};
use crate::fitting::FitData;
use crate::geometry::Geometry;
use crate::lattice::{self, IVec};
use crate::progress::{NoProgress, Progress};
use crate::rendering::{RenderPath, Scene, flux_at_attitude, render};
use crate::scattering::{HapkeParams, ScatteringLaw};
use crate::shapes::Mesh;

/// Range of the state variable x drawn for tumblers.
pub(crate) const X_MIN: f64 = 0.01;
pub(crate) const X_MAX: f64 = 0.99;
/// A draw is redrawn when its fastest line `2/P_phi_S` gets fewer frames per cycle than this
/// (about three per half cycle: below it the line is barely sampled within a night).
pub(crate) const MIN_FRAMES_PER_FAST_CYCLE: f64 = 6.0;
/// Redraws of the period scale, then of the whole state, before a case is accepted as it is.
const MAX_REDRAWS: usize = 40;
/// A true reading's `P_phi_L` and `P_psi` must match to this (relative).
pub(crate) const READING_REL_TOL: f64 = 0.01;
/// Lattice test: a fitted frequency is an integer combination of the true bases within this many
/// standard errors ...
pub(crate) const LATTICE_TOL_SIGMAS: f64 = 5.0;
/// ... plus this fraction of the resolution `1/T` (for fits whose errors are underestimated).
pub(crate) const LATTICE_TOL_RESOLUTIONS: f64 = 0.05;
/// Largest coefficient of a fitted base in the true bases.
pub(crate) const LATTICE_MAX_COEF: i64 = 12;
/// Lines fitted together for the SNR of each line.
pub(crate) const SNR_DESIGN_LINES: usize = 24;
/// Torus sampling of the true lines. A facet sum is only piecewise smooth (facets cross the
/// terminator and the limb), so its coefficients decay algebraically, not geometrically: the grid
/// is converged to 1e-4 of the strongest line, ten times below the weakest line that matters
/// (an SNR of 1 at 0.005 mag noise is ~1e-4 mag for 2000 points against lines of ~0.1-1 mag).
pub(crate) const TRUTH_CONTENT: ContentOptions = ContentOptions {
    n_phi: 32,
    n_psi: 64,
    max_samples: 512,
    rel_tol: 1e-4,
    min_rel_amplitude: 1e-5,
};
/// Facets of the rendered ellipsoid: `8 n^2` (n = 12: 1152 facets, flux error ~1e-3 relative,
/// below the smallest noise drawn).
pub(crate) const MESH_RESOLUTION: usize = 12;

/// How the body is observed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Pattern {
    /// One dense night of a fast rotator.
    Night,
    /// A week of nightly runs.
    Week,
    /// A campaign of months.
    Campaign,
}

impl Pattern {
    pub const ALL: [Pattern; 3] = [Pattern::Night, Pattern::Week, Pattern::Campaign];
    pub fn name(self) -> &'static str {
        match self {
            Pattern::Night => "night",
            Pattern::Week => "week",
            Pattern::Campaign => "campaign",
        }
    }
}

/// Calibrated (one zero point) or relative photometry (a free zero point per night).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Photometry {
    Calibrated,
    Relative,
}

impl Photometry {
    pub fn name(self) -> &'static str {
        match self {
            Photometry::Calibrated => "calibrated",
            Photometry::Relative => "relative",
        }
    }
}

/// The scattering law of a case.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LawKind {
    Lambert,
    LommelSeeliger,
    HapkeC,
    HapkeS,
}

impl LawKind {
    pub fn law(self) -> ScatteringLaw {
        match self {
            LawKind::Lambert => ScatteringLaw::Lambert { albedo: 0.1 },
            LawKind::LommelSeeliger => ScatteringLaw::LommelSeeliger { w: 0.1 },
            LawKind::HapkeC => ScatteringLaw::Hapke(HapkeParams::c_type()),
            LawKind::HapkeS => ScatteringLaw::Hapke(HapkeParams::s_type()),
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            LawKind::Lambert => "lambert",
            LawKind::LommelSeeliger => "lommel_seeliger",
            LawKind::HapkeC => "hapke_c",
            LawKind::HapkeS => "hapke_s",
        }
    }
}

/// Options of the harness.
#[derive(Debug, Clone, PartialEq)]
pub struct RecoveryOptions {
    pub cases: usize,
    pub seed: u64,
    /// Fraction of principal-axis controls (default 0.2).
    pub control_fraction: f64,
    /// Patterns drawn with equal odds (default all three).
    pub patterns: Vec<Pattern>,
    /// Noise range, mag (log-uniform).
    pub noise_mag: [f64; 2],
    /// The analysis run on every case.
    pub analysis: AnalysisOptions,
}

impl Default for RecoveryOptions {
    fn default() -> Self {
        RecoveryOptions {
            cases: 100,
            seed: 1,
            control_fraction: 0.2,
            patterns: Pattern::ALL.to_vec(),
            noise_mag: [0.005, 0.05],
            analysis: AnalysisOptions::default(),
        }
    }
}

/// What went wrong in the harness (a case that fails is recorded with its error, not raised).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum RecoveryError {
    #[error("invalid recovery option {name} = {value}: {reason}")]
    InvalidOption {
        name: &'static str,
        value: f64,
        reason: &'static str,
    },
}

/// One drawn case: everything needed to render and observe it.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Case {
    pub index: usize,
    pub pattern: Pattern,
    pub photometry: Photometry,
    /// `None` for a principal-axis control.
    pub mode: Option<Mode>,
    pub x: f64,
    pub b_over_a: f64,
    pub c_over_a: f64,
    pub aspect_deg: f64,
    pub phase_deg: f64,
    pub sun_position_angle_deg: f64,
    pub law: LawKind,
    pub noise_mag: f64,
    /// Tumblers: the component periods (days); controls: the rotation period in `p_phi_l_days`
    /// and NaN for the others.
    pub p_phi_l_days: f64,
    pub p_phi_s_days: f64,
    pub p_psi_days: f64,
    /// Energy per unit mass of the state (body with `a = 1 km`), km^2/day^2.
    pub energy_km2_per_day2: f64,
    /// Initial precession angle (L) and time offset of the state, to randomise the attitude.
    pub phi0_rad: f64,
    pub t_offset_days: f64,
    /// Observing windows `[start, end)`, days, and the cadence within them.
    pub windows_days: Vec<(f64, f64)>,
    pub cadence_days: f64,
    /// Seed of the frame losses, noise and zero points.
    pub observing_seed: u64,
}

impl Case {
    pub fn is_control(&self) -> bool {
        self.mode.is_none()
    }
    pub fn span_days(&self) -> f64 {
        let lo = self.windows_days.first().map_or(0.0, |w| w.0);
        let hi = self.windows_days.last().map_or(0.0, |w| w.1);
        hi - lo
    }
    fn body(&self) -> Result<Body, String> {
        Body::from_semi_axes_km([1.0, self.b_over_a, self.c_over_a]).map_err(|e| e.to_string())
    }
    /// The spin state, with its initial attitude.
    pub fn state(&self) -> Result<SpinState, String> {
        let body = self.body()?;
        let st = match self.mode {
            Some(mode) => state_at_x(&body, mode, self.x, self.energy_km2_per_day2)?,
            None => {
                let w = 2.0 * PI / self.p_phi_l_days;
                SpinState::from_omega(&body, [0.0, 0.0, w]).map_err(|e| e.to_string())?
            }
        };
        Ok(st.with_initial_phi(Convention::L, self.phi0_rad))
    }
    pub fn geometry(&self) -> Result<Geometry, String> {
        Geometry::from_angles(
            self.aspect_deg.to_radians(),
            self.phase_deg.to_radians(),
            self.sun_position_angle_deg.to_radians(),
        )
        .map_err(|e| e.to_string())
    }
}

fn state_at_x(body: &Body, mode: Mode, x: f64, energy: f64) -> Result<SpinState, String> {
    let [i_l, i_i, i_s] = body.moments_km2();
    let m2e = match mode {
        Mode::Lam => i_l + x * (i_i - i_l),
        Mode::Sam => i_s - x * (i_s - i_i),
    };
    SpinState::from_m2e(body, m2e, energy).map_err(|e| e.to_string())
}

/// SplitMix64: a case's seed from the run's seed and the case index.
fn splitmix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

fn uniform(rng: &mut Pcg64Mcg, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * rng.random::<f64>()
}

fn log_uniform(rng: &mut Pcg64Mcg, lo: f64, hi: f64) -> f64 {
    (lo.ln() + (hi.ln() - lo.ln()) * rng.random::<f64>()).exp()
}

/// Windows and cadence of a pattern.
fn draw_plan(rng: &mut Pcg64Mcg, pattern: Pattern) -> (Vec<(f64, f64)>, f64, [f64; 2]) {
    match pattern {
        Pattern::Night => {
            let hours = uniform(rng, 4.0, 10.0);
            let frames = uniform(rng, 200.0, 800.0);
            let span = hours / 24.0;
            (vec![(0.0, span)], span / frames, [1.5, 8.0])
        }
        Pattern::Week => {
            let cadence = uniform(rng, 3.0, 10.0) / 1440.0;
            let mut windows = Vec::new();
            for night in 0..7 {
                let keep = rng.random::<f64>() < 0.8;
                let hours = uniform(rng, 6.0, 10.0);
                let start = night as f64 + uniform(rng, 0.0, 0.05);
                if keep || (7 - night) as usize <= 4usize.saturating_sub(windows.len()) {
                    windows.push((start, start + hours / 24.0));
                }
            }
            (windows, cadence, [3.0, 40.0])
        }
        Pattern::Campaign => {
            let days = uniform(rng, 45.0, 100.0).round() as usize;
            let target_frames = uniform(rng, 800.0, 2000.0);
            let mut windows = Vec::new();
            for night in 0..days {
                let keep = rng.random::<f64>() < 0.35;
                let hours = uniform(rng, 4.0, 8.0);
                let start = night as f64 + uniform(rng, 0.0, 0.05);
                if keep || night == 0 || night + 1 == days {
                    windows.push((start, start + hours / 24.0));
                }
            }
            let observed: f64 = windows.iter().map(|w| w.1 - w.0).sum();
            (windows, observed * 0.9 / target_frames, [4.0, 40.0])
        }
    }
}

/// Draw case `index` of a run (module docs).
pub fn draw_case(opts: &RecoveryOptions, index: usize) -> Case {
    let mut rng = Pcg64Mcg::seed_from_u64(splitmix(
        opts.seed ^ splitmix(index as u64 ^ 0xC0FF_EE00_D15E_A5E5),
    ));
    let pattern = opts.patterns
        [(rng.random::<f64>() * opts.patterns.len() as f64) as usize % opts.patterns.len()];
    let control = rng.random::<f64>() < opts.control_fraction;
    let photometry = match pattern {
        Pattern::Night => Photometry::Calibrated,
        _ if rng.random::<f64>() < 0.5 => Photometry::Calibrated,
        _ => Photometry::Relative,
    };
    let (windows, cadence, cycles) = draw_plan(&mut rng, pattern);
    let span = windows.last().map_or(0.0, |w| w.1) - windows.first().map_or(0.0, |w| w.0);
    let law = [
        LawKind::Lambert,
        LawKind::LommelSeeliger,
        LawKind::HapkeC,
        LawKind::HapkeS,
    ][(rng.random::<f64>() * 4.0) as usize % 4];
    let noise_mag = log_uniform(&mut rng, opts.noise_mag[0], opts.noise_mag[1]);
    let aspect_deg = uniform(&mut rng, -1.0, 1.0).acos().to_degrees();
    let phase_deg = uniform(&mut rng, 2.0, 50.0);
    let sun_position_angle_deg = uniform(&mut rng, 0.0, 360.0);
    let phi0_rad = uniform(&mut rng, 0.0, 2.0 * PI);
    let observing_seed = rng.random::<u64>();
    let mut case = Case {
        index,
        pattern,
        photometry,
        mode: None,
        x: 0.0,
        b_over_a: 0.0,
        c_over_a: 0.0,
        aspect_deg,
        phase_deg,
        sun_position_angle_deg,
        law,
        noise_mag,
        p_phi_l_days: f64::NAN,
        p_phi_s_days: f64::NAN,
        p_psi_days: f64::NAN,
        energy_km2_per_day2: f64::NAN,
        phi0_rad,
        t_offset_days: 0.0,
        windows_days: windows,
        cadence_days: cadence,
        observing_seed,
    };
    for attempt in 0..MAX_REDRAWS {
        let b = uniform(&mut rng, 0.35, 0.97);
        let c = uniform(&mut rng, 0.25, 0.97 * b);
        case.b_over_a = b;
        case.c_over_a = c;
        let n_cycles = log_uniform(&mut rng, cycles[0], cycles[1]);
        let p_slow = span / n_cycles;
        if control {
            case.mode = None;
            case.p_phi_l_days = p_slow;
            case.t_offset_days = uniform(&mut rng, 0.0, p_slow);
            if p_slow / 2.0 >= MIN_FRAMES_PER_FAST_CYCLE * cadence || attempt + 1 == MAX_REDRAWS {
                break;
            }
            continue;
        }
        let mode = if rng.random::<f64>() < 0.5 {
            Mode::Lam
        } else {
            Mode::Sam
        };
        let x = uniform(&mut rng, X_MIN, X_MAX);
        let Ok(body) = case.body() else { continue };
        let Ok(unit) = state_at_x(&body, mode, x, 1.0) else {
            continue;
        };
        let p = unit.periods();
        let slow = p.phi_l_days.max(p.psi_days);
        // Every period scales as E^-1/2.
        let energy = (slow / p_slow).powi(2);
        let p_fast = p.phi_s_days * (1.0 / energy).sqrt();
        case.mode = Some(mode);
        case.x = x;
        case.energy_km2_per_day2 = energy;
        let scale = energy.sqrt();
        case.p_phi_l_days = p.phi_l_days / scale;
        case.p_phi_s_days = p.phi_s_days / scale;
        case.p_psi_days = p.psi_days / scale;
        case.t_offset_days = uniform(&mut rng, 0.0, case.p_psi_days);
        if p_fast / 2.0 >= MIN_FRAMES_PER_FAST_CYCLE * cadence {
            break;
        }
    }
    case
}

/// An observed case: the data handed to the analysis.
#[derive(Debug, Clone, PartialEq)]
pub struct Observation {
    pub t_days: Vec<f64>,
    pub mag: Vec<f64>,
    pub mag_err: Vec<f64>,
    pub block: Vec<usize>,
    pub fit_offset: Vec<bool>,
}

impl Observation {
    pub fn fit_data(&self) -> Result<FitData, String> {
        FitData::new(&self.t_days, &self.mag, Some(&self.mag_err))
            .and_then(|d| d.with_groups(&self.block, &self.fit_offset))
            .map_err(|e| e.to_string())
    }
}

/// Fraction of frames lost at random.
pub(crate) const FRAME_LOSS: f64 = 0.1;

/// Render and observe a case.
pub fn observe(case: &Case) -> Result<Observation, String> {
    let state = case.state()?;
    let geometry = case.geometry()?;
    let mesh = Mesh::ellipsoid([1.0, case.b_over_a, case.c_over_a], MESH_RESOLUTION)
        .map_err(|e| e.to_string())?;
    let law = case.law.law();
    let mut rng = Pcg64Mcg::seed_from_u64(case.observing_seed);
    let mut t = Vec::new();
    let mut block = Vec::new();
    for (b, &(lo, hi)) in case.windows_days.iter().enumerate() {
        let n = ((hi - lo) / case.cadence_days).floor() as usize;
        for k in 0..=n {
            if rng.random::<f64>() >= FRAME_LOSS {
                t.push(lo + k as f64 * case.cadence_days);
                block.push(b);
            }
        }
    }
    if t.len() < 20 {
        return Err(format!("only {} frames observed", t.len()));
    }
    let times: Vec<f64> = t.iter().map(|t| t + case.t_offset_days).collect();
    let scene = Scene {
        mesh: &mesh,
        state: &state,
        geometry: &geometry,
        law: &law,
    };
    let lc = render(&scene, &times, RenderPath::Fast, &NoProgress).map_err(|e| e.to_string())?;
    let relative = case.photometry == Photometry::Relative;
    let n_blocks = case.windows_days.len();
    let zero: Vec<f64> = (0..n_blocks)
        .map(|_| {
            if relative {
                uniform(&mut rng, -1.0, 1.0)
            } else {
                0.0
            }
        })
        .collect();
    let mag: Vec<f64> = lc
        .mag
        .iter()
        .zip(&block)
        .map(|(m, &b)| m + zero[b] + case.noise_mag * rng.sample::<f64, _>(StandardNormal))
        .collect();
    // Renumber blocks to those with frames.
    let mut map = vec![usize::MAX; n_blocks];
    let mut next = 0;
    for &b in &block {
        if map[b] == usize::MAX {
            map[b] = next;
            next += 1;
        }
    }
    Ok(Observation {
        mag_err: vec![case.noise_mag; t.len()],
        block: block.iter().map(|&b| map[b]).collect(),
        fit_offset: vec![relative; next],
        t_days: t,
        mag,
    })
}

/// A true line with the SNR the observation gives it.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct TrueLine {
    pub n_l: i32,
    pub m_l: i32,
    pub freq_cpd: f64,
    pub amplitude_mag: f64,
    pub snr: f64,
}

/// The true lines of a case and the weakest needed one.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Truth {
    /// Strongest first (at most `SNR_DESIGN_LINES` = 24).
    pub lines: Vec<TrueLine>,
    /// SNR of the weakest line needed for the allowed lattice (0 if the lines cannot give it).
    pub weakest_needed_snr: f64,
    /// The needed lines' `(n_L, m_L)`.
    pub needed: Vec<(i32, i32)>,
}

/// The lattice (in L-convention `(n, m)`) a triaxial ellipsoid shows in a mode.
fn allowed_basis(mode: Mode) -> lattice::IBasis {
    match mode {
        Mode::Lam => [[1, 0], [0, 2]],
        Mode::Sam => [[1, 1], [0, 2]],
    }
}

/// True lines (module docs).
pub fn truth(case: &Case, obs: &Observation) -> Result<Truth, String> {
    let state = case.state()?;
    let geometry = case.geometry()?;
    let Geometry::Fixed { observer, sun } = geometry else {
        return Err("the harness uses fixed geometries".into());
    };
    let mesh = Mesh::ellipsoid([1.0, case.b_over_a, case.c_over_a], MESH_RESOLUTION)
        .map_err(|e| e.to_string())?;
    let law = case.law.law();
    let phase = case.phase_deg.to_radians();
    let pl = law.at_phase(phase);
    let flux = |s: [f64; 3], o: [f64; 3]| flux_at_attitude(&mesh, &pl, s, o);
    let lines: Vec<(i32, i32, f64, f64)> = match case.mode {
        Some(_) => {
            let c = torus_content(&state, observer, sun, &flux, &TRUTH_CONTENT)
                .map_err(|e| e.to_string())?;
            c.lines
                .iter()
                .take(SNR_DESIGN_LINES)
                .map(|l| (l.n_l, l.m_l, l.freq_cpd, l.amplitude_mag))
                .collect()
        }
        None => {
            // Principal-axis rotation: harmonics of 1/P from one rotation sampled densely.
            let p = case.p_phi_l_days;
            let n = 256;
            let times: Vec<f64> = (0..n).map(|k| p * k as f64 / n as f64).collect();
            let scene = Scene {
                mesh: &mesh,
                state: &state,
                geometry: &geometry,
                law: &law,
            };
            let lc = render(&scene, &times, RenderPath::Exact, &NoProgress)
                .map_err(|e| e.to_string())?;
            (1..=12)
                .map(|h| {
                    let (mut c, mut s) = (0.0, 0.0);
                    for (k, m) in lc.mag.iter().enumerate() {
                        let a = 2.0 * PI * (h * k) as f64 / n as f64;
                        c += m * a.cos();
                        s += m * a.sin();
                    }
                    let amp = 2.0 * (c * c + s * s).sqrt() / n as f64;
                    (h as i32, 0, h as f64 / p, amp)
                })
                .collect()
        }
    };
    let snr = line_snrs(case, obs, &lines);
    let mut out: Vec<TrueLine> = lines
        .iter()
        .zip(&snr)
        .map(|(&(n_l, m_l, freq_cpd, amplitude_mag), &snr)| TrueLine {
            n_l,
            m_l,
            freq_cpd,
            amplitude_mag,
            snr,
        })
        .collect();
    out.sort_by(|a, b| b.amplitude_mag.total_cmp(&a.amplitude_mag));
    let (weakest_needed_snr, needed) = match case.mode {
        Some(mode) => weakest_needed(&out, mode),
        None => {
            let second = out.iter().find(|l| l.n_l == 2);
            (second.map_or(0.0, |l| l.snr), vec![(2, 0)])
        }
    };
    Ok(Truth {
        lines: out,
        weakest_needed_snr,
        needed,
    })
}

fn weakest_needed(lines: &[TrueLine], mode: Mode) -> (f64, Vec<(i32, i32)>) {
    let want = lattice::span_basis(&allowed_basis(mode)).expect("a basis");
    let mut by_snr: Vec<&TrueLine> = lines.iter().collect();
    by_snr.sort_by(|a, b| b.snr.total_cmp(&a.snr));
    let mut taken: Vec<IVec> = Vec::new();
    let mut needed = Vec::new();
    for l in by_snr {
        let v = [i64::from(l.n_l), i64::from(l.m_l)];
        taken.push(v);
        needed.push((l.n_l, l.m_l));
        if lattice::span_basis(&taken) == Some(want) {
            return (l.snr, needed);
        }
    }
    (0.0, needed)
}

/// Amplitude SNR of each line from the covariance of a joint linear fit (module docs).
fn line_snrs(case: &Case, obs: &Observation, lines: &[(i32, i32, f64, f64)]) -> Vec<f64> {
    let n = obs.t_days.len();
    let n_off = if case.photometry == Photometry::Relative {
        obs.fit_offset.len()
    } else {
        1
    };
    let p = n_off + 2 * lines.len();
    let t_mid = 0.5 * (obs.t_days[0] + obs.t_days[n - 1]);
    let w = 1.0 / (case.noise_mag * case.noise_mag);
    let mut ata = DMatrix::<f64>::zeros(p, p);
    let mut row = vec![0.0; p];
    for i in 0..n {
        row.fill(0.0);
        row[if n_off > 1 { obs.block[i] } else { 0 }] = 1.0;
        let t = obs.t_days[i] + case.t_offset_days - t_mid;
        for (k, l) in lines.iter().enumerate() {
            let (s, c) = (2.0 * PI * l.2 * t).sin_cos();
            row[n_off + 2 * k] = c;
            row[n_off + 2 * k + 1] = s;
        }
        for a in 0..p {
            if row[a] == 0.0 {
                continue;
            }
            for b in a..p {
                ata[(a, b)] += w * row[a] * row[b];
            }
        }
    }
    for a in 0..p {
        for b in 0..a {
            ata[(a, b)] = ata[(b, a)];
        }
    }
    // Pseudo-inverse by SVD: exactly degenerate directions get infinite variance.
    let svd = ata.svd(true, true);
    let smax = svd.singular_values.max();
    let cov = svd
        .clone()
        .pseudo_inverse(smax * 1e-12)
        .unwrap_or_else(|_| DMatrix::zeros(p, p));
    let null_tol = 1e-10 * smax;
    let degenerate: Vec<bool> = {
        // A coefficient is undetermined when the null space of A^T A reaches it.
        let v_t = svd.v_t.as_ref().expect("v_t requested");
        let mut d = vec![false; p];
        for (k, &s) in svd.singular_values.iter().enumerate() {
            if s <= null_tol {
                for a in 0..p {
                    if v_t[(k, a)].abs() > 1e-6 {
                        d[a] = true;
                    }
                }
            }
        }
        d
    };
    lines
        .iter()
        .enumerate()
        .map(|(k, l)| {
            let (ic, is) = (n_off + 2 * k, n_off + 2 * k + 1);
            if degenerate[ic] || degenerate[is] {
                return 0.0;
            }
            // Amplitude error at the line's own phase: the larger of the two quadratures is a
            // safe bound; use the mean variance of the two (the phase is random).
            let var = 0.5 * (cov[(ic, ic)] + cov[(is, is)]);
            if var > 0.0 { l.3 / var.sqrt() } else { 0.0 }
        })
        .collect()
}

/// How a true reading and lattice were recovered.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum LatticeMatch {
    /// The true lattice `(f_phi_L, f_psi)`.
    True,
    /// The index-2 sublattice the ellipsoid allows.
    Allowed,
    None,
}

/// Whether `f` generates the true lattice `(f_phi_L, f_psi)` or the mode's allowed sublattice.
pub fn lattice_match(
    f_cpd: [f64; 2],
    tol_cpd: [f64; 2],
    truth_cpd: [f64; 2],
    mode: Mode,
) -> LatticeMatch {
    let c: Vec<IVec> = (0..2)
        .filter_map(|k| {
            lattice::nearest_combination(f_cpd[k], truth_cpd, LATTICE_MAX_COEF, tol_cpd[k])
                .map(|(c, _)| c)
        })
        .collect();
    if c.len() < 2 {
        return LatticeMatch::None;
    }
    let b = [c[0], c[1]];
    match lattice::det(&b).abs() {
        1 => LatticeMatch::True,
        2 => {
            let allowed = allowed_basis(mode);
            if b.iter()
                .all(|v| lattice::coefficients(&allowed, *v).is_some())
            {
                LatticeMatch::Allowed
            } else {
                LatticeMatch::None
            }
        }
        _ => LatticeMatch::None,
    }
}

/// The result of one case.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CaseResult {
    pub case: Case,
    pub n_points: usize,
    pub weakest_needed_snr: f64,
    pub needed_lines: Vec<(i32, i32)>,
    pub single_period_rejected: bool,
    /// The analysis' verdict (`None` if it did not run).
    pub verdict: Option<crate::analysis::Verdict>,
    pub delta_bic: Option<f64>,
    pub f1_cpd: Option<f64>,
    pub f2_cpd: Option<f64>,
    /// (ii) from the top candidate's `(f1, f2)`.
    pub lattice_from_fit: LatticeMatch,
    /// (ii) from the reduced basis of its significant terms.
    pub lattice_from_terms: LatticeMatch,
    /// (iii) 1-based rank of the true reading, if listed.
    pub true_reading_rank: Option<usize>,
    pub readings: usize,
    pub indistinguishable_readings: usize,
    pub notes: Vec<String>,
    /// Why the case has no analysis (rendering or analysis error).
    pub error: Option<String>,
}

impl CaseResult {
    /// The result of `case` before it is scored: nothing observed, nothing found.
    pub fn unscored(case: Case) -> CaseResult {
        CaseResult {
            case,
            n_points: 0,
            weakest_needed_snr: 0.0,
            needed_lines: Vec::new(),
            single_period_rejected: false,
            verdict: None,
            delta_bic: None,
            f1_cpd: None,
            f2_cpd: None,
            lattice_from_fit: LatticeMatch::None,
            lattice_from_terms: LatticeMatch::None,
            true_reading_rank: None,
            readings: 0,
            indistinguishable_readings: 0,
            notes: Vec::new(),
            error: None,
        }
    }

    /// A tumbler recognised: the single period rejected.
    pub fn recognised(&self) -> bool {
        self.single_period_rejected
    }
}

/// Run one case.
pub fn run_case(opts: &RecoveryOptions, case: Case) -> CaseResult {
    let mut result = CaseResult::unscored(case);
    if let Err(e) = score(opts, &mut result) {
        result.error = Some(e);
    }
    result
}

fn score(opts: &RecoveryOptions, r: &mut CaseResult) -> Result<(), String> {
    let case = &r.case;
    let obs = observe(case)?;
    r.n_points = obs.t_days.len();
    let tr = truth(case, &obs)?;
    r.weakest_needed_snr = tr.weakest_needed_snr;
    r.needed_lines = tr.needed.clone();
    let data = obs.fit_data()?;
    let report =
        analysis::analyze(&data, &opts.analysis, &NoProgress).map_err(|e| e.to_string())?;
    r.single_period_rejected = report.single_period_rejected;
    r.verdict = Some(report.verdict);
    r.delta_bic = report.fit.delta_bic;
    r.notes = report.notes.clone();
    r.readings = report.readings_ranked.len();
    r.indistinguishable_readings = report.indistinguishable_readings;
    let res = 1.0 / data.span_days();
    if let (Some(mode), Some(top)) = (case.mode, report.fit.candidates.first()) {
        let f = [top.fit.freqs_cpd[0], top.fit.freqs_cpd[1]];
        r.f1_cpd = Some(f[0]);
        r.f2_cpd = Some(f[1]);
        let truth_cpd = [1.0 / case.p_phi_l_days, 1.0 / case.p_psi_days];
        let tol = [0, 1].map(|k| {
            LATTICE_TOL_SIGMAS * top.fit.sigma_freqs_cpd[k] + LATTICE_TOL_RESOLUTIONS * res
        });
        r.lattice_from_fit = lattice_match(f, tol, truth_cpd, mode);
        if let Some(l) = &report.lattice {
            // Errors of a combination: propagate the two (treated as independent, a bound).
            let tol_g = [0, 1].map(|k| {
                let b = l.basis[k];
                LATTICE_TOL_SIGMAS
                    * ((b[0] as f64 * top.fit.sigma_freqs_cpd[0]).abs()
                        + (b[1] as f64 * top.fit.sigma_freqs_cpd[1]).abs())
                    + LATTICE_TOL_RESOLUTIONS * res
            });
            r.lattice_from_terms = lattice_match(l.g_cpd, tol_g, truth_cpd, mode);
        }
        r.true_reading_rank = report
            .readings_ranked
            .iter()
            .position(|rr| {
                let rd = &rr.reading;
                rd.mode == mode
                    && rel(rd.p_phi_l_days, case.p_phi_l_days) < READING_REL_TOL
                    && rel(rd.p_psi_days, case.p_psi_days) < READING_REL_TOL
            })
            .map(|i| i + 1);
    }
    Ok(())
}

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

/// Run the harness: every case in parallel, results in case order.
pub fn run(
    opts: &RecoveryOptions,
    progress: &dyn Progress,
) -> Result<Vec<CaseResult>, RecoveryError> {
    if opts.cases == 0 {
        return Err(RecoveryError::InvalidOption {
            name: "cases",
            value: 0.0,
            reason: "must be at least 1",
        });
    }
    if !(0.0..=1.0).contains(&opts.control_fraction) {
        return Err(RecoveryError::InvalidOption {
            name: "control_fraction",
            value: opts.control_fraction,
            reason: "must be in [0, 1]",
        });
    }
    if opts.patterns.is_empty() {
        return Err(RecoveryError::InvalidOption {
            name: "patterns",
            value: 0.0,
            reason: "give at least one pattern",
        });
    }
    let [lo, hi] = opts.noise_mag;
    if !(lo.is_finite() && lo > 0.0 && hi >= lo && hi.is_finite()) {
        return Err(RecoveryError::InvalidOption {
            name: "noise_mag",
            value: lo,
            reason: "the range must be positive and ordered",
        });
    }
    progress.start(opts.cases as u64);
    Ok((0..opts.cases)
        .into_par_iter()
        .map(|i| {
            let r = run_case(opts, draw_case(opts, i));
            progress.advance(1);
            r
        })
        .collect())
}

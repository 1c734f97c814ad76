//! TOML scenarios (feature `scenario`): shape, spin state, geometry, scattering law, times; the
//! format is specified in `docs/SCENARIO.md`.
//!
//! # Two layers
//!
//! The file is read into flat tables ([`Scenario`]): the format is case-insensitive in its
//! values (`kind = "OBJ"`, `law = "Hapke"`), a `[scattering]` table without `law` is Hapke, and
//! keys of another alternative are ignored (`path` beside `kind = "ellipsoid"`), none of which a
//! serde-tagged enum reads. Each table then says which alternative it is as a serde-tagged enum
//! ([`ShapeSource`], [`SpinForm`], [`GeometryForm`], [`LawSpec`], [`TimesForm`]): the validated
//! form, with the errors of a missing or conflicting key, and the one the resolver builds from.
//!
//! Unknown keys, missing required keys and out-of-range values are errors that name the key.
//! Keys that the resolver writes for information (`facets`, `principal_*`, `centre_of_mass_km`,
//! `k2`, `periods_days`, `*_from_angles`) are accepted and ignored on input, so a resolved
//! scenario reads back and renders the same lightcurve. [`Scenario::resolve`] fills every default
//! and returns what is rendered, together with the resolved scenario (written back by the CLI as
//! `scenario.resolved.toml`).
//!
//! # No file I/O
//!
//! A scenario names files (a shape model, Horizons tables, a times CSV) relative to its own
//! folder. The library joins the paths and asks a [`Files`] for their text (and for the absolute
//! form written into the resolved scenario, which lands in another folder); the CLI implements it
//! with `std::fs`. Messages name the file, and the line where a line is at fault.

mod forms;
mod resolve;

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::dynamics::{DynamicsError, SpinState};
use crate::geometry::{Geometry, GeometryError};
use crate::progress::Progress;
use crate::rendering::{Lightcurve, RenderError, RenderPath, Scene, render};
use crate::scattering::{ScatteringError, ScatteringLaw};
use crate::shapes::{Mesh, ShapeError};

pub use forms::{GeometryForm, HapkePreset, LawSpec, ShapeSource, SpinForm, TimesForm};

/// The files a scenario names, read for the library (which does no file I/O).
pub trait Files {
    /// The text of `path` (already joined to the scenario's folder), or why it cannot be read.
    fn read_to_string(&self, path: &Path) -> Result<String, String>;
    /// An absolute form of `path`, for the resolved scenario (which is written into another
    /// folder); `path` itself if there is none.
    fn absolute(&self, path: &Path) -> PathBuf;
}

/// A scenario that cannot be read or resolved. Every message names the key (and the file and
/// line where a file is at fault), and is whole: no error here has a `source`, so a printed chain
/// says each thing once.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ScenarioError {
    /// Not TOML, or not the schema (an unknown or missing key, a wrong type): the TOML parser's
    /// message, with its line.
    #[error("{0}")]
    Parse(String),
    /// A required key is missing; `when` says when it is required.
    #[error("{key} is required {when}")]
    Missing { key: &'static str, when: String },
    /// A value out of its range: `reason` reads after the key (`must be ...`).
    #[error("{key} {reason}")]
    Invalid { key: String, reason: String },
    /// A name that is none of the allowed ones (`got` as written).
    #[error("{key} must be {expected}, got {got:?}")]
    UnknownName {
        key: &'static str,
        expected: &'static str,
        got: String,
    },
    /// The keys of a table do not make one of its alternatives.
    #[error("{table}: {message}")]
    Form {
        table: &'static str,
        message: String,
    },
    /// `spin.mode` beside a form that fixes the mode itself.
    #[error(
        "spin.mode applies to a state given by periods; omega_rad_per_day and (energy, momentum or m2e) determine the mode themselves"
    )]
    ModeNotApplicable,
    /// A file named by `key` cannot be read.
    #[error("{key}: cannot read {}: {error}", file.display())]
    Read {
        key: String,
        file: PathBuf,
        error: String,
    },
    /// A times file without usable content (`reason` reads after the file).
    #[error("times.file {}: {reason}", file.display())]
    TimesFile { file: PathBuf, reason: String },
    /// `times.column` names no column of the times file.
    #[error("times.column: {} has no column {column:?}", file.display())]
    NoColumn { file: PathBuf, column: String },
    /// A bad time on one line (1-based) of the times file.
    #[error("{}:{line}: time {what}", file.display())]
    BadTime {
        file: PathBuf,
        line: usize,
        what: String,
    },
    /// The values of `key` make no body or state.
    #[error("{key}: {error}")]
    Dynamics { key: String, error: DynamicsError },
    /// A shape that cannot be built or read (`key` names the key or the file).
    #[error("{key}: {error}")]
    Shape { key: String, error: ShapeError },
    /// A geometry that cannot be built, or a position table that cannot be read.
    #[error("{key}: {error}")]
    Geometry { key: String, error: GeometryError },
    /// Scattering parameters out of range.
    #[error("scattering: {0}")]
    Scattering(ScatteringError),
    /// The resolved scenario cannot be written as TOML.
    #[error("serialising the resolved scenario: {0}")]
    Serialize(String),
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    pub shape: ShapeSpec,
    pub spin: SpinSpec,
    pub geometry: GeometrySpec,
    #[serde(default)]
    pub scattering: ScatteringSpec,
    pub times: TimesSpec,
    #[serde(default)]
    pub render: RenderSpec,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShapeSpec {
    /// "ellipsoid", "obj" or "damit".
    pub kind: String,
    pub semi_axes_km: Option<[f64; 3]>,
    /// Tessellation resolution of an ellipsoid (see the shapes module).
    pub resolution: Option<usize>,
    /// Shape file for "obj" and "damit", relative to the scenario file.
    pub path: Option<PathBuf>,
    /// Filled in by the resolver for shape files: the rotation from the file's frame to the
    /// principal frame (rows), the centre of mass and the principal moments per unit mass.
    pub principal_rotation: Option<[[f64; 3]; 3]>,
    pub centre_of_mass_km: Option<[f64; 3]>,
    pub principal_moments_km2: Option<[f64; 3]>,
    pub facets: Option<usize>,
}

#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpinSpec {
    pub mode: Option<String>,
    pub p_phi_l_days: Option<f64>,
    pub p_psi_l_days: Option<f64>,
    pub p_phi_s_days: Option<f64>,
    pub p_psi_days: Option<f64>,
    pub omega_rad_per_day: Option<[f64; 3]>,
    pub energy_km2_per_day2: Option<f64>,
    pub momentum_km2_per_day: Option<f64>,
    pub m2e_km2: Option<f64>,
    /// Initial precession angle in the S-convention (rad), default 0.
    pub phi0_s_rad: Option<f64>,
    /// Filled in by the resolver: k^2 and the component periods (days).
    pub k2: Option<f64>,
    pub periods_days: Option<ResolvedPeriods>,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ResolvedPeriods {
    pub psi: f64,
    pub phi_l: f64,
    pub phi_s: f64,
    pub theta_l: f64,
    pub theta_s: f64,
}

#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GeometrySpec {
    /// Unit vectors (normalised here) from the body to the observer and the Sun, inertial frame.
    pub observer: Option<[f64; 3]>,
    pub sun: Option<[f64; 3]>,
    /// Or angles: between M and the line of sight, the phase angle, the Sun's position angle.
    pub aspect_deg: Option<f64>,
    pub phase_deg: Option<f64>,
    pub sun_position_angle_deg: Option<f64>,
    /// Written by the resolver for the angle form (informational, ignored on input).
    pub observer_from_angles: Option<[f64; 3]>,
    pub sun_from_angles: Option<[f64; 3]>,
    /// Or an apparition from JPL Horizons VECTORS files (paths relative to the scenario).
    pub ephemeris: Option<EphemerisSpec>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EphemerisSpec {
    pub body: PathBuf,
    pub observer: PathBuf,
    pub sun: PathBuf,
    /// JD (TDB) of t = 0.
    pub epoch_jd: f64,
    /// Ecliptic longitude and latitude of the angular momentum, degrees.
    pub m_lambda_deg: f64,
    pub m_beta_deg: f64,
    #[serde(default = "yes")]
    pub light_time: bool,
}

fn yes() -> bool {
    true
}

fn default_law() -> String {
    "hapke".into()
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScatteringSpec {
    /// "lambert", "lommel-seeliger" or "hapke" (the default, as for a missing table).
    #[serde(default = "default_law")]
    pub law: String,
    /// Hapke preset: "C-type" (default) or "S-type"; the fields below override it.
    pub preset: Option<String>,
    pub albedo: Option<f64>,
    pub w: Option<f64>,
    pub g: Option<f64>,
    pub h: Option<f64>,
    pub b0: Option<f64>,
    pub theta_bar_deg: Option<f64>,
}

impl Default for ScatteringSpec {
    fn default() -> Self {
        ScatteringSpec {
            law: default_law(),
            preset: None,
            albedo: None,
            w: None,
            g: None,
            h: None,
            b0: None,
            theta_bar_deg: None,
        }
    }
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimesSpec {
    /// Evenly spaced ("ideal") times: start, end (inclusive) and step.
    pub start_days: Option<f64>,
    pub end_days: Option<f64>,
    pub step_minutes: Option<f64>,
    /// Or arbitrary times: a CSV file (relative to the scenario) with a header and a time column
    /// (`time_days`, `t_days`, `time` or `t`, or the one named by `column`), in days on the
    /// scenario's time axis.
    pub file: Option<PathBuf>,
    pub column: Option<String>,
}

#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RenderSpec {
    /// "fast" (default) or "exact".
    pub path: Option<String>,
}

/// Everything needed to render.
#[derive(Debug, Clone)]
pub struct Resolved {
    pub mesh: Mesh,
    pub state: SpinState,
    pub geometry: Geometry,
    pub law: ScatteringLaw,
    pub times_days: Vec<f64>,
    pub path: RenderPath,
    /// The scenario with every default filled in.
    pub scenario: Scenario,
}

impl Scenario {
    /// Parse a scenario; errors carry the TOML line and the key.
    pub fn parse(text: &str) -> Result<Scenario, ScenarioError> {
        toml::from_str(text).map_err(|e| ScenarioError::Parse(e.to_string()))
    }

    /// The scenario as TOML.
    pub fn to_toml(&self) -> Result<String, ScenarioError> {
        toml::to_string_pretty(self).map_err(|e| ScenarioError::Serialize(e.to_string()))
    }

    /// Fill defaults, validate every value (naming its key) and build the scene. Paths in the
    /// scenario are relative to `base_dir`; `files` reads them.
    pub fn resolve(self, base_dir: &Path, files: &dyn Files) -> Result<Resolved, ScenarioError> {
        resolve::resolve(self, base_dir, files)
    }
}

/// Why a scenario gave no lightcurve: the scenario itself (read or resolved), or the rendering of
/// the scene it resolved to. Front ends say which, as `tumble simulate` does (`FILE: message`, or
/// `FILE: rendering` with the renderer's message as its cause).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RenderScenarioError {
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    #[error("rendering: {0}")]
    Render(#[from] RenderError),
}

/// A scenario read, resolved and rendered: the one route from a scenario to its lightcurve, taken
/// by every front end (`tumble simulate` and `tumble view`, the Python `simulate`), so that all of
/// them give the same numbers for the same scenario. Paths in the scenario are relative to
/// `base_dir` (the CLI: the scenario file's folder) and read through `files`.
pub fn render_scenario(
    scenario: Scenario,
    base_dir: &Path,
    files: &dyn Files,
    progress: &dyn Progress,
) -> Result<(Resolved, Lightcurve), RenderScenarioError> {
    let resolved = scenario.resolve(base_dir, files)?;
    let scene = Scene {
        mesh: &resolved.mesh,
        state: &resolved.state,
        geometry: &resolved.geometry,
        law: &resolved.law,
    };
    let lc = render(&scene, &resolved.times_days, resolved.path, progress)?;
    Ok((resolved, lc))
}

#[cfg(test)]
mod tests;

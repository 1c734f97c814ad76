//! TOML scenarios for `tumble simulate`: shape, spin state, geometry, scattering law, times.
//!
//! Unknown keys, missing required keys and out-of-range values are errors that name the key.
//! Keys that the resolver writes for information (`facets`, `principal_*`, `centre_of_mass_km`,
//! `k2`, `periods_days`, `*_from_angles`) are accepted and ignored on input, so a resolved
//! scenario reads back and renders the same lightcurve.
//! [`Scenario::resolve`] fills every default and returns what is rendered, together with the
//! resolved scenario (written back as `scenario.resolved.toml`).

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, anyhow, bail};
use serde::{Deserialize, Serialize};
use tumble::dynamics::{Body, Convention, Mode, SpinState};
use tumble::geometry::{EphemerisGeometry, Geometry, PositionTable};
use tumble::rendering::RenderPath;
use tumble::scattering::{HapkeParams, ScatteringError, ScatteringLaw};
use tumble::shapes::Mesh;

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

#[derive(Debug, Clone, Serialize, Deserialize)]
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
            law: "hapke".into(),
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
pub struct Resolved {
    pub mesh: Mesh,
    pub state: SpinState,
    pub geometry: Geometry,
    pub law: ScatteringLaw,
    pub times_days: Vec<f64>,
    pub path: RenderPath,
    pub scenario: Scenario,
}

fn positive(key: &str, v: f64) -> Result<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        bail!("{key} must be a positive number, got {v}")
    }
}

impl Scenario {
    /// Parse a scenario; errors carry the TOML line and the key.
    pub fn parse(text: &str, path: &Path) -> Result<Scenario> {
        toml::from_str(text).map_err(|e| anyhow!("{}: {e}", path.display()))
    }

    /// Fill defaults, validate every value (naming its key) and build the scene.
    pub fn resolve(mut self, base_dir: &Path) -> Result<Resolved> {
        // --- shape ---
        let (mesh, body) = match self.shape.kind.to_ascii_lowercase().as_str() {
            "ellipsoid" => {
                let axes = self
                    .shape
                    .semi_axes_km
                    .context("shape.semi_axes_km is required for kind = \"ellipsoid\"")?;
                for (k, a) in axes.iter().enumerate() {
                    positive(&format!("shape.semi_axes_km[{k}]"), *a)?;
                }
                let body = Body::from_semi_axes_km(axes).context("shape.semi_axes_km")?;
                let sorted = body.semi_axes_km().unwrap_or(axes);
                let resolution = self.shape.resolution.unwrap_or(32);
                if resolution == 0 {
                    bail!("shape.resolution must be at least 1");
                }
                self.shape.resolution = Some(resolution);
                self.shape.semi_axes_km = Some(sorted);
                // Long, intermediate, short semi-axes along body x, y, z = l, i, s.
                let mesh = Mesh::ellipsoid(sorted, resolution).context("shape")?;
                (mesh, body)
            }
            kind @ ("obj" | "damit") => {
                let rel = self
                    .shape
                    .path
                    .clone()
                    .with_context(|| format!("shape.path is required for kind = \"{kind}\""))?;
                let file = base_dir.join(&rel);
                // The resolved scenario is written elsewhere: keep an absolute path in it.
                self.shape.path = Some(absolute(&file));
                let text = std::fs::read_to_string(&file)
                    .with_context(|| format!("shape.path: cannot read {}", file.display()))?;
                let raw = if kind == "obj" {
                    Mesh::from_obj(&text)
                } else {
                    Mesh::from_damit(&text)
                }
                .with_context(|| format!("shape file {}", file.display()))?;
                let (mesh, frame) = raw.to_principal_frame();
                let body =
                    Body::from_moments_km2(frame.moments_km2).context("inertia of the shape")?;
                self.shape.principal_rotation = Some(frame.rotation);
                self.shape.centre_of_mass_km = Some(frame.centre_of_mass_km);
                self.shape.principal_moments_km2 = Some(frame.moments_km2);
                (mesh, body)
            }
            other => bail!("shape.kind must be \"ellipsoid\", \"obj\" or \"damit\", got {other:?}"),
        };
        self.shape.facets = Some(mesh.len());

        // --- spin ---
        let sp = &self.spin;
        let mode = || -> Result<Mode> {
            sp.mode
                .as_deref()
                .context("spin.mode is required with periods (\"LAM\" or \"SAM\")")?
                .parse::<Mode>()
                .context("spin.mode")
        };
        // Energy keys beside periods or a spin vector would be ignored: refuse them.
        let energy_keys = [
            ("energy_km2_per_day2", sp.energy_km2_per_day2.is_some()),
            ("momentum_km2_per_day", sp.momentum_km2_per_day.is_some()),
            ("m2e_km2", sp.m2e_km2.is_some()),
        ];
        let other_form = [
            ("p_phi_l_days", sp.p_phi_l_days.is_some()),
            ("p_psi_l_days", sp.p_psi_l_days.is_some()),
            ("p_phi_s_days", sp.p_phi_s_days.is_some()),
            ("p_psi_days", sp.p_psi_days.is_some()),
            ("omega_rad_per_day", sp.omega_rad_per_day.is_some()),
        ];
        if let (Some((e, _)), Some((o, _))) = (
            energy_keys.iter().find(|k| k.1),
            other_form.iter().find(|k| k.1),
        ) {
            bail!(
                "spin: {e} and {o} are two state forms; give one (periods, omega_rad_per_day, or energy_km2_per_day2 with momentum_km2_per_day or m2e_km2)"
            );
        }
        // P_psi is one period in both conventions: `p_psi_days` pairs with either P_phi
        // (`p_psi_l_days` is its name in the L pair, kept for older scenarios).
        let (psi_l, psi_s) = match (
            sp.p_phi_l_days.is_some(),
            sp.p_phi_s_days.is_some(),
            sp.p_psi_l_days,
            sp.p_psi_days,
        ) {
            (true, false, None, Some(p)) => (Some(p), None),
            (_, _, l, s) => (l, s),
        };
        let state = match (
            sp.p_phi_l_days,
            psi_l,
            sp.p_phi_s_days,
            psi_s,
            sp.omega_rad_per_day,
        ) {
            (Some(a), Some(b), None, None, None) => SpinState::from_periods_l(&body, mode()?, a, b)
                .context("spin (p_phi_l_days, p_psi_l_days)")?,
            (None, None, Some(a), Some(b), None) => SpinState::from_periods_s(&body, mode()?, a, b)
                .context("spin (p_phi_s_days, p_psi_days)")?,
            // A resolved scenario (it has k2) records the mode of every form: that is not a conflict.
            (None, None, None, None, w) if sp.mode.is_some() && sp.k2.is_none() => {
                let energy_complete = sp.energy_km2_per_day2.is_some()
                    && (sp.momentum_km2_per_day.is_some() || sp.m2e_km2.is_some());
                if w.is_none() && !energy_complete {
                    bail!(
                        "spin: mode is given but no complete state: the periods (p_phi_l_days or p_phi_s_days with p_psi_days), or, without mode, omega_rad_per_day or energy_km2_per_day2 with momentum_km2_per_day or m2e_km2{}",
                        if sp.energy_km2_per_day2.is_some() {
                            " (energy_km2_per_day2 alone is not a state: it needs momentum_km2_per_day or m2e_km2)"
                        } else {
                            ""
                        }
                    )
                }
                bail!(
                    "spin.mode applies to a state given by periods; omega_rad_per_day and (energy, momentum or m2e) determine the mode themselves"
                )
            }
            (None, None, None, None, Some(w)) => {
                SpinState::from_omega(&body, w).context("spin.omega_rad_per_day")?
            }
            (None, None, None, None, None) => {
                match (sp.energy_km2_per_day2, sp.momentum_km2_per_day, sp.m2e_km2) {
                    (Some(e), Some(m), None) => SpinState::from_energy_momentum(&body, e, m)
                        .context("spin (energy, momentum)")?,
                    (Some(e), None, Some(m2e)) => {
                        SpinState::from_m2e(&body, m2e, e).context("spin (energy, m2e)")?
                    }
                    _ => bail!(
                        "spin: give one state: mode with p_phi_l_days and p_psi_l_days, mode with p_phi_s_days and \
                     p_psi_days, omega_rad_per_day, or energy_km2_per_day2 with momentum_km2_per_day or m2e_km2"
                    ),
                }
            }
            _ => bail!(
                "spin: the period keys go in pairs (p_phi_l_days or p_phi_s_days with p_psi_days; p_psi_l_days is p_psi_days's older name in the L pair), and only one state form may be given"
            ),
        };
        let phi0 = self.spin.phi0_s_rad.unwrap_or(0.0);
        if !phi0.is_finite() {
            bail!("spin.phi0_s_rad must be finite");
        }
        let state = state.with_initial_phi(Convention::S, phi0);
        let p = state.periods();
        self.spin.mode = Some(state.mode().to_string());
        self.spin.phi0_s_rad = Some(phi0);
        self.spin.k2 = Some(state.k2());
        self.spin.periods_days = Some(ResolvedPeriods {
            psi: p.psi_days,
            phi_l: p.phi_l_days,
            phi_s: p.phi_s_days,
            theta_l: p.theta_l_days,
            theta_s: p.theta_s_days,
        });

        // --- geometry ---
        let g = &self.geometry;
        let geometry = match (g.observer, g.sun, g.aspect_deg, g.phase_deg, &g.ephemeris) {
            (Some(o), Some(s), None, None, None) => {
                Geometry::fixed(o, s).context("geometry.observer / geometry.sun")?
            }
            (None, None, Some(a), Some(ph), None) => {
                let pa = g.sun_position_angle_deg.unwrap_or(0.0);
                Geometry::from_angles(a.to_radians(), ph.to_radians(), pa.to_radians())
                    .context("geometry (aspect_deg, phase_deg, sun_position_angle_deg)")?
            }
            (None, None, None, None, Some(e)) => {
                for (name, v) in [
                    ("epoch_jd", e.epoch_jd),
                    ("m_lambda_deg", e.m_lambda_deg),
                    ("m_beta_deg", e.m_beta_deg),
                ] {
                    if !v.is_finite() {
                        bail!("geometry.ephemeris.{name} must be finite, got {v}");
                    }
                }
                if e.m_beta_deg.abs() > 90.0 {
                    bail!(
                        "geometry.ephemeris.m_beta_deg must be in [-90, 90], got {}",
                        e.m_beta_deg
                    );
                }
                let read = |p: &PathBuf, name: &str| -> Result<PositionTable> {
                    let file = base_dir.join(p);
                    let text = std::fs::read_to_string(&file).with_context(|| {
                        format!("geometry.ephemeris.{name}: cannot read {}", file.display())
                    })?;
                    PositionTable::from_horizons(&file.display().to_string(), &text)
                        .map_err(|e| anyhow!("geometry.ephemeris.{name}: {e}"))
                };
                Geometry::Ephemeris(Box::new(EphemerisGeometry {
                    body: read(&e.body, "body")?,
                    observer: read(&e.observer, "observer")?,
                    sun: read(&e.sun, "sun")?,
                    epoch_jd: e.epoch_jd,
                    m_lambda_rad: e.m_lambda_deg.to_radians(),
                    m_beta_rad: e.m_beta_deg.to_radians(),
                    light_time: e.light_time,
                }))
            }
            _ => bail!(
                "geometry: give observer and sun (unit vectors), or aspect_deg and phase_deg (and optionally \
                 sun_position_angle_deg), or an [geometry.ephemeris] table"
            ),
        };
        if let Some(e) = &mut self.geometry.ephemeris {
            for p in [&mut e.body, &mut e.observer, &mut e.sun] {
                *p = absolute(&base_dir.join(&*p));
            }
        }
        if let Geometry::Fixed { observer, sun } = &geometry {
            if self.geometry.aspect_deg.is_some() {
                self.geometry.sun_position_angle_deg =
                    Some(self.geometry.sun_position_angle_deg.unwrap_or(0.0));
                self.geometry.observer_from_angles = Some(*observer);
                self.geometry.sun_from_angles = Some(*sun);
            } else {
                self.geometry.observer = Some(*observer);
                self.geometry.sun = Some(*sun);
            }
        }

        // --- scattering ---
        let sc = &self.scattering;
        let law = match sc.law.to_ascii_lowercase().as_str() {
            "lambert" => ScatteringLaw::Lambert {
                albedo: sc.albedo.unwrap_or(1.0),
            },
            "lommel-seeliger" | "lommel_seeliger" => ScatteringLaw::LommelSeeliger {
                w: sc.w.unwrap_or(1.0),
            },
            "hapke" => {
                let given = sc.preset.as_deref().unwrap_or("C-type");
                let mut hp = match given.to_ascii_uppercase().as_str() {
                    "C-TYPE" | "C" => HapkeParams::c_type(),
                    "S-TYPE" | "S" => HapkeParams::s_type(),
                    // The value as written, not as compared.
                    _ => bail!(
                        "scattering.preset must be \"C-type\" or \"S-type\" (any case), got {given:?}"
                    ),
                };
                if let Some(v) = sc.w {
                    hp.w = v;
                }
                if let Some(v) = sc.g {
                    hp.g = v;
                }
                if let Some(v) = sc.h {
                    hp.h = v;
                }
                if let Some(v) = sc.b0 {
                    hp.b0 = v;
                }
                if let Some(v) = sc.theta_bar_deg {
                    hp.theta_bar_rad = v.to_radians();
                }
                self.scattering.preset = Some(sc.preset.clone().unwrap_or_else(|| "C-type".into()));
                self.scattering.w = Some(hp.w);
                self.scattering.g = Some(hp.g);
                self.scattering.h = Some(hp.h);
                self.scattering.b0 = Some(hp.b0);
                self.scattering.theta_bar_deg = Some(hp.theta_bar_rad.to_degrees());
                ScatteringLaw::Hapke(hp)
            }
            other => bail!(
                "scattering.law must be \"lambert\", \"lommel-seeliger\" or \"hapke\", got {other:?}"
            ),
        };
        law.validate().map_err(|e| match e {
            // The scenario gives this one in degrees: say so in its terms.
            ScatteringError::OutOfRange {
                name: "theta_bar_rad",
                value,
                ..
            } => anyhow!(
                "scattering.theta_bar_deg = {} is out of range: must be in [0, 90) deg",
                value.to_degrees()
            ),
            e => anyhow!("scattering: {e}"),
        })?;
        match &law {
            ScatteringLaw::Lambert { albedo } => self.scattering.albedo = Some(*albedo),
            ScatteringLaw::LommelSeeliger { w } => self.scattering.w = Some(*w),
            _ => {}
        }

        // --- times ---
        const MAX_TIMES: usize = 50_000_000;
        let t = &self.times;
        let times_days = match (&t.file, t.start_days, t.end_days, t.step_minutes) {
            (Some(rel), None, None, None) => {
                let file = base_dir.join(rel);
                let times = read_times(&file, t.column.as_deref())?;
                self.times.file = Some(absolute(&file));
                times
            }
            (None, start, end, step) => {
                let start = start.context("times.start_days is required (or times.file)")?;
                let end = end.context("times.end_days is required (or times.file)")?;
                let step = step.context("times.step_minutes is required (or times.file)")?;
                for (k, v) in [("times.start_days", start), ("times.end_days", end)] {
                    if !v.is_finite() {
                        bail!("{k} must be finite, got {v}");
                    }
                }
                positive("times.step_minutes", step)?;
                if end < start {
                    bail!("times.end_days ({end}) is before times.start_days ({start})");
                }
                let n = tumble::rendering::even_times_count(start, end, step / 1440.0)
                    .unwrap_or(usize::MAX);
                if n > MAX_TIMES {
                    bail!(
                        "times: {n} samples is more than {MAX_TIMES}; use a larger times.step_minutes"
                    );
                }
                tumble::rendering::even_times(start, end, step / 1440.0)
            }
            _ => bail!(
                "times: give start_days, end_days and step_minutes, or a file of times, not both"
            ),
        };
        if times_days.len() > MAX_TIMES {
            bail!(
                "times: {} samples is more than {MAX_TIMES}; use a larger times.step_minutes",
                times_days.len()
            );
        }

        // --- render ---
        let path = match self
            .render
            .path
            .as_deref()
            .unwrap_or("fast")
            .to_ascii_lowercase()
            .as_str()
        {
            "fast" => RenderPath::Fast,
            "exact" => RenderPath::Exact,
            other => bail!("render.path must be \"fast\" or \"exact\", got {other:?}"),
        };
        self.render.path = Some(if path == RenderPath::Fast {
            "fast".into()
        } else {
            "exact".into()
        });
        Ok(Resolved {
            mesh,
            state,
            geometry,
            law,
            times_days,
            path,
            scenario: self,
        })
    }

    /// The scenario as TOML.
    pub fn to_toml(&self) -> Result<String> {
        toml::to_string_pretty(self).context("serialising the resolved scenario")
    }
}

/// An absolute form of a path (for the resolved scenario, which is written into another folder).
fn absolute(p: &Path) -> PathBuf {
    std::fs::canonicalize(p)
        .unwrap_or_else(|_| std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf()))
}

/// Times (days) from a CSV file with a header; errors name the file and line.
fn read_times(file: &Path, column: Option<&str>) -> Result<Vec<f64>> {
    let text = std::fs::read_to_string(file)
        .with_context(|| format!("times.file: cannot read {}", file.display()))?;
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let (_, header) = lines
        .next()
        .with_context(|| format!("times.file {}: empty", file.display()))?;
    let names: Vec<String> = header
        .split(',')
        .map(|h| h.trim().to_ascii_lowercase())
        .collect();
    let col = match column {
        Some(c) => names
            .iter()
            .position(|n| *n == c.to_ascii_lowercase())
            .with_context(|| format!("times.column: {} has no column {c:?}", file.display()))?,
        None => ["time_days", "t_days", "time", "t"]
            .iter()
            .find_map(|w| names.iter().position(|n| n == w))
            .with_context(|| {
                format!(
                    "times.file {}: no time column (name it with times.column)",
                    file.display()
                )
            })?,
    };
    let mut out = Vec::new();
    for (idx, line) in lines {
        let raw = line.split(',').nth(col).map(str::trim).unwrap_or("");
        let v: f64 = raw.parse().map_err(|_| {
            anyhow!(
                "{}:{}: time {raw:?} is not a number",
                file.display(),
                idx + 1
            )
        })?;
        if !v.is_finite() {
            bail!("{}:{}: time {v} is not finite", file.display(), idx + 1);
        }
        out.push(v);
    }
    if out.is_empty() {
        bail!("times.file {}: no times", file.display());
    }
    Ok(out)
}

//! Which alternative each table of a scenario is: serde-tagged enums, each from its flat table
//! with the errors of a missing, conflicting or unknown key.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use super::{
    EphemerisSpec, GeometrySpec, ScatteringSpec, ScenarioError, ShapeSpec, SpinSpec, TimesSpec,
};
use crate::dynamics::{Body, Mode, SpinState};

/// Default tessellation resolution of an ellipsoid (8 n^2 facets).
pub(crate) const DEFAULT_RESOLUTION: usize = 32;

/// Where the shape comes from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum ShapeSource {
    /// A triaxial ellipsoid, semi-axes in any order (each positive), tessellated at `resolution`.
    Ellipsoid {
        semi_axes_km: [f64; 3],
        resolution: usize,
    },
    /// A Wavefront OBJ file (the path joined to the scenario's folder).
    Obj { path: PathBuf },
    /// A DAMIT shape file.
    Damit { path: PathBuf },
}

fn positive(key: String, v: f64) -> Result<f64, ScenarioError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(ScenarioError::Invalid {
            key,
            reason: format!("must be a positive number, got {v}"),
        })
    }
}

impl ShapeSpec {
    /// The shape's alternative (`kind`, any case), its file path as written.
    pub fn source(&self) -> Result<ShapeSource, ScenarioError> {
        match self.kind.to_ascii_lowercase().as_str() {
            "ellipsoid" => {
                let axes = self.semi_axes_km.ok_or_else(|| ScenarioError::Missing {
                    key: "shape.semi_axes_km",
                    when: "for kind = \"ellipsoid\"".into(),
                })?;
                for (k, a) in axes.iter().enumerate() {
                    positive(format!("shape.semi_axes_km[{k}]"), *a)?;
                }
                Ok(ShapeSource::Ellipsoid {
                    semi_axes_km: axes,
                    resolution: self.resolution.unwrap_or(DEFAULT_RESOLUTION),
                })
            }
            kind @ ("obj" | "damit") => {
                let path = self.path.clone().ok_or_else(|| ScenarioError::Missing {
                    key: "shape.path",
                    when: format!("for kind = \"{kind}\""),
                })?;
                Ok(if kind == "obj" {
                    ShapeSource::Obj { path }
                } else {
                    ShapeSource::Damit { path }
                })
            }
            other => Err(ScenarioError::UnknownName {
                key: "shape.kind",
                expected: "\"ellipsoid\", \"obj\" or \"damit\"",
                got: other.to_string(),
            }),
        }
    }
}

/// How the spin state is given.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "form", rename_all = "snake_case")]
pub enum SpinForm {
    /// The L-convention periods and the mode.
    PeriodsL {
        mode: Mode,
        p_phi_l_days: f64,
        p_psi_days: f64,
    },
    /// The S-convention periods and the mode.
    PeriodsS {
        mode: Mode,
        p_phi_s_days: f64,
        p_psi_days: f64,
    },
    /// The body angular velocity at t = 0 (it fixes the mode).
    Omega { omega_rad_per_day: [f64; 3] },
    /// Energy and angular momentum per unit mass.
    EnergyMomentum {
        energy_km2_per_day2: f64,
        momentum_km2_per_day: f64,
    },
    /// Energy per unit mass and M^2/2E.
    EnergyM2e {
        energy_km2_per_day2: f64,
        m2e_km2: f64,
    },
}

impl SpinForm {
    /// The state of `body` (before the initial precession angle is set).
    pub fn state(&self, body: &Body) -> Result<SpinState, ScenarioError> {
        let at = |key: &str| {
            let key = key.to_string();
            move |error| ScenarioError::Dynamics { key, error }
        };
        match *self {
            SpinForm::PeriodsL {
                mode,
                p_phi_l_days,
                p_psi_days,
            } => SpinState::from_periods_l(body, mode, p_phi_l_days, p_psi_days)
                .map_err(at("spin (p_phi_l_days, p_psi_l_days)")),
            SpinForm::PeriodsS {
                mode,
                p_phi_s_days,
                p_psi_days,
            } => SpinState::from_periods_s(body, mode, p_phi_s_days, p_psi_days)
                .map_err(at("spin (p_phi_s_days, p_psi_days)")),
            SpinForm::Omega { omega_rad_per_day } => {
                SpinState::from_omega(body, omega_rad_per_day).map_err(at("spin.omega_rad_per_day"))
            }
            SpinForm::EnergyMomentum {
                energy_km2_per_day2,
                momentum_km2_per_day,
            } => SpinState::from_energy_momentum(body, energy_km2_per_day2, momentum_km2_per_day)
                .map_err(at("spin (energy, momentum)")),
            SpinForm::EnergyM2e {
                energy_km2_per_day2,
                m2e_km2,
            } => SpinState::from_m2e(body, m2e_km2, energy_km2_per_day2)
                .map_err(at("spin (energy, m2e)")),
        }
    }
}

fn spin_form(message: String) -> ScenarioError {
    ScenarioError::Form {
        table: "spin",
        message,
    }
}

impl SpinSpec {
    /// The state's form: exactly one of the periods (with `mode`), `omega_rad_per_day`, or the
    /// energy with the momentum or M^2/2E.
    pub fn form(&self) -> Result<SpinForm, ScenarioError> {
        let sp = self;
        let mode = || -> Result<Mode, ScenarioError> {
            sp.mode
                .as_deref()
                .ok_or_else(|| ScenarioError::Missing {
                    key: "spin.mode",
                    when: "with periods (\"LAM\" or \"SAM\")".into(),
                })?
                .parse::<Mode>()
                .map_err(|error| ScenarioError::Dynamics {
                    key: "spin.mode".into(),
                    error,
                })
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
            return Err(spin_form(format!(
                "{e} and {o} are two state forms; give one (periods, omega_rad_per_day, or energy_km2_per_day2 with momentum_km2_per_day or m2e_km2)"
            )));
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
        match (
            sp.p_phi_l_days,
            psi_l,
            sp.p_phi_s_days,
            psi_s,
            sp.omega_rad_per_day,
        ) {
            (Some(a), Some(b), None, None, None) => Ok(SpinForm::PeriodsL {
                mode: mode()?,
                p_phi_l_days: a,
                p_psi_days: b,
            }),
            (None, None, Some(a), Some(b), None) => Ok(SpinForm::PeriodsS {
                mode: mode()?,
                p_phi_s_days: a,
                p_psi_days: b,
            }),
            // A resolved scenario (it has k2) records the mode of every form: that is not a conflict.
            (None, None, None, None, w) if sp.mode.is_some() && sp.k2.is_none() => {
                let energy_complete = sp.energy_km2_per_day2.is_some()
                    && (sp.momentum_km2_per_day.is_some() || sp.m2e_km2.is_some());
                if w.is_none() && !energy_complete {
                    return Err(spin_form(format!(
                        "mode is given but no complete state: the periods (p_phi_l_days or p_phi_s_days with p_psi_days), or, without mode, omega_rad_per_day or energy_km2_per_day2 with momentum_km2_per_day or m2e_km2{}",
                        if sp.energy_km2_per_day2.is_some() {
                            " (energy_km2_per_day2 alone is not a state: it needs momentum_km2_per_day or m2e_km2)"
                        } else {
                            ""
                        }
                    )));
                }
                Err(ScenarioError::ModeNotApplicable)
            }
            (None, None, None, None, Some(w)) => Ok(SpinForm::Omega {
                omega_rad_per_day: w,
            }),
            (None, None, None, None, None) => {
                match (sp.energy_km2_per_day2, sp.momentum_km2_per_day, sp.m2e_km2) {
                    (Some(e), Some(m), None) => Ok(SpinForm::EnergyMomentum {
                        energy_km2_per_day2: e,
                        momentum_km2_per_day: m,
                    }),
                    (Some(e), None, Some(m2e)) => Ok(SpinForm::EnergyM2e {
                        energy_km2_per_day2: e,
                        m2e_km2: m2e,
                    }),
                    _ => Err(spin_form(
                        "give one state: mode with p_phi_l_days and p_psi_l_days, mode with p_phi_s_days and \
                     p_psi_days, omega_rad_per_day, or energy_km2_per_day2 with momentum_km2_per_day or m2e_km2"
                            .into(),
                    )),
                }
            }
            _ => Err(spin_form(
                "the period keys go in pairs (p_phi_l_days or p_phi_s_days with p_psi_days; p_psi_l_days is p_psi_days's older name in the L pair), and only one state form may be given".into(),
            )),
        }
    }
}

/// How the observing geometry is given.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "form", rename_all = "snake_case")]
pub enum GeometryForm {
    /// Fixed directions to the observer and the Sun (normalised when built).
    Vectors { observer: [f64; 3], sun: [f64; 3] },
    /// Fixed, by angles (degrees; the Sun's position angle defaults to 0).
    Angles {
        aspect_deg: f64,
        phase_deg: f64,
        sun_position_angle_deg: f64,
    },
    /// An apparition from Horizons tables (paths as written); its angles checked.
    Ephemeris(EphemerisSpec),
}

impl GeometrySpec {
    /// The geometry's form: the two vectors, the angles, or an ephemeris.
    pub fn form(&self) -> Result<GeometryForm, ScenarioError> {
        let g = self;
        match (g.observer, g.sun, g.aspect_deg, g.phase_deg, &g.ephemeris) {
            (Some(observer), Some(sun), None, None, None) => {
                Ok(GeometryForm::Vectors { observer, sun })
            }
            (None, None, Some(aspect_deg), Some(phase_deg), None) => Ok(GeometryForm::Angles {
                aspect_deg,
                phase_deg,
                sun_position_angle_deg: g.sun_position_angle_deg.unwrap_or(0.0),
            }),
            (None, None, None, None, Some(e)) => {
                for (name, v) in [
                    ("epoch_jd", e.epoch_jd),
                    ("m_lambda_deg", e.m_lambda_deg),
                    ("m_beta_deg", e.m_beta_deg),
                ] {
                    if !v.is_finite() {
                        return Err(ScenarioError::Invalid {
                            key: format!("geometry.ephemeris.{name}"),
                            reason: format!("must be finite, got {v}"),
                        });
                    }
                }
                if e.m_beta_deg.abs() > 90.0 {
                    return Err(ScenarioError::Invalid {
                        key: "geometry.ephemeris.m_beta_deg".into(),
                        reason: format!("must be in [-90, 90], got {}", e.m_beta_deg),
                    });
                }
                Ok(GeometryForm::Ephemeris(e.clone()))
            }
            _ => Err(ScenarioError::Form {
                table: "geometry",
                message: "give observer and sun (unit vectors), or aspect_deg and phase_deg (and optionally \
                 sun_position_angle_deg), or an [geometry.ephemeris] table"
                    .into(),
            }),
        }
    }
}

/// A Hapke preset.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum HapkePreset {
    #[serde(rename = "C-type")]
    CType,
    #[serde(rename = "S-type")]
    SType,
}

/// The scattering law with the parameters given (a Hapke law's unset ones from its preset).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "law", rename_all = "kebab-case")]
pub enum LawSpec {
    Lambert {
        albedo: f64,
    },
    LommelSeeliger {
        w: f64,
    },
    Hapke {
        preset: HapkePreset,
        w: Option<f64>,
        g: Option<f64>,
        h: Option<f64>,
        b0: Option<f64>,
        theta_bar_deg: Option<f64>,
    },
}

impl ScatteringSpec {
    /// The law (`law` and `preset` in any case; Lambert's albedo and Lommel-Seeliger's w default
    /// to 1, the preset to C-type).
    pub fn law_spec(&self) -> Result<LawSpec, ScenarioError> {
        let sc = self;
        match sc.law.to_ascii_lowercase().as_str() {
            "lambert" => Ok(LawSpec::Lambert {
                albedo: sc.albedo.unwrap_or(1.0),
            }),
            "lommel-seeliger" | "lommel_seeliger" => Ok(LawSpec::LommelSeeliger {
                w: sc.w.unwrap_or(1.0),
            }),
            "hapke" => {
                let given = sc.preset.as_deref().unwrap_or("C-type");
                let preset = match given.to_ascii_uppercase().as_str() {
                    "C-TYPE" | "C" => HapkePreset::CType,
                    "S-TYPE" | "S" => HapkePreset::SType,
                    // The value as written, not as compared.
                    _ => {
                        return Err(ScenarioError::UnknownName {
                            key: "scattering.preset",
                            expected: "\"C-type\" or \"S-type\" (any case)",
                            got: given.to_string(),
                        });
                    }
                };
                Ok(LawSpec::Hapke {
                    preset,
                    w: sc.w,
                    g: sc.g,
                    h: sc.h,
                    b0: sc.b0,
                    theta_bar_deg: sc.theta_bar_deg,
                })
            }
            other => Err(ScenarioError::UnknownName {
                key: "scattering.law",
                expected: "\"lambert\", \"lommel-seeliger\" or \"hapke\"",
                got: other.to_string(),
            }),
        }
    }
}

/// The times to render at.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "form", rename_all = "snake_case")]
pub enum TimesForm {
    /// Evenly spaced, the end inclusive; finite, the step positive, the end not before the start.
    Even {
        start_days: f64,
        end_days: f64,
        step_minutes: f64,
    },
    /// From a CSV file (the path as written) and its time column.
    File {
        file: PathBuf,
        column: Option<String>,
    },
}

impl TimesSpec {
    /// The times' form.
    pub fn form(&self) -> Result<TimesForm, ScenarioError> {
        let t = self;
        match (&t.file, t.start_days, t.end_days, t.step_minutes) {
            (Some(file), None, None, None) => Ok(TimesForm::File {
                file: file.clone(),
                column: t.column.clone(),
            }),
            (None, start, end, step) => {
                let required = |key, v: Option<f64>| {
                    v.ok_or_else(|| ScenarioError::Missing {
                        key,
                        when: "(or times.file)".into(),
                    })
                };
                let start = required("times.start_days", start)?;
                let end = required("times.end_days", end)?;
                let step = required("times.step_minutes", step)?;
                for (k, v) in [("times.start_days", start), ("times.end_days", end)] {
                    if !v.is_finite() {
                        return Err(ScenarioError::Invalid {
                            key: k.into(),
                            reason: format!("must be finite, got {v}"),
                        });
                    }
                }
                positive("times.step_minutes".into(), step)?;
                if end < start {
                    return Err(ScenarioError::Invalid {
                        key: "times.end_days".into(),
                        reason: format!("({end}) is before times.start_days ({start})"),
                    });
                }
                Ok(TimesForm::Even {
                    start_days: start,
                    end_days: end,
                    step_minutes: step,
                })
            }
            _ => Err(ScenarioError::Form {
                table: "times",
                message: "give start_days, end_days and step_minutes, or a file of times, not both"
                    .into(),
            }),
        }
    }
}

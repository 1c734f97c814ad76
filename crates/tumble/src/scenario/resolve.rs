//! From a scenario's tables to what is rendered: each table's form (see `forms`), then the
//! object built from it, in the order shape, spin, geometry, scattering, times, render; the
//! scenario is completed on the way with every default and the informational keys.

use std::path::Path;

use super::forms::{GeometryForm, HapkePreset, LawSpec, ShapeSource, TimesForm};
use super::{Files, Resolved, ResolvedPeriods, Scenario, ScenarioError};
use crate::dynamics::{Body, Convention};
use crate::geometry::{EphemerisGeometry, Geometry, PositionTable};
use crate::rendering::{RenderPath, even_times, even_times_count};
use crate::scattering::{HapkeParams, ScatteringError, ScatteringLaw};
use crate::shapes::Mesh;

/// Most times a scenario may render (a larger count is almost surely a step given in the wrong
/// unit, and would exhaust memory).
const MAX_TIMES: usize = 50_000_000;

pub(super) fn resolve(
    mut sc: Scenario,
    base_dir: &Path,
    files: &dyn Files,
) -> Result<Resolved, ScenarioError> {
    // --- shape ---
    let source = sc.shape.source()?;
    let obj = matches!(source, ShapeSource::Obj { .. });
    let (mesh, body) = match source {
        ShapeSource::Ellipsoid {
            semi_axes_km: axes,
            resolution,
        } => {
            let body = Body::from_semi_axes_km(axes).map_err(|error| ScenarioError::Dynamics {
                key: "shape.semi_axes_km".into(),
                error,
            })?;
            let sorted = body.semi_axes_km().unwrap_or(axes);
            if resolution == 0 {
                return Err(ScenarioError::Invalid {
                    key: "shape.resolution".into(),
                    reason: "must be at least 1".into(),
                });
            }
            sc.shape.resolution = Some(resolution);
            sc.shape.semi_axes_km = Some(sorted);
            // Long, intermediate, short semi-axes along body x, y, z = l, i, s.
            let mesh =
                Mesh::ellipsoid(sorted, resolution).map_err(|error| ScenarioError::Shape {
                    key: "shape".into(),
                    error,
                })?;
            (mesh, body)
        }
        ShapeSource::Obj { path: rel } | ShapeSource::Damit { path: rel } => {
            let file = base_dir.join(rel);
            // The resolved scenario is written elsewhere: keep an absolute path in it.
            sc.shape.path = Some(files.absolute(&file));
            let text = files
                .read_to_string(&file)
                .map_err(|error| ScenarioError::Read {
                    key: "shape.path".into(),
                    file: file.clone(),
                    error,
                })?;
            let raw = if obj {
                Mesh::from_obj(&text)
            } else {
                Mesh::from_damit(&text)
            }
            .map_err(|error| ScenarioError::Shape {
                key: format!("shape file {}", file.display()),
                error,
            })?;
            let (mesh, frame) = raw.to_principal_frame();
            let body = Body::from_moments_km2(frame.moments_km2).map_err(|error| {
                ScenarioError::Dynamics {
                    key: "inertia of the shape".into(),
                    error,
                }
            })?;
            sc.shape.principal_rotation = Some(frame.rotation);
            sc.shape.centre_of_mass_km = Some(frame.centre_of_mass_km);
            sc.shape.principal_moments_km2 = Some(frame.moments_km2);
            (mesh, body)
        }
    };
    sc.shape.facets = Some(mesh.len());

    // --- spin ---
    let state = sc.spin.form()?.state(&body)?;
    let phi0 = sc.spin.phi0_s_rad.unwrap_or(0.0);
    if !phi0.is_finite() {
        return Err(ScenarioError::Invalid {
            key: "spin.phi0_s_rad".into(),
            reason: "must be finite".into(),
        });
    }
    let state = state.with_initial_phi(Convention::S, phi0);
    let p = state.periods();
    sc.spin.mode = Some(state.mode().to_string());
    sc.spin.phi0_s_rad = Some(phi0);
    sc.spin.k2 = Some(state.k2());
    sc.spin.periods_days = Some(ResolvedPeriods {
        psi: p.psi_days,
        phi_l: p.phi_l_days,
        phi_s: p.phi_s_days,
        theta_l: p.theta_l_days,
        theta_s: p.theta_s_days,
    });

    // --- geometry ---
    let geometry = match sc.geometry.form()? {
        GeometryForm::Vectors { observer, sun } => {
            Geometry::fixed(observer, sun).map_err(|error| ScenarioError::Geometry {
                key: "geometry.observer / geometry.sun".into(),
                error,
            })?
        }
        GeometryForm::Angles {
            aspect_deg,
            phase_deg,
            sun_position_angle_deg,
        } => Geometry::from_angles(
            aspect_deg.to_radians(),
            phase_deg.to_radians(),
            sun_position_angle_deg.to_radians(),
        )
        .map_err(|error| ScenarioError::Geometry {
            key: "geometry (aspect_deg, phase_deg, sun_position_angle_deg)".into(),
            error,
        })?,
        GeometryForm::Ephemeris(e) => {
            let read = |p: &Path, name: &str| -> Result<PositionTable, ScenarioError> {
                let key = format!("geometry.ephemeris.{name}");
                let file = base_dir.join(p);
                let text = files
                    .read_to_string(&file)
                    .map_err(|error| ScenarioError::Read {
                        key: key.clone(),
                        file: file.clone(),
                        error,
                    })?;
                PositionTable::from_horizons(&file.display().to_string(), &text)
                    .map_err(|error| ScenarioError::Geometry { key, error })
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
    };
    if let Some(e) = &mut sc.geometry.ephemeris {
        for p in [&mut e.body, &mut e.observer, &mut e.sun] {
            *p = files.absolute(&base_dir.join(&*p));
        }
    }
    if let Geometry::Fixed { observer, sun } = &geometry {
        if sc.geometry.aspect_deg.is_some() {
            sc.geometry.sun_position_angle_deg =
                Some(sc.geometry.sun_position_angle_deg.unwrap_or(0.0));
            sc.geometry.observer_from_angles = Some(*observer);
            sc.geometry.sun_from_angles = Some(*sun);
        } else {
            sc.geometry.observer = Some(*observer);
            sc.geometry.sun = Some(*sun);
        }
    }

    // --- scattering ---
    let law = match sc.scattering.law_spec()? {
        LawSpec::Lambert { albedo } => ScatteringLaw::Lambert { albedo },
        LawSpec::LommelSeeliger { w } => ScatteringLaw::LommelSeeliger { w },
        LawSpec::Hapke {
            preset,
            w,
            g,
            h,
            b0,
            theta_bar_deg,
        } => {
            let mut hp = match preset {
                HapkePreset::CType => HapkeParams::c_type(),
                HapkePreset::SType => HapkeParams::s_type(),
            };
            if let Some(v) = w {
                hp.w = v;
            }
            if let Some(v) = g {
                hp.g = v;
            }
            if let Some(v) = h {
                hp.h = v;
            }
            if let Some(v) = b0 {
                hp.b0 = v;
            }
            if let Some(v) = theta_bar_deg {
                hp.theta_bar_rad = v.to_radians();
            }
            let s = &mut sc.scattering;
            // The preset as written (its spelling is kept).
            s.preset = Some(s.preset.clone().unwrap_or_else(|| "C-type".into()));
            s.w = Some(hp.w);
            s.g = Some(hp.g);
            s.h = Some(hp.h);
            s.b0 = Some(hp.b0);
            s.theta_bar_deg = Some(hp.theta_bar_rad.to_degrees());
            ScatteringLaw::Hapke(hp)
        }
    };
    law.validate().map_err(|e| match e {
        // The scenario gives this one in degrees: say so in its terms.
        ScatteringError::OutOfRange {
            name: "theta_bar_rad",
            value,
            ..
        } => ScenarioError::Invalid {
            key: "scattering.theta_bar_deg".into(),
            reason: format!(
                "= {} is out of range: must be in [0, 90) deg",
                value.to_degrees()
            ),
        },
        e => ScenarioError::Scattering(e),
    })?;
    match &law {
        ScatteringLaw::Lambert { albedo } => sc.scattering.albedo = Some(*albedo),
        ScatteringLaw::LommelSeeliger { w } => sc.scattering.w = Some(*w),
        _ => {}
    }

    // --- times ---
    let too_many = |n: usize| ScenarioError::Form {
        table: "times",
        message: format!("{n} samples is more than {MAX_TIMES}; use a larger times.step_minutes"),
    };
    let times_days = match sc.times.form()? {
        TimesForm::File { file: rel, column } => {
            let file = base_dir.join(rel);
            let text = files
                .read_to_string(&file)
                .map_err(|error| ScenarioError::Read {
                    key: "times.file".into(),
                    file: file.clone(),
                    error,
                })?;
            let times = parse_times(&file, &text, column.as_deref())?;
            sc.times.file = Some(files.absolute(&file));
            times
        }
        TimesForm::Even {
            start_days,
            end_days,
            step_minutes,
        } => {
            let step_days = step_minutes / 1440.0;
            let n = even_times_count(start_days, end_days, step_days).unwrap_or(usize::MAX);
            if n > MAX_TIMES {
                return Err(too_many(n));
            }
            even_times(start_days, end_days, step_days)
        }
    };
    if times_days.len() > MAX_TIMES {
        return Err(too_many(times_days.len()));
    }

    // --- render ---
    let given = sc.render.path.as_deref().unwrap_or("fast");
    let path = match given.to_ascii_lowercase().as_str() {
        "fast" => RenderPath::Fast,
        "exact" => RenderPath::Exact,
        other => {
            return Err(ScenarioError::UnknownName {
                key: "render.path",
                expected: "\"fast\" or \"exact\"",
                got: other.to_string(),
            });
        }
    };
    sc.render.path = Some(if path == RenderPath::Fast {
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
        scenario: sc,
    })
}

/// Times (days) from the text of a CSV file with a header (`#` lines and blank lines skipped);
/// errors name the file and line.
fn parse_times(file: &Path, text: &str, column: Option<&str>) -> Result<Vec<f64>, ScenarioError> {
    let times_file = |reason: &str| ScenarioError::TimesFile {
        file: file.to_path_buf(),
        reason: reason.into(),
    };
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let (_, header) = lines.next().ok_or_else(|| times_file("empty"))?;
    let names: Vec<String> = header
        .split(',')
        .map(|h| h.trim().to_ascii_lowercase())
        .collect();
    let col = match column {
        Some(c) => names
            .iter()
            .position(|n| *n == c.to_ascii_lowercase())
            .ok_or_else(|| ScenarioError::NoColumn {
                file: file.to_path_buf(),
                column: c.to_string(),
            })?,
        None => ["time_days", "t_days", "time", "t"]
            .iter()
            .find_map(|w| names.iter().position(|n| n == w))
            .ok_or_else(|| times_file("no time column (name it with times.column)"))?,
    };
    let mut out = Vec::new();
    for (idx, line) in lines {
        let bad = |what: String| ScenarioError::BadTime {
            file: file.to_path_buf(),
            line: idx + 1,
            what,
        };
        let raw = line.split(',').nth(col).map(str::trim).unwrap_or("");
        let v: f64 = raw
            .parse()
            .map_err(|_| bad(format!("{raw:?} is not a number")))?;
        if !v.is_finite() {
            return Err(bad(format!("{v} is not finite")));
        }
        out.push(v);
    }
    if out.is_empty() {
        return Err(times_file("no times"));
    }
    Ok(out)
}

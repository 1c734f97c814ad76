//! Seeds given as text: a `MODE:P1[,P2]` value in hours ([`parse_seed_hours`]) and the ranked
//! readings of a `tumble analyze` summary, handed over as JSON text
//! ([`seeds_from_summary_json`]). A seed's shape and geometry are generic starting values: the
//! search's grid and random starts cover them.

use serde::Deserialize;

use super::report::HOURS_PER_DAY;
use super::{RotationModel, Seed};
use crate::dynamics::Mode;

/// Why a seed's text was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SeedTextError {
    #[error("expected MODE:P_PHI_L,P_PSI in hours (LAM or SAM) or PA:P")]
    SeedHoursFormat,
    #[error("the periods must be positive")]
    NonPositivePeriod,
    #[error("not a summary of `tumble analyze`: {0}")]
    NotSummary(String),
    #[error("no readings_ranked list (is it the summary.json of `tumble analyze`?)")]
    NoReadings,
    #[error("readings_ranked[{index}].{field} is missing")]
    MissingField { index: usize, field: &'static str },
    #[error("readings_ranked[{index}].mode is {found:?}, not LAM or SAM")]
    UnknownMode { index: usize, found: Option<String> },
    #[error("readings_ranked is empty")]
    NoSeeds,
}

/// A `MODE:P_PHI_L,P_PSI` value in hours (`LAM` or `SAM`, any case), or `PA:P` for a
/// principal-axis rotator, as a seed with a generic shape and geometry.
pub fn parse_seed_hours(text: &str) -> Result<Seed, SeedTextError> {
    let bad = SeedTextError::SeedHoursFormat;
    let (mode, periods) = text.split_once(':').ok_or(bad.clone())?;
    let p: Vec<f64> = periods
        .split(',')
        .map(|v| v.trim().parse::<f64>().map_err(|_| bad.clone()))
        .collect::<Result<_, _>>()?;
    if p.iter().any(|v| !(v.is_finite() && *v > 0.0)) {
        return Err(SeedTextError::NonPositivePeriod);
    }
    let model = match (mode.trim().to_ascii_uppercase().as_str(), p.len()) {
        ("LAM", 2) => RotationModel::Tumbler(Mode::Lam),
        ("SAM", 2) => RotationModel::Tumbler(Mode::Sam),
        ("PA", 1) => RotationModel::PrincipalAxis,
        _ => return Err(bad),
    };
    Ok(Seed {
        model,
        p_phi_l_days: p[0] / HOURS_PER_DAY,
        p_psi_days: p.get(1).map_or(f64::NAN, |v| v / HOURS_PER_DAY),
        b_over_a: 0.6,
        c_over_a: 0.35,
        aspect_deg: 60.0,
        sun_position_angle_deg: 90.0,
    })
}

/// The part of an analyze summary the seeds need (other fields are ignored).
#[derive(Deserialize)]
struct SummaryIn {
    readings_ranked: Option<Vec<ReadingIn>>,
}

/// A ranked reading: its mode and periods; `null` or absent fields are `None`.
#[derive(Deserialize)]
struct ReadingIn {
    mode: Option<String>,
    p_phi_l_days: Option<f64>,
    p_psi_days: Option<f64>,
    model: Option<ModelIn>,
}

/// The shape and geometry the analysis's ranking found for a reading.
#[derive(Deserialize)]
struct ModelIn {
    b_over_a: Option<f64>,
    c_over_a: Option<f64>,
    aspect_deg: Option<f64>,
    sun_position_angle_deg: Option<f64>,
}

/// The first `max` ranked readings of a `tumble analyze` summary (`summary.json`, as text) as
/// seeds, each with the shape and geometry its ranking found (generic values where it has none).
pub fn seeds_from_summary_json(text: &str, max: usize) -> Result<Vec<Seed>, SeedTextError> {
    let summary: SummaryIn =
        serde_json::from_str(text).map_err(|e| SeedTextError::NotSummary(e.to_string()))?;
    let list = summary.readings_ranked.ok_or(SeedTextError::NoReadings)?;
    let mut out = Vec::new();
    for (index, r) in list.iter().take(max).enumerate() {
        let field = |v: Option<f64>, field| v.ok_or(SeedTextError::MissingField { index, field });
        let model = match r.mode.as_deref() {
            Some("LAM") => RotationModel::Tumbler(Mode::Lam),
            Some("SAM") => RotationModel::Tumbler(Mode::Sam),
            other => {
                return Err(SeedTextError::UnknownMode {
                    index,
                    found: other.map(str::to_string),
                });
            }
        };
        let m = r.model.as_ref();
        let or = |get: fn(&ModelIn) -> Option<f64>, d: f64| m.and_then(get).unwrap_or(d);
        out.push(Seed {
            model,
            p_phi_l_days: field(r.p_phi_l_days, "p_phi_l_days")?,
            p_psi_days: field(r.p_psi_days, "p_psi_days")?,
            b_over_a: or(|m| m.b_over_a, 0.7),
            c_over_a: or(|m| m.c_over_a, 0.45),
            aspect_deg: or(|m| m.aspect_deg, 60.0),
            sun_position_angle_deg: or(|m| m.sun_position_angle_deg, 0.0),
        });
    }
    if out.is_empty() {
        return Err(SeedTextError::NoSeeds);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seed_hours_are_read_in_hours() {
        let s = parse_seed_hours("sam: 8.9, 45.8").unwrap();
        assert_eq!(s.model, RotationModel::Tumbler(Mode::Sam));
        assert_eq!(s.p_phi_l_days, 8.9 / 24.0);
        assert_eq!(s.p_psi_days, 45.8 / 24.0);
        let pa = parse_seed_hours("PA:6").unwrap();
        assert_eq!(pa.model, RotationModel::PrincipalAxis);
        assert_eq!(pa.p_phi_l_days, 0.25);
        assert!(pa.p_psi_days.is_nan());
        for bad in ["LAM:8.9", "PA:1,2", "XAM:1,2", "8.9,45.8", "LAM:a,b"] {
            assert_eq!(
                parse_seed_hours(bad),
                Err(SeedTextError::SeedHoursFormat),
                "{bad}"
            );
        }
        assert_eq!(
            parse_seed_hours("LAM:-1,2"),
            Err(SeedTextError::NonPositivePeriod)
        );
    }

    #[test]
    fn summary_readings_become_seeds() {
        let text = r#"{"verdict": "tumbling", "readings_ranked": [
            {"mode": "LAM", "p_phi_l_days": 0.5, "p_psi_days": 2.0,
             "model": {"b_over_a": 0.8, "c_over_a": null, "aspect_deg": 40.0}},
            {"mode": "SAM", "p_phi_l_days": 0.25, "p_psi_days": 1.5, "model": null},
            {"mode": "XYZ"}]}"#;
        let s = seeds_from_summary_json(text, 2).unwrap();
        assert_eq!(s.len(), 2);
        assert_eq!(s[0].model, RotationModel::Tumbler(Mode::Lam));
        assert_eq!(
            (
                s[0].b_over_a,
                s[0].c_over_a,
                s[0].aspect_deg,
                s[0].sun_position_angle_deg
            ),
            (0.8, 0.45, 40.0, 0.0)
        );
        assert_eq!((s[1].p_phi_l_days, s[1].p_psi_days), (0.25, 1.5));
        assert_eq!((s[1].b_over_a, s[1].aspect_deg), (0.7, 60.0));
        assert_eq!(
            seeds_from_summary_json(text, 3).unwrap_err(),
            SeedTextError::UnknownMode {
                index: 2,
                found: Some("XYZ".into())
            }
        );
        let missing = r#"{"readings_ranked": [{"mode": "LAM", "p_phi_l_days": 0.5}]}"#;
        assert_eq!(
            seeds_from_summary_json(missing, 5).unwrap_err(),
            SeedTextError::MissingField {
                index: 0,
                field: "p_psi_days"
            }
        );
        assert_eq!(
            seeds_from_summary_json("{}", 5).unwrap_err(),
            SeedTextError::NoReadings
        );
        assert_eq!(
            seeds_from_summary_json(r#"{"readings_ranked": []}"#, 5).unwrap_err(),
            SeedTextError::NoSeeds
        );
        assert!(matches!(
            seeds_from_summary_json("not json", 5),
            Err(SeedTextError::NotSummary(_))
        ));
    }
}

//! The inversion as a report: the schema of `tumble invert`'s `solutions.json`, built from an
//! [`Inversion`] by [`InversionReport::new`].
//!
//! Periods are reported in hours (`*_hours`, `P[h] = 24 P[d]`), everything else in the units of
//! the library (degrees, radians, days). A value the model does not define (the `P_psi` of a
//! principal-axis rotator, ecliptic angles without an ephemeris, a singular covariance) is
//! `None`, written as JSON `null`.
//!
//! Field order: the schema was first written through `serde_json::Value` maps, which sort their
//! keys, so every struct here lists its fields alphabetically; the files keep their bytes (a test
//! checks the order against a sorted map).

use serde::Serialize;

use super::{
    Inversion, InversionData, MODEL_CHOICE_DELTA_BIC, ModelVerdict, PeriodProfiles, ProfilePoint,
    RotationModel, Seed, Solution,
};
use crate::analysis::Verdict;

/// Hours per day: the reports' periods are in hours.
pub const HOURS_PER_DAY: f64 = 24.0;

fn hours(days: Option<f64>) -> Option<f64> {
    days.map(|d| d * HOURS_PER_DAY)
}

/// `None` for a value the model leaves undefined (`NaN`).
fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

/// A pole as `(aspect, Sun position angle)`, deg ([`Solution::equivalent_poles_deg`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PoleAnglesReport {
    pub aspect_deg: f64,
    pub sun_position_angle_deg: f64,
}

/// A pole as ecliptic `(lambda, beta)`, deg ([`Solution::equivalent_poles_ecliptic_deg`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct EclipticPoleReport {
    pub beta_deg: f64,
    pub lambda_deg: f64,
}

/// One point of a period's chi^2 profile.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ProfilePointReport {
    pub delta_chi2: f64,
    pub period_hours: f64,
}

/// The chi^2 profiles of a solution's periods ([`PeriodProfiles`]), in hours.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ProfilesReport {
    pub interval_p_phi_l_hours: Option<[f64; 2]>,
    pub interval_p_psi_hours: Option<[f64; 2]>,
    pub p_phi_l: Vec<ProfilePointReport>,
    pub p_psi: Vec<ProfilePointReport>,
}

impl From<&PeriodProfiles> for ProfilesReport {
    fn from(p: &PeriodProfiles) -> Self {
        let pts = |v: &[ProfilePoint]| {
            v.iter()
                .map(|q| ProfilePointReport {
                    delta_chi2: q.delta_chi2,
                    period_hours: q.period_days * HOURS_PER_DAY,
                })
                .collect()
        };
        let interval =
            |i: Option<(f64, f64)>| i.map(|(a, b)| [a * HOURS_PER_DAY, b * HOURS_PER_DAY]);
        ProfilesReport {
            interval_p_phi_l_hours: interval(p.interval_p_phi_l_days),
            interval_p_psi_hours: interval(p.interval_p_psi_days),
            p_phi_l: pts(&p.p_phi_l),
            p_psi: pts(&p.p_psi),
        }
    }
}

/// One solution ([`Solution`]): periods in hours, angles in degrees.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SolutionReport {
    pub aspect_deg: f64,
    pub b_over_a: f64,
    /// Ecliptic latitude of `M` (an ephemeris fit only).
    pub beta_deg: Option<f64>,
    pub bic: f64,
    pub c_over_a: f64,
    pub chi2: f64,
    pub delta_chi2: f64,
    pub equivalent_poles_deg: Vec<PoleAnglesReport>,
    pub equivalent_poles_ecliptic_deg: Vec<EclipticPoleReport>,
    pub lambda_deg: Option<f64>,
    /// `LAM`, `SAM` or `PA`.
    pub mode: &'static str,
    pub n_parameters: usize,
    pub p_phi_l_hours: f64,
    pub p_phi_s_hours: Option<f64>,
    /// `None` for a principal-axis rotator.
    pub p_psi_hours: Option<f64>,
    pub phase_deg: f64,
    pub phi0_l_rad: f64,
    pub profiles: Option<ProfilesReport>,
    pub rank: usize,
    pub reduced_chi2: f64,
    /// The seed the minimum came from: the given seeds are counted first, then the restart's.
    pub seed_index: usize,
    pub sigma_aspect_deg: Option<f64>,
    pub sigma_b_over_a: Option<f64>,
    pub sigma_beta_deg: Option<f64>,
    pub sigma_c_over_a: Option<f64>,
    pub sigma_lambda_deg: Option<f64>,
    pub sigma_p_phi_l_hours: Option<f64>,
    pub sigma_p_phi_s_hours: Option<f64>,
    pub sigma_p_psi_hours: Option<f64>,
    pub sigma_sun_position_angle_deg: Option<f64>,
    pub sun_position_angle_deg: f64,
    pub t0_days: f64,
}

impl From<&Solution> for SolutionReport {
    fn from(s: &Solution) -> Self {
        let p = &s.params;
        let tumbler = matches!(p.model, RotationModel::Tumbler(_));
        SolutionReport {
            aspect_deg: p.aspect_deg,
            b_over_a: p.b_over_a,
            beta_deg: finite(p.beta_deg),
            bic: s.bic,
            c_over_a: p.c_over_a,
            chi2: s.chi2,
            delta_chi2: s.delta_chi2,
            equivalent_poles_deg: s
                .equivalent_poles_deg
                .iter()
                .map(|&(aspect_deg, sun_position_angle_deg)| PoleAnglesReport {
                    aspect_deg,
                    sun_position_angle_deg,
                })
                .collect(),
            equivalent_poles_ecliptic_deg: s
                .equivalent_poles_ecliptic_deg
                .iter()
                .map(|&(lambda_deg, beta_deg)| EclipticPoleReport {
                    beta_deg,
                    lambda_deg,
                })
                .collect(),
            lambda_deg: finite(p.lambda_deg),
            mode: p.model.name(),
            n_parameters: s.n_parameters,
            p_phi_l_hours: p.p_phi_l_days * HOURS_PER_DAY,
            p_phi_s_hours: hours(s.p_phi_s_days),
            p_psi_hours: tumbler.then_some(p.p_psi_days * HOURS_PER_DAY),
            phase_deg: p.phase_deg,
            phi0_l_rad: p.phi0_rad,
            profiles: s.profiles.as_ref().map(ProfilesReport::from),
            rank: s.rank,
            reduced_chi2: s.reduced_chi2,
            seed_index: s.seed_index,
            sigma_aspect_deg: s.sigma_aspect_deg,
            sigma_b_over_a: s.sigma_b_over_a,
            sigma_beta_deg: s.sigma_beta_deg,
            sigma_c_over_a: s.sigma_c_over_a,
            sigma_lambda_deg: s.sigma_lambda_deg,
            sigma_p_phi_l_hours: hours(s.sigma_p_phi_l_days),
            sigma_p_phi_s_hours: hours(s.sigma_p_phi_s_days),
            sigma_p_psi_hours: hours(s.sigma_p_psi_days),
            sigma_sun_position_angle_deg: s.sigma_sun_position_angle_deg,
            sun_position_angle_deg: p.sun_position_angle_deg,
            t0_days: p.t0_days,
        }
    }
}

/// A seed's model and periods.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SeedReport {
    pub mode: &'static str,
    pub p_phi_l_hours: f64,
    /// `None` for a principal-axis seed.
    pub p_psi_hours: Option<f64>,
}

impl From<&Seed> for SeedReport {
    fn from(s: &Seed) -> Self {
        SeedReport {
            mode: s.model.name(),
            p_phi_l_hours: s.p_phi_l_days * HOURS_PER_DAY,
            p_psi_hours: finite(s.p_psi_days * HOURS_PER_DAY),
        }
    }
}

/// The whole inversion: the data's size, the seeds, the solutions, the model choice and the
/// search's cost (`elapsed_s` and `model_points_per_s` are the only fields that depend on the
/// machine).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct InversionReport {
    /// The blind analysis's verdict, when the analysis ran (not with seeds from a summary).
    pub analysis_verdict: Option<Verdict>,
    pub best_principal_axis: Option<SolutionReport>,
    pub chi2_threshold: f64,
    pub elapsed_s: f64,
    pub facet_model_evaluations_estimate: usize,
    pub local_fits: usize,
    /// The model in words: shape, scattering law, geometry.
    pub model: String,
    pub model_evaluations_estimate: usize,
    /// Model points evaluated per second (the estimate of evaluations times the points).
    pub model_points_per_s: f64,
    pub model_verdict: ModelVerdict,
    pub points: usize,
    pub restart_seeds: Vec<SeedReport>,
    pub seed_list: Vec<SeedReport>,
    /// The number of seeds searched (before any restart).
    pub seeds: usize,
    pub solutions: Vec<SolutionReport>,
    pub starts_evaluated: usize,
    pub tumbler_minus_principal_axis_bic: Option<f64>,
    /// The model choice in words ([`Inversion::verdict_text`]).
    pub verdict: String,
    pub zero_points: usize,
}

impl InversionReport {
    /// The report of `inv`, the search of `data` from `seeds`; `law_description` names the
    /// scattering law (e.g. "Lommel-Seeliger (closed form)") and `elapsed_s` is the search's
    /// wall time.
    pub fn new(
        inv: &Inversion,
        data: &InversionData,
        seeds: &[Seed],
        analysis_verdict: Option<Verdict>,
        law_description: &str,
        elapsed_s: f64,
    ) -> Self {
        InversionReport {
            analysis_verdict,
            best_principal_axis: inv.best_principal_axis.as_ref().map(SolutionReport::from),
            chi2_threshold: inv.chi2_threshold,
            elapsed_s,
            facet_model_evaluations_estimate: inv.facet_model_evaluations_estimate,
            local_fits: inv.local_fits,
            model: format!(
                "uniform triaxial ellipsoid, {law_description}, {}",
                if data.has_ephemeris() {
                    "geometry from the ephemeris (pole as ecliptic lambda, beta)"
                } else {
                    "fixed geometry"
                }
            ),
            model_evaluations_estimate: inv.model_evaluations_estimate,
            model_points_per_s: inv.model_evaluations_estimate as f64 * data.len() as f64
                / elapsed_s,
            model_verdict: inv.verdict(),
            points: data.len(),
            restart_seeds: inv.restart_seeds.iter().map(SeedReport::from).collect(),
            seed_list: seeds.iter().map(SeedReport::from).collect(),
            seeds: seeds.len(),
            solutions: inv.solutions.iter().map(SolutionReport::from).collect(),
            starts_evaluated: inv.starts_evaluated,
            tumbler_minus_principal_axis_bic: inv.tumbler_minus_principal_axis_bic,
            verdict: inv.verdict_text(),
            zero_points: data.n_zero_points(),
        }
    }
}

impl Inversion {
    /// [`Inversion::verdict`] in words, with the BIC difference.
    pub fn verdict_text(&self) -> String {
        match (self.verdict(), self.tumbler_minus_principal_axis_bic) {
            (ModelVerdict::Tumbler, Some(d)) => format!(
                "a tumbler is preferred to a principal-axis rotator (BIC lower by {:.1})",
                -d
            ),
            (ModelVerdict::PrincipalAxis, Some(d)) => format!(
                "a principal-axis rotator is preferred to any tumbler found (BIC lower by {d:.1})"
            ),
            (_, Some(d)) => format!(
                "the data do not tell a tumbler from a principal-axis rotator (BIC difference \
                 {d:.1}, within {MODEL_CHOICE_DELTA_BIC}): the simpler principal-axis model stands"
            ),
            (_, None) if self.best_principal_axis.is_some() => {
                "only principal-axis seeds: a principal-axis solution".into()
            }
            (_, None) => "no principal-axis seed: tumbler solutions only".into(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A report whose every optional part is present, so that every struct is written.
    fn full_report() -> InversionReport {
        let solution = SolutionReport {
            aspect_deg: 60.0,
            b_over_a: 0.7,
            beta_deg: Some(20.0),
            bic: 110.0,
            c_over_a: 0.5,
            chi2: 100.0,
            delta_chi2: 0.0,
            equivalent_poles_deg: vec![PoleAnglesReport {
                aspect_deg: 60.0,
                sun_position_angle_deg: 10.0,
            }],
            equivalent_poles_ecliptic_deg: vec![EclipticPoleReport {
                beta_deg: 20.0,
                lambda_deg: 30.0,
            }],
            lambda_deg: Some(30.0),
            mode: "SAM",
            n_parameters: 9,
            p_phi_l_hours: 8.9,
            p_phi_s_hours: Some(7.0),
            p_psi_hours: Some(45.8),
            phase_deg: 20.0,
            phi0_l_rad: 1.0,
            profiles: Some(ProfilesReport {
                interval_p_phi_l_hours: Some([8.8, 9.0]),
                interval_p_psi_hours: Some([45.0, 46.0]),
                p_phi_l: vec![ProfilePointReport {
                    delta_chi2: 1.0,
                    period_hours: 8.8,
                }],
                p_psi: vec![ProfilePointReport {
                    delta_chi2: 2.0,
                    period_hours: 45.0,
                }],
            }),
            rank: 1,
            reduced_chi2: 1.1,
            seed_index: 0,
            sigma_aspect_deg: Some(1.0),
            sigma_b_over_a: Some(0.01),
            sigma_beta_deg: Some(2.0),
            sigma_c_over_a: Some(0.02),
            sigma_lambda_deg: Some(3.0),
            sigma_p_phi_l_hours: Some(0.001),
            sigma_p_phi_s_hours: Some(0.002),
            sigma_p_psi_hours: Some(0.003),
            sigma_sun_position_angle_deg: Some(4.0),
            sun_position_angle_deg: 10.0,
            t0_days: 0.5,
        };
        let seed = SeedReport {
            mode: "LAM",
            p_phi_l_hours: 9.0,
            p_psi_hours: Some(40.0),
        };
        InversionReport {
            analysis_verdict: Some(Verdict::Tumbling),
            best_principal_axis: Some(solution.clone()),
            chi2_threshold: 120.0,
            elapsed_s: 1.0,
            facet_model_evaluations_estimate: 0,
            local_fits: 3,
            model: "uniform triaxial ellipsoid".into(),
            model_evaluations_estimate: 1000,
            model_points_per_s: 1e6,
            model_verdict: ModelVerdict::Tumbler,
            points: 100,
            restart_seeds: vec![seed],
            seed_list: vec![seed],
            seeds: 1,
            solutions: vec![solution],
            starts_evaluated: 50,
            tumbler_minus_principal_axis_bic: Some(-20.0),
            verdict: "a tumbler".into(),
            zero_points: 1,
        }
    }

    /// The derived order is the sorted order of a `serde_json` map at every level, as the
    /// schema's first (map-built) files had it: writing the struct and writing its map give the
    /// same bytes.
    #[test]
    fn fields_are_written_in_sorted_order() {
        let r = full_report();
        let direct = serde_json::to_string_pretty(&r).unwrap();
        let sorted = serde_json::to_string_pretty(&serde_json::to_value(&r).unwrap()).unwrap();
        assert_eq!(direct, sorted);
    }

    /// Undefined values are written as `null` (the schema's missing values).
    #[test]
    fn undefined_values_are_null() {
        let seed = Seed {
            model: RotationModel::PrincipalAxis,
            p_phi_l_days: 0.25,
            p_psi_days: f64::NAN,
            b_over_a: 0.7,
            c_over_a: 0.5,
            aspect_deg: 60.0,
            sun_position_angle_deg: 0.0,
        };
        let s = serde_json::to_string(&SeedReport::from(&seed)).unwrap();
        assert_eq!(s, r#"{"mode":"PA","p_phi_l_hours":6.0,"p_psi_hours":null}"#);
    }
}

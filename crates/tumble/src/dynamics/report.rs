//! A spin state as front ends write it: the schema of `tumble spin --json` ([`SpinReport`]) and of
//! each state of `tumble table1 --json` ([`StateReport`], which `crate::paper` labels with its
//! cases).
//!
//! Everything is per unit mass, in the units of the library, named in the keys: moments in km^2,
//! `E/mu` in km^2/day^2, `M/mu` in km^2/day, periods and times in days, rates in 1/day. The
//! dimensionless numbers keep bare names: `k2` is the parameter m = k^2 of the Jacobi elliptic
//! functions of the motion (the project writes them with m = k^2, as `crate::elliptic` does),
//! `k2_complement` is `1 - k^2`, `x` the state variable of `docs/CONVENTIONS.md` (0 at
//! principal-axis rotation, -> 1 at the separatrix) and `branch_sign` +1 or -1.
//!
//! Field order: the schema was first written through `serde_json::Value` maps, which sort their
//! keys, so the structs list their fields alphabetically; front ends write them through a `Value`
//! as well, which also sorts [`SpinReport`]'s flattened state and the keys of
//! [`PeriodBounds`], so the output keeps that order.

use std::f64::consts::TAU;
use std::fmt;

use serde::Serialize;

use super::{DynamicsError, Mode, PeriodBounds, SpinState};

/// Below this x (the amplitude of the nutation, 0 at the principal axis) a state is reported as
/// principal-axis rotation: x is computed from `M^2/2E` and the moments with a few ulps of error.
pub const PRINCIPAL_AXIS_X_MAX: f64 = 1e-12;

/// A principal axis a body can spin about alone (rotation about the intermediate axis is the
/// separatrix, not a state).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum PrincipalAxis {
    Long,
    Short,
}

impl fmt::Display for PrincipalAxis {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            PrincipalAxis::Long => "long",
            PrincipalAxis::Short => "short",
        })
    }
}

/// Rotation about one principal axis: not tumbling.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PrincipalAxisRotation {
    pub axis: PrincipalAxis,
    /// `2 pi I / M`, days.
    pub period_days: f64,
}

impl PrincipalAxisRotation {
    /// The rotation of a state with `x <= PRINCIPAL_AXIS_X_MAX` (about the long axis in LAM, the
    /// short axis in SAM); `None` for a tumbler.
    pub fn of(state: &SpinState) -> Option<PrincipalAxisRotation> {
        if state.x() > PRINCIPAL_AXIS_X_MAX {
            return None;
        }
        let [l, _, s] = state.body().moments_km2();
        let (axis, inertia) = match state.mode() {
            Mode::Lam => (PrincipalAxis::Long, l),
            Mode::Sam => (PrincipalAxis::Short, s),
        };
        Some(PrincipalAxisRotation {
            axis,
            period_days: TAU * inertia / state.momentum_km2_per_day(),
        })
    }
}

/// Principal moments per unit mass, km^2 (the key `inertia_km2` carries the unit).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct InertiaReport {
    pub i: f64,
    pub l: f64,
    pub s: f64,
}

/// The component periods in both conventions, days (the key `periods_days` carries the unit).
/// `P_psi` is the same in both (eq 9) and written twice.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PeriodsReport {
    pub phi_l: f64,
    pub phi_s: f64,
    pub psi_l: f64,
    pub psi_s: f64,
    pub theta_l: f64,
    pub theta_s: f64,
}

/// A spin state: the values of the [`SpinState`] accessors of the same names, the body's moments,
/// the component periods and the Appendix-A bounds at the state's angular momentum.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StateReport {
    pub bounds_at_this_momentum: PeriodBounds,
    pub branch_sign: f64,
    pub energy_km2_per_day2: f64,
    pub inertia_km2: InertiaReport,
    /// The parameter m = k^2.
    pub k2: f64,
    /// `1 - k^2`, without cancellation.
    pub k2_complement: f64,
    pub m2e_km2: f64,
    pub mode: Mode,
    pub momentum_km2_per_day: f64,
    pub periods_days: PeriodsReport,
    pub taudot_per_day: f64,
    pub time_offset_days: f64,
    pub x: f64,
}

impl StateReport {
    /// The report of a state.
    pub fn new(state: &SpinState) -> StateReport {
        let [l, i, s] = state.body().moments_km2();
        let p = state.periods();
        StateReport {
            bounds_at_this_momentum: state.bounds(),
            branch_sign: state.branch_sign(),
            energy_km2_per_day2: state.energy_km2_per_day2(),
            inertia_km2: InertiaReport { i, l, s },
            k2: state.k2(),
            k2_complement: state.k2_complement(),
            m2e_km2: state.m2e_km2(),
            mode: state.mode(),
            momentum_km2_per_day: state.momentum_km2_per_day(),
            periods_days: PeriodsReport {
                phi_l: p.phi_l_days,
                phi_s: p.phi_s_days,
                psi_l: p.psi_days,
                psi_s: p.psi_days,
                theta_l: p.theta_l_days,
                theta_s: p.theta_s_days,
            },
            taudot_per_day: state.taudot_per_day(),
            time_offset_days: state.time_offset_days(),
            x: state.x(),
        }
    }
}

/// The state of the other mode with the same periods, or why there is none (written as
/// `{"error": ...}`).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum OtherModeReport {
    State(Box<StateReport>),
    Error { error: String },
}

/// A state with what a reader asks next: whether it is principal-axis rotation, and whether the
/// same component periods are also met in the other mode (only asked of a tumbler).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SpinReport {
    /// The other mode's state or error, when asked for.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub other_mode: Option<OtherModeReport>,
    /// Whether the other mode has a state with these periods; `None` at principal-axis rotation.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub other_mode_admissible: Option<bool>,
    /// `None` (written as `null`) for a tumbler.
    pub principal_axis: Option<PrincipalAxisRotation>,
    #[serde(flatten)]
    pub state: StateReport,
}

impl SpinReport {
    /// The report of `state`, with `other`, the solution of its periods in the other mode
    /// ([`super::PeriodSolutions::get`]); `with_other` includes that state itself (or its error),
    /// not only whether it exists.
    pub fn new(
        state: &SpinState,
        other: &Result<SpinState, DynamicsError>,
        with_other: bool,
    ) -> SpinReport {
        let principal_axis = PrincipalAxisRotation::of(state);
        let tumbling = principal_axis.is_none();
        SpinReport {
            other_mode: (tumbling && with_other).then(|| match other {
                Ok(o) => OtherModeReport::State(Box::new(StateReport::new(o))),
                Err(e) => OtherModeReport::Error {
                    error: e.to_string(),
                },
            }),
            other_mode_admissible: tumbling.then_some(other.is_ok()),
            principal_axis,
            state: StateReport::new(state),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::{Body, solve_periods_l};
    use serde_json::Value;

    fn lam() -> SpinState {
        let body = Body::from_semi_axes_km([6.0, 5.0, 3.0]).unwrap();
        SpinState::from_periods_l(&body, Mode::Lam, 0.171, 0.493).unwrap()
    }

    fn keys(v: &Value) -> Vec<&str> {
        v.as_object().unwrap().keys().map(String::as_str).collect()
    }

    /// Every number is the accessor's (`to_value` converts without a text round trip, so the
    /// comparisons are exact), under the key with its unit.
    #[test]
    fn a_state_report_carries_the_accessors_values_under_keys_with_units() {
        let st = lam();
        let v = serde_json::to_value(StateReport::new(&st)).unwrap();
        assert_eq!(
            keys(&v),
            [
                "bounds_at_this_momentum",
                "branch_sign",
                "energy_km2_per_day2",
                "inertia_km2",
                "k2",
                "k2_complement",
                "m2e_km2",
                "mode",
                "momentum_km2_per_day",
                "periods_days",
                "taudot_per_day",
                "time_offset_days",
                "x"
            ]
        );
        let num = |key: &str| v[key].as_f64().unwrap();
        assert_eq!(num("energy_km2_per_day2"), st.energy_km2_per_day2());
        assert_eq!(num("momentum_km2_per_day"), st.momentum_km2_per_day());
        assert_eq!(num("m2e_km2"), st.m2e_km2());
        assert_eq!(num("k2"), st.k2());
        assert_eq!(num("k2_complement"), st.k2_complement());
        assert_eq!(num("x"), st.x());
        assert_eq!(num("taudot_per_day"), st.taudot_per_day());
        assert_eq!(num("time_offset_days"), st.time_offset_days());
        assert_eq!(num("branch_sign"), 1.0);
        assert_eq!(v["mode"], "LAM");
        // (b^2 + c^2)/5 etc.
        let inertia = &v["inertia_km2"];
        assert_eq!(keys(inertia), ["i", "l", "s"]);
        let [l, i, s] = st.body().moments_km2();
        assert_eq!(
            [&inertia["l"], &inertia["i"], &inertia["s"]].map(|x| x.as_f64().unwrap()),
            [l, i, s]
        );
        assert!((l - 6.8).abs() < 1e-12 && (i - 9.0).abs() < 1e-12 && (s - 12.2).abs() < 1e-12);
        let p = st.periods();
        let pv = &v["periods_days"];
        assert_eq!(pv["phi_l"].as_f64(), Some(p.phi_l_days));
        assert_eq!(pv["phi_s"].as_f64(), Some(p.phi_s_days));
        assert_eq!(pv["psi_l"], pv["psi_s"]);
        assert_eq!(pv["psi_l"].as_f64(), Some(p.psi_days));
        assert_eq!(pv["theta_l"].as_f64(), Some(p.theta_l_days));
        assert_eq!(pv["theta_s"].as_f64(), Some(p.theta_s_days));
        let b = &v["bounds_at_this_momentum"];
        assert_eq!(b["mode"], "LAM");
        assert_eq!(
            b["momentum_km2_per_day"].as_f64(),
            Some(st.momentum_km2_per_day())
        );
        assert_eq!(b["psi_min_days"].as_f64(), Some(st.bounds().psi_min_days));
    }

    #[test]
    fn a_tumbler_says_whether_the_other_mode_meets_its_periods() {
        let st = lam();
        let p = st.periods();
        let sols = solve_periods_l(st.body(), p.phi_l_days, p.psi_days);
        let other = sols.get(Mode::Sam);
        let v = serde_json::to_value(SpinReport::new(&st, other, false)).unwrap();
        assert!(v["principal_axis"].is_null(), "{v}");
        assert_eq!(v["other_mode_admissible"], other.is_ok());
        assert!(v.get("other_mode").is_none(), "{v}");
        // The state's own keys are flattened beside these.
        assert_eq!(
            v["energy_km2_per_day2"].as_f64(),
            Some(st.energy_km2_per_day2())
        );
        let v = serde_json::to_value(SpinReport::new(&st, other, true)).unwrap();
        match other {
            Ok(o) => {
                assert_eq!(v["other_mode"]["mode"], "SAM");
                assert_eq!(v["other_mode"]["m2e_km2"].as_f64(), Some(o.m2e_km2()));
                assert!(v["other_mode"].get("principal_axis").is_none(), "{v}");
            }
            Err(e) => assert_eq!(v["other_mode"]["error"], e.to_string()),
        }
        // An error is written as its message.
        let e = DynamicsError::UnknownMode("x".into());
        let v = serde_json::to_value(SpinReport::new(&st, &Err(e.clone()), true)).unwrap();
        assert_eq!(v["other_mode_admissible"], false);
        assert_eq!(
            v["other_mode"],
            serde_json::json!({ "error": e.to_string() })
        );
    }

    /// 30 rad/day about the long or the short axis: period 2 pi / 30 d, and no other mode.
    #[test]
    fn principal_axis_rotation_is_named_with_its_period() {
        let body = Body::from_semi_axes_km([6.0, 5.0, 3.0]).unwrap();
        for (omega, axis, mode) in [
            ([30.0, 0.0, 0.0], PrincipalAxis::Long, Mode::Lam),
            ([0.0, 0.0, -30.0], PrincipalAxis::Short, Mode::Sam),
        ] {
            let st = SpinState::from_omega(&body, omega).unwrap();
            assert_eq!(st.mode(), mode);
            let pa = PrincipalAxisRotation::of(&st).unwrap();
            assert_eq!(pa.axis, axis);
            assert!((pa.period_days - TAU / 30.0).abs() < 1e-14, "{pa:?}");
            let other = Err(DynamicsError::UnknownMode("x".into()));
            let v = serde_json::to_value(SpinReport::new(&st, &other, true)).unwrap();
            assert_eq!(v["principal_axis"]["axis"], axis.to_string());
            assert_eq!(keys(&v["principal_axis"]), ["axis", "period_days"]);
            assert!(v.get("other_mode_admissible").is_none(), "{v}");
            assert!(v.get("other_mode").is_none(), "{v}");
        }
        let st = SpinState::from_omega(&body, [30.0, 0.01, 0.0]).unwrap();
        assert_eq!(PrincipalAxisRotation::of(&st), None);
    }
}

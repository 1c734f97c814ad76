//! Readings of two fitted base frequencies (`tumble::interpretation`), each checked against an
//! independent route: the paper's Table-1 states and their own sampled Euler angles, the bounds of
//! `ratio_bound` evaluated directly at random and at grid shapes, and the selection rule worked out
//! by hand.

use std::f64::consts::{PI, TAU};
use std::time::Instant;

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;
use tumble::dynamics::{Body, Convention, DynamicsError, Mode, SpinState, ratio_bound};
use tumble::interpretation::{
    AxisRatioRange, Base, InterpretError, InterpretOptions, MAX_GRID_POINTS, Reading, ShapeSource,
    interpret, interpret_bases,
};
use tumble::signatures::ellipsoid_forbids;

/// Eq (10) and the period identities in the dynamics are closed forms evaluated to a few ulp
/// (tests/dynamics_properties.rs holds them to 1e-12).
const PERIOD_REL_TOL: f64 = 1e-12;

/// The solved x and k^2 against the true state's. Both states come from the same bisection on
/// periods that differ only by the rounding of `1/(1/P)` (an ulp or two), which moves the ratio by
/// ~1e-16 relative; with `d ln(ratio)/d x` of order 1 for the Table-1 states that is ~1e-15 in x
/// (observed: at most 1.3e-15 in x and k^2). 1e-12 leaves the bisection's last-bit choice and the
/// periods recomputed from the solved state (which the module checks only to 1e-9) a wide margin.
const STATE_TOL: f64 = 1e-12;

/// Samples of theta per P_psi. theta is smooth with period P_psi or P_psi/2 and amplitude at most
/// 90 deg; near an extreme it is `theta_ext - |theta''| dt^2/2`, and for a component at 2/P_psi
/// `|theta''| <= A (4 pi/P_psi)^2`, so a grid of step `P_psi/N` misses the extreme by at most
/// `2 pi^2 A / N^2` = 1.1e-4 deg for A = 90 deg and N = 4096.
const THETA_SAMPLES: usize = 4096;
/// See [`THETA_SAMPLES`]: 1e-3 deg is ten times the sampling bound. (Observed: 4e-14 deg, since a
/// state solved from periods starts at `tau = 0` and N divisible by 4 samples the extremes of sn,
/// cn, dn exactly; the bound does not rely on that.)
const THETA_TOL_DEG: f64 = 1e-3;

/// Grid of the brute-force comparison (small, so that grid and continuum differ visibly).
const BRUTE_GRID: usize = 9;
/// Random shapes per reading in the brute-force comparison.
const RANDOM_SHAPES: usize = 400;

/// The paper's Table 1 states, L-convention periods (days).
const TABLE1: [(&str, Mode, [f64; 3], f64, f64); 4] = [
    ("LAM 6x5x3", Mode::Lam, [6.0, 5.0, 3.0], 0.171, 0.493),
    ("LAM 6x3.5x3", Mode::Lam, [6.0, 3.5, 3.0], 0.317, 0.377),
    ("SAM 6x5x3", Mode::Sam, [6.0, 5.0, 3.0], 0.317, 0.692),
    ("SAM 6x3.5x3", Mode::Sam, [6.0, 3.5, 3.0], 0.171, 0.613),
];

fn table1_state(i: usize) -> SpinState {
    let (_, mode, axes, p_phi_l, p_psi) = TABLE1[i];
    let body = Body::from_semi_axes_km(axes).unwrap();
    SpinState::from_periods_l(&body, mode, p_phi_l, p_psi).unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

fn find(
    readings: &[Reading],
    mode: Mode,
    convention: Convention,
    phi_from: Base,
    multiplier: u32,
) -> &Reading {
    readings
        .iter()
        .find(|r| {
            r.mode == mode
                && r.convention == convention
                && r.phi_from == phi_from
                && r.psi_multiplier == multiplier
        })
        .unwrap_or_else(|| panic!("no reading {mode} {convention} {phi_from:?} x{multiplier}"))
}

/// theta range of a state in a convention, sampled from its own Euler angles over one P_psi.
fn sampled_theta_deg(state: &SpinState, convention: Convention) -> (f64, f64) {
    let p_psi = state.periods().psi_days;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for i in 0..=THETA_SAMPLES {
        let t = p_psi * i as f64 / THETA_SAMPLES as f64;
        let th = state.euler_angles(t, convention).theta_rad.to_degrees();
        lo = lo.min(th);
        hi = hi.max(th);
    }
    (lo, hi)
}

/// Net turns of psi per P_psi, unwrapped from sampled Euler angles over `n_periods`.
fn psi_turns_per_period(state: &SpinState, convention: Convention, n_periods: f64) -> f64 {
    let span = n_periods * state.periods().psi_days;
    let steps = 400 * n_periods as usize;
    let mut prev = state.euler_angles(0.0, convention).psi_rad;
    let mut total = 0.0;
    for i in 1..=steps {
        let psi = state
            .euler_angles(span * i as f64 / steps as f64, convention)
            .psi_rad;
        total += (psi - prev + PI).rem_euclid(TAU) - PI;
        prev = psi;
    }
    total / TAU / n_periods
}

/// The sign facts the module relies on, from the dynamics code itself: eq (10) holds with all
/// periods positive in both modes, so `P_phi_S < P_phi_L`; phi_S gains exactly one turn per P_psi
/// on phi_L (measured from the continuous Euler angles over 10 P_psi); in LAM psi_L circulates
/// forward and psi_S librates, in SAM psi_S circulates backward and psi_L librates.
#[test]
fn sign_facts_of_the_dynamics() {
    /// Unwrapped psi over 10 periods at 400 samples per period: steps of < 1 rad, so the count of
    /// turns is exact up to rounding of the accumulated angles.
    const TURNS_TOL: f64 = 1e-9;
    for (i, &(name, mode, ..)) in TABLE1.iter().enumerate() {
        let st = table1_state(i);
        let p = st.periods();
        assert!(p.phi_l_days > 0.0 && p.phi_s_days > 0.0 && p.psi_days > 0.0);
        assert!(p.phi_s_days < p.phi_l_days, "{name}");
        assert!(
            rel(1.0 / p.phi_s_days, 1.0 / p.phi_l_days + 1.0 / p.psi_days) < PERIOD_REL_TOL,
            "{name}: eq 10"
        );
        let n = 10.0;
        let t1 = n * p.psi_days;
        let advance = |c| (st.euler_angles(t1, c).phi_rad - st.euler_angles(0.0, c).phi_rad) / TAU;
        let gained = advance(Convention::S) - advance(Convention::L);
        assert!(
            (gained - n).abs() < 1e-9,
            "{name}: phi_S - phi_L = {gained} turns"
        );
        let (psi_l, psi_s) = (
            psi_turns_per_period(&st, Convention::L, n),
            psi_turns_per_period(&st, Convention::S, n),
        );
        let (want_l, want_s) = match mode {
            Mode::Lam => (1.0, 0.0),
            Mode::Sam => (0.0, -1.0),
        };
        assert!((psi_l - want_l).abs() < TURNS_TOL, "{name}: psi_L {psi_l}");
        assert!((psi_s - want_s).abs() < TURNS_TOL, "{name}: psi_S {psi_s}");
    }
}

/// Every way of writing a Table-1 state's periods as two bases (L or S phi, either order,
/// multiplier 1 or 2) is read back: the true reading is admissible, and with the true shape as
/// nominal its solved x, k^2, periods and theta range are the true state's, the theta range
/// sampled from the true state's own Euler angles.
#[test]
fn round_trip_table1() {
    for (i, &(name, mode, axes, ..)) in TABLE1.iter().enumerate() {
        let truth = table1_state(i);
        let p = truth.periods();
        for convention in [Convention::L, Convention::S] {
            let (th_lo, th_hi) = sampled_theta_deg(&truth, convention);
            for phi_from in [Base::F1, Base::F2] {
                for multiplier in [1u32, 2] {
                    let f_phi = 1.0 / p.phi_days(convention);
                    let f_base = f64::from(multiplier) / p.psi_days;
                    let (f1, f2) = match phi_from {
                        Base::F1 => (f_phi, f_base),
                        Base::F2 => (f_base, f_phi),
                    };
                    let what = format!("{name} {convention} {phi_from:?} x{multiplier}");
                    let opts = InterpretOptions {
                        nominal_semi_axes_km: Some(axes),
                        ..InterpretOptions::default()
                    };
                    let readings = interpret(f1, f2, &[], &opts).unwrap();
                    assert_eq!(readings.len(), 16);
                    let r = find(&readings, mode, convention, phi_from, multiplier);
                    assert!(r.admissible, "{what}: {:?}", r.reason);
                    assert_eq!(r.nominal_admissible, Some(true), "{what}");
                    assert!(r.admissible_fraction > 0.0, "{what}");
                    assert!(rel(r.p_phi_l_days, p.phi_l_days) < PERIOD_REL_TOL, "{what}");
                    assert!(rel(r.p_phi_s_days, p.phi_s_days) < PERIOD_REL_TOL, "{what}");
                    assert!(rel(r.p_psi_days, p.psi_days) < PERIOD_REL_TOL, "{what}");
                    let s = r
                        .state
                        .as_ref()
                        .unwrap_or_else(|| panic!("{what}: {:?}", r.solve_error));
                    assert_eq!(s.shape_source, ShapeSource::Nominal);
                    assert_eq!(s.semi_axes_km, axes);
                    assert!((s.x - truth.x()).abs() < STATE_TOL, "{what}: x {}", s.x);
                    assert!((s.k2 - truth.k2()).abs() < STATE_TOL, "{what}: k2 {}", s.k2);
                    assert!(
                        rel(s.periods.phi_l_days, p.phi_l_days) < STATE_TOL,
                        "{what}"
                    );
                    assert!(
                        rel(s.periods.phi_s_days, p.phi_s_days) < STATE_TOL,
                        "{what}"
                    );
                    assert!(rel(s.periods.psi_days, p.psi_days) < STATE_TOL, "{what}");
                    assert!(rel(s.p_theta_days, p.theta_days(convention)) < STATE_TOL);
                    assert!(
                        (s.theta_min_deg - th_lo).abs() < THETA_TOL_DEG
                            && (s.theta_max_deg - th_hi).abs() < THETA_TOL_DEG,
                        "{what}: theta [{}, {}] vs sampled [{th_lo}, {th_hi}]",
                        s.theta_min_deg,
                        s.theta_max_deg
                    );
                    // The re-solved full state is the same motion.
                    let full = r.spin_state().unwrap().unwrap();
                    assert!((full.x() - truth.x()).abs() < STATE_TOL);
                }
            }
        }
    }
}

/// Without a nominal shape the state is solved at a grid shape, which must admit the reading and
/// reproduce the periods; its theta range again matches its own sampled Euler angles.
#[test]
fn grid_shape_state_is_consistent() {
    let p = table1_state(0).periods();
    let readings = interpret(
        1.0 / p.phi_l_days,
        2.0 / p.psi_days,
        &[],
        &InterpretOptions::default(),
    )
    .unwrap();
    let mut solved = 0;
    for r in readings.iter().filter(|r| r.admissible) {
        let s = r.state.as_ref().expect("admissible readings solve here");
        solved += 1;
        assert_eq!(s.shape_source, ShapeSource::GridCentroid);
        assert_eq!(s.semi_axes_km[0], 1.0);
        let [_, b, c] = s.semi_axes_km;
        let [b0, b1] = r.admissible_b_over_a.unwrap();
        let [c0, c1] = r.admissible_c_over_a.unwrap();
        assert!(b0 <= b && b <= b1 && c0 <= c && c <= c1);
        let body = Body::from_semi_axes_km(s.semi_axes_km).unwrap();
        let bound = ratio_bound(&body, r.mode, r.convention).unwrap();
        assert!(r.ratio >= bound.min_ratio * (1.0 - 1e-12));
        assert!(rel(s.periods.phi_days(r.convention), r.p_phi_days) < STATE_TOL);
        assert!(rel(s.periods.psi_days, r.p_psi_days) < STATE_TOL);
        let st = r.spin_state().unwrap().unwrap();
        let (lo, hi) = sampled_theta_deg(&st, r.convention);
        assert!(
            (s.theta_min_deg - lo).abs() < THETA_TOL_DEG,
            "{}",
            r.description
        );
        assert!(
            (s.theta_max_deg - hi).abs() < THETA_TOL_DEG,
            "{}",
            r.description
        );
    }
    assert!(solved >= 4, "only {solved} admissible readings");
}

fn grid_values(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    if lo == hi {
        return vec![lo];
    }
    // The documented grid: lo + (hi - lo) (i / (n - 1)), the last value exactly hi.
    (0..n)
        .map(|i| {
            if i + 1 == n {
                hi
            } else {
                lo + (hi - lo) * (i as f64 / (n - 1) as f64)
            }
        })
        .collect()
}

/// Direct bound at a shape (a = 1), `None` where the mode does not exist.
fn direct_min(b: f64, c: f64, mode: Mode, convention: Convention) -> Option<f64> {
    let body = Body::from_semi_axes_km([1.0, b, c]).unwrap();
    match ratio_bound(&body, mode, convention) {
        Ok(rb) => Some(rb.min_ratio),
        Err(DynamicsError::Sphere { .. } | DynamicsError::ModeUnavailable { .. }) => None,
        Err(e) => panic!("{e}"),
    }
}

/// Admissibility against brute force, for several frequency pairs and ranges:
/// - the documented grid, rebuilt here and tested shape by shape with `ratio_bound`, gives the same
///   counts, spans and smallest minimum;
/// - random shapes of the continuous range never have a smaller minimum than
///   `min_ratio_over_range` (the corners hold the infimum), and any random shape that admits a
///   reading makes it admissible; an inadmissible reading is admitted by no random shape.
#[test]
fn admissibility_against_brute_force() {
    let mut rng = Pcg64::seed_from_u64(20240611);
    let ranges = [
        AxisRatioRange::default(),
        AxisRatioRange {
            b_over_a: [0.4, 0.9],
            c_over_a: [0.3, 0.7],
        },
        // c/a starts above b/a's start: the grid is trimmed to b/a >= 0.5.
        AxisRatioRange {
            b_over_a: [0.2, 1.0],
            c_over_a: [0.5, 0.8],
        },
    ];
    let t = table1_state(1).periods();
    let pairs = [
        (1.0 / t.phi_l_days, 1.0 / t.psi_days),
        (1.0 / t.phi_s_days, 2.0 / t.psi_days),
        (7.3, 2.1),
        (3.0, 2.9),
        (1.0, 9.5),
    ];
    let mut admitted_random = 0;
    let mut inadmissible_readings = 0;
    for range in ranges {
        let [b_lo, b_hi] = range.b_over_a;
        let [c_lo, c_hi] = range.c_over_a;
        let bs = grid_values(b_lo.max(c_lo), b_hi, BRUTE_GRID);
        let cs = grid_values(c_lo, c_hi.min(b_hi), BRUTE_GRID);
        for (f1, f2) in pairs {
            let opts = InterpretOptions {
                axis_ratios: range,
                grid_points: BRUTE_GRID,
                ..InterpretOptions::default()
            };
            for r in interpret(f1, f2, &[], &opts).unwrap() {
                let what = format!("{range:?} ({f1}, {f2}) {}", r.description);
                // The grid, shape by shape.
                let (mut have, mut admit, mut min) = (0, 0, f64::INFINITY);
                let (mut b_span, mut c_span) = ([2.0f64, -1.0f64], [2.0f64, -1.0f64]);
                for &b in &bs {
                    for &c in cs.iter().filter(|&&c| c <= b) {
                        let Some(m) = direct_min(b, c, r.mode, r.convention) else {
                            continue;
                        };
                        have += 1;
                        min = min.min(m);
                        if r.ratio >= m {
                            admit += 1;
                            b_span = [b_span[0].min(b), b_span[1].max(b)];
                            c_span = [c_span[0].min(c), c_span[1].max(c)];
                        }
                    }
                }
                assert_eq!(r.grid_shapes, have, "{what}");
                assert_eq!(r.admissible_shapes, admit, "{what}");
                assert_eq!(r.admissible, admit > 0, "{what}");
                assert!((r.admissible_fraction - admit as f64 / have as f64).abs() < 1e-15);
                assert!(rel(r.min_ratio_over_range.unwrap(), min) < 1e-14, "{what}");
                if admit > 0 {
                    let rb = r.admissible_b_over_a.unwrap();
                    let rc = r.admissible_c_over_a.unwrap();
                    for (got, want) in [(rb, b_span), (rc, c_span)] {
                        assert!(
                            (got[0] - want[0]).abs() < 1e-14 && (got[1] - want[1]).abs() < 1e-14
                        );
                    }
                } else {
                    inadmissible_readings += 1;
                    assert!(r.admissible_b_over_a.is_none() && r.reason.is_some());
                }
                // Random shapes of the continuous range.
                for _ in 0..RANDOM_SHAPES {
                    let b = rng.random_range(b_lo..=b_hi);
                    let c = rng.random_range(c_lo..=c_hi);
                    if c > b {
                        continue;
                    }
                    let Some(m) = direct_min(b, c, r.mode, r.convention) else {
                        continue;
                    };
                    assert!(
                        m >= r.min_ratio_over_range.unwrap() * (1.0 - 1e-14),
                        "{what}: shape ({b}, {c}) has minimum {m} below the reported infimum"
                    );
                    if r.ratio >= m {
                        admitted_random += 1;
                        assert!(r.admissible, "{what}: shape ({b}, {c}) admits it");
                    }
                }
            }
        }
    }
    // The comparison was not vacuous either way.
    assert!(admitted_random > 1000, "{admitted_random}");
    assert!(inadmissible_readings > 10, "{inadmissible_readings}");
}

/// A reading below every shape's minimum is inadmissible, with a reason naming the bound, its
/// value (the direct bound at the corner where the LAM minimum lies) and the range.
#[test]
fn impossible_readings_name_the_bound() {
    let range = AxisRatioRange {
        b_over_a: [0.6, 0.9],
        c_over_a: [0.5, 0.6],
    };
    let opts = InterpretOptions {
        axis_ratios: range,
        ..InterpretOptions::default()
    };
    // LAM, L: the minimum over the range is A57 - 1 at (b/a, c/a) = (0.6, 0.5).
    let corner = ratio_bound(
        &Body::from_semi_axes_km([1.0, 0.6, 0.5]).unwrap(),
        Mode::Lam,
        Convention::L,
    )
    .unwrap()
    .min_ratio;
    let ratio = 0.5 * corner;
    let (f1, f2) = (1.0, 1.0 / ratio); // f_phi_L = f1, P_psi = 1/f2 = ratio days
    let readings = interpret(f1, f2, &[], &opts).unwrap();
    let r = find(&readings, Mode::Lam, Convention::L, Base::F1, 1);
    assert!(!r.admissible && r.state.is_none() && r.admissible_fraction == 0.0);
    assert!(rel(r.min_ratio_over_range.unwrap(), corner) < 1e-15);
    assert_eq!(r.min_ratio_at, Some([0.6, 0.5]));
    let reason = r.reason.as_deref().unwrap();
    for needle in [
        "A57 with eq 12",
        "P_psi/P_phi_L",
        &format!("{ratio:.3}"),
        &format!("{corner:.3}"),
        "b/a in [0.600, 0.900], c/a in [0.500, 0.600]",
    ] {
        assert!(reason.contains(needle), "{needle:?} not in {reason:?}");
    }
    // Inadmissible readings come last.
    let first_bad = readings.iter().position(|r| !r.admissible).unwrap();
    assert!(readings[first_bad..].iter().all(|r| !r.admissible));

    // S reading with f_phi <= f_psi: P_phi_L would be negative.
    let readings = interpret(1.0, 1.5, &[], &InterpretOptions::default()).unwrap();
    let r = find(&readings, Mode::Sam, Convention::S, Base::F1, 1);
    assert!(!r.admissible && r.p_phi_l_days.is_nan());
    let reason = r.reason.as_deref().unwrap();
    assert!(
        reason.contains("eq 10") && reason.contains("P_phi_L <= 0"),
        "{reason}"
    );
    assert!(r.description.contains("no P_phi_L"), "{}", r.description);
    // ... while the L reading of the same pair gives P_phi_S = 1/(f_phi + f_psi).
    let r = find(&readings, Mode::Sam, Convention::L, Base::F1, 1);
    assert!(rel(r.p_phi_s_days, 1.0 / 2.5) < 1e-15);

    // A mode that no shape of the range has: oblate shapes only (b/a = 1) have no LAM.
    let oblate = InterpretOptions {
        axis_ratios: AxisRatioRange {
            b_over_a: [1.0, 1.0],
            c_over_a: [0.3, 0.8],
        },
        ..InterpretOptions::default()
    };
    for r in interpret(5.0, 1.0, &[], &oblate).unwrap() {
        if r.mode == Mode::Lam {
            assert!(!r.admissible && r.grid_shapes == 0 && r.min_ratio_over_range.is_none());
            assert!(r.reason.as_deref().unwrap().contains("LAM does not exist"));
        } else {
            assert_eq!(r.grid_shapes, 25);
        }
    }
}

/// A nominal shape outside the range still admits a reading; one that does not admit it sends the
/// solve to the grid and is named in the reason when nothing admits it.
#[test]
fn nominal_shape_handling() {
    let st = table1_state(0); // LAM 6x5x3
    let p = st.periods();
    let narrow = AxisRatioRange {
        b_over_a: [0.95, 1.0],
        c_over_a: [0.9, 0.95],
    };
    let opts = InterpretOptions {
        axis_ratios: narrow,
        nominal_semi_axes_km: Some([6.0, 5.0, 3.0]),
        ..InterpretOptions::default()
    };
    let readings = interpret(1.0 / p.phi_l_days, 1.0 / p.psi_days, &[], &opts).unwrap();
    let r = find(&readings, Mode::Lam, Convention::L, Base::F1, 1);
    assert_eq!(r.admissible_shapes, 0);
    assert!(r.admissible && r.nominal_admissible == Some(true) && r.reason.is_none());
    assert_eq!(r.state.as_ref().unwrap().shape_source, ShapeSource::Nominal);

    // A nominal that does not admit the reading: the state comes from the grid.
    let opts = InterpretOptions {
        nominal_semi_axes_km: Some([6.0, 5.9, 5.8]),
        ..InterpretOptions::default()
    };
    let readings = interpret(1.0 / p.phi_l_days, 1.0 / p.psi_days, &[], &opts).unwrap();
    let r = find(&readings, Mode::Lam, Convention::L, Base::F1, 1);
    assert_eq!(r.nominal_admissible, Some(false));
    assert!(r.admissible);
    assert_eq!(
        r.state.as_ref().unwrap().shape_source,
        ShapeSource::GridCentroid
    );
    // A prolate nominal has no SAM.
    let opts = InterpretOptions {
        nominal_semi_axes_km: Some([6.0, 3.0, 3.0]),
        axis_ratios: narrow,
        ..InterpretOptions::default()
    };
    let readings = interpret(1.0 / p.phi_l_days, 1.0 / p.psi_days, &[], &opts).unwrap();
    let r = find(&readings, Mode::Sam, Convention::S, Base::F2, 1);
    assert_eq!(r.nominal_min_ratio, None);
    assert_eq!(r.nominal_admissible, Some(false));
    if !r.admissible {
        let reason = r.reason.as_deref().unwrap();
        assert!(
            reason.contains("SAM does not exist for the nominal shape"),
            "{reason}"
        );
    }
}

/// The selection rule under each reading, against `ellipsoid_forbids` values worked out by hand.
///
/// Fit terms `(j, k)` of `j f1 + k f2`. With `f_phi = f1` and multiplier q the reading's own pair is
/// `(n, m) = (j, q k)`; with `f_phi = f2` it is `(k, q j)`. An S pair goes to L by `n_L = n_S`,
/// `m_L = m_S + n_S`. LAM forbids odd `m_L`, SAM odd `m_S = m_L - n_L`:
///
/// | reading | (0,1) | (0,2) | (1,1) | (1,0) | (2,1) |
/// |---|---|---|---|---|---|
/// | LAM L F1 q1: (n_L, m_L) = (j, k) | m_L 1: no | 2: ok | 1: no | 0: ok | 1: no |
/// | LAM S F1 q1: m_L = k + j | 1: no | 2: ok | 2: ok | 1: no | 3: no |
/// | SAM L F1 q1: m_S = k - j | 1: no | 2: ok | 0: ok | -1: no | -1: no |
/// | SAM S F1 q1: m_S = k | 1: no | 2: ok | 1: no | 0: ok | 1: no |
/// | LAM L F1 q2: m_L = 2k | ok | ok | ok | ok | ok |
/// | LAM S F1 q2: m_L = 2k + j | 2: ok | 4: ok | 3: no | 1: no | 4: ok |
/// | LAM L F2 q1: (n_L, m_L) = (k, j) | m_L 0: ok | 0: ok | 1: no | 1: no | 2: ok |
/// | SAM S F2 q2: m_S = 2j | ok | ok | ok | ok | ok |
/// | SAM L F2 q2: m_S = 2j - k | -1: no | -2: ok | 1: no | 2: ok | 3: no |
///
/// So in a LAM L reading with multiplier 1, f_psi itself (0, 1) is forbidden and 2 f_psi (0, 2)
/// allowed, while (1, 1) depends on the convention: read in L it is `f_phi_L + f_psi = f_phi_S`
/// (Table 2's D, L `(1, 1)`), forbidden in LAM; read in S it is `f_phi_S + f_psi` (F, L `(1, 2)`),
/// allowed.
#[test]
fn forbidden_terms_by_hand() {
    let terms = [(0, 1), (0, 2), (1, 1), (1, 0), (2, 1)];
    let readings = interpret(
        1.0 / 0.171,
        1.0 / 0.493,
        &terms,
        &InterpretOptions::default(),
    )
    .unwrap();
    type Case<'a> = (Mode, Convention, Base, u32, &'a [(i32, i32)]);
    let cases: [Case; 9] = [
        (
            Mode::Lam,
            Convention::L,
            Base::F1,
            1,
            &[(0, 1), (1, 1), (2, 1)],
        ),
        (
            Mode::Lam,
            Convention::S,
            Base::F1,
            1,
            &[(0, 1), (1, 0), (2, 1)],
        ),
        (
            Mode::Sam,
            Convention::L,
            Base::F1,
            1,
            &[(0, 1), (1, 0), (2, 1)],
        ),
        (
            Mode::Sam,
            Convention::S,
            Base::F1,
            1,
            &[(0, 1), (1, 1), (2, 1)],
        ),
        (Mode::Lam, Convention::L, Base::F1, 2, &[]),
        (Mode::Lam, Convention::S, Base::F1, 2, &[(1, 1), (1, 0)]),
        (Mode::Lam, Convention::L, Base::F2, 1, &[(1, 1), (1, 0)]),
        (Mode::Sam, Convention::S, Base::F2, 2, &[]),
        (
            Mode::Sam,
            Convention::L,
            Base::F2,
            2,
            &[(0, 1), (1, 1), (2, 1)],
        ),
    ];
    for (mode, conv, phi_from, q, want) in cases {
        let r = find(&readings, mode, conv, phi_from, q);
        assert_eq!(r.forbidden_terms, want, "{}", r.description);
    }
    // The hand values are ellipsoid_forbids' values at the L images.
    assert!(ellipsoid_forbids(Mode::Lam, 0, 1) && !ellipsoid_forbids(Mode::Lam, 0, 2));
    assert!(ellipsoid_forbids(Mode::Lam, 1, 1) && !ellipsoid_forbids(Mode::Lam, 1, 2));
    assert!(ellipsoid_forbids(Mode::Sam, 1, 0) && !ellipsoid_forbids(Mode::Sam, 1, 1));
    // Order: admissible, then fewer forbidden terms, then multiplier, then larger fraction.
    for w in readings.windows(2) {
        let key = |r: &Reading| (!r.admissible, r.forbidden_terms.len(), r.psi_multiplier);
        let (a, b) = (key(&w[0]), key(&w[1]));
        assert!(a <= b, "{a:?} before {b:?}");
        if a == b {
            assert!(w[0].admissible_fraction >= w[1].admissible_fraction);
        }
    }
}

/// Readings are the 16 (or 8) combinations, each once.
#[test]
fn reading_count_and_descriptions() {
    let all = interpret(5.0, 2.0, &[], &InterpretOptions::default()).unwrap();
    assert_eq!(all.len(), 16);
    let mut keys: Vec<_> = all
        .iter()
        .map(|r| {
            format!(
                "{}{}{:?}{}",
                r.mode, r.convention, r.phi_from, r.psi_multiplier
            )
        })
        .collect();
    keys.sort();
    keys.dedup();
    assert_eq!(keys.len(), 16);
    let opts = InterpretOptions {
        psi_harmonics: false,
        ..InterpretOptions::default()
    };
    let some = interpret(5.0, 2.0, &[], &opts).unwrap();
    assert_eq!(some.len(), 8);
    assert!(some.iter().all(|r| r.psi_multiplier == 1));
    // Hours, three significant digits: 1/5 d = 4.80 h, 2/2 d = 24.0 h, 1/(5 + 1) d = 4.00 h.
    let r = find(&all, Mode::Lam, Convention::L, Base::F1, 2);
    assert_eq!(
        r.description,
        "LAM, L: P_phi_L = 1/f1 = 4.80 h, P_psi = 2/f2 = 24.0 h, P_phi_S = 4.00 h"
    );
}

#[test]
fn bad_input_is_typed() {
    let d = InterpretOptions::default();
    for (f1, f2, name) in [
        (f64::NAN, 1.0, "f1"),
        (1.0, f64::INFINITY, "f2"),
        (0.0, 1.0, "f1"),
        (1.0, -2.0, "f2"),
    ] {
        assert!(matches!(
            interpret(f1, f2, &[], &d),
            Err(InterpretError::InvalidFrequency { name: n, .. }) if n == name
        ));
    }
    assert_eq!(
        interpret(2.0, 2.0, &[], &d).unwrap_err(),
        InterpretError::EqualFrequencies { f_cpd: 2.0 }
    );
    let with_range = |b: [f64; 2], c: [f64; 2]| InterpretOptions {
        axis_ratios: AxisRatioRange {
            b_over_a: b,
            c_over_a: c,
        },
        ..InterpretOptions::default()
    };
    for (b, c, name) in [
        ([0.0, 1.0], [0.1, 1.0], "b_over_a"),
        ([0.1, 1.1], [0.1, 1.0], "b_over_a"),
        ([0.8, 0.5], [0.1, 1.0], "b_over_a"),
        ([0.1, 1.0], [f64::NAN, 1.0], "c_over_a"),
        ([0.1, 1.0], [-0.1, 0.5], "c_over_a"),
    ] {
        assert!(
            matches!(
                interpret(3.0, 1.0, &[], &with_range(b, c)),
                Err(InterpretError::InvalidAxisRatioRange { name: n, .. }) if n == name
            ),
            "{b:?} {c:?}"
        );
    }
    assert_eq!(
        interpret(3.0, 1.0, &[], &with_range([0.2, 0.4], [0.5, 0.9])).unwrap_err(),
        InterpretError::EmptyShapeRange {
            b_hi: 0.4,
            c_lo: 0.5
        }
    );
    for grid_points in [0, 1, MAX_GRID_POINTS + 1] {
        let opts = InterpretOptions {
            grid_points,
            ..InterpretOptions::default()
        };
        assert!(matches!(
            interpret(3.0, 1.0, &[], &opts),
            Err(InterpretError::InvalidGridPoints { grid_points: g, .. }) if g == grid_points
        ));
    }
    for (axes, sphere) in [([6.0, 0.0, 3.0], false), ([2.0, 2.0, 2.0], true)] {
        let opts = InterpretOptions {
            nominal_semi_axes_km: Some(axes),
            ..InterpretOptions::default()
        };
        match interpret(3.0, 1.0, &[], &opts).unwrap_err() {
            InterpretError::InvalidNominalShape { source, .. } => {
                assert_eq!(matches!(source, DynamicsError::Sphere { .. }), sphere);
            }
            e => panic!("{e}"),
        }
    }
    assert_eq!(
        interpret(3.0, 1.0, &[(1, i32::MAX)], &d).unwrap_err(),
        InterpretError::TermOutOfRange { j: 1, k: i32::MAX }
    );
}

/// `InterpretOptions::validate` refuses exactly what `interpret` refuses for its options, with the
/// same error, and accepts the rest without reading anything.
#[test]
fn validate_agrees_with_interpret_on_the_options() {
    let range = |b: [f64; 2], c: [f64; 2]| InterpretOptions {
        axis_ratios: AxisRatioRange {
            b_over_a: b,
            c_over_a: c,
        },
        ..InterpretOptions::default()
    };
    let mut cases = vec![
        range([0.0, 1.0], [0.1, 1.0]),
        range([0.8, 0.5], [0.1, 1.0]),
        range([0.1, 1.0], [f64::NAN, 1.0]),
        range([0.2, 0.4], [0.5, 0.9]),
    ];
    for grid_points in [1, MAX_GRID_POINTS + 1] {
        cases.push(InterpretOptions {
            grid_points,
            ..InterpretOptions::default()
        });
    }
    for axes in [[6.0, 0.0, 3.0], [2.0, 2.0, 2.0]] {
        cases.push(InterpretOptions {
            nominal_semi_axes_km: Some(axes),
            ..InterpretOptions::default()
        });
    }
    for opts in &cases {
        // By message: a NaN limit makes the errors unequal under `==`.
        let want = interpret(3.0, 1.0, &[], opts).unwrap_err().to_string();
        assert_eq!(opts.validate().unwrap_err().to_string(), want, "{opts:?}");
    }
    for opts in [
        InterpretOptions::default(),
        range([0.3, 0.9], [0.2, 0.6]),
        InterpretOptions {
            nominal_semi_axes_km: Some([6.0, 5.0, 3.0]),
            grid_points: 2,
            ..InterpretOptions::default()
        },
    ] {
        assert!(interpret(3.0, 1.0, &[], &opts).is_ok());
        assert_eq!(opts.validate(), Ok(()), "{opts:?}");
    }
}

/// Time of a full interpretation (16 readings, 25 x 25 grid, up to 16 solves). Printed, not
/// asserted (timings depend on the machine); run with `--release -- --ignored --nocapture`.
#[test]
#[ignore]
fn timing() {
    let p = table1_state(0).periods();
    let terms = [(1, 0), (2, 0), (0, 1), (2, 1), (1, 2)];
    for nominal in [None, Some([6.0, 5.0, 3.0])] {
        let opts = InterpretOptions {
            nominal_semi_axes_km: nominal,
            ..InterpretOptions::default()
        };
        let runs = 50;
        let start = Instant::now();
        let mut solved = 0;
        for _ in 0..runs {
            let r = interpret(1.0 / p.phi_l_days, 2.0 / p.psi_days, &terms, &opts).unwrap();
            solved = r.iter().filter(|r| r.state.is_some()).count();
        }
        let ms = start.elapsed().as_secs_f64() * 1e3 / runs as f64;
        println!("interpret, nominal {nominal:?}: {ms:.2} ms per call ({solved} solved readings)");
    }
    let opts = InterpretOptions {
        grid_points: MAX_GRID_POINTS,
        ..InterpretOptions::default()
    };
    let start = Instant::now();
    let r = interpret(1.0 / p.phi_l_days, 2.0 / p.psi_days, &terms, &opts).unwrap();
    println!(
        "interpret, grid_points = {MAX_GRID_POINTS}: {:.1} ms ({} shapes with LAM)",
        start.elapsed().as_secs_f64() * 1e3,
        r[0].grid_shapes
    );
}

/// Absolute size does not matter: the same shape at twice the size gives the same x, k^2, nutation
/// and periods, with E and M (per unit mass) four times larger.
#[test]
fn size_only_scales_energy_and_momentum() {
    /// Both solves bisect the same dimensionless ratio; only the energy rescaling differs.
    const SCALE_TOL: f64 = 1e-12;
    let p = table1_state(2).periods(); // SAM 6x5x3
    let solve = |axes: [f64; 3]| {
        let opts = InterpretOptions {
            nominal_semi_axes_km: Some(axes),
            ..InterpretOptions::default()
        };
        let readings = interpret(1.0 / p.phi_l_days, 1.0 / p.psi_days, &[], &opts).unwrap();
        find(&readings, Mode::Sam, Convention::L, Base::F1, 1)
            .state
            .clone()
            .unwrap()
    };
    let (small, large) = (solve([6.0, 5.0, 3.0]), solve([12.0, 10.0, 6.0]));
    assert!((small.x - large.x).abs() < SCALE_TOL && (small.k2 - large.k2).abs() < SCALE_TOL);
    assert!((small.theta_min_deg - large.theta_min_deg).abs() < 1e-9);
    assert!((small.theta_max_deg - large.theta_max_deg).abs() < 1e-9);
    assert!(rel(small.periods.phi_s_days, large.periods.phi_s_days) < SCALE_TOL);
    assert!(rel(4.0 * small.energy_km2_per_day2, large.energy_km2_per_day2) < SCALE_TOL);
    assert!(rel(4.0 * small.momentum_km2_per_day, large.momentum_km2_per_day) < SCALE_TOL);
}

/// A fit that lands on the basis (1/P_phi_L, 2/P_phi_S) of a LAM (as the synthetic recovery of
/// `tumble analyze` does): no reading of that pair alone is the true state, but the basis
/// (f1, f2 - 2 f1) = (1/P_phi_L, 2/P_psi) is, and `interpret_bases` finds it admissible at the
/// true shape, its terms mapped (j f1 + k f2 -> (j + 2k) f1 + k g2), with the description in the
/// fitted terms. Periods to 1e-12: a few roundings of sums of frequencies.
#[test]
fn interpret_bases_reads_changes_of_basis() {
    let (_, mode, axes, p_phi_l, p_psi) = TABLE1[0];
    let f_phi_s = 1.0 / p_phi_l + 1.0 / p_psi;
    let (f1, f2) = (1.0 / p_phi_l, 2.0 * f_phi_s);
    let opts = InterpretOptions {
        nominal_semi_axes_km: Some(axes),
        ..InterpretOptions::default()
    };
    // Significant terms in the fitted basis: f2 - 2 f1 = 2/P_psi (allowed) and f1 = 1/P_phi_L.
    let terms = [(-2, 1), (1, 0), (0, 1)];
    let plain = interpret(f1, f2, &terms, &opts).unwrap();
    let is_truth = |r: &Reading| {
        r.mode == mode && rel(r.p_phi_l_days, p_phi_l) < 1e-12 && rel(r.p_psi_days, p_psi) < 1e-12
    };
    assert!(
        !plain.iter().any(is_truth),
        "the fitted basis alone has no true reading"
    );
    let all = interpret_bases(f1, f2, &terms, 0.1, &opts).unwrap();
    let truth = all
        .iter()
        .find(|b| is_truth(&b.reading))
        .expect("the true reading in a changed basis");
    assert_eq!(truth.basis, "f1, f2 - 2 f1");
    assert!(rel(truth.g2_cpd, 2.0 / p_psi) < 1e-12);
    assert!(truth.reading.admissible);
    // (-2, 1) -> (0, 1) = 2/P_psi, (1, 0) -> (1, 0), (0, 1) -> (2, 1) = 2/P_phi_L + 2/P_psi: all
    // allowed in a LAM with psi multiplier 2.
    assert!(truth.reading.forbidden_terms.is_empty());
    assert!(
        truth.reading.description.contains("2/(f2 - 2 f1)"),
        "{}",
        truth.reading.description
    );
    // f1 - 2 f2 < 0 is flipped, not dropped: -(f1 - 2 f2) spans the same lattice.
    let flipped: Vec<_> = all.iter().filter(|b| b.basis == "f1 - 2 f2, f2").collect();
    assert!(!flipped.is_empty(), "the flipped basis is read");
    assert!(flipped.iter().all(|b| rel(b.g1_cpd, 2.0 * f2 - f1) < 1e-12));
    assert!(all.iter().all(|b| b.g1_cpd > 0.0 && b.g2_cpd > 0.0));
}

//! Properties of the closed-form dynamics that hold independently of how they are computed:
//! the paper's relations (9), (10), (12), the P_theta relations, every Appendix-A bound and its
//! principal-axis limit, the symmetric-top closed forms, quadrature of the Euler-angle rates, the
//! inverse problem, and errors on bad input.

mod support;

use std::f64::consts::{PI, TAU};

use proptest::prelude::*;
use tumble::dynamics::{
    Body, Convention, DynamicsError, Mode, SpinState, ratio_bound, solve_periods_l,
};

/// Relative accuracy of a period computed from K, Pi and a square root: each is good to a few
/// ulp (see tests/data/elliptic/ACCURACY.md), and a period combines at most ~6 of them.
const PERIOD_REL_TOL: f64 = 64.0 * f64::EPSILON;

/// The inverse problem must recover its inputs to this relative accuracy (issue requirement).
const INVERSE_REL_TOL: f64 = 1e-12;

/// Gauss-Legendre quadrature of a smooth periodic rate converges geometrically; phidot has a peak
/// of width ~ 1/sqrt(n) in tau (n up to ~1e3 for the flattest shapes drawn here), so with
/// `PANELS_PER_HALF_PERIOD` panels of 10 points the error is at rounding level, bounded by this.
const QUADRATURE_REL_TOL: f64 = 1e-12;
const PANELS_PER_HALF_PERIOD: usize = 1024;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

fn state_at_x(body: &Body, mode: Mode, x: f64) -> SpinState {
    let [i_l, i_i, i_s] = body.moments_km2();
    let m2e = match mode {
        Mode::Lam => i_l + x * (i_i - i_l),
        Mode::Sam => i_s - x * (i_s - i_i),
    };
    SpinState::from_m2e(body, m2e, 1000.0).expect("valid state")
}

fn shape() -> impl Strategy<Value = [f64; 3]> {
    (1.0f64..10.0, 0.2f64..0.98, 0.2f64..0.98).prop_map(|(a, q1, q2)| [a, a * q1, a * q1 * q2])
}

fn mode() -> impl Strategy<Value = Mode> {
    prop_oneof![Just(Mode::Lam), Just(Mode::Sam)]
}

proptest! {
    // A fixed seed: every run (and CI) draws the same cases; failures found are kept in the
    // .proptest-regressions file beside this one.
    #![proptest_config(ProptestConfig { cases: 96, rng_seed: proptest::test_runner::RngSeed::Fixed(20261212), ..ProptestConfig::default() })]

    /// Eq (10) 1/P_phi_S = 1/P_phi_L + 1/P_psi with all periods positive, and eq (12). The two
    /// phi periods come from different Pi(n|m) (different characteristics), so this is a real check.
    #[test]
    fn eq10_and_eq12(axes in shape(), mode in mode(), x in 0.0f64..0.999) {
        let body = Body::from_semi_axes_km(axes).unwrap();
        let p = state_at_x(&body, mode, x).periods();
        prop_assert!(p.psi_days > 0.0 && p.phi_l_days > 0.0 && p.phi_s_days > 0.0);
        let lhs = 1.0 / p.phi_s_days;
        let rhs = 1.0 / p.phi_l_days + 1.0 / p.psi_days;
        prop_assert!(rel(lhs, rhs) < PERIOD_REL_TOL, "eq 10: {lhs} vs {rhs}");
        let r12 = p.psi_days / p.phi_s_days - (p.psi_days / p.phi_l_days + 1.0);
        prop_assert!(r12.abs() < PERIOD_REL_TOL * p.psi_days / p.phi_s_days, "eq 12 off by {r12}");
    }

    /// Every bound of Appendix A (and its L-convention counterpart) at the state's own M.
    #[test]
    fn appendix_a_bounds(axes in shape(), mode in mode(), x in 1e-6f64..0.999) {
        let body = Body::from_semi_axes_km(axes).unwrap();
        let st = state_at_x(&body, mode, x);
        let p = st.periods();
        let b = st.bounds();
        let slack = 1.0 + PERIOD_REL_TOL;
        prop_assert!(p.psi_days * slack >= b.psi_min_days, "A49/A75");
        prop_assert!(p.phi_s_days * slack >= b.phi_s_min_days, "A52/A78");
        prop_assert!(p.phi_s_days <= b.phi_s_max_days * slack, "A53/A79");
        prop_assert!(p.phi_l_days * slack >= b.phi_l_inf_days, "P_phi_L infimum");
        prop_assert!(p.phi_l_days <= b.phi_l_max_days * slack, "P_phi_L maximum");
        prop_assert!(p.psi_days / p.phi_s_days * slack >= b.ratio_s_min, "A57/A83");
        prop_assert!(p.psi_days / p.phi_l_days * slack >= b.ratio_l_min);
        match mode {
            Mode::Lam => prop_assert!(b.ratio_s_min > 1.0, "A59"),
            Mode::Sam => prop_assert!(b.ratio_s_min > 2.0, "A85"),
        }
        // The Appendix-A closed forms themselves, written out again from the paper.
        let [i_l, i_i, i_s] = body.moments_km2();
        let m = st.momentum_km2_per_day();
        match mode {
            Mode::Lam => {
                let a49 = TAU * i_l / m * (i_i * i_s / ((i_i - i_l) * (i_s - i_l))).sqrt();
                prop_assert!(rel(b.psi_min_days, a49) < PERIOD_REL_TOL);
                prop_assert!(rel(b.phi_s_max_days, TAU * i_i / m) < PERIOD_REL_TOL);
            }
            Mode::Sam => {
                let a75 = TAU * i_s / m * (i_l * i_i / ((i_s - i_i) * (i_s - i_l))).sqrt();
                prop_assert!(rel(b.psi_min_days, a75) < PERIOD_REL_TOL);
                let g = (i_l * i_i).sqrt();
                let h = ((i_s - i_i) * (i_s - i_l)).sqrt();
                prop_assert!(rel(b.phi_s_min_days, TAU * i_s * g / (m * (g + h))) < PERIOD_REL_TOL);
            }
        }
    }

    /// P_theta relations (3), (6), (7), (8), checked on the closed-form theta itself: theta repeats
    /// after P_theta, and P_psi/2 is a period of theta exactly when the relation says so.
    #[test]
    fn p_theta_relations(axes in shape(), mode in mode(), x in 0.05f64..0.95, t in 0.0f64..3.0) {
        let body = Body::from_semi_axes_km(axes).unwrap();
        let st = state_at_x(&body, mode, x);
        let p = st.periods();
        for conv in [Convention::L, Convention::S] {
            let th = |tt: f64| st.euler_angles(tt, conv).theta_rad;
            let p_theta = p.theta_days(conv);
            prop_assert!((th(t + p_theta) - th(t)).abs() < 1e-10);
            let expect_half = matches!((mode, conv), (Mode::Lam, Convention::L) | (Mode::Sam, Convention::S));
            prop_assert_eq!(p_theta == 0.5 * p.psi_days, expect_half);
            prop_assert_eq!(p_theta == p.psi_days, !expect_half);
        }
    }

    /// The ratio P_psi/P_phi grows monotonically with x (docs/CONVENTIONS.md), which the inverse
    /// problem's bisection relies on.
    #[test]
    fn ratio_monotone_in_x(axes in shape(), mode in mode(), x in 0.0f64..0.99, dx in 1e-4f64..0.01) {
        let body = Body::from_semi_axes_km(axes).unwrap();
        for conv in [Convention::L, Convention::S] {
            let r = |xx: f64| { let p = state_at_x(&body, mode, xx).periods(); p.psi_days / p.phi_days(conv) };
            prop_assert!(r(x + dx) > r(x));
        }
    }

    /// The mean precession rate from the incomplete-Pi closed form against Gauss-Legendre quadrature
    /// of phidot(t) (A20 and its L analogue) over half a P_psi, and the closed-form phi(t) against
    /// the quadrature of phidot from 0 to t.
    #[test]
    fn phi_against_quadrature(axes in shape(), mode in mode(), x in 0.02f64..0.98, t in 0.0f64..2.0) {
        let body = Body::from_semi_axes_km(axes).unwrap();
        let st = state_at_x(&body, mode, x);
        let p = st.periods();
        let [i_l, i_i, i_s] = body.moments_km2();
        let m = st.momentum_km2_per_day();
        // phidot from the body rates directly (A20 and the L analogue), not from the closed form.
        let phidot = |conv: Convention, tt: f64| {
            let [wl, wi, ws] = st.omega_body_rad_per_day(tt);
            match conv {
                Convention::S => m * (i_l * wl * wl + i_i * wi * wi) / (i_l * i_l * wl * wl + i_i * i_i * wi * wi),
                Convention::L => m * (i_i * wi * wi + i_s * ws * ws) / (i_i * i_i * wi * wi + i_s * i_s * ws * ws),
            }
        };
        for conv in [Convention::L, Convention::S] {
            let half = 0.5 * p.psi_days;
            let mean = gauss_legendre(|tt| phidot(conv, tt), 0.0, half, PANELS_PER_HALF_PERIOD) / half;
            prop_assert!(rel(TAU / mean, p.phi_days(conv)) < QUADRATURE_REL_TOL, "P_phi_{conv}");
            let dphi = st.euler_angles(t, conv).phi_rad - st.euler_angles(0.0, conv).phi_rad;
            let panels = PANELS_PER_HALF_PERIOD * (1 + (t / half).ceil() as usize);
            let quad = gauss_legendre(|tt| phidot(conv, tt), 0.0, t, panels);
            prop_assert!((dphi - quad).abs() < QUADRATURE_REL_TOL * quad.abs().max(1.0), "phi_{conv}(t): {dphi} vs {quad}, P_psi {}", p.psi_days);
        }
    }

    /// from_omega reproduces any angular velocity (any signs) at t = 0, and (E, M) and (M^2/2E, E)
    /// give the same state.
    #[test]
    fn from_omega_round_trip(axes in shape(), w in prop::array::uniform3(-50.0f64..50.0)) {
        prop_assume!(w.iter().map(|v| v.abs()).sum::<f64>() > 1e-3);
        let body = Body::from_semi_axes_km(axes).unwrap();
        let st = match SpinState::from_omega(&body, w) {
            Ok(st) => st,
            Err(DynamicsError::Separatrix { .. }) => return Ok(()),
            Err(e) => panic!("{e}"),
        };
        let w0 = st.omega_body_rad_per_day(0.0);
        let norm = w.iter().map(|v| v * v).sum::<f64>().sqrt();
        // Close to the separatrix the time offset is ill-conditioned (the motion slows down
        // exponentially near the unstable point), so scale the tolerance with log(1/mc).
        let tol = 1e-13 * (1.0 + st.k2_complement().recip().ln().max(0.0));
        for k in 0..3 {
            prop_assert!((w0[k] - w[k]).abs() < tol * norm * 10.0, "component {k}: {} vs {}", w0[k], w[k]);
        }
        let st2 = SpinState::from_energy_momentum(&body, st.energy_km2_per_day2(), st.momentum_km2_per_day()).unwrap();
        prop_assert!(rel(st2.periods().psi_days, st.periods().psi_days) < 1e-9);
        prop_assert_eq!(st2.mode(), st.mode());
    }
}

fn gauss_legendre(f: impl Fn(f64) -> f64, a: f64, b: f64, panels: usize) -> f64 {
    // 10-point Gauss-Legendre nodes and weights on [-1, 1] (Abramowitz & Stegun 25.4.30).
    const X: [f64; 5] = [
        0.148_874_338_981_631_2,
        0.433_395_394_129_247_2,
        0.679_409_568_299_024_4,
        0.865_063_366_688_984_5,
        0.973_906_528_517_171_7,
    ];
    const W: [f64; 5] = [
        0.295_524_224_714_752_9,
        0.269_266_719_309_996_4,
        0.219_086_362_515_982,
        0.149_451_349_150_580_6,
        0.066_671_344_308_688_1,
    ];
    let h = (b - a) / panels as f64;
    let mut sum = 0.0;
    for j in 0..panels {
        let mid = a + (j as f64 + 0.5) * h;
        for k in 0..5 {
            let d = 0.5 * h * X[k];
            sum += W[k] * (f(mid - d) + f(mid + d));
        }
    }
    0.5 * h * sum
}

/// Principal-axis limits (A49, A52, A75, A78): at x = 0 exactly, and approached continuously.
#[test]
fn principal_axis_limits() {
    for axes in [[6.0, 5.0, 3.0], [6.0, 3.5, 3.0], [3.0, 2.0, 1.0]] {
        let body = Body::from_semi_axes_km(axes).unwrap();
        for mode in [Mode::Lam, Mode::Sam] {
            let st0 = state_at_x(&body, mode, 0.0);
            assert_eq!(st0.k2(), 0.0);
            assert!(st0.is_principal_axis());
            let b = st0.bounds();
            let p = st0.periods();
            assert!(
                rel(p.psi_days, b.psi_min_days) < PERIOD_REL_TOL,
                "{mode} A49/A75"
            );
            assert!(
                rel(p.phi_s_days, b.phi_s_min_days) < PERIOD_REL_TOL,
                "{mode} A52/A78"
            );
            assert!(
                rel(p.phi_l_days, b.phi_l_max_days) < PERIOD_REL_TOL,
                "{mode} P_phi_L max"
            );
            // Continuity: a tiny excitation changes the periods by O(x).
            let p1 = state_at_x(&body, mode, 1e-9).periods();
            assert!(rel(p1.psi_days, p.psi_days) < 1e-8);
            assert!(rel(p1.phi_s_days, p.phi_s_days) < 1e-8);
            // Angles and rates stay finite at the exact limit, in both conventions.
            for conv in [Convention::L, Convention::S] {
                for t in [0.0, 0.37, 5.0] {
                    let a = st0.euler_angles(t, conv);
                    let r = st0.euler_rates(t, conv);
                    assert!(
                        a.phi_rad.is_finite() && a.theta_rad.is_finite() && a.psi_rad.is_finite()
                    );
                    assert!(r.phi_dot_rad_per_day.is_finite() && r.psi_dot_rad_per_day.is_finite());
                }
            }
        }
    }
}

/// Symmetric tops have elementary closed forms (no elliptic functions): for symmetry axis with
/// moment I_3 and transverse moment I_1, phidot = M/I_1 and psidot = M cos(theta)(1/I_3 - 1/I_1).
#[test]
fn symmetric_tops_closed_form() {
    // Prolate (b = c): I_i = I_s, symmetry axis l, LAM only.
    let prolate = Body::from_semi_axes_km([6.0, 3.0, 3.0]).unwrap();
    let [i_l, i_i, _] = prolate.moments_km2();
    assert!(matches!(
        ratio_bound(&prolate, Mode::Sam, Convention::L),
        Err(DynamicsError::ModeUnavailable { .. })
    ));
    for x in [0.1, 0.5, 0.9] {
        let st = state_at_x(&prolate, Mode::Lam, x);
        assert_eq!(st.k2(), 0.0);
        let m = st.momentum_km2_per_day();
        let cos_th = st.euler_angles(0.3, Convention::L).theta_rad.cos();
        let p = st.periods();
        assert!(rel(p.phi_l_days, TAU * i_i / m) < PERIOD_REL_TOL);
        let psi_expected = TAU / (m * cos_th * (1.0 / i_l - 1.0 / i_i));
        assert!(
            rel(p.psi_days, psi_expected) < 1e-12,
            "{} vs {psi_expected}",
            p.psi_days
        );
    }
    // Oblate (a = b): I_l = I_i, symmetry axis s, SAM only.
    let oblate = Body::from_semi_axes_km([5.0, 5.0, 2.0]).unwrap();
    let [_, i_i, i_s] = oblate.moments_km2();
    assert!(matches!(
        SpinState::from_periods_l(&oblate, Mode::Lam, 0.2, 0.7),
        Err(DynamicsError::ModeUnavailable { .. })
    ));
    for x in [0.1, 0.5, 0.9] {
        let st = state_at_x(&oblate, Mode::Sam, x);
        let m = st.momentum_km2_per_day();
        let cos_th = st.euler_angles(0.3, Convention::S).theta_rad.cos();
        let p = st.periods();
        assert!(rel(p.phi_s_days, TAU * i_i / m) < PERIOD_REL_TOL);
        let psi_expected = TAU / (m * cos_th * (1.0 / i_i - 1.0 / i_s));
        assert!(rel(p.psi_days, psi_expected) < 1e-12);
        assert!(st.euler_rates(0.3, Convention::S).psi_dot_rad_per_day < 0.0);
    }
}

/// The four rotation states of Table 1 are recovered from their L-convention periods to 1e-12,
/// and from their S-convention periods too.
#[test]
fn inverse_problem_table1() {
    let cases = [
        (Mode::Lam, [6.0, 5.0, 3.0], 0.171, 0.493),
        (Mode::Lam, [6.0, 3.5, 3.0], 0.317, 0.377),
        (Mode::Sam, [6.0, 5.0, 3.0], 0.317, 0.692),
        (Mode::Sam, [6.0, 3.5, 3.0], 0.171, 0.613),
    ];
    for (mode, axes, p_phi_l, p_psi) in cases {
        let body = Body::from_semi_axes_km(axes).unwrap();
        let st = SpinState::from_periods_l(&body, mode, p_phi_l, p_psi).unwrap();
        assert_eq!(st.mode(), mode);
        let p = st.periods();
        assert!(
            rel(p.phi_l_days, p_phi_l) < INVERSE_REL_TOL,
            "{mode} {axes:?}: {}",
            p.phi_l_days
        );
        assert!(rel(p.psi_days, p_psi) < INVERSE_REL_TOL);
        let st_s = SpinState::from_periods_s(&body, mode, p.phi_s_days, p.psi_days).unwrap();
        let ps = st_s.periods();
        assert!(rel(ps.phi_l_days, p_phi_l) < INVERSE_REL_TOL);
        assert!(rel(st_s.m2e_km2(), st.m2e_km2()) < INVERSE_REL_TOL);
    }
}

/// Near the separatrix (1 - k^2 down to 1e-12 and beyond) the inverse problem still recovers its
/// inputs, and everything stays finite.
#[test]
fn near_separatrix() {
    let body = Body::from_semi_axes_km([6.0, 5.0, 3.0]).unwrap();
    for mode in [Mode::Lam, Mode::Sam] {
        for ratio in [10.0, 20.0, 40.0, 80.0] {
            let p_phi = 0.2;
            let st = SpinState::from_periods_l(&body, mode, p_phi, ratio * p_phi).unwrap();
            let p = st.periods();
            assert!(
                rel(p.phi_l_days, p_phi) < INVERSE_REL_TOL,
                "{mode} ratio {ratio}"
            );
            assert!(rel(p.psi_days, ratio * p_phi) < INVERSE_REL_TOL);
            assert!(st.k2_complement() > 0.0);
            for t in [0.0, 1.0, 100.0] {
                let w = st.omega_body_rad_per_day(t);
                assert!(w.iter().all(|v| v.is_finite()));
                // Energy and |M| are conserved by the closed form.
                let [i_l, i_i, i_s] = body.moments_km2();
                let e2 = i_l * w[0] * w[0] + i_i * w[1] * w[1] + i_s * w[2] * w[2];
                assert!(rel(e2, 2.0 * st.energy_km2_per_day2()) < 1e-12);
                let a = st.euler_angles(t, Convention::S);
                assert!(a.phi_rad.is_finite());
            }
        }
        let st = SpinState::from_periods_l(&body, mode, 0.2, 80.0 * 0.2).unwrap();
        assert!(
            st.k2_complement() < 1e-12,
            "{mode}: 1 - k^2 = {}",
            st.k2_complement()
        );
    }
}

#[test]
fn both_modes_reported() {
    let body = Body::from_semi_axes_km([6.0, 5.0, 3.0]).unwrap();
    // A ratio above both minima is met in both modes.
    let sols = solve_periods_l(&body, 0.171, 0.493 * 1.5);
    assert_eq!(sols.count(), 2);
    // LAM min (L) is about 2.04 for this shape, SAM min about 1.93: 1.98 is SAM only.
    let lam_min = ratio_bound(&body, Mode::Lam, Convention::L)
        .unwrap()
        .min_ratio;
    let sam_min = ratio_bound(&body, Mode::Sam, Convention::L)
        .unwrap()
        .min_ratio;
    let r = 0.5 * (lam_min + sam_min);
    let sols = solve_periods_l(&body, 1.0, r);
    assert_eq!(sols.count(), 1);
    assert!(
        sols.get(if lam_min > sam_min {
            Mode::Sam
        } else {
            Mode::Lam
        })
        .is_ok()
    );
}

#[test]
fn impossible_ratio_names_the_bound() {
    let body = Body::from_semi_axes_km([6.0, 5.0, 3.0]).unwrap();
    let err = SpinState::from_periods_l(&body, Mode::Lam, 0.3, 0.4).unwrap_err();
    match &err {
        DynamicsError::RatioBelowBound {
            bound,
            min_ratio,
            ratio,
            shortfall,
            ..
        } => {
            assert_eq!(*bound, "A57 with eq 12");
            assert!((min_ratio - ratio - shortfall).abs() < 1e-15);
        }
        other => panic!("unexpected {other}"),
    }
    let msg = err.to_string();
    assert!(
        msg.contains("A57") && msg.contains("below the minimum"),
        "{msg}"
    );
    let err = SpinState::from_periods_s(&body, Mode::Sam, 0.3, 0.5).unwrap_err();
    assert!(err.to_string().contains("A83"), "{err}");
}

#[test]
fn bad_input_errors() {
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            Body::from_semi_axes_km([6.0, bad, 3.0]),
            Err(DynamicsError::InvalidSemiAxis { index: 1, .. })
        ));
        assert!(matches!(
            Body::from_moments_km2([bad, 2.0, 3.0]),
            Err(DynamicsError::InvalidMoment { index: 0, .. })
        ));
        let body = Body::from_semi_axes_km([6.0, 5.0, 3.0]).unwrap();
        assert!(matches!(
            SpinState::from_periods_l(&body, Mode::Lam, bad, 0.5),
            Err(DynamicsError::InvalidPeriod {
                name: "P_phi_L",
                ..
            })
        ));
        assert!(matches!(
            SpinState::from_periods_s(&body, Mode::Lam, 0.1, bad),
            Err(DynamicsError::InvalidPeriod { name: "P_psi", .. })
        ));
        assert!(SpinState::from_energy_momentum(&body, bad, 1.0).is_err());
        assert!(SpinState::from_energy_momentum(&body, 1.0, bad).is_err());
        if !bad.is_finite() {
            assert!(SpinState::from_omega(&body, [1.0, bad, 0.0]).is_err());
        }
    }
    // Unordered moments are reordered, with the mapping reported.
    let body = Body::from_moments_km2([12.2, 6.8, 9.0]).unwrap();
    assert_eq!(body.moments_km2(), [6.8, 9.0, 12.2]);
    assert_eq!(body.axis_order(), [1, 2, 0]);
    // Triangle inequality.
    assert!(matches!(
        Body::from_moments_km2([1.0, 1.0, 2.5]),
        Err(DynamicsError::TriangleInequality { .. })
    ));
    let body = Body::from_semi_axes_km([6.0, 5.0, 3.0]).unwrap();
    let [i_l, i_i, i_s] = body.moments_km2();
    // Impossible state: M^2/2E outside [I_l, I_s].
    let e = SpinState::from_m2e(&body, i_s * 1.01, 1.0).unwrap_err();
    assert!(matches!(e, DynamicsError::ImpossibleState { .. }), "{e}");
    assert!(SpinState::from_m2e(&body, i_l * 0.99, 1.0).is_err());
    // The exact separatrix.
    assert!(matches!(
        SpinState::from_m2e(&body, i_i, 1.0),
        Err(DynamicsError::Separatrix { .. })
    ));
    assert!(matches!(
        SpinState::from_omega(&body, [0.0, 1.0, 0.0]),
        Err(DynamicsError::Separatrix { .. })
    ));
    assert!(matches!(
        SpinState::from_omega(&body, [0.0; 3]),
        Err(DynamicsError::InvalidOmega { .. })
    ));
    // Unknown mode and convention.
    assert!(matches!(
        "lambda".parse::<Mode>(),
        Err(DynamicsError::UnknownMode(_))
    ));
    assert_eq!("sam".parse::<Mode>().unwrap(), Mode::Sam);
    assert!("X".parse::<Convention>().is_err());
    // A sphere has no component periods.
    let sphere = Body::from_semi_axes_km([2.0, 2.0, 2.0]).unwrap();
    assert!(matches!(
        SpinState::from_omega(&sphere, [1.0, 2.0, 3.0]),
        Err(DynamicsError::Sphere { .. })
    ));
    assert!(matches!(
        SpinState::from_periods_l(&sphere, Mode::Lam, 0.1, 0.3),
        Err(DynamicsError::Sphere { .. })
    ));
}

/// The two conventions describe one attitude: the L-angles extracted from the attitude matrix
/// (docs/CONVENTIONS.md formulas on R P) equal the closed-form L-angles, and likewise for S, at many
/// times and both branches.
#[test]
fn closed_form_angles_match_attitude_extraction() {
    let body = Body::from_semi_axes_km([6.0, 3.5, 3.0]).unwrap();
    for mode in [Mode::Lam, Mode::Sam] {
        for x in [0.05, 0.5, 0.95] {
            for sign in [1.0, -1.0] {
                let w0 = state_at_x(&body, mode, x).omega_body_rad_per_day(0.4);
                let w = match mode {
                    Mode::Lam => [sign * w0[0], w0[1], sign * w0[2]],
                    Mode::Sam => [w0[0], sign * w0[1], sign * w0[2]],
                };
                let st = SpinState::from_omega(&body, w)
                    .unwrap()
                    .with_initial_phi(Convention::S, 0.7);
                for k in 0..50 {
                    let t = 0.13 * k as f64;
                    let r = st.attitude(t).matrix;
                    for conv in [Convention::S, Convention::L] {
                        let q = match conv {
                            Convention::S => r,
                            Convention::L => [0, 1, 2].map(|j| [r[j][1], r[j][2], r[j][0]]),
                        };
                        let a = st.euler_angles(t, conv);
                        assert!((q[2][2].clamp(-1.0, 1.0).acos() - a.theta_rad).abs() < 1e-7);
                        let psi = q[2][0].atan2(q[2][1]);
                        assert!(wrap(psi - a.psi_rad).abs() < 1e-9, "{mode} {conv} psi");
                        let phi = q[0][2].atan2(-q[1][2]);
                        assert!(
                            wrap(phi - a.phi_rad).abs() < 1e-9,
                            "{mode} {conv} phi at t={t}"
                        );
                    }
                }
                assert!(wrap(st.euler_angles(0.0, Convention::S).phi_rad - 0.7).abs() < 1e-15);
            }
        }
    }
}

fn wrap(a: f64) -> f64 {
    let w = a.rem_euclid(TAU);
    if w > PI { w - TAU } else { w }
}

/// The quaternion describes the same rotation as the matrix (rebuilt from it by the standard
/// formula), is unit, and has w >= 0; body_to_inertial maps the angular momentum onto +Z.
#[test]
fn quaternion_and_frame() {
    let body = Body::from_semi_axes_km([6.0, 5.0, 3.0]).unwrap();
    for mode in [Mode::Lam, Mode::Sam] {
        let st = state_at_x(&body, mode, 0.6);
        let [i_l, i_i, i_s] = body.moments_km2();
        for k in 0..200 {
            let t = 0.0371 * k as f64;
            let att = st.attitude(t);
            let [w, x, y, z] = att.quaternion();
            assert!(w >= 0.0);
            assert!((w * w + x * x + y * y + z * z - 1.0).abs() < 1e-15);
            let q = support::quat_to_matrix([w, x, y, z]);
            for (qr, ar) in q.iter().zip(&att.matrix) {
                for (qv, av) in qr.iter().zip(ar) {
                    assert!((qv - av).abs() < 1e-14);
                }
            }
            let om = st.omega_body_rad_per_day(t);
            let m_in = att.body_to_inertial([i_l * om[0], i_i * om[1], i_s * om[2]]);
            let m = st.momentum_km2_per_day();
            assert!(m_in[0].abs() < 1e-12 * m && m_in[1].abs() < 1e-12 * m);
            assert!((m_in[2] - m).abs() < 1e-12 * m);
        }
    }
}

/// The closed-form rates are the time derivatives of the closed-form angles (fourth-order central
/// differences with step h: error ~ h^4 f^(5)/30, below 1e-7 of the rate for h = 2e-4 P_psi even
/// for the peaked phidot of x = 0.9; rounding adds ~eps phi/h, ~1e-9 of the rate).
#[test]
fn rates_are_derivatives_of_angles() {
    for axes in [[6.0, 5.0, 3.0], [6.0, 3.5, 3.0]] {
        let body = Body::from_semi_axes_km(axes).unwrap();
        for mode in [Mode::Lam, Mode::Sam] {
            for x in [0.1, 0.5, 0.9] {
                let st = state_at_x(&body, mode, x);
                let h = 2e-4 * st.periods().psi_days;
                for conv in [Convention::L, Convention::S] {
                    for k in 0..40 {
                        let t = 0.0537 * k as f64;
                        let ang = |dt: f64| st.euler_angles(t + dt, conv);
                        let unwrap = |a: f64, b: f64| b + wrap(a - b);
                        let a0 = ang(0.0);
                        let d = |f: &dyn Fn(EulerAnglesLite) -> f64| {
                            let v = |s: f64| f(ang(s * h).into());
                            let c0 = f(a0.into());
                            let (p1, m1, p2, m2) = (
                                unwrap(v(1.0), c0),
                                unwrap(v(-1.0), c0),
                                unwrap(v(2.0), c0),
                                unwrap(v(-2.0), c0),
                            );
                            (8.0 * (p1 - m1) - (p2 - m2)) / (12.0 * h)
                        };
                        let r = st.euler_rates(t, conv);
                        let scale = st.momentum_km2_per_day() / body.moments_km2()[0];
                        let tol = 1e-7 * scale;
                        assert!(
                            (d(&|a| a.phi) - r.phi_dot_rad_per_day).abs() < tol,
                            "{mode} {conv} phidot {} vs {} x={x} t={t}",
                            d(&|a| a.phi),
                            r.phi_dot_rad_per_day
                        );
                        assert!(
                            (d(&|a| a.theta) - r.theta_dot_rad_per_day).abs() < tol,
                            "{mode} {conv} thetadot"
                        );
                        assert!(
                            (d(&|a| a.psi) - r.psi_dot_rad_per_day).abs() < tol,
                            "{mode} {conv} psidot"
                        );
                    }
                }
            }
        }
    }
}

#[derive(Clone, Copy)]
struct EulerAnglesLite {
    phi: f64,
    theta: f64,
    psi: f64,
}

impl From<tumble::dynamics::EulerAngles> for EulerAnglesLite {
    fn from(a: tumble::dynamics::EulerAngles) -> Self {
        EulerAnglesLite {
            phi: a.phi_rad,
            theta: a.theta_rad,
            psi: a.psi_rad,
        }
    }
}

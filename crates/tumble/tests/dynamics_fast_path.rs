//! The Fourier fast path for phi against the exact route (Carlson's R_J at every call).

use proptest::prelude::*;
use tumble::dynamics::{Body, Convention, Mode, SpinState};

/// phi is `rate (t + (c/taudot) Pi)`. The periodic part of Pi agrees between the routes to a few
/// eps (the series is truncated at the DFT noise floor), hence the absolute term. The secular part
/// is `2 j Pi(-n|m) + ...` on the exact route and `(Pi(-n|m)/K) tau` on the fast one: each carries a
/// relative error of a few eps (K, Pi, one division, the half-period count). The bound is relative
/// to the *terms* of the closed form, not to phi: in the L-convention c < 0 and the two terms
/// `rate t` and `rate (c/taudot) Pi` partly cancel, so phi can be smaller than either (a SAM case
/// found by proptest had 36 eps of phi). The terms are at most |rate t| and |phi| + |rate t|.
const PHI_ABS_TOL_RAD: f64 = 1e-13;
const PHI_REL_TOL: f64 = 32.0 * f64::EPSILON;

/// `M/Ia` of the convention (Ia = I_l for L, I_s for S; docs/CONVENTIONS.md), rad/day.
fn phi_rate(state: &SpinState, conv: Convention) -> f64 {
    let [i_l, _, i_s] = state.body().moments_km2();
    state.momentum_km2_per_day() / if conv == Convention::L { i_l } else { i_s }
}

/// The tolerance on phi at time t: relative to the size of the closed form's terms.
fn phi_tol(state: &SpinState, conv: Convention, t: f64, phi: f64) -> f64 {
    let secular = phi_rate(state, conv) * t;
    PHI_ABS_TOL_RAD + PHI_REL_TOL * (phi.abs() + 2.0 * secular)
}
/// Attitude matrix elements are sin/cos of phi times functions of the (shared) body rates, so they
/// differ by the phi difference plus rounding.
const MATRIX_ROUNDING: f64 = 1e-14;

fn state(axes: [f64; 3], mode: Mode, x: f64) -> SpinState {
    let body = Body::from_semi_axes_km(axes).unwrap();
    let [i_l, i_i, i_s] = body.moments_km2();
    let m2e = match mode {
        Mode::Lam => i_l + x * (i_i - i_l),
        Mode::Sam => i_s - x * (i_s - i_i),
    };
    SpinState::from_m2e(&body, m2e, 2000.0).unwrap()
}

proptest! {
    // A fixed seed: every run (and CI) draws the same cases; failures found are kept in the
    // .proptest-regressions file beside this one.
    #![proptest_config(ProptestConfig { cases: 128, rng_seed: proptest::test_runner::RngSeed::Fixed(20261212), ..ProptestConfig::default() })]
    #[test]
    fn fast_path_matches_exact(
        a in 1.0f64..10.0, q1 in 0.2f64..0.98, q2 in 0.2f64..0.98,
        sam in any::<bool>(), x in 0.0f64..0.999, t in 0.0f64..30.0,
    ) {
        let mode = if sam { Mode::Sam } else { Mode::Lam };
        let fast = state([a, a * q1, a * q1 * q2], mode, x);
        let exact = fast.exact_reference();
        prop_assert!(!exact.uses_fast_path());
        for conv in [Convention::L, Convention::S] {
            let pf = fast.euler_angles(t, conv).phi_rad;
            let pe = exact.euler_angles(t, conv).phi_rad;
            prop_assert!((pf - pe).abs() <= phi_tol(&exact, conv, t, pe),
                "{mode} {conv} x={x} t={t}: {pf} vs {pe} (diff {:e})", pf - pe);
        }
        // The attitude is composed in the S-convention in LAM and in the L-convention in SAM.
        let conv = if sam { Convention::L } else { Convention::S };
        let phi = exact.euler_angles(t, conv).phi_rad;
        let tol = phi_tol(&exact, conv, t, phi) + MATRIX_ROUNDING;
        let rf = fast.attitude(t).matrix;
        let re = exact.attitude(t).matrix;
        for j in 0..3 {
            for k in 0..3 {
                prop_assert!((rf[j][k] - re[j][k]).abs() < tol);
            }
        }
    }
}

/// The paper's states all take the fast path (so the benchmarks measure it).
#[test]
fn paper_states_use_fast_path() {
    for (mode, axes, p_phi, p_psi) in [
        (Mode::Lam, [6.0, 5.0, 3.0], 0.171, 0.493),
        (Mode::Lam, [6.0, 3.5, 3.0], 0.317, 0.377),
        (Mode::Sam, [6.0, 5.0, 3.0], 0.317, 0.692),
        (Mode::Sam, [6.0, 3.5, 3.0], 0.171, 0.613),
    ] {
        let body = Body::from_semi_axes_km(axes).unwrap();
        let st = SpinState::from_periods_l(&body, mode, p_phi, p_psi).unwrap();
        assert!(st.uses_fast_path(), "{mode} {axes:?}");
    }
}

//! The Fourier fast path for phi against the exact route (Carlson's R_J at every call).

use proptest::prelude::*;
use tumble::dynamics::{Body, Convention, Mode, SpinState};

/// phi is `rate (t + (c/taudot) Pi)`. The periodic part of Pi agrees between the routes to a few
/// eps (the series is truncated at the DFT noise floor), hence the absolute term. The secular part
/// is `2 j Pi(-n|m) + ...` on the exact route and `(Pi(-n|m)/K) tau` on the fast one: each carries a
/// relative error of a few eps (K, Pi, one division, the half-period count), which after ~1e4 rad
/// of phase over 30 days is a few tens of eps of phi itself, hence the relative term.
const PHI_ABS_TOL_RAD: f64 = 1e-13;
const PHI_REL_TOL: f64 = 32.0 * f64::EPSILON;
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
    #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]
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
            prop_assert!((pf - pe).abs() <= PHI_ABS_TOL_RAD + PHI_REL_TOL * pe.abs(),
                "{mode} {conv} x={x} t={t}: {pf} vs {pe} (diff {:e})", pf - pe);
        }
        // The attitude is composed in the S-convention in LAM and in the L-convention in SAM.
        let phi = exact.euler_angles(t, if sam { Convention::L } else { Convention::S }).phi_rad;
        let tol = PHI_ABS_TOL_RAD + PHI_REL_TOL * phi.abs() + MATRIX_ROUNDING;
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

//! Unit tests: error cases and a few exact values. Accuracy against tables is in
//! `tests/elliptic_accuracy.rs`.

use super::*;
use std::f64::consts::{FRAC_PI_2, PI};

#[test]
fn parameter_errors() {
    assert!(matches!(
        Jacobi::new(1.0),
        Err(EllipticError::ParameterOutOfRange { .. })
    ));
    assert!(matches!(
        Jacobi::new(-0.1),
        Err(EllipticError::ParameterOutOfRange { .. })
    ));
    assert!(matches!(
        Jacobi::new(f64::NAN),
        Err(EllipticError::NonFinite { .. })
    ));
    assert!(matches!(
        Jacobi::from_mc(0.0),
        Err(EllipticError::ComplementOutOfRange { .. })
    ));
    assert!(matches!(
        Jacobi::from_mc(1.5),
        Err(EllipticError::ComplementOutOfRange { .. })
    ));
    assert!(matches!(
        Jacobi::from_mc(-1e-300),
        Err(EllipticError::ComplementOutOfRange { .. })
    ));
    assert!(matches!(
        Jacobi::from_mc(f64::INFINITY),
        Err(EllipticError::NonFinite { .. })
    ));
    assert!(matches!(
        ellipk(1.0),
        Err(EllipticError::ParameterOutOfRange { .. })
    ));
    assert!(matches!(
        ellipe_mc(0.0),
        Err(EllipticError::ComplementOutOfRange { .. })
    ));
    assert!(matches!(
        sn_cn_dn(f64::NAN, 0.5),
        Err(EllipticError::NonFinite { what: "u", .. })
    ));
    assert!(matches!(
        sn_cn_dn_mc(1.0, f64::NAN),
        Err(EllipticError::NonFinite { .. })
    ));
    assert!(matches!(
        ellipf_inc_mc(f64::INFINITY, 0.5),
        Err(EllipticError::NonFinite { .. })
    ));
}

#[test]
fn characteristic_errors() {
    for n in [1.0, 1.5, 1e300] {
        assert!(matches!(
            ellippi(n, 0.5),
            Err(EllipticError::CharacteristicOutOfRange { .. })
        ));
        assert!(matches!(
            ellippi_inc_mc(n, 0.3, 0.5),
            Err(EllipticError::CharacteristicOutOfRange { .. })
        ));
        let j = Jacobi::new(0.5).unwrap();
        assert!(j.complete_pi(n).is_err());
    }
    assert!(matches!(
        ellippi(f64::NAN, 0.5),
        Err(EllipticError::NonFinite { .. })
    ));
    assert!(matches!(
        ellippi_inc_mc(-1.0, f64::NAN, 0.5),
        Err(EllipticError::NonFinite { .. })
    ));
}

#[test]
fn m_zero_is_circular() {
    let j = Jacobi::new(0.0).unwrap();
    assert_eq!(j.quarter_period(), FRAC_PI_2);
    for u in [0.0, 0.1, 1.0, 3.0, -7.5, 100.0] {
        let f = j.sn_cn_dn(u);
        assert!((f.sn - u.sin()).abs() <= 2e-16 * u.abs().max(1.0), "u={u}");
        assert!((f.cn - u.cos()).abs() <= 2e-16 * u.abs().max(1.0), "u={u}");
        assert_eq!(f.dn, 1.0);
        assert!((j.am(u) - u).abs() <= 4e-16 * u.abs().max(1.0), "u={u}");
    }
    assert_eq!(ellipe(0.0).unwrap(), FRAC_PI_2);
    assert!((ellippi(0.5, 0.0).unwrap() - PI / (2.0 * 0.5f64.sqrt())).abs() < 1e-15);
    assert!((ellippi(-3.0, 0.0).unwrap() - PI / 4.0).abs() < 1e-15);
}

#[test]
fn tiny_mc_is_finite() {
    for mc in [1e-12, 1e-100, 1e-300, 5e-324] {
        let j = Jacobi::from_mc(mc).unwrap();
        let k = j.quarter_period();
        let expect = (4.0 / mc.sqrt()).ln();
        assert!(
            k.is_finite() && (k - expect).abs() < 1e-6 * expect,
            "mc={mc} K={k}"
        );
        for u in [0.0, 0.5, k, 3.0 * k + 0.25, -1e4] {
            let f = j.sn_cn_dn(u);
            assert!(
                f.sn.is_finite() && f.cn.is_finite() && f.dn.is_finite(),
                "mc={mc} u={u}"
            );
            assert!(j.am(u).is_finite() && j.e_am(u).is_finite());
            let p = j.complete_pi(-2.0).unwrap();
            assert!(j.pi_am(-2.0, p, u).is_finite());
        }
        assert!(ellipe_mc(mc).unwrap().is_finite());
        assert!(ellipf_inc_mc(FRAC_PI_2, mc).unwrap().is_finite());
    }
}

#[test]
fn huge_and_nonfinite_arguments_do_not_panic() {
    let j = Jacobi::new(0.7).unwrap();
    for u in [1e300, -1e300, f64::MAX] {
        let f = j.sn_cn_dn(u);
        assert!(f.sn.is_finite() && f.cn.is_finite() && f.dn.is_finite());
    }
    let f = j.sn_cn_dn(f64::NAN);
    assert!(f.sn.is_nan());
    assert!(j.am(f64::INFINITY).is_nan() || j.am(f64::INFINITY).is_infinite());
}

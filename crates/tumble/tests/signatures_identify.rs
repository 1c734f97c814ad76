//! Identification of synthetic peak lists with known answers: the paper's four Table-1 states,
//! random frequencies, near-coincidences, and bad input.

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;
use tumble::dynamics::{Body, Mode, SpinState};
use tumble::signatures::{
    BaseFrequencies, Combination, Identification, IdentifyOptions, Label, MISFIT_FLOOR_FRACTION,
    SignatureError, combination, identify,
};

/// 60 days of data: resolution 1/60 c/d, tolerance 1/120 c/d.
const RESOLUTION_CPD: f64 = 1.0 / 60.0;

fn table1_bases() -> Vec<(&'static str, BaseFrequencies)> {
    [
        ("LAM 6x5x3", Mode::Lam, [6.0, 5.0, 3.0], 0.171, 0.493),
        ("LAM 6x3.5x3", Mode::Lam, [6.0, 3.5, 3.0], 0.317, 0.377),
        ("SAM 6x5x3", Mode::Sam, [6.0, 5.0, 3.0], 0.317, 0.692),
        ("SAM 6x3.5x3", Mode::Sam, [6.0, 3.5, 3.0], 0.171, 0.613),
    ]
    .into_iter()
    .map(|(name, mode, axes, p_phi_l, p_psi)| {
        let body = Body::from_semi_axes_km(axes).unwrap();
        let state = SpinState::from_periods_l(&body, mode, p_phi_l, p_psi).unwrap();
        let p = state.periods();
        let base = BaseFrequencies::from_periods(&p);
        // Eq (10) against the dynamics' own P_phi_S (computed there from its own quadrature).
        assert!(
            (base.f_phi_s_cpd() * p.phi_s_days - 1.0).abs() < 1e-12,
            "{name}"
        );
        (name, base)
    })
    .collect()
}

/// `(n, m, |f|)` of every combination in the default range, both signs, by direct evaluation.
fn all_freqs(base: &BaseFrequencies) -> Vec<(i32, i32, f64)> {
    let mut v = Vec::new();
    for n in -4..=4 {
        for m in -4..=4 {
            if (n, m) != (0, 0) {
                let f = n as f64 * base.f_phi_l_cpd + m as f64 * base.f_psi_cpd;
                v.push((n, m, f.abs()));
            }
        }
    }
    v
}

fn named(id: &Identification) -> &Combination {
    match id {
        Identification::Named(c) => c,
        other => panic!("expected a named peak, got {other:?}"),
    }
}

/// The six labels, with both conventions' descriptions as printed in the paper's Table 2.
const TABLE2: [(Label, i32, i32, &str, &str); 6] = [
    (Label::A, 1, 0, "1/P_phi_L", "1/P_phi_S - 1/P_psi"),
    (Label::B, 2, 0, "2/P_phi_L", "2/P_phi_S - 2/P_psi"),
    (Label::C, 0, 2, "2/P_psi", "2/P_psi"),
    (Label::D, 1, 1, "1/P_phi_L + 1/P_psi", "1/P_phi_S"),
    (Label::E, 2, 2, "2/P_phi_L + 2/P_psi", "2/P_phi_S"),
    (Label::F, 1, 2, "1/P_phi_L + 2/P_psi", "1/P_phi_S + 1/P_psi"),
];

#[test]
fn table2_labels_in_the_four_states() {
    let opts = IdentifyOptions::for_resolution(RESOLUTION_CPD);
    for (name, base) in table1_bases() {
        // Offsets of up to 0.6 tolerance, both signs: within tolerance but above the floor.
        let offsets = [0.6, -0.4, 0.2, -0.6, 0.0, 0.5];
        let peaks: Vec<(f64, f64)> = TABLE2
            .iter()
            .zip(offsets)
            .enumerate()
            .map(|(k, (&(_, n, m, _, _), o))| {
                let f = n as f64 * base.f_phi_l_cpd + m as f64 * base.f_psi_cpd;
                (f + o * opts.tolerance_cpd, 1.0 + k as f64)
            })
            .collect();
        // Known answer only where the line is isolated: no other combination within 3 tolerances.
        for &(label, n, m, _, _) in &TABLE2 {
            let f = n as f64 * base.f_phi_l_cpd + m as f64 * base.f_psi_cpd;
            let nearest = all_freqs(&base)
                .into_iter()
                .filter(|&(a, b, _)| (a, b) != (n, m) && (a, b) != (-n, -m))
                .map(|(_, _, g)| (g - f).abs())
                .fold(f64::INFINITY, f64::min);
            assert!(nearest > 3.0 * opts.tolerance_cpd, "{name} {label}");
        }
        let ids = identify(&peaks, &base, &opts).unwrap();
        assert_eq!(ids.len(), 6);
        for ((id, &(label, n, m, dl, ds)), (&(f, p), o)) in
            ids.iter().zip(&TABLE2).zip(peaks.iter().zip(offsets))
        {
            let c = named(&id.identification);
            assert_eq!((c.n_l, c.m_l), (n, m), "{name} {label}");
            assert_eq!((c.n_s, c.m_s), (n, m - n), "{name} {label}");
            assert_eq!(c.label, Some(label), "{name}");
            assert_eq!(c.description_l, dl, "{name} {label}");
            assert_eq!(c.description_s, ds, "{name} {label}");
            assert_eq!((id.freq_cpd, id.power), (f, p));
            assert!((id.relative_power - p / 6.0).abs() < 1e-15);
            let misfit = id.misfit_cpd.unwrap();
            assert!(
                (misfit - (o * opts.tolerance_cpd).abs()).abs() < 1e-12,
                "{name} {label}"
            );
        }
    }
}

/// Every isolated combination of the default range (including psi harmonics and folded negative
/// ones) is named with its own (n, m), sign-folded so that the frequency is positive.
#[test]
fn every_isolated_combination_is_named() {
    let opts = IdentifyOptions::for_resolution(RESOLUTION_CPD);
    for (name, base) in table1_bases() {
        let freqs = all_freqs(&base);
        let mut checked = 0;
        for &(n, m, f) in &freqs {
            let signed = n as f64 * base.f_phi_l_cpd + m as f64 * base.f_psi_cpd;
            if signed < 0.0 {
                continue; // its mirror (-n, -m) is the same peak
            }
            let isolated = freqs
                .iter()
                .filter(|&&(a, b, _)| (a, b) != (n, m) && (a, b) != (-n, -m))
                .all(|&(_, _, g)| (g - f).abs() > 3.0 * opts.tolerance_cpd);
            if !isolated {
                continue;
            }
            let ids = identify(&[(f - 0.7 * opts.tolerance_cpd, 1.0)], &base, &opts).unwrap();
            let c = named(&ids[0].identification);
            assert_eq!((c.n_l, c.m_l), (n, m), "{name}");
            assert!((c.freq_cpd - f).abs() < 1e-12);
            assert_eq!(c.label, Label::of(n, m));
            checked += 1;
        }
        // 40 canonical combinations (one of each +- pair of the 80); none is crowded here.
        eprintln!("{name}: {checked} of 40 isolated");
        assert_eq!(checked, 40, "{name}");
    }
    // A folded one, written out: in LAM 6x5x3, 3/P_psi - 1/P_phi_L = 0.236 c/d.
    let (_, base) = &table1_bases()[0];
    let f = 3.0 * base.f_psi_cpd - base.f_phi_l_cpd;
    assert!((f - 0.2365).abs() < 1e-3);
    let ids = identify(&[(f, 1.0)], base, &opts).unwrap();
    let c = named(&ids[0].identification);
    assert_eq!((c.n_l, c.m_l, c.n_s, c.m_s), (-1, 3, -1, 4));
    assert_eq!(c.description_l, "-1/P_phi_L + 3/P_psi");
    assert_eq!(c.description_s, "-1/P_phi_S + 4/P_psi");
    assert_eq!(c.label, None);
}

/// Random frequencies: unexplained exactly when no combination is within the tolerance.
#[test]
fn random_frequencies_unexplained_unless_within_tolerance() {
    let opts = IdentifyOptions::for_resolution(RESOLUTION_CPD);
    let mut rng = Pcg64::seed_from_u64(5);
    for (name, base) in table1_bases() {
        let freqs = all_freqs(&base);
        let peaks: Vec<(f64, f64)> = (0..2000)
            .map(|_| (rng.random_range(0.0..40.0), rng.random_range(0.0..1.0)))
            .collect();
        let ids = identify(&peaks, &base, &opts).unwrap();
        let mut unexplained = 0;
        for (id, &(f, _)) in ids.iter().zip(&peaks) {
            let nearest = freqs
                .iter()
                .map(|&(_, _, g)| (g - f).abs())
                .fold(f64::INFINITY, f64::min);
            if nearest > opts.tolerance_cpd {
                assert_eq!(id.identification, Identification::Unexplained, "{name} {f}");
                assert_eq!(id.misfit_cpd, None);
                unexplained += 1;
            } else {
                assert_ne!(id.identification, Identification::Unexplained, "{name} {f}");
                assert!((id.misfit_cpd.unwrap() - nearest).abs() < 1e-12);
            }
        }
        // ~40 canonical lines below 40 c/d with windows of 2 tol = 1/60: ~2 % explained.
        assert!(
            unexplained > 1800 && unexplained < 2000,
            "{name}: {unexplained}"
        );
    }
}

/// Base frequencies with `f_phi_L = 2 f_psi + delta`: A (1, 0) and C (0, 2) are `delta` apart.
fn near_coincident(delta_cpd: f64) -> BaseFrequencies {
    let f_psi = 1.0 / 0.493;
    BaseFrequencies::new(2.0 * f_psi + delta_cpd, f_psi).unwrap()
}

fn nm(list: &[Combination]) -> Vec<(i32, i32)> {
    list.iter().map(|c| (c.n_l, c.m_l)).collect()
}

/// A near-commensurate base makes a whole family `2 f_psi + k delta` (k = -1: (-1, 4), 0: C,
/// 1: A, 2: (2, -2), 3: (3, -4)); the expected lists below follow from that by hand.
#[test]
fn near_coincidences_are_ambiguous() {
    let opts = IdentifyOptions::for_resolution(RESOLUTION_CPD);
    let tol = opts.tolerance_cpd;
    // The floor makes ratio x floor = 0.5 tol the reach of an exact hit.
    assert_eq!(opts.ambiguity_ratio * MISFIT_FLOOR_FRACTION, 0.5);
    let delta = 0.3 * tol;
    let base = near_coincident(delta);
    let f_c = 2.0 * base.f_psi_cpd;
    let cases = [
        // On A: C and (2, -2) at delta = 0.3 tol; (-1, 4), (3, -4) at 0.6 tol are out.
        (f_c + delta, vec![(1, 0), (0, 2), (2, -2)]),
        // Midway between C and A: misfits 0.15 (A, C), 0.45 ((-1, 4), (2, -2)); listed by order.
        (f_c + 0.5 * delta, vec![(1, 0), (0, 2), (2, -2), (-1, 4)]),
        // On C: A and (-1, 4) at 0.3 tol.
        (f_c, vec![(1, 0), (0, 2), (-1, 4)]),
    ];
    for (f, expected) in cases {
        let ids = identify(&[(f, 1.0)], &base, &opts).unwrap();
        match &ids[0].identification {
            Identification::Ambiguous(list) => assert_eq!(nm(list), expected, "{f}"),
            other => panic!("{f}: {other:?}"),
        }
    }
    // The same family one step up: 1/P_phi_S = 3 f_psi + delta. D (order 1 in S) comes first.
    let ids = identify(&[(base.f_phi_s_cpd(), 1.0)], &base, &opts).unwrap();
    match &ids[0].identification {
        Identification::Ambiguous(list) => {
            assert_eq!(nm(list), vec![(1, 1), (0, 3), (2, -1)]);
            assert_eq!(list[0].label, Some(Label::D));
            assert_eq!(list[0].description_s, "1/P_phi_S");
        }
        other => panic!("{other:?}"),
    }
    // Exactly coincident (commensurate base): equally good, ambiguous.
    let base = near_coincident(0.0);
    let ids = identify(&[(base.f_phi_l_cpd, 1.0)], &base, &opts).unwrap();
    assert!(
        matches!(&ids[0].identification, Identification::Ambiguous(l) if nm(l)[..2] == [(1, 0), (0, 2)])
    );

    // 0.9 tol apart: the ratio decides.
    let base = near_coincident(0.9 * tol);
    let f_a = base.f_phi_l_cpd;
    let f_c = 2.0 * base.f_psi_cpd;
    // Misfits 0.5 (A) and 0.4 tol (C): within a factor 2.
    let ids = identify(&[(f_a - 0.5 * tol, 1.0)], &base, &opts).unwrap();
    match &ids[0].identification {
        Identification::Ambiguous(list) => assert_eq!(nm(list), vec![(1, 0), (0, 2)]),
        other => panic!("{other:?}"),
    }
    // On A: C and (2, -2) at 0.9 tol > 0.5 tol: named.
    let ids = identify(&[(f_a, 1.0)], &base, &opts).unwrap();
    assert_eq!(named(&ids[0].identification).label, Some(Label::A));
    let ids = identify(&[(f_c + 0.1 * tol, 1.0)], &base, &opts).unwrap();
    assert_eq!(named(&ids[0].identification).label, Some(Label::C));
    // A ratio of 4 reaches 1.0 tol from an exact hit: the same peak is ambiguous again.
    let wide = IdentifyOptions {
        ambiguity_ratio: 4.0,
        ..opts
    };
    let ids = identify(&[(f_a, 1.0)], &base, &wide).unwrap();
    match &ids[0].identification {
        Identification::Ambiguous(list) => assert_eq!(nm(list), vec![(1, 0), (0, 2), (2, -2)]),
        other => panic!("{other:?}"),
    }
}

#[test]
fn combination_in_both_conventions() {
    let base = BaseFrequencies::new(3.0, 0.5).unwrap();
    assert_eq!(base.f_phi_s_cpd(), 3.5);
    let c = combination(2, -3, &base);
    assert_eq!((c.n_s, c.m_s), (2, -5));
    assert_eq!(c.freq_cpd, 4.5);
    // Same frequency in the S form: 2 * 3.5 - 5 * 0.5.
    assert_eq!(2.0 * base.f_phi_s_cpd() - 5.0 * base.f_psi_cpd, c.freq_cpd);
    assert_eq!(c.description_l, "2/P_phi_L - 3/P_psi");
    assert_eq!(c.description_s, "2/P_phi_S - 5/P_psi");
    assert_eq!(c.label, None);
    assert_eq!(combination(0, 4, &base).description_s, "4/P_psi");
    for (label, n, m, _, _) in TABLE2 {
        assert_eq!(label.nm_l(), (n, m));
        assert_eq!(combination(n, m, &base).label, Some(label));
    }
    assert!(
        identify(&[], &base, &IdentifyOptions::for_resolution(0.01))
            .unwrap()
            .is_empty()
    );
    // All powers zero: relative power 0, not NaN.
    let ids = identify(&[(3.0, 0.0)], &base, &IdentifyOptions::for_resolution(0.01)).unwrap();
    assert_eq!(ids[0].relative_power, 0.0);
}

#[test]
fn bad_input_is_a_typed_error() {
    for (f_phi, f_psi) in [
        (0.0, 1.0),
        (-1.0, 1.0),
        (f64::NAN, 1.0),
        (1.0, f64::INFINITY),
    ] {
        assert!(matches!(
            BaseFrequencies::new(f_phi, f_psi),
            Err(SignatureError::InvalidBaseFrequency { .. })
        ));
    }
    let good = BaseFrequencies::new(2.0, 1.0).unwrap();
    let opts = IdentifyOptions::for_resolution(0.01);
    // Unchecked struct literal: identify checks it.
    let bad_base = BaseFrequencies {
        f_phi_l_cpd: 1.0,
        f_psi_cpd: f64::NAN,
    };
    assert!(matches!(
        identify(&[(1.0, 1.0)], &bad_base, &opts),
        Err(SignatureError::InvalidBaseFrequency {
            name: "f_psi_cpd",
            ..
        })
    ));
    let bad_opts = [
        IdentifyOptions {
            tolerance_cpd: 0.0,
            ..opts
        },
        IdentifyOptions {
            tolerance_cpd: f64::NAN,
            ..opts
        },
        IdentifyOptions { max_n: -1, ..opts },
        IdentifyOptions { max_m: 65, ..opts },
        IdentifyOptions {
            max_n: 0,
            max_m: 0,
            ..opts
        },
        IdentifyOptions {
            ambiguity_ratio: 0.5,
            ..opts
        },
        IdentifyOptions {
            ambiguity_ratio: f64::NAN,
            ..opts
        },
        IdentifyOptions::for_resolution(-1.0),
    ];
    for o in bad_opts {
        assert!(
            matches!(
                identify(&[(1.0, 1.0)], &good, &o),
                Err(SignatureError::InvalidOption { .. })
            ),
            "{o:?}"
        );
    }
    for (k, peak) in [
        (-1.0, 1.0),
        (f64::NAN, 1.0),
        (1.0, -1.0),
        (1.0, f64::INFINITY),
    ]
    .into_iter()
    .enumerate()
    {
        let peaks = [(1.0, 1.0), peak];
        match identify(&peaks, &good, &opts) {
            Err(SignatureError::InvalidPeak { index, .. }) => assert_eq!(index, 1, "case {k}"),
            other => panic!("case {k}: {other:?}"),
        }
    }
}

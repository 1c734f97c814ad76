//! Scattering laws against independent routes: a literal transcription of the HAPKE.md formulas
//! (both roughness branches, psi given directly), analytic limits, reciprocity, analytic
//! disk integrals, parameter validation.

use std::f64::consts::PI;

use tumble::scattering::{
    HFunction, HapkeParams, ScatteringError, ScatteringLaw, TwoTermHg,
    disk_integrated_phase_function, disk_integrated_phase_function_with_nodes,
};

/// Relative difference, with a floor so that exact zeros compare.
fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs()).max(1e-300)
}

/// Which branch of Hapke's roughness formulas to evaluate.
#[derive(Clone, Copy)]
enum Branch {
    IncidenceSmaller,
    EmissionSmaller,
}

/// The phase angle of the geometry (i, e, psi).
fn alpha_of(i: f64, e: f64, psi: f64) -> f64 {
    (i.cos() * e.cos() + i.sin() * e.sin() * psi.cos())
        .clamp(-1.0, 1.0)
        .acos()
}

/// HAPKE.md's formulas written out as printed, angles in, for one chosen branch. Returns
/// `(r, S)`. Only for i, e in [0, 90) deg; the 1981 H function. `alpha` is passed in rather than
/// recomputed: near alpha = 0 the acos is ill-conditioned and the narrow surge (h = 0.025) turns
/// its 1e-8 error into 1e-7 in r.
fn reference(p: &HapkeParams, i: f64, e: f64, psi: f64, alpha: f64, branch: Branch) -> (f64, f64) {
    let g = p.g;
    let pp = (1.0 - g * g) / (1.0 + 2.0 * g * alpha.cos() + g * g).powf(1.5);
    let b = if p.h == 0.0 {
        0.0
    } else {
        p.b0 / (1.0 + (alpha / 2.0).tan() / p.h)
    };
    let gamma = (1.0 - p.w).sqrt();
    let h = |x: f64| (1.0 + 2.0 * x) / (1.0 + 2.0 * x * gamma);
    let tb = p.theta_bar_rad;
    let (mu0, mu) = (i.cos(), e.cos());
    if tb == 0.0 {
        let r = p.w / (4.0 * PI) * mu0 / (mu0 + mu) * ((1.0 + b) * pp - 1.0 + h(mu0) * h(mu));
        return (r, 1.0);
    }
    let chi = 1.0 / (1.0 + PI * tb.tan().powi(2)).sqrt();
    // cot x = 1/tan x is infinite at x = 0, where E1 = E2 = 0.
    let e1 = |x: f64| {
        if x == 0.0 {
            0.0
        } else {
            (-(2.0 / PI) / tb.tan() / x.tan()).exp()
        }
    };
    let e2 = |x: f64| {
        if x == 0.0 {
            0.0
        } else {
            (-(1.0 / PI) / (tb.tan() * x.tan()).powi(2)).exp()
        }
    };
    let f = if psi >= PI {
        0.0
    } else {
        (-2.0 * (psi / 2.0).tan()).exp()
    };
    let eta = |x: f64| chi * (x.cos() + x.sin() * tb.tan() * e2(x) / (2.0 - e1(x)));
    let s2 = (psi / 2.0).sin().powi(2);
    let (mu0e, mue, s) = match branch {
        Branch::IncidenceSmaller => {
            let d = 2.0 - e1(e) - (psi / PI) * e1(i);
            let mu0e = chi * (i.cos() + i.sin() * tb.tan() * (psi.cos() * e2(e) + s2 * e2(i)) / d);
            let mue = chi * (e.cos() + e.sin() * tb.tan() * (e2(e) - s2 * e2(i)) / d);
            let s = (mue / eta(e)) * (mu0 / eta(i)) * chi / (1.0 - f + f * chi * mu0 / eta(i));
            (mu0e, mue, s)
        }
        Branch::EmissionSmaller => {
            let d = 2.0 - e1(i) - (psi / PI) * e1(e);
            let mu0e = chi * (i.cos() + i.sin() * tb.tan() * (e2(i) - s2 * e2(e)) / d);
            let mue = chi * (e.cos() + e.sin() * tb.tan() * (psi.cos() * e2(i) + s2 * e2(e)) / d);
            let s = (mue / eta(e)) * (mu0 / eta(i)) * chi / (1.0 - f + f * chi * mu / eta(e));
            (mu0e, mue, s)
        }
    };
    let r = p.w / (4.0 * PI) * mu0e / (mu0e + mue) * ((1.0 + b) * pp - 1.0 + h(mu0e) * h(mue)) * s;
    (r, s)
}

fn reference_auto(p: &HapkeParams, i: f64, e: f64, psi: f64, alpha: f64) -> f64 {
    let branch = if i <= e {
        Branch::IncidenceSmaller
    } else {
        Branch::EmissionSmaller
    };
    reference(p, i, e, psi, alpha, branch).0
}

fn grid() -> impl Iterator<Item = (f64, f64, f64)> {
    let angles = [0.0, 1.0, 10.0, 30.0, 45.0, 60.0, 75.0, 85.0, 89.0];
    let psis = [0.0, 5.0, 10.0, 45.0, 90.0, 135.0, 170.0, 179.0, 180.0];
    angles.into_iter().flat_map(move |i| {
        angles.into_iter().flat_map(move |e| {
            psis.into_iter()
                .map(move |psi| (f64::to_radians(i), f64::to_radians(e), f64::to_radians(psi)))
        })
    })
}

fn rough_sets() -> Vec<HapkeParams> {
    vec![
        HapkeParams::c_type(),
        HapkeParams::s_type(),
        HapkeParams {
            w: 0.9,
            g: 0.3,
            h: 0.1,
            b0: 0.5,
            theta_bar_rad: 45f64.to_radians(),
            ..HapkeParams::c_type()
        },
    ]
}

/// psi as HAPKE.md defines it from the phase angle: `cos alpha = mu0 mu + sin i sin e cos psi`,
/// clamped; 0 where it is undefined (i = 0 or e = 0). The sines come from the cosines, as a
/// renderer has them: near psi = 0 one ulp in a sine moves psi by ~1e-8.
fn psi_from_alpha(i: f64, e: f64, alpha: f64) -> f64 {
    let (mu0, mu) = (i.cos(), e.cos());
    let s = (1.0 - mu0 * mu0).sqrt() * (1.0 - mu * mu).sqrt();
    if s == 0.0 {
        return 0.0;
    }
    ((alpha.cos() - mu0 * mu) / s).clamp(-1.0, 1.0).acos()
}

#[test]
fn rough_hapke_matches_the_literal_formulas() {
    for p in rough_sets() {
        let law = ScatteringLaw::Hapke(p.clone());
        for (i, e, psi) in grid() {
            let cos_alpha = (i.cos() * e.cos() + i.sin() * e.sin() * psi.cos()).clamp(-1.0, 1.0);
            let alpha = cos_alpha.acos();
            let got = law.at_phase(alpha).reflectance(i.cos(), e.cos());
            // Same geometry as the renderer sees it (psi recovered from alpha): only roundings
            // separate the two, 1e-12.
            let want = reference_auto(&p, i, e, psi_from_alpha(i, e, alpha), alpha);
            assert!(
                rel(got, want) <= 1e-12,
                "i {i} e {e} psi {psi}: library {got} vs literal {want} ({:e})",
                rel(got, want)
            );
            // Against the exact psi of the grid: recovering psi by acos from a rounded cos alpha
            // is ill-conditioned near psi = 0 or pi (|d psi| ~ sqrt(2 eps/(sin i sin e)), up to
            // 1e-6 at e = 1 deg), and S amplifies d psi by up to 1/(chi mu0/eta(i)) ~ 50 at
            // grazing incidence, so 1e-4 there; 1e-12 for psi in [10, 170] deg, where
            // |d psi| ~ eps/sin psi.
            let exact = reference_auto(&p, i, e, psi, alpha);
            let well_conditioned = (10f64.to_radians()..=170f64.to_radians()).contains(&psi);
            let tol = if well_conditioned { 1e-12 } else { 1e-4 };
            assert!(
                rel(got, exact) <= tol,
                "i {i} e {e} psi {psi}: {got} vs {exact}"
            );
        }
    }
}

#[test]
fn roughness_branches_agree_at_equal_angles() {
    for p in rough_sets() {
        for deg in [1.0, 20.0, 45.0, 70.0, 89.0] {
            for psi_deg in [0.0, 30.0, 90.0, 150.0, 180.0] {
                let (x, psi) = (f64::to_radians(deg), f64::to_radians(psi_deg));
                let alpha = alpha_of(x, x, psi);
                let (ra, sa) = reference(&p, x, x, psi, alpha, Branch::IncidenceSmaller);
                let (rb, sb) = reference(&p, x, x, psi, alpha, Branch::EmissionSmaller);
                // Same expression up to the order of roundings.
                assert!(
                    rel(ra, rb) <= 1e-14 && rel(sa, sb) <= 1e-14,
                    "i = e = {deg}, psi {psi_deg}"
                );
                // And the library is continuous across i = e: a kink, not a jump. With the
                // slope d r / d mu0 = O(r), a step of 1e-9 in mu0 moves r by ~1e-9 relative.
                let law = ScatteringLaw::Hapke(p.clone());
                let at = law.at_phase(alpha);
                let m = x.cos();
                let (ra, _) = reference(
                    &p,
                    x,
                    x,
                    psi_from_alpha(x, x, alpha),
                    alpha,
                    Branch::IncidenceSmaller,
                );
                let (r0, rp, rm) = (
                    at.reflectance(m, m),
                    at.reflectance(m + 1e-9, m),
                    at.reflectance(m - 1e-9, m),
                );
                assert!(rel(r0, ra) <= 1e-12, "library at i = e vs literal");
                assert!(
                    rel(rp, r0) <= 1e-6 && rel(rm, r0) <= 1e-6,
                    "jump at i = e = {deg}"
                );
            }
        }
    }
}

#[test]
fn shadowing_can_exceed_one_as_hapke_md_says() {
    // HAPKE.md pitfall 4: S(i = 30, e = 80, psi = 180) = 1.023 for theta_bar = 20 deg; and
    // S(i, e, 0) = 1 only for i <= e.
    let p = HapkeParams::c_type();
    let (i, e) = (30f64.to_radians(), 80f64.to_radians());
    let (_, s) = reference(&p, i, e, PI, alpha_of(i, e, PI), Branch::IncidenceSmaller);
    println!("S(30, 80, 180) = {s}");
    assert!((s - 1.023).abs() <= 0.0005, "S = {s}");
}

#[test]
fn zero_roughness_is_the_1981_form_with_s_one() {
    let base = HapkeParams {
        theta_bar_rad: 0.0,
        ..HapkeParams::c_type()
    };
    let smooth = ScatteringLaw::Hapke(base.clone());
    // A tiny slope goes through the rough code path; S = 1 + O(theta_bar).
    let nearly = ScatteringLaw::Hapke(HapkeParams {
        theta_bar_rad: 1e-7,
        ..base.clone()
    });
    let gamma = (1.0 - base.w).sqrt();
    let h = |x: f64| (1.0 + 2.0 * x) / (1.0 + 2.0 * x * gamma);
    for (i, e, psi) in grid() {
        let cos_alpha = (i.cos() * e.cos() + i.sin() * e.sin() * psi.cos()).clamp(-1.0, 1.0);
        let alpha = cos_alpha.acos();
        let (mu0, mu) = (i.cos(), e.cos());
        let g = base.g;
        let p = (1.0 - g * g) / (1.0 + 2.0 * g * cos_alpha + g * g).powf(1.5);
        let b = base.b0 / (1.0 + (alpha / 2.0).tan() / base.h);
        let want = base.w / (4.0 * PI) * mu0 / (mu0 + mu) * ((1.0 + b) * p - 1.0 + h(mu0) * h(mu));
        let got = smooth.at_phase(alpha).reflectance(mu0, mu);
        assert!(
            rel(got, want) <= 1e-14,
            "smooth at i {i} e {e}: {got} vs {want}"
        );
        // The rough code at theta_bar = 1e-7 is within a few theta_bar of the smooth law.
        let rough = nearly.at_phase(alpha).reflectance(mu0, mu);
        assert!(
            rel(rough, want) <= 1e-6,
            "theta_bar -> 0 at i {i} e {e}: {rough} vs {want}"
        );
    }
}

#[test]
fn no_opposition_effect_when_b0_or_h_is_zero() {
    let c = HapkeParams::c_type();
    let no_b0 = ScatteringLaw::Hapke(HapkeParams {
        b0: 0.0,
        ..c.clone()
    });
    let no_h = ScatteringLaw::Hapke(HapkeParams {
        h: 0.0,
        ..c.clone()
    });
    let with = ScatteringLaw::Hapke(c.clone());
    for alpha_deg in [0.0f64, 0.5, 2.0, 20.0, 90.0] {
        let alpha = alpha_deg.to_radians();
        let (a, b, w) = (
            no_b0.at_phase(alpha),
            no_h.at_phase(alpha),
            with.at_phase(alpha),
        );
        for (mu0, mu) in [(0.9, 0.95), (0.5, 0.3), (0.2, 0.99)] {
            let (ra, rb) = (a.reflectance(mu0, mu), b.reflectance(mu0, mu));
            assert_eq!(ra, rb, "B0 = 0 and h = 0 must be the same law");
            assert!(w.reflectance(mu0, mu) > ra, "the surge only adds light");
        }
    }
    // At alpha = 0 the smooth law's surge adds exactly k mu0/(mu0+mu) B0 P(0).
    let smooth = HapkeParams {
        theta_bar_rad: 0.0,
        ..c.clone()
    };
    let surge = ScatteringLaw::Hapke(smooth.clone())
        .at_phase(0.0)
        .reflectance(0.8, 0.8);
    let none = ScatteringLaw::Hapke(HapkeParams {
        b0: 0.0,
        ..smooth.clone()
    })
    .at_phase(0.0)
    .reflectance(0.8, 0.8);
    let p0 = (1.0 - c.g * c.g) / (1.0 + c.g).powi(3);
    let want = c.w / (4.0 * PI) * 0.5 * c.b0 * p0;
    assert!(
        rel(surge - none, want) <= 1e-12,
        "surge {} vs {want}",
        surge - none
    );
}

#[test]
fn low_albedo_limit_is_single_scattering() {
    // H(x) H(y) - 1 = O(w), so r / w -> (1/4 pi) mu0e/(mu0e+mue) (1+B) P S. With w = 1e-8 the
    // multiple-scattering share is at most ~ 2 w / min P; min P over alpha for g = -0.47 is
    // 0.245 (alpha = 180 deg), so 1e-7 relative.
    let w = 1e-8;
    for base in rough_sets() {
        let p = HapkeParams { w, ..base };
        let smooth = HapkeParams {
            theta_bar_rad: 0.0,
            ..p.clone()
        };
        for (i, e, psi) in grid() {
            if i > 1.5 || e > 1.5 {
                continue;
            }
            let cos_alpha = (i.cos() * e.cos() + i.sin() * e.sin() * psi.cos()).clamp(-1.0, 1.0);
            let alpha = cos_alpha.acos();
            let pp = p.phase_function(cos_alpha);
            let b = p.opposition_surge(alpha);
            let (mu0, mu) = (i.cos(), e.cos());
            let single = w / (4.0 * PI) * mu0 / (mu0 + mu) * (1.0 + b) * pp;
            let got = ScatteringLaw::Hapke(smooth.clone())
                .at_phase(alpha)
                .reflectance(mu0, mu);
            assert!(
                rel(got, single) <= 1e-7,
                "w -> 0 at i {i} e {e}: {got} vs {single}"
            );
        }
    }
}

#[test]
fn reciprocity_of_the_brdf() {
    let laws = [
        ScatteringLaw::Lambert { albedo: 0.3 },
        ScatteringLaw::LommelSeeliger { w: 0.4 },
        ScatteringLaw::Hapke(HapkeParams {
            theta_bar_rad: 0.0,
            ..HapkeParams::c_type()
        }),
        ScatteringLaw::Hapke(HapkeParams {
            theta_bar_rad: 0.0,
            h_function: HFunction::Hapke2002,
            ..HapkeParams::s_type()
        }),
        ScatteringLaw::Hapke(HapkeParams::c_type()),
        ScatteringLaw::Hapke(HapkeParams {
            h_function: HFunction::Hapke2002,
            ..HapkeParams::s_type()
        }),
    ];
    let cosines: [f64; 6] = [0.05, 0.2, 0.5, 0.77, 0.95, 1.0];
    for law in &laws {
        for alpha_deg in [0.0f64, 10.0, 60.0, 120.0] {
            let at = law.at_phase(alpha_deg.to_radians());
            for &a in &cosines {
                for &b in &cosines {
                    let (ia, ib) = (a.acos(), b.acos());
                    // Only geometries that exist: |i - e| <= alpha <= i + e.
                    let alpha = alpha_deg.to_radians();
                    if (ia - ib).abs() > alpha || ia + ib < alpha {
                        continue;
                    }
                    let (fwd, back) = (at.reflectance(a, b) / a, at.reflectance(b, a) / b);
                    // BRDF symmetric up to roundings (rough Hapke: some 50 operations).
                    assert!(
                        rel(fwd, back) <= 1e-13,
                        "{law:?} alpha {alpha_deg}: {fwd} vs {back}"
                    );
                }
            }
        }
    }
    // r itself is not symmetric (Lambert: r = A mu0 / pi), so the test above is not vacuous.
    let lambert = ScatteringLaw::Lambert { albedo: 0.3 }.at_phase(0.5);
    assert!(rel(lambert.reflectance(0.3, 0.8), lambert.reflectance(0.8, 0.3)) > 0.5);
}

#[test]
fn hapke_2002_h_function_against_chandrasekhar() {
    // Conservative isotropic scattering (w = 1): Chandrasekhar's exact H(1) = 2.90781 and
    // H(0.5) = 2.01278 (Radiative Transfer, 1960, Table XI). Hapke (2002) claims < 1 %, the
    // 1981 form gives H(1) = 3 (3.2 % high). With P = 1 and no surge,
    // r(mu0 = mu = x) = (1/4 pi) (1/2) H(x)^2.
    let h_at = |hf: HFunction, x: f64| {
        let law = ScatteringLaw::Hapke(HapkeParams {
            w: 1.0,
            g: 0.0,
            h: 0.0,
            b0: 0.0,
            theta_bar_rad: 0.0,
            h_function: hf,
            two_term: None,
        });
        (8.0 * PI * law.at_phase(0.0).reflectance(x, x)).sqrt()
    };
    for (x, exact) in [(1.0, 2.90781), (0.5, 2.01278)] {
        let h02 = h_at(HFunction::Hapke2002, x);
        assert!(rel(h02, exact) <= 0.01, "H2002({x}) = {h02} vs {exact}");
    }
    assert!(rel(h_at(HFunction::Hapke1981, 1.0), 3.0) <= 1e-14);
}

#[test]
fn two_term_conventions() {
    // c = 1 is the one-term function with g = -b; ISIS (Hg1, Hg2) = (b, 1) is the same.
    let one = HapkeParams {
        g: -0.3,
        ..HapkeParams::c_type()
    };
    let two = HapkeParams {
        two_term: Some(TwoTermHg { b: 0.3, c: 1.0 }),
        g: 0.0,
        ..HapkeParams::c_type()
    };
    for ca in [-1.0, -0.3, 0.0, 0.5, 1.0] {
        assert!(rel(one.phase_function(ca), two.phase_function(ca)) <= 1e-15);
    }
    assert_eq!(TwoTermHg::from_isis(0.3, 1.0), TwoTermHg { b: 0.3, c: 1.0 });
    // A negative Hg1 swaps the lobes: same function.
    let (a, b) = (
        TwoTermHg::from_isis(0.4, 0.2),
        TwoTermHg::from_isis(-0.4, 0.8),
    );
    for ca in [-0.9, 0.1, 0.7] {
        assert!(rel(a.phase_function(ca), b.phase_function(ca)) <= 1e-15);
    }
    // Normalised over the sphere: (1/4 pi) Int P dOmega = (1/2) Int_{-1}^{1} P d(cos) = 1;
    // 2000-point midpoint rule, error ~ 1e-6 for b = 0.4.
    let n = 2000;
    let mean = (0..n)
        .map(|k| a.phase_function(-1.0 + (k as f64 + 0.5) * 2.0 / n as f64))
        .sum::<f64>()
        / n as f64;
    assert!((mean - 1.0).abs() <= 1e-5, "mean P = {mean}");
}

#[test]
fn lambert_sphere_disk_integral() {
    let albedo = 0.6;
    let law = ScatteringLaw::Lambert { albedo };
    let p0 = disk_integrated_phase_function(&law, 0.0);
    // Gauss-Legendre is exact to rounding for this smooth integrand.
    assert!(rel(p0, 2.0 * albedo / 3.0) <= 1e-13, "p(0) = {p0}");
    for deg in [1.0f64, 10.0, 30.0, 60.0, 90.0, 120.0, 150.0, 175.0] {
        let a = deg.to_radians();
        let want = (a.sin() + (PI - a) * a.cos()) / PI;
        let got = disk_integrated_phase_function(&law, a) / p0;
        assert!((got - want).abs() <= 1e-13, "alpha {deg}: {got} vs {want}");
    }
    assert_eq!(disk_integrated_phase_function(&law, PI), 0.0);
}

#[test]
fn lommel_seeliger_sphere_disk_integral() {
    // p = (w/4 pi)(pi/2) Int cos(a-l) cos l/(cos(a-l) + cos l) dl over [a - pi/2, pi/2]. With
    // l = a/2 + t, A = a/2: numerator cos^2 A - sin^2 t, denominator 2 cos A cos t, so the
    // integrand is cos t/(2 cos A) - sin^2 A/(2 cos A cos t) over |t| <= pi/2 - A, giving
    // 1 - sin A tan A ln(sec T + tan T) with T = pi/2 - A, and sec T + tan T = cot(A/2):
    // p(a) = (w/8) [1 - sin(a/2) tan(a/2) ln cot(a/4)].
    let w = 0.5;
    let law = ScatteringLaw::LommelSeeliger { w };
    let p0 = disk_integrated_phase_function(&law, 0.0);
    assert!(rel(p0, w / 8.0) <= 1e-13, "p(0) = {p0}");
    for deg in [1.0f64, 10.0, 30.0, 60.0, 90.0, 120.0, 150.0, 175.0] {
        let a = deg.to_radians();
        let want =
            w / 8.0 * (1.0 - (a / 2.0).sin() * (a / 2.0).tan() * (1.0 / (a / 4.0).tan()).ln());
        let got = disk_integrated_phase_function(&law, a);
        // The sec-type integrand near the limb is smooth on each panel; 48 nodes give ~1e-13
        // except where the result is tiny (alpha -> 180), hence an absolute floor.
        assert!(
            (got - want).abs() <= 1e-13 * want + 1e-15,
            "alpha {deg}: {got} vs {want}"
        );
    }
}

#[test]
fn rough_hapke_disk_integral_converges() {
    for law in [
        ScatteringLaw::Hapke(HapkeParams::c_type()),
        ScatteringLaw::Hapke(HapkeParams::s_type()),
    ] {
        for deg in [0.0f64, 2.0, 20.0, 60.0, 120.0] {
            let a = deg.to_radians();
            let (coarse, fine) = (
                disk_integrated_phase_function(&law, a),
                disk_integrated_phase_function_with_nodes(&law, a, 192),
            );
            // The documented accuracy of the default quadrature.
            assert!(rel(coarse, fine) <= 1e-6, "alpha {deg}: {coarse} vs {fine}");
        }
    }
}

#[test]
fn bad_parameters_are_named() {
    let c = HapkeParams::c_type();
    let cases: Vec<(HapkeParams, &str)> = vec![
        (
            HapkeParams {
                w: 0.0,
                ..c.clone()
            },
            "w",
        ),
        (
            HapkeParams {
                w: 1.01,
                ..c.clone()
            },
            "w",
        ),
        (
            HapkeParams {
                w: f64::NAN,
                ..c.clone()
            },
            "w",
        ),
        (
            HapkeParams {
                g: 1.0,
                ..c.clone()
            },
            "g",
        ),
        (
            HapkeParams {
                g: -1.0,
                ..c.clone()
            },
            "g",
        ),
        (
            HapkeParams {
                g: f64::INFINITY,
                ..c.clone()
            },
            "g",
        ),
        (
            HapkeParams {
                h: -0.01,
                ..c.clone()
            },
            "h",
        ),
        (
            HapkeParams {
                h: f64::NAN,
                ..c.clone()
            },
            "h",
        ),
        (
            HapkeParams {
                b0: -1.0,
                ..c.clone()
            },
            "b0",
        ),
        (
            HapkeParams {
                b0: f64::NAN,
                ..c.clone()
            },
            "b0",
        ),
        (
            HapkeParams {
                theta_bar_rad: -0.1,
                ..c.clone()
            },
            "theta_bar_rad",
        ),
        (
            HapkeParams {
                theta_bar_rad: PI / 2.0,
                ..c.clone()
            },
            "theta_bar_rad",
        ),
        (
            HapkeParams {
                theta_bar_rad: f64::NAN,
                ..c.clone()
            },
            "theta_bar_rad",
        ),
        (
            HapkeParams {
                two_term: Some(TwoTermHg { b: 1.0, c: 0.0 }),
                ..c.clone()
            },
            "two_term.b",
        ),
        (
            HapkeParams {
                two_term: Some(TwoTermHg { b: 0.2, c: 1.5 }),
                ..c.clone()
            },
            "two_term.c",
        ),
        (
            HapkeParams {
                two_term: Some(TwoTermHg {
                    b: f64::NAN,
                    c: 0.0,
                }),
                ..c.clone()
            },
            "two_term.b",
        ),
    ];
    for (p, name) in cases {
        let err = ScatteringLaw::Hapke(p.clone()).validate().expect_err(name);
        let got = match &err {
            ScatteringError::NotFinite { name, .. } | ScatteringError::OutOfRange { name, .. } => {
                *name
            }
            other => panic!("unexpected {other:?}"),
        };
        assert_eq!(got, name, "{p:?}");
        assert!(err.to_string().contains(name), "{err}");
    }
    for (law, name) in [
        (ScatteringLaw::Lambert { albedo: -0.1 }, "albedo"),
        (ScatteringLaw::Lambert { albedo: f64::NAN }, "albedo"),
        (ScatteringLaw::LommelSeeliger { w: 0.0 }, "w"),
        (ScatteringLaw::LommelSeeliger { w: f64::NAN }, "w"),
    ] {
        assert!(
            law.validate()
                .unwrap_err()
                .to_string()
                .contains(&format!("`{name}`"))
        );
    }
    // The presets and the edges of the ranges are valid.
    for p in [
        HapkeParams::c_type(),
        HapkeParams::s_type(),
        HapkeParams {
            w: 1.0,
            h: 0.0,
            b0: 0.0,
            theta_bar_rad: 0.0,
            ..c.clone()
        },
    ] {
        ScatteringLaw::Hapke(p).validate().unwrap();
    }
}

#[test]
fn unlit_or_invisible_facets_give_zero() {
    for law in [
        ScatteringLaw::Lambert { albedo: 0.5 },
        ScatteringLaw::LommelSeeliger { w: 0.5 },
        ScatteringLaw::Hapke(HapkeParams {
            theta_bar_rad: 0.0,
            ..HapkeParams::c_type()
        }),
        ScatteringLaw::Hapke(HapkeParams::c_type()),
    ] {
        let at = law.at_phase(0.3);
        for (mu0, mu) in [(0.0, 0.5), (0.5, 0.0), (-0.2, 0.5), (0.5, -0.2), (0.0, 0.0)] {
            assert_eq!(at.reflectance(mu0, mu), 0.0, "{law:?} at ({mu0}, {mu})");
        }
        // Rounded cosines slightly above 1 and exact normal incidence stay finite.
        for (mu0, mu) in [(1.0, 1.0), (1.0 + 1e-16, 0.9), (1.0, 0.95)] {
            assert!(at.reflectance(mu0, mu).is_finite());
        }
    }
}

//! The scattering laws against published values: the USGS ISIS3 Hapke unit tests, the
//! disk-integrated roughness factor of Hapke (2012) Table 12.1, and the preset consistency
//! numbers of HAPKE.md.

use std::f64::consts::PI;
use std::path::PathBuf;

use tumble::scattering::{HapkeParams, ScatteringLaw, TwoTermHg, disk_integrated_phase_function};

fn data(name: &str) -> Vec<Vec<String>> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/scattering")
        .join(name);
    let mut rdr = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .from_path(&path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    rdr.records()
        .map(|r| r.unwrap().iter().map(str::to_owned).collect())
        .collect()
}

fn num(s: &str) -> f64 {
    s.trim().parse().unwrap_or_else(|e| panic!("{s:?}: {e}"))
}

/// Half a unit in the 6th significant digit of `v`: `std::cout` prints 6 significant digits.
fn six_digit_half_ulp(v: f64) -> f64 {
    if v == 0.0 {
        0.0
    } else {
        0.5 * 10f64.powf(v.abs().log10().floor() - 5.0)
    }
}

#[test]
fn isis_truth_values_reproduced() {
    let rows = data("isis_hapke_truth.csv");
    assert_eq!(rows.len(), 12, "row count of isis_hapke_truth.csv");
    for row in &rows {
        let [wh, hg1, hg2, b0, hh, theta, phase, inc, ema, albedo] =
            std::array::from_fn(|k| num(&row[2 + k]));
        let params = HapkeParams {
            w: wh,
            g: 0.0,
            two_term: Some(TwoTermHg::from_isis(hg1, hg2)),
            h: hh,
            b0,
            theta_bar_rad: theta.to_radians(),
            ..HapkeParams::c_type()
        };
        let law = ScatteringLaw::Hapke(params);
        law.validate().unwrap();
        // ISIS returns 0 for incidence >= 90 deg; the exact cosine there is 0 (cos(pi/2) rounds
        // to 6e-17, where the smooth law's mu0/(mu0 + mu) -> 1/2 is not small), and tumble
        // returns 0 for mu0 = 0 too.
        let cos_deg = |d: f64| if d == 90.0 { 0.0 } else { d.to_radians().cos() };
        let (mu0, mu) = (cos_deg(inc), cos_deg(ema));
        let radf = PI * law.at_phase(phase.to_radians()).reflectance(mu0, mu);
        // ISIS prints 6 significant digits: agreement to half a unit of the last one (the 1e-9
        // relative slack only absorbs the decimal rounding of the bound itself).
        let tol = six_digit_half_ulp(albedo) * (1.0 + 1e-9);
        println!("{} {}: ISIS {albedo}, tumble {radf:.9}", row[0], row[1]);
        assert!(
            (radf - albedo).abs() <= tol,
            "{row:?}: RADF {radf} vs ISIS {albedo} (tol {tol})"
        );
    }
}

/// Smooth, surge-free, isotropic Hapke of single-scattering albedo `w`, optionally rough.
fn plain_hapke(w: f64, theta_bar_deg: f64) -> ScatteringLaw {
    ScatteringLaw::Hapke(HapkeParams {
        w,
        g: 0.0,
        h: 0.0,
        b0: 0.0,
        theta_bar_rad: theta_bar_deg.to_radians(),
        ..HapkeParams::c_type()
    })
}

/// Largest |p_rough/p_smooth - K| over the table for single-scattering albedo `w`, with the
/// (alpha, theta_bar) in degrees where it occurs.
fn k_table_deviation(w: f64) -> (f64, f64, f64) {
    let rows = data("hapke_roughness_k.csv");
    assert_eq!(rows.len(), 21, "row count of hapke_roughness_k.csv");
    let mut worst = (0.0, 0.0, 0.0);
    for row in &rows {
        let alpha = num(&row[0]).to_radians();
        let smooth = disk_integrated_phase_function(&plain_hapke(w, 0.0), alpha);
        for (col, tb_deg) in [10.0, 20.0, 30.0, 40.0, 50.0, 60.0].into_iter().enumerate() {
            let k_table = num(&row[col + 2]);
            // At alpha = 180 deg both integrals are 0 (nothing is lit and visible): K is 0 by
            // the table's convention and the ratio is undefined.
            if smooth == 0.0 {
                assert_eq!(k_table, 0.0);
                continue;
            }
            let rough = disk_integrated_phase_function(&plain_hapke(w, tb_deg), alpha);
            let dev = (rough / smooth - k_table).abs();
            if dev > worst.0 {
                worst = (dev, num(&row[0]), tb_deg);
            }
        }
    }
    worst
}

#[test]
fn roughness_factor_matches_hapke_table_12_1_for_dark_surfaces() {
    // Hapke's K is the roughness factor of a dark surface. At the C-type albedo w = 0.037 the
    // quadrature ratio p_rough/p_smooth reproduces all 20 x 6 entries (alpha = 0..170 deg,
    // theta_bar = 10..60 deg) to 0.0037 (worst at alpha = 2, theta_bar = 60 deg). The residual is
    // not only multiple scattering: at w = 0.005 it is still 0.0032 (alpha = 150, theta_bar = 10),
    // i.e. the difference between Hapke's tabulation and this integration, plus the table's
    // rounding to 3 decimals (0.0005); the quadrature error is < 1e-6. Bound: 0.004.
    let (dark, alpha_deg, tb_deg) = k_table_deviation(0.037);
    println!(
        "worst |K - p_rough/p_smooth| at w = 0.037: {dark:.4} (alpha {alpha_deg}, tb {tb_deg})"
    );
    assert!(
        dark <= 0.004,
        "w = 0.037: worst deviation from Table 12.1 = {dark}"
    );
    // A bright surface is outside the table's assumption: multiple scattering fills shadows and
    // the factor is visibly different (observed 0.14 at w = 0.9), so the check above is not
    // vacuous.
    let (bright, ..) = k_table_deviation(0.9);
    assert!(
        bright > 0.05,
        "w = 0.9: deviation {bright} unexpectedly small"
    );
}

#[test]
fn presets_reproduce_the_hapke_md_consistency_numbers() {
    let c = ScatteringLaw::Hapke(HapkeParams::c_type());
    let s = ScatteringLaw::Hapke(HapkeParams::s_type());
    let p = |law: &ScatteringLaw, deg: f64| disk_integrated_phase_function(law, deg.to_radians());
    // HAPKE.md: C-type geometric albedo 0.0492, p(0)/p(2 deg) = 1.28 (C) and 1.37 (S), 10-30 deg
    // slope 0.041 mag/deg; tolerances are half a unit of the digits quoted there.
    let (c0, s0) = (p(&c, 0.0), p(&s, 0.0));
    assert!((c0 - 0.0492).abs() <= 0.00005, "C p(0) = {c0}");
    assert!((c0 / p(&c, 2.0) - 1.28).abs() <= 0.005, "C p(0)/p(2)");
    assert!((s0 / p(&s, 2.0) - 1.37).abs() <= 0.005, "S p(0)/p(2)");
    let slope = -2.5 * (p(&c, 30.0) / p(&c, 10.0)).log10() / 20.0;
    assert!((slope - 0.041).abs() <= 0.0005, "C slope {slope} mag/deg");
}

//! `tumble invert`: a simulated Lommel-Seeliger tumbler is inverted to its state, every file is
//! written, a solution's scenario re-renders the solution's model through `tumble simulate`, and
//! bad flags are refused before any work.

use std::fs;
use std::path::Path;

use serde_json::Value;

mod common;
use common::{real_data, simulate_and_observe, tumble};

fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_string)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

/// Solution 1's scenario, rendered by `simulate` (facets at resolution 64), gives the solution's
/// model up to a constant: the render's relative flux error ~0.9/n^2 (1.0857 mag per unit), twice
/// for the mean removed, and a factor 2 of margin.
fn assert_scenario_rerenders_the_model(dir: &Path, out: &Path) {
    let re = dir.join("re");
    let o = tumble()
        .arg("simulate")
        .arg(out.join("solution_1.toml"))
        .arg("--out")
        .arg(&re)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (_, sim_rows) = read_csv(&re.join("lightcurve.csv"));
    let (header, model_rows) = read_csv(&out.join("model_1.csv"));
    assert_eq!(header[2], "model_mag");
    assert_eq!(sim_rows.len(), model_rows.len());
    let diff: Vec<f64> = sim_rows
        .iter()
        .zip(&model_rows)
        .map(|(s, m)| s[2] - m[2])
        .collect();
    let mean = diff.iter().sum::<f64>() / diff.len() as f64;
    let worst = diff.iter().map(|d| (d - mean).abs()).fold(0.0, f64::max);
    let tol = 2.0 * 2.0 * 1.0857 * 0.9 / (64.0 * 64.0);
    assert!(
        worst <= tol,
        "scenario re-render differs by {worst} mag (tolerance {tol})"
    );
}

/// The best solution has the mode, both periods (days) within 3 sigma, and the axis ratios
/// `[b/a, c/a]` within 0.05.
fn assert_best_is(best: &Value, mode: &str, periods_days: [f64; 2], ratios: [f64; 2]) {
    let g = |k: &str| best[k].as_f64().unwrap_or(f64::NAN);
    eprintln!("best: {best}");
    assert_eq!(best["mode"], mode);
    let [p_phi, p_psi] = periods_days.map(|p| 24.0 * p);
    assert!((g("p_phi_l_hours") - p_phi).abs() <= 3.0 * g("sigma_p_phi_l_hours"));
    assert!((g("p_psi_hours") - p_psi).abs() <= 3.0 * g("sigma_p_psi_hours"));
    assert!((g("b_over_a") - ratios[0]).abs() <= 0.05);
    assert!((g("c_over_a") - ratios[1]).abs() <= 0.05);
}

const P_PHI_L_DAYS: f64 = 0.29;
const P_PSI_DAYS: f64 = 0.53;

#[test]
fn invert_recovers_a_simulated_tumbler_and_its_scenario_renders_the_model() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = format!(
        r#"
[shape]
kind = "ellipsoid"
semi_axes_km = [3.0, 2.1, 1.4]
resolution = 48
[spin]
mode = "LAM"
p_phi_l_days = {P_PHI_L_DAYS}
p_psi_l_days = {P_PSI_DAYS}
[geometry]
aspect_deg = 58.0
phase_deg = 25.0
sun_position_angle_deg = 40.0
[scattering]
law = "lommel-seeliger"
[times]
start_days = 0.0
end_days = 8.0
step_minutes = 10.0
"#
    );
    let obs = simulate_and_observe(dir.path(), &scenario, 4, 0.01, 0.2);
    let out = dir.path().join("inv");
    let o = tumble()
        .arg("invert")
        .arg(&obs)
        .arg("--out")
        .arg(&out)
        .args(["--phase-deg", "25", "--seeds", "12", "--json"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let j: Value = serde_json::from_slice(&o.stdout).unwrap();
    for f in [
        "solutions.json",
        "times.csv",
        "solution_1.toml",
        "model_1.csv",
        "fit_1.png",
        "fit_1.svg",
        "report.html",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let best = &j["solutions"][0];
    let g = |k: &str| best[k].as_f64().unwrap_or(f64::NAN);
    assert_best_is(best, "LAM", [P_PHI_L_DAYS, P_PSI_DAYS], [0.7, 1.4 / 3.0]);
    assert!(g("reduced_chi2") < 1.3);
    assert!(j["tumbler_minus_principal_axis_bic"].as_f64().unwrap() < -100.0);

    assert_scenario_rerenders_the_model(dir.path(), &out);
}

#[test]
fn invert_refuses_bad_flags_before_working() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("d.csv");
    let mut text = String::from("time_days,mag\n");
    for i in 0..100 {
        let t = i as f64 * 0.01;
        text.push_str(&format!("{t},{}\n", 0.1 * (12.0 * t).sin()));
    }
    fs::write(&csv, text).unwrap();
    let out = dir.path().join("out");
    // Seeds given as text are read (by the library) before any work, and their errors name
    // the flag or the file.
    let not_summary = dir.path().join("not_summary.json");
    fs::write(&not_summary, r#"{"verdict": "tumbling"}"#).unwrap();
    let not_summary = not_summary.to_str().unwrap();
    for (flags, what) in [
        (vec!["--phase-deg", "170"], "phase_deg"),
        (vec!["--seeds", "0"], "--seeds"),
        (vec!["--noise-widths=-1"], "noise_widths"),
        (
            vec!["--seed-hours", "LAM:8.9"],
            "--seed-hours \"LAM:8.9\": expected",
        ),
        (vec!["--seed-hours", "PA:-2"], "must be positive"),
        (
            vec!["--analysis", not_summary],
            "not_summary.json: no readings_ranked",
        ),
        (
            vec!["--analysis", "missing.json"],
            "cannot read missing.json",
        ),
    ] {
        let o = tumble()
            .arg("invert")
            .arg(&csv)
            .arg("--out")
            .arg(&out)
            .args(&flags)
            .output()
            .unwrap();
        assert!(!o.status.success());
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(what), "{flags:?}: {err}");
        assert!(!out.exists(), "nothing written");
    }
    // Too few points is a clear error too.
    let short = dir.path().join("short.csv");
    fs::write(&short, "time_days,mag\n0,1\n0.1,1.1\n0.2,1.0\n0.3,1.2\n").unwrap();
    let o = tumble()
        .arg("invert")
        .arg(&short)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(!out.exists());
    // Noise alone (a degenerate fit: no model beats constant magnitudes by the BIC) is refused.
    let flat = dir.path().join("flat.csv");
    let mut text = String::from("time_days,mag,mag_err\n");
    let mut x: u64 = 12345;
    for i in 0..200 {
        // A small portable LCG: deterministic noise of +-0.01 mag.
        x = x
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let u = (x >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
        text.push_str(&format!("{},{},0.01\n", i as f64 * 0.01, 1.0 + 0.02 * u));
    }
    fs::write(&flat, text).unwrap();
    let o = tumble()
        .arg("invert")
        .arg(&flat)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("no variation") || err.contains("no period"),
        "{err}"
    );
    assert!(!out.exists());
}

/// Horizons-style VECTORS tables (CSV layout) of a synthetic apparition, one epoch a day from
/// JD 2460000.5: the Sun at the origin, the Earth on a circular 1 AU orbit, the body on a line.
fn write_apparition(dir: &Path) -> [std::path::PathBuf; 3] {
    let w = 2.0 * std::f64::consts::PI / 365.25;
    let mut files = Vec::new();
    for (name, pos) in [
        (
            "body.txt",
            Box::new(|d: f64| [1.45 + 0.004 * d, 0.35 + 0.012 * d, 0.25 - 0.002 * d])
                as Box<dyn Fn(f64) -> [f64; 3]>,
        ),
        (
            "earth.txt",
            Box::new(move |d: f64| [(w * d).cos(), (w * d).sin(), 0.0]),
        ),
        ("sun.txt", Box::new(|_| [0.0, 0.0, 0.0])),
    ] {
        let mut text = String::from("Output units    : AU-D\n$$SOE\n");
        for d in 0..=30 {
            let p = pos(d as f64);
            text.push_str(&format!(
                "{:.9}, A.D. synthetic, {:.15E}, {:.15E}, {:.15E},\n",
                2_460_000.5 + d as f64,
                p[0],
                p[1],
                p[2]
            ));
        }
        text.push_str("$$EOE\n");
        let path = dir.join(name);
        fs::write(&path, text).unwrap();
        files.push(path);
    }
    [files[0].clone(), files[1].clone(), files[2].clone()]
}

/// With an ephemeris (`--ephemeris-body/-observer/-sun`) the pole is fitted as ecliptic
/// (lambda, beta): a SAM simulated through `[geometry.ephemeris]` (light time, distances) is
/// inverted, from a seed near its periods, to its periods (3 sigma), shape (0.05) and pole
/// (within 5 deg), the files include the tables, and the solution's scenario re-renders the model (the facet render's tolerance, as
/// for the fixed geometry).
#[test]
fn invert_with_an_ephemeris_fits_the_ecliptic_pole() {
    let dir = tempfile::tempdir().unwrap();
    let [body, earth, sun] = write_apparition(dir.path());
    let scenario = format!(
        r#"
[shape]
kind = "ellipsoid"
semi_axes_km = [3.0, 2.1, 1.5]
resolution = 48
[spin]
mode = "SAM"
p_phi_l_days = 0.37
p_psi_l_days = 1.9
[geometry.ephemeris]
body = {body:?}
observer = {earth:?}
sun = {sun:?}
epoch_jd = 2460002.5
m_lambda_deg = 40.0
m_beta_deg = 25.0
[scattering]
law = "lommel-seeliger"
[times]
start_days = 0.0
end_days = 16.0
step_minutes = 12.0
"#
    );
    let obs = simulate_and_observe(dir.path(), &scenario, 5, 0.01, 0.3);
    let out = dir.path().join("inv");
    let o = tumble()
        .arg("invert")
        .arg(&obs)
        .arg("--out")
        .arg(&out)
        .arg("--ephemeris-body")
        .arg(&body)
        .arg("--ephemeris-observer")
        .arg(&earth)
        .arg("--ephemeris-sun")
        .arg(&sun)
        .args(["--time-zero-jd", "2460002.5", "--seeds", "4", "--json"])
        // The test is of the ephemeris fit, so it is seeded near the truth (0.2% and 0.4% off):
        // on these single-site nights the blind analysis locks onto daily aliases (a known
        // failure mode of the analysis, not of the inversion).
        .args(["--seed-hours", "SAM:8.9,45.8"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let j: Value = serde_json::from_slice(&o.stdout).unwrap();
    for f in [
        "ephemeris_body.txt",
        "ephemeris_observer.txt",
        "ephemeris_sun.txt",
        "solution_1.toml",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let best = &j["solutions"][0];
    let g = |k: &str| best[k].as_f64().unwrap_or(f64::NAN);
    assert_best_is(best, "SAM", [0.37, 1.9], [0.7, 0.5]);
    let v = |l: f64, b: f64| {
        let (l, b) = (l.to_radians(), b.to_radians());
        [b.cos() * l.cos(), b.cos() * l.sin(), b.sin()]
    };
    let (p, q) = (v(g("lambda_deg"), g("beta_deg")), v(40.0, 25.0));
    let sep = tumble::vec3::dot(p, q).clamp(-1.0, 1.0).acos().to_degrees();
    assert!(sep <= 5.0, "pole {sep} deg from the truth");

    assert_scenario_rerenders_the_model(dir.path(), &out);

    // The ephemeris must cover the data: a table that ends too early is refused before work.
    let short = dir.path().join("short_body.txt");
    let text = fs::read_to_string(&body).unwrap();
    // Epochs up to JD 2460011.5 only (the data run to 2460018.5).
    let cut: Vec<&str> = text
        .lines()
        .filter(|l| {
            l.split(',')
                .next()
                .and_then(|v| v.trim().parse::<f64>().ok())
                .is_none_or(|jd| jd < 2_460_012.0)
        })
        .collect();
    fs::write(&short, cut.join("\n") + "\n").unwrap();
    let out2 = dir.path().join("inv2");
    let o = tumble()
        .arg("invert")
        .arg(&obs)
        .arg("--out")
        .arg(&out2)
        .arg("--ephemeris-body")
        .arg(&short)
        .arg("--ephemeris-observer")
        .arg(&earth)
        .arg("--ephemeris-sun")
        .arg(&sun)
        .args(["--time-zero-jd", "2460002.5"])
        .output()
        .unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("outside the ephemeris"), "{err}");
    assert!(!out2.exists());
    // ALCDEF input may carry light-time and distance corrections already: refused with an
    // ephemeris rather than corrected twice.
    let o = tumble()
        .arg("invert")
        .arg(&obs)
        .arg("--out")
        .arg(&out2)
        .args(["--format", "alcdef"])
        .arg("--ephemeris-body")
        .arg(&body)
        .arg("--ephemeris-observer")
        .arg(&earth)
        .arg("--ephemeris-sun")
        .arg(&sun)
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("ALCDEF"));
    assert!(!out2.exists());
}

/// Real data: 'Oumuamua (Fraser et al. 2018 H_r photometry, 339 points over 5.25 days, with the
/// Horizons vectors of the body, the Earth and the Sun). Blind: the analysis's readings and the
/// lattice seeds of its best pair, torque-free Lommel-Seeliger ellipsoids with the pole as
/// ecliptic (lambda, beta), axis ratios down to 0.05. The data allow several minima that share
/// the same three periods, near 8.55 h, 51 h (or twice it) and 7.34 h, in different roles (LAM
/// 51.1/8.57 h, SAM 8.55/51.2 h, LAM 8.55/102.6 h as (P_phi_L, P_psi), all with reduced chi^2
/// 4.9-5.2); which is best depends on the search effort. Checked: a tumbler preferred by more
/// than 100 in the BIC, one of the best solution's periods within Belton et al.'s (2018) 8.67 +-
/// 0.34 h and the other within 10% of their favoured 54.48 h or of twice it (they give no error),
/// and the reduced chi^2 below 6 (torque-free models do not reach the noise: Mashchenko 2019
/// needs a torque).
#[test]
#[ignore = "real data: needs the Fraser et al. (2018) table and Horizons vectors from ../shared/real-data (scripts/public_data.sh)"]
fn real_data_oumuamua_inversion_prefers_a_tumbler_near_beltons_periods() {
    let csv = real_data("oumuamua/fraser2018/fraser2018_suppl_table1.csv");
    let eph = real_data("oumuamua/horizons_vectors");
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("inv");
    let o = tumble()
        .arg("invert")
        .arg(&csv)
        .arg("--out")
        .arg(&out)
        .args(["--mag-col", "H_r"])
        .arg("--ephemeris-body")
        .arg(eph.join("asteroid.eph"))
        .arg("--ephemeris-observer")
        .arg(eph.join("earth.eph"))
        .arg("--ephemeris-sun")
        .arg(eph.join("sun.eph"))
        .args([
            "--reduced-magnitudes",
            "--min-axis-ratio",
            "0.05",
            "--lattice-seeds",
            "--random-starts",
            "200",
            "--fits-per-seed",
            "8",
            "--polished-per-model",
            "8",
            "--plotted",
            "1",
            "--json",
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let j: Value = serde_json::from_slice(&o.stdout).unwrap();
    let best = &j["solutions"][0];
    let g = |k: &str| best[k].as_f64().unwrap_or(f64::NAN);
    for s in j["solutions"].as_array().unwrap() {
        eprintln!(
            "{} {} P_phi_L {:.4} h P_psi {:.3} h P_phi_S {:.3} h b/a {:.3} c/a {:.3} lambda {:.1} beta {:.1} chi2r {:.3} dchi2 {:.1}",
            s["rank"],
            s["mode"],
            s["p_phi_l_hours"].as_f64().unwrap(),
            s["p_psi_hours"].as_f64().unwrap_or(f64::NAN),
            s["p_phi_s_hours"].as_f64().unwrap_or(f64::NAN),
            s["b_over_a"].as_f64().unwrap(),
            s["c_over_a"].as_f64().unwrap(),
            s["lambda_deg"].as_f64().unwrap(),
            s["beta_deg"].as_f64().unwrap(),
            s["reduced_chi2"].as_f64().unwrap(),
            s["delta_chi2"].as_f64().unwrap()
        );
    }
    assert_ne!(best["mode"], "PA");
    assert!(j["tumbler_minus_principal_axis_bic"].as_f64().unwrap() < -100.0);
    let (a, b) = (g("p_phi_l_hours"), g("p_psi_hours"));
    let precession = |p: f64| (p - 8.67).abs() <= 0.34;
    let slow = |p: f64| (p / 54.48 - 1.0).abs() <= 0.10 || (p / (2.0 * 54.48) - 1.0).abs() <= 0.10;
    assert!(
        (precession(a) && slow(b)) || (precession(b) && slow(a)),
        "periods {a} h, {b} h"
    );
    assert!(g("reduced_chi2") < 6.0);
}

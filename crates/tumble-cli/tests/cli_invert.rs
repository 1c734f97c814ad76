//! `tumble invert`: a simulated Lommel-Seeliger tumbler is inverted to its state, every file is
//! written, a solution's scenario re-renders the solution's model through `tumble simulate`, and
//! bad flags are refused before any work.

use std::fs;
use std::path::Path;

use serde_json::Value;

mod common;
use common::{simulate_and_observe, tumble};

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
    eprintln!("best: {best}");
    assert_eq!(best["mode"], "LAM");
    // Periods within 3 sigma; the shape (b/a 0.7, c/a 0.467) within 0.05.
    assert!((g("p_phi_l_hours") - 24.0 * P_PHI_L_DAYS).abs() <= 3.0 * g("sigma_p_phi_l_hours"));
    assert!((g("p_psi_hours") - 24.0 * P_PSI_DAYS).abs() <= 3.0 * g("sigma_p_psi_hours"));
    assert!((g("b_over_a") - 0.7).abs() <= 0.05);
    assert!((g("c_over_a") - 1.4 / 3.0).abs() <= 0.05);
    assert!(g("reduced_chi2") < 1.3);
    assert!(j["tumbler_minus_principal_axis_bic"].as_f64().unwrap() < -100.0);

    // The solution's scenario, rendered by `simulate` (facets at resolution 64), gives the
    // solution's model up to a constant: the render's relative flux error ~0.9/n^2 (1.0857 mag
    // per unit), twice for the mean removed, and a factor 2 of margin.
    let re = dir.path().join("re");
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
    for (flags, what) in [
        (vec!["--phase-deg", "170"], "phase_deg"),
        (vec!["--seeds", "0"], "--seeds"),
        (vec!["--noise-widths=-1"], "noise_widths"),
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
}

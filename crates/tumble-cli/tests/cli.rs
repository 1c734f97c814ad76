//! The `tumble` binary: output formats, and errors that say what was wrong.

use assert_cmd::Command;
use serde_json::Value;

fn tumble() -> Command {
    Command::cargo_bin("tumble").expect("binary built")
}

fn spin_json(args: &[&str]) -> Value {
    let out = tumble()
        .arg("spin")
        .args(args)
        .arg("--json")
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("one JSON object")
}

fn spin_fails(args: &[&str]) -> String {
    let out = tumble().arg("spin").args(args).output().unwrap();
    assert!(!out.status.success(), "expected failure for {args:?}");
    String::from_utf8_lossy(&out.stderr).into_owned()
}

#[test]
fn spin_json_from_l_periods() {
    let v = spin_json(&[
        "--semi-axes-km",
        "6,5,3",
        "--mode",
        "lam",
        "--p-phi-l-days",
        "0.171",
        "--p-psi-days",
        "0.493",
    ]);
    assert_eq!(v["mode"], "LAM");
    // Inertia per unit mass from semi-axes: (b^2 + c^2)/5 etc.
    assert!((v["inertia_km2"]["l"].as_f64().unwrap() - 6.8).abs() < 1e-12);
    assert!((v["inertia_km2"]["i"].as_f64().unwrap() - 9.0).abs() < 1e-12);
    assert!((v["inertia_km2"]["s"].as_f64().unwrap() - 12.2).abs() < 1e-12);
    let p = &v["periods_days"];
    for key in ["psi_l", "psi_s", "theta_l", "theta_s", "phi_l", "phi_s"] {
        assert!(p[key].as_f64().unwrap() > 0.0, "{key}");
    }
    assert!((p["phi_l"].as_f64().unwrap() - 0.171).abs() < 1e-12);
    assert!((p["psi_l"].as_f64().unwrap() - 0.493).abs() < 1e-12);
    assert_eq!(p["psi_l"], p["psi_s"]);
    // M^2/2E = m2e_km2, from the printed E and M.
    let (e, m) = (
        v["energy_km2_per_day2"].as_f64().unwrap(),
        v["momentum_km2_per_day"].as_f64().unwrap(),
    );
    assert!((m * m / (2.0 * e) - v["m2e_km2"].as_f64().unwrap()).abs() < 1e-9);
    assert!(v["k2"].as_f64().unwrap() > 0.0 && v["k2"].as_f64().unwrap() < 1.0);
    assert_eq!(v["other_mode_admissible"], true);
}

#[test]
fn spin_both_modes_and_s_periods() {
    let v = spin_json(&[
        "--semi-axes-km",
        "6,5,3",
        "--mode",
        "sam",
        "--p-phi-s-days",
        "0.2",
        "--p-psi-days",
        "0.7",
        "--both",
    ]);
    assert_eq!(v["mode"], "SAM");
    assert!((v["periods_days"]["phi_s"].as_f64().unwrap() - 0.2).abs() < 1e-12);
    assert_eq!(v["other_mode"]["mode"], "LAM");
}

#[test]
fn spin_from_omega_any_sign() {
    let v = spin_json(&[
        "--semi-axes-km",
        "6,5,3",
        "--omega-rad-per-day",
        "-30,12,-5",
    ]);
    assert_eq!(v["mode"], "LAM");
    assert_eq!(v["branch_sign"], -1.0);
    let v = spin_json(&[
        "--moments-km2",
        "12.2,6.8,9.0",
        "--omega-rad-per-day",
        "3,12,-40",
    ]);
    assert_eq!(v["mode"], "SAM");
}

/// Rotation about a principal axis alone (x = 0) is named as such, with its period 2 pi / |omega|
/// (30 rad/d: 0.20944 d), and not offered as a tumbler in either mode; a state just off the axis
/// is a tumbler.
#[test]
fn spin_about_a_principal_axis_is_not_tumbling() {
    for (omega, axis, mode) in [("30,0,0", "long", "LAM"), ("0,0,-30", "short", "SAM")] {
        let v = spin_json(&["--semi-axes-km", "6,5,3", "--omega-rad-per-day", omega]);
        assert_eq!(v["mode"], mode);
        assert_eq!(v["principal_axis"]["axis"], axis, "{v}");
        let p = v["principal_axis"]["period_days"].as_f64().unwrap();
        // 2 pi I / M with M = I |omega|: the division leaves a few ulps.
        assert!((p - std::f64::consts::TAU / 30.0).abs() < 1e-14, "{p}");
        assert!(v.get("other_mode_admissible").is_none(), "{v}");
        let out = tumble()
            .args([
                "spin",
                "--semi-axes-km",
                "6,5,3",
                "--omega-rad-per-day",
                omega,
            ])
            .output()
            .unwrap();
        let text = String::from_utf8(out.stdout).unwrap();
        assert!(
            text.starts_with(&format!("principal-axis rotation about the {axis} axis")),
            "{text}"
        );
        assert!(!text.contains("also met in"), "{text}");
    }
    let v = spin_json(&[
        "--semi-axes-km",
        "6,5,3",
        "--omega-rad-per-day",
        "30,0.01,0",
    ]);
    assert!(v["principal_axis"].is_null(), "{v}");
}

#[test]
fn table_output_has_units() {
    let out = tumble()
        .args([
            "spin",
            "--semi-axes-km",
            "6,5,3",
            "--energy-km2-per-day2",
            "8502.8",
            "--momentum-km2-per-day",
            "368.8",
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("km^2/day^2") && text.contains("P_phi") && text.contains("S-convention [d]"),
        "{text}"
    );
}

/// The top-level keys of `spin --json` as written: units in the names of dimensional values, in
/// sorted order (the schema's order since its first, map-built output).
#[test]
fn spin_json_keys_carry_units_and_are_sorted() {
    let out = tumble()
        .args([
            "spin",
            "--semi-axes-km",
            "6,5,3",
            "--omega-rad-per-day",
            "30,-12,5",
            "--json",
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let keys: Vec<&str> = text
        .lines()
        .filter_map(|l| l.strip_prefix("  \""))
        .filter_map(|l| l.split('"').next())
        .collect();
    assert_eq!(
        keys,
        [
            "bounds_at_this_momentum",
            "branch_sign",
            "energy_km2_per_day2",
            "inertia_km2",
            "k2",
            "k2_complement",
            "m2e_km2",
            "mode",
            "momentum_km2_per_day",
            "other_mode_admissible",
            "periods_days",
            "principal_axis",
            "taudot_per_day",
            "time_offset_days",
            "x"
        ]
    );
}

#[test]
fn table1_runs() {
    let out = tumble().args(["table1", "--json"]).output().unwrap();
    assert!(out.status.success());
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v.as_array().unwrap().len(), 4);
    assert_eq!(v[0]["cases"], "LAM cases 1, 2");
    assert_eq!(v[0]["semi_axes_km"], serde_json::json!([6.0, 5.0, 3.0]));
    assert!(v[0]["m2e_km2"].as_f64().unwrap() > 0.0, "{}", v[0]);
}

#[test]
fn impossible_periods_name_the_bound() {
    let err = spin_fails(&[
        "--semi-axes-km",
        "6,5,3",
        "--mode",
        "lam",
        "--p-phi-l-days",
        "0.3",
        "--p-psi-days",
        "0.4",
    ]);
    assert!(
        err.contains("A57") && err.contains("below the minimum") && err.contains(" by "),
        "{err}"
    );
}

#[test]
fn bad_input_is_reported() {
    let err = spin_fails(&["--semi-axes-km", "6,-5,3", "--omega-rad-per-day", "1,2,3"]);
    assert!(
        err.contains("semi-axis 1") && err.contains("--semi-axes-km"),
        "{err}"
    );
    let err = spin_fails(&["--semi-axes-km", "6,5", "--omega-rad-per-day", "1,2,3"]);
    assert!(err.contains("three comma-separated numbers"), "{err}");
    let err = spin_fails(&[
        "--semi-axes-km",
        "6,5,3",
        "--mode",
        "lambda",
        "--p-phi-l-days",
        "0.2",
        "--p-psi-days",
        "0.6",
    ]);
    assert!(err.contains("unknown rotation mode"), "{err}");
    let err = spin_fails(&[
        "--semi-axes-km",
        "6,5,3",
        "--p-phi-l-days",
        "0.2",
        "--p-psi-days",
        "0.6",
    ]);
    assert!(err.contains("--mode"), "{err}");
    let err = spin_fails(&[
        "--semi-axes-km",
        "6,5,3",
        "--mode",
        "lam",
        "--p-phi-l-days",
        "nan",
        "--p-psi-days",
        "0.6",
    ]);
    assert!(err.contains("P_phi_L"), "{err}");
    let err = spin_fails(&["--semi-axes-km", "6,5,3"]);
    assert!(err.contains("exactly one state"), "{err}");
    let err = spin_fails(&[
        "--semi-axes-km",
        "6,5,3",
        "--energy-km2-per-day2",
        "1",
        "--momentum-km2-per-day",
        "100",
    ]);
    assert!(err.contains("outside [I_l, I_s]"), "{err}");
    let err = spin_fails(&["--moments-km2", "1,1,3", "--omega-rad-per-day", "1,2,3"]);
    assert!(err.contains("triangle inequality"), "{err}");
    // One P_psi flag for both conventions (as identify has it); the P_phi says which.
    let err = spin_fails(&[
        "--semi-axes-km",
        "6,5,3",
        "--mode",
        "lam",
        "--p-psi-days",
        "0.5",
    ]);
    assert!(
        err.contains("--p-psi-days needs --p-phi-l-days or --p-phi-s-days"),
        "{err}"
    );
    let err = spin_fails(&[
        "--semi-axes-km",
        "6,5,3",
        "--mode",
        "lam",
        "--p-phi-l-days",
        "0.2",
        "--p-phi-s-days",
        "0.2",
        "--p-psi-days",
        "0.5",
    ]);
    assert!(
        err.contains("give one of --p-phi-l-days and --p-phi-s-days"),
        "{err}"
    );
}

/// `--p-psi-l-days`, the flag's old name, is the same flag.
#[test]
fn the_old_p_psi_flag_is_the_same_flag() {
    let args = |psi: &str| {
        spin_json(&[
            "--semi-axes-km",
            "6,5,3",
            "--mode",
            "lam",
            "--p-phi-l-days",
            "0.171",
            psi,
            "0.493",
        ])
    };
    assert_eq!(args("--p-psi-l-days"), args("--p-psi-days"));
}

#[test]
fn identify_names_table2_signatures() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("peaks.json");
    // LAM case 1: 1/P_phi_L = 5.848, 1/P_psi = 2.028 c/d; E = 2/P_phi_S, A, and an unexplained line.
    let (fl, fp) = (1.0 / 0.171, 1.0 / 0.493);
    let peaks = format!(
        r#"[{{"freq_cpd": {}, "power": 1.0}}, {{"freq_cpd": {}, "power": 0.5}}, {{"freq_cpd": 13.0, "power": 0.1}}]"#,
        2.0 * (fl + fp),
        fl + 0.003
    );
    std::fs::write(&f, peaks).unwrap();
    let out = tumble()
        .arg("identify")
        .arg(&f)
        .args([
            "--p-phi-l-days",
            "0.171",
            "--p-psi-days",
            "0.493",
            "--resolution-cpd",
            "0.0333",
            "--json",
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v[0]["identification"]["label"], "E");
    assert_eq!(v[0]["identification"]["signature_s"], "2/P_phi_S");
    assert_eq!(v[1]["identification"]["label"], "A");
    assert_eq!(v[2]["identification"]["kind"], "unexplained");
    // S-convention input gives the same answer (eq 10).
    let p_phi_s = 1.0 / (fl + fp);
    let out2 = tumble()
        .arg("identify")
        .arg(&f)
        .args([
            "--p-phi-s-days",
            &p_phi_s.to_string(),
            "--p-psi-days",
            "0.493",
            "--resolution-cpd",
            "0.0333",
            "--json",
        ])
        .output()
        .unwrap();
    let v2: Value = serde_json::from_slice(&out2.stdout).unwrap();
    assert_eq!(v2[0]["identification"]["label"], "E");
    // Bad input names what is wrong.
    std::fs::write(&f, r#"[{"freq": 1.0, "power": 1.0}]"#).unwrap();
    let out = tumble()
        .arg("identify")
        .arg(&f)
        .args([
            "--p-phi-l-days",
            "0.171",
            "--p-psi-days",
            "0.493",
            "--resolution-cpd",
            "0.03",
        ])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("peak 0 has no number \"freq_cpd\""));
}

/// A negative number after a flag is that flag's value (and is checked as one), not an unknown
/// flag: no `--flag=-3` needed.
#[test]
fn negative_values_are_values() {
    let err = spin_fails(&[
        "--semi-axes-km",
        "6,5,3",
        "--mode",
        "lam",
        "--p-phi-l-days",
        "-0.171",
        "--p-psi-days",
        "0.493",
    ]);
    assert!(!err.contains("unexpected argument"), "{err}");
    assert!(err.contains("-0.171"), "{err}");
    let out = tumble()
        .args(["reproduce", "--days", "-3", "--out", "never"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--days must be between 2 and 1000, got -3"),
        "{err}"
    );
    assert!(!std::path::Path::new("never").exists());
}

/// The one output rule (`src/output.rs`): a run that fails, before its work or after it, leaves
/// neither its output folder nor a staging folder; a run whose files cannot all be moved in (a
/// folder where a file goes) moves none of them; and impossible outputs and `--days` are refused
/// before any work.
#[test]
fn a_failed_run_leaves_no_files() {
    let dir = tempfile::tempdir().unwrap();
    let listing = || {
        let mut v: Vec<String> = std::fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    };
    let fails = |args: &[&std::ffi::OsStr]| {
        let o = tumble().args(args).output().unwrap();
        assert!(!o.status.success(), "expected a failure: {args:?}");
        String::from_utf8_lossy(&o.stderr).into_owned()
    };
    let os = |s: &str| std::ffi::OsString::from(s);
    let p = |name: &str| dir.path().join(name).into_os_string();

    // Constant magnitudes: analyze fails after reading and fitting.
    let mut constant = String::from("time_days,mag\n");
    let mut varying = String::from("time_days,mag\n");
    for i in 0..200 {
        let t = i as f64 * 0.013;
        constant.push_str(&format!("{t},12.0\n"));
        varying.push_str(&format!(
            "{t},{}\n",
            12.0 + 0.3 * (2.0 * 3.7 * std::f64::consts::PI * t).sin()
        ));
    }
    std::fs::write(dir.path().join("constant.csv"), constant).unwrap();
    std::fs::write(dir.path().join("varying.csv"), varying).unwrap();
    let e = fails(&[&os("analyze"), &p("constant.csv"), &os("--out"), &p("a")]);
    eprintln!("analyze: {e}");
    assert_eq!(listing(), ["constant.csv", "varying.csv"]);

    // A folder where spectrum.csv goes: the spectrum is computed, and nothing is moved in.
    std::fs::create_dir_all(dir.path().join("s/spectrum.csv")).unwrap();
    let e = fails(&[&os("spectrum"), &p("varying.csv"), &os("--out"), &p("s")]);
    assert!(e.contains("in the way"), "{e}");
    let inside: Vec<_> = std::fs::read_dir(dir.path().join("s")).unwrap().collect();
    assert_eq!(inside.len(), 1, "{inside:?}");
    assert_eq!(listing(), ["constant.csv", "s", "varying.csv"]);

    // Refused before any work.
    let e = fails(&[
        &os("reproduce"),
        &os("--days"),
        &os("1e6"),
        &os("--out"),
        &p("r"),
    ]);
    assert!(e.contains("--days must be between 2 and 1000"), "{e}");
    let scenario = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/lam_ellipsoid_fixed.toml")
        .into_os_string();
    let under_a_file = dir.path().join("constant.csv/x").into_os_string();
    let e = fails(&[&os("simulate"), &scenario, &os("--out"), &under_a_file]);
    assert!(e.contains("cannot be made"), "{e}");
    let e = fails(&[
        &os("spectrum"),
        &p("varying.csv"),
        &os("--out"),
        &p("constant.csv"),
    ]);
    assert!(e.contains("is not a folder"), "{e}");
    assert_eq!(listing(), ["constant.csv", "s", "varying.csv"]);
}

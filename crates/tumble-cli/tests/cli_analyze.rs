//! `tumble analyze`: a simulated tumbler recovered through simulate + observe + analyze, the
//! 'Oumuamua compilation, the two ALCDEF principal-axis rotators, and bad input.

use std::fs;
use std::path::Path;

use serde_json::Value;

mod common;
use common::{real_data, simulate_and_observe, tumble};

fn analyze_json(input: &Path, out: &Path, extra: &[&str]) -> Value {
    let o = tumble()
        .arg("analyze")
        .arg(input)
        .arg("--out")
        .arg(out)
        .arg("--json")
        .args(extra)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in [
        "report.html",
        "summary.json",
        "folded.png",
        "folded.svg",
        "spectrum.svg",
        "residuals.svg",
        "candidates.csv",
        "data_fit.csv",
        "spectrum.csv",
        "interpretations.json",
        "peaks.json",
    ] {
        assert!(out.join(f).exists(), "{f} missing");
    }
    serde_json::from_slice(&o.stdout).expect("--json prints JSON")
}

fn f(v: &Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key} missing in {v}"))
}

/// simulate + observe + analyze of a known state (12 days at 10 min, 8-hour nights, 20% losses,
/// 0.01 mag noise, Lambert): the fitted bases are small combinations of the true frequencies
/// within 3 standard errors, and an admissible reading gives the true P_phi_L and P_psi (in
/// either convention: the state is the same).
fn recover(mode: &str, semi_axes: [f64; 3], p_phi_l: f64, p_psi: f64, seed: u64) {
    let dir = tempfile::tempdir().unwrap();
    let [a, b, c] = semi_axes;
    let scenario = format!(
        r#"
[shape]
kind = "ellipsoid"
semi_axes_km = [{a}, {b}, {c}]
[spin]
mode = "{mode}"
p_phi_l_days = {p_phi_l}
p_psi_l_days = {p_psi}
[geometry]
observer = [0.8, 0.0, 0.6]
sun = [0.8, 0.05, 0.6]
[scattering]
law = "lambert"
[times]
start_days = 0.0
end_days = 12.0
step_minutes = 10.0
"#
    );
    let obs = simulate_and_observe(dir.path(), &scenario, seed, 0.01, 0.2);
    let axes = format!("{a},{b},{c}");
    let j = analyze_json(&obs, &dir.path().join("an"), &["--semi-axes-km", &axes]);
    assert_eq!(j["single_period_rejected"], true, "{mode}");
    let (f1, f2) = (f(&j, "f1_per_hour"), f(&j, "f2_per_hour"));
    let (s1, s2) = (f(&j, "f1_sigma_per_hour"), f(&j, "f2_sigma_per_hour"));
    let f_phi_l = 1.0 / (24.0 * p_phi_l);
    let f_psi = 1.0 / (24.0 * p_psi);
    eprintln!(
        "{mode}: f1 = {f1:.7} +- {s1:.1e}, f2 = {f2:.7} +- {s2:.1e} /h; truth f_phi_L = {f_phi_l:.7}, f_psi = {f_psi:.7} /h"
    );
    for (name, fb, sb) in [("f1", f1, s1), ("f2", f2, s2)] {
        let best = (-3..=3)
            .flat_map(|n| (-3..=3).map(move |m| (n, m)))
            .map(|(n, m)| (f64::from(n) * f_phi_l + f64::from(m) * f_psi - fb).abs())
            .fold(f64::INFINITY, f64::min);
        assert!(
            best <= 3.0 * sb,
            "{mode} {name} = {fb}/h is {best} from every combination (sigma {sb})"
        );
    }
    // Periods of a reading: combinations g = f2 - a f1 (a <= 2) of the bases have
    // sigma <= s2 + 2 s1, and P_phi_L = 1/(f_phi_S - f_psi) adds one more such error.
    let readings = j["interpretations"].as_array().unwrap();
    let tol_f = 3.0 * 2.0 * (s2 + 2.0 * s1);
    let truth = readings.iter().find(|r| {
        r["mode"] == mode
            && r["admissible"] == true
            && (1.0 / (24.0 * f(r, "p_phi_l_days")) - f_phi_l).abs() <= tol_f
            && (1.0 / (24.0 * f(r, "p_psi_days")) - f_psi).abs() <= tol_f
    });
    let truth = truth.unwrap_or_else(|| {
        panic!(
            "no admissible {mode} reading near P_phi_L = {p_phi_l} d, P_psi = {p_psi} d:\n{}",
            serde_json::to_string_pretty(readings).unwrap()
        )
    });
    eprintln!(
        "{mode}: true reading [{}] {}",
        truth["basis"], truth["description"]
    );
    // The blind ranking lists it among its best readings.
    let ranked = j["readings_ranked"].as_array().unwrap();
    let rank = ranked.iter().position(|r| {
        r["mode"] == mode
            && (1.0 / (24.0 * f(r, "p_phi_l_days")) - f_phi_l).abs() <= tol_f
            && (1.0 / (24.0 * f(r, "p_psi_days")) - f_psi).abs() <= tol_f
    });
    eprintln!(
        "{mode}: rank of the true reading {:?} of {}",
        rank.map(|k| k + 1),
        ranked.len()
    );
    assert!(
        rank.is_some_and(|k| k < 3),
        "{mode}: true reading not in the top 3"
    );
    // Solved at the true shape, the ellipsoid forbids none of the significant terms.
    assert_eq!(
        truth["forbidden_terms"].as_array().unwrap().len(),
        0,
        "{mode}"
    );
    assert!(truth["state"].is_object());
}

/// Table 1's LAM cases 1-2 (6 x 5 x 3 km).
#[test]
fn simulated_lam_is_recovered_with_its_true_reading() {
    recover("LAM", [6.0, 5.0, 3.0], 0.171, 0.493, 7);
}

/// Table 1's SAM cases 1-2 (6 x 5 x 3 km).
#[test]
fn simulated_sam_is_recovered_with_its_true_reading() {
    recover("SAM", [6.0, 5.0, 3.0], 0.317, 0.692, 11);
}

/// 'Oumuamua (Fraser et al. 2018, H_r): the single period is rejected and a two-period solution
/// within 0.003/h of (0.126, 0.135)/h is among the candidates that the data do not distinguish
/// from the best (Delta BIC < 10).
#[test]
#[ignore = "real data: needs the Fraser et al. (2018) table from ../shared/real-data (scripts/public_data.sh)"]
fn real_data_oumuamua_rejects_one_period_and_finds_frasers_pair() {
    let csv = real_data("oumuamua/fraser2018/fraser2018_suppl_table1.csv");
    let dir = tempfile::tempdir().unwrap();
    let j = analyze_json(&csv, dir.path(), &["--mag-col", "H_r"]);
    assert_eq!(j["time_scale"], "MJD");
    assert_eq!(j["single_period_rejected"], true);
    assert!(f(&j, "delta_bic_single_minus_two") > 100.0);
    let cands = j["candidates"].as_array().unwrap();
    eprintln!("'Oumuamua candidates (f1, f2 per hour, Delta BIC):");
    for c in cands {
        eprintln!(
            "  {:.5} {:.5} {:.1}",
            f(c, "f1_per_hour"),
            f(c, "f2_per_hour"),
            f(c, "delta_bic")
        );
    }
    let hit = cands.iter().find(|c| {
        f(c, "delta_bic") < 10.0
            && (f(c, "f1_per_hour") - 0.126).abs() < 0.003
            && (f(c, "f2_per_hour") - 0.135).abs() < 0.003
    });
    assert!(hit.is_some(), "no candidate near (0.126, 0.135)/h");
}

/// The two ALCDEF principal-axis rotators: one period, close to the published one.
#[test]
#[ignore = "real data: needs ALCDEF files from ../shared/real-data (scripts/public_data.sh)"]
fn real_data_alcdef_principal_axis_rotators_need_one_period() {
    for (file, published_h) in [
        ("ALCDEF_999_Zachia_20170614_142554.txt", 22.837),
        ("ALCDEF_1_Ceres.TXT", 9.07417),
    ] {
        let path = real_data(&format!("alcdef/{file}"));
        let dir = tempfile::tempdir().unwrap();
        let j = analyze_json(&path, dir.path(), &[]);
        let p = f(&j, "single_period_hours");
        let sp = f(&j, "single_period_sigma_hours");
        eprintln!(
            "{file}: {p:.5} +- {sp:.5} h, published {published_h} h ({:+.3}%, {:+.1} sigma); \
             BIC(single) - BIC(two) = {:.1}",
            100.0 * (p / published_h - 1.0),
            (p - published_h) / sp,
            f(&j, "delta_bic_single_minus_two")
        );
        assert_eq!(j["single_period_rejected"], false, "{file}");
        // These few short nights (4 and 5 of 1.3-5 h) fix the period to a few tenths of a per
        // cent: within 1% of the published period, and within 4 of its own standard errors.
        assert!((p / published_h - 1.0).abs() < 0.01, "{file}: {p} h");
        assert!((p - published_h).abs() < 4.0 * sp, "{file}: {p} +- {sp} h");
    }
}

#[test]
fn bad_alcdef_names_the_line_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("bad.txt");
    fs::write(
        &f,
        "STARTMETADATA\nOBJECTNAME=X\nDELIMITER=PIPE\nENDMETADATA\nDATA=2451910.6|17.8|0.02\nDATA=2451910.7|oops|0.02\nENDDATA\n",
    )
    .unwrap();
    let out = dir.path().join("out");
    let o = tumble()
        .arg("analyze")
        .arg(&f)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("bad.txt:6"), "{err}");
    assert!(!out.join("report.html").exists());
}

/// A CSV whose nights have their own zero points (`--block-col`): the offsets are fitted and the
/// period found; with `--zero-point fixed` the offsets stay in the data.
#[test]
fn csv_blocks_get_their_own_zero_points() {
    let dir = tempfile::tempdir().unwrap();
    let p_days: f64 = 0.3;
    let offsets = [0.0, 0.4, -0.25];
    let mut text = String::from("night,jd,mag,mag_err\n");
    for (n, off) in offsets.iter().enumerate() {
        for i in 0..60 {
            let t = 2_451_000.5 + n as f64 + 0.25 * f64::from(i) / 60.0;
            let ph = std::f64::consts::TAU * t / p_days;
            let m = 15.0 + off + 0.2 * (2.0 * ph).cos() + 0.05 * ph.sin();
            text.push_str(&format!("n{n},{t:.6},{m:.6},0.01\n"));
        }
    }
    let csv = dir.path().join("nights.csv");
    fs::write(&csv, text).unwrap();
    let j = analyze_json(
        &csv,
        &dir.path().join("a"),
        &["--block-col", "night", "--published-period-hours", "7.2"],
    );
    assert_eq!(j["time_scale"], "JD");
    let blocks = j["blocks"].as_array().unwrap();
    assert_eq!(blocks.len(), 3);
    assert!(blocks.iter().all(|b| b["fit_offset"] == true));
    assert_eq!(j["single_period_rejected"], false);
    let p = f(&j, "single_period_hours");
    // Noise-free data rounded to 1e-6 mag: the period to ~1e-6 relative.
    assert!((p - 24.0 * p_days).abs() < 1e-4, "{p} h");
    let pub_single = &j["published"]["single"];
    assert!(f(pub_single, "difference_hours").abs() < 1e-4);
    // Held at the zero points as given, the offsets of 0.4 and -0.25 mag spoil the fit (a long
    // "period" absorbs part of them).
    let fixed = analyze_json(
        &csv,
        &dir.path().join("b"),
        &["--block-col", "night", "--zero-point", "fixed"],
    );
    let fixed_blocks = fixed["blocks"].as_array().unwrap();
    assert!(fixed_blocks.iter().all(|b| b["fit_offset"] == false));
    let (rms_fit, rms_fixed) = (
        f(&j["single"], "rms_residual_mag"),
        f(&fixed["single"], "rms_residual_mag"),
    );
    assert!(rms_fit < 1e-5, "{rms_fit}");
    assert!(rms_fixed > 100.0 * rms_fit, "{rms_fixed} vs {rms_fit}");
    // A missing block column is named.
    let o = tumble()
        .arg("analyze")
        .arg(&csv)
        .args(["--out"])
        .arg(dir.path().join("c"))
        .args(["--block-col", "telescope"])
        .output()
        .unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("nights.csv:1") && err.contains("telescope"),
        "{err}"
    );
}

/// An ALCDEF file cut short (its last block without the ENDDATA of the others): analyze reads
/// it, and the reader's warning, with the file and line, reaches the terminal as well as
/// summary.json.
#[test]
fn alcdef_warnings_reach_the_terminal() {
    let dir = tempfile::tempdir().unwrap();
    let mut text = String::new();
    for night in 0..3 {
        text.push_str(
            "STARTMETADATA\nOBJECTNAME=X\nDELIMITER=PIPE\nDIFFERMAGS=FALSE\nSTANDARD=TRANSFORMED\nENDMETADATA\n",
        );
        for i in 0..60 {
            let t = 2_451_000.5 + f64::from(night) + 0.25 * f64::from(i) / 60.0;
            let ph = std::f64::consts::TAU * t / 0.3;
            let m = 15.0 + 0.2 * (2.0 * ph).cos() + 0.05 * ph.sin();
            text.push_str(&format!("DATA={t:.6}|{m:.6}|0.01\n"));
        }
        if night < 2 {
            text.push_str("ENDDATA\n");
        }
    }
    let f = dir.path().join("cut.alcdef");
    fs::write(&f, &text).unwrap();
    let out = dir.path().join("a");
    let o = tumble()
        .arg("analyze")
        .arg(&f)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    let last = text.lines().count();
    assert!(
        err.contains(&format!("note: {}:{last}: ", f.display())) && err.contains("cut short"),
        "{err}"
    );
    let j: Value =
        serde_json::from_str(&fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert!(
        j["notes"]
            .as_array()
            .unwrap()
            .iter()
            .any(|n| n.as_str().unwrap().contains("cut short")),
        "{}",
        j["notes"]
    );
}

/// Every object's keys in a JSON text, in the order written, one list per object.
fn keys_per_object(json: &str) -> Vec<Vec<String>> {
    let chars: Vec<char> = json.chars().collect();
    let (mut stack, mut done): (Vec<Option<Vec<String>>>, Vec<Vec<String>>) = (vec![], vec![]);
    let (mut i, mut cur) = (0, String::new());
    while i < chars.len() {
        match chars[i] {
            '"' => {
                cur.clear();
                i += 1;
                while chars[i] != '"' {
                    if chars[i] == '\\' {
                        i += 1;
                    }
                    cur.push(chars[i]);
                    i += 1;
                }
                // A key: a string followed by a colon (after blanks) inside an object.
                let mut j = i + 1;
                while chars.get(j).is_some_and(|c| c.is_whitespace()) {
                    j += 1;
                }
                if chars.get(j) == Some(&':')
                    && let Some(Some(keys)) = stack.last_mut()
                {
                    keys.push(cur.clone());
                }
            }
            '{' => stack.push(Some(Vec::new())),
            '[' => stack.push(None),
            '}' | ']' => {
                if let Some(Some(keys)) = stack.pop() {
                    done.push(keys);
                }
            }
            _ => {}
        }
        i += 1;
    }
    done
}

/// The summary's text: the same bytes on stdout (`--json`) and in summary.json, every object's
/// keys in sorted order (the schema's order, the derived structs' field order), and block names
/// of a quoted CSV column (commas, doubled quotes) as written.
#[test]
fn summary_json_has_sorted_keys_and_quoted_block_names() {
    let dir = tempfile::tempdir().unwrap();
    let mut text = String::from("jd,mag,mag_err,site\n");
    for n in 0..2 {
        for i in 0..50 {
            let t = 2_451_000.5 + n as f64 + 0.25 * f64::from(i) / 50.0;
            let ph = std::f64::consts::TAU * t / 0.3;
            let m = 15.0 + 0.3 * n as f64 + 0.2 * (2.0 * ph).cos();
            let site = ["\"La Silla, \"\"2.2m\"\"\"", "Mauna Kea"][n];
            text.push_str(&format!("{t:.6},{m:.6},0.01,{site}\n"));
        }
    }
    let csv = dir.path().join("sites.csv");
    fs::write(&csv, text).unwrap();
    let out = dir.path().join("a");
    let o = tumble()
        .arg("analyze")
        .arg(&csv)
        .arg("--out")
        .arg(&out)
        .args(["--json", "--block-col", "site"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let written = fs::read_to_string(out.join("summary.json")).unwrap();
    let printed = String::from_utf8(o.stdout).unwrap();
    assert_eq!(printed.trim_end(), written);
    let objects = keys_per_object(&written);
    assert!(objects.len() > 10);
    for keys in &objects {
        let mut sorted = keys.clone();
        sorted.sort();
        assert_eq!(keys, &sorted);
    }
    let j: Value = serde_json::from_str(&written).unwrap();
    let names: Vec<&str> = j["blocks"]
        .as_array()
        .unwrap()
        .iter()
        .map(|b| b["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["La Silla, \"2.2m\"", "Mauna Kea"]);
    assert!(
        j["blocks"]
            .as_array()
            .unwrap()
            .iter()
            .all(|b| b["n_points"] == 50)
    );
}

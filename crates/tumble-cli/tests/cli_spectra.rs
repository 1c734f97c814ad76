//! `tumble observe` and `tumble spectrum`: files written, reproducibility, and errors that name
//! the file, line and column.

use std::fs;
use std::path::Path;

use assert_cmd::Command;
use serde_json::Value;

fn tumble() -> Command {
    Command::cargo_bin("tumble").expect("binary built")
}

/// 20 days at 5-minute cadence of two sines (5.848 and 4.056 c/d), written as `time_days,mag`.
fn write_lightcurve(path: &Path) {
    let mut s = String::from("time_days,mag\n");
    for k in 0..(20 * 288) {
        let t = k as f64 * 5.0 / 1440.0;
        let m = 0.3 * (std::f64::consts::TAU * 5.848 * t).cos()
            + 0.1 * (std::f64::consts::TAU * 4.056 * t + 1.0).cos();
        s.push_str(&format!("{t},{m}\n"));
    }
    fs::write(path, s).unwrap();
}

fn run_ok(cmd: &mut Command) -> String {
    let out = cmd.output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stderr).into_owned()
}

fn run_err(cmd: &mut Command) -> String {
    let out = cmd.output().unwrap();
    assert!(!out.status.success());
    String::from_utf8_lossy(&out.stderr).into_owned()
}

#[test]
fn observe_is_reproducible_and_nightly() {
    let dir = tempfile::tempdir().unwrap();
    let lc = dir.path().join("lc.csv");
    write_lightcurve(&lc);
    let a = dir.path().join("a.csv");
    let b = dir.path().join("b.csv");
    let c = dir.path().join("c.csv");
    for (out, seed) in [(&a, "7"), (&b, "7"), (&c, "8")] {
        run_ok(
            tumble()
                .arg("observe")
                .arg(&lc)
                .arg("--out")
                .arg(out)
                .args(["--seed", seed]),
        );
    }
    let (ta, tb, tc) = (
        fs::read(&a).unwrap(),
        fs::read(&b).unwrap(),
        fs::read(&c).unwrap(),
    );
    assert_eq!(ta, tb, "same seed, same bytes");
    assert_ne!(ta, tc);
    let text = String::from_utf8(ta).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("time_days,mag,mag_err"));
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    // 8 h of every 24 h, 30% lost: about 0.7/3 of the input.
    let frac = rows.len() as f64 / (20.0 * 288.0);
    assert!((frac - 0.7 / 3.0).abs() < 0.02, "{frac}");
    assert!(
        rows.iter()
            .all(|r| r[0].rem_euclid(1.0) < 8.0 / 24.0 && r[2] == 0.05)
    );
}

#[test]
fn spectrum_methods_write_their_files() {
    let dir = tempfile::tempdir().unwrap();
    let lc = dir.path().join("lc.csv");
    write_lightcurve(&lc);
    let obs = dir.path().join("obs.csv");
    run_ok(
        tumble()
            .arg("observe")
            .arg(&lc)
            .arg("--out")
            .arg(&obs)
            .args(["--seed", "1"]),
    );
    for (input, method) in [
        (&lc, "fft"),
        (&obs, "dirty"),
        (&obs, "clean"),
        (&obs, "lomb-scargle"),
    ] {
        let out = dir.path().join(method);
        run_ok(
            tumble()
                .arg("spectrum")
                .arg(input)
                .args(["--method", method, "--fmax-cpd", "10", "--out"])
                .arg(&out),
        );
        for f in ["spectrum.csv", "peaks.json", "spectrum.png", "spectrum.svg"] {
            assert!(out.join(f).is_file(), "{method}: {f}");
        }
        assert_eq!(
            out.join("window.csv").is_file(),
            method == "dirty" || method == "clean"
        );
        let header = fs::read_to_string(out.join("spectrum.csv"))
            .unwrap()
            .lines()
            .next()
            .unwrap()
            .to_string();
        let want = if method == "lomb-scargle" {
            "freq_cpd,power"
        } else {
            "freq_cpd,power,amplitude"
        };
        assert_eq!(header, want, "{method}");
        let peaks: Value =
            serde_json::from_str(&fs::read_to_string(out.join("peaks.json")).unwrap()).unwrap();
        let top = peaks[0]["freq_cpd"].as_f64().unwrap();
        assert!(
            (top - 5.848).abs() < 0.01,
            "{method}: strongest peak at {top}"
        );
        assert!(peaks[0]["snr"].as_f64().unwrap() > 4.0);
        // No temporary files left behind.
        assert!(
            fs::read_dir(&out).unwrap().all(|e| !e
                .unwrap()
                .file_name()
                .to_string_lossy()
                .starts_with('.'))
        );
    }
}

#[test]
fn bad_csv_names_file_line_and_column() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("bad.csv");
    let out = dir.path().join("out");
    fs::write(&f, "time_days,mag,mag_err\n0.0,1.0,0.05\n0.1,abc,0.05\n").unwrap();
    let err = run_err(tumble().arg("spectrum").arg(&f).arg("--out").arg(&out));
    assert!(
        err.contains("bad.csv:3") && err.contains("\"mag\"") && err.contains("not a number"),
        "{err}"
    );
    assert!(!out.exists(), "nothing written for bad input");
    fs::write(&f, "time_days,mag\n0.0,1.0\n0.1,nan\n0.2,1.1\n").unwrap();
    let err = run_err(tumble().arg("spectrum").arg(&f).arg("--out").arg(&out));
    assert!(
        err.contains("bad.csv:3") && err.contains("--skip-invalid"),
        "{err}"
    );
    fs::write(&f, "time_days,mag,mag_err\n0.0,1.0,-0.1\n").unwrap();
    let err = run_err(tumble().arg("spectrum").arg(&f).arg("--out").arg(&out));
    assert!(
        err.contains("bad.csv:2") && err.contains("positive"),
        "{err}"
    );
    fs::write(&f, "time_days,mag\n").unwrap();
    let err = run_err(tumble().arg("spectrum").arg(&f).arg("--out").arg(&out));
    assert!(err.contains("no data rows"), "{err}");
    fs::write(&f, "when,brightness\n1,2\n").unwrap();
    let err = run_err(tumble().arg("spectrum").arg(&f).arg("--out").arg(&out));
    assert!(
        err.contains("no time column") && err.contains("--time-col"),
        "{err}"
    );
    let err = run_err(
        tumble()
            .arg("spectrum")
            .arg(&f)
            .args(["--time-col", "when", "--mag-col", "bright", "--out"])
            .arg(&out),
    );
    assert!(err.contains("no column named \"bright\""), "{err}");
    let err = run_err(
        tumble()
            .arg("spectrum")
            .arg(dir.path().join("missing.csv"))
            .arg("--out")
            .arg(&out),
    );
    assert!(err.contains("missing.csv"), "{err}");
    // A named time column with JD values, unsorted, duplicates: handled.
    fs::write(
        &f,
        "JD,mag\n2458000.7,1.0\n2458000.1,1.2\n2458000.1,1.3\n2458000.4,0.9\n2458000.2,1.1\n",
    )
    .unwrap();
    run_ok(
        tumble()
            .arg("spectrum")
            .arg(&f)
            .args(["--method", "dirty", "--min-snr", "0", "--out"])
            .arg(&out),
    );
    let summary: Value =
        serde_json::from_str(&fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["time_format"], "JD");
    assert_eq!(summary["time_origin_days"], 2458000.1);
}

#[test]
fn observe_bad_options() {
    let dir = tempfile::tempdir().unwrap();
    let lc = dir.path().join("lc.csv");
    write_lightcurve(&lc);
    let out = dir.path().join("o.csv");
    let err = run_err(
        tumble()
            .arg("observe")
            .arg(&lc)
            .arg("--out")
            .arg(&out)
            .args(["--seed", "1", "--drop-fraction", "1.5"]),
    );
    assert!(err.contains("drop_fraction"), "{err}");
    let err = run_err(
        tumble()
            .arg("observe")
            .arg(&lc)
            .arg("--out")
            .arg(&out)
            .args(["--seed", "1", "--hours-per-night", "0"]),
    );
    assert!(err.contains("hours_per_night"), "{err}");
    assert!(!out.exists());
    let w = dir.path().join("w.csv");
    fs::write(&w, "start_days,end_days\n1.0,oops\n").unwrap();
    let err = run_err(
        tumble()
            .arg("observe")
            .arg(&lc)
            .arg("--out")
            .arg(&out)
            .args(["--seed", "1", "--windows"])
            .arg(&w),
    );
    assert!(err.contains("w.csv:2") && err.contains("end_days"), "{err}");
    fs::write(&w, "start_days,end_days\n1.0,2.0\n5.0,5.5\n").unwrap();
    run_ok(
        tumble()
            .arg("observe")
            .arg(&lc)
            .arg("--out")
            .arg(&out)
            .args(["--seed", "1", "--windows"])
            .arg(&w),
    );
}

/// Regressions from review: quoted fields with commas, a UTF-8 BOM, a noiseless observe output read
/// back, absurd grid sizes refused without aborting.
#[test]
fn odd_but_valid_inputs_and_absurd_grids() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("q.csv");
    let mut text = String::from("\u{feff}\"time_days\",\"mag\",\"note\"\n");
    for k in 0..200 {
        let t = k as f64 * 0.01;
        text.push_str(&format!(
            "{t},{},\"a, b\"\n",
            (std::f64::consts::TAU * 3.0 * t).sin()
        ));
    }
    fs::write(&f, text).unwrap();
    let out = dir.path().join("o");
    run_ok(
        tumble()
            .arg("spectrum")
            .arg(&f)
            .args(["--method", "dirty", "--out"])
            .arg(&out),
    );
    // A noiseless observing run of a series without errors writes no error column, and reads back.
    let obs = dir.path().join("obs.csv");
    run_ok(
        tumble()
            .arg("observe")
            .arg(&f)
            .arg("--out")
            .arg(&obs)
            .args(["--seed", "3", "--noise-mag", "0", "--hours-per-night", "24"]),
    );
    assert!(
        fs::read_to_string(&obs)
            .unwrap()
            .starts_with("time_days,mag\n")
    );
    run_ok(
        tumble()
            .arg("spectrum")
            .arg(&obs)
            .args(["--method", "lomb-scargle", "--out"])
            .arg(dir.path().join("o2")),
    );
    // Absurd grids are refused with a message (no allocation abort).
    let err = run_err(
        tumble()
            .arg("spectrum")
            .arg(&f)
            .args(["--oversampling", "1e9", "--out"])
            .arg(dir.path().join("o3")),
    );
    assert!(err.contains("frequencies, more than"), "{err}");
    let err = run_err(
        tumble()
            .arg("spectrum")
            .arg(&f)
            .args(["--oversampling", "0", "--out"])
            .arg(dir.path().join("o4")),
    );
    assert!(err.contains("--oversampling"), "{err}");
    // A reversed window names the log file and line.
    let w = dir.path().join("w.csv");
    fs::write(&w, "start_days,end_days\n0.0,0.5\n1.0,0.5\n").unwrap();
    let err = run_err(
        tumble()
            .arg("observe")
            .arg(&f)
            .arg("--out")
            .arg(dir.path().join("x.csv"))
            .args(["--seed", "1", "--windows"])
            .arg(&w),
    );
    assert!(err.contains("w.csv:3"), "{err}");
}

//! `tumble recovery`: all files or none, the same bytes for the same seed, bad arguments refused
//! before any work.

use std::fs;

use assert_cmd::Command;

fn tumble() -> Command {
    Command::cargo_bin("tumble").unwrap()
}

#[test]
fn recovery_writes_every_file_and_repeats_its_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let run = |name: &str| {
        let out = dir.path().join(name);
        let o = tumble()
            .args([
                "recovery",
                "--cases",
                "3",
                "--seed",
                "5",
                "--patterns",
                "night",
                "--out",
            ])
            .arg(&out)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        out
    };
    let a = run("a");
    let b = run("b");
    for f in [
        "cases.csv",
        "cases.json",
        "summary.json",
        "summary.md",
        "timing.json",
        "recovery_snr.png",
        "recovery_snr.svg",
    ] {
        assert!(a.join(f).is_file(), "{f} missing");
    }
    for f in ["cases.csv", "cases.json", "summary.json", "summary.md"] {
        assert_eq!(
            fs::read(a.join(f)).unwrap(),
            fs::read(b.join(f)).unwrap(),
            "{f} differs between two runs with the same seed"
        );
    }
    let csv = fs::read_to_string(a.join("cases.csv")).unwrap();
    assert_eq!(csv.lines().count(), 4, "a header and a row per case");
    let s: serde_json::Value =
        serde_json::from_slice(&fs::read(a.join("summary.json")).unwrap()).unwrap();
    assert_eq!(s["cases"], 3);
}

#[test]
fn recovery_refuses_bad_arguments_before_working() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let o = tumble()
        .args(["recovery", "--cases", "3", "--patterns", "nightly", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("unknown pattern"));
    assert!(!out.exists(), "nothing written");
    let file = dir.path().join("file.txt");
    fs::write(&file, "x").unwrap();
    let o = tumble()
        .args(["recovery", "--cases", "3", "--out"])
        .arg(&file)
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("not a folder"));
    let o = tumble()
        .args(["recovery", "--cases", "0", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(!out.exists());
}

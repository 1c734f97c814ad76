//! The scenario files in `examples/`: each one runs with `tumble simulate` and writes its
//! lightcurve, and `examples/README.md` lists every one of them.

use std::fs;
use std::path::{Path, PathBuf};

use assert_cmd::Command;

fn examples_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

/// Every `examples/*.toml`, sorted by name.
fn scenarios() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = fs::read_dir(examples_dir())
        .expect("examples/ exists")
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    v.sort();
    assert!(
        v.len() >= 3,
        "expected at least 3 example scenarios, found {v:?}"
    );
    v
}

fn file_name(p: &Path) -> String {
    p.file_name().unwrap().to_string_lossy().into_owned()
}

#[test]
fn every_example_simulates_and_writes_its_lightcurve() {
    let dir = tempfile::tempdir().unwrap();
    for scenario in scenarios() {
        let name = file_name(&scenario);
        let out = dir.path().join(&name);
        let o = Command::cargo_bin("tumble")
            .expect("binary built")
            .arg("simulate")
            .arg(&scenario)
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        assert!(
            o.status.success(),
            "{name}: tumble simulate failed:\n{}",
            String::from_utf8_lossy(&o.stderr)
        );
        for f in [
            "lightcurve.csv",
            "lightcurve.png",
            "lightcurve.svg",
            "scenario.resolved.toml",
        ] {
            assert!(out.join(f).is_file(), "{name}: {f} not written");
        }
        let text = fs::read_to_string(out.join("lightcurve.csv")).unwrap();
        let mut lines = text.lines();
        assert_eq!(lines.next(), Some("time_days,flux,mag"), "{name}: header");
        let rows: Vec<Vec<f64>> = lines
            .map(|l| {
                l.split(',')
                    .map(|v| {
                        v.parse()
                            .unwrap_or_else(|_| panic!("{name}: {v:?} in {l:?}"))
                    })
                    .collect()
            })
            .collect();
        assert!(!rows.is_empty(), "{name}: no rows");
        for r in &rows {
            assert_eq!(r.len(), 3, "{name}: {r:?}");
            assert!(r.iter().all(|v| v.is_finite()), "{name}: {r:?}");
            assert!(r[1] > 0.0, "{name}: non-positive flux {r:?}");
        }
        // mag is relative to the run's mean flux: the mean of 10^(-0.4 mag) is 1.
        let mean = rows.iter().map(|r| 10f64.powf(-0.4 * r[2])).sum::<f64>() / rows.len() as f64;
        assert!(
            (mean - 1.0).abs() < 1e-9,
            "{name}: mean relative flux {mean}"
        );
        // The light varies (these are tumblers, not spheres).
        let (lo, hi) = rows
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), r| {
                (a.min(r[2]), b.max(r[2]))
            });
        assert!(hi - lo > 0.01, "{name}: amplitude {} mag", hi - lo);
    }
}

#[test]
fn examples_readme_lists_every_scenario_and_each_says_how_to_run_it() {
    let readme = fs::read_to_string(examples_dir().join("README.md")).expect("examples/README.md");
    for scenario in scenarios() {
        let name = file_name(&scenario);
        assert!(
            readme.contains(&format!("`{name}`")),
            "examples/README.md does not list {name}"
        );
        let text = fs::read_to_string(&scenario).unwrap();
        assert!(
            text.starts_with('#'),
            "{name} should start with comments saying what it shows"
        );
        assert!(
            text.contains(&format!("tumble simulate examples/{name}")),
            "{name}: its comments should give the command that runs it"
        );
    }
}

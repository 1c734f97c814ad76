//! The scenario files in `examples/`: each one runs with `tumble simulate` and writes its
//! lightcurve, and `examples/README.md` lists every one of them. The README's shell examples
//! run top to bottom.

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
            "view.html",
            "attitudes.csv",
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

/// The real-data files the README's examples name, under the real-data folder.
const README_REAL_DATA: [(&str, &str); 3] = [
    (
        "fraser2018_suppl_table1.csv",
        "oumuamua/fraser2018/fraser2018_suppl_table1.csv",
    ),
    (
        "ALCDEF_999_Zachia_20170614_142554.txt",
        "alcdef/ALCDEF_999_Zachia_20170614_142554.txt",
    ),
    ("ALCDEF_1_Ceres.TXT", "alcdef/ALCDEF_1_Ceres.TXT"),
];

/// The commands of the README's `sh` blocks, in order: continuation lines joined, comments
/// dropped.
fn readme_commands(readme: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut in_sh = false;
    let mut pending = String::new();
    for line in readme.lines() {
        if line.starts_with("```") {
            in_sh = line.trim() == "```sh";
            continue;
        }
        if !in_sh {
            continue;
        }
        let code = line.split(" #").next().unwrap_or("").trim();
        if code.starts_with('#') || code.is_empty() {
            continue;
        }
        match code.strip_suffix('\\') {
            Some(head) => {
                pending.push_str(head);
                pending.push(' ');
            }
            None => {
                pending.push_str(code);
                out.push(std::mem::take(&mut pending));
            }
        }
    }
    out
}

/// Runs the README's commands in order in `work` (which holds a copy of `examples/`): those that
/// name a real-data file when `real` is true (copying the file in), the others when it is false.
/// `tumble` and `cargo run ... -p tumble-cli --` are the binary under test; `cargo test` is this
/// suite and is not run again, nor is `pip` (the Python step of `.ci/run`); `tumble recovery` runs 2 cases instead of 100 (3 minutes).
/// Returns how many ran.
fn run_readme(work: &Path, real: bool) -> usize {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let readme = fs::read_to_string(root.join("README.md")).expect("README.md");
    let commands = readme_commands(&readme);
    assert!(commands.len() >= 15, "{commands:#?}");
    let real_dir = match std::env::var_os("TUMBLE_REAL_DATA") {
        Some(d) => PathBuf::from(d),
        None => root.join("../shared/real-data"),
    };
    let mut ran = 0;
    for cmd in &commands {
        assert!(
            !cmd.contains(['"', '\'', '|', '>', '$']),
            "not a plain command: {cmd}"
        );
        let mut words: Vec<String> = cmd.split_whitespace().map(String::from).collect();
        let mut args: Vec<String> = match words[0].as_str() {
            "tumble" => words.split_off(1),
            "cargo" if words[1] == "test" => continue,
            // The Python package's install (`pip install ./crates/tumble-py`) is .ci/run's
            // Python step, which installs it into a fresh venv and runs its tests.
            "pip" => continue,
            "cargo" if words[1] == "run" => {
                let sep = words
                    .iter()
                    .position(|w| w == "--")
                    .expect("cargo run ... -- ARGS");
                assert!(cmd.contains("-p tumble-cli"), "{cmd}");
                words.split_off(sep + 1)
            }
            _ => panic!("the README runs something other than tumble or cargo: {cmd}"),
        };
        if args[0] == "recovery" {
            let k = args.iter().position(|a| a == "--cases").expect("--cases");
            args[k + 1] = "2".into();
        }
        let real_file = README_REAL_DATA
            .iter()
            .find(|(name, _)| args.iter().any(|a| a == name));
        if real_file.is_some() != real {
            continue;
        }
        if let Some((name, rel)) = real_file {
            let src = real_dir.join(rel);
            assert!(
                src.is_file(),
                "real-data test: {} is absent; scripts/public_data.sh says where it comes from",
                src.display()
            );
            fs::copy(&src, work.join(name)).unwrap();
        }
        let o = Command::cargo_bin("tumble")
            .unwrap()
            .current_dir(work)
            .args(&args)
            .output()
            .unwrap();
        assert!(
            o.status.success(),
            "README command failed: {cmd}\n{}",
            String::from_utf8_lossy(&o.stderr)
        );
        ran += 1;
    }
    ran
}

/// The README's shell examples run top to bottom, in order, in a fresh folder holding a copy of
/// `examples/`, each exiting 0, all but the real-data analyses (the next test). The two
/// inversions are checked against the scenarios they invert, as the README states.
#[test]
fn readme_examples_run_top_to_bottom() {
    let work = tempfile::tempdir().unwrap();
    copy_dir(&examples_dir(), &work.path().join("examples"));
    let ran = run_readme(work.path(), false);
    assert!(ran >= 15, "{ran}");
    let best = |dir: &str| -> serde_json::Value {
        let text = fs::read_to_string(work.path().join(dir).join("solutions.json")).unwrap();
        let j: serde_json::Value = serde_json::from_str(&text).unwrap();
        j["solutions"][0].clone()
    };
    let num = |v: &serde_json::Value, k: &str| v[k].as_f64().unwrap_or_else(|| panic!("{k}: {v}"));
    let s = best("inv");
    assert_eq!(s["mode"], "LAM", "{s}");
    // Each plotted solution has its interactive view, and the README's `tumble view` wrote one.
    for f in ["inv/view_1.html", "inv/attitudes_1.csv", "view/view.html"] {
        assert!(work.path().join(f).is_file(), "{f} not written");
    }
    // Periods within 0.1% (the fit's sigmas are far smaller), axis ratios within 0.01.
    assert!(
        (num(&s, "p_phi_l_hours") / (0.171 * 24.0) - 1.0).abs() < 1e-3,
        "{s}"
    );
    assert!(
        (num(&s, "p_psi_hours") / (0.493 * 24.0) - 1.0).abs() < 1e-3,
        "{s}"
    );
    assert!((num(&s, "b_over_a") - 5.0 / 6.0).abs() < 0.01, "{s}");
    assert!((num(&s, "c_over_a") - 0.5).abs() < 0.01, "{s}");
    let s = best("inv_apparition");
    assert_eq!(s["mode"], "LAM", "{s}");
    assert!((num(&s, "b_over_a") - 0.6).abs() < 0.01, "{s}");
    assert!((num(&s, "c_over_a") - 0.5).abs() < 0.01, "{s}");
}

/// The README's real-data analyses ('Oumuamua, Zachia, Ceres), as written.
#[test]
#[ignore = "real data: needs the Fraser et al. (2018) table and ALCDEF files from ../shared/real-data (scripts/public_data.sh)"]
fn real_data_readme_analyses_run() {
    let work = tempfile::tempdir().unwrap();
    assert_eq!(run_readme(work.path(), true), README_REAL_DATA.len());
}

fn copy_dir(from: &Path, to: &Path) {
    fs::create_dir_all(to).unwrap();
    for e in fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let p = e.path();
        if p.is_dir() {
            copy_dir(&p, &to.join(e.file_name()));
        } else {
            fs::copy(&p, to.join(e.file_name())).unwrap();
        }
    }
}

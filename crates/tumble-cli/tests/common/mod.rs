//! Shared by the CLI tests: a scenario simulated with `tumble simulate`, then observed with
//! `tumble observe`.

use std::fs;
use std::path::{Path, PathBuf};

use assert_cmd::Command;

/// A file of the real-data set (`TUMBLE_REAL_DATA`, or `shared/real-data` beside the
/// repository; not in the repository: `scripts/public_data.sh` says where each comes from). The
/// tests that call this are named `real_data_*` and ignored unless asked for
/// (`cargo test --workspace -- --ignored real_data`); asked to run, a missing file fails them.
#[allow(dead_code)]
pub fn real_data(rel: &str) -> PathBuf {
    let dir = match std::env::var_os("TUMBLE_REAL_DATA") {
        Some(d) => PathBuf::from(d),
        None => Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../../shared/real-data"
        ))
        .into(),
    };
    let p = dir.join(rel);
    assert!(
        p.exists(),
        "real-data test: {} is absent; scripts/public_data.sh says where it comes from",
        p.display()
    );
    p
}

pub fn tumble() -> Command {
    Command::cargo_bin("tumble").unwrap()
}

/// Render `scenario` (TOML) in `dir`, observe it with the seed, noise and drop fraction given,
/// and return the observed CSV.
pub fn simulate_and_observe(
    dir: &Path,
    scenario: &str,
    seed: u64,
    noise_mag: f64,
    drop_fraction: f64,
) -> PathBuf {
    let s = dir.join("s.toml");
    fs::write(&s, scenario).unwrap();
    let sim = dir.join("sim");
    let o = tumble()
        .arg("simulate")
        .arg(&s)
        .arg("--out")
        .arg(&sim)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let obs = dir.join("obs.csv");
    let o = tumble()
        .arg("observe")
        .arg(sim.join("lightcurve.csv"))
        .arg("--out")
        .arg(&obs)
        .args([
            "--seed",
            &seed.to_string(),
            "--noise-mag",
            &noise_mag.to_string(),
            "--drop-fraction",
            &drop_fraction.to_string(),
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    obs
}

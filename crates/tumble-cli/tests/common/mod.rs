//! Shared by the CLI tests: a scenario simulated with `tumble simulate`, then observed with
//! `tumble observe`.

use std::fs;
use std::path::{Path, PathBuf};

use assert_cmd::Command;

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

//! `tumble simulate`: the scenario of the issue, the resolved scenario, shape files, ephemerides,
//! and errors that name the key.

use std::fs;
use std::path::Path;

use assert_cmd::Command;

#[allow(dead_code)]
mod common;

fn tumble() -> Command {
    Command::cargo_bin("tumble").expect("binary built")
}

const ISSUE_SCENARIO: &str = r#"
[shape]
kind = "ellipsoid"            # or "obj" / "damit" with path = "..."
semi_axes_km = [6.0, 5.0, 3.0]
[spin]                        # any state form the dynamics module accepts
mode = "LAM"
p_phi_l_days = 0.171
p_psi_l_days = 0.493
[geometry]
observer = [1.0, 0.0, 0.0]    # unit vectors in the inertial frame, +Z along M
sun = [0.99939083, 0.0348995, 0.0]
[scattering]
law = "lambert"               # "lommel-seeliger", "hapke" (with preset = "C-type" or parameters)
[times]
start_days = 0.0
end_days = 30.0
step_minutes = 5.0
"#;

fn simulate(dir: &Path, name: &str, text: &str) -> std::process::Output {
    let f = dir.join(name);
    fs::write(&f, text).unwrap();
    tumble()
        .arg("simulate")
        .arg(&f)
        .arg("--out")
        .arg(dir.join(format!("{name}.out")))
        .output()
        .unwrap()
}

fn read_lightcurve(path: &Path) -> Vec<Vec<f64>> {
    let text = fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("time_days,flux,mag"));
    lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect()
}

#[test]
fn issue_scenario_and_its_resolved_form() {
    let dir = tempfile::tempdir().unwrap();
    let out = simulate(dir.path(), "s.toml", ISSUE_SCENARIO);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let o = dir.path().join("s.toml.out");
    for f in [
        "lightcurve.csv",
        "lightcurve.png",
        "lightcurve.svg",
        "scenario.resolved.toml",
    ] {
        assert!(o.join(f).is_file(), "{f}");
    }
    let rows = read_lightcurve(&o.join("lightcurve.csv"));
    assert_eq!(rows.len(), 30 * 288 + 1);
    assert!(rows.iter().all(|r| r[1] > 0.0 && r[2].is_finite()));
    // The resolved scenario has every default filled in and regenerates the same lightcurve.
    let resolved = fs::read_to_string(o.join("scenario.resolved.toml")).unwrap();
    for key in [
        "resolution",
        "albedo",
        "k2",
        "phi0_s_rad",
        "path = \"fast\"",
    ] {
        assert!(resolved.contains(key), "{key} missing from\n{resolved}");
    }
    let out2 = simulate(dir.path(), "r.toml", &resolved);
    assert!(
        out2.status.success(),
        "{}",
        String::from_utf8_lossy(&out2.stderr)
    );
    assert_eq!(
        rows,
        read_lightcurve(&dir.path().join("r.toml.out/lightcurve.csv"))
    );
    // P_psi under its one name, p_psi_days, pairs with p_phi_l_days too: the same lightcurve.
    let renamed = ISSUE_SCENARIO.replace("p_psi_l_days", "p_psi_days");
    let out3 = simulate(dir.path(), "p.toml", &renamed);
    assert!(
        out3.status.success(),
        "{}",
        String::from_utf8_lossy(&out3.stderr)
    );
    assert_eq!(
        rows,
        read_lightcurve(&dir.path().join("p.toml.out/lightcurve.csv"))
    );
}

#[test]
fn hapke_angles_and_obj_shape() {
    let dir = tempfile::tempdir().unwrap();
    // An OBJ octahedron-like shape written by hand: a 6x5x3 km "diamond".
    let obj = "v 6 0 0\nv -6 0 0\nv 0 5 0\nv 0 -5 0\nv 0 0 3\nv 0 0 -3\n\
               f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n";
    fs::write(dir.path().join("diamond.obj"), obj).unwrap();
    let text = r#"
[shape]
kind = "obj"
path = "diamond.obj"
[spin]
mode = "SAM"
p_phi_l_days = 0.317
p_psi_l_days = 0.692
[geometry]
aspect_deg = 60.0
phase_deg = 2.0
sun_position_angle_deg = 30.0
[scattering]
law = "hapke"
preset = "C-type"
[times]
start_days = 0.0
end_days = 2.0
step_minutes = 10.0
"#;
    let out = simulate(dir.path(), "h.toml", text);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let resolved =
        fs::read_to_string(dir.path().join("h.toml.out/scenario.resolved.toml")).unwrap();
    assert!(
        resolved.contains("principal_moments_km2") && resolved.contains("w = 0.037"),
        "{resolved}"
    );
    // The resolved scenario (angle form, shape file) renders the same lightcurve again, read from
    // the output folder where it was written (its shape path is absolute).
    let o2 = Command::cargo_bin("tumble")
        .unwrap()
        .arg("simulate")
        .arg(dir.path().join("h.toml.out/scenario.resolved.toml"))
        .arg("--out")
        .arg(dir.path().join("h2.toml.out"))
        .output()
        .unwrap();
    assert!(
        o2.status.success(),
        "{}",
        String::from_utf8_lossy(&o2.stderr)
    );
    let out2 = simulate(dir.path(), "h2.toml", &resolved);
    assert!(
        out2.status.success(),
        "{}",
        String::from_utf8_lossy(&out2.stderr)
    );
    assert_eq!(
        read_lightcurve(&dir.path().join("h.toml.out/lightcurve.csv")),
        read_lightcurve(&dir.path().join("h2.toml.out/lightcurve.csv"))
    );
}

#[test]
#[ignore = "real data: needs the 'Oumuamua Horizons vectors from ../shared/real-data (scripts/public_data.sh)"]
fn real_data_oumuamua_ephemeris_geometry() {
    let eph = common::real_data("oumuamua/horizons_vectors");
    let dir = tempfile::tempdir().unwrap();
    let text = format!(
        r#"
[shape]
kind = "ellipsoid"
semi_axes_km = [0.115, 0.0111, 0.0111]
resolution = 16
[spin]
mode = "LAM"
p_phi_l_days = 0.3404
p_psi_l_days = 0.3816
[geometry.ephemeris]
body = "{0}/asteroid.eph"
observer = "{0}/earth.eph"
sun = "{0}/sun.eph"
epoch_jd = 2458051.5
m_lambda_deg = 20.0
m_beta_deg = -30.0
[scattering]
law = "lommel-seeliger"
[times]
start_days = 0.0
end_days = 5.0
step_minutes = 30.0
"#,
        eph.display()
    );
    let out = simulate(dir.path(), "o.toml", &text);
    let stderr = String::from_utf8_lossy(&out.stderr);
    // 115 x 11 km is prolate (b = c): LAM exists, SAM does not.
    assert!(out.status.success(), "{stderr}");
    let rows = read_lightcurve(&dir.path().join("o.toml.out/lightcurve.csv"));
    assert!(rows.len() > 200);
}

#[test]
fn arbitrary_times_from_a_file() {
    let dir = tempfile::tempdir().unwrap();
    fs::write(
        dir.path().join("t.csv"),
        "time_days,other\n0.5,1\n0.25,2\n3.0,3\n",
    )
    .unwrap();
    let text = ISSUE_SCENARIO.replace(
        "start_days = 0.0\nend_days = 30.0\nstep_minutes = 5.0",
        "file = \"t.csv\"",
    );
    let out = simulate(dir.path(), "f.toml", &text);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let rows = read_lightcurve(&dir.path().join("f.toml.out/lightcurve.csv"));
    assert_eq!(
        rows.iter().map(|r| r[0]).collect::<Vec<_>>(),
        vec![0.5, 0.25, 3.0]
    );
    fs::write(dir.path().join("t.csv"), "time_days\n0.5\nsoon\n").unwrap();
    let out = simulate(dir.path(), "f.toml", &text);
    assert!(String::from_utf8_lossy(&out.stderr).contains("t.csv:3"));
}

#[test]
fn scenario_errors_name_the_key() {
    let dir = tempfile::tempdir().unwrap();
    let cases: [(&str, &str, &[&str]); 14] = [
        (
            "mode with an incomplete energy form",
            &ISSUE_SCENARIO.replace(
                "p_phi_l_days = 0.171\np_psi_l_days = 0.493",
                "energy_km2_per_day2 = 8502.8",
            ),
            &[
                "no complete state",
                "energy_km2_per_day2 alone is not a state: it needs momentum_km2_per_day or m2e_km2",
            ],
        ),
        (
            "unknown Hapke preset, echoed as written",
            &ISSUE_SCENARIO.replace(
                "law = \"lambert\"",
                "law = \"hapke\"\npreset = \"x-type\"",
            ),
            &["scattering.preset", "got \"x-type\""],
        ),
        (
            "energy beside periods",
            &ISSUE_SCENARIO.replace(
                "p_psi_l_days = 0.493",
                "p_psi_l_days = 0.493\nenergy_km2_per_day2 = 1000.0",
            ),
            &["energy_km2_per_day2 and p_phi_l_days are two state forms"],
        ),
        (
            "theta bar in degrees",
            &ISSUE_SCENARIO.replace(
                "law = \"lambert\"",
                "law = \"hapke\"\ntheta_bar_deg = 95.0",
            ),
            &["scattering.theta_bar_deg = 95", "[0, 90) deg"],
        ),
        (
            "ecliptic latitude past the pole",
            &ISSUE_SCENARIO.replace(
                "observer = [1.0, 0.0, 0.0]    # unit vectors in the inertial frame, +Z along M\nsun = [0.99939083, 0.0348995, 0.0]",
                "[geometry.ephemeris]\nbody = \"b.txt\"\nobserver = \"o.txt\"\nsun = \"s.txt\"\nepoch_jd = 2458051.5\nm_lambda_deg = 10.0\nm_beta_deg = 200.0",
            ),
            &["geometry.ephemeris.m_beta_deg must be in [-90, 90], got 200"],
        ),
        (
            "tiny step",
            &ISSUE_SCENARIO.replace("step_minutes = 5.0", "step_minutes = 1e-12"),
            &["times:", "samples is more than"],
        ),
        (
            "mode with omega",
            &ISSUE_SCENARIO.replace(
                "p_phi_l_days = 0.171\np_psi_l_days = 0.493",
                "omega_rad_per_day = [30.0, 1.0, 2.0]",
            ),
            &["spin.mode applies"],
        ),
        (
            "unknown key",
            &ISSUE_SCENARIO.replace("law = \"lambert\"", "law = \"lambert\"\ncolour = \"red\""),
            &["colour"],
        ),
        (
            "missing key",
            &ISSUE_SCENARIO.replace("end_days = 30.0\n", ""),
            &["end_days"],
        ),
        (
            "bad axis",
            &ISSUE_SCENARIO.replace("[6.0, 5.0, 3.0]", "[6.0, -5.0, 3.0]"),
            &["shape.semi_axes_km[1]"],
        ),
        (
            "bad step",
            &ISSUE_SCENARIO.replace("step_minutes = 5.0", "step_minutes = 0.0"),
            &["times.step_minutes"],
        ),
        (
            "bad law",
            &ISSUE_SCENARIO.replace("\"lambert\"", "\"phong\""),
            &["scattering.law"],
        ),
        (
            "bad periods",
            &ISSUE_SCENARIO.replace("p_psi_l_days = 0.493", "p_psi_l_days = 0.2"),
            &["below the minimum", "A57"],
        ),
        (
            "bad mode",
            &ISSUE_SCENARIO.replace("\"LAM\"", "\"XAM\""),
            &["spin.mode", "unknown rotation mode"],
        ),
    ];
    for (what, text, needles) in cases {
        let out = simulate(dir.path(), "bad.toml", text);
        assert!(!out.status.success(), "{what}");
        let err = String::from_utf8_lossy(&out.stderr);
        for n in needles {
            assert!(err.contains(n), "{what}: {n:?} not in {err}");
        }
        assert!(
            !dir.path().join("bad.toml.out/lightcurve.csv").exists(),
            "{what}: nothing written"
        );
    }
    // A [scattering] table without `law` takes the default law (Hapke), as a missing table does;
    // render.path is read whatever its case.
    let text = ISSUE_SCENARIO
        .replace("law = \"lambert\"", "preset = \"S-type\"")
        .replace("step_minutes = 5.0", "step_minutes = 60.0")
        + "[render]\npath = \"Fast\"\n";
    let out = simulate(dir.path(), "defaults.toml", &text);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let resolved =
        fs::read_to_string(dir.path().join("defaults.toml.out/scenario.resolved.toml")).unwrap();
    assert!(
        resolved.contains("law = \"hapke\"") && resolved.contains("preset = \"S-type\""),
        "{resolved}"
    );
    assert!(resolved.contains("path = \"fast\""), "{resolved}");
    // A broken shape file names its line.
    fs::write(dir.path().join("broken.obj"), "v 0 0 0\nv 1 0 x\n").unwrap();
    let text = ISSUE_SCENARIO.replace("kind = \"ellipsoid\"            # or \"obj\" / \"damit\" with path = \"...\"\nsemi_axes_km = [6.0, 5.0, 3.0]", "kind = \"obj\"\npath = \"broken.obj\"");
    let out = simulate(dir.path(), "bad.toml", &text);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("line 2"), "{err}");
}

//! `tumble view`: the page and its attitudes for the examples (an ellipsoid and an OBJ mesh), the
//! page of `simulate`, and errors that leave the output folder as it was.

use std::fs;
use std::path::{Path, PathBuf};

use assert_cmd::Command;

fn tumble() -> Command {
    Command::cargo_bin("tumble").expect("binary built")
}

fn examples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

/// The JSON the page carries.
fn page_data(html: &str) -> serde_json::Value {
    let tag = r#"<script type="application/json" id="tumble-data">"#;
    let start = html.find(tag).expect("data element") + tag.len();
    let end = start + html[start..].find("</script>").expect("end of data");
    serde_json::from_str(&html[start..end]).expect("page JSON")
}

#[test]
fn view_writes_a_page_whose_frames_are_the_attitudes_csv() {
    let dir = tempfile::tempdir().unwrap();
    for (scenario, mode, law) in [
        ("lam_ellipsoid_fixed.toml", "LAM", "lommel-seeliger"),
        ("obj_mesh_hapke.toml", "", "hapke"),
    ] {
        let out = dir.path().join(scenario);
        let o = tumble()
            .current_dir(examples())
            .args(["view", scenario, "--out"])
            .arg(&out)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let html = fs::read_to_string(out.join("view.html")).unwrap();
        assert!(html.len() < 3_000_000, "{} bytes", html.len());
        let data = page_data(&html);
        assert_eq!(data["law"], law);
        let csv = fs::read_to_string(out.join("attitudes.csv")).unwrap();
        let mut lines = csv.lines();
        assert_eq!(lines.next(), Some("frame,t_days,emission_days,qw,qx,qy,qz"));
        let rows: Vec<Vec<f64>> = lines
            .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
            .collect();
        let q = data["frames"]["quaternion_wxyz"].as_array().unwrap();
        assert_eq!(rows.len(), q.len());
        for (row, q) in rows.iter().zip(q) {
            let q: Vec<f64> = q
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect();
            assert_eq!(
                &row[3..7],
                &q[..],
                "the page and the CSV hold the same bits"
            );
        }
        if scenario.starts_with("lam") {
            assert_eq!(data["mode"], mode);
            assert_eq!(data["traced_axis_name"], "long");
        }
    }
}

#[test]
fn simulate_writes_the_view_too() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    tumble()
        .current_dir(examples())
        .args(["simulate", "sam_ellipsoid_angles.toml", "--out"])
        .arg(&out)
        .assert()
        .success();
    let data = page_data(&fs::read_to_string(out.join("view.html")).unwrap());
    assert_eq!(data["mode"], "SAM");
    assert_eq!(data["traced_axis_name"], "short");
}

#[test]
fn a_bad_scenario_names_its_file_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.toml");
    fs::write(&bad, "[shape]\nkind = \"cube\"\n").unwrap();
    let out = dir.path().join("out");
    let o = tumble()
        .args(["view"])
        .arg(&bad)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("bad.toml"), "{err}");
    assert!(!out.exists(), "nothing written on failure");
}

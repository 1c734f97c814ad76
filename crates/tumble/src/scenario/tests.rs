//! The schema: each alternative read into its tagged enum, bad values and missing keys named,
//! and files read only through [`Files`].

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use super::*;
use crate::dynamics::Mode;

/// Files held in memory; `absolute` prefixes `/abs`.
struct Memory(HashMap<PathBuf, String>);

impl Memory {
    fn new(files: &[(&str, &str)]) -> Memory {
        Memory(
            files
                .iter()
                .map(|(p, t)| (Path::new("dir").join(p), t.to_string()))
                .collect(),
        )
    }
}

impl Files for Memory {
    fn read_to_string(&self, path: &Path) -> Result<String, String> {
        self.0.get(path).cloned().ok_or_else(|| "not here".into())
    }
    fn absolute(&self, path: &Path) -> PathBuf {
        Path::new("/abs").join(path)
    }
}

const BASE: &str = r#"
[shape]
kind = "ellipsoid"
semi_axes_km = [6.0, 5.0, 3.0]
resolution = 4
[spin]
mode = "LAM"
p_phi_l_days = 0.171
p_psi_days = 0.493
[geometry]
aspect_deg = 40.0
phase_deg = 10.0
[times]
start_days = 0.0
end_days = 1.0
step_minutes = 60.0
"#;

fn with(from: &str, to: &str) -> String {
    assert!(BASE.contains(from), "{from}");
    BASE.replace(from, to)
}

fn err(text: &str) -> String {
    match Scenario::parse(text).and_then(|s| s.resolve(Path::new("dir"), &Memory::new(&[]))) {
        Ok(_) => panic!("resolved:\n{text}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn each_shape_alternative_has_its_variant() {
    let s = Scenario::parse(BASE).unwrap();
    assert_eq!(
        s.shape.source().unwrap(),
        ShapeSource::Ellipsoid {
            semi_axes_km: [6.0, 5.0, 3.0],
            resolution: 4
        }
    );
    for (kind, want) in [("OBJ", "obj"), ("damit", "damit")] {
        let s = Scenario::parse(&with(
            "kind = \"ellipsoid\"",
            &format!("kind = \"{kind}\"\npath = \"m.txt\""),
        ))
        .unwrap();
        let source = s.shape.source().unwrap();
        // The tag written is the canonical lower-case name.
        let json = serde_json::to_value(&source).unwrap();
        assert_eq!(json["kind"], want);
        assert_eq!(json["path"], "m.txt");
    }
    // Without `resolution`, the default (8 * 32^2 facets).
    let s = Scenario::parse(&with("resolution = 4\n", "")).unwrap();
    assert!(matches!(
        s.shape.source().unwrap(),
        ShapeSource::Ellipsoid { resolution: 32, .. }
    ));
}

#[test]
fn each_spin_form_has_its_variant() {
    let periods_l = "mode = \"LAM\"\np_phi_l_days = 0.171\np_psi_days = 0.493";
    let cases: [(&str, &str); 6] = [
        (periods_l, "periods_l"),
        (
            "mode = \"LAM\"\np_phi_l_days = 0.171\np_psi_l_days = 0.493",
            "periods_l",
        ),
        (
            "mode = \"sam\"\np_phi_s_days = 0.2\np_psi_days = 0.7",
            "periods_s",
        ),
        ("omega_rad_per_day = [30.0, 1.0, 2.0]", "omega"),
        (
            "energy_km2_per_day2 = 300.0\nmomentum_km2_per_day = 39.5",
            "energy_momentum",
        ),
        ("energy_km2_per_day2 = 150.0\nm2e_km2 = 15.0", "energy_m2e"),
    ];
    for (keys, tag) in cases {
        let s = Scenario::parse(&with(periods_l, keys)).unwrap();
        let form = s.spin.form().unwrap();
        assert_eq!(serde_json::to_value(form).unwrap()["form"], tag, "{keys}");
    }
    let s = Scenario::parse(&with(
        periods_l,
        "mode = \"sam\"\np_phi_s_days = 0.2\np_psi_days = 0.7",
    ))
    .unwrap();
    assert_eq!(
        s.spin.form().unwrap(),
        SpinForm::PeriodsS {
            mode: Mode::Sam,
            p_phi_s_days: 0.2,
            p_psi_days: 0.7
        }
    );
}

#[test]
fn each_geometry_law_and_times_form_has_its_variant() {
    let angles = "aspect_deg = 40.0\nphase_deg = 10.0";
    let s = Scenario::parse(BASE).unwrap();
    assert_eq!(
        s.geometry.form().unwrap(),
        GeometryForm::Angles {
            aspect_deg: 40.0,
            phase_deg: 10.0,
            sun_position_angle_deg: 0.0
        }
    );
    let s = Scenario::parse(&with(
        angles,
        "observer = [1.0, 0.0, 0.0]\nsun = [1.0, 0.1, 0.0]",
    ))
    .unwrap();
    assert!(matches!(
        s.geometry.form().unwrap(),
        GeometryForm::Vectors { .. }
    ));
    let eph = "[geometry.ephemeris]\nbody = \"b\"\nobserver = \"o\"\nsun = \"s\"\nepoch_jd = 2.4e6\nm_lambda_deg = 1.0\nm_beta_deg = 2.0";
    let s = Scenario::parse(&with(&format!("[geometry]\n{angles}"), eph)).unwrap();
    let GeometryForm::Ephemeris(e) = s.geometry.form().unwrap() else {
        panic!("not an ephemeris")
    };
    assert!(e.light_time, "light_time defaults to true");

    // No [scattering] table, and a table without `law`: Hapke, C-type unless the preset says.
    let s = Scenario::parse(BASE).unwrap();
    assert!(matches!(
        s.scattering.law_spec().unwrap(),
        LawSpec::Hapke {
            preset: HapkePreset::CType,
            ..
        }
    ));
    let s = Scenario::parse(&format!("{BASE}[scattering]\npreset = \"s\"\nw = 0.2\n")).unwrap();
    assert_eq!(
        s.scattering.law_spec().unwrap(),
        LawSpec::Hapke {
            preset: HapkePreset::SType,
            w: Some(0.2),
            g: None,
            h: None,
            b0: None,
            theta_bar_deg: None
        }
    );
    for (law, tag) in [
        ("Lambert", "lambert"),
        ("lommel_seeliger", "lommel-seeliger"),
    ] {
        let s = Scenario::parse(&format!("{BASE}[scattering]\nlaw = \"{law}\"\n")).unwrap();
        let json = serde_json::to_value(s.scattering.law_spec().unwrap()).unwrap();
        assert_eq!(json["law"], tag);
    }

    let s = Scenario::parse(&with(
        "start_days = 0.0\nend_days = 1.0\nstep_minutes = 60.0",
        "file = \"t.csv\"",
    ))
    .unwrap();
    assert_eq!(
        s.times.form().unwrap(),
        TimesForm::File {
            file: "t.csv".into(),
            column: None
        }
    );
}

#[test]
fn bad_values_name_their_key() {
    let cases: [(&str, &str, &str); 8] = [
        (
            "[6.0, 5.0, 3.0]",
            "[6.0, 0.0, 3.0]",
            "shape.semi_axes_km[1] must be a positive number, got 0",
        ),
        (
            "kind = \"ellipsoid\"",
            "kind = \"sphere\"",
            "shape.kind must be \"ellipsoid\", \"obj\" or \"damit\", got \"sphere\"",
        ),
        (
            "resolution = 4",
            "resolution = 0",
            "shape.resolution must be at least 1",
        ),
        (
            "mode = \"LAM\"",
            "mode = \"XAM\"",
            "spin.mode: unknown rotation mode",
        ),
        (
            "step_minutes = 60.0",
            "step_minutes = -1.0",
            "times.step_minutes must be a positive number, got -1",
        ),
        (
            "end_days = 1.0",
            "end_days = -1.0",
            "times.end_days (-1) is before times.start_days (0)",
        ),
        (
            "phase_deg = 10.0",
            "phase_deg = 10.0\n[scattering]\nlaw = \"phong\"",
            "scattering.law must be \"lambert\", \"lommel-seeliger\" or \"hapke\", got \"phong\"",
        ),
        (
            "phase_deg = 10.0",
            "phase_deg = 10.0\n[scattering]\ntheta_bar_deg = 95.0",
            "scattering.theta_bar_deg = 95 is out of range: must be in [0, 90) deg",
        ),
    ];
    for (from, to, want) in cases {
        let e = err(&with(from, to));
        assert!(e.contains(want), "{want:?} not in {e:?}");
    }
}

#[test]
fn missing_and_conflicting_keys_are_named() {
    let cases: [(&str, &str, &str); 5] = [
        (
            "semi_axes_km = [6.0, 5.0, 3.0]\n",
            "",
            "shape.semi_axes_km is required for kind = \"ellipsoid\"",
        ),
        (
            "end_days = 1.0\n",
            "",
            "times.end_days is required (or times.file)",
        ),
        (
            "mode = \"LAM\"\n",
            "",
            "spin.mode is required with periods (\"LAM\" or \"SAM\")",
        ),
        (
            "p_psi_days = 0.493",
            "p_psi_days = 0.493\nm2e_km2 = 20.0",
            "spin: m2e_km2 and p_phi_l_days are two state forms",
        ),
        (
            "phase_deg = 10.0",
            "phase_deg = 10.0\nobserver = [1.0, 0.0, 0.0]",
            "geometry: give observer and sun",
        ),
    ];
    for (from, to, want) in cases {
        let e = err(&with(from, to));
        assert!(e.contains(want), "{want:?} not in {e:?}");
    }
    // Keys the parser requires, and unknown keys, come with the parser's line.
    let e = err(&with("[times]\n", "[timez]\n"));
    assert!(e.contains("times") && e.contains("line"), "{e}");
    let e = err(&with("phase_deg = 10.0", "phase_deg = 10.0\ncolour = 1"));
    assert!(e.contains("colour") && e.contains("line"), "{e}");
}

/// Files come through [`Files`]: their errors name the key and file (and the line), the
/// resolved scenario records absolute paths, and a file mesh's inertia becomes the body's.
#[test]
fn files_are_read_through_the_trait() {
    // A 2 x 1 x 0.5 km box, faces outward: moments per unit mass (b^2 + c^2)/12 and so on.
    let boxed = "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\nv 0 0 0.5\nv 2 0 0.5\nv 2 1 0.5\nv 0 1 0.5\n\
        f 1 4 3\nf 1 3 2\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
    let files = Memory::new(&[
        ("box.obj", boxed),
        ("t.csv", "# frames\ntime_days,x\n0.5,1\n\n0.25,2\n"),
        ("bad.csv", "t\n0.5\nsoon\n"),
    ]);
    let obj = with(
        "kind = \"ellipsoid\"\nsemi_axes_km = [6.0, 5.0, 3.0]",
        "kind = \"obj\"\npath = \"box.obj\"",
    )
    .replace(
        "start_days = 0.0\nend_days = 1.0\nstep_minutes = 60.0",
        "file = \"t.csv\"",
    )
    .replace(
        "mode = \"LAM\"\np_phi_l_days = 0.171\np_psi_days = 0.493",
        "omega_rad_per_day = [30.0, 1.0, 2.0]",
    );
    let r = Scenario::parse(&obj)
        .unwrap()
        .resolve(Path::new("dir"), &files)
        .unwrap();
    assert_eq!(r.times_days, [0.5, 0.25]);
    assert_eq!(r.mesh.len(), 12);
    let want = [1.25 / 12.0, 4.25 / 12.0, 5.0 / 12.0];
    let got = r.scenario.shape.principal_moments_km2.unwrap();
    for k in 0..3 {
        assert!((got[k] - want[k]).abs() < 1e-12, "{got:?} vs {want:?}");
    }
    assert_eq!(
        r.scenario.shape.path.unwrap(),
        Path::new("/abs/dir/box.obj")
    );
    assert_eq!(r.scenario.times.file.unwrap(), Path::new("/abs/dir/t.csv"));

    let bad = obj.replace("t.csv", "bad.csv");
    let e = Scenario::parse(&bad)
        .unwrap()
        .resolve(Path::new("dir"), &files)
        .unwrap_err();
    assert_eq!(
        e.to_string(),
        format!(
            "{}:3: time \"soon\" is not a number",
            Path::new("dir/bad.csv").display()
        )
    );
    let missing = obj.replace("box.obj", "none.obj");
    let e = Scenario::parse(&missing)
        .unwrap()
        .resolve(Path::new("dir"), &files)
        .unwrap_err();
    assert_eq!(
        e.to_string(),
        format!(
            "shape.path: cannot read {}: not here",
            Path::new("dir/none.obj").display()
        )
    );
}

/// A resolved scenario reads back to the same forms and the same state.
#[test]
fn a_resolved_scenario_reads_back() {
    let r = Scenario::parse(BASE)
        .unwrap()
        .resolve(Path::new("dir"), &Memory::new(&[]))
        .unwrap();
    let text = r.scenario.to_toml().unwrap();
    let again = Scenario::parse(&text)
        .unwrap()
        .resolve(Path::new("elsewhere"), &Memory::new(&[]))
        .unwrap();
    assert_eq!(again.scenario.to_toml().unwrap(), text);
    assert_eq!(again.times_days, r.times_days);
    assert_eq!(again.state.k2(), r.state.k2());
}

//! `tumble reproduce`, reduced to a few days so that CI runs it end to end in seconds; the layout
//! that other tools read is checked.

use std::fs;

use assert_cmd::Command;

#[test]
fn reproduce_reduced_end_to_end() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    let o = Command::cargo_bin("tumble")
        .unwrap()
        .args(["reproduce", "--days", "6", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // Table 1: one row per case with the required columns.
    let t1 = fs::read_to_string(out.join("table1.csv")).unwrap();
    let header: Vec<&str> = t1.lines().next().unwrap().split(',').collect();
    for col in [
        "case",
        "mode",
        "shape",
        "p_phi_l_days",
        "p_psi_l_days",
        "p_phi_s_days",
        "p_theta_l_days",
        "p_theta_s_days",
        "k2",
    ] {
        assert!(header.contains(&col), "table1.csv lacks {col}");
    }
    let ids = [
        "lam1", "lam2", "lam3", "lam4", "sam1", "sam2", "sam3", "sam4",
    ];
    let rows: Vec<&str> = t1.lines().skip(1).collect();
    assert_eq!(rows.len(), 8);
    for (row, id) in rows.iter().zip(ids) {
        assert!(row.starts_with(&format!("{id},")), "{row}");
    }
    // P_phi_L of lam1 is the paper's 0.171 d (solved and re-derived).
    let lam1: Vec<&str> = rows[0].split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    assert!((lam1[col("p_phi_l_days")].parse::<f64>().unwrap() - 0.171).abs() < 1e-12);
    // Table 2: one row per identified peak, data kinds, L-convention (n, m) and labels.
    let t2 = fs::read_to_string(out.join("table2.csv")).unwrap();
    let h2: Vec<&str> = t2.lines().next().unwrap().split(',').collect();
    for col in [
        "case",
        "data",
        "freq_cpd",
        "relative_power",
        "n",
        "m",
        "label",
    ] {
        assert!(h2.contains(&col), "table2.csv lacks {col}");
    }
    for data in ["ideal", "simulated-dirty", "simulated-clean"] {
        assert!(
            t2.lines().any(|l| l.split(',').nth(1) == Some(data)),
            "no {data} rows"
        );
    }
    assert!(t2.lines().skip(1).all(|l| {
        ["ideal", "simulated-dirty", "simulated-clean"].contains(&l.split(',').nth(1).unwrap())
    }));
    // The strongest ideal peak of lam1 is a named combination.
    assert!(
        t2.lines().any(|l| l.starts_with("lam1,ideal,")
            && l.split(',').nth(6).is_some_and(|lab| !lab.is_empty()))
    );
    // The selection rule: D never in LAM, A and F never in SAM.
    for l in t2.lines().skip(1) {
        let f: Vec<&str> = l.split(',').collect();
        let (case, label) = (f[0], f[6]);
        assert!(!(case.starts_with("lam") && label == "D"), "{l}");
        assert!(
            !(case.starts_with("sam") && (label == "A" || label == "F")),
            "{l}"
        );
    }
    for id in ids {
        let spec =
            fs::read_to_string(out.join("cases").join(id).join("ideal_spectrum.csv")).unwrap();
        assert!(spec.starts_with("freq_cpd,power\n"), "{id}");
    }
    let report = fs::read_to_string(out.join("report.html")).unwrap();
    for needle in [
        "Table 1", "Figure 1", "Figure 6", "Lambert", "Table 2", "<svg",
    ] {
        assert!(report.contains(needle), "report lacks {needle}");
    }
    // The discussion says its general reason once, and no item lists an empty set of cases.
    assert_eq!(report.matches("judged prominent").count(), 1);
    assert!(
        !report.contains("cases []"),
        "an empty case list in the discussion"
    );
    for f in 1..=6 {
        assert!(out.join("figures").join(format!("figure{f}.png")).is_file());
    }
}

/// `tumble identify` on the peaks of the paper's Figure 5 (the dirty spectrum of the simulated
/// 30-night observations of LAM1 and SAM1, from `tumble reproduce`): every peak that
/// `peaks.json` flags as an alias is reported as that alias, never named as a combination, and
/// no named peak is a combination the ellipsoid forbids in the case's mode.
#[test]
fn identify_names_no_flagged_alias_on_figure_5() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    let o = Command::cargo_bin("tumble")
        .unwrap()
        .args(["reproduce", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // Each case's L-convention periods from Table 1 (days).
    for (case, mode) in [("lam1", "lam"), ("sam1", "sam")] {
        let t1 = fs::read_to_string(out.join("table1.csv")).unwrap();
        let header: Vec<&str> = t1.lines().next().unwrap().split(',').collect();
        let row: Vec<&str> = t1
            .lines()
            .find(|l| l.starts_with(&format!("{case},")))
            .unwrap_or_else(|| panic!("{case} not in table1.csv:\n{t1}"))
            .split(',')
            .collect();
        let col = |name: &str| -> f64 {
            row[header.iter().position(|h| *h == name).unwrap()]
                .parse()
                .unwrap()
        };
        let (p_phi_l, p_psi) = (col("p_phi_l_days"), col("p_psi_l_days"));
        let spec = dir.path().join(format!("{case}_dirty"));
        let o = Command::cargo_bin("tumble")
            .unwrap()
            .arg("spectrum")
            .arg(out.join("cases").join(case).join("observed.csv"))
            .args(["--method", "dirty", "--fmax-cpd", "20", "--out"])
            .arg(&spec)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let peaks: serde_json::Value =
            serde_json::from_str(&fs::read_to_string(spec.join("peaks.json")).unwrap()).unwrap();
        let o = Command::cargo_bin("tumble")
            .unwrap()
            .arg("identify")
            .arg(spec.join("peaks.json"))
            .args(["--p-phi-l-days", &p_phi_l.to_string()])
            .args(["--p-psi-days", &p_psi.to_string()])
            .args(["--mode", mode, "--json"])
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let ids: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        let (peaks, ids) = (peaks.as_array().unwrap(), ids.as_array().unwrap());
        assert_eq!(peaks.len(), ids.len());
        let mut flagged = 0;
        for (p, id) in peaks.iter().zip(ids) {
            let kind = &id["identification"]["kind"];
            if p.get("alias_of").is_some() {
                flagged += 1;
                assert_eq!(kind, "alias", "{case}: flagged {p} identified as {id}");
            }
            if kind == "named" {
                assert_eq!(
                    id["identification"]["forbidden_by_ellipsoid"], false,
                    "{case}: {id} is forbidden in {mode}"
                );
            }
        }
        // The premise: nightly runs make aliases, and the peak finder flags them.
        assert!(flagged >= 5, "{case}: only {flagged} flagged aliases");
    }
}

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
    for f in 1..=6 {
        assert!(out.join("figures").join(format!("figure{f}.png")).is_file());
    }
}

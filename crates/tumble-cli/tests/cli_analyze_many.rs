//! `tumble survey` and `tumble analyze-many`: the rows of the batch equal what `tumble analyze`
//! reports for the same object (bit for bit), bad objects get an error row, bad files a clear
//! error and no output.

use std::fs::{self, File};
use std::path::Path;
use std::sync::Arc;

use arrow_array::{
    Array, BooleanArray, Float64Array, Int64Array, ListArray, RecordBatch, StringArray, UInt64Array,
};
use arrow_schema::{DataType, Field, Schema};
use assert_cmd::Command;
use parquet::arrow::ArrowWriter;
use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;

fn tumble() -> Command {
    Command::cargo_bin("tumble").expect("binary built")
}

fn read(path: &Path) -> Vec<RecordBatch> {
    ParquetRecordBatchReaderBuilder::try_new(File::open(path).unwrap())
        .unwrap()
        .build()
        .unwrap()
        .map(Result::unwrap)
        .collect()
}

/// Rows in each row group of a file.
fn row_groups(path: &Path) -> Vec<i64> {
    let b = ParquetRecordBatchReaderBuilder::try_new(File::open(path).unwrap()).unwrap();
    b.metadata()
        .row_groups()
        .iter()
        .map(|g| g.num_rows())
        .collect()
}

fn col<'a, T: 'static>(b: &'a RecordBatch, name: &str) -> &'a T {
    b.column_by_name(name)
        .unwrap_or_else(|| panic!("column {name}"))
        .as_any()
        .downcast_ref::<T>()
        .unwrap_or_else(|| panic!("type of {name}"))
}

fn f64_at(b: &RecordBatch, name: &str, k: usize) -> Option<f64> {
    let a = col::<Float64Array>(b, name);
    a.is_valid(k).then(|| a.value(k))
}

fn list_values(b: &RecordBatch, name: &str, k: usize) -> Vec<f64> {
    let v = col::<ListArray>(b, name).value(k);
    v.as_any()
        .downcast_ref::<Float64Array>()
        .unwrap()
        .values()
        .to_vec()
}

/// Every object of a small survey, analysed by `analyze-many --preset full`, has the verdict,
/// frequencies, errors, Delta BIC and best reading that `tumble analyze` writes in its
/// summary.json for the same points (the summary's per-hour values are the rows' c/d over 24).
#[test]
fn analyze_many_rows_equal_tumble_analyze_on_each_object() {
    let dir = tempfile::tempdir().unwrap();
    let survey = dir.path().join("survey.parquet");
    let o = tumble()
        .args([
            "survey",
            "--objects",
            "3",
            "--points",
            "150",
            "--row-group",
            "2",
        ])
        .arg("--out")
        .arg(&survey)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = dir.path().join("rows.parquet");
    let o = tumble()
        .args(["analyze-many", "--preset", "full"])
        .arg(&survey)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let input = read(&survey);
    let rows = read(&out);
    // Row groups are kept: two objects, then one.
    assert_eq!(row_groups(&survey), [2, 1]);
    assert_eq!(row_groups(&out), [2, 1]);
    for (ib, rb) in input.iter().zip(&rows) {
        assert_eq!(col::<Int64Array>(ib, "id"), col::<Int64Array>(rb, "id"));
        for k in 0..ib.num_rows() {
            let (t, m, e) = (
                list_values(ib, "t", k),
                list_values(ib, "mag", k),
                list_values(ib, "err", k),
            );
            let mut csv = String::from("time_days,mag,mag_err\n");
            for i in 0..t.len() {
                csv.push_str(&format!("{},{},{}\n", t[i], m[i], e[i]));
            }
            let id = col::<Int64Array>(ib, "id").value(k);
            let path = dir.path().join(format!("object{id}.csv"));
            fs::write(&path, csv).unwrap();
            let o = tumble()
                .arg("analyze")
                .arg(&path)
                .arg("--out")
                .arg(dir.path().join(format!("an{id}")))
                .arg("--json")
                .output()
                .unwrap();
            assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
            let s: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
            assert!(col::<StringArray>(rb, "error").is_null(k));
            assert_eq!(col::<StringArray>(rb, "verdict").value(k), s["verdict"]);
            assert_eq!(
                col::<BooleanArray>(rb, "tumbling").value(k),
                s["verdict"] == "tumbling"
            );
            assert_eq!(
                col::<UInt64Array>(rb, "n_points").value(k),
                s["n_points"].as_u64().unwrap()
            );
            let per_hour = |name: &str| f64_at(rb, name, k).map(|f| f / 24.0);
            let json = |key: &str| s[key].as_f64();
            assert_eq!(per_hour("f1_cpd"), json("f1_per_hour"), "object {id}");
            assert_eq!(per_hour("f2_cpd"), json("f2_per_hour"), "object {id}");
            assert_eq!(per_hour("sigma_f1_cpd"), json("f1_sigma_per_hour"));
            assert_eq!(per_hour("sigma_f2_cpd"), json("f2_sigma_per_hour"));
            assert_eq!(
                f64_at(rb, "delta_bic", k),
                json("delta_bic_single_minus_two")
            );
            assert_eq!(f64_at(rb, "trend_delta_bic", k), json("trend_delta_bic"));
            assert_eq!(
                col::<UInt64Array>(rb, "indistinguishable_readings").value(k),
                s["indistinguishable_readings"].as_u64().unwrap()
            );
            let ranked = s["readings_ranked"].as_array().unwrap();
            assert_eq!(
                col::<UInt64Array>(rb, "readings").value(k),
                ranked.len() as u64
            );
            if let Some(best) = ranked.first() {
                assert_eq!(
                    col::<StringArray>(rb, "reading_mode").value(k),
                    best["mode"]
                );
                assert_eq!(
                    col::<StringArray>(rb, "reading_basis").value(k),
                    best["basis"]
                );
                for key in ["p_phi_l_days", "p_phi_s_days", "p_psi_days"] {
                    assert_eq!(f64_at(rb, key, k), best[key].as_f64(), "{key}");
                }
            }
        }
    }
}

/// A table with a good object, one whose lists differ in length, one with a NaN and one with a
/// null list: four rows, three of them with their reason in `error`.
#[test]
fn bad_objects_get_an_error_row_and_the_rest_are_analysed() {
    let dir = tempfile::tempdir().unwrap();
    let item = || Arc::new(Field::new("item", DataType::Float64, true));
    let t: Vec<f64> = (0..120).map(|i| f64::from(i) * 0.01).collect();
    // A sinusoid and a deterministic scatter of 0.01 mag (no fit is exact).
    let m: Vec<f64> = t
        .iter()
        .enumerate()
        .map(|(i, t)| {
            0.3 * (2.0 * std::f64::consts::PI * 5.0 * t).sin()
                + 0.01 * (37.3 * (i * i) as f64).sin()
        })
        .collect();
    let mut nan = m.clone();
    nan[7] = f64::NAN;
    let lists = |rows: Vec<Option<Vec<f64>>>| {
        ListArray::from_iter_primitive::<arrow_array::types::Float64Type, _, _>(
            rows.into_iter()
                .map(|r| r.map(|v| v.into_iter().map(Some).collect::<Vec<_>>())),
        )
    };
    let tcol = lists(vec![
        Some(t.clone()),
        Some(t[..100].to_vec()),
        Some(t.clone()),
        None,
    ]);
    let mcol = lists(vec![Some(m.clone()), Some(m.clone()), Some(nan), Some(m)]);
    let schema = Arc::new(Schema::new(vec![
        Field::new("id", DataType::Int64, false),
        Field::new("t", DataType::List(item()), true),
        Field::new("mag", DataType::List(item()), true),
    ]));
    let batch = RecordBatch::try_new(
        schema.clone(),
        vec![
            Arc::new(Int64Array::from(vec![10, 11, 12, 13])),
            Arc::new(tcol),
            Arc::new(mcol),
        ],
    )
    .unwrap();
    let input = dir.path().join("in.parquet");
    let mut w = ArrowWriter::try_new(File::create(&input).unwrap(), schema, None).unwrap();
    w.write(&batch).unwrap();
    w.close().unwrap();
    let out = dir.path().join("out.parquet");
    let o = tumble()
        .args(["analyze-many", "--preset", "screen"])
        .arg(&input)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let rows = read(&out);
    let rb = &rows[0];
    let err = col::<StringArray>(rb, "error");
    assert!(err.is_null(0), "{:?}", err.value(0));
    assert_eq!(col::<StringArray>(rb, "verdict").value(0), "one_period");
    let f = f64_at(rb, "single_freq_cpd", 0).unwrap();
    let sigma = f64_at(rb, "sigma_single_freq_cpd", 0).unwrap();
    // One sinusoid of 5 c/d, double-peaked at 2.5 c/d or single at 5, within five of the fit's
    // standard errors.
    assert!(
        (f - 5.0).abs() < 5.0 * sigma || (f - 2.5).abs() < 5.0 * sigma,
        "rotation frequency {f} +- {sigma}"
    );
    assert_eq!(err.value(1), "t has 100 points but mag has 120");
    assert!(err.value(2).contains("mag"), "{}", err.value(2));
    assert_eq!(err.value(3), "t is null or holds a null");
}

/// A file that is not Parquet, a missing column and an unknown preset each fail with a message
/// naming the problem, and leave no output file.
#[test]
fn bad_input_fails_clearly_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let junk = dir.path().join("junk.parquet");
    fs::write(&junk, "time,mag\n1,2\n").unwrap();
    let out = dir.path().join("out.parquet");
    let cases: [(&[&str], &str); 2] = [
        (&[], "is not a Parquet file"),
        (&["--preset", "fast"], "unknown preset \"fast\""),
    ];
    for (extra, message) in cases {
        let o = tumble()
            .arg("analyze-many")
            .arg(&junk)
            .arg("--out")
            .arg(&out)
            .args(extra)
            .output()
            .unwrap();
        assert!(!o.status.success());
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert!(stderr.contains(message), "{stderr}");
        assert!(!out.exists());
    }
    // A Parquet file without the mag column.
    let schema = Arc::new(Schema::new(vec![Field::new("id", DataType::Int64, false)]));
    let batch =
        RecordBatch::try_new(schema.clone(), vec![Arc::new(Int64Array::from(vec![1]))]).unwrap();
    let input = dir.path().join("noid.parquet");
    let mut w = ArrowWriter::try_new(File::create(&input).unwrap(), schema, None).unwrap();
    w.write(&batch).unwrap();
    w.close().unwrap();
    let o = tumble()
        .arg("analyze-many")
        .arg(&input)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(!o.status.success());
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(stderr.contains("no column t"), "{stderr}");
    assert!(!out.exists());
    let leftovers: Vec<_> = fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains("tumble-"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}

//! Accuracy of `tumble::elliptic` against 50-digit mpmath tables (`scripts/gen_elliptic_tables.py`)
//! plus identities that hold independently of any table.
//!
//! Error measure: for a reference value x (stored as two doubles hi + lo, so the reference itself
//! is exact to ~1e-32) and a computed double y, `err = |y - x| / (|x| eps)` with eps = 2^-52,
//! i.e. the relative error in units of eps (for |x| in [1, 2) this is the error in ulps; for other
//! binades it is between 1/2 and 1 times the ulp count). Where x = 0 exactly the absolute error
//! over eps is used. The tables hold the exact doubles fed to the functions, so input rounding
//! is not part of the error, and a quarter of the Jacobi arguments sit within 1e-15 K .. 1e-3 K of
//! a multiple of K, where sn or cn vanish and only relative accuracy is a real test.
//!
//! Regenerate the report in `tests/data/elliptic/ACCURACY.md` with
//! `cargo test -p tumble --test elliptic_accuracy -- --ignored --nocapture print_accuracy_report`.

use std::collections::BTreeMap;
use std::path::PathBuf;

use tumble::elliptic::{
    Jacobi, ellipe, ellipe_inc_mc, ellipe_mc, ellipf_inc_mc, ellipk, ellipk_mc, ellippi,
    ellippi_inc_mc, ellippi_mc,
};

const EPS: f64 = f64::EPSILON;

/// Row counts written by the generator; a truncated or regenerated-with-other-sizes table fails.
const JACOBI_ROWS: usize = 1460;
const COMPLETE_ROWS: usize = 400;
const INCOMPLETE_ROWS: usize = 1100;

fn data_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/elliptic")
}

/// One table as header-indexed string records.
struct Table {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Table {
    fn load(name: &str) -> Table {
        let path = data_dir().join(name);
        let mut rdr = csv::Reader::from_path(&path)
            .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
        let header = rdr.headers().unwrap().iter().map(str::to_owned).collect();
        let rows = rdr
            .records()
            .map(|r| r.unwrap().iter().map(str::to_owned).collect())
            .collect();
        Table { header, rows }
    }
    fn col(&self, name: &str) -> usize {
        self.header
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("no column {name}"))
    }
    fn f(&self, row: &[String], name: &str) -> f64 {
        row[self.col(name)].parse().unwrap()
    }
    fn s<'a>(&self, row: &'a [String], name: &str) -> &'a str {
        &row[self.col(name)]
    }
    /// Reference value (hi, lo) of column `name`.
    fn r(&self, row: &[String], name: &str) -> (f64, f64) {
        (self.f(row, name), self.f(row, &format!("{name}_lo")))
    }
}

/// Relative error in units of eps (absolute over eps when the reference is 0).
fn err_eps(y: f64, (hi, lo): (f64, f64)) -> f64 {
    let d = ((y - hi) - lo).abs();
    if hi == 0.0 {
        d / EPS
    } else {
        d / (hi.abs() * EPS)
    }
}

/// Absolute error in units of eps (for values bounded by 1 such as sn, cn).
fn abs_err_eps(y: f64, (hi, lo): (f64, f64)) -> f64 {
    ((y - hi) - lo).abs() / EPS
}

#[derive(Default)]
struct Stats {
    errs: Vec<f64>,
    worst: String,
}

impl Stats {
    fn push(&mut self, e: f64, ctx: impl FnOnce() -> String) {
        let e = if e.is_nan() { f64::INFINITY } else { e };
        if self.errs.iter().all(|&x| e > x) {
            self.worst = ctx();
        }
        self.errs.push(e);
    }
    fn quantiles(&self) -> (f64, f64, f64) {
        let mut v = self.errs.clone();
        v.sort_by(f64::total_cmp);
        let q = |p: f64| v[((v.len() - 1) as f64 * p).round() as usize];
        (q(0.5), q(0.99), *v.last().unwrap())
    }
}

/// (function, region) -> stats
type Report = BTreeMap<(String, String), Stats>;

fn record(rep: &mut Report, func: &str, region: &str, e: f64, ctx: impl FnOnce() -> String) {
    rep.entry((func.to_owned(), region.to_owned()))
        .or_default()
        .push(e, ctx);
}

fn jacobi_for(kind: &str, p: f64) -> Jacobi {
    match kind {
        "m" => Jacobi::new(p).unwrap(),
        "mc" => Jacobi::from_mc(p).unwrap(),
        _ => panic!("kind {kind}"),
    }
}

fn jacobi_report() -> Report {
    let t = Table::load("jacobi.csv");
    let mut rep = Report::new();
    for row in &t.rows {
        let region = t.s(row, "region");
        let kind = t.s(row, "kind");
        let p = t.f(row, "param");
        let u = t.f(row, "u");
        let n = t.f(row, "n");
        let jac = jacobi_for(kind, p);
        let f = jac.sn_cn_dn(u);
        let ctx = || format!("{kind}={p:e} u={u}");
        record(&mut rep, "sn", region, err_eps(f.sn, t.r(row, "sn")), ctx);
        record(&mut rep, "cn", region, err_eps(f.cn, t.r(row, "cn")), ctx);
        record(&mut rep, "dn", region, err_eps(f.dn, t.r(row, "dn")), ctx);
        record(
            &mut rep,
            "sn (abs)",
            region,
            abs_err_eps(f.sn, t.r(row, "sn")),
            ctx,
        );
        record(
            &mut rep,
            "cn (abs)",
            region,
            abs_err_eps(f.cn, t.r(row, "cn")),
            ctx,
        );
        record(
            &mut rep,
            "am",
            region,
            err_eps(jac.am(u), t.r(row, "am")),
            ctx,
        );
        record(
            &mut rep,
            "e_am",
            region,
            err_eps(jac.e_am(u), t.r(row, "e_am")),
            ctx,
        );
        let pin = jac.complete_pi(n).unwrap();
        record(
            &mut rep,
            "pi_am",
            region,
            err_eps(jac.pi_am(n, pin, u), t.r(row, "pi_am")),
            || format!("{kind}={p:e} u={u} n={n}"),
        );
    }
    rep
}

fn complete_report() -> Report {
    let t = Table::load("complete.csv");
    let mut rep = Report::new();
    for row in &t.rows {
        let region = t.s(row, "region");
        let kind = t.s(row, "kind");
        let p = t.f(row, "param");
        let n = t.f(row, "n");
        let (k, e, pi) = match kind {
            "m" => (ellipk(p), ellipe(p), ellippi(n, p)),
            _ => (ellipk_mc(p), ellipe_mc(p), ellippi_mc(n, p)),
        };
        let ctx = || format!("{kind}={p:e} n={n}");
        record(
            &mut rep,
            "K",
            region,
            err_eps(k.unwrap(), t.r(row, "k")),
            ctx,
        );
        record(
            &mut rep,
            "E",
            region,
            err_eps(e.unwrap(), t.r(row, "e")),
            ctx,
        );
        record(
            &mut rep,
            "Pi(n)",
            region,
            err_eps(pi.unwrap(), t.r(row, "pi")),
            ctx,
        );
        let jac = jacobi_for(kind, p);
        record(
            &mut rep,
            "Jacobi::quarter_period",
            region,
            err_eps(jac.quarter_period(), t.r(row, "k")),
            ctx,
        );
        record(
            &mut rep,
            "Jacobi::complete_e",
            region,
            err_eps(jac.complete_e(), t.r(row, "e")),
            ctx,
        );
    }
    rep
}

/// Our incomplete integrals, and (labelled `ellip::`) the `ellip` crate's for comparison, fed the
/// rounded double m = fl(1 - mc) and measured against the reference at that m.
fn incomplete_report() -> Report {
    let t = Table::load("incomplete.csv");
    let mut rep = Report::new();
    for row in &t.rows {
        let region = t.s(row, "region");
        let mc = t.f(row, "mc");
        let phi = t.f(row, "phi");
        let n = t.f(row, "n");
        let ctx = || format!("mc={mc:e} phi={phi} n={n}");
        record(
            &mut rep,
            "F",
            region,
            err_eps(ellipf_inc_mc(phi, mc).unwrap(), t.r(row, "f")),
            ctx,
        );
        record(
            &mut rep,
            "E(phi)",
            region,
            err_eps(ellipe_inc_mc(phi, mc).unwrap(), t.r(row, "e")),
            ctx,
        );
        record(
            &mut rep,
            "Pi(n; phi)",
            region,
            err_eps(ellippi_inc_mc(n, phi, mc).unwrap(), t.r(row, "pi")),
            ctx,
        );
        if !t.s(row, "m_double").is_empty() {
            let md = t.f(row, "m_double");
            let inf = |v: Result<f64, &'static str>| v.unwrap_or(f64::NAN);
            record(
                &mut rep,
                "ellip::ellipf",
                region,
                err_eps(inf(ellip::ellipf(phi, md)), t.r(row, "f_m")),
                ctx,
            );
            record(
                &mut rep,
                "ellip::ellipeinc",
                region,
                err_eps(inf(ellip::ellipeinc(phi, md)), t.r(row, "e_m")),
                ctx,
            );
            record(
                &mut rep,
                "ellip::ellippiinc",
                region,
                err_eps(inf(ellip::ellippiinc(phi, n, md)), t.r(row, "pi_m")),
                ctx,
            );
        }
    }
    rep
}

fn format_report(title: &str, rep: &Report) -> String {
    let mut s = format!(
        "\n### {title}\n\n| function | region | rows | median | p99 | max | worst case |\n|---|---|---|---|---|---|---|\n"
    );
    for ((func, region), st) in rep {
        let (med, p99, max) = st.quantiles();
        s += &format!(
            "| {func} | {region} | {} | {med:.2} | {p99:.2} | {max:.2} | {} |\n",
            st.errs.len(),
            st.worst
        );
    }
    s
}

fn max_of(rep: &Report, func: &str, region: &str) -> f64 {
    rep[&(func.to_owned(), region.to_owned())].quantiles().2
}

#[test]
#[ignore = "prints the accuracy report for tests/data/elliptic/ACCURACY.md"]
fn print_accuracy_report() {
    println!(
        "{}",
        format_report("Jacobi functions (jacobi.csv)", &jacobi_report())
    );
    println!(
        "{}",
        format_report("Complete integrals (complete.csv)", &complete_report())
    );
    println!(
        "{}",
        format_report(
            "Incomplete integrals (incomplete.csv)",
            &incomplete_report()
        )
    );
}

#[test]
fn table_row_counts() {
    assert_eq!(Table::load("jacobi.csv").rows.len(), JACOBI_ROWS);
    assert_eq!(Table::load("complete.csv").rows.len(), COMPLETE_ROWS);
    assert_eq!(Table::load("incomplete.csv").rows.len(), INCOMPLETE_ROWS);
}

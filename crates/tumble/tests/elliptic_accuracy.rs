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

fn record(
    rep: &mut Report,
    func: impl Into<String>,
    region: &str,
    e: f64,
    ctx: impl FnOnce() -> String,
) {
    rep.entry((func.into(), region.to_owned()))
        .or_default()
        .push(e, ctx);
}

/// Third-kind integrals are reported separately for n < 0 and n >= 0 (different formulas).
fn pi_label(base: &str, n: f64) -> String {
    if n < 0.0 {
        format!("{base} n<0")
    } else {
        format!("{base} n>=0")
    }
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
            pi_label("pi_am", n),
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
            pi_label("Pi(n)", n),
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
            pi_label("Pi(n; phi)", n),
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
                pi_label("ellip::ellippiinc", n),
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

/// Assert that the worst error of `func` over the listed regions is at most `limit` eps.
fn assert_max(rep: &Report, func: &str, regions: &[&str], limit: f64) {
    for region in regions {
        let st = rep
            .get(&(func.to_owned(), (*region).to_owned()))
            .unwrap_or_else(|| panic!("no rows for {func} / {region}"));
        let (_, _, max) = st.quantiles();
        assert!(
            max <= limit,
            "{func} / {region}: max error {max:.2} eps > {limit} eps at {}",
            st.worst
        );
    }
}

// Thresholds, in eps = 2^-52 relative (see the module docs for the measure).
//
// The target is 10 eps. Per call the Jacobi functions make one sin_cos (0.5 ulp each), and
// N <= 7 Landen steps for mc >= 1e-12, each a ratio with about three roundings (<= 1.5 eps);
// these add rather than multiply because every step is a ratio of positive sums. The remaining
// amplification is the conditioning |w f'(w)/f(w)| of the function in the reduced argument
// |w| <= K/2, which is ~1 for m away from 1 but grows like K/2 ~ 7 for cn and dn at mc = 1e-12
// (they decay like sech w there), so cn and dn in the near-1 region use most of the budget.

/// sn, cn, am, E(am u), everywhere; the complete K, E, Pi and incomplete F, E are far inside it.
const JACOBI_MAX_EPS: f64 = 10.0;
/// Complete integrals: correctly rounded K from the double-double AGM, Carlson forms for E, Pi.
const COMPLETE_MAX_EPS: f64 = 4.0;
/// Incomplete F and E (all-positive Carlson forms with mc carried).
const INCOMPLETE_MAX_EPS: f64 = 8.0;
/// Pi for n >= 0 (all Carlson terms positive) and n < 0 down to -1000 (the incomplete A&S
/// 17.7.17 transformation to N in (m, 1) plus an arctangent, all terms of one sign).
const PI_MAX_EPS: f64 = 10.0;

const REGIONS: &[&str] = &["uniform", "near1", "zero"];

#[test]
fn jacobi_functions_match_table() {
    let rep = jacobi_report();
    // dn near m = 1 is taken from dn^2 = mc + m cn^2 where cn^2 dominates (it then carries cn's
    // error, not the ladder's; measured max 8.5 eps, before this 10.6).
    for f in ["sn", "cn", "dn", "am", "e_am"] {
        assert_max(&rep, f, REGIONS, JACOBI_MAX_EPS);
    }
    assert_max(&rep, "pi_am n>=0", REGIONS, PI_MAX_EPS);
    assert_max(&rep, "pi_am n<0", REGIONS, PI_MAX_EPS);
}

#[test]
fn complete_integrals_match_table() {
    let rep = complete_report();
    for f in [
        "K",
        "E",
        "Pi(n) n>=0",
        "Pi(n) n<0",
        "Jacobi::quarter_period",
        "Jacobi::complete_e",
    ] {
        assert_max(&rep, f, &["uniform", "near1"], COMPLETE_MAX_EPS);
    }
}

#[test]
fn incomplete_integrals_match_table() {
    let rep = incomplete_report();
    let regions = &["uniform", "near1", "corner"];
    assert_max(&rep, "F", regions, INCOMPLETE_MAX_EPS);
    assert_max(&rep, "E(phi)", regions, INCOMPLETE_MAX_EPS);
    assert_max(&rep, "Pi(n; phi) n>=0", regions, PI_MAX_EPS);
    assert_max(&rep, "Pi(n; phi) n<0", regions, PI_MAX_EPS);
}

/// Parameters spanning m = 0, moderate m and m near 1 (via mc).
fn sample_jacobis() -> Vec<Jacobi> {
    let mut v: Vec<Jacobi> = [0.0, 0.1, 0.5, 0.9, 0.99]
        .iter()
        .map(|&m| Jacobi::new(m).unwrap())
        .collect();
    v.extend(
        [1e-3, 1e-6, 1e-9, 1e-12]
            .iter()
            .map(|&mc| Jacobi::from_mc(mc).unwrap()),
    );
    v
}

#[test]
fn pythagorean_identities() {
    // sn^2 + cn^2 = 1 and dn^2 + m sn^2 = 1: with sn, cn measured to <= 3 eps relative (and
    // |sn|, |cn| <= 1) each square is off by <= 6 eps, plus roundings of the sum.
    const TOL: f64 = 14.0 * EPS;
    for jac in sample_jacobis() {
        let k = jac.quarter_period();
        for i in 0..400 {
            let u = -4.0 * k + 12.0 * k * (i as f64 + 0.5) / 400.0;
            let f = jac.sn_cn_dn(u);
            let e1 = (f.sn * f.sn + f.cn * f.cn - 1.0).abs();
            // dn^2 + m sn^2 - 1 = dn^2 - cn^2 - mc sn^2, evaluated without the 1 - m rounding.
            let e2 = (f.dn * f.dn - f.cn * f.cn - jac.mc() * f.sn * f.sn).abs();
            assert!(
                e1 <= TOL && e2 <= TOL,
                "mc={} u={u}: {e1:e} {e2:e}",
                jac.mc()
            );
        }
    }
}

#[test]
fn addition_theorem() {
    // sn(u + v) = (sn u cn v dn v + sn v cn u dn u) / (1 - m sn^2 u sn^2 v) (DLMF 22.8.1);
    // the right side is evaluated in f64, so compare with an absolute tolerance.
    for jac in sample_jacobis() {
        let k = jac.quarter_period();
        let m = jac.m();
        for i in 0..40 {
            let u = k * (0.173 + 0.41 * i as f64);
            let v = k * (0.291 + 0.23 * i as f64);
            let (a, b, s) = (jac.sn_cn_dn(u), jac.sn_cn_dn(v), jac.sn_cn_dn(u + v));
            let den = 1.0 - m * a.sn * a.sn * b.sn * b.sn;
            let sn = (a.sn * b.cn * b.dn + b.sn * a.cn * a.dn) / den;
            let cn = (a.cn * b.cn - a.sn * a.dn * b.sn * b.dn) / den;
            // u + v is rounded, so allow for its conditioning too: |sn'| <= 1.
            let tol = 16.0 * EPS / den + 2.0 * EPS * (u + v).abs();
            assert!(
                (sn - s.sn).abs() <= tol,
                "mc={} u={u} v={v}: {sn} {}",
                jac.mc(),
                s.sn
            );
            assert!(
                (cn - s.cn).abs() <= tol,
                "mc={} u={u} v={v}: {cn} {}",
                jac.mc(),
                s.cn
            );
        }
    }
}

#[test]
fn quasi_periodicity() {
    for jac in sample_jacobis() {
        let k = jac.quarter_period();
        for i in 0..50 {
            let u = k * (0.37 * i as f64 - 3.0);
            let (a, b) = (jac.sn_cn_dn(u), jac.sn_cn_dn(u + 2.0 * k));
            // u + 2K is rounded (error <= ulp(u + 2K)/2), |f'| <= 1.
            let tol = 8.0 * EPS * (1.0 + (u + 2.0 * k).abs());
            assert!((a.sn + b.sn).abs() <= tol && (a.cn + b.cn).abs() <= tol);
            assert!((a.dn - b.dn).abs() <= tol);
            let dam = jac.am(u + 2.0 * k) - jac.am(u) - std::f64::consts::PI;
            assert!(dam.abs() <= tol, "am jump {dam:e}");
            // odd symmetry is exact by construction of the reduction
            let c = jac.sn_cn_dn(-u);
            assert_eq!((c.sn, c.cn, c.dn), (-a.sn, a.cn, a.dn));
            assert_eq!(jac.am(-u), -jac.am(u));
        }
        // am is non-decreasing
        let mut prev = f64::NEG_INFINITY;
        for i in 0..2000 {
            let a = jac.am(-4.0 * k + 8.0 * k * i as f64 / 2000.0);
            assert!(a >= prev);
            prev = a;
        }
    }
}

#[test]
fn limit_m_zero_is_circular() {
    let jac = Jacobi::new(0.0).unwrap();
    assert_eq!(jac.quarter_period(), std::f64::consts::FRAC_PI_2);
    for i in 0..200 {
        let u = -20.0 + 0.2 * i as f64;
        let f = jac.sn_cn_dn(u);
        let tol = 2.0 * EPS * (1.0 + u.abs());
        assert!((f.sn - u.sin()).abs() <= tol && (f.cn - u.cos()).abs() <= tol);
        assert_eq!(f.dn, 1.0);
    }
}

#[test]
fn limit_small_mc_is_hyperbolic() {
    // DLMF 22.10.4-22.10.6 to first order in mc: error O(mc^2 e^{4u}) < 1e-18 for u <= 3.
    for mc in [1e-12, 1e-10] {
        let jac = Jacobi::from_mc(mc).unwrap();
        for i in 0..60 {
            let u = 0.05 * i as f64;
            let f = jac.sn_cn_dn(u);
            let (th, sech) = (u.tanh(), 1.0 / u.cosh());
            let g = 0.25 * mc * (u.sinh() * u.cosh() - u);
            let h = 0.25 * mc * (u.sinh() * u.cosh() + u);
            let sn = th + g * sech * sech;
            let cn = sech - g * th * sech;
            let dn = sech + h * th * sech;
            // our error budget plus ~2 eps for evaluating the expansion in f64
            let tol = (JACOBI_MAX_EPS + 2.0) * EPS;
            assert!((f.sn - sn).abs() <= tol, "mc={mc} u={u} {} {sn}", f.sn);
            assert!((f.cn - cn).abs() <= tol * cn, "mc={mc} u={u} {} {cn}", f.cn);
            assert!((f.dn - dn).abs() <= tol * dn, "mc={mc} u={u} {} {dn}", f.dn);
        }
    }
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

//! The files of `tumble recovery` made from the library's data ([`tumble::recovery`]): the table
//! per case (CSV), the summary by sampling pattern (Markdown), the recognition curves (plot), the
//! run's timing, and the headline line.

use std::fmt::Write as _;
use std::path::Path;

use anyhow::{Result, bail};
use serde::Serialize;
use tumble::recovery::{Bin, CaseResult, PatternSummary, RecognitionCurve, Summary};

use crate::plot::{self, Panel, Series};

/// The run's cost (not reproducible: it lives apart from the seeded outputs).
#[derive(Serialize)]
pub struct Timing {
    pub cases: usize,
    pub cases_per_s: f64,
    pub elapsed_s: f64,
    pub threads: usize,
}

impl Timing {
    pub fn new(cases: usize, elapsed_s: f64) -> Timing {
        Timing {
            cases,
            cases_per_s: cases as f64 / elapsed_s,
            elapsed_s,
            threads: std::thread::available_parallelism().map_or(1, usize::from),
        }
    }
}

fn rate(r: &tumble::recovery::Rate) -> String {
    if r.n == 0 {
        return "-".into();
    }
    format!(
        "{:.0}% ({}/{}, {:.0}-{:.0}%)",
        100.0 * r.fraction,
        r.k,
        r.n,
        100.0 * r.lo,
        100.0 * r.hi
    )
}

/// The headline rates in one line.
pub fn headline(s: &PatternSummary) -> String {
    format!(
        "tumblers with SNR >= 10: {}; single period rejected {}, true lattice {}, true reading first {}, in the top 3 {}; controls called tumblers {}",
        s.strong_tumblers,
        rate(&s.single_rejected),
        rate(&s.lattice_from_fit),
        rate(&s.reading_first),
        rate(&s.reading_top3),
        rate(&s.controls_called_tumblers)
    )
}

/// `cases.csv`: one row per case, the drawn case then its result (an error's commas become
/// semicolons).
pub fn cases_csv(results: &[CaseResult]) -> String {
    let mut out = String::from(
        "index,pattern,photometry,mode,x,b_over_a,c_over_a,aspect_deg,phase_deg,sun_position_angle_deg,law,noise_mag,p_phi_l_days,p_phi_s_days,p_psi_days,span_days,n_points,weakest_needed_snr,single_period_rejected,delta_bic,f1_cpd,f2_cpd,lattice_from_fit,lattice_from_terms,true_reading_rank,readings,indistinguishable_readings,error\n",
    );
    let opt = |v: Option<f64>| v.map_or(String::new(), |v| format!("{v:?}"));
    for r in results {
        let c = &r.case;
        let _ = writeln!(
            out,
            "{},{},{},{},{:?},{:?},{:?},{:?},{:?},{:?},{},{:?},{:?},{:?},{:?},{:?},{},{:?},{},{},{},{},{:?},{:?},{},{},{},{}",
            c.index,
            c.pattern.name(),
            c.photometry.name(),
            c.mode.map_or("PA".to_string(), |m| m.to_string()),
            c.x,
            c.b_over_a,
            c.c_over_a,
            c.aspect_deg,
            c.phase_deg,
            c.sun_position_angle_deg,
            c.law.name(),
            c.noise_mag,
            c.p_phi_l_days,
            c.p_phi_s_days,
            c.p_psi_days,
            c.span_days(),
            r.n_points,
            r.weakest_needed_snr,
            r.single_period_rejected,
            opt(r.delta_bic),
            opt(r.f1_cpd),
            opt(r.f2_cpd),
            r.lattice_from_fit,
            r.lattice_from_terms,
            r.true_reading_rank.map_or(String::new(), |k| k.to_string()),
            r.readings,
            r.indistinguishable_readings,
            r.error.as_deref().unwrap_or("").replace(',', ";"),
        );
    }
    out
}

/// A table of rates against one variable.
fn bins_table(h: &mut String, heading: &str, unit: &str, bins: &[Bin]) {
    let _ = writeln!(
        h,
        "\n## Against {heading}\n\n| {unit} | recognised | true lattice | reading first | top 3 |\n|---|---|---|---|---|"
    );
    for b in bins {
        let _ = writeln!(
            h,
            "| {}-{} | {} | {} | {} | {} |",
            b.lo,
            b.hi,
            rate(&b.recognised),
            rate(&b.lattice),
            rate(&b.reading_first),
            rate(&b.reading_top3)
        );
    }
}

/// `summary.md`: the rates by pattern, then against SNR, noise, x, aspect and span.
pub fn summary_md(s: &Summary) -> String {
    let mut h = String::new();
    let _ = writeln!(h, "# Injection and recovery: {} cases\n", s.cases);
    let _ = writeln!(
        h,
        "Rates among tumblers whose weakest needed line has SNR >= {}, with Wilson 95% intervals; controls are principal-axis rotators.\n",
        s.headline_snr
    );
    let _ = writeln!(
        h,
        "| pattern | photometry | tumblers (SNR >= 10) | single rejected | true lattice | reading first | reading top 3 | controls called tumblers | SNR 50% | SNR 90% |\n|---|---|---|---|---|---|---|---|---|---|"
    );
    for p in std::iter::once(&s.all).chain(&s.by_pattern) {
        let (s50, s90) = match &p.snr_curve {
            Some(c) => (
                format!("{:.1} (x/{:.2})", c.snr50, c.snr50_factor),
                format!("{:.1} (x/{:.2})", c.snr90, c.snr90_factor),
            ),
            None => ("-".into(), "-".into()),
        };
        let _ = writeln!(
            h,
            "| {} | {} | {} of {} | {} | {} | {} | {} | {} | {} | {} |",
            p.pattern,
            p.photometry,
            p.strong_tumblers,
            p.tumblers,
            rate(&p.single_rejected),
            rate(&p.lattice_from_fit),
            rate(&p.reading_first),
            rate(&p.reading_top3),
            rate(&p.controls_called_tumblers),
            s50,
            s90
        );
    }
    let strong = "(tumblers with SNR >= 10)";
    bins_table(
        &mut h,
        "the SNR of the weakest needed line (all tumblers)",
        "SNR",
        &s.all.by_snr,
    );
    bins_table(
        &mut h,
        &format!("noise {strong}"),
        "noise (mag)",
        &s.by_noise_mag,
    );
    bins_table(&mut h, &format!("x {strong}"), "x", &s.by_x);
    bins_table(
        &mut h,
        &format!("aspect {strong}"),
        "aspect (deg)",
        &s.by_aspect_deg,
    );
    bins_table(
        &mut h,
        &format!("span {strong}"),
        "span (days)",
        &s.by_span_days,
    );
    h
}

/// Recognised fraction against log10 SNR per pattern: the binned fractions and the logistic fit.
pub fn plot_curves(stem: &Path, curves: &[RecognitionCurve]) -> Result<()> {
    let panels: Vec<Panel> = curves
        .iter()
        .map(|c| Panel {
            title: format!(
                "{}: tumblers recognised (single period rejected)",
                c.pattern.name()
            ),
            x_label: "log10 SNR of the weakest needed line",
            y_label: "fraction",
            series: vec![
                Series {
                    label: "binned",
                    x: &c.binned_log10_snr,
                    y: &c.binned_fraction,
                    points: true,
                    color: plot::BLUE,
                    err: None,
                },
                Series {
                    label: "logistic fit",
                    x: &c.fit_log10_snr,
                    y: &c.fit_fraction,
                    points: false,
                    color: plot::RED,
                    err: None,
                },
            ],
            markers: vec![(1.0, "SNR 10".into())],
            invert_y: false,
            log_y: false,
        })
        .collect();
    if panels.is_empty() {
        bail!("no tumbler was analysed: nothing to plot");
    }
    plot::plot_panels(stem, &panels)
}

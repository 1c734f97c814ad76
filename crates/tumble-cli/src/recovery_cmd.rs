//! `tumble recovery`: the injection-recovery harness of `tumble::recovery`, its table per case
//! (CSV and JSON), the summary by sampling pattern (JSON and Markdown) and the recovery curves.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::Args;
use tumble::recovery::{
    CaseResult, Pattern, PatternSummary, Rate, RecoveryOptions, Summary, run, summarize,
};

use crate::csvio::write_atomic;
use crate::output::{Staging, check_out};
use crate::plot::{self, Panel, Series};
use crate::progress_bar::Bar;

#[derive(Args)]
pub struct RecoveryArgs {
    /// Number of cases.
    #[arg(long, default_value_t = 100)]
    pub cases: usize,
    /// Seed of the run (each case's generator is seeded from it and the case index).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Output folder.
    #[arg(long)]
    pub out: PathBuf,
    /// Fraction of principal-axis controls.
    #[arg(long, default_value_t = 0.2)]
    pub control_fraction: f64,
    /// Sampling patterns drawn (comma-separated: night, week, campaign).
    #[arg(long, value_delimiter = ',', default_values_t = vec!["night".to_string(), "week".to_string(), "campaign".to_string()])]
    pub patterns: Vec<String>,
    /// Print the summary JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

fn parse_patterns(names: &[String]) -> Result<Vec<Pattern>> {
    names
        .iter()
        .map(|n| {
            Pattern::ALL
                .into_iter()
                .find(|p| p.name() == n.trim().to_ascii_lowercase())
                .with_context(|| {
                    format!("--patterns: unknown pattern {n:?} (known: night, week, campaign)")
                })
        })
        .collect()
}

/// Check the output folder before any work: it may exist (files are replaced) but must be a
/// folder we can write.
pub fn run_recovery(args: &RecoveryArgs) -> Result<()> {
    if args.cases == 0 {
        bail!("--cases must be at least 1");
    }
    if !(0.0..=1.0).contains(&args.control_fraction) {
        bail!(
            "--control-fraction must be in [0, 1], got {}",
            args.control_fraction
        );
    }
    let patterns = parse_patterns(&args.patterns)?;
    check_out(&args.out)?;
    let opts = RecoveryOptions {
        cases: args.cases,
        seed: args.seed,
        control_fraction: args.control_fraction,
        patterns,
        ..RecoveryOptions::default()
    };
    let bar = Bar::new("cases");
    let t0 = Instant::now();
    let results = run(&opts, &bar)?;
    let elapsed = t0.elapsed().as_secs_f64();
    bar.finish();
    let summary = summarize(&results);

    let staging = Staging::begin(&args.out)?;
    let stage = staging.dir();
    let written = (|| -> Result<Vec<&'static str>> {
        write_atomic(&stage.join("cases.csv"), cases_csv(&results).as_bytes())?;
        write_atomic(
            &stage.join("cases.json"),
            serde_json::to_string_pretty(&results)?.as_bytes(),
        )?;
        let text = serde_json::to_string_pretty(&summary)?;
        write_atomic(&stage.join("summary.json"), text.as_bytes())?;
        write_atomic(&stage.join("summary.md"), summary_md(&summary).as_bytes())?;
        // Timing is not reproducible: it lives apart from the seeded outputs.
        let timing = serde_json::json!({
            "cases": results.len(),
            "elapsed_s": elapsed,
            "cases_per_s": results.len() as f64 / elapsed,
            "threads": std::thread::available_parallelism().map_or(1, usize::from),
        });
        write_atomic(
            &stage.join("timing.json"),
            serde_json::to_string_pretty(&timing)?.as_bytes(),
        )?;
        plot_curves(&stage.join("recovery_snr"), &results, &summary)?;
        Ok(vec![
            "cases.csv",
            "cases.json",
            "summary.json",
            "summary.md",
            "timing.json",
            "recovery_snr.png",
            "recovery_snr.svg",
        ])
    })();
    written?;
    staging.commit()?;
    if args.json {
        outln!("{}", serde_json::to_string_pretty(&summary)?);
    } else {
        outln!("{}", headline(&summary.all));
        outln!(
            "{} cases in {:.1} s; wrote {} (cases.csv, cases.json, summary.json, summary.md, recovery_snr.png)",
            results.len(),
            elapsed,
            args.out.display()
        );
    }
    Ok(())
}

fn rate(r: &Rate) -> String {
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

fn headline(s: &PatternSummary) -> String {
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

fn cases_csv(results: &[CaseResult]) -> String {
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

fn summary_md(s: &Summary) -> String {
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
    let table = |h: &mut String, title: &str, unit: &str, bins: &[tumble::recovery::Bin]| {
        let _ = writeln!(
            h,
            "\n## Against {title} (tumblers with SNR >= 10)\n\n| {unit} | recognised | true lattice | reading first | top 3 |\n|---|---|---|---|---|"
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
    };
    let _ = writeln!(
        h,
        "\n## Against the SNR of the weakest needed line (all tumblers)\n\n| SNR | recognised | true lattice | reading first | top 3 |\n|---|---|---|---|---|"
    );
    for b in &s.all.by_snr {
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
    table(&mut h, "noise", "noise (mag)", &s.by_noise_mag);
    table(&mut h, "x", "x", &s.by_x);
    table(&mut h, "aspect", "aspect (deg)", &s.by_aspect_deg);
    table(&mut h, "span", "span (days)", &s.by_span_days);
    h
}

/// Recognised fraction against log10 SNR per pattern: the binned fractions and the logistic fit.
fn plot_curves(stem: &Path, results: &[CaseResult], s: &Summary) -> Result<()> {
    // Per pattern: name, binned (x, y), logistic curve (x, y).
    type Curve = (String, Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>);
    let mut owned: Vec<Curve> = Vec::new();
    for p in Pattern::ALL {
        let sel: Vec<&CaseResult> = results
            .iter()
            .filter(|c| c.case.pattern == p && !c.case.is_control() && c.error.is_none())
            .collect();
        if sel.is_empty() {
            continue;
        }
        let curve = tumble::recovery::snr_curve(&sel);
        let (mut bx, mut by) = (Vec::new(), Vec::new());
        for w in [0.0f64, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0].windows(2) {
            let inside: Vec<&&CaseResult> = sel
                .iter()
                .filter(|c| {
                    let l = c.weakest_needed_snr.max(1e-3).log10();
                    l >= w[0] && l < w[1]
                })
                .collect();
            if !inside.is_empty() {
                bx.push(0.5 * (w[0] + w[1]));
                by.push(
                    inside.iter().filter(|c| c.recognised()).count() as f64 / inside.len() as f64,
                );
            }
        }
        let cx: Vec<f64> = (0..=60).map(|i| -0.5 + 0.06 * i as f64).collect();
        let cy: Vec<f64> = match curve {
            Some(c) => cx
                .iter()
                .map(|&x| 1.0 / (1.0 + (-(c.a + c.b * x)).exp()))
                .collect(),
            None => vec![f64::NAN; cx.len()],
        };
        owned.push((p.name().to_string(), bx, by, cx, cy));
    }
    let _ = s;
    let panels: Vec<Panel> = owned
        .iter()
        .map(|(name, bx, by, cx, cy)| Panel {
            title: format!("{name}: tumblers recognised (single period rejected)"),
            x_label: "log10 SNR of the weakest needed line",
            y_label: "fraction",
            series: vec![
                Series {
                    label: "binned",
                    x: bx,
                    y: by,
                    points: true,
                    color: plot::BLUE,
                    err: None,
                },
                Series {
                    label: "logistic fit",
                    x: cx,
                    y: cy,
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

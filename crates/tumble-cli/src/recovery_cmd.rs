//! `tumble recovery`: the injection-recovery harness of `tumble::recovery`, its table per case
//! (CSV and JSON), the summary by sampling pattern (JSON and Markdown) and the recovery curves.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::Args;
use tumble::recovery::{Pattern, RecoveryOptions, recognition_curves, run, summarize};

use crate::csvio::write_atomic;
use crate::output::{Staging, check_out};
use crate::progress_bar::Bar;
use crate::recovery_report::{Timing, cases_csv, headline, plot_curves, summary_md};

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
        let timing = Timing::new(results.len(), elapsed);
        write_atomic(
            &stage.join("timing.json"),
            serde_json::to_string_pretty(&timing)?.as_bytes(),
        )?;
        plot_curves(&stage.join("recovery_snr"), &recognition_curves(&results))?;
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

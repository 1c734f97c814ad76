//! `tumble reproduce --out DIR`: the paper's Section 3 regenerated on built-in defaults.
//!
//! Eight cases (two shapes, LAM and SAM, four geometries), each solved from its L-convention
//! periods (Table 1); ideal Hapke C-type lightcurves at 2 deg phase and their FFT power spectra with
//! the signatures named (Figures 1-2, Table 2); simulated observations (8 h per night, 30% lost,
//! 0.05 mag noise, fixed seeds; Figures 3-4); dirty and clean spectra of those (Figures 5-6); a
//! Lambert variant of the ideal spectra; all tables as CSV and Markdown and one self-contained
//! `report.html`. The study is [`tumble::paper::run_study`]; the files are written by
//! [`crate::reproduce_report`].

use std::path::PathBuf;

use anyhow::{Result, anyhow};
use clap::Args;
use tumble::paper::{check_days, run_study};

use crate::output::{Staging, check_out};
use crate::progress_bar::Bar;
use crate::reproduce_report::write_outputs;

#[derive(Args)]
pub struct ReproduceArgs {
    /// Output folder.
    #[arg(long, default_value = "reproduce")]
    pub out: PathBuf,
    /// Length of the ideal lightcurves, days (5-minute cadence), 2 to 1000.
    #[arg(long, default_value_t = 30.0)]
    pub days: f64,
    /// Seed of the simulated observations (case k uses seed + k).
    #[arg(long, default_value_t = 2015)]
    pub seed: u64,
}

pub fn run_reproduce(args: &ReproduceArgs) -> Result<()> {
    // The library's message names the quantity; here it is the flag.
    check_days(args.days).map_err(|e| anyhow!("--{e}"))?;
    check_out(&args.out)?;
    let bar = Bar::new("cases");
    let study = run_study(args.days, args.seed, &bar)?;
    bar.finish();
    let stage = Staging::begin(&args.out)?;
    write_outputs(stage.dir(), &study)?;
    stage.commit()?;
    eprintln!(
        "wrote {} (report.html, table1/table2 .csv/.md, figures/, cases/)",
        args.out.display()
    );
    Ok(())
}

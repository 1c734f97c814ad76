//! `tumble observe`: apply an observing run (nightly windows, random losses, noise) to a lightcurve.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use clap::Args;
use tumble::observing::{ObservingRun, Windows};

use crate::csvio::{CsvColumns, csv_text, read_series, write_atomic};

#[derive(Args)]
pub struct ObserveArgs {
    /// Lightcurve CSV (e.g. the lightcurve.csv of `tumble simulate`, or any time series).
    pub input: PathBuf,
    /// Output CSV with columns time_days, mag, mag_err (mag_err left out for a noiseless run of a
    /// series without errors).
    #[arg(long)]
    pub out: PathBuf,
    #[command(flatten)]
    pub columns: CsvColumns,
    /// Hours of observation per night.
    #[arg(long, default_value_t = 8.0)]
    pub hours_per_night: f64,
    /// Start of each night as a fraction of a day on the input's time axis (nights repeat every day).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub night_start_days: f64,
    /// Observing log instead of nightly windows: a CSV with columns start_days,end_days.
    #[arg(long, conflicts_with_all = ["hours_per_night", "night_start_days"])]
    pub windows: Option<PathBuf>,
    /// Fraction of the points inside the windows lost at random.
    #[arg(long, default_value_t = 0.3)]
    pub drop_fraction: f64,
    /// Gaussian noise added to each magnitude (standard deviation, mag); also written as mag_err.
    #[arg(long, default_value_t = 0.05)]
    pub noise_mag: f64,
    /// Seed of the random draws (losses and noise): the same seed gives the same output.
    #[arg(long)]
    pub seed: u64,
}

fn read_windows(path: &PathBuf) -> Result<Vec<(f64, f64)>> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    let mut out = Vec::new();
    let mut header_seen = false;
    for (idx, line) in text.lines().enumerate() {
        let l = line.trim();
        if l.is_empty() || l.starts_with('#') {
            continue;
        }
        let fields: Vec<&str> = l.split(',').map(str::trim).collect();
        if !header_seen {
            header_seen = true;
            if fields.first().is_some_and(|f| f.parse::<f64>().is_err()) {
                continue; // a header line
            }
        }
        if fields.len() < 2 {
            bail!(
                "{}:{}: expected start_days,end_days",
                path.display(),
                idx + 1
            );
        }
        let parse = |k: usize, name: &str| -> Result<f64> {
            fields[k].parse().with_context(|| {
                format!(
                    "{}:{}: {name} {:?} is not a number",
                    path.display(),
                    idx + 1,
                    fields[k]
                )
            })
        };
        let (start, end) = (parse(0, "start_days")?, parse(1, "end_days")?);
        if !(start.is_finite() && end.is_finite() && start < end) {
            bail!(
                "{}:{}: window [{start}, {end}] must have start_days < end_days",
                path.display(),
                idx + 1
            );
        }
        out.push((start, end));
    }
    if out.is_empty() {
        bail!("{}: no windows", path.display());
    }
    Ok(out)
}

pub fn run_observe(args: &ObserveArgs) -> Result<()> {
    let input = read_series(&args.input, &args.columns)?;
    let windows = match &args.windows {
        Some(p) => Windows::List(read_windows(p)?),
        None => Windows::nightly(args.hours_per_night, args.night_start_days),
    };
    let run = ObservingRun {
        windows,
        drop_fraction: args.drop_fraction,
        noise_mag: args.noise_mag,
        seed: args.seed,
    };
    let observed = run
        .apply(&input.series)
        .with_context(|| format!("observing {}", args.input.display()))?;
    // Without noise and without input errors there is no error column to write.
    let text = match observed.mag_err() {
        Some(err) => {
            let rows =
                (0..observed.len()).map(|k| vec![observed.t_days()[k], observed.mag()[k], err[k]]);
            csv_text(&["time_days", "mag", "mag_err"], rows)
        }
        None => {
            let rows = (0..observed.len()).map(|k| vec![observed.t_days()[k], observed.mag()[k]]);
            csv_text(&["time_days", "mag"], rows)
        }
    };
    write_atomic(&args.out, text.as_bytes())?;
    eprintln!(
        "kept {} of {} points (seed {}); wrote {}",
        observed.len(),
        input.series.len(),
        args.seed,
        args.out.display()
    );
    Ok(())
}

//! `tumble analyze`: a real (or simulated) lightcurve, ALCDEF or CSV, through
//! [`tumble::analysis::study`] (the seed spectrum, the one- and two-period Fourier fits, the
//! spectra on the adopted zero points and the physical readings); this shell reads the flags and
//! the file and writes `summary.json` (the library's [`Summary`](tumble::analysis::Summary)),
//! with the tables, plots and `report.html` of [`crate::analyze_report`].

use std::fs;
use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use clap::{Args, ValueEnum};
use tumble::alcdef::{self, CombineOptions, ZeroPoint};
use tumble::analysis::{AnalysisOptions, Published, Report, Source};
use tumble::fitting::{FitData, SearchOptions};
use tumble::interpretation::{AxisRatioRange, InterpretOptions};
use tumble::timeseries::TimeSeries;

use crate::analyze_report::{print_summary, write_outputs};
use crate::csvio::{CsvColumns, read_series_with};
use crate::output::{Staging, check_out};
use crate::progress_bar::Bar;

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum InputFormat {
    /// ALCDEF if the file has a STARTMETADATA line, else CSV.
    Auto,
    Alcdef,
    Csv,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ZeroPointArg {
    /// Fixed for blocks on a standard system (DIFFERMAGS=FALSE, STANDARD=TRANSFORMED), fitted
    /// for the others (differential, INTERNAL or NONE).
    Auto,
    /// Fit a zero point for every block.
    Fit,
    /// Take every block's magnitudes as they are.
    Fixed,
}

#[derive(Args)]
pub struct AnalyzeArgs {
    /// Lightcurve: an ALCDEF file (one or more blocks) or a CSV with a header.
    pub input: PathBuf,
    /// Output folder.
    #[arg(long)]
    pub out: PathBuf,
    /// Print the machine-readable summary (also written to OUT/summary.json) on stdout.
    #[arg(long)]
    pub json: bool,
    #[arg(long, value_enum, default_value_t = InputFormat::Auto)]
    pub format: InputFormat,
    /// Per-block zero points (ALCDEF blocks, or CSV blocks from --block-col; auto fits those of a CSV).
    #[arg(long, value_enum, default_value_t = ZeroPointArg::Auto)]
    pub zero_point: ZeroPointArg,
    /// ALCDEF: keep observer-frame times (do not add LTCDAYS to uncorrected blocks).
    #[arg(long)]
    pub no_light_time: bool,
    /// Highest order of the two-period Fourier series.
    #[arg(long, default_value_t = 4)]
    pub order: usize,
    /// Highest frequency searched and shown in the spectra, cycles/hour (default: the data's
    /// pseudo-Nyquist frequency, half the inverse of the typical spacing within a block).
    #[arg(long)]
    pub fmax_per_hour: Option<f64>,
    /// Lowest base frequency, cycles/hour (default: half a cycle over the span, or a third of a
    /// cycle over the longest block when zero points are fitted).
    #[arg(long)]
    pub fmin_per_hour: Option<f64>,
    /// Number of periodogram peaks that seed the search.
    #[arg(long, default_value_t = tumble::batch::FULL_SEED_PEAKS)]
    pub seed_peaks: usize,
    /// Further base frequencies to try, cycles/hour (comma-separated).
    #[arg(long, value_delimiter = ',')]
    pub seed_per_hour: Vec<f64>,
    /// Also scan the whole (f1, f2) plane up to --global-fmax-per-hour (default: the highest seed
    /// base) and refine its best local minima.
    #[arg(long)]
    pub global_scan: bool,
    /// Upper end of the global scan, cycles/hour.
    #[arg(long)]
    pub global_fmax_per_hour: Option<f64>,
    /// Two-period candidates listed.
    #[arg(long, default_value_t = 10)]
    pub candidates: usize,
    /// Range of the intermediate-to-long axis ratio b/a assumed for the readings: LO,HI.
    #[arg(long, value_delimiter = ',', default_values_t = [0.1, 1.0])]
    pub b_over_a: Vec<f64>,
    /// Range of the short-to-long axis ratio c/a: LO,HI.
    #[arg(long, value_delimiter = ',', default_values_t = [0.1, 1.0])]
    pub c_over_a: Vec<f64>,
    /// A nominal shape (semi-axes, km, any order) at which admissible readings are solved.
    #[arg(long, value_delimiter = ',')]
    pub semi_axes_km: Option<Vec<f64>>,
    /// A published single period to compare with, hours (reported in summary.json and the report).
    #[arg(long)]
    pub published_period_hours: Option<f64>,
    /// A published pair of base frequencies to compare with, cycles/hour: F1,F2.
    #[arg(long, value_delimiter = ',')]
    pub published_per_hour: Option<Vec<f64>>,
    /// CSV: a column naming each row's block (night, telescope, source); each block gets its own
    /// zero point unless `--zero-point fixed`.
    #[arg(long)]
    pub block_col: Option<String>,
    #[command(flatten)]
    pub columns: CsvColumns,
}

/// The series and where it came from (its columns in time order kept for `invert`).
pub(crate) struct Loaded {
    pub(crate) series: TimeSeries,
    pub(crate) source: Source,
    pub(crate) t_days: Vec<f64>,
    pub(crate) mag: Vec<f64>,
    pub(crate) err: Option<Vec<f64>>,
    pub(crate) block: Vec<usize>,
    pub(crate) fit_offset: Vec<bool>,
    pub(crate) time_scale: String,
}

/// Whether the input is read as ALCDEF (by `--format`, or by its content).
pub(crate) fn input_is_alcdef(args: &AnalyzeArgs) -> Result<bool> {
    Ok(match args.format {
        InputFormat::Alcdef => true,
        InputFormat::Csv => false,
        InputFormat::Auto => alcdef::looks_like_alcdef(
            &fs::read(&args.input)
                .with_context(|| format!("cannot read {}", args.input.display()))?,
        ),
    })
}

/// The series (ALCDEF blocks combined, or CSV rows with their blocks) and its source.
fn load(args: &AnalyzeArgs) -> Result<Loaded> {
    let name = args.input.display().to_string();
    let (series, source) = if input_is_alcdef(args)? {
        let bytes = fs::read(&args.input).with_context(|| format!("cannot read {name}"))?;
        let at = |e: alcdef::AlcdefError| anyhow::anyhow!("{name}:{}: {}", e.line, e.message);
        let file = alcdef::parse_bytes(&bytes).map_err(at)?;
        let opts = CombineOptions {
            zero_point: match args.zero_point {
                ZeroPointArg::Auto => ZeroPoint::Auto,
                ZeroPointArg::Fit => ZeroPoint::Fit,
                ZeroPointArg::Fixed => ZeroPoint::Fixed,
            },
            light_time: !args.no_light_time,
            ..CombineOptions::default()
        };
        let c = alcdef::combine(&file, &opts).map_err(at)?;
        (c.to_series()?, Source::from_alcdef(&name, &file, &c))
    } else {
        let mut opts = args.columns.options();
        opts.block_col.clone_from(&args.block_col);
        opts.blocks_zero_point_fitted = args.zero_point != ZeroPointArg::Fixed;
        let read = read_series_with(&args.input, &opts)?;
        let source = Source::from_csv(&name, &read);
        (read.series, source)
    };
    Ok(Loaded {
        t_days: series.t_days().to_vec(),
        mag: series.mag().to_vec(),
        err: series.mag_err().map(<[f64]>::to_vec),
        block: (series.blocks()).map_or_else(|| vec![0; series.len()], <[usize]>::to_vec),
        fit_offset: series.zero_point_fitted().to_vec(),
        time_scale: source.time_scale.clone(),
        series,
        source,
    })
}

/// The series, its fit data and the analysis options, every flag checked before any work.
pub(crate) struct Prepared {
    pub loaded: Loaded,
    pub data: FitData,
    pub options: AnalysisOptions,
}

/// Check the flags, load the series and build the analysis options (shared with `invert`).
pub(crate) fn prepare(args: &AnalyzeArgs) -> Result<Prepared> {
    check_out(&args.out)?;
    if let Some(f) = args.fmax_per_hour
        && !(f.is_finite() && f > 0.0)
    {
        bail!("--fmax-per-hour must be positive, got {f}");
    }
    for (name, v) in [
        ("--b-over-a", &args.b_over_a),
        ("--c-over-a", &args.c_over_a),
    ] {
        if v.len() != 2 {
            bail!("{name} takes two numbers LO,HI, got {v:?}");
        }
    }
    if let Some(v) = &args.semi_axes_km
        && v.len() != 3
    {
        bail!("--semi-axes-km takes three numbers A,B,C, got {v:?}");
    }
    if let Some(v) = &args.published_per_hour
        && (v.len() != 2 || v.iter().any(|f| !(f.is_finite() && *f > 0.0)))
    {
        bail!("--published-per-hour takes two positive frequencies F1,F2, got {v:?}");
    }
    if let Some(p) = args.published_period_hours
        && !(p.is_finite() && p > 0.0)
    {
        bail!("--published-period-hours must be positive, got {p}");
    }
    let loaded = load(args)?;
    // The reader's warnings (file:line: message) and notes reach the terminal as well as
    // summary.json.
    for n in &loaded.source.notes {
        eprintln!("note: {n}");
    }
    let data = FitData::from_series(&loaded.series)?;
    let per_day = |f: f64| 24.0 * f;
    let search = SearchOptions {
        order: args.order,
        fmax_cpd: args.fmax_per_hour.map(per_day),
        fmin_cpd: args.fmin_per_hour.map(per_day),
        seed_peaks: args.seed_peaks,
        extra_seeds_cpd: args.seed_per_hour.iter().copied().map(per_day).collect(),
        max_candidates: args.candidates,
        global_scan: args.global_scan,
        global_fmax_cpd: args.global_fmax_per_hour.map(per_day),
        ..SearchOptions::default()
    };
    let options = AnalysisOptions {
        search,
        interpret: InterpretOptions {
            axis_ratios: AxisRatioRange {
                b_over_a: [args.b_over_a[0], args.b_over_a[1]],
                c_over_a: [args.c_over_a[0], args.c_over_a[1]],
            },
            nominal_semi_axes_km: args.semi_axes_km.as_ref().map(|v| [v[0], v[1], v[2]]),
            ..InterpretOptions::default()
        },
        ..AnalysisOptions::default()
    };
    // The options are checked before any work (an invalid range fails here, not after the fit).
    options.validate()?;
    Ok(Prepared {
        loaded,
        data,
        options,
    })
}

pub fn run_analyze(args: &AnalyzeArgs) -> Result<()> {
    let Prepared {
        loaded,
        data,
        options,
    } = prepare(args)?;
    let bar = Bar::new("two-period search");
    let report: Report = tumble::analysis::analyze(&data, &options, &bar)?;
    bar.finish();
    for n in &report.notes {
        eprintln!("note: {n}");
    }
    let published = Published {
        period_hours: args.published_period_hours,
        pair_per_hour: args.published_per_hour.as_ref().map(|v| [v[0], v[1]]),
    };
    let clean_bar = Bar::new("CLEAN");
    let study = tumble::analysis::summarize(
        &loaded.series,
        data,
        report,
        &loaded.source,
        &options,
        &published,
        &clean_bar,
    )?;
    clean_bar.finish();

    let stage = Staging::begin(&args.out)?;
    let out = |name: &str| stage.join(name);
    let text = write_outputs(&loaded, &study, &out)?;
    stage.commit()?;
    if args.json {
        outln!("{text}");
    } else {
        print_summary(&study.report.fit, &study.report);
        outln!(
            "wrote {} (report.html, summary.json, plots and tables)",
            args.out.display()
        );
    }
    Ok(())
}

//! `tumble analyze`: a real (or simulated) lightcurve, ALCDEF or CSV, through the seed spectrum,
//! the one- and two-period Fourier fits, the spectra (dirty and CLEAN) and the physical readings
//! of the two base frequencies; tables, plots and `report.html`.

use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::{Args, ValueEnum};
use serde_json::{Value, json};
use tumble::alcdef::{self, CombineOptions, ZeroPoint};
use tumble::analysis::{AnalysisOptions, RankedReading, Report};
use tumble::fitting::{Analysis, Fit, FitData, SearchOptions};
use tumble::interpretation::{AxisRatioRange, BasisReading, InterpretOptions, interpret_bases};
use tumble::spectra::{
    CleanOptions, FreqGrid, PeakOptions, SumMethod, clean, find_peaks, spectral_window,
};
use tumble::timeseries::TimeSeries;

use crate::csvio::{CsvColumns, csv_text, read_series, write_atomic};
use crate::html::escape;
use crate::output::{Staging, check_out};
use crate::plot::{self, Panel, Series};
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
    #[arg(long, default_value_t = 6)]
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

/// The series and where it came from.
pub(crate) struct Loaded {
    pub(crate) t_days: Vec<f64>,
    pub(crate) mag: Vec<f64>,
    pub(crate) err: Option<Vec<f64>>,
    pub(crate) block: Vec<usize>,
    pub(crate) fit_offset: Vec<bool>,
    pub(crate) time_scale: String,
    pub(crate) notes: Vec<String>,
    pub(crate) blocks_json: Value,
}

fn is_alcdef(path: &Path) -> Result<bool> {
    let bytes = fs::read(path).with_context(|| format!("cannot read {}", path.display()))?;
    let head = String::from_utf8_lossy(&bytes[..bytes.len().min(64 * 1024)]);
    Ok(head
        .lines()
        .take(200)
        .any(|l| l.trim().eq_ignore_ascii_case("STARTMETADATA")))
}

/// Whether the input is read as ALCDEF (by `--format`, or by its content).
pub(crate) fn input_is_alcdef(args: &AnalyzeArgs) -> Result<bool> {
    Ok(match args.format {
        InputFormat::Alcdef => true,
        InputFormat::Csv => false,
        InputFormat::Auto => is_alcdef(&args.input)?,
    })
}

fn load(args: &AnalyzeArgs) -> Result<Loaded> {
    let alcdef_input = input_is_alcdef(args)?;
    if alcdef_input {
        let bytes = fs::read(&args.input)
            .with_context(|| format!("cannot read {}", args.input.display()))?;
        let file = alcdef::parse_bytes(&bytes)
            .map_err(|e| anyhow::anyhow!("{}:{}: {}", args.input.display(), e.line, e.message))?;
        let mut notes: Vec<String> = file
            .warnings
            .iter()
            .map(|w| format!("{}:{}: {}", args.input.display(), w.line, w.message))
            .collect();
        let opts = CombineOptions {
            zero_point: match args.zero_point {
                ZeroPointArg::Auto => ZeroPoint::Auto,
                ZeroPointArg::Fit => ZeroPoint::Fit,
                ZeroPointArg::Fixed => ZeroPoint::Fixed,
            },
            light_time: !args.no_light_time,
            ..CombineOptions::default()
        };
        let c = alcdef::combine(&file, &opts)
            .map_err(|e| anyhow::anyhow!("{}:{}: {}", args.input.display(), e.line, e.message))?;
        notes.extend(c.notes.iter().cloned());
        let fit_offset: Vec<bool> = c.blocks.iter().map(|b| b.fit_offset).collect();
        let blocks_json = serde_json::to_value(&c.blocks)?;
        Ok(Loaded {
            t_days: c.t_jd.clone(),
            mag: c.mag.clone(),
            err: c.mag_err.clone(),
            block: c.block.clone(),
            fit_offset,
            time_scale: "JD".into(),
            notes,
            blocks_json,
        })
    } else {
        let read = read_series(&args.input, &args.columns)?;
        let mut notes = Vec::new();
        if read.skipped_rows > 0 {
            notes.push(format!("skipped {} invalid rows", read.skipped_rows));
        }
        if read.was_unsorted {
            notes.push("the file is not in time order; sorted".into());
        }
        let s = &read.series;
        let (block, names) = match &args.block_col {
            Some(name) => csv_blocks(&args.input, &read, name)?,
            None => (vec![0; s.len()], vec![String::from("all")]),
        };
        let fit = args.block_col.is_some() && args.zero_point != ZeroPointArg::Fixed;
        let counts: Vec<usize> = (0..names.len())
            .map(|g| block.iter().filter(|&&b| b == g).count())
            .collect();
        Ok(Loaded {
            t_days: s.t_days().to_vec(),
            mag: s.mag().to_vec(),
            err: s.mag_err().map(<[f64]>::to_vec),
            block,
            fit_offset: vec![fit; names.len()],
            time_scale: read.time_format.to_string(),
            notes,
            blocks_json: json!(
                names
                    .iter()
                    .enumerate()
                    .map(|(i, n)| json!({"index": i, "name": n, "n_points": counts[i], "fit_offset": fit}))
                    .collect::<Vec<_>>()
            ),
        })
    }
}

/// The block of each (time-sorted) point of a CSV from its `name` column: blocks numbered in
/// order of first appearance in the file.
fn csv_blocks(
    path: &Path,
    read: &crate::csvio::ReadSeries,
    name: &str,
) -> Result<(Vec<usize>, Vec<String>)> {
    let norm = |s: &str| s.trim().to_ascii_lowercase();
    let col = read
        .headers
        .iter()
        .position(|h| norm(h) == norm(name))
        .ok_or_else(|| {
            anyhow::anyhow!(
                "{}:{}: no column named {name:?} for --block-col (columns: {})",
                path.display(),
                read.header_line,
                read.headers.join(", ")
            )
        })?;
    let text =
        fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    let text = text.strip_prefix('\u{feff}').unwrap_or(&text);
    let lines: Vec<&str> = text.lines().collect();
    let mut names: Vec<String> = Vec::new();
    let mut by_input = Vec::with_capacity(read.kept_lines.len());
    for &lineno in &read.kept_lines {
        let fields = crate::csvio::split_csv_line(lines.get(lineno - 1).copied().unwrap_or(""));
        let label = fields.get(col).cloned().unwrap_or_default();
        if label.is_empty() {
            bail!(
                "{}:{lineno}: column {:?} (block) is empty",
                path.display(),
                read.headers[col]
            );
        }
        let g = match names.iter().position(|n| *n == label) {
            Some(g) => g,
            None => {
                names.push(label);
                names.len() - 1
            }
        };
        by_input.push(g);
    }
    let block = read
        .series
        .input_order()
        .iter()
        .map(|&i| by_input[i])
        .collect();
    Ok((block, names))
}

fn per_hour(f_cpd: f64) -> f64 {
    f_cpd / 24.0
}

fn fit_json(fit: &Fit, best_bic: f64) -> Value {
    let mut v = json!({
        "order": fit.order,
        "bic": fit.bic,
        "delta_bic": fit.bic - best_bic,
        "chi2": fit.chi2,
        "reduced_chi2": fit.reduced_chi2,
        "rms_residual_mag": fit.rms_residual_mag,
        "n_parameters": fit.n_parameters,
        "red_noise_beta": fit.red_noise_beta,
    });
    if fit.is_two_period() {
        v["f1_per_hour"] = json!(per_hour(fit.freqs_cpd[0]));
        v["f2_per_hour"] = json!(per_hour(fit.freqs_cpd[1]));
        v["f1_sigma_per_hour"] = json!(per_hour(fit.sigma_freqs_cpd[0]));
        v["f2_sigma_per_hour"] = json!(per_hour(fit.sigma_freqs_cpd[1]));
        v["p1_hours"] = json!(24.0 * fit.period_days(0));
        v["p2_hours"] = json!(24.0 * fit.period_days(1));
    } else {
        v["period_hours"] = json!(24.0 * fit.period_days(0));
        v["period_sigma_hours"] =
            json!(24.0 * fit.sigma_freqs_cpd[0] / (fit.freqs_cpd[0] * fit.freqs_cpd[0]));
        v["f_per_hour"] = json!(per_hour(fit.freqs_cpd[0]));
    }
    v
}

fn terms_json(fit: &Fit) -> Value {
    json!(
        fit.terms
            .iter()
            .map(|t| json!({
                "j": t.term.j, "k": t.term.k,
                "freq_per_hour": per_hour(t.freq_cpd.abs()),
                "amplitude_mag": t.amplitude_mag,
                "sigma_amplitude_mag": t.sigma_amplitude_mag,
                "snr": t.snr,
                "significant": t.significant,
            }))
            .collect::<Vec<_>>()
    )
}

/// The readings of a two-period fit's lattice ([`interpret_bases`]).
fn readings_of_lattice(
    two: &Fit,
    fmin_cpd: f64,
    axis_ratios: AxisRatioRange,
    nominal: Option<[f64; 3]>,
) -> Result<Vec<BasisReading>> {
    let terms: Vec<(i32, i32)> = two.significant_terms().iter().map(|t| (t.j, t.k)).collect();
    let opts = InterpretOptions {
        axis_ratios,
        nominal_semi_axes_km: nominal,
        ..InterpretOptions::default()
    };
    Ok(interpret_bases(
        two.freqs_cpd[0],
        two.freqs_cpd[1],
        &terms,
        fmin_cpd,
        &opts,
    )?)
}

fn reading_json(r: &BasisReading) -> Value {
    let mut v = serde_json::to_value(r).unwrap_or(Value::Null);
    if let Some(o) = v.as_object_mut() {
        o.remove("g1_cpd");
        o.remove("g2_cpd");
        o.insert("g1_per_hour".into(), json!(per_hour(r.g1_cpd)));
        o.insert("g2_per_hour".into(), json!(per_hour(r.g2_cpd)));
    }
    v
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
    for n in &loaded.notes {
        eprintln!("note: {n}");
    }
    let fit_data = FitData::new(&loaded.t_days, &loaded.mag, loaded.err.as_deref())?
        .with_groups(&loaded.block, &loaded.fit_offset)?;
    let opts = SearchOptions {
        order: args.order,
        fmax_cpd: args.fmax_per_hour.map(|f| 24.0 * f),
        fmin_cpd: args.fmin_per_hour.map(|f| 24.0 * f),
        seed_peaks: args.seed_peaks,
        extra_seeds_cpd: args.seed_per_hour.iter().map(|f| 24.0 * f).collect(),
        max_candidates: args.candidates,
        global_scan: args.global_scan,
        global_fmax_cpd: args.global_fmax_per_hour.map(|f| 24.0 * f),
        ..SearchOptions::default()
    };
    let axis_ratios = AxisRatioRange {
        b_over_a: [args.b_over_a[0], args.b_over_a[1]],
        c_over_a: [args.c_over_a[0], args.c_over_a[1]],
    };
    let nominal = args.semi_axes_km.as_ref().map(|v| [v[0], v[1], v[2]]);
    let analysis_opts = AnalysisOptions {
        search: opts,
        interpret: InterpretOptions {
            axis_ratios,
            nominal_semi_axes_km: nominal,
            ..InterpretOptions::default()
        },
        ..AnalysisOptions::default()
    };
    // The options are checked before any work (an invalid range fails here, not after the fit).
    analysis_opts.validate()?;
    Ok(Prepared {
        loaded,
        data: fit_data,
        options: analysis_opts,
    })
}

pub fn run_analyze(args: &AnalyzeArgs) -> Result<()> {
    let Prepared {
        loaded,
        data: fit_data,
        options: analysis_opts,
    } = prepare(args)?;
    let axis_ratios = analysis_opts.interpret.axis_ratios;
    let nominal = analysis_opts.interpret.nominal_semi_axes_km;
    let bar = Bar::new("two-period search");
    let report: Report = tumble::analysis::analyze(&fit_data, &analysis_opts, &bar)?;
    bar.finish();
    for n in &report.notes {
        eprintln!("note: {n}");
    }
    let analysis = &report.fit;
    let adopted = analysis.two.as_ref().unwrap_or(&analysis.single);

    // Interpretations of the best two-period fit.
    let readings: Vec<BasisReading> = match &analysis.two {
        Some(two) => readings_of_lattice(two, analysis.fmin_cpd, axis_ratios, nominal)?,
        None => Vec::new(),
    };

    // Spectra of the data on the adopted zero points.
    let t0 = fit_data
        .t_days()
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min);
    let corrected = adopted.corrected_mag(&fit_data);
    let t_rel: Vec<f64> = fit_data.t_days().iter().map(|t| t - t0).collect();
    let series = TimeSeries::new(t_rel.clone(), corrected.clone(), loaded.err.clone())?;
    let fmax_cpd = analysis.fmax_cpd;
    let clean_bar = Bar::new("CLEAN");
    let cl = clean(
        &series,
        &CleanOptions {
            fmax_cpd,
            ..CleanOptions::default()
        },
        &clean_bar,
    )?;
    clean_bar.finish();
    let wgrid = FreqGrid::new(0.0, cl.grid.df_cpd, cl.grid.n)?;
    let window = spectral_window(&series, &wgrid, SumMethod::Direct)?.power();
    let peaks = find_peaks(
        &cl.grid,
        &cl.dirty_power,
        Some((&wgrid, &window)),
        &PeakOptions::for_span(series.span_days()),
    )?;

    let stage = Staging::begin(&args.out)?;
    let out = |name: &str| stage.join(name);
    write_outputs(&loaded, &fit_data, analysis, &readings, &cl, t0, &out)?;

    let best_two_bic = analysis.candidates.first().map_or(f64::NAN, |c| c.rank_bic);
    let single_best_bic = analysis.single.bic;
    let mut summary = json!({
        "input": args.input.display().to_string(),
        "time_scale": loaded.time_scale,
        "n_points": fit_data.len(),
        "span_days": fit_data.span_days(),
        "blocks": loaded.blocks_json,
        "notes": loaded.notes.iter().chain(&report.notes).collect::<Vec<_>>(),
        "single_period_hours": 24.0 * analysis.single.period_days(0),
        "single_period_sigma_hours": 24.0 * analysis.single.sigma_freqs_cpd[0]
            / (analysis.single.freqs_cpd[0] * analysis.single.freqs_cpd[0]),
        "single_period_doubled_from_monomodal": analysis.single_monomodal.is_some(),
        "single": fit_json(&analysis.single, single_best_bic),
        "single_candidates": analysis.single_candidates.iter().map(|f| fit_json(f, single_best_bic)).collect::<Vec<_>>(),
        "single_period_rejected": report.single_period_rejected,
        "verdict": report.verdict,
        "two_period_preferred_by_bic": analysis.single_period_rejected,
        "trend_delta_bic": report.trend_delta_bic,
        "delta_bic_single_minus_two": analysis.delta_bic,
        "bic_threshold": tumble::tolerances::FIT_BIC_STRONG_EVIDENCE,
        "fmin_per_hour": per_hour(analysis.fmin_cpd),
        "seed_bases_per_hour": analysis.bases_cpd.iter().map(|f| per_hour(*f)).collect::<Vec<_>>(),
        "pairs_scanned": analysis.pairs_scanned,
        "global_scan_evaluations": analysis.global_evaluations,
        "candidates": analysis.candidates.iter().enumerate().map(|(i, c)| {
            let mut v = fit_json(&c.fit, best_two_bic);
            // Ranked (and compared) by the BIC at the best order.
            v["delta_bic"] = json!(c.rank_bic - best_two_bic);
            v["rank"] = json!(i + 1);
            v["rank_bic"] = json!(c.rank_bic);
            v["best_order"] = json!(c.best_order);
            v["seed_per_hour"] = json!([per_hour(c.seed_cpd[0]), per_hour(c.seed_cpd[1])]);
            v
        }).collect::<Vec<_>>(),
        "interpretations": readings.iter().map(reading_json).collect::<Vec<_>>(),
        "readings_ranked": report.readings_ranked.iter().map(ranked_json).collect::<Vec<_>>(),
        "indistinguishable_readings": report.indistinguishable_readings,
        "lattice": report.lattice.as_ref().map(|l| json!({
            "basis_fit_coordinates": l.basis,
            "g1_per_hour": per_hour(l.g_cpd[0]),
            "g2_per_hour": per_hour(l.g_cpd[1]),
            "index": l.index,
            "terms": l.terms.iter().map(|(c, a)| json!({"j": c[0], "k": c[1], "amplitude_mag": a})).collect::<Vec<_>>(),
        })),
        "lines": analysis.lines.iter().map(|l| json!({
            "freq_per_hour": per_hour(l.freq_cpd),
            "amplitude_mag": l.amplitude_mag,
            "sigma_freq_per_hour": per_hour(l.sigma_freq_cpd),
            "snr": l.snr,
        })).collect::<Vec<_>>(),
        "spectrum_peaks_per_hour": peaks.iter().map(|p| {
            let mut v = json!({"freq_per_hour": per_hour(p.freq_cpd), "period_hours": 24.0 / p.freq_cpd, "snr": p.snr, "power": p.power});
            if let Some(a) = &p.alias_of {
                v["alias_of_per_hour"] = json!(per_hour(a.parent_freq_cpd));
                v["alias_kind"] = serde_json::to_value(a.kind).unwrap_or_default();
            }
            v
        }).collect::<Vec<_>>(),
    });
    if let Some(two) = &analysis.two {
        summary["f1_per_hour"] = json!(per_hour(two.freqs_cpd[0]));
        summary["f2_per_hour"] = json!(per_hour(two.freqs_cpd[1]));
        summary["f1_sigma_per_hour"] = json!(per_hour(two.sigma_freqs_cpd[0]));
        summary["f2_sigma_per_hour"] = json!(per_hour(two.sigma_freqs_cpd[1]));
        summary["two"] = fit_json(two, two.bic);
        summary["two_terms"] = terms_json(two);
    }
    // Readings of every candidate the data do not distinguish from the best.
    let mut competing = Vec::new();
    for (i, c) in analysis.candidates.iter().enumerate() {
        if c.rank_bic - best_two_bic >= tumble::tolerances::FIT_BIC_STRONG_EVIDENCE {
            break;
        }
        let r = readings_of_lattice(&c.fit, analysis.fmin_cpd, axis_ratios, nominal)?;
        competing.push(json!({
            "rank": i + 1,
            "f1_per_hour": per_hour(c.fit.freqs_cpd[0]),
            "f2_per_hour": per_hour(c.fit.freqs_cpd[1]),
            "delta_bic": c.rank_bic - best_two_bic,
            "admissible_readings": r.iter().filter(|r| r.reading.admissible).map(|r| {
                json!({"basis": r.basis, "description": r.reading.description,
                       "forbidden_terms": r.reading.forbidden_terms.len(),
                       "admissible_fraction": r.reading.admissible_fraction})
            }).collect::<Vec<_>>(),
        }));
    }
    summary["competing_candidates_readings"] = json!(competing);
    if let Some(published) = published_comparison(args, &fit_data, analysis)? {
        summary["published"] = published;
    }
    write_atomic(
        &out("peaks.json"),
        serde_json::to_string_pretty(&summary["spectrum_peaks_per_hour"])?.as_bytes(),
    )?;
    let text = serde_json::to_string_pretty(&summary)?;
    write_atomic(&out("summary.json"), text.as_bytes())?;
    let html = report_html(
        args, &loaded, &fit_data, analysis, &readings, &peaks, &summary,
    );
    write_atomic(&out("report.html"), html.as_bytes())?;
    stage.commit()?;
    if args.json {
        outln!("{text}");
    } else {
        print_summary(analysis, &report);
        outln!(
            "wrote {} (report.html, summary.json, plots and tables)",
            args.out.display()
        );
    }
    Ok(())
}

/// How close the analysis comes to published values, and how the model rates them: the fit held
/// at the published frequencies (same order as the best fit) and its BIC against the best.
fn published_comparison(args: &AnalyzeArgs, data: &FitData, a: &Analysis) -> Result<Option<Value>> {
    let mut out = serde_json::Map::new();
    if let Some(p_h) = args.published_period_hours {
        let s = &a.single;
        let p = 24.0 * s.period_days(0);
        let sp = 24.0 * s.sigma_freqs_cpd[0] / (s.freqs_cpd[0] * s.freqs_cpd[0]);
        let held = tumble::fitting::fit(data, &[24.0 / p_h], s.order, false)?;
        out.insert(
            "single".into(),
            json!({
                "published_period_hours": p_h,
                "fitted_period_hours": p,
                "difference_hours": p - p_h,
                "difference_percent": 100.0 * (p / p_h - 1.0),
                "difference_sigmas": (p - p_h) / sp,
                "bic_at_published_minus_best": held.bic - s.bic,
            }),
        );
    }
    if let Some(v) = &args.published_per_hour {
        let (g1, g2) = (v[0].min(v[1]), v[0].max(v[1]));
        let nearest = a
            .candidates
            .iter()
            .enumerate()
            .map(|(i, c)| {
                let d1 = per_hour(c.fit.freqs_cpd[0]) - g1;
                let d2 = per_hour(c.fit.freqs_cpd[1]) - g2;
                (i, c, d1, d2)
            })
            .min_by(|x, y| {
                x.2.abs()
                    .max(x.3.abs())
                    .total_cmp(&y.2.abs().max(y.3.abs()))
            });
        let best_bic = a.candidates.first().map_or(f64::NAN, |c| c.rank_bic);
        let order = a.two.as_ref().map_or(args.order, |t| t.order);
        let held = tumble::fitting::fit(data, &[24.0 * g1, 24.0 * g2], order, false).ok();
        let mut v = json!({
            "published_f1_per_hour": g1,
            "published_f2_per_hour": g2,
            "bic_at_published_minus_best_two": held.map(|h| h.bic - a.two.as_ref().map_or(f64::NAN, |t| t.bic)),
        });
        if let Some((i, c, d1, d2)) = nearest {
            v["nearest_candidate"] = json!({
                "rank": i + 1,
                "f1_per_hour": per_hour(c.fit.freqs_cpd[0]),
                "f2_per_hour": per_hour(c.fit.freqs_cpd[1]),
                "f1_minus_published_per_hour": d1,
                "f2_minus_published_per_hour": d2,
                "f1_difference_sigmas": d1 / per_hour(c.fit.sigma_freqs_cpd[0]),
                "f2_difference_sigmas": d2 / per_hour(c.fit.sigma_freqs_cpd[1]),
                "delta_bic": c.rank_bic - best_bic,
            });
        }
        out.insert("pair".into(), v);
    }
    Ok((!out.is_empty()).then_some(Value::Object(out)))
}

fn print_summary(a: &Analysis, report: &Report) {
    outln!(
        "best single period: {:.5} h (order {}, BIC {:.1})",
        24.0 * a.single.period_days(0),
        a.single.order,
        a.single.bic
    );
    match &a.two {
        Some(two) => {
            outln!(
                "best two-period fit: f1 = {:.5} +- {:.5} /h, f2 = {:.5} +- {:.5} /h (order {}, BIC {:.1})",
                per_hour(two.freqs_cpd[0]),
                per_hour(two.sigma_freqs_cpd[0]),
                per_hour(two.freqs_cpd[1]),
                per_hour(two.sigma_freqs_cpd[1]),
                two.order,
                two.bic
            );
            outln!(
                "BIC(single) - BIC(two) = {:.1}: single period {}",
                a.delta_bic.unwrap_or(f64::NAN),
                if a.single_period_rejected {
                    "rejected"
                } else {
                    "not rejected (no second period needed)"
                }
            );
        }
        None => outln!("no two-period fit could be made"),
    }
    if report.verdict == tumble::analysis::Verdict::CannotAnswer {
        outln!("verdict: the data cannot answer (see the notes)");
    }
    if report.single_period_rejected {
        for r in report.readings_ranked.iter().filter(|r| r.refined).take(3) {
            outln!(
                "reading {} (misfit {:.1}): {}",
                r.rank,
                r.score,
                r.reading.description
            );
        }
        if report.indistinguishable_readings > 1 {
            outln!(
                "{} readings are within {} of the best misfit: the data do not tell them apart",
                report.indistinguishable_readings,
                tumble::analysis::INDISTINGUISHABLE_DCHI2
            );
        }
    }
}

fn ranked_json(r: &RankedReading) -> Value {
    let mut v = serde_json::to_value(r).unwrap_or(Value::Null);
    if let Some(o) = v.as_object_mut() {
        o.remove("g1_cpd");
        o.remove("g2_cpd");
        o.insert("g1_per_hour".into(), json!(per_hour(r.g1_cpd)));
        o.insert("g2_per_hour".into(), json!(per_hour(r.g2_cpd)));
    }
    v
}

fn write_outputs(
    loaded: &Loaded,
    data: &FitData,
    a: &Analysis,
    readings: &[BasisReading],
    cl: &tumble::spectra::CleanResult,
    t0: f64,
    out: &dyn Fn(&str) -> PathBuf,
) -> Result<()> {
    let adopted = a.two.as_ref().unwrap_or(&a.single);
    let t = data.t_days();
    let mag = data.mag();
    let corrected = adopted.corrected_mag(data);
    let model: Vec<f64> = t.iter().map(|&t| adopted.model_mag(t)).collect();
    let resid_two = adopted.residuals_mag(data);
    let resid_single = a.single.residuals_mag(data);
    let err = loaded
        .err
        .clone()
        .unwrap_or_else(|| vec![f64::NAN; t.len()]);
    let rows = (0..t.len()).map(|n| {
        vec![
            t[n],
            mag[n],
            err[n],
            data.groups()[n] as f64,
            corrected[n],
            model[n],
            resid_two[n],
            resid_single[n],
        ]
    });
    write_atomic(
        &out("data_fit.csv"),
        csv_text(
            &[
                "time_days",
                "mag",
                "mag_err",
                "block",
                "mag_on_reference_zero_point",
                "model_mag",
                "residual_mag",
                "residual_single_mag",
            ],
            rows,
        )
        .as_bytes(),
    )?;
    let rows = (0..cl.grid.n).map(|k| {
        vec![
            per_hour(cl.grid.freq_cpd(k)),
            cl.dirty_power[k],
            cl.clean_power[k],
            cl.residual_power[k],
        ]
    });
    write_atomic(
        &out("spectrum.csv"),
        csv_text(
            &[
                "freq_per_hour",
                "dirty_power",
                "clean_power",
                "residual_power",
            ],
            rows,
        )
        .as_bytes(),
    )?;
    let pg = &a.periodogram;
    write_atomic(
        &out("periodogram.csv"),
        csv_text(
            &["freq_per_hour", "lomb_scargle_power"],
            (0..pg.grid.n).map(|k| vec![per_hour(pg.grid.freq_cpd(k)), pg.power[k]]),
        )
        .as_bytes(),
    )?;
    let best_bic = a.candidates.first().map_or(f64::NAN, |c| c.rank_bic);
    write_atomic(
        &out("candidates.csv"),
        csv_text(
            &[
                "rank",
                "f1_per_hour",
                "f1_sigma_per_hour",
                "f2_per_hour",
                "f2_sigma_per_hour",
                "order",
                "chi2",
                "reduced_chi2",
                "bic",
                "delta_bic",
            ],
            a.candidates.iter().enumerate().map(|(i, c)| {
                vec![
                    (i + 1) as f64,
                    per_hour(c.fit.freqs_cpd[0]),
                    per_hour(c.fit.sigma_freqs_cpd[0]),
                    per_hour(c.fit.freqs_cpd[1]),
                    per_hour(c.fit.sigma_freqs_cpd[1]),
                    c.fit.order as f64,
                    c.fit.chi2,
                    c.fit.reduced_chi2,
                    c.rank_bic,
                    c.rank_bic - best_bic,
                ]
            }),
        )
        .as_bytes(),
    )?;
    write_atomic(
        &out("interpretations.json"),
        serde_json::to_string_pretty(&readings.iter().map(reading_json).collect::<Vec<_>>())?
            .as_bytes(),
    )?;

    // Plots.
    let f_per_hour: Vec<f64> = (0..cl.grid.n)
        .map(|k| per_hour(cl.grid.freq_cpd(k)))
        .collect();
    let mut markers = Vec::new();
    if let Some(two) = &a.two {
        markers.push((per_hour(two.freqs_cpd[0]), "f1".to_string()));
        markers.push((per_hour(two.freqs_cpd[1]), "f2".to_string()));
    }
    let panel = |title: &str, clean: bool, log_y| Panel {
        title: title.into(),
        x_label: "frequency [cycles/hour]",
        y_label: "power [mag^2]",
        series: vec![Series {
            label: if clean { "clean" } else { "dirty" },
            x: &f_per_hour,
            y: if clean {
                &cl.clean_power
            } else {
                &cl.dirty_power
            },
            points: false,
            color: if clean { plot::BLUE } else { plot::GREY },
            err: None,
        }],
        markers: markers.clone(),
        invert_y: false,
        log_y,
    };
    plot::plot_panels(
        &out("spectrum"),
        &[
            panel("dirty spectrum", false, false),
            // The same on a log axis: weak combination lines beside the strong ones.
            panel("dirty spectrum, log power", false, true),
            panel("CLEAN spectrum", true, false),
        ],
    )?;
    let folded = folded_panels(adopted, data, &corrected);
    let panels: Vec<Panel> = folded
        .iter()
        .map(|(title, px, py, cx, cy)| Panel {
            title: title.clone(),
            x_label: "phase",
            y_label: "magnitude (zero points applied)",
            series: vec![
                Series {
                    label: "data",
                    x: px,
                    y: py,
                    points: true,
                    color: plot::BLUE,
                    err: loaded.err.as_deref(),
                },
                Series {
                    label: "fit",
                    x: cx,
                    y: cy,
                    points: false,
                    color: plot::RED,
                    err: None,
                },
            ],
            markers: Vec::new(),
            invert_y: true,
            log_y: false,
        })
        .collect();
    plot::plot_panels(&out("folded"), &panels)?;
    let t_rel: Vec<f64> = t.iter().map(|x| x - t0).collect();
    plot::plot_panels(
        &out("residuals"),
        &[Panel {
            title: format!(
                "residuals of the {} fit (rms {:.4} mag)",
                if adopted.is_two_period() {
                    "two-period"
                } else {
                    "single-period"
                },
                adopted.rms_residual_mag
            ),
            x_label: "time - first point (days)",
            y_label: "residual (mag)",
            series: vec![Series {
                label: "residual",
                x: &t_rel,
                y: &resid_two,
                points: true,
                color: plot::BLUE,
                err: loaded.err.as_deref(),
            }],
            markers: Vec::new(),
            invert_y: true,
            log_y: false,
        }],
    )?;
    Ok(())
}

type FoldedPanel = (String, Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>);

/// Pravec et al.'s display of a two-period fit: for each period, the data less every other term,
/// folded on that period, with that period's own terms drawn over it.
fn folded_panels(fit: &Fit, data: &FitData, corrected: &[f64]) -> Vec<FoldedPanel> {
    let t = data.t_days();
    let n_periods = fit.freqs_cpd.len();
    (0..n_periods)
        .map(|q| {
            let own = |term: tumble::fitting::Term| {
                if n_periods == 1 {
                    true
                } else if q == 0 {
                    term.k == 0
                } else {
                    term.j == 0
                }
            };
            let p = fit.period_days(q);
            let (mut px, mut py) = (Vec::new(), Vec::new());
            for (n, &tn) in t.iter().enumerate() {
                let others = fit.model_mag(tn) - fit.c0_mag - fit.partial_mag(tn, own);
                px.push(((tn - fit.t_ref_days) / p).rem_euclid(1.0));
                py.push(corrected[n] - others);
            }
            let cx: Vec<f64> = (0..=400).map(|i| i as f64 / 400.0).collect();
            let cy = cx
                .iter()
                .map(|&ph| fit.c0_mag + fit.partial_mag(fit.t_ref_days + ph * p, own))
                .collect();
            (
                format!("P{} = {:.5} h (other terms subtracted)", q + 1, 24.0 * p),
                px,
                py,
                cx,
                cy,
            )
        })
        .collect()
}

fn report_html(
    args: &AnalyzeArgs,
    loaded: &Loaded,
    data: &FitData,
    a: &Analysis,
    readings: &[BasisReading],
    peaks: &[tumble::spectra::Peak],
    summary: &Value,
) -> String {
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>tumble analyze</title>\
         <style>body{{font-family:sans-serif;max-width:1100px;margin:auto}}table{{border-collapse:collapse}}\
         td,th{{border:1px solid #ccc;padding:2px 6px;text-align:right}}</style></head><body>\
         <h1>tumble analyze: {}</h1><p>{} points over {:.3} d ({}), {} block(s); lowest base frequency searched {:.5}/h.</p>",
        escape(&args.input.display().to_string()),
        data.len(),
        data.span_days(),
        escape(&loaded.time_scale),
        loaded.fit_offset.len(),
        per_hour(a.fmin_cpd)
    );
    if !loaded.notes.is_empty() {
        h.push_str("<h2>Notes on the input</h2><ul>");
        for n in &loaded.notes {
            let _ = write!(h, "<li>{}</li>", escape(n));
        }
        h.push_str("</ul>");
    }
    let s = &a.single;
    let _ = write!(
        h,
        "<h2>One period or two</h2><p>Standard errors are scaled by the reduced &chi;&sup2; and by the red-noise factor &beta; of the residuals.</p>\
         <p>Best single period: <b>{:.5} &plusmn; {:.5} h</b> (order {}, BIC {:.1}, rms {:.4} mag){}.</p>",
        24.0 * s.period_days(0),
        24.0 * s.sigma_freqs_cpd[0] / (s.freqs_cpd[0] * s.freqs_cpd[0]),
        s.order,
        s.bic,
        s.rms_residual_mag,
        if a.single_monomodal.is_some() {
            " &mdash; doubled from a single-peaked fit of large amplitude"
        } else {
            ""
        }
    );
    if let Some(two) = &a.two {
        let _ = write!(
            h,
            "<p>Best two-period fit: f1 = <b>{:.5} &plusmn; {:.5}</b>/h (P1 = {:.4} h), f2 = <b>{:.5} &plusmn; {:.5}</b>/h (P2 = {:.4} h), order {}, BIC {:.1}, rms {:.4} mag.</p>\
             <p>BIC(single) &minus; BIC(two) = {:.1}: the single period is <b>{}</b> (threshold {}).</p>",
            per_hour(two.freqs_cpd[0]),
            per_hour(two.sigma_freqs_cpd[0]),
            24.0 * two.period_days(0),
            per_hour(two.freqs_cpd[1]),
            per_hour(two.sigma_freqs_cpd[1]),
            24.0 * two.period_days(1),
            two.order,
            two.bic,
            two.rms_residual_mag,
            a.delta_bic.unwrap_or(f64::NAN),
            if a.single_period_rejected {
                "rejected"
            } else {
                "not rejected"
            },
            tumble::tolerances::FIT_BIC_STRONG_EVIDENCE
        );
        h.push_str("<h3>Significant terms</h3><table><tr><th>j</th><th>k</th><th>freq (/h)</th><th>amplitude (mag)</th><th>S/N</th></tr>");
        for t in two.terms.iter().filter(|t| t.significant) {
            let _ = write!(
                h,
                "<tr><td>{}</td><td>{}</td><td>{:.5}</td><td>{:.4}</td><td>{:.1}</td></tr>",
                t.term.j,
                t.term.k,
                per_hour(t.freq_cpd.abs()),
                t.amplitude_mag,
                t.snr
            );
        }
        h.push_str("</table>");
    }
    h.push_str("<h2>Two-period candidates</h2><table><tr><th>rank</th><th>f1 (/h)</th><th>f2 (/h)</th><th>P1 (h)</th><th>P2 (h)</th><th>BIC</th><th>&Delta;BIC</th><th>reduced &chi;&sup2;</th></tr>");
    let best = a.candidates.first().map_or(0.0, |c| c.rank_bic);
    for (i, c) in a.candidates.iter().enumerate() {
        let _ = write!(
            h,
            "<tr><td>{}</td><td>{:.5}</td><td>{:.5}</td><td>{:.4}</td><td>{:.4}</td><td>{:.1}</td><td>{:.1}</td><td>{:.3}</td></tr>",
            i + 1,
            per_hour(c.fit.freqs_cpd[0]),
            per_hour(c.fit.freqs_cpd[1]),
            24.0 * c.fit.period_days(0),
            24.0 * c.fit.period_days(1),
            c.rank_bic,
            c.rank_bic - best,
            c.fit.reduced_chi2
        );
    }
    h.push_str("</table><p>Candidates within &Delta;BIC &lt; 10 of the best are not distinguished by these data.</p>");
    if let Some(p) = summary.get("published") {
        h.push_str("<h2>Published values</h2><ul>");
        if let Some(s) = p.get("single") {
            let _ = write!(
                h,
                "<li>Single period: fitted {:.5} h, published {} h: {:+.5} h ({:+.3}%, {:+.1} standard errors). \
                 The fit held at the published period has a BIC {:+.1} from the best.</li>",
                s["fitted_period_hours"].as_f64().unwrap_or(f64::NAN),
                s["published_period_hours"],
                s["difference_hours"].as_f64().unwrap_or(f64::NAN),
                s["difference_percent"].as_f64().unwrap_or(f64::NAN),
                s["difference_sigmas"].as_f64().unwrap_or(f64::NAN),
                s["bic_at_published_minus_best"]
                    .as_f64()
                    .unwrap_or(f64::NAN)
            );
        }
        if let Some(q) = p.get("pair") {
            let n = &q["nearest_candidate"];
            let _ = write!(
                h,
                "<li>Pair: published ({}, {})/h; nearest candidate rank {} at ({:.5}, {:.5})/h, off by ({:+.5}, {:+.5})/h, &Delta;BIC {:.1} from the best. \
                 The fit held at the published pair has a BIC {:+.1} from the best two-period fit.</li>",
                q["published_f1_per_hour"],
                q["published_f2_per_hour"],
                n["rank"],
                n["f1_per_hour"].as_f64().unwrap_or(f64::NAN),
                n["f2_per_hour"].as_f64().unwrap_or(f64::NAN),
                n["f1_minus_published_per_hour"]
                    .as_f64()
                    .unwrap_or(f64::NAN),
                n["f2_minus_published_per_hour"]
                    .as_f64()
                    .unwrap_or(f64::NAN),
                n["delta_bic"].as_f64().unwrap_or(f64::NAN),
                q["bic_at_published_minus_best_two"]
                    .as_f64()
                    .unwrap_or(f64::NAN)
            );
        }
        h.push_str("</ul>");
    }
    if let Some(list) = summary["competing_candidates_readings"].as_array()
        && list.len() > 1
    {
        h.push_str(
            "<h2>Admissible readings of every competing candidate (&Delta;BIC &lt; 10)</h2><ul>",
        );
        for c in list {
            let rs = c["admissible_readings"].as_array().map_or(0, Vec::len);
            let _ = write!(
                h,
                "<li>rank {} ({:.5}, {:.5})/h, &Delta;BIC {:.1}: {} admissible readings",
                c["rank"],
                c["f1_per_hour"].as_f64().unwrap_or(f64::NAN),
                c["f2_per_hour"].as_f64().unwrap_or(f64::NAN),
                c["delta_bic"].as_f64().unwrap_or(f64::NAN),
                rs
            );
            if let Some(rl) = c["admissible_readings"].as_array() {
                h.push_str("<ul>");
                for r in rl.iter().filter(|r| r["forbidden_terms"] == 0).take(6) {
                    let _ = write!(
                        h,
                        "<li>[{}] {}</li>",
                        escape(r["basis"].as_str().unwrap_or("")),
                        escape(r["description"].as_str().unwrap_or(""))
                    );
                }
                h.push_str("</ul>");
            }
            h.push_str("</li>");
        }
        h.push_str("</ul><p>Only readings with no ellipsoid-forbidden term are listed here; interpretations.json has them all for the best candidate.</p>");
    }
    if !readings.is_empty() {
        h.push_str("<h2>Physical readings of (f1, f2)</h2><table><tr><th>reading</th><th>admissible</th><th>fraction of shapes</th><th>ellipsoid-forbidden terms</th><th>why not / solved state</th></tr>");
        for br in readings {
            let r = &br.reading;
            let detail = match (&r.reason, &r.state) {
                (Some(reason), _) => escape(reason),
                (None, Some(st)) => format!(
                    "x = {:.4}, k&sup2; = {:.4}, theta {:.1}&ndash;{:.1} deg at semi-axes {:.3}, {:.3}, {:.3}",
                    st.x,
                    st.k2,
                    st.theta_min_deg,
                    st.theta_max_deg,
                    st.semi_axes_km[0],
                    st.semi_axes_km[1],
                    st.semi_axes_km[2]
                ),
                _ => String::new(),
            };
            let _ = write!(
                h,
                "<tr><td style=\"text-align:left\">[{}] {}</td><td>{}</td><td>{:.2}</td><td>{}</td><td style=\"text-align:left\">{}</td></tr>",
                escape(&br.basis),
                escape(&r.description),
                if r.admissible { "yes" } else { "no" },
                r.admissible_fraction,
                r.forbidden_terms.len(),
                detail
            );
        }
        h.push_str("</table>");
    }
    h.push_str("<h2>Spectrum peaks (dirty)</h2><table><tr><th>freq (/h)</th><th>period (h)</th><th>S/N</th></tr>");
    for p in peaks.iter().take(15) {
        let _ = write!(
            h,
            "<tr><td>{:.5}</td><td>{:.4}</td><td>{:.1}</td></tr>",
            per_hour(p.freq_cpd),
            24.0 / p.freq_cpd,
            p.snr
        );
    }
    h.push_str("</table><h2>Plots</h2><img src=\"folded.svg\" width=\"100%\"><img src=\"spectrum.svg\" width=\"100%\"><img src=\"residuals.svg\" width=\"100%\"></body></html>");
    h
}

//! Reading time series from CSV files (parsed by [`tumble::timeseries::csv`]), and writing
//! output files whole or not at all.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, anyhow};
use tumble::timeseries::csv::{self, CsvHint, CsvOptions, TimeFormat};

/// `--time-format`: the library's [`TimeFormat`] by its lower-case name.
fn time_format_arg() -> impl clap::builder::TypedValueParser<Value = TimeFormat> {
    use clap::builder::{PossibleValue, TypedValueParser as _};
    clap::builder::PossibleValuesParser::new([
        PossibleValue::new("jd").help("Julian Date (days)"),
        PossibleValue::new("mjd").help("Modified Julian Date, JD - 2400000.5 (days)"),
        PossibleValue::new("days").help("Days on any origin"),
    ])
    .map(|s| match s.as_str() {
        "jd" => TimeFormat::Jd,
        "mjd" => TimeFormat::Mjd,
        _ => TimeFormat::Days,
    })
}

/// Which columns to read; `None` picks the first header that matches a usual name.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct CsvColumns {
    /// Name of the time column (default: the first of t_days, time_days, time, t, jd, mjd, bjd, hjd).
    #[arg(long)]
    pub time_col: Option<String>,
    /// Name of the magnitude column (default: the first of mag, magnitude, h_r, m).
    #[arg(long)]
    pub mag_col: Option<String>,
    /// Name of the magnitude-error column (default: the first of mag_err, err, error, sigma, dmag, if any).
    #[arg(long)]
    pub err_col: Option<String>,
    /// Time scale of the time column (default: from its name: jd, mjd, else days).
    #[arg(long, value_parser = time_format_arg())]
    pub time_format: Option<TimeFormat>,
    /// Skip rows whose time, magnitude or error is empty or NaN (reported), instead of failing.
    #[arg(long)]
    pub skip_invalid: bool,
    /// Read no error column even if there is one (e.g. a noiseless lightcurve with err = 0).
    #[arg(long, conflicts_with = "err_col")]
    pub ignore_errors: bool,
}

/// A series read from a file, with what was noticed on the way.
pub use tumble::timeseries::csv::CsvSeries as ReadSeries;

impl CsvColumns {
    /// The library's parsing options for these flags (no block column).
    pub fn options(&self) -> CsvOptions {
        CsvOptions {
            time_col: self.time_col.clone(),
            mag_col: self.mag_col.clone(),
            err_col: self.err_col.clone(),
            time_format: self.time_format,
            skip_invalid: self.skip_invalid,
            ignore_errors: self.ignore_errors,
            block_col: None,
            blocks_zero_point_fitted: false,
        }
    }
}

/// Read `path` as CSV with a header line; lines starting with `#` are comments.
pub fn read_series(path: &Path, cols: &CsvColumns) -> Result<ReadSeries> {
    read_series_with(path, &cols.options())
}

/// [`read_series`] with every option of the library's parser (e.g. a block column).
pub fn read_series_with(path: &Path, opts: &CsvOptions) -> Result<ReadSeries> {
    let text =
        fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    csv::parse(&text, opts).map_err(|e| {
        let hint = match e.hint {
            Some(CsvHint::NameTimeColumn) => " (name it with --time-col)",
            Some(CsvHint::NameMagColumn) => " (name it with --mag-col)",
            Some(CsvHint::SkipInvalid) => " (use --skip-invalid to skip such rows)",
            _ => "",
        };
        match e.line {
            0 => anyhow!("{}: {}{hint}", path.display(), e.message),
            line => anyhow!("{}:{line}: {}{hint}", path.display(), e.message),
        }
    })
}

/// Write a file whole or not at all: to a temporary file in the same folder, then rename.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let tmp = temp_sibling(path);
    let result = (|| -> std::io::Result<()> {
        let mut f = fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result.with_context(|| format!("cannot write {}", path.display()))
}

/// A temporary name beside `path` that keeps its extension (plotters picks formats by it).
pub fn temp_sibling(path: &Path) -> PathBuf {
    let stem = path
        .file_stem()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let ext = path
        .extension()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".{stem}.tmp-{}.{ext}", std::process::id()))
}

/// CSV text from a header and rows of numbers (full precision, shortest round-trip form).
pub fn csv_text(header: &[&str], rows: impl Iterator<Item = Vec<f64>>) -> String {
    let mut out = header.join(",");
    out.push('\n');
    for row in rows {
        let cells: Vec<String> = row.iter().map(|v| format!("{v:?}")).collect();
        out.push_str(&cells.join(","));
        out.push('\n');
    }
    out
}

/// Write equal-length columns as a CSV file (whole or not at all).
pub fn write_columns(path: &Path, header: &[&str], columns: &[&[f64]]) -> Result<()> {
    let n = columns.first().map_or(0, |c| c.len());
    let rows = (0..n).map(|i| columns.iter().map(|c| c[i]).collect());
    write_atomic(path, csv_text(header, rows).as_bytes())
}

/// Create the output folder (and parents).
pub fn ensure_dir(dir: &Path) -> Result<()> {
    fs::create_dir_all(dir)
        .with_context(|| format!("cannot create output folder {}", dir.display()))
}

//! Reading time series from CSV, and writing output files whole or not at all.

use std::fmt;
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, anyhow, bail};
use tumble::timeseries::TimeSeries;

/// How the time column counts days.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum TimeFormat {
    /// Julian Date (days).
    Jd,
    /// Modified Julian Date, JD - 2400000.5 (days).
    Mjd,
    /// Days on any origin.
    Days,
}

impl fmt::Display for TimeFormat {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            TimeFormat::Jd => "JD",
            TimeFormat::Mjd => "MJD",
            TimeFormat::Days => "days",
        })
    }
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
    #[arg(long, value_enum)]
    pub time_format: Option<TimeFormat>,
    /// Skip rows whose time, magnitude or error is empty or NaN (reported), instead of failing.
    #[arg(long)]
    pub skip_invalid: bool,
    /// Read no error column even if there is one (e.g. a noiseless lightcurve with err = 0).
    #[arg(long, conflicts_with = "err_col")]
    pub ignore_errors: bool,
}

/// A series read from a file, with what was noticed on the way.
pub struct ReadSeries {
    pub series: TimeSeries,
    pub time_format: TimeFormat,
    pub time_col: String,
    pub skipped_rows: usize,
    pub was_unsorted: bool,
    /// The 1-based line of each kept row, in input order (`series.input_order()` maps the sorted
    /// points to it).
    pub kept_lines: Vec<usize>,
    /// The header's column names.
    pub headers: Vec<String>,
    /// The 1-based line of the header.
    pub header_line: usize,
}

const TIME_NAMES: [&str; 8] = [
    "t_days",
    "time_days",
    "time",
    "t",
    "jd",
    "mjd",
    "bjd",
    "hjd",
];
const MAG_NAMES: [&str; 4] = ["mag", "magnitude", "h_r", "m"];
const ERR_NAMES: [&str; 6] = ["mag_err", "err", "error", "sigma", "dmag", "magerr"];

fn find_col(
    headers: &[String],
    wanted: &Option<String>,
    defaults: &[&str],
    what: &str,
    path: &Path,
) -> Result<Option<usize>> {
    let norm = |s: &str| s.trim().to_ascii_lowercase();
    match wanted {
        Some(name) => headers
            .iter()
            .position(|h| norm(h) == norm(name))
            .map(Some)
            .ok_or_else(|| {
                anyhow!(
                    "{}: no column named {name:?} for the {what} (columns: {})",
                    path.display(),
                    headers.join(", ")
                )
            }),
        None => Ok(defaults
            .iter()
            .find_map(|d| headers.iter().position(|h| norm(h) == *d))),
    }
}

/// Read `path` as CSV with a header line; lines starting with `#` are comments.
pub fn read_series(path: &Path, cols: &CsvColumns) -> Result<ReadSeries> {
    let text =
        fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    // Spreadsheets write a UTF-8 byte-order mark before the header.
    let text = text.strip_prefix('\u{feff}').unwrap_or(&text);
    // Skip comment lines but keep line numbers for messages.
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim_start().starts_with('#') && !l.trim().is_empty());
    let Some((header_line, header)) = lines.next() else {
        bail!("{}: no header line (and no data)", path.display());
    };
    let split = split_csv_line;
    let headers = split(header);
    let norm = |s: &str| s.trim().to_ascii_lowercase();
    // Beyond the usual names, a header such as `mjd_utc` or `bjd_tdb` names its scale.
    let by_prefix = || {
        headers.iter().position(|h| {
            let h = norm(h);
            ["jd_", "mjd_", "bjd_", "hjd_", "time_"]
                .iter()
                .any(|p| h.starts_with(p))
        })
    };
    let t_col = find_col(&headers, &cols.time_col, &TIME_NAMES, "time", path)?
        .or_else(|| {
            if cols.time_col.is_none() {
                by_prefix()
            } else {
                None
            }
        })
        .ok_or_else(|| {
            anyhow!(
                "{}:{}: no time column among {:?} (name it with --time-col)",
                path.display(),
                header_line + 1,
                headers
            )
        })?;
    let m_col =
        find_col(&headers, &cols.mag_col, &MAG_NAMES, "magnitude", path)?.ok_or_else(|| {
            anyhow!(
                "{}:{}: no magnitude column among {:?} (name it with --mag-col)",
                path.display(),
                header_line + 1,
                headers
            )
        })?;
    let e_col =
        if cols.ignore_errors {
            None
        } else {
            // The error of the chosen magnitude column first (`H_r` -> `H_r_err`, `H_r_err_plus`).
            let m = norm(&headers[m_col]);
            let own: Vec<String> = ["_err", "_err_plus", "err", "_sigma", "_error"]
                .iter()
                .map(|suffix| format!("{m}{suffix}"))
                .collect();
            let own_refs: Vec<&str> = own.iter().map(String::as_str).collect();
            match &cols.err_col {
                Some(_) => find_col(&headers, &cols.err_col, &ERR_NAMES, "magnitude error", path)?,
                None => find_col(&headers, &None, &own_refs, "magnitude error", path)?.or(
                    find_col(&headers, &None, &ERR_NAMES, "magnitude error", path)?,
                ),
            }
        };
    let time_col = headers[t_col].clone();
    let time_format = cols.time_format.unwrap_or_else(|| {
        let name = time_col.to_ascii_lowercase();
        if name.starts_with("mjd") {
            TimeFormat::Mjd
        } else if ["jd", "bjd", "hjd"]
            .iter()
            .any(|p| name == *p || name.starts_with(&format!("{p}_")))
        {
            TimeFormat::Jd
        } else {
            TimeFormat::Days
        }
    });
    let (mut t, mut m, mut e) = (Vec::new(), Vec::new(), Vec::new());
    let mut skipped_rows = 0;
    let mut kept_lines = Vec::new();
    for (idx, line) in lines {
        let fields = split(line);
        let lineno = idx + 1;
        let get = |c: usize, what: &str| -> Result<Option<f64>> {
            let raw = fields.get(c).ok_or_else(|| {
                anyhow!(
                    "{}:{lineno}: the row has {} fields, the {what} column {:?} is field {}",
                    path.display(),
                    fields.len(),
                    headers[c],
                    c + 1
                )
            })?;
            if raw.is_empty() || raw.eq_ignore_ascii_case("nan") {
                return Ok(None);
            }
            let v: f64 = raw.parse().map_err(|_| {
                anyhow!(
                    "{}:{lineno}: column {:?} ({what}): {raw:?} is not a number",
                    path.display(),
                    headers[c]
                )
            })?;
            if !v.is_finite() {
                return Ok(None);
            }
            Ok(Some(v))
        };
        let tv = get(t_col, "time")?;
        let mv = get(m_col, "magnitude")?;
        let ev = match e_col {
            Some(c) => get(c, "magnitude error")?.map(Some),
            None => Some(None),
        };
        match (tv, mv, ev) {
            (Some(tv), Some(mv), Some(ev)) => {
                if let Some(ev) = ev
                    && ev <= 0.0
                {
                    if cols.skip_invalid {
                        skipped_rows += 1;
                        continue;
                    }
                    bail!(
                        "{}:{lineno}: column {:?}: magnitude error {ev} must be positive",
                        path.display(),
                        headers[e_col.unwrap_or(0)]
                    );
                }
                t.push(tv);
                m.push(mv);
                e.push(ev);
                kept_lines.push(lineno);
            }
            (tv, mv, _) => {
                if cols.skip_invalid {
                    skipped_rows += 1;
                    continue;
                }
                let col = if tv.is_none() {
                    t_col
                } else if mv.is_none() {
                    m_col
                } else {
                    e_col.unwrap_or(m_col)
                };
                bail!(
                    "{}:{lineno}: column {:?} is empty, NaN or infinite (use --skip-invalid to skip such rows)",
                    path.display(),
                    headers[col]
                );
            }
        }
    }
    if t.is_empty() {
        bail!(
            "{}: no data rows{}",
            path.display(),
            if skipped_rows > 0 {
                format!(" ({skipped_rows} invalid rows skipped)")
            } else {
                String::new()
            }
        );
    }
    let was_unsorted = t.windows(2).any(|w| w[1] < w[0]);
    let err = if e_col.is_some() {
        Some(e.into_iter().map(|v| v.unwrap_or(f64::NAN)).collect())
    } else {
        None
    };
    let series = TimeSeries::new(t, m, err).with_context(|| format!("{}", path.display()))?;
    Ok(ReadSeries {
        series,
        time_format,
        time_col,
        skipped_rows,
        was_unsorted,
        kept_lines,
        headers,
        header_line: header_line + 1,
    })
}

/// Split one CSV line into trimmed fields, honouring double quotes (a quoted field may contain
/// commas, and `""` inside quotes is a literal quote).
pub fn split_csv_line(line: &str) -> Vec<String> {
    let mut fields = Vec::new();
    let mut cur = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '"' if quoted && chars.peek() == Some(&'"') => {
                cur.push('"');
                chars.next();
            }
            '"' => quoted = !quoted,
            ',' if !quoted => fields.push(std::mem::take(&mut cur).trim().to_string()),
            _ => cur.push(c),
        }
    }
    fields.push(cur.trim().to_string());
    fields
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

//! A [`TimeSeries`] from CSV text with a header line.
//!
//! The text is handed in (the library reads no files): `#` lines (after leading blanks) are
//! comments and blank lines are skipped, both keeping the line numbers of the messages; a UTF-8
//! byte-order mark before the header (spreadsheets write one) is dropped. Each remaining line is
//! one record, split by the `csv` crate as RFC 4180 has it (a double quote at the start of a field
//! protects its commas, `""` inside is a literal quote; a quote elsewhere, even after blanks, is an
//! ordinary character), the fields then trimmed; rows may have any number of fields, and a missing
//! needed field is an error that names the line and the column.
//!
//! Columns are found by name, case-insensitively: the time (`t_days`, `time_days`, `time`, `t`,
//! `jd`, `mjd`, `bjd`, `hjd`, else a header starting `jd_`, `mjd_`, `bjd_`, `hjd_` or `time_`),
//! the magnitude (`mag`, `magnitude`, `h_r`, `m`) and, if any, its error (first the chosen
//! magnitude's own, `<mag>_err`, `<mag>_err_plus`, `<mag>err`, `<mag>_sigma`, `<mag>_error`, then
//! `mag_err`, `err`, `error`, `sigma`, `dmag`, `magerr`). The time scale follows the time column's
//! name (`mjd...`: MJD; `jd`, `bjd`, `hjd` or `jd_...`: JD; else days) unless given.
//!
//! An optional block column names each row's block (night, telescope, source): blocks are
//! numbered in order of first appearance in the text and share one zero-point flag.

use std::fmt;

use super::{TimeSeries, TimeSeriesError};

/// How the time column counts days.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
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

/// Which columns to read and how; `None` picks the first header that matches a usual name.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CsvOptions {
    pub time_col: Option<String>,
    pub mag_col: Option<String>,
    pub err_col: Option<String>,
    /// Time scale of the time column (default: from its name).
    pub time_format: Option<TimeFormat>,
    /// Skip rows whose time, magnitude or error is empty, NaN, infinite or (error) not positive
    /// (counted), instead of failing.
    pub skip_invalid: bool,
    /// Read no error column even if there is one.
    pub ignore_errors: bool,
    /// A column naming each row's block.
    pub block_col: Option<String>,
    /// Whether the blocks of `block_col` float (their zero points are fitted).
    pub blocks_zero_point_fitted: bool,
}

/// What a front end can offer the user beside a [`CsvError`] (e.g. the flag that does it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum CsvHint {
    /// Name the time column ([`CsvOptions::time_col`]).
    NameTimeColumn,
    /// Name the magnitude column ([`CsvOptions::mag_col`]).
    NameMagColumn,
    /// Skip such rows ([`CsvOptions::skip_invalid`]).
    SkipInvalid,
}

/// What is wrong with the CSV text, at which line.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}{message}", if *.line > 0 { format!("line {}: ", .line) } else { String::new() })]
pub struct CsvError {
    /// 1-based line of the text (0: the text as a whole).
    pub line: usize,
    pub message: String,
    pub hint: Option<CsvHint>,
}

impl CsvError {
    fn new(line: usize, message: impl Into<String>) -> CsvError {
        CsvError {
            line,
            message: message.into(),
            hint: None,
        }
    }
    fn hint(mut self, hint: CsvHint) -> CsvError {
        self.hint = Some(hint);
        self
    }
}

/// A series parsed from CSV text, with what was noticed on the way.
#[derive(Debug, Clone, PartialEq)]
pub struct CsvSeries {
    /// With blocks when [`CsvOptions::block_col`] was given.
    pub series: TimeSeries,
    pub time_format: TimeFormat,
    /// The time column's header.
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
    /// The block names of [`CsvOptions::block_col`] in order of first appearance (block `b` is
    /// `block_names[b]`); empty without a block column.
    pub block_names: Vec<String>,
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

fn norm(s: &str) -> String {
    s.trim().to_ascii_lowercase()
}

/// The column named `wanted` (an error if absent), else the first of `defaults` present.
fn find_col(
    headers: &[String],
    wanted: &Option<String>,
    defaults: &[&str],
    what: &str,
) -> Result<Option<usize>, CsvError> {
    match wanted {
        Some(name) => headers
            .iter()
            .position(|h| norm(h) == norm(name))
            .map(Some)
            .ok_or_else(|| {
                CsvError::new(
                    0,
                    format!(
                        "no column named {name:?} for the {what} (columns: {})",
                        headers.join(", ")
                    ),
                )
            }),
        None => Ok(defaults
            .iter()
            .find_map(|d| headers.iter().position(|h| norm(h) == *d))),
    }
}

/// The fields of one line (one record of the `csv` crate), trimmed.
fn fields(line: &str) -> Vec<String> {
    let mut reader = ::csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .trim(::csv::Trim::All)
        .buffer_capacity(line.len().max(64))
        .from_reader(line.as_bytes());
    let mut record = ::csv::StringRecord::new();
    match reader.read_record(&mut record) {
        Ok(true) => record.iter().map(str::to_string).collect(),
        // A line of text is valid UTF-8 and an in-memory read cannot fail: an empty record.
        _ => vec![String::new()],
    }
}

/// Parse CSV `text` (module docs).
///
/// # Errors
///
/// No header, a named column that is absent, no time or magnitude column, a field that is not a
/// number, a missing field, an empty/NaN/infinite value or a non-positive error (unless
/// [`CsvOptions::skip_invalid`]), an empty block name, no data rows: each with its line.
pub fn parse(text: &str, opts: &CsvOptions) -> Result<CsvSeries, CsvError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim_start().starts_with('#') && !l.trim().is_empty());
    let Some((header_idx, header)) = lines.next() else {
        return Err(CsvError::new(0, "no header line (and no data)"));
    };
    let header_line = header_idx + 1;
    let headers = fields(header);
    // Beyond the usual names, a header such as `mjd_utc` or `bjd_tdb` names its scale.
    let by_prefix = || {
        headers.iter().position(|h| {
            let h = norm(h);
            ["jd_", "mjd_", "bjd_", "hjd_", "time_"]
                .iter()
                .any(|p| h.starts_with(p))
        })
    };
    let t_col = find_col(&headers, &opts.time_col, &TIME_NAMES, "time")?
        .or_else(|| {
            if opts.time_col.is_none() {
                by_prefix()
            } else {
                None
            }
        })
        .ok_or_else(|| {
            CsvError::new(header_line, format!("no time column among {headers:?}"))
                .hint(CsvHint::NameTimeColumn)
        })?;
    let m_col = find_col(&headers, &opts.mag_col, &MAG_NAMES, "magnitude")?.ok_or_else(|| {
        CsvError::new(
            header_line,
            format!("no magnitude column among {headers:?}"),
        )
        .hint(CsvHint::NameMagColumn)
    })?;
    let e_col = if opts.ignore_errors {
        None
    } else {
        // The error of the chosen magnitude column first (`H_r` -> `H_r_err`, `H_r_err_plus`).
        let m = norm(&headers[m_col]);
        let own: Vec<String> = ["_err", "_err_plus", "err", "_sigma", "_error"]
            .iter()
            .map(|suffix| format!("{m}{suffix}"))
            .collect();
        let own_refs: Vec<&str> = own.iter().map(String::as_str).collect();
        match &opts.err_col {
            Some(_) => find_col(&headers, &opts.err_col, &ERR_NAMES, "magnitude error")?,
            None => find_col(&headers, &None, &own_refs, "magnitude error")?.or(find_col(
                &headers,
                &None,
                &ERR_NAMES,
                "magnitude error",
            )?),
        }
    };
    let b_col = match &opts.block_col {
        Some(name) => Some(
            headers
                .iter()
                .position(|h| norm(h) == norm(name))
                .ok_or_else(|| {
                    CsvError::new(
                        header_line,
                        format!(
                            "no column named {name:?} for the blocks (columns: {})",
                            headers.join(", ")
                        ),
                    )
                })?,
        ),
        None => None,
    };
    let time_col = headers[t_col].clone();
    let time_format = opts.time_format.unwrap_or_else(|| {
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
    let mut labels: Vec<String> = Vec::new();
    for (idx, line) in lines {
        let fields = fields(line);
        let lineno = idx + 1;
        let get = |c: usize, what: &str| -> Result<Option<f64>, CsvError> {
            let raw = fields.get(c).ok_or_else(|| {
                CsvError::new(
                    lineno,
                    format!(
                        "the row has {} fields, the {what} column {:?} is field {}",
                        fields.len(),
                        headers[c],
                        c + 1
                    ),
                )
            })?;
            if raw.is_empty() || raw.eq_ignore_ascii_case("nan") {
                return Ok(None);
            }
            let v: f64 = raw.parse().map_err(|_| {
                CsvError::new(
                    lineno,
                    format!("column {:?} ({what}): {raw:?} is not a number", headers[c]),
                )
            })?;
            Ok(v.is_finite().then_some(v))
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
                    if opts.skip_invalid {
                        skipped_rows += 1;
                        continue;
                    }
                    return Err(CsvError::new(
                        lineno,
                        format!(
                            "column {:?}: magnitude error {ev} must be positive",
                            headers[e_col.unwrap_or(0)]
                        ),
                    ));
                }
                if let Some(c) = b_col {
                    let label = fields.get(c).cloned().unwrap_or_default();
                    if label.is_empty() {
                        return Err(CsvError::new(
                            lineno,
                            format!("column {:?} (block) is empty", headers[c]),
                        ));
                    }
                    labels.push(label);
                }
                t.push(tv);
                m.push(mv);
                e.push(ev);
                kept_lines.push(lineno);
            }
            (tv, mv, _) => {
                if opts.skip_invalid {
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
                return Err(CsvError::new(
                    lineno,
                    format!("column {:?} is empty, NaN or infinite", headers[col]),
                )
                .hint(CsvHint::SkipInvalid));
            }
        }
    }
    if t.is_empty() {
        return Err(CsvError::new(
            0,
            format!(
                "no data rows{}",
                if skipped_rows > 0 {
                    format!(" ({skipped_rows} invalid rows skipped)")
                } else {
                    String::new()
                }
            ),
        ));
    }
    let was_unsorted = t.windows(2).any(|w| w[1] < w[0]);
    let err = e_col.map(|_| e.into_iter().map(|v| v.unwrap_or(f64::NAN)).collect());
    let as_csv_error = |e: TimeSeriesError| CsvError::new(0, e.to_string());
    let mut series = TimeSeries::new(t, m, err).map_err(as_csv_error)?;
    let mut block_names: Vec<String> = Vec::new();
    if b_col.is_some() {
        let block: Vec<usize> = labels
            .into_iter()
            .map(|label| match block_names.iter().position(|n| *n == label) {
                Some(b) => b,
                None => {
                    block_names.push(label);
                    block_names.len() - 1
                }
            })
            .collect();
        series = series
            .with_blocks(
                &block,
                &vec![opts.blocks_zero_point_fitted; block_names.len()],
            )
            .map_err(as_csv_error)?;
    }
    Ok(CsvSeries {
        series,
        time_format,
        time_col,
        skipped_rows,
        was_unsorted,
        kept_lines,
        headers,
        header_line,
        block_names,
    })
}

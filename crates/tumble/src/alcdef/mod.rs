//! Reader of the Asteroid Lightcurve Data Exchange Format (ALCDEF, standard v2.1.1, 2015
//! September 1, Stephens, Warner et al.), and the combination of its lightcurve blocks into one
//! time series.
//!
//! # The format
//!
//! An ALCDEF file is ASCII text, one `KEYWORD=value` per line (lines of at most 255 characters),
//! made of *lightcurve blocks*:
//!
//! ```text
//! STARTMETADATA
//! OBJECTNUMBER=999
//! ...                      metadata, one KEYWORD=value per line
//! DELIMITER=PIPE
//! ENDMETADATA
//! DATA=2451425.613960|13.192|0.008|1.583
//! ...                      DATA=JD<d>MAG[<d>MAGERR[<d>AIRMASS]]
//! ENDDATA                  (optional: the next STARTMETADATA or the end of file also ends a block)
//! ```
//!
//! `JD` is the full UT Julian Date at mid-exposure (days), `MAG` the magnitude in the `MAGBAND`
//! band, `MAGERR` its 1-sigma error (mag) and `AIRMASS` the airmass; `<d>` is `|` for
//! `DELIMITER=PIPE` or a tab for `DELIMITER=TAB`.
//!
//! # What the reader accepts
//!
//! [`parse`] and [`parse_bytes`] accept CR LF, LF and CR line ends (mixed too), a UTF-8 byte-order
//! mark, blank lines anywhere, blocks with or without `ENDDATA`, a trailing delimiter on data
//! lines, null fields (consecutive delimiters: `2451910.6|17.8||1.2` has no `MAGERR`), `+` signs,
//! keywords and enumerated values in any case (keywords are stored upper-cased), and values with
//! surrounding blanks (trimmed). Every metadata line is kept in [`AlcdefMetadata::keywords`],
//! known or not, so exports' extra keywords (`LCBLOCKID`, `ALLOWSHARING`, `COMPNAME2`, ...) are
//! available through [`AlcdefMetadata::get`].
//!
//! Deviations that do not change the meaning of the data are reported as [`AlcdefWarning`]s (the
//! file is still read): lines longer than 255 characters, non-ASCII bytes in metadata values,
//! a missing `DELIMITER` (`PIPE` assumed), missing required keywords (listed once per block),
//! inconsistent metadata (`DIFFERMAGS=FALSE` with `STANDARD=NONE`, ...), more than 4 data fields,
//! the other delimiter seen in data, JDs that look like MJDs (below 2400000.5), blocks with fewer
//! than 2 data lines, a last block without the `ENDDATA` that ends the file's other blocks (a file
//! cut short at a line boundary; a file that uses no `ENDDATA` at all cannot be told from a
//! whole one). At most [`MAX_WARNINGS_PER_KIND`] warnings of one kind are listed; the
//! rest are counted in one whole-file warning (line 0), so a pathological file cannot produce
//! millions of them.
//!
//! Anything that would make the data ambiguous is an [`AlcdefError`] naming its 1-based line:
//! misplaced `DATA` or metadata lines, lines that are neither `KEYWORD=value` nor a marker,
//! missing or unparseable `JD`/`MAG`, non-finite numbers, negative `MAGERR`, non-ASCII bytes in a
//! data line, unknown `DELIMITER`, `LTCTYPE`, `LTCAPP` or `REDUCEDMAGS` values, unparseable
//! `LTCDAYS`, `UCORMAG` or `MAGADJUST` (they change the data when combined), and the simple upload
//! format S-ALCDEF (`STARTBLOCK`), which is not supported.
//!
//! The reader is a single pass over the lines with no recursion and no backtracking: its time is
//! linear in the size of the file (a 10 MB file takes a few tens of milliseconds).
//!
//! # Combining blocks
//!
//! [`combine`] puts the points of all blocks of one object on one time frame and one magnitude
//! system (see [`combine`] for the rules on `MAGADJUST`, `UCORMAG`, `LTCDAYS` and zero points).

mod combine;
mod parse;

use crate::timeseries::{TimeSeries, TimeSeriesError};

pub use combine::combine;
pub use parse::{MAX_WARNINGS_PER_KIND, parse, parse_bytes};

/// A parsed ALCDEF file: its lightcurve blocks in file order and what was found wrong but
/// tolerated.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Alcdef {
    /// The lightcurve blocks, in file order (blocks without data included).
    pub blocks: Vec<AlcdefBlock>,
    /// Tolerated deviations from the standard, sorted by line (whole-file ones, line 0, first).
    pub warnings: Vec<AlcdefWarning>,
}

/// A deviation from the standard that the reader tolerated.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct AlcdefWarning {
    /// 1-based line of the file the warning is about; 0 for the whole file.
    pub line: usize,
    /// What was found and what the reader did about it.
    pub message: String,
}

/// One lightcurve block: `STARTMETADATA` ... `ENDMETADATA`, its `DATA` lines, `ENDDATA`.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct AlcdefBlock {
    /// 1-based line of the block's `STARTMETADATA`.
    pub start_line: usize,
    /// The block's metadata, known keywords decoded.
    pub metadata: AlcdefMetadata,
    /// The block's data points in file order.
    pub points: Vec<AlcdefPoint>,
}

/// One `DATA=JD|MAG|MAGERR|AIRMASS` line.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct AlcdefPoint {
    /// 1-based line of the `DATA` line.
    pub line: usize,
    /// Julian Date (UT, mid-exposure, days) as written: in the observer's frame unless the block
    /// says `LTCAPP=AVERAGE` or `POINT` (then light-time corrected, `JD_asteroid`).
    pub jd: f64,
    /// Magnitude (mag) in the block's `MAGBAND`, as written (no `MAGADJUST`, no `UCORMAG`).
    pub mag: f64,
    /// 1-sigma magnitude error (mag, non-negative), if given.
    pub mag_err: Option<f64>,
    /// Airmass, if given.
    pub airmass: Option<f64>,
}

/// The metadata of a block: the keywords a lightcurve tool must honour, decoded, and every
/// metadata line as written.
///
/// Optional strings are `None` when the keyword is missing or its value is empty. When a keyword
/// is repeated, the last occurrence is used (with a warning if the values differ).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct AlcdefMetadata {
    /// `OBJECTNUMBER`: the MPC number; `None` if missing, not an integer (warned) or 0 (the
    /// standard's value for an unnumbered object).
    pub object_number: Option<u64>,
    /// `OBJECTNAME` (empty if missing).
    pub object_name: String,
    /// `MPCDESIG`, the MPC designation (required for unnumbered objects).
    pub mpc_desig: Option<String>,
    /// `SESSIONDATE`, `yyyy-mm-dd` (UT date of the session's mid-time), as written.
    pub session_date: Option<String>,
    /// `SESSIONTIME`, `hh:mm:ss` (UT session mid-time), as written.
    pub session_time: Option<String>,
    /// `FILTER` as written (`B V R I SU SG SR SI SZ`, `C` = clear).
    pub filter: Option<String>,
    /// `MAGBAND`, the band of the magnitudes, as written.
    pub mag_band: Option<String>,
    /// `DIFFERMAGS`: `Some(true)` for differential magnitudes; `None` if missing or not
    /// `TRUE`/`FALSE` (warned).
    pub differ_mags: Option<bool>,
    /// `STANDARD` upper-cased: `NONE`, `INTERNAL` (calibrated to an internal system) or
    /// `TRANSFORMED` (to a standard system).
    pub standard: Option<String>,
    /// `LTCTYPE`: the kind of light-time correction (`NONE` if missing).
    pub ltc_type: LtcType,
    /// `LTCAPP`: whether and how the light-time correction was applied to the JDs (`NONE` if
    /// missing).
    pub ltc_app: LtcApp,
    /// `LTCDAYS`, the light time (days) with the standard's sign: `JD_asteroid = JD_earth +
    /// LTCDAYS`, `LTCDAYS = -0.005772 * Delta` (Delta in AU), so it is negative.
    pub ltc_days: Option<f64>,
    /// `REDUCEDMAGS`: whether the magnitudes are already reduced to unit distances (`NONE` if
    /// missing).
    pub reduced_mags: ReducedMags,
    /// `UCORMAG` (mag): `-5 log10(r * Delta)` (r, Delta in AU) at the session time, to add to
    /// magnitudes at the observed distances to reduce them to r = Delta = 1 AU.
    pub ucor_mag: Option<f64>,
    /// `MAGADJUST` (mag): to add to the magnitudes to get the correct values.
    pub mag_adjust: Option<f64>,
    /// `DELIMITER` of the data lines (`PIPE` if missing, warned).
    pub delimiter: Delimiter,
    /// Every metadata line of the block in file order (known or unknown keywords, repeated
    /// keywords such as `COMMENT` included); markers and `DATA` lines are not included.
    pub keywords: Vec<Keyword>,
}

/// One `KEYWORD=value` metadata line.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct Keyword {
    /// 1-based line of the file.
    pub line: usize,
    /// The keyword, upper-cased (ASCII letters, digits and `_`).
    pub key: String,
    /// The value with surrounding blanks removed (non-ASCII bytes decoded lossily, warned).
    pub value: String,
}

impl AlcdefMetadata {
    /// The value of the last occurrence of `key` (compared case-insensitively), if any.
    ///
    /// ```
    /// let text = "STARTMETADATA\nLCBLOCKID=19597\nDELIMITER=PIPE\nENDMETADATA\n";
    /// let file = tumble::alcdef::parse(text)?;
    /// assert_eq!(file.blocks[0].metadata.get("lcblockid"), Some("19597"));
    /// # Ok::<(), tumble::alcdef::AlcdefError>(())
    /// ```
    pub fn get(&self, key: &str) -> Option<&str> {
        let key = key.trim();
        self.keywords
            .iter()
            .rev()
            .find(|k| k.key.eq_ignore_ascii_case(key))
            .map(|k| k.value.as_str())
    }

    /// Whether the magnitudes are on a calibrated (not differential) system, so blocks of
    /// different nights can share one zero point: `DIFFERMAGS=FALSE` and `STANDARD` is
    /// `INTERNAL` or `TRANSFORMED`.
    pub fn is_calibrated(&self) -> bool {
        self.differ_mags == Some(false)
            && matches!(self.standard.as_deref(), Some("INTERNAL" | "TRANSFORMED"))
    }

    /// Whether the magnitudes are on a standard photometric system (`DIFFERMAGS=FALSE`,
    /// `STANDARD=TRANSFORMED`), the only case where [`ZeroPoint::Auto`] fixes the zero point: an
    /// `INTERNAL` system is the observer's own, and its nights still differ by 0.01-0.05 mag
    /// (Zachia's four nights do), which a fixed zero point would read as variation.
    pub fn is_standard_system(&self) -> bool {
        self.differ_mags == Some(false) && self.standard.as_deref() == Some("TRANSFORMED")
    }
}

/// `LTCTYPE`: the kind of light-time correction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "UPPERCASE")]
pub enum LtcType {
    /// `NONE`.
    #[default]
    None,
    /// `LIGHTTIME`.
    LightTime,
}

/// `LTCAPP`: how the light-time correction was applied to the JDs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "UPPERCASE")]
pub enum LtcApp {
    /// `NONE`: JDs are in the observer's frame (`LTCDAYS`, if given, is for the user to apply).
    #[default]
    None,
    /// `AVERAGE`: one constant `LTCDAYS` was added to every JD of the block.
    Average,
    /// `POINT`: each JD was corrected with its own light time.
    Point,
}

/// `REDUCEDMAGS`: whether the magnitudes were reduced to unit distances with `UCORMAG`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "UPPERCASE")]
pub enum ReducedMags {
    /// `NONE`: magnitudes at the observed distances.
    #[default]
    None,
    /// `AVERAGE`: one `UCORMAG` was added to every magnitude of the block.
    Average,
    /// `POINT`: each magnitude was reduced with its own distances.
    Point,
}

/// `DELIMITER`: the field separator of the data lines.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "UPPERCASE")]
pub enum Delimiter {
    /// `PIPE`: `|`.
    #[default]
    Pipe,
    /// `TAB`: a horizontal tab.
    Tab,
}

impl LtcType {
    /// The standard's spelling (`NONE`, `LIGHTTIME`).
    pub fn as_str(self) -> &'static str {
        match self {
            LtcType::None => "NONE",
            LtcType::LightTime => "LIGHTTIME",
        }
    }
}

impl LtcApp {
    /// The standard's spelling (`NONE`, `AVERAGE`, `POINT`).
    pub fn as_str(self) -> &'static str {
        match self {
            LtcApp::None => "NONE",
            LtcApp::Average => "AVERAGE",
            LtcApp::Point => "POINT",
        }
    }
}

impl ReducedMags {
    /// The standard's spelling (`NONE`, `AVERAGE`, `POINT`).
    pub fn as_str(self) -> &'static str {
        match self {
            ReducedMags::None => "NONE",
            ReducedMags::Average => "AVERAGE",
            ReducedMags::Point => "POINT",
        }
    }
}

impl Delimiter {
    /// The standard's spelling (`PIPE`, `TAB`).
    pub fn as_str(self) -> &'static str {
        match self {
            Delimiter::Pipe => "PIPE",
            Delimiter::Tab => "TAB",
        }
    }

    /// The separator character (`|` or a tab).
    pub fn as_char(self) -> char {
        match self {
            Delimiter::Pipe => '|',
            Delimiter::Tab => '\t',
        }
    }
}

/// Why a file could not be read or its blocks combined, with the 1-based line it is about
/// (0 when it is about the whole file).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("line {line}: {message}")]
pub struct AlcdefError {
    /// 1-based line of the file; 0 for the whole file.
    pub line: usize,
    /// What is wrong.
    pub message: String,
}

impl AlcdefError {
    pub(crate) fn new(line: usize, message: impl Into<String>) -> AlcdefError {
        AlcdefError {
            line,
            message: message.into(),
        }
    }
}

/// How blocks are put on one zero point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
pub enum ZeroPoint {
    /// Per block: [`ZeroPoint::Fixed`] for a block on a standard system
    /// ([`is_standard_system`](AlcdefMetadata::is_standard_system)), [`ZeroPoint::Fit`] otherwise.
    #[default]
    Auto,
    /// Every block's zero point is arbitrary: a constant magnitude offset per block is to be
    /// fitted by the consumer (`fit_offset = true` everywhere).
    Fit,
    /// Every block's magnitudes are taken as on one common system (`fit_offset = false`
    /// everywhere).
    Fixed,
}

/// Options of [`combine`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct CombineOptions {
    /// How blocks are put on one zero point (default [`ZeroPoint::Auto`]).
    pub zero_point: ZeroPoint,
    /// Bring times to the asteroid frame by adding `LTCDAYS` to the JDs of blocks with
    /// `LTCAPP=NONE` (default `true`).
    pub light_time: bool,
    /// Add `UCORMAG` to the magnitudes of blocks with `REDUCEDMAGS=NONE`, reducing them to unit
    /// distances (default `true`).
    pub reduce_to_unit_distance: bool,
}

impl Default for CombineOptions {
    fn default() -> CombineOptions {
        CombineOptions {
            zero_point: ZeroPoint::Auto,
            light_time: true,
            reduce_to_unit_distance: true,
        }
    }
}

/// The points of all blocks (with data) of one object, corrected, in file order.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Combined {
    /// Times (JD, days): `JD + light_time_added_days` of the point's block.
    pub t_jd: Vec<f64>,
    /// Magnitudes (mag): `MAG + mag_adjust_mag + reduction_mag` of the point's block.
    pub mag: Vec<f64>,
    /// Magnitude errors (mag): `Some` only if every point has a positive finite `MAGERR` (else
    /// `None` and a note says why).
    pub mag_err: Option<Vec<f64>>,
    /// For each point, the index into [`Combined::blocks`] (not into [`Alcdef::blocks`]: blocks
    /// without data are skipped; [`BlockSummary::index`] maps back to the file).
    pub block: Vec<usize>,
    /// One summary per combined block, in file order.
    pub blocks: Vec<BlockSummary>,
    /// What was done, once per kind, naming the blocks; notes starting with `warning:` flag
    /// combinations that may bias the result (mixed time frames, bands or distances).
    pub notes: Vec<String>,
}

/// Whether `bytes` look like ALCDEF: a `STARTMETADATA` line among the first 200 lines of the
/// first 64 KiB (a CSV or other table has none).
pub fn looks_like_alcdef(bytes: &[u8]) -> bool {
    let head = String::from_utf8_lossy(&bytes[..bytes.len().min(64 * 1024)]);
    head.lines()
        .take(200)
        .any(|l| l.trim().eq_ignore_ascii_case("STARTMETADATA"))
}

impl Combined {
    /// The combined points as one [`TimeSeries`] (sorted by time, stably), each point in its
    /// block with the block's zero-point flag ([`BlockSummary::fit_offset`]).
    pub fn to_series(&self) -> Result<TimeSeries, TimeSeriesError> {
        let zero_point_fitted: Vec<bool> = self.blocks.iter().map(|b| b.fit_offset).collect();
        TimeSeries::new(self.t_jd.clone(), self.mag.clone(), self.mag_err.clone())?
            .with_blocks(&self.block, &zero_point_fitted)
    }
}

/// What [`combine`] did to one block.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct BlockSummary {
    /// Index of the block in [`Alcdef::blocks`].
    pub index: usize,
    /// 1-based line of the block's `STARTMETADATA`.
    pub start_line: usize,
    /// The object: `(number) name`, the name, or the designation.
    pub object: String,
    /// `SESSIONDATE` of the block.
    pub session_date: Option<String>,
    /// `FILTER` of the block.
    pub filter: Option<String>,
    /// Number of points of the block.
    pub n_points: usize,
    /// Whether the consumer should fit a constant magnitude offset for this block (its zero
    /// point is arbitrary); `false`: its magnitudes are on the common system.
    pub fit_offset: bool,
    /// `MAGADJUST` added to the magnitudes (0 if none).
    pub mag_adjust_mag: f64,
    /// `UCORMAG` added to the magnitudes (0 if none was added).
    pub reduction_mag: f64,
    /// `LTCDAYS` added to the JDs (0 if none was added).
    pub light_time_added_days: f64,
}

//! The ALCDEF reader: one pass over the lines, a four-state machine (before the first block, in
//! a block's metadata, in its data, after `ENDDATA`), no recursion and no backtracking.

use std::borrow::Cow;

use super::{
    Alcdef, AlcdefBlock, AlcdefError, AlcdefMetadata, AlcdefPoint, AlcdefWarning, Delimiter,
    Keyword, LtcApp, LtcType, ReducedMags,
};

/// At most this many warnings of one kind (e.g. "line longer than 255 characters") are listed;
/// the others are counted in one whole-file warning (line 0).
pub const MAX_WARNINGS_PER_KIND: usize = 100;

/// The standard's maximum line length (characters, line end excluded).
const MAX_LINE_CHARS: usize = 255;

/// JDs below this (JD of MJD 0) look like MJDs or truncated JDs.
const MIN_FULL_JD: f64 = 2_400_000.5;

/// A light time above this (days; Delta > 173 AU) is suspicious.
const MAX_PLAUSIBLE_LTC_DAYS: f64 = 1.0;

/// Values quoted in messages are cut to this many characters.
const EXCERPT_CHARS: usize = 40;

/// Parse an ALCDEF file held in a string; see [`parse_bytes`] for the rules (a `&str` is always
/// valid UTF-8, but ALCDEF is ASCII: non-ASCII characters in metadata values are kept with a
/// warning, in a `DATA` line they are an error).
///
/// ```
/// use tumble::alcdef::{Delimiter, LtcApp, parse};
///
/// let text = "\
/// STARTMETADATA
/// OBJECTNUMBER=0
/// OBJECTNAME=2000 WL107
/// MPCDESIG=2000 WL107
/// SESSIONDATE=2001-01-01
/// SESSIONTIME=03:00:00
/// CONTACTNAME=J. Q. Observer
/// CONTACTINFO=[jq@example.org]
/// OBSERVERS=Observer, J. Q.
/// FILTER=R
/// MAGBAND=R
/// DIFFERMAGS=FALSE
/// STANDARD=INTERNAL
/// LTCTYPE=NONE
/// LTCAPP=NONE
/// LTCDAYS=-0.004
/// REDUCEDMAGS=NONE
/// DELIMITER=PIPE
/// ENDMETADATA
/// DATA=2451910.62500|+17.812|+0.021|1.25
/// DATA=2451910.62847|+17.905||1.24
/// ENDDATA
/// ";
/// let file = parse(text)?;
/// assert!(file.warnings.is_empty());
/// let block = &file.blocks[0];
/// assert_eq!(block.metadata.object_number, None); // 0 = unnumbered
/// assert_eq!(block.metadata.mpc_desig.as_deref(), Some("2000 WL107"));
/// assert_eq!(block.metadata.ltc_app, LtcApp::None);
/// assert_eq!(block.metadata.ltc_days, Some(-0.004));
/// assert_eq!(block.metadata.delimiter, Delimiter::Pipe);
/// assert!(block.metadata.is_calibrated());
/// assert_eq!(block.points.len(), 2);
/// assert_eq!(block.points[0].jd, 2451910.625);
/// assert_eq!(block.points[1].mag_err, None); // null field
/// assert_eq!(block.points[1].line, 21);
///
/// // Errors name the line.
/// let err = parse("STARTMETADATA\nDELIMITER=PIPE\nENDMETADATA\nDATA=2451910.6|17.x\n").unwrap_err();
/// assert_eq!(err.line, 4);
/// assert_eq!(err.to_string(), "line 4: MAG \"17.x\" is not a number");
/// # Ok::<(), tumble::alcdef::AlcdefError>(())
/// ```
pub fn parse(text: &str) -> Result<Alcdef, AlcdefError> {
    parse_bytes(text.as_bytes())
}

/// Parse an ALCDEF file from its bytes.
///
/// Lines end at CR LF, LF or CR (mixed line ends are fine); a leading UTF-8 byte-order mark is
/// skipped (warned); a UTF-16 file is an error. Each line, with surrounding blanks removed, is
/// blank (skipped), a marker (`STARTMETADATA`, `ENDMETADATA`, `ENDDATA`, any case), or
/// `KEYWORD=value` with a keyword of ASCII letters, digits and `_` (stored upper-cased) and the
/// value after the first `=` (trimmed). Non-ASCII bytes in a metadata value are decoded as UTF-8
/// with invalid sequences replaced by U+FFFD (warned); in a `DATA` line they are an error naming
/// the line and column.
///
/// A block is `STARTMETADATA`, metadata lines, `ENDMETADATA`, `DATA` lines, and ends at `ENDDATA`,
/// at the next `STARTMETADATA` or at the end of the file. The known keywords are decoded at
/// `ENDMETADATA` (see [`AlcdefMetadata`]); a data line `DATA=JD<d>MAG[<d>MAGERR[<d>AIRMASS]]` is
/// split at the block's delimiter (at the other one, warned, if only that one occurs), fields
/// trimmed, one trailing empty field (trailing delimiter) dropped, empty fields null; `JD` and
/// `MAG` are required; numbers are decimal (a `+` sign and exponents accepted) and must be
/// finite; `MAGERR` must not be negative. Fields after the fourth are ignored (warned).
///
/// # Errors
///
/// An [`AlcdefError`] with the 1-based line for: a `DATA` line before `ENDMETADATA` or outside a
/// block; a metadata line before the first `STARTMETADATA`, after `ENDDATA` or after the data of
/// a block began; a misplaced marker (`STARTMETADATA` or `ENDDATA` inside metadata, a second
/// `ENDMETADATA`); a line that is neither a marker nor `KEYWORD=value`; missing `JD` or `MAG`; a
/// `JD`, `MAG`, `MAGERR` or `AIRMASS` that is not a finite number; a negative `MAGERR`; non-ASCII
/// bytes in a `DATA` line; an unknown `DELIMITER`, `LTCTYPE`, `LTCAPP` or `REDUCEDMAGS` value; an
/// `LTCDAYS`, `UCORMAG` or `MAGADJUST` that is not a finite number; S-ALCDEF (`STARTBLOCK`,
/// `STARTDATA`, `ENDBLOCK`), which is not supported; the end of the file inside metadata (the
/// line of that block's `STARTMETADATA`); a file with no block at all (line 0).
pub fn parse_bytes(bytes: &[u8]) -> Result<Alcdef, AlcdefError> {
    if bytes.starts_with(&[0xFF, 0xFE]) || bytes.starts_with(&[0xFE, 0xFF]) {
        return Err(AlcdefError::new(
            1,
            "the file is UTF-16 encoded (byte-order mark FF FE or FE FF); ALCDEF files are ASCII",
        ));
    }
    let mut parser = Parser::default();
    let body = match bytes.strip_prefix(&[0xEF, 0xBB, 0xBF]) {
        Some(rest) => {
            parser.sink.warn(Kind::Bom, 1, || {
                "UTF-8 byte-order mark skipped (ALCDEF files are ASCII)".to_owned()
            });
            rest
        }
        None => bytes,
    };
    let mut n_lines = 0;
    for (index, raw) in Lines(body).enumerate() {
        n_lines = index + 1;
        parser.line(n_lines, raw)?;
    }
    parser.finish(n_lines)
}

/// The lines of a byte string, without their CR LF, LF or CR ends. A final line end does not
/// start another line.
struct Lines<'a>(&'a [u8]);

impl<'a> Iterator for Lines<'a> {
    type Item = &'a [u8];

    fn next(&mut self) -> Option<&'a [u8]> {
        if self.0.is_empty() {
            return None;
        }
        let rest = self.0;
        match rest.iter().position(|&b| b == b'\n' || b == b'\r') {
            None => {
                self.0 = &[];
                Some(rest)
            }
            Some(end) => {
                let (line, tail) = rest.split_at(end);
                let skip = if tail.starts_with(b"\r\n") { 2 } else { 1 };
                self.0 = tail.get(skip..).unwrap_or_default();
                Some(line)
            }
        }
    }
}

/// Kinds of warnings, each capped at [`MAX_WARNINGS_PER_KIND`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Bom,
    LongLine,
    NonAscii,
    StrayEndData,
    MissingDelimiter,
    MissingKeywords,
    BadValue,
    Inconsistent,
    Repeated,
    ExtraFields,
    OtherDelimiter,
    MjdLike,
    FewPoints,
    Unterminated,
}

impl Kind {
    const ALL: [Kind; 14] = [
        Kind::Bom,
        Kind::LongLine,
        Kind::NonAscii,
        Kind::StrayEndData,
        Kind::MissingDelimiter,
        Kind::MissingKeywords,
        Kind::BadValue,
        Kind::Inconsistent,
        Kind::Repeated,
        Kind::ExtraFields,
        Kind::OtherDelimiter,
        Kind::MjdLike,
        Kind::FewPoints,
        Kind::Unterminated,
    ];

    fn describe(self) -> &'static str {
        match self {
            Kind::Bom => "byte-order mark",
            Kind::LongLine => "lines longer than 255 characters",
            Kind::NonAscii => "non-ASCII bytes in metadata values",
            Kind::StrayEndData => "ENDDATA outside a block",
            Kind::MissingDelimiter => "DELIMITER missing (PIPE assumed)",
            Kind::MissingKeywords => "missing required keywords",
            Kind::BadValue => "malformed metadata values",
            Kind::Inconsistent => "inconsistent metadata",
            Kind::Repeated => "keywords repeated with different values",
            Kind::ExtraFields => "more than 4 data fields",
            Kind::OtherDelimiter => "the other delimiter in data lines",
            Kind::MjdLike => "JDs that look like MJDs",
            Kind::FewPoints => "blocks with fewer than 2 data lines",
            Kind::Unterminated => "a last block without ENDDATA",
        }
    }
}

/// The warnings, capped per kind.
#[derive(Debug, Default)]
struct Sink {
    list: Vec<AlcdefWarning>,
    counts: [usize; Kind::ALL.len()],
}

impl Sink {
    /// Record a warning; the message is only built if it is listed.
    fn warn(&mut self, kind: Kind, line: usize, message: impl FnOnce() -> String) {
        let Some(count) = self.counts.get_mut(kind as usize) else {
            return;
        };
        *count += 1;
        if *count <= MAX_WARNINGS_PER_KIND {
            self.list.push(AlcdefWarning {
                line,
                message: message(),
            });
        }
    }

    /// The listed warnings and one line-0 warning per kind for those not listed, sorted by line.
    fn finish(mut self) -> Vec<AlcdefWarning> {
        for (kind, &count) in Kind::ALL.iter().zip(&self.counts) {
            if count > MAX_WARNINGS_PER_KIND {
                self.list.push(AlcdefWarning {
                    line: 0,
                    message: format!(
                        "{} more warnings of one kind not listed ({}; {count} in all)",
                        count - MAX_WARNINGS_PER_KIND,
                        kind.describe()
                    ),
                });
            }
        }
        self.list.sort_by_key(|w| w.line);
        self.list
    }
}

/// A block whose metadata is being read.
#[derive(Debug)]
struct MetaBuilder {
    start_line: usize,
    keywords: Vec<Keyword>,
}

/// A block whose data is being read.
#[derive(Debug)]
struct DataBuilder {
    start_line: usize,
    end_meta_line: usize,
    metadata: AlcdefMetadata,
    points: Vec<AlcdefPoint>,
    /// The first point with a JD that looks like an MJD (line, JD), and how many there are.
    mjd_first: Option<(usize, f64)>,
    mjd_count: usize,
}

/// Where the reader is.
#[derive(Debug, Default)]
enum Phase {
    /// Before the first `STARTMETADATA`.
    #[default]
    Start,
    /// Between `STARTMETADATA` and `ENDMETADATA`.
    Metadata(MetaBuilder),
    /// After `ENDMETADATA`, until `ENDDATA`, `STARTMETADATA` or the end of the file.
    Data(Box<DataBuilder>),
    /// After `ENDDATA` (line), before the next `STARTMETADATA`.
    After(usize),
}

#[derive(Debug, Default)]
struct Parser {
    phase: Phase,
    blocks: Vec<AlcdefBlock>,
    sink: Sink,
    /// Blocks closed by `ENDDATA` (many exports write none, so only a file that uses it can
    /// be seen to be cut short).
    ended_by_enddata: usize,
}

const MARKERS: [&[u8]; 3] = [b"STARTMETADATA", b"ENDMETADATA", b"ENDDATA"];
const S_ALCDEF_MARKERS: [&[u8]; 3] = [b"STARTBLOCK", b"ENDBLOCK", b"STARTDATA"];

impl Parser {
    fn line(&mut self, line: usize, raw: &[u8]) -> Result<(), AlcdefError> {
        if raw.len() > MAX_LINE_CHARS {
            self.sink.warn(Kind::LongLine, line, || {
                format!(
                    "the line has {} characters; ALCDEF lines have at most {MAX_LINE_CHARS}",
                    raw.len()
                )
            });
        }
        let lead = raw.len() - raw.trim_ascii_start().len();
        let trimmed = raw.trim_ascii();
        if trimmed.is_empty() {
            return Ok(());
        }
        let Some(eq) = trimmed.iter().position(|&b| b == b'=') else {
            return self.marker(line, trimmed);
        };
        let (key, rest) = trimmed.split_at(eq);
        let value = rest.get(1..).unwrap_or_default();
        let key = key.trim_ascii();
        if key.eq_ignore_ascii_case(b"DATA") {
            return self.data(line, value, lead + eq + 1);
        }
        self.keyword(line, key, value, trimmed)
    }

    fn marker(&mut self, line: usize, word: &[u8]) -> Result<(), AlcdefError> {
        if word.eq_ignore_ascii_case(b"STARTMETADATA") {
            self.start_metadata(line)
        } else if word.eq_ignore_ascii_case(b"ENDMETADATA") {
            self.end_metadata(line)
        } else if word.eq_ignore_ascii_case(b"ENDDATA") {
            self.end_data(line)
        } else if S_ALCDEF_MARKERS
            .iter()
            .any(|m| word.eq_ignore_ascii_case(m))
        {
            Err(AlcdefError::new(
                line,
                format!(
                    "S-ALCDEF (simple upload format) is not supported: {} marks an S-ALCDEF \
                     block; convert the file to ALCDEF (STARTMETADATA ... ENDMETADATA, DATA= \
                     lines with full JDs, ENDDATA)",
                    String::from_utf8_lossy(word).to_ascii_uppercase()
                ),
            ))
        } else {
            Err(not_a_line(line, word))
        }
    }

    fn start_metadata(&mut self, line: usize) -> Result<(), AlcdefError> {
        match std::mem::take(&mut self.phase) {
            Phase::Metadata(b) => {
                return Err(AlcdefError::new(
                    line,
                    format!(
                        "STARTMETADATA inside the metadata of the block starting at line {} \
                         (ENDMETADATA missing)",
                        b.start_line
                    ),
                ));
            }
            Phase::Data(b) => self.close(b),
            Phase::Start | Phase::After(_) => {}
        }
        self.phase = Phase::Metadata(MetaBuilder {
            start_line: line,
            keywords: Vec::new(),
        });
        Ok(())
    }

    fn end_metadata(&mut self, line: usize) -> Result<(), AlcdefError> {
        match std::mem::take(&mut self.phase) {
            Phase::Metadata(b) => {
                let metadata = decode_metadata(b.start_line, b.keywords, &mut self.sink)?;
                self.phase = Phase::Data(Box::new(DataBuilder {
                    start_line: b.start_line,
                    end_meta_line: line,
                    metadata,
                    points: Vec::new(),
                    mjd_first: None,
                    mjd_count: 0,
                }));
                Ok(())
            }
            Phase::Data(b) => Err(AlcdefError::new(
                line,
                format!(
                    "a second ENDMETADATA in the block starting at line {} (the first is at line \
                     {})",
                    b.start_line, b.end_meta_line
                ),
            )),
            Phase::Start | Phase::After(_) => {
                Err(AlcdefError::new(line, "ENDMETADATA without STARTMETADATA"))
            }
        }
    }

    fn end_data(&mut self, line: usize) -> Result<(), AlcdefError> {
        match std::mem::take(&mut self.phase) {
            Phase::Data(b) => {
                self.close(b);
                self.ended_by_enddata += 1;
                self.phase = Phase::After(line);
                Ok(())
            }
            Phase::Metadata(b) => Err(AlcdefError::new(
                line,
                format!(
                    "ENDDATA inside the metadata of the block starting at line {} (ENDMETADATA \
                     missing)",
                    b.start_line
                ),
            )),
            phase @ (Phase::Start | Phase::After(_)) => {
                self.phase = phase;
                self.sink.warn(Kind::StrayEndData, line, || {
                    "ENDDATA outside a block ignored".to_owned()
                });
                Ok(())
            }
        }
    }

    fn keyword(
        &mut self,
        line: usize,
        key: &[u8],
        value: &[u8],
        whole: &[u8],
    ) -> Result<(), AlcdefError> {
        if key.is_empty() || !key.iter().all(|&b| b.is_ascii_alphanumeric() || b == b'_') {
            return Err(not_a_line(line, whole));
        }
        let key: String = key
            .iter()
            .map(|&b| char::from(b.to_ascii_uppercase()))
            .collect();
        if MARKERS
            .iter()
            .chain(&S_ALCDEF_MARKERS)
            .any(|m| m.eq_ignore_ascii_case(key.as_bytes()))
        {
            return Err(AlcdefError::new(
                line,
                format!("{key} is a marker: it stands alone on its line, without '='"),
            ));
        }
        match &mut self.phase {
            Phase::Metadata(b) => {
                let value = value.trim_ascii();
                let text = String::from_utf8_lossy(value);
                if !value.is_ascii() {
                    let replaced = matches!(text, Cow::Owned(_));
                    self.sink.warn(Kind::NonAscii, line, || {
                        format!(
                            "non-ASCII bytes in the {key} value (ALCDEF files are ASCII); {}",
                            if replaced {
                                "invalid UTF-8 replaced by U+FFFD"
                            } else {
                                "kept as UTF-8"
                            }
                        )
                    });
                }
                b.keywords.push(Keyword {
                    line,
                    key,
                    value: text.into_owned(),
                });
                Ok(())
            }
            Phase::Start => Err(AlcdefError::new(
                line,
                format!("{key}= before the first STARTMETADATA: metadata belongs in a block"),
            )),
            Phase::Data(b) => Err(AlcdefError::new(
                line,
                format!(
                    "metadata keyword {key} after the data of the block starting at line {} \
                     began (ENDMETADATA at line {}); a new block starts with STARTMETADATA",
                    b.start_line, b.end_meta_line
                ),
            )),
            Phase::After(end) => Err(AlcdefError::new(
                line,
                format!(
                    "{key}= outside a block (after ENDDATA at line {end}); a new block starts \
                     with STARTMETADATA"
                ),
            )),
        }
    }

    fn data(&mut self, line: usize, value: &[u8], offset: usize) -> Result<(), AlcdefError> {
        match &mut self.phase {
            Phase::Data(b) => {
                let point = parse_point(line, value, offset, b.metadata.delimiter, &mut self.sink)?;
                if point.jd < MIN_FULL_JD {
                    b.mjd_count += 1;
                    b.mjd_first.get_or_insert((line, point.jd));
                }
                b.points.push(point);
                Ok(())
            }
            Phase::Start => Err(AlcdefError::new(line, "DATA line before any STARTMETADATA")),
            Phase::Metadata(b) => Err(AlcdefError::new(
                line,
                format!(
                    "DATA line before ENDMETADATA in the block starting at line {}",
                    b.start_line
                ),
            )),
            Phase::After(end) => Err(AlcdefError::new(
                line,
                format!(
                    "DATA line after ENDDATA (line {end}), outside any block; a block starts \
                     with STARTMETADATA"
                ),
            )),
        }
    }

    /// End a block: its data warnings, then store it.
    fn close(&mut self, b: Box<DataBuilder>) {
        let n = b.points.len();
        if n < 2 {
            self.sink.warn(Kind::FewPoints, b.start_line, || {
                format!(
                    "the block has {n} DATA line{}; the standard asks for at least 2",
                    if n == 1 { "" } else { "s" }
                )
            });
        }
        if let Some((line, jd)) = b.mjd_first {
            let count = b.mjd_count;
            self.sink.warn(Kind::MjdLike, line, || {
                format!(
                    "JD {jd} looks like an MJD or a truncated JD (full JDs are above \
                     {MIN_FULL_JD}); {count} of the block's {n} points are below; kept as given"
                )
            });
        }
        self.blocks.push(AlcdefBlock {
            start_line: b.start_line,
            metadata: b.metadata,
            points: b.points,
        });
    }

    fn finish(mut self, n_lines: usize) -> Result<Alcdef, AlcdefError> {
        match std::mem::take(&mut self.phase) {
            Phase::Metadata(b) => {
                return Err(AlcdefError::new(
                    b.start_line,
                    format!(
                        "end of file (line {n_lines}) inside the metadata of the block starting \
                         at line {}: ENDMETADATA missing",
                        b.start_line
                    ),
                ));
            }
            Phase::Data(b) => {
                // A file cut at a line boundary looks like this; one whose other blocks end with
                // ENDDATA is then likely cut.
                let (start, n, ended) = (b.start_line, b.points.len(), self.ended_by_enddata);
                if ended > 0 {
                    self.sink.warn(Kind::Unterminated, n_lines, || {
                        format!(
                            "the file ends inside the data of the block starting at line {start} \
                             ({n} points) without the ENDDATA that ends its other {ended} \
                             block{}: the file may be cut short; its points are kept",
                            if ended == 1 { "" } else { "s" }
                        )
                    });
                }
                self.close(b);
            }
            Phase::Start | Phase::After(_) => {}
        }
        if self.blocks.is_empty() {
            return Err(AlcdefError::new(
                0,
                if n_lines == 0 {
                    "the file is empty: no lightcurve block"
                } else {
                    "no lightcurve block: the file has no STARTMETADATA line"
                },
            ));
        }
        Ok(Alcdef {
            blocks: self.blocks,
            warnings: self.sink.finish(),
        })
    }
}

/// The error for a line that is neither a marker nor `KEYWORD=value`.
fn not_a_line(line: usize, text: &[u8]) -> AlcdefError {
    AlcdefError::new(
        line,
        format!(
            "expected KEYWORD=value or a marker (STARTMETADATA, ENDMETADATA, ENDDATA), found {}",
            quote(&String::from_utf8_lossy(text))
        ),
    )
}

/// A value quoted for a message, cut to [`EXCERPT_CHARS`] characters.
fn quote(s: &str) -> String {
    match s.char_indices().nth(EXCERPT_CHARS) {
        Some((cut, _)) => format!(
            "{:?}... ({} bytes)",
            s.get(..cut).unwrap_or_default(),
            s.len()
        ),
        None => format!("{s:?}"),
    }
}

/// One data line's value (after `DATA=`); `offset` is the 0-based column of its first byte.
fn parse_point(
    line: usize,
    value: &[u8],
    offset: usize,
    delimiter: Delimiter,
    sink: &mut Sink,
) -> Result<AlcdefPoint, AlcdefError> {
    if let Some(pos) = value.iter().position(|b| !b.is_ascii()) {
        let byte = value.get(pos).copied().unwrap_or_default();
        return Err(AlcdefError::new(
            line,
            format!(
                "non-ASCII byte 0x{byte:02X} at column {} of a DATA line; data lines must be ASCII",
                offset + pos + 1
            ),
        ));
    }
    let Ok(text) = std::str::from_utf8(value) else {
        return Err(AlcdefError::new(line, "a DATA line is not ASCII"));
    };
    let declared = delimiter.as_char();
    let other = match delimiter {
        Delimiter::Pipe => Delimiter::Tab,
        Delimiter::Tab => Delimiter::Pipe,
    };
    let has_declared = text.contains(declared);
    let has_other = text.contains(other.as_char());
    let split_at_other = has_other && !has_declared;
    if has_other {
        sink.warn(Kind::OtherDelimiter, line, || {
            format!(
                "the DATA line contains the {} delimiter but the block declares DELIMITER={}; {}",
                other.as_str(),
                delimiter.as_str(),
                if split_at_other {
                    format!("fields split at {}", other.as_str())
                } else {
                    format!("fields split at {}", delimiter.as_str())
                }
            )
        });
    }
    let sep = if split_at_other {
        other.as_char()
    } else {
        declared
    };

    let mut fields = [""; 4];
    let mut n = 0;
    let mut last_empty = false;
    for (i, field) in text.split(sep).enumerate() {
        let field = field.trim_ascii();
        if let Some(slot) = fields.get_mut(i) {
            *slot = field;
        }
        last_empty = field.is_empty();
        n = i + 1;
    }
    // A trailing delimiter leaves one empty field at the end.
    let n_fields = if n > 1 && last_empty { n - 1 } else { n };
    if n_fields > 4 {
        sink.warn(Kind::ExtraFields, line, || {
            format!(
                "the DATA line has {n_fields} fields; only the first 4 (JD, MAG, MAGERR, AIRMASS) \
                 are read"
            )
        });
    }
    let [jd, mag, mag_err, airmass] = fields;
    if jd.is_empty() {
        return Err(AlcdefError::new(line, "missing JD (the first DATA field)"));
    }
    let jd = number("JD", jd, line)?;
    if mag.is_empty() {
        return Err(AlcdefError::new(
            line,
            "missing MAG (the second DATA field)",
        ));
    }
    let mag = number("MAG", mag, line)?;
    let mag_err = optional_number("MAGERR", mag_err, line)?;
    if let Some(e) = mag_err
        && e < 0.0
    {
        return Err(AlcdefError::new(
            line,
            format!("negative MAGERR {e}: an error is not negative"),
        ));
    }
    // -0 becomes +0.
    let mag_err = mag_err.map(|e| e + 0.0);
    let airmass = optional_number("AIRMASS", airmass, line)?;
    Ok(AlcdefPoint {
        line,
        jd,
        mag,
        mag_err,
        airmass,
    })
}

/// A finite number, or an error naming the field.
fn number(field: &str, s: &str, line: usize) -> Result<f64, AlcdefError> {
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(AlcdefError::new(
            line,
            format!("{field} {} is not a finite number", quote(s)),
        )),
        Err(_) => Err(AlcdefError::new(
            line,
            format!("{field} {} is not a number", quote(s)),
        )),
    }
}

/// `None` for an empty field, else [`number`].
fn optional_number(field: &str, s: &str, line: usize) -> Result<Option<f64>, AlcdefError> {
    if s.is_empty() {
        Ok(None)
    } else {
        number(field, s, line).map(Some)
    }
}

/// Keywords decoded into [`AlcdefMetadata`] or required by the standard; indices into
/// [`DecodedKeys`].
const KEYS: [&str; 19] = [
    "OBJECTNUMBER",
    "OBJECTNAME",
    "MPCDESIG",
    "SESSIONDATE",
    "SESSIONTIME",
    "FILTER",
    "MAGBAND",
    "DIFFERMAGS",
    "STANDARD",
    "LTCTYPE",
    "LTCAPP",
    "LTCDAYS",
    "REDUCEDMAGS",
    "UCORMAG",
    "MAGADJUST",
    "DELIMITER",
    "CONTACTNAME",
    "CONTACTINFO",
    "OBSERVERS",
];
const OBJECTNUMBER: usize = 0;
const OBJECTNAME: usize = 1;
const MPCDESIG: usize = 2;
const SESSIONDATE: usize = 3;
const SESSIONTIME: usize = 4;
const FILTER: usize = 5;
const MAGBAND: usize = 6;
const DIFFERMAGS: usize = 7;
const STANDARD: usize = 8;
const LTCTYPE: usize = 9;
const LTCAPP: usize = 10;
const LTCDAYS: usize = 11;
const REDUCEDMAGS: usize = 12;
const UCORMAG: usize = 13;
const MAGADJUST: usize = 14;
const DELIMITER: usize = 15;
const CONTACTNAME: usize = 16;
const CONTACTINFO: usize = 17;
const OBSERVERS: usize = 18;

/// Always required (DELIMITER has its own warning).
const REQUIRED: [usize; 13] = [
    OBJECTNUMBER,
    OBJECTNAME,
    SESSIONDATE,
    SESSIONTIME,
    CONTACTNAME,
    CONTACTINFO,
    OBSERVERS,
    FILTER,
    MAGBAND,
    DIFFERMAGS,
    LTCTYPE,
    LTCAPP,
    REDUCEDMAGS,
];

/// The last occurrence of each of [`KEYS`] in a block's keywords.
struct DecodedKeys<'k> {
    last: [Option<&'k Keyword>; KEYS.len()],
}

impl<'k> DecodedKeys<'k> {
    /// One pass: the last occurrence of each key, and a warning per key repeated with different
    /// values.
    fn new(keywords: &'k [Keyword], sink: &mut Sink) -> DecodedKeys<'k> {
        let mut first: [Option<&Keyword>; KEYS.len()] = [None; KEYS.len()];
        let mut last: [Option<&Keyword>; KEYS.len()] = [None; KEYS.len()];
        let mut differs: [Option<&Keyword>; KEYS.len()] = [None; KEYS.len()];
        for kw in keywords {
            let Some(i) = KEYS.iter().position(|&k| k == kw.key) else {
                continue;
            };
            if let (Some(slot_first), Some(slot_last), Some(slot_differs)) =
                (first.get_mut(i), last.get_mut(i), differs.get_mut(i))
            {
                match slot_first {
                    None => *slot_first = Some(kw),
                    Some(f) => {
                        if slot_differs.is_none() && !f.value.eq_ignore_ascii_case(&kw.value) {
                            *slot_differs = Some(kw);
                        }
                    }
                }
                *slot_last = Some(kw);
            }
        }
        for ((f, d), l) in first.iter().zip(&differs).zip(&last) {
            if let (Some(f), Some(d), Some(l)) = (f, d, l) {
                sink.warn(Kind::Repeated, d.line, || {
                    format!(
                        "{} is repeated with different values ({} at line {}, {} at line {}); the \
                         last (line {}) is used",
                        f.key,
                        quote(&f.value),
                        f.line,
                        quote(&d.value),
                        d.line,
                        l.line
                    )
                });
            }
        }
        DecodedKeys { last }
    }

    /// The last occurrence of `KEYS[i]`.
    fn get(&self, i: usize) -> Option<&'k Keyword> {
        self.last.get(i).copied().flatten()
    }

    /// The last occurrence of `KEYS[i]` if its value is not empty.
    fn value(&self, i: usize) -> Option<&'k Keyword> {
        self.get(i).filter(|k| !k.value.is_empty())
    }

    fn string(&self, i: usize) -> Option<String> {
        self.value(i).map(|k| k.value.clone())
    }
}

/// Decode the known keywords of a block (at its `ENDMETADATA`).
fn decode_metadata(
    start_line: usize,
    keywords: Vec<Keyword>,
    sink: &mut Sink,
) -> Result<AlcdefMetadata, AlcdefError> {
    let keys = DecodedKeys::new(&keywords, sink);

    let object_number = keys.value(OBJECTNUMBER).and_then(|k| {
        let digits = k.value.strip_prefix('+').unwrap_or(&k.value);
        match digits.parse::<u64>() {
            Ok(0) => None,
            Ok(n) if digits.bytes().all(|b| b.is_ascii_digit()) => Some(n),
            _ => {
                sink.warn(Kind::BadValue, k.line, || {
                    format!(
                        "OBJECTNUMBER {} is not a non-negative integer; ignored",
                        quote(&k.value)
                    )
                });
                None
            }
        }
    });
    let object_name = keys.string(OBJECTNAME).unwrap_or_default();
    let mpc_desig = keys.string(MPCDESIG);
    let session_date = keys.value(SESSIONDATE).map(|k| {
        if !is_date(&k.value) {
            sink.warn(Kind::BadValue, k.line, || {
                format!(
                    "SESSIONDATE {} is not a date yyyy-mm-dd; kept as written",
                    quote(&k.value)
                )
            });
        }
        k.value.clone()
    });
    let session_time = keys.value(SESSIONTIME).map(|k| {
        if !is_time(&k.value) {
            sink.warn(Kind::BadValue, k.line, || {
                format!(
                    "SESSIONTIME {} is not a time hh:mm:ss; kept as written",
                    quote(&k.value)
                )
            });
        }
        k.value.clone()
    });
    let filter = keys.string(FILTER);
    let mag_band = keys.string(MAGBAND);
    let differ_mags = keys.value(DIFFERMAGS).and_then(|k| {
        if k.value.eq_ignore_ascii_case("TRUE") {
            Some(true)
        } else if k.value.eq_ignore_ascii_case("FALSE") {
            Some(false)
        } else {
            sink.warn(Kind::BadValue, k.line, || {
                format!(
                    "DIFFERMAGS {} is not TRUE or FALSE; ignored (the block is treated as not \
                     calibrated)",
                    quote(&k.value)
                )
            });
            None
        }
    });
    let standard = keys.value(STANDARD).map(|k| {
        let s = k.value.to_ascii_uppercase();
        if !matches!(s.as_str(), "NONE" | "INTERNAL" | "TRANSFORMED") {
            sink.warn(Kind::BadValue, k.line, || {
                format!(
                    "STANDARD {} is not NONE, INTERNAL or TRANSFORMED (the block is treated as \
                     not calibrated)",
                    quote(&k.value)
                )
            });
        }
        s
    });
    let ltc_type = match keys.value(LTCTYPE) {
        None => LtcType::None,
        Some(k) => enumerated(
            k,
            &[("NONE", LtcType::None), ("LIGHTTIME", LtcType::LightTime)],
        )?,
    };
    let ltc_app = match keys.value(LTCAPP) {
        None => LtcApp::None,
        Some(k) => enumerated(
            k,
            &[
                ("NONE", LtcApp::None),
                ("AVERAGE", LtcApp::Average),
                ("POINT", LtcApp::Point),
            ],
        )?,
    };
    let ltc_days = meta_number(keys.value(LTCDAYS))?;
    let reduced_mags = match keys.value(REDUCEDMAGS) {
        None => ReducedMags::None,
        Some(k) => enumerated(
            k,
            &[
                ("NONE", ReducedMags::None),
                ("AVERAGE", ReducedMags::Average),
                ("POINT", ReducedMags::Point),
            ],
        )?,
    };
    let ucor_mag = meta_number(keys.value(UCORMAG))?;
    let mag_adjust = meta_number(keys.value(MAGADJUST))?;
    let delimiter = match keys.value(DELIMITER) {
        None => {
            sink.warn(Kind::MissingDelimiter, start_line, || {
                "DELIMITER missing; PIPE assumed".to_owned()
            });
            Delimiter::Pipe
        }
        Some(k) => enumerated(k, &[("PIPE", Delimiter::Pipe), ("TAB", Delimiter::Tab)])?,
    };

    // Missing required keywords, once per block (the list is only built if it is shown).
    let mut conditional: [Option<Cow<'static, str>>; 4] = [
        (object_number.is_none() && mpc_desig.is_none()).then_some(Cow::Borrowed(
            "MPCDESIG (required for an unnumbered object)",
        )),
        (differ_mags == Some(false) && standard.is_none())
            .then_some(Cow::Borrowed("STANDARD (required with DIFFERMAGS=FALSE)")),
        None,
        None,
    ];
    if ltc_app != LtcApp::None && ltc_days.is_none() {
        conditional[2] = Some(Cow::Owned(format!(
            "LTCDAYS (required with LTCAPP={})",
            ltc_app.as_str()
        )));
    }
    if reduced_mags != ReducedMags::None && ucor_mag.is_none() {
        conditional[3] = Some(Cow::Owned(format!(
            "UCORMAG (required with REDUCEDMAGS={})",
            reduced_mags.as_str()
        )));
    }
    let missing_required = REQUIRED.iter().any(|&i| keys.value(i).is_none());
    if missing_required || conditional.iter().any(Option::is_some) {
        sink.warn(Kind::MissingKeywords, start_line, || {
            let names: Vec<&str> = REQUIRED
                .iter()
                .filter(|&&i| keys.value(i).is_none())
                .filter_map(|&i| KEYS.get(i).copied())
                .chain(conditional.iter().flatten().map(|c| c.as_ref()))
                .collect();
            format!("missing or empty required keywords: {}", names.join(", "))
        });
    }

    // Consistency.
    if let (Some(differ), Some(s), Some(k)) = (differ_mags, standard.as_deref(), keys.get(STANDARD))
    {
        if !differ && s == "NONE" {
            sink.warn(Kind::Inconsistent, k.line, || {
                "DIFFERMAGS=FALSE with STANDARD=NONE (the standard pairs DIFFERMAGS=FALSE with \
                 INTERNAL or TRANSFORMED); the block is treated as not calibrated"
                    .to_owned()
            });
        } else if differ && s != "NONE" {
            sink.warn(Kind::Inconsistent, k.line, || {
                format!(
                    "DIFFERMAGS=TRUE with STANDARD={s} (differential magnitudes have \
                     STANDARD=NONE); the block is treated as not calibrated"
                )
            });
        }
    }
    if let Some(k) = keys.get(LTCAPP)
        && ltc_app != LtcApp::None
    {
        if ltc_days == Some(0.0) {
            sink.warn(Kind::Inconsistent, k.line, || {
                format!(
                    "LTCAPP={} with LTCDAYS=0 (an applied correction has LTCDAYS != 0)",
                    ltc_app.as_str()
                )
            });
        }
        if keys.value(LTCTYPE).is_some() && ltc_type == LtcType::None {
            sink.warn(Kind::Inconsistent, k.line, || {
                format!(
                    "LTCAPP={} with LTCTYPE=NONE; the JDs are taken as corrected (LTCAPP)",
                    ltc_app.as_str()
                )
            });
        }
    }
    if let (Some(d), Some(k)) = (ltc_days, keys.get(LTCDAYS)) {
        if d > 0.0 {
            sink.warn(Kind::Inconsistent, k.line, || {
                format!(
                    "LTCDAYS {d} is positive; the standard's LTCDAYS = -0.005772 Delta(AU) is \
                     negative (JD_asteroid = JD_earth + LTCDAYS); used as given"
                )
            });
        } else if d.abs() > MAX_PLAUSIBLE_LTC_DAYS {
            sink.warn(Kind::Inconsistent, k.line, || {
                format!(
                    "LTCDAYS {d} implies a distance of {:.0} AU; used as given",
                    d.abs() / 0.005772
                )
            });
        }
    }

    Ok(AlcdefMetadata {
        object_number,
        object_name,
        mpc_desig,
        session_date,
        session_time,
        filter,
        mag_band,
        differ_mags,
        standard,
        ltc_type,
        ltc_app,
        ltc_days,
        reduced_mags,
        ucor_mag,
        mag_adjust,
        delimiter,
        keywords,
    })
}

/// One of the standard's values (case-insensitive), or an error listing them.
fn enumerated<T: Copy>(k: &Keyword, values: &[(&str, T)]) -> Result<T, AlcdefError> {
    values
        .iter()
        .find(|(name, _)| k.value.eq_ignore_ascii_case(name))
        .map(|&(_, v)| v)
        .ok_or_else(|| {
            let names: Vec<&str> = values.iter().map(|&(name, _)| name).collect();
            AlcdefError::new(
                k.line,
                format!(
                    "unknown {} value {} (expected {})",
                    k.key,
                    quote(&k.value),
                    names.join(", ")
                ),
            )
        })
}

/// A metadata number (`LTCDAYS`, `UCORMAG`, `MAGADJUST`): `None` if missing or empty, an error
/// naming the keyword if it is not a finite number.
fn meta_number(k: Option<&Keyword>) -> Result<Option<f64>, AlcdefError> {
    k.map(|k| number(&k.key, &k.value, k.line)).transpose()
}

/// `yyyy-mm-dd` with a month 1-12 and a day 1-31.
fn is_date(s: &str) -> bool {
    let b = s.as_bytes();
    let digits = |r: std::ops::Range<usize>| -> Option<u32> {
        let part = b.get(r)?;
        if !part.iter().all(u8::is_ascii_digit) {
            return None;
        }
        std::str::from_utf8(part).ok()?.parse().ok()
    };
    b.len() == 10
        && b.get(4) == Some(&b'-')
        && b.get(7) == Some(&b'-')
        && digits(0..4).is_some()
        && digits(5..7).is_some_and(|m| (1..=12).contains(&m))
        && digits(8..10).is_some_and(|d| (1..=31).contains(&d))
}

/// `hh:mm:ss` with hours 0-23, minutes 0-59, seconds 0-60.
fn is_time(s: &str) -> bool {
    let b = s.as_bytes();
    let digits = |r: std::ops::Range<usize>| -> Option<u32> {
        let part = b.get(r)?;
        if !part.iter().all(u8::is_ascii_digit) {
            return None;
        }
        std::str::from_utf8(part).ok()?.parse().ok()
    };
    b.len() == 8
        && b.get(2) == Some(&b':')
        && b.get(5) == Some(&b':')
        && digits(0..2).is_some_and(|h| h < 24)
        && digits(3..5).is_some_and(|m| m < 60)
        && digits(6..8).is_some_and(|s| s <= 60)
}

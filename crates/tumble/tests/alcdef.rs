//! The ALCDEF reader and `combine`: the two real files of `shared/real-data/alcdef` (counts made
//! independently from the raw text; the real-data set, `real_data_*`, ignored unless asked for), hand-written fixtures for every error and warning with its
//! line, the tolerated variants (TAB, line ends, BOM, null fields, case, blanks), the combination
//! rules, pathological inputs against a time budget, and proptest fuzzing of the real files.

use std::time::{Duration, Instant};

use proptest::prelude::*;
use tumble::alcdef::{
    Alcdef, AlcdefError, CombineOptions, Combined, Delimiter, LtcApp, LtcType, ReducedMags,
    ZeroPoint, combine, parse, parse_bytes,
};

const ZACHIA: &str = "alcdef/ALCDEF_999_Zachia_20170614_142554.txt";
const CERES: &str = "alcdef/ALCDEF_1_Ceres.TXT";

/// Where the real-data files are: `TUMBLE_REAL_DATA`, or `shared/real-data` beside the repository.
fn real_path(rel: &str) -> std::path::PathBuf {
    match std::env::var_os("TUMBLE_REAL_DATA") {
        Some(d) => std::path::PathBuf::from(d).join(rel),
        None => std::path::Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../../shared/real-data"
        ))
        .join(rel),
    }
}

/// The bytes of a real file. The tests that call this are the real-data set (`real_data_*`,
/// ignored unless asked for): asked to run, a missing file fails them.
fn real(rel: &str) -> Vec<u8> {
    let path = real_path(rel);
    std::fs::read(&path).unwrap_or_else(|e| {
        panic!(
            "real-data test: {} is not readable ({e}); scripts/public_data.sh says where it comes \
             from",
            path.display()
        )
    })
}

/// Points per block counted from the raw text, without the reader: lines starting with `DATA=`
/// after each `STARTMETADATA`.
fn raw_counts(bytes: &[u8]) -> Vec<usize> {
    let text = String::from_utf8_lossy(bytes);
    let mut counts = Vec::new();
    for line in text.lines() {
        let line = line.trim_end_matches('\r');
        if line == "STARTMETADATA" {
            counts.push(0);
        } else if line.starts_with("DATA=") {
            *counts.last_mut().expect("DATA after a STARTMETADATA") += 1;
        }
    }
    counts
}

/// The raw `DATA=` lines (value after `DATA=`) in file order.
fn raw_data_values(bytes: &[u8]) -> Vec<String> {
    String::from_utf8_lossy(bytes)
        .lines()
        .filter_map(|l| l.trim_end_matches('\r').strip_prefix("DATA="))
        .map(str::to_owned)
        .collect()
}

/// 1-based lines of the raw `DATA=` lines.
fn raw_data_lines(bytes: &[u8]) -> Vec<usize> {
    String::from_utf8_lossy(bytes)
        .lines()
        .enumerate()
        .filter(|(_, l)| l.starts_with("DATA="))
        .map(|(i, _)| i + 1)
        .collect()
}

/// Lines of a byte string, counted independently of the reader: CR LF, LF and CR each end a line,
/// a final unterminated segment is a line, a leading UTF-8 BOM is not part of the text.
fn count_lines(bytes: &[u8]) -> usize {
    let bytes = bytes.strip_prefix(&[0xEF, 0xBB, 0xBF]).unwrap_or(bytes);
    let mut n = 0;
    let mut i = 0;
    let mut pending = false;
    while i < bytes.len() {
        match bytes[i] {
            b'\r' => {
                n += 1;
                pending = false;
                if bytes.get(i + 1) == Some(&b'\n') {
                    i += 1;
                }
            }
            b'\n' => {
                n += 1;
                pending = false;
            }
            _ => pending = true,
        }
        i += 1;
    }
    n + usize::from(pending)
}

/// 1-based line of the first line equal to `wanted` in `text` (split at LF).
fn line_of(text: &str, wanted: &str) -> usize {
    text.split('\n')
        .position(|l| l.trim_end_matches('\r') == wanted)
        .map(|i| i + 1)
        .unwrap_or_else(|| panic!("{wanted:?} not in the fixture"))
}

/// The 1-based line of the n-th (0-based) occurrence of `wanted`.
fn nth_line_of(text: &str, wanted: &str, n: usize) -> usize {
    text.split('\n')
        .enumerate()
        .filter(|(_, l)| l.trim_end_matches('\r') == wanted)
        .nth(n)
        .map(|(i, _)| i + 1)
        .unwrap_or_else(|| panic!("{wanted:?} #{n} not in the fixture"))
}

/// Every required keyword, valid values (an unnumbered object, calibrated magnitudes).
const META: &[&str] = &[
    "OBJECTNUMBER=0",
    "OBJECTNAME=2000 WL107",
    "MPCDESIG=2000 WL107",
    "SESSIONDATE=2001-01-01",
    "SESSIONTIME=03:00:00",
    "CONTACTNAME=J. Q. Observer",
    "CONTACTINFO=[jq@example.org]",
    "OBSERVERS=Observer, J. Q.",
    "FILTER=R",
    "MAGBAND=R",
    "DIFFERMAGS=FALSE",
    "STANDARD=INTERNAL",
    "LTCTYPE=NONE",
    "LTCAPP=NONE",
    "REDUCEDMAGS=NONE",
];

const DATA: &[&str] = &[
    "DATA=2451910.62500|+17.812|+0.021|1.25",
    "DATA=2451910.62847|+17.905|+0.022|1.24",
];

/// A block: STARTMETADATA, META with `replace` applied (`KEY=...` replaces the line of KEY, a
/// key alone removes it, new keys are appended), DELIMITER=PIPE unless replaced, ENDMETADATA,
/// the data, ENDDATA.
fn block(replace: &[&str], data: &[&str]) -> String {
    let mut meta: Vec<String> = META.iter().map(|s| (*s).to_owned()).collect();
    meta.push("DELIMITER=PIPE".to_owned());
    for r in replace {
        let key = r.split('=').next().unwrap_or(r);
        let pos = meta.iter().position(|m| m.split('=').next() == Some(key));
        match (pos, r.contains('=')) {
            (Some(i), true) => meta[i] = (*r).to_owned(),
            (Some(i), false) => {
                meta.remove(i);
            }
            (None, true) => meta.push((*r).to_owned()),
            (None, false) => {}
        }
    }
    let mut out = String::from("STARTMETADATA\n");
    for m in &meta {
        out.push_str(m);
        out.push('\n');
    }
    out.push_str("ENDMETADATA\n");
    for d in data {
        out.push_str(d);
        out.push('\n');
    }
    out.push_str("ENDDATA\n");
    out
}

/// `line` inserted just before the first ENDMETADATA.
fn insert_in_metadata(text: &str, line: &str) -> String {
    text.replacen("ENDMETADATA\n", &format!("{line}\nENDMETADATA\n"), 1)
}

fn err(text: &str) -> AlcdefError {
    match parse(text) {
        Ok(file) => panic!("expected an error, got {} blocks", file.blocks.len()),
        Err(e) => e,
    }
}

fn err_bytes(bytes: &[u8]) -> AlcdefError {
    match parse_bytes(bytes) {
        Ok(file) => panic!("expected an error, got {} blocks", file.blocks.len()),
        Err(e) => e,
    }
}

fn ok(text: &str) -> Alcdef {
    parse(text).unwrap_or_else(|e| panic!("unexpected error {e}"))
}

/// Asserts an error at `line` whose message contains `needle`.
fn assert_err(e: &AlcdefError, line: usize, needle: &str) {
    assert_eq!(e.line, line, "wrong line for {e}");
    assert!(
        e.message.contains(needle),
        "{e:?} does not mention {needle:?}"
    );
    assert_eq!(e.to_string(), format!("line {line}: {}", e.message));
}

/// Asserts a warning at `line` containing `needle`.
fn assert_warning(file: &Alcdef, line: usize, needle: &str) {
    assert!(
        file.warnings
            .iter()
            .any(|w| w.line == line && w.message.contains(needle)),
        "no warning at line {line} containing {needle:?}; warnings: {:#?}",
        file.warnings
    );
}

fn assert_no_warning(file: &Alcdef, needle: &str) {
    assert!(
        !file.warnings.iter().any(|w| w.message.contains(needle)),
        "unexpected warning containing {needle:?}: {:#?}",
        file.warnings
    );
}

// ---------------------------------------------------------------------------------------------
// The real files.

#[test]
#[ignore = "real data: needs ALCDEF files from ../shared/real-data (scripts/public_data.sh)"]
fn real_data_zachia_blocks_points_and_metadata() {
    let bytes = real(ZACHIA);
    let file = parse_bytes(&bytes).expect("Zachia parses");
    let counts = raw_counts(&bytes);
    assert_eq!(
        counts,
        [35, 42, 37, 12],
        "independent count of the raw text"
    );
    assert_eq!(file.blocks.len(), 4);
    let parsed: Vec<usize> = file.blocks.iter().map(|b| b.points.len()).collect();
    assert_eq!(parsed, counts);
    assert_eq!(
        file.blocks.iter().map(|b| b.start_line).collect::<Vec<_>>(),
        [1, 87, 180, 278]
    );

    // First and last points, exactly (4 fields and a trailing delimiter).
    let values = raw_data_values(&bytes);
    assert_eq!(
        values.first().map(String::as_str),
        Some("2451425.613960|13.192|0.008|1.583|")
    );
    assert_eq!(
        values.last().map(String::as_str),
        Some("2451429.662190|13.223|0.007|1.327|")
    );
    let first = file.blocks[0].points[0];
    assert_eq!(first.jd, 2451425.613960);
    assert_eq!(first.mag, 13.192);
    assert_eq!(first.mag_err, Some(0.008));
    assert_eq!(first.airmass, Some(1.583));
    assert_eq!(first.line, 51);
    assert_eq!(first.line, raw_data_lines(&bytes)[0]);
    let last = *file.blocks[3].points.last().unwrap();
    assert_eq!(last.jd, 2451429.662190);
    assert_eq!(last.mag, 13.223);
    assert_eq!(last.mag_err, Some(0.007));
    assert_eq!(last.airmass, Some(1.327));
    assert_eq!(last.line, 344);
    assert_eq!(Some(&last.line), raw_data_lines(&bytes).last());

    let m = &file.blocks[0].metadata;
    assert_eq!(m.object_number, Some(999));
    assert_eq!(m.object_name, "Zachia");
    assert_eq!(m.mpc_desig.as_deref(), Some("1923 NW"));
    assert_eq!(m.session_date.as_deref(), Some("1999-09-04"));
    assert_eq!(m.session_time.as_deref(), Some("06:00:00"));
    assert_eq!(m.filter.as_deref(), Some("C"));
    assert_eq!(m.mag_band.as_deref(), Some("R"));
    assert_eq!(m.differ_mags, Some(false));
    assert_eq!(m.standard.as_deref(), Some("INTERNAL"));
    assert_eq!(m.ltc_type, LtcType::None);
    assert_eq!(m.ltc_app, LtcApp::None);
    assert_eq!(m.ltc_days, Some(-0.006465));
    assert_eq!(m.reduced_mags, ReducedMags::None);
    assert_eq!(m.ucor_mag, Some(-1.8189));
    assert_eq!(m.mag_adjust, Some(0.0));
    assert_eq!(m.delimiter, Delimiter::Pipe);
    assert!(m.is_calibrated());
    let ltc: Vec<Option<f64>> = file.blocks.iter().map(|b| b.metadata.ltc_days).collect();
    assert_eq!(
        ltc,
        [
            Some(-0.006465),
            Some(-0.006509),
            Some(-0.006532),
            Some(-0.006558)
        ]
    );
    let ucor: Vec<Option<f64>> = file.blocks.iter().map(|b| b.metadata.ucor_mag).collect();
    assert_eq!(
        ucor,
        [Some(-1.8189), Some(-1.8322), Some(-1.8394), Some(-1.8473)]
    );
    assert!(file.blocks.iter().all(|b| b.metadata.is_calibrated()));

    // Unknown keywords kept, in file order, empty values included.
    assert_eq!(m.get("LCBLOCKID"), Some("19597"));
    assert_eq!(file.blocks[3].metadata.get("lcblockid"), Some("19600"));
    assert_eq!(m.get("COMPNAME2"), Some("210040.20 +001658.7"));
    assert_eq!(m.get("COMPMAG4"), Some("12.977"));
    assert_eq!(m.get("OBJECTRA"), Some(""));
    assert_eq!(m.get("NOSUCHKEY"), None);
    assert_eq!(
        m.keywords.len(),
        48,
        "every metadata line of the block, lines 2..=49"
    );
    assert_eq!(m.keywords[0].key, "REVISEDDATA");
    assert_eq!(m.keywords[0].line, 2);
    assert!(m.keywords.windows(2).all(|w| w[0].line < w[1].line));

    // A clean export: no warnings.
    assert!(file.warnings.is_empty(), "{:#?}", file.warnings);
}

#[test]
#[ignore = "real data: needs ALCDEF files from ../shared/real-data (scripts/public_data.sh)"]
fn real_data_ceres_blocks_points_and_metadata() {
    let bytes = real(CERES);
    let file = parse_bytes(&bytes).expect("Ceres parses");
    let counts = raw_counts(&bytes);
    assert_eq!(
        counts,
        [300, 147, 204, 465, 94],
        "independent count of the raw text"
    );
    assert_eq!(counts.iter().sum::<usize>(), 1210);
    assert_eq!(file.blocks.len(), 5);
    let parsed: Vec<usize> = file.blocks.iter().map(|b| b.points.len()).collect();
    assert_eq!(parsed, counts);
    assert_eq!(
        file.blocks.iter().map(|b| b.start_line).collect::<Vec<_>>(),
        [1, 349, 552, 820, 1357]
    );

    // 3 fields, no ENDDATA.
    let values = raw_data_values(&bytes);
    assert_eq!(
        values.first().map(String::as_str),
        Some("2455817.735937|7.328|0.004")
    );
    assert_eq!(
        values.last().map(String::as_str),
        Some("2455836.791302|-1.105|0.004")
    );
    let first = file.blocks[0].points[0];
    assert_eq!(
        (first.jd, first.mag, first.mag_err, first.airmass),
        (2455817.735937, 7.328, Some(0.004), None)
    );
    assert_eq!(first.line, 49);
    assert_eq!(first.line, raw_data_lines(&bytes)[0]);
    let last = *file.blocks[4].points.last().unwrap();
    assert_eq!(
        (last.jd, last.mag, last.mag_err, last.airmass),
        (2455836.791302, -1.105, Some(0.004), None)
    );
    assert_eq!(last.line, 1530);
    assert_eq!(Some(&last.line), raw_data_lines(&bytes).last());
    // The last point of block 0 is just before the next STARTMETADATA.
    assert_eq!(file.blocks[0].points.last().unwrap().line, 348);

    let m = &file.blocks[0].metadata;
    assert_eq!(m.object_number, Some(1));
    assert_eq!(m.object_name, "Ceres");
    assert_eq!(m.mpc_desig, None, "MPCDESIG=<blank>");
    assert_eq!(m.standard.as_deref(), Some("NONE"));
    assert_eq!(m.differ_mags, Some(false));
    assert!(!m.is_calibrated());
    assert!(file.blocks.iter().all(|b| !b.metadata.is_calibrated()));
    assert_eq!(m.ltc_days, None);
    assert_eq!(m.ucor_mag, None);
    assert_eq!(file.blocks[4].metadata.filter.as_deref(), Some("C"));
    assert_eq!(file.blocks[4].metadata.mag_band.as_deref(), Some("V"));
    assert_eq!(m.get("ALLOWSHARING"), Some("TRUE"));
    assert_eq!(m.get("LCBLOCKID"), Some("1"));
    assert_eq!(m.get("COMPNAME1"), Some("000445.58 -165021.3"));
    assert_eq!(m.get("EXPOSURE"), Some("-99"));
    // COMMENT is repeatable: all kept, `get` returns the last.
    assert_eq!(m.keywords.iter().filter(|k| k.key == "COMMENT").count(), 3);
    assert!(m.get("COMMENT").unwrap().starts_with("Original RA/Dec"));
    // EPOCH appears twice with the same value: no warning for that.
    assert_eq!(m.keywords.iter().filter(|k| k.key == "EPOCH").count(), 2);
    assert_no_warning(&file, "EPOCH is repeated");

    // The export lacks LTCTYPE and pairs DIFFERMAGS=FALSE with STANDARD=NONE.
    for b in &file.blocks {
        assert_warning(
            &file,
            b.start_line,
            "missing or empty required keywords: LTCTYPE",
        );
    }
    assert_warning(&file, 33, "DIFFERMAGS=FALSE with STANDARD=NONE");
    assert_eq!(file.warnings.len(), 10, "{:#?}", file.warnings);
}

#[test]
#[ignore = "real data: needs ALCDEF files from ../shared/real-data (scripts/public_data.sh)"]
fn real_data_zachia_combined_light_time_and_unit_distance() {
    let bytes = real(ZACHIA);
    let file = parse_bytes(&bytes).unwrap();
    let c = combine(&file, &CombineOptions::default()).unwrap();
    check_combined(&file, &c);
    assert_eq!(c.t_jd.len(), 126);
    assert_eq!(c.blocks.len(), 4);
    let b0 = &c.blocks[0];
    assert_eq!(b0.index, 0);
    assert_eq!(b0.start_line, 1);
    assert_eq!(b0.object, "(999) Zachia");
    assert_eq!(b0.session_date.as_deref(), Some("1999-09-04"));
    assert_eq!(b0.filter.as_deref(), Some("C"));
    assert_eq!(b0.n_points, 35);
    assert_eq!(b0.light_time_added_days, -0.006465);
    assert_eq!(b0.reduction_mag, -1.8189);
    assert_eq!(b0.mag_adjust_mag, 0.0);
    assert!(
        c.blocks.iter().all(|b| b.fit_offset),
        "STANDARD=INTERNAL is not a standard system: zero points fitted"
    );
    assert_eq!(c.t_jd[0], 2451425.613960 + -0.006465);
    assert!((c.t_jd[0] - 2451425.607495).abs() < 1e-9);
    assert!((c.mag[0] - (13.192 - 1.8189)).abs() < 1e-12);
    let last = c.t_jd.len() - 1;
    assert!((c.t_jd[last] - (2451429.662190 - 0.006558)).abs() < 1e-9);
    assert!((c.mag[last] - (13.223 - 1.8473)).abs() < 1e-12);
    assert_eq!(c.block[0], 0);
    assert_eq!(c.block[last], 3);
    let errs = c.mag_err.as_ref().expect("every Zachia point has an error");
    assert_eq!(errs[0], 0.008);
    assert!(
        c.notes
            .iter()
            .any(|n| n.starts_with("light time: LTCDAYS added")
                && n.contains("block 0 (line 1, 1999-09-04): -0.006465 d"))
    );
    assert!(
        c.notes
            .iter()
            .any(|n| n.contains("UCORMAG") && n.contains("-1.8189 mag"))
    );
    assert!(
        !c.notes.iter().any(|n| n.starts_with("warning:")),
        "{:#?}",
        c.notes
    );

    // Options off: nothing added, the observer frame noted.
    let raw = combine(
        &file,
        &CombineOptions {
            light_time: false,
            reduce_to_unit_distance: false,
            ..CombineOptions::default()
        },
    )
    .unwrap();
    assert_eq!(raw.t_jd[0], 2451425.613960);
    assert_eq!(raw.mag[0], 13.192);
    assert!(
        raw.blocks
            .iter()
            .all(|b| b.light_time_added_days == 0.0 && b.reduction_mag == 0.0)
    );
    assert!(raw.notes.iter().any(|n| n.contains("light_time is off")));
    assert!(
        raw.notes
            .iter()
            .any(|n| n.contains("reduce_to_unit_distance is off"))
    );
    assert!(raw.notes.iter().any(|n| n.contains("observer's frame")));
}

#[test]
#[ignore = "real data: needs ALCDEF files from ../shared/real-data (scripts/public_data.sh)"]
fn real_data_ceres_combined_offsets_fitted() {
    let bytes = real(CERES);
    let file = parse_bytes(&bytes).unwrap();
    let c = combine(&file, &CombineOptions::default()).unwrap();
    check_combined(&file, &c);
    assert_eq!(c.t_jd.len(), 1210);
    assert!(
        c.blocks.iter().all(|b| b.fit_offset),
        "STANDARD=NONE: offsets fitted"
    );
    assert!(
        c.blocks
            .iter()
            .all(|b| b.light_time_added_days == 0.0 && b.reduction_mag == 0.0)
    );
    assert_eq!(c.t_jd[0], 2455817.735937);
    assert_eq!(c.mag[1209], -1.105);
    assert_eq!(
        c.blocks.iter().map(|b| b.n_points).collect::<Vec<_>>(),
        [300, 147, 204, 465, 94]
    );
    assert!(c.notes.iter().any(|n| n.contains("observer's frame")));
    assert!(c.notes.iter().any(|n| n.contains("observed distances")));
    assert!(
        c.notes
            .iter()
            .any(|n| n.contains("offset is to be fitted for every block"))
    );
    // Forcing a fixed zero point on uncalibrated blocks in two bands is flagged.
    let fixed = combine(
        &file,
        &CombineOptions {
            zero_point: ZeroPoint::Fixed,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(fixed.blocks.iter().all(|b| !b.fit_offset));
    assert!(fixed.notes.iter().any(|n| {
        n.starts_with("warning: zero point fixed although not calibrated")
            && n.contains("for 5 blocks")
    }));
    assert!(fixed.notes.iter().any(|n| {
        n.starts_with("warning: blocks on a fixed zero point are in 2 different bands")
            && n.contains("MAGBAND V: block 4")
    }));
}

#[test]
#[ignore = "real data: needs ALCDEF files from ../shared/real-data (scripts/public_data.sh)"]
fn real_data_files_read_the_same_with_any_line_end() {
    for path in [ZACHIA, CERES] {
        let bytes = real(path);
        let reference = parse_bytes(&bytes).unwrap();
        let text = String::from_utf8(bytes).unwrap();
        let lf = text.replace("\r\n", "\n");
        let cr = lf.replace('\n', "\r");
        let mut mixed = String::new();
        for (i, line) in lf.split_inclusive('\n').enumerate() {
            let body = line.trim_end_matches('\n');
            mixed.push_str(body);
            mixed.push_str(["\r\n", "\n", "\r"][i % 3]);
        }
        let with_bom = [&[0xEF, 0xBB, 0xBF][..], lf.as_bytes()].concat();
        for variant in [lf.as_bytes(), cr.as_bytes(), mixed.as_bytes()] {
            assert_eq!(parse_bytes(variant).unwrap(), reference, "{path}");
        }
        let bom = parse_bytes(&with_bom).unwrap();
        assert_eq!(bom.blocks, reference.blocks);
        assert_warning(&bom, 1, "byte-order mark");
    }
}

// ---------------------------------------------------------------------------------------------
// Errors, each with its line.

#[test]
fn error_data_before_any_block() {
    let text = format!("DATA=2451910.6|17.8\n{}", block(&[], DATA));
    assert_err(&err(&text), 1, "DATA line before any STARTMETADATA");
}

#[test]
fn error_data_before_endmetadata() {
    let text = block(&[], DATA).replace("ENDMETADATA\n", "");
    let e = err(&text);
    assert_err(
        &e,
        line_of(&text, DATA[0]),
        "DATA line before ENDMETADATA in the block starting at line 1",
    );
}

#[test]
fn error_data_after_enddata() {
    let text = format!(
        "{}\n{}\n",
        block(&[], DATA).trim_end(),
        "DATA=2451910.7|17.9"
    );
    let e = err(&text);
    assert_err(&e, line_of(&text, "DATA=2451910.7|17.9"), "after ENDDATA");
}

#[test]
fn error_metadata_after_data_started() {
    let text = block(&[], &[DATA[0], "COMMENT=late", DATA[1]]);
    assert_err(
        &err(&text),
        line_of(&text, "COMMENT=late"),
        "metadata keyword COMMENT after the data",
    );
    // Right after ENDMETADATA, before any DATA, too.
    let text = block(&[], &["OBJECTNAME=again", DATA[0]]);
    assert_err(
        &err(&text),
        line_of(&text, "OBJECTNAME=again"),
        "metadata keyword OBJECTNAME",
    );
    // But STARTMETADATA starts a new block.
    let two = format!("{}{}", block(&[], DATA), block(&[], DATA)).replace("ENDDATA\n", "");
    assert_eq!(ok(&two).blocks.len(), 2);
}

#[test]
fn error_metadata_outside_blocks() {
    let text = format!("OBJECTNAME=x\n{}", block(&[], DATA));
    assert_err(&err(&text), 1, "before the first STARTMETADATA");
    let text = format!("{}COMMENT=after\n", block(&[], DATA));
    assert_err(
        &err(&text),
        line_of(&text, "COMMENT=after"),
        "outside a block",
    );
}

#[test]
fn error_not_keyword_nor_marker() {
    for bad in [
        "this is not a keyword",
        "BAD KEY=1",
        "=value",
        "2451910.6|17.8",
        "STARTMETADATAX",
    ] {
        let text = insert_in_metadata(&block(&[], DATA), bad);
        let e = err(&text);
        assert_err(
            &e,
            line_of(&text, bad),
            "expected KEYWORD=value or a marker",
        );
    }
    // In the data section too.
    let text = block(&[], &[DATA[0], "2451910.7|17.9"]);
    assert_err(
        &err(&text),
        line_of(&text, "2451910.7|17.9"),
        "expected KEYWORD=value",
    );
    // A marker with '='.
    let text = block(&[], &[DATA[0], "ENDDATA=1"]);
    assert_err(
        &err(&text),
        line_of(&text, "ENDDATA=1"),
        "ENDDATA is a marker",
    );
}

#[test]
fn error_missing_jd_or_mag() {
    for (bad, needle) in [
        ("DATA=", "missing JD"),
        ("DATA=|17.8|0.01", "missing JD"),
        ("DATA=   |17.8", "missing JD"),
        ("DATA=2451910.6", "missing MAG"),
        ("DATA=2451910.6|", "missing MAG"),
        ("DATA=2451910.6||0.01|1.2", "missing MAG"),
    ] {
        let text = block(&[], &[DATA[0], bad, DATA[1]]);
        assert_err(&err(&text), line_of(&text, bad), needle);
    }
}

#[test]
fn error_bad_numbers_name_the_field() {
    let cases = [
        ("DATA=2451910.6x|17.8", "JD \"2451910.6x\" is not a number"),
        ("DATA=2451910,6|17.8", "JD \"2451910,6\" is not a number"),
        ("DATA=nan|17.8", "JD \"nan\" is not a finite number"),
        ("DATA=1e999|17.8", "JD \"1e999\" is not a finite number"),
        ("DATA=2451910.6|17,8", "MAG \"17,8\" is not a number"),
        ("DATA=2451910.6|inf", "MAG \"inf\" is not a finite number"),
        (
            "DATA=2451910.6|-Infinity",
            "MAG \"-Infinity\" is not a finite number",
        ),
        ("DATA=2451910.6|17.8|abc", "MAGERR \"abc\" is not a number"),
        (
            "DATA=2451910.6|17.8|NaN",
            "MAGERR \"NaN\" is not a finite number",
        ),
        (
            "DATA=2451910.6|17.8|0.01|1.2.3",
            "AIRMASS \"1.2.3\" is not a number",
        ),
        (
            "DATA=2451910.6|17.8|0.01|1e400",
            "AIRMASS \"1e400\" is not a finite number",
        ),
        ("DATA=2451910.6|17.8|-0.01", "negative MAGERR"),
    ];
    for (bad, needle) in cases {
        let text = block(&[], &[DATA[0], DATA[1], bad]);
        assert_err(&err(&text), line_of(&text, bad), needle);
    }
    // A long value is quoted cut.
    let long = format!("DATA=2451910.6|{}x", "1".repeat(5000));
    let text = block(&[], &[&long]);
    let e = err(&text);
    assert_eq!(e.line, line_of(&text, &long));
    assert!(e.message.len() < 200, "{}", e.message);
}

#[test]
fn error_unknown_enumerated_values() {
    for bad in [
        "DELIMITER=COMMA",
        "DELIMITER=|",
        "LTCAPP=SOMETIMES",
        "REDUCEDMAGS=YES",
        "LTCTYPE=LIGHT",
    ] {
        let text = block(&[bad], DATA);
        let e = err(&text);
        let key = bad.split('=').next().unwrap();
        assert_err(&e, line_of(&text, bad), &format!("unknown {key} value"));
    }
    // The standard's values in any case.
    let text = block(
        &[
            "DELIMITER=pipe",
            "LTCAPP=average",
            "LTCDAYS=-0.01",
            "LTCTYPE=LightTime",
            "REDUCEDMAGS=Point",
            "UCORMAG=-1.0",
        ],
        DATA,
    );
    let f = ok(&text);
    let m = &f.blocks[0].metadata;
    assert_eq!(
        (m.delimiter, m.ltc_app, m.ltc_type, m.reduced_mags),
        (
            Delimiter::Pipe,
            LtcApp::Average,
            LtcType::LightTime,
            ReducedMags::Point
        )
    );
    assert!(f.warnings.is_empty(), "{:#?}", f.warnings);
    for (v, want) in [("NONE", LtcApp::None), ("POINT", LtcApp::Point)] {
        let f = ok(&block(&[&format!("LTCAPP={v}"), "LTCDAYS=-0.01"], DATA));
        assert_eq!(f.blocks[0].metadata.ltc_app, want);
    }
    for (v, want) in [
        ("NONE", ReducedMags::None),
        ("average", ReducedMags::Average),
    ] {
        let f = ok(&block(&[&format!("REDUCEDMAGS={v}"), "UCORMAG=-1"], DATA));
        assert_eq!(f.blocks[0].metadata.reduced_mags, want);
    }
}

#[test]
fn error_unparseable_correction_numbers() {
    for bad in [
        "LTCDAYS=-0.0o6",
        "UCORMAG=abc",
        "MAGADJUST=1e999",
        "LTCDAYS=nan",
    ] {
        let text = block(&[bad], DATA);
        let key = bad.split('=').next().unwrap();
        assert_err(&err(&text), line_of(&text, bad), key);
    }
    // Empty values are simply absent.
    let f = ok(&block(&["LTCDAYS=", "UCORMAG=  ", "MAGADJUST="], DATA));
    let m = &f.blocks[0].metadata;
    assert_eq!((m.ltc_days, m.ucor_mag, m.mag_adjust), (None, None, None));
}

#[test]
fn error_s_alcdef_not_supported() {
    let text = "STARTBLOCK\nOBJECTNUMBER=999\nSTARTDATA\n51425.6139|13.192\nENDDATA\nENDBLOCK\n";
    let e = err(text);
    assert_err(&e, 1, "S-ALCDEF (simple upload format) is not supported");
    let text = format!("{}startblock\n", block(&[], DATA));
    assert_err(
        &err(&text),
        line_of(&text, "startblock"),
        "S-ALCDEF (simple upload format) is not supported",
    );
    let text = block(&[], &[DATA[0], "STARTDATA"]);
    assert_err(&err(&text), line_of(&text, "STARTDATA"), "S-ALCDEF");
}

#[test]
fn error_non_ascii_in_data() {
    let text = block(&[], &[DATA[0], "DATA=2451910.6|17.8é|0.01"]);
    let e = err(&text);
    assert_err(
        &e,
        line_of(&text, "DATA=2451910.6|17.8é|0.01"),
        "non-ASCII byte 0xC3 at column 20 of a DATA line",
    );
    let mut bytes = block(&[], DATA).into_bytes();
    let at = bytes.windows(6).position(|w| w == b"17.905").unwrap();
    bytes[at + 1] = 0xFF;
    let e = err_bytes(&bytes);
    assert_err(&e, 20, "non-ASCII byte 0xFF");
}

#[test]
fn error_structure() {
    // End of file inside metadata: the line of the block's STARTMETADATA.
    let text = format!("{}STARTMETADATA\nOBJECTNAME=x\n", block(&[], DATA));
    let start = nth_line_of(&text, "STARTMETADATA", 1);
    assert_err(&err(&text), start, "ENDMETADATA missing");
    // STARTMETADATA inside metadata.
    let text = insert_in_metadata(&block(&[], DATA), "STARTMETADATA");
    assert_err(
        &err(&text),
        nth_line_of(&text, "STARTMETADATA", 1),
        "STARTMETADATA inside the metadata",
    );
    // ENDDATA inside metadata.
    let text = insert_in_metadata(&block(&[], DATA), "ENDDATA");
    assert_err(
        &err(&text),
        line_of(&text, "ENDDATA"),
        "ENDDATA inside the metadata",
    );
    // A second ENDMETADATA.
    let text = block(&[], &[DATA[0], "ENDMETADATA", DATA[1]]);
    assert_err(
        &err(&text),
        nth_line_of(&text, "ENDMETADATA", 1),
        "a second ENDMETADATA",
    );
    // ENDMETADATA with no block.
    assert_err(
        &err("\nENDMETADATA\n"),
        2,
        "ENDMETADATA without STARTMETADATA",
    );
    // No block at all.
    assert_err(&err(""), 0, "empty");
    assert_err(&err("\r\n\n  \n"), 0, "no STARTMETADATA");
    // UTF-16.
    assert_err(&err_bytes(&[0xFF, 0xFE, b'S', 0]), 1, "UTF-16");
}

// ---------------------------------------------------------------------------------------------
// Warnings, each with its line.

#[test]
fn warning_long_lines() {
    let long = format!("COMMENT={}", "x".repeat(300));
    let just = format!("COMMENT={}", "y".repeat(255 - 8));
    let text = insert_in_metadata(&insert_in_metadata(&block(&[], DATA), &long), &just);
    let f = ok(&text);
    assert_warning(&f, line_of(&text, &long), "the line has 308 characters");
    assert_eq!(
        f.warnings.len(),
        1,
        "a 255-character line is fine: {:#?}",
        f.warnings
    );
    assert_eq!(f.blocks[0].metadata.get("COMMENT"), Some(&just[8..]));
}

#[test]
fn warning_missing_delimiter() {
    let text = format!("\n{}", block(&["DELIMITER"], DATA));
    let f = ok(&text);
    assert_warning(&f, 2, "DELIMITER missing; PIPE assumed");
    assert_eq!(f.blocks[0].metadata.delimiter, Delimiter::Pipe);
    assert_eq!(f.blocks[0].points[1].mag, 17.905);
    assert_eq!(f.warnings.len(), 1);
}

#[test]
fn warning_mjd_like_jd_kept() {
    let text = block(
        &[],
        &[DATA[0], "DATA=51910.12847|17.905", "DATA=1910.2|17.9"],
    );
    let f = ok(&text);
    assert_warning(
        &f,
        line_of(&text, "DATA=51910.12847|17.905"),
        "looks like an MJD",
    );
    assert_warning(
        &f,
        line_of(&text, "DATA=51910.12847|17.905"),
        "2 of the block's 3 points",
    );
    assert_eq!(f.blocks[0].points[1].jd, 51910.12847);
    assert_eq!(f.warnings.len(), 1, "once per block");
    // A full JD just above MJD 0 is not warned.
    assert!(
        ok(&block(&[], &["DATA=2400000.6|1", "DATA=2400000.7|1"]))
            .warnings
            .is_empty()
    );
}

#[test]
fn warning_more_than_four_fields() {
    let text = block(&[], &[DATA[0], "DATA=2451910.7|17.9|0.02|1.3|99|x"]);
    let f = ok(&text);
    assert_warning(
        &f,
        line_of(&text, "DATA=2451910.7|17.9|0.02|1.3|99|x"),
        "6 fields",
    );
    let p = f.blocks[0].points[1];
    assert_eq!(
        (p.jd, p.mag, p.mag_err, p.airmass),
        (2451910.7, 17.9, Some(0.02), Some(1.3))
    );
    // A trailing delimiter is not a fifth field.
    assert!(
        ok(&block(&[], &["DATA=2451910.7|17.9|0.02|1.3|", DATA[1]]))
            .warnings
            .is_empty()
    );
}

#[test]
fn warning_other_delimiter() {
    let text = block(&[], &[DATA[0], "DATA=2451910.7\t17.9\t0.02"]);
    let f = ok(&text);
    assert_warning(
        &f,
        line_of(&text, "DATA=2451910.7\t17.9\t0.02"),
        "TAB delimiter but the block declares DELIMITER=PIPE; fields split at TAB",
    );
    assert_eq!(f.blocks[0].points[1].mag_err, Some(0.02));
    let text = block(
        &["DELIMITER=TAB"],
        &["DATA=2451910.6\t17.8", "DATA=2451910.7|17.9|0.02"],
    );
    let f = ok(&text);
    assert_warning(
        &f,
        line_of(&text, "DATA=2451910.7|17.9|0.02"),
        "PIPE delimiter but the block declares DELIMITER=TAB",
    );
    assert_eq!(f.blocks[0].points[1].mag, 17.9);
    // Both: split at the declared one, the stray one is blank around a field.
    let text = block(&[], &["DATA=2451910.7|\t17.9|0.02", DATA[1]]);
    let f = ok(&text);
    assert_warning(
        &f,
        line_of(&text, "DATA=2451910.7|\t17.9|0.02"),
        "fields split at PIPE",
    );
    assert_eq!(f.blocks[0].points[0].mag, 17.9);
}

#[test]
fn warning_missing_required_keywords_once_per_block() {
    let first = block(&["CONTACTNAME", "LTCTYPE", "OBSERVERS=   "], DATA);
    let second = block(
        &[
            "OBJECTNUMBER=12",
            "MPCDESIG",
            "DIFFERMAGS=FALSE",
            "STANDARD",
            "REDUCEDMAGS=AVERAGE",
            "LTCAPP=POINT",
        ],
        DATA,
    );
    let text = format!("{first}{second}");
    let f = ok(&text);
    let start2 = nth_line_of(&text, "STARTMETADATA", 1);
    assert_warning(
        &f,
        1,
        "missing or empty required keywords: CONTACTNAME, OBSERVERS, LTCTYPE",
    );
    assert_warning(
        &f,
        start2,
        "missing or empty required keywords: STANDARD (required with DIFFERMAGS=FALSE), LTCDAYS (required with LTCAPP=POINT), UCORMAG (required with REDUCEDMAGS=AVERAGE)",
    );
    let missing = f
        .warnings
        .iter()
        .filter(|w| w.message.contains("missing or empty"))
        .count();
    assert_eq!(missing, 2);
    // An unnumbered object needs MPCDESIG.
    let f = ok(&block(&["MPCDESIG"], DATA));
    assert_warning(&f, 1, "MPCDESIG (required for an unnumbered object)");
    // The complete fixture has no warning.
    assert!(ok(&block(&[], DATA)).warnings.is_empty());
}

#[test]
fn warning_non_ascii_metadata_is_lossy() {
    let text = block(&["OBSERVERS=Müller, J."], DATA);
    let f = ok(&text);
    assert_warning(
        &f,
        line_of(&text, "OBSERVERS=Müller, J."),
        "non-ASCII bytes in the OBSERVERS value",
    );
    assert_eq!(f.blocks[0].metadata.get("OBSERVERS"), Some("Müller, J."));
    // Latin-1 (not UTF-8): replaced.
    let mut bytes = block(&["OBSERVERS=M?ller, J."], DATA).into_bytes();
    let at = bytes.windows(2).position(|w| w == b"M?").unwrap();
    bytes[at + 1] = 0xFC;
    let f = parse_bytes(&bytes).unwrap();
    assert_warning(&f, 9, "invalid UTF-8 replaced by U+FFFD");
    assert_eq!(
        f.blocks[0].metadata.get("OBSERVERS"),
        Some("M\u{FFFD}ller, J.")
    );
    // Non-ASCII in a keyword is not a keyword.
    let text = block(&["CÖMMENT=x"], DATA);
    assert_err(
        &err(&text),
        line_of(&text, "CÖMMENT=x"),
        "expected KEYWORD=value",
    );
}

#[test]
fn warning_inconsistent_and_repeated_metadata() {
    let text = block(&["STANDARD=NONE"], DATA);
    let f = ok(&text);
    assert_warning(
        &f,
        line_of(&text, "STANDARD=NONE"),
        "DIFFERMAGS=FALSE with STANDARD=NONE",
    );
    assert!(!f.blocks[0].metadata.is_calibrated());
    let text = block(&["DIFFERMAGS=TRUE"], DATA);
    assert_warning(
        &ok(&text),
        line_of(&text, "STANDARD=INTERNAL"),
        "DIFFERMAGS=TRUE with STANDARD=INTERNAL",
    );
    let text = block(&["LTCDAYS=0.0065"], DATA);
    assert_warning(
        &ok(&text),
        line_of(&text, "LTCDAYS=0.0065"),
        "LTCDAYS 0.0065 is positive",
    );
    let text = block(&["LTCAPP=AVERAGE", "LTCDAYS=0"], DATA);
    assert_warning(&ok(&text), line_of(&text, "LTCAPP=AVERAGE"), "LTCDAYS=0");
    let text = block(&["DIFFERMAGS=maybe"], DATA);
    let f = ok(&text);
    assert_warning(&f, line_of(&text, "DIFFERMAGS=maybe"), "not TRUE or FALSE");
    assert_eq!(f.blocks[0].metadata.differ_mags, None);
    let text = block(&["OBJECTNUMBER=12a"], DATA);
    let f = ok(&text);
    assert_warning(
        &f,
        line_of(&text, "OBJECTNUMBER=12a"),
        "not a non-negative integer",
    );
    let text = block(&["SESSIONDATE=2001-13-01", "SESSIONTIME=3:00"], DATA);
    let f = ok(&text);
    assert_warning(
        &f,
        line_of(&text, "SESSIONDATE=2001-13-01"),
        "not a date yyyy-mm-dd",
    );
    assert_warning(
        &f,
        line_of(&text, "SESSIONTIME=3:00"),
        "not a time hh:mm:ss",
    );
    // Repeated with different values: the last one wins.
    let text = insert_in_metadata(&block(&[], DATA), "FILTER=V");
    let f = ok(&text);
    assert_warning(
        &f,
        line_of(&text, "FILTER=V"),
        "FILTER is repeated with different values",
    );
    assert_eq!(f.blocks[0].metadata.filter.as_deref(), Some("V"));
    assert_eq!(f.blocks[0].metadata.get("filter"), Some("V"));
}

#[test]
fn warning_few_points_and_stray_enddata() {
    let text = format!("ENDDATA\n{}{}", block(&[], &[DATA[0]]), block(&[], &[]));
    let f = ok(&text);
    assert_warning(&f, 1, "ENDDATA outside a block ignored");
    assert_warning(&f, 2, "the block has 1 DATA line");
    assert_warning(
        &f,
        nth_line_of(&text, "STARTMETADATA", 1),
        "the block has 0 DATA lines",
    );
    assert_eq!(f.blocks[1].points.len(), 0);
}

#[test]
fn warnings_are_capped_per_kind() {
    let long = format!("DATA=2451910.6|17.8|0.01|1.2|{}", "9|".repeat(200));
    let data: Vec<&str> = std::iter::repeat_n(long.as_str(), 1000).collect();
    let f = ok(&block(&[], &data));
    let long_lines = f
        .warnings
        .iter()
        .filter(|w| w.message.contains("characters; ALCDEF lines"))
        .count();
    let extra = f
        .warnings
        .iter()
        .filter(|w| w.message.contains("fields; only the first 4"))
        .count();
    assert_eq!(long_lines, tumble::alcdef::MAX_WARNINGS_PER_KIND);
    assert_eq!(extra, tumble::alcdef::MAX_WARNINGS_PER_KIND);
    assert_warning(
        &f,
        0,
        "900 more warnings of one kind not listed (lines longer than 255 characters; 1000 in all)",
    );
    assert_warning(&f, 0, "(more than 4 data fields; 1000 in all)");
    assert!(
        f.warnings.windows(2).all(|w| w[0].line <= w[1].line),
        "sorted by line"
    );
    assert_eq!(f.blocks[0].points.len(), 1000);
}

// ---------------------------------------------------------------------------------------------
// Tolerated variants.

#[test]
fn tab_delimiter() {
    let text = block(
        &["DELIMITER=TAB"],
        &[
            "DATA=2451910.6\t17.8\t0.02\t1.2",
            "DATA=2451910.7\t+17.9\t\t1.3\t",
            "DATA= 2451910.8 \t17.7",
        ],
    );
    let f = ok(&text);
    assert!(f.warnings.is_empty(), "{:#?}", f.warnings);
    let p = &f.blocks[0].points;
    assert_eq!(f.blocks[0].metadata.delimiter, Delimiter::Tab);
    assert_eq!(
        (p[0].jd, p[0].mag, p[0].mag_err, p[0].airmass),
        (2451910.6, 17.8, Some(0.02), Some(1.2))
    );
    assert_eq!(
        (p[1].mag, p[1].mag_err, p[1].airmass),
        (17.9, None, Some(1.3))
    );
    assert_eq!((p[2].jd, p[2].mag), (2451910.8, 17.7));
    // A leading tab after '=' is a null JD.
    let text = block(&["DELIMITER=TAB"], &["DATA=\t17.8\t0.02"]);
    assert_err(
        &err(&text),
        line_of(&text, "DATA=\t17.8\t0.02"),
        "missing JD",
    );
}

#[test]
fn mixed_line_endings_and_bom() {
    let lf = block(&[], DATA);
    let reference = ok(&lf);
    let mut mixed = String::from("\u{FEFF}");
    for (i, line) in lf.lines().enumerate() {
        mixed.push_str(line);
        mixed.push_str(["\r\n", "\r", "\n"][i % 3]);
    }
    let f = ok(&mixed);
    assert_eq!(f.blocks, reference.blocks, "same lines, same values");
    assert_warning(&f, 1, "byte-order mark");
    // No final line end.
    let f = ok(lf.trim_end());
    assert_eq!(f.blocks, reference.blocks);
    // CR only.
    assert_eq!(ok(&lf.replace('\n', "\r")).blocks, reference.blocks);
}

#[test]
fn null_fields_signs_and_trailing_delimiter() {
    let text = block(
        &[],
        &[
            "DATA=2451910.6|17.8||1.2",
            "DATA=2451910.6|17.8|0.02|",
            "DATA=2451910.6|17.8|||",
            "DATA=+2451910.6|+17.8|+0.02|+1.2",
            "DATA=2451910.6|-0.5|0|",
            "DATA=2451910.6|17.8|-0.0",
            "DATA= 2451910.6 | 17.8 | 0.03 ",
        ],
    );
    let f = ok(&text);
    assert!(f.warnings.is_empty(), "{:#?}", f.warnings);
    let p = &f.blocks[0].points;
    assert_eq!((p[0].mag_err, p[0].airmass), (None, Some(1.2)));
    assert_eq!((p[1].mag_err, p[1].airmass), (Some(0.02), None));
    assert_eq!((p[2].mag_err, p[2].airmass), (None, None));
    assert_eq!(
        (p[3].jd, p[3].mag, p[3].mag_err, p[3].airmass),
        (2451910.6, 17.8, Some(0.02), Some(1.2))
    );
    assert_eq!((p[4].mag, p[4].mag_err), (-0.5, Some(0.0)));
    assert!(p[5].mag_err.unwrap().is_sign_positive(), "-0 stored as +0");
    assert_eq!(
        (p[6].jd, p[6].mag, p[6].mag_err),
        (2451910.6, 17.8, Some(0.03))
    );
    assert_eq!(p[6].line, line_of(&text, "DATA= 2451910.6 | 17.8 | 0.03 "));
}

#[test]
fn case_blanks_and_blocks_without_enddata() {
    let text = "\n\nstartmetadata\n  ObjectNumber = 999 \nobjectname=  Zachia  \nMpcDesig=1923 NW\n\
                StarT=1\ndelimiter=Pipe\n  EndMetadata  \ndata=2451425.6|13.1\n\n\
                Data = 2451425.7|13.2\n\nSTARTMETADATA\nOBJECTNUMBER=+999\nENDMETADATA\n\
                DATA=2451426.6|13.3\nEndData\n\n";
    let f = ok(text);
    assert_eq!(f.blocks.len(), 2);
    let m = &f.blocks[0].metadata;
    assert_eq!(f.blocks[0].start_line, 3);
    assert_eq!(m.object_number, Some(999));
    assert_eq!(m.object_name, "Zachia");
    assert_eq!(m.keywords[0].key, "OBJECTNUMBER");
    assert_eq!(m.keywords[0].value, "999");
    assert_eq!(m.keywords[3].key, "START");
    assert_eq!(m.get("start"), Some("1"));
    assert_eq!(f.blocks[0].points.len(), 2);
    assert_eq!(f.blocks[0].points[1].line, 12);
    assert_eq!(f.blocks[1].metadata.object_number, Some(999));
    assert_eq!(f.blocks[1].points[0].line, 17);
}

#[test]
fn serializes_with_the_standard_spellings() {
    // serde_json is not a dependency of the library tests: check through the Serialize derive
    // with a tiny serializer-free probe, the Debug names and the spec spellings.
    assert_eq!(LtcType::LightTime.as_str(), "LIGHTTIME");
    assert_eq!(LtcApp::Average.as_str(), "AVERAGE");
    assert_eq!(ReducedMags::Point.as_str(), "POINT");
    assert_eq!(Delimiter::Tab.as_str(), "TAB");
    assert_eq!(Delimiter::Tab.as_char(), '\t');
    fn is_serialize<T: serde::Serialize>(_: &T) {}
    let f = ok(&block(&[], DATA));
    is_serialize(&f);
    is_serialize(&combine(&f, &CombineOptions::default()).unwrap());
    is_serialize(&CombineOptions::default());
}

// ---------------------------------------------------------------------------------------------
// combine.

#[test]
fn combine_adds_magadjust_ucormag_and_light_time() {
    let text = block(
        &["MAGADJUST=+0.10", "UCORMAG=-2.00", "LTCDAYS=-0.010"],
        DATA,
    );
    let f = ok(&text);
    let c = combine(&f, &CombineOptions::default()).unwrap();
    check_combined(&f, &c);
    assert!((c.mag[0] - (17.812 + 0.10 - 2.00)).abs() < 1e-12);
    assert!((c.t_jd[1] - (2451910.62847 - 0.010)).abs() < 1e-9);
    assert_eq!(c.blocks[0].mag_adjust_mag, 0.10);
    assert_eq!(c.blocks[0].reduction_mag, -2.0);
    assert_eq!(c.blocks[0].light_time_added_days, -0.010);
    assert!(c.blocks[0].fit_offset, "INTERNAL: fitted");
    assert_eq!(c.mag_err.as_deref(), Some(&[0.021, 0.022][..]));
    assert!(
        c.notes
            .iter()
            .any(|n| n.starts_with("MAGADJUST added") && n.contains("+0.1 mag"))
    );
    // Already reduced / already corrected: nothing added again.
    let text = block(
        &[
            "REDUCEDMAGS=AVERAGE",
            "UCORMAG=-2.00",
            "LTCAPP=AVERAGE",
            "LTCTYPE=LIGHTTIME",
            "LTCDAYS=-0.010",
        ],
        DATA,
    );
    let f = ok(&text);
    let c = combine(&f, &CombineOptions::default()).unwrap();
    assert_eq!((c.t_jd[0], c.mag[0]), (2451910.625, 17.812));
    assert_eq!(
        (c.blocks[0].reduction_mag, c.blocks[0].light_time_added_days),
        (0.0, 0.0)
    );
    assert!(
        c.notes
            .iter()
            .any(|n| n.contains("already reduced to unit distances"))
    );
    assert!(
        c.notes
            .iter()
            .any(|n| n.contains("already light-time corrected"))
    );
}

#[test]
fn combine_flags_mixed_frames_and_distances() {
    let corrected = block(&["LTCDAYS=-0.01", "UCORMAG=-2"], DATA);
    let plain = block(
        &["SESSIONDATE=2001-01-02"],
        &["DATA=2451911.6|17.8|0.02", "DATA=2451911.7|17.9|0.02"],
    );
    let text = format!("{corrected}{plain}");
    let f = ok(&text);
    let c = combine(
        &f,
        &CombineOptions {
            zero_point: ZeroPoint::Fixed,
            ..Default::default()
        },
    )
    .unwrap();
    check_combined(&f, &c);
    let start2 = nth_line_of(&text, "STARTMETADATA", 1);
    assert!(
        c.notes
            .iter()
            .any(|n| n.starts_with("warning: the result mixes time frames")
                && n.contains(&format!("block 1 (line {start2}, 2001-01-02)"))),
        "{:#?}",
        c.notes
    );
    assert!(
        c.notes.iter().any(|n| n
            .starts_with("warning: blocks on a fixed zero point mix magnitudes at unit distances")),
        "{:#?}",
        c.notes
    );
    // With fitted offsets the distance mix is absorbed (a plain note), the frame mix is not.
    let c = combine(
        &f,
        &CombineOptions {
            zero_point: ZeroPoint::Fit,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(c.blocks.iter().all(|b| b.fit_offset));
    assert!(
        c.notes
            .iter()
            .any(|n| n.starts_with("magnitudes of 1 block kept at the observed distances"))
    );
    assert!(
        c.notes
            .iter()
            .any(|n| n.starts_with("warning: the result mixes time frames"))
    );
}

#[test]
fn combine_zero_point_modes() {
    let calibrated = block(&[], DATA);
    let differential = block(&["DIFFERMAGS=TRUE", "STANDARD=NONE"], DATA);
    let standard = block(&["STANDARD=TRANSFORMED"], DATA);
    let f3 = ok(&format!("{calibrated}{differential}{standard}"));
    let auto3 = combine(&f3, &CombineOptions::default()).unwrap();
    assert_eq!(
        auto3
            .blocks
            .iter()
            .map(|b| b.fit_offset)
            .collect::<Vec<_>>(),
        [true, true, false],
        "Auto fixes only a standard (TRANSFORMED) system"
    );
    let f = ok(&format!("{calibrated}{differential}"));
    let fit = combine(
        &f,
        &CombineOptions {
            zero_point: ZeroPoint::Fit,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(fit.blocks.iter().all(|b| b.fit_offset));
    let fixed = combine(
        &f,
        &CombineOptions {
            zero_point: ZeroPoint::Fixed,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(fixed.blocks.iter().all(|b| !b.fit_offset));
    assert!(fixed.notes.iter().any(|n| {
        n.starts_with("warning: zero point fixed although not calibrated")
            && n.contains("for 1 block: block 1")
    }));
    assert_eq!(
        CombineOptions::default(),
        CombineOptions {
            zero_point: ZeroPoint::Auto,
            light_time: true,
            reduce_to_unit_distance: true
        }
    );
}

#[test]
fn combine_rejects_a_second_object() {
    let a = block(&["OBJECTNUMBER=999", "OBJECTNAME=Zachia"], DATA);
    let a2 = block(&["OBJECTNUMBER=999", "OBJECTNAME=ZACHIA "], DATA);
    let b = block(&["OBJECTNUMBER=1", "OBJECTNAME=Ceres"], DATA);
    let text = format!("{a}{a2}{b}{a}");
    let f = ok(&text);
    let e = combine(&f, &CombineOptions::default()).unwrap_err();
    assert_err(
        &e,
        nth_line_of(&text, "STARTMETADATA", 2),
        "is for (1) Ceres but block 0 (line 1) is for (999) Zachia",
    );
    // Unnumbered objects by designation.
    let x = block(&["MPCDESIG=2000 WL107"], DATA);
    let y = block(&["MPCDESIG=2000  wl107"], DATA);
    let z = block(&["MPCDESIG=1999 AB1", "OBJECTNAME=Other"], DATA);
    assert!(combine(&ok(&format!("{x}{y}")), &CombineOptions::default()).is_ok());
    let text = format!("{x}{y}{z}");
    let e = combine(&ok(&text), &CombineOptions::default()).unwrap_err();
    assert_eq!(e.line, nth_line_of(&text, "STARTMETADATA", 2));
}

#[test]
fn combine_skips_empty_blocks_and_needs_points() {
    let empty = block(&[], &[]);
    let full = block(&["SESSIONDATE=2001-01-02"], DATA);
    let text = format!("{empty}{full}");
    let f = ok(&text);
    let c = combine(&f, &CombineOptions::default()).unwrap();
    check_combined(&f, &c);
    assert_eq!(c.blocks.len(), 1);
    assert_eq!(c.blocks[0].index, 1, "index into file.blocks");
    assert_eq!(c.block, [0, 0], "index into combined.blocks");
    assert!(
        c.notes
            .iter()
            .any(|n| n == "skipped 1 block without data: block 0 (line 1, 2001-01-01)")
    );
    let f = ok(&format!("{empty}{empty}"));
    assert_err(
        &combine(&f, &CombineOptions::default()).unwrap_err(),
        0,
        "no data points",
    );
    // An empty block of another object does not matter.
    let other = block(&["OBJECTNUMBER=5"], &[]);
    assert!(combine(&ok(&format!("{other}{full}")), &CombineOptions::default()).is_ok());
}

#[test]
fn combine_mag_err_only_when_all_positive() {
    let f = ok(&block(
        &[],
        &[DATA[0], "DATA=2451910.7|17.9", "DATA=2451910.8|17.9|0"],
    ));
    let c = combine(&f, &CombineOptions::default()).unwrap();
    assert_eq!(c.mag_err, None);
    assert!(
        c.notes
            .iter()
            .any(|n| n == "mag_err omitted: of 3 points, 1 have no MAGERR and 1 have MAGERR = 0"),
        "{:#?}",
        c.notes
    );
}

#[test]
fn combine_overflow_is_an_error() {
    let text = block(&["MAGADJUST=1.7e308", "UCORMAG=1.7e308"], DATA);
    let e = combine(&ok(&text), &CombineOptions::default()).unwrap_err();
    assert_err(&e, line_of(&text, DATA[0]), "is not finite");
}

// ---------------------------------------------------------------------------------------------
// Pathological inputs: linear time.

/// Parse (and combine when it parses), in at most `budget`.
fn timed(name: &str, bytes: &[u8], budget: Duration) -> Result<Alcdef, AlcdefError> {
    let start = Instant::now();
    let result = parse_bytes(bytes);
    if let Ok(f) = &result {
        let _ = combine(f, &CombineOptions::default());
    }
    let elapsed = start.elapsed();
    eprintln!("{name}: {} bytes in {elapsed:?}", bytes.len());
    assert!(elapsed < budget, "{name} took {elapsed:?}");
    result
}

#[test]
fn ten_megabytes_parse_fast() {
    let mut text = String::with_capacity(10_500_000);
    let mut n_points = 0;
    let mut b = 0;
    while text.len() < 10_000_000 {
        text.push_str(
            &block(
                &[
                    &format!("SESSIONDATE=2001-01-{:02}", 1 + b % 28),
                    "LCBLOCKID=1",
                ],
                &[],
            )
            .replace("ENDDATA\n", ""),
        );
        for i in 0..1000 {
            text.push_str(&format!(
                "DATA=24519{:02}.{:06}|+17.{:03}|0.021|1.25|\r\n",
                b % 100,
                i * 37,
                i % 1000
            ));
            n_points += 1;
        }
        b += 1;
    }
    let f = timed("10 MB", text.as_bytes(), Duration::from_secs(1)).unwrap();
    assert_eq!(
        f.blocks.iter().map(|b| b.points.len()).sum::<usize>(),
        n_points
    );
    assert!(text.len() >= 10_000_000);
}

#[test]
fn pathological_inputs_stay_linear() {
    let budget = Duration::from_secs(2);
    let ten_mb = 10_000_000;
    let head = "STARTMETADATA\nDELIMITER=PIPE\nENDMETADATA\n";
    // One huge metadata line.
    let t = format!(
        "STARTMETADATA\nCOMMENT={}\nENDMETADATA\nDATA=2451910.6|1\n",
        "x".repeat(ten_mb)
    );
    let f = timed("huge metadata line", t.as_bytes(), budget).unwrap();
    assert_warning(&f, 2, "characters");
    // One huge data line of fields.
    let t = format!("{head}DATA=2451910.6|1|{}\n", "0|".repeat(ten_mb / 2));
    let f = timed("huge data line", t.as_bytes(), budget).unwrap();
    assert_warning(&f, 4, "fields; only the first 4");
    // A huge number.
    let t = format!("{head}DATA=2451910.{}|1\n", "1".repeat(ten_mb));
    let f = timed("huge number", t.as_bytes(), budget).unwrap();
    assert!((f.blocks[0].points[0].jd - 2_451_910.111_111_111).abs() < 1e-9);
    let t = format!("{head}DATA=2451910.6|1{}\n", "0".repeat(ten_mb));
    assert!(
        timed("huge integer", t.as_bytes(), budget).is_err(),
        "1e10000000 is not finite"
    );
    // Line ends only.
    let t = "\r".repeat(ten_mb);
    assert!(timed("CRs", t.as_bytes(), budget).is_err());
    let t = format!("{head}{}", "\n\r".repeat(ten_mb / 2));
    timed("blank lines", t.as_bytes(), budget).unwrap();
    // Many empty blocks (every one warned: the warnings are capped).
    let t = "STARTMETADATA\nENDMETADATA\n".repeat(ten_mb / 26);
    let f = timed("empty blocks", t.as_bytes(), budget).unwrap();
    assert_eq!(f.blocks.len(), ten_mb / 26);
    assert!(f.warnings.len() < 10 * tumble::alcdef::MAX_WARNINGS_PER_KIND);
    // Many tiny blocks with data and no ENDDATA.
    let t = "STARTMETADATA\nENDMETADATA\nDATA=2451910.6|1\n".repeat(ten_mb / 43);
    let f = timed("tiny blocks", t.as_bytes(), budget).unwrap();
    assert_eq!(f.blocks.len(), ten_mb / 43);
    // A million keywords in one block, all repeated with different values.
    let mut t = String::from("STARTMETADATA\n");
    for i in 0..1_000_000 {
        t.push_str(&format!("FILTER={i}\n"));
    }
    t.push_str("ENDMETADATA\n");
    let f = timed("many keywords", t.as_bytes(), budget).unwrap();
    assert_eq!(f.blocks[0].metadata.filter.as_deref(), Some("999999"));
    // Many '=' and many delimiters of the other kind.
    let t = format!(
        "{head}DATA=2451910.6|1|0.1|1|{}\n",
        "=\t".repeat(ten_mb / 2)
    );
    timed("other delimiters", t.as_bytes(), budget).unwrap();
    // Binary garbage: fails at once.
    let garbage: Vec<u8> = (0..ten_mb).map(|i| (i * 7919 % 251) as u8).collect();
    assert!(timed("garbage", &garbage, budget).is_err());
}

// ---------------------------------------------------------------------------------------------
// Invariants of successful results, and fuzzing.

/// Every point finite, every line in the file, lines increasing, keys upper case.
fn check_parsed(bytes: &[u8], f: &Alcdef) {
    let n_lines = count_lines(bytes);
    assert!(!f.blocks.is_empty());
    let mut last_line = 0;
    for b in &f.blocks {
        assert!(
            b.start_line > last_line && b.start_line <= n_lines,
            "block line {} of {n_lines}",
            b.start_line
        );
        last_line = b.start_line;
        for k in &b.metadata.keywords {
            assert!(k.line > last_line && k.line <= n_lines);
            last_line = k.line;
            assert!(!k.key.is_empty());
            assert!(
                k.key
                    .bytes()
                    .all(|c| c.is_ascii_uppercase() || c.is_ascii_digit() || c == b'_'),
                "{:?}",
                k.key
            );
            assert_eq!(k.value.trim(), k.value);
        }
        for p in &b.points {
            assert!(
                p.line > last_line && p.line <= n_lines,
                "point line {} of {n_lines}",
                p.line
            );
            last_line = p.line;
            assert!(p.jd.is_finite() && p.mag.is_finite());
            assert!(p.mag_err.is_none_or(|e| e.is_finite() && e >= 0.0));
            assert!(p.airmass.is_none_or(f64::is_finite));
        }
        let m = &b.metadata;
        assert!(m.ltc_days.is_none_or(f64::is_finite));
        assert!(m.ucor_mag.is_none_or(f64::is_finite));
        assert!(m.mag_adjust.is_none_or(f64::is_finite));
        assert_ne!(m.object_number, Some(0));
    }
    for w in &f.warnings {
        assert!(
            w.line <= n_lines,
            "warning line {} of {n_lines}: {}",
            w.line,
            w.message
        );
        assert!(!w.message.is_empty());
    }
    assert!(f.warnings.windows(2).all(|w| w[0].line <= w[1].line));
}

/// Lengths consistent, values finite, blocks in file order.
fn check_combined(f: &Alcdef, c: &Combined) {
    let n = c.t_jd.len();
    assert!(n > 0);
    assert_eq!(c.mag.len(), n);
    assert_eq!(c.block.len(), n);
    if let Some(e) = &c.mag_err {
        assert_eq!(e.len(), n);
        assert!(e.iter().all(|&e| e.is_finite() && e > 0.0));
    }
    assert!(c.t_jd.iter().chain(&c.mag).all(|v| v.is_finite()));
    assert_eq!(c.blocks.iter().map(|b| b.n_points).sum::<usize>(), n);
    assert!(c.block.iter().all(|&b| b < c.blocks.len()));
    assert!(c.block.windows(2).all(|w| w[0] <= w[1]), "file order");
    assert!(c.blocks.windows(2).all(|w| w[0].index < w[1].index));
    let mut k = 0;
    for (i, s) in c.blocks.iter().enumerate() {
        let b = &f.blocks[s.index];
        assert_eq!(s.start_line, b.start_line);
        assert_eq!(s.n_points, b.points.len());
        assert!(s.n_points > 0);
        for p in &b.points {
            assert_eq!(c.block[k], i);
            assert_eq!(c.t_jd[k], p.jd + s.light_time_added_days);
            assert_eq!(c.mag[k], p.mag + s.mag_adjust_mag + s.reduction_mag);
            k += 1;
        }
    }
    assert_eq!(k, n);
}

/// A synthetic fixture for the fuzzing when the real files are absent (and in addition to them):
/// TAB delimiter, CR line ends, two objects' worth of corrections.
fn synthetic() -> Vec<u8> {
    let a = block(
        &[
            "DELIMITER=TAB",
            "LTCDAYS=-0.01",
            "UCORMAG=-2",
            "MAGADJUST=0.05",
        ],
        &[
            "DATA=2451910.6\t17.8\t0.02\t1.2",
            "DATA=2451910.7\t17.9\t\t1.3",
        ],
    );
    let b = block(
        &[
            "LTCAPP=AVERAGE",
            "LTCDAYS=-0.01",
            "REDUCEDMAGS=POINT",
            "UCORMAG=-2",
            "STANDARD=NONE",
            "DIFFERMAGS=TRUE",
        ],
        &["DATA=2451911.6|15.8|0.02|", "DATA=2451911.7|15.9|0.01|"],
    );
    format!("{a}{b}").replace('\n', "\r").into_bytes()
}

fn seeds() -> Vec<Vec<u8>> {
    // The real files join the fuzzing when they are there; the synthetic file always does.
    let mut s: Vec<Vec<u8>> = [ZACHIA, CERES]
        .iter()
        .filter_map(|p| std::fs::read(real_path(p)).ok())
        .collect();
    s.push(synthetic());
    s
}

#[derive(Debug, Clone)]
enum Mutation {
    /// Replace the byte at `at % len`.
    Flip {
        at: usize,
        byte: u8,
    },
    DeleteLine(usize),
    DuplicateLine(usize),
    SwapLines(usize, usize),
    /// Keep the first `at % (len + 1)` bytes.
    Truncate(usize),
    InsertLine(usize, Vec<u8>),
}

fn inserted_line() -> impl Strategy<Value = Vec<u8>> {
    let fixed = prop::sample::select(vec![
        "DATA=",
        "DATA=|",
        "DATA=||||||||",
        "STARTMETADATA",
        "ENDMETADATA",
        "ENDDATA",
        "STARTBLOCK",
        "DATA=1e999|1",
        "DATA=2451425.6|1e999",
        "DATA=nan|nan|nan|nan",
        "DATA=inf|1",
        "DATA=2451425.6|-inf",
        "DATA=2451425.6|13.1|-0.1",
        "DATA=2451425.6|13.1|1e-320|1e308",
        "DATA=2451425.6\t13.1\t0.01",
        "DATA=51425.6|13.1",
        "DATA=-1.7e308|1.7e308|0|0",
        "DELIMITER=TAB",
        "DELIMITER=FOO",
        "LTCDAYS=1.7e308",
        "LTCDAYS=-1.7e308",
        "LTCDAYS=1e999",
        "UCORMAG=1.7e308",
        "MAGADJUST=1.7e308",
        "LTCAPP=AVERAGE",
        "LTCAPP=POINT",
        "REDUCEDMAGS=POINT",
        "LTCTYPE=LIGHTTIME",
        "OBJECTNUMBER=12",
        "OBJECTNUMBER=-3",
        "OBJECTNAME=Other",
        "MPCDESIG=1999 AB",
        "DIFFERMAGS=TRUE",
        "STANDARD=TRANSFORMED",
        "=",
        "",
        "\u{FEFF}",
        "é=é",
    ])
    .prop_map(|s| s.as_bytes().to_vec());
    prop_oneof![
        4 => fixed,
        1 => "[ -~]{0,40}".prop_map(String::into_bytes),
        1 => "DATA=[0-9.|+eE\t-]{0,30}".prop_map(String::into_bytes),
        1 => "[A-Z]{1,14}=[ -~]{0,20}".prop_map(String::into_bytes),
        1 => prop::collection::vec(any::<u8>(), 0..40),
        1 => (200usize..4000).prop_map(|n| format!("COMMENT={}", "x".repeat(n)).into_bytes()),
        1 => (1usize..2000).prop_map(|n| format!("DATA=2451425.6|13.1{}", "|0".repeat(n)).into_bytes()),
        1 => (300usize..3000).prop_map(|n| format!("DATA=2451425.{}|13.1", "7".repeat(n)).into_bytes()),
    ]
}

/// A data line with valid values, PIPE or TAB, with or without a trailing delimiter.
fn valid_data_line() -> impl Strategy<Value = Vec<u8>> {
    (
        2_451_000.0f64..2_460_000.0,
        -5.0f64..20.0,
        prop::option::of(0.0f64..0.5),
        prop::option::of(1.0f64..3.0),
        any::<bool>(),
        prop::sample::select(vec!['|', '|', '|', '\t']),
    )
        .prop_map(|(jd, mag, err, air, trailing, d)| {
            let mut l = format!("DATA={jd:.6}{d}{mag:+.3}");
            match (err, air) {
                (None, None) => {}
                (Some(e), None) => l.push_str(&format!("{d}{e:.3}")),
                (e, Some(a)) => {
                    l.push(d);
                    if let Some(e) = e {
                        l.push_str(&format!("{e:.3}"));
                    }
                    l.push_str(&format!("{d}{a:.3}"));
                }
            }
            if trailing {
                l.push(d);
            }
            l.into_bytes()
        })
}

/// A metadata line with a valid value (some change the object, the frame or the calibration).
fn valid_meta_line() -> impl Strategy<Value = Vec<u8>> {
    let fixed = prop::sample::select(
        META.iter()
            .copied()
            .chain([
                "DELIMITER=PIPE",
                "DELIMITER=TAB",
                "LTCDAYS=-0.006465",
                "LTCDAYS=0",
                "LTCAPP=AVERAGE",
                "LTCTYPE=LIGHTTIME",
                "UCORMAG=-1.8189",
                "MAGADJUST=+0.02",
                "REDUCEDMAGS=AVERAGE",
                "DIFFERMAGS=TRUE",
                "STANDARD=NONE",
                "STANDARD=TRANSFORMED",
                "OBJECTNUMBER=999",
                "OBJECTNAME=Zachia",
                "MAGBAND=V",
                "COMMENT=a comment",
                "LCBLOCKID=12",
                "",
            ])
            .collect::<Vec<&str>>(),
    )
    .prop_map(|s| s.as_bytes().to_vec());
    prop_oneof![6 => fixed, 1 => "[A-Z]{1,14}=[ -~]{0,30}".prop_map(String::into_bytes)]
}

/// STARTMETADATA, metadata, ENDMETADATA, data, and maybe ENDDATA.
fn generated_block() -> impl Strategy<Value = Vec<Vec<u8>>> {
    (
        prop::collection::vec(valid_meta_line(), 0..20),
        prop::collection::vec(valid_data_line(), 0..30),
        any::<bool>(),
    )
        .prop_map(|(meta, data, end)| {
            let mut lines = vec![b"STARTMETADATA".to_vec()];
            lines.extend(meta);
            lines.push(b"ENDMETADATA".to_vec());
            lines.extend(data);
            if end {
                lines.push(b"ENDDATA".to_vec());
            }
            lines
        })
}

/// Mutations that keep every line well formed.
fn light_mutation() -> impl Strategy<Value = Mutation> {
    let line = prop_oneof![
        valid_data_line(),
        valid_meta_line(),
        Just(Vec::new()),
        Just(b"ENDDATA".to_vec()),
        Just(b"STARTMETADATA".to_vec()),
    ];
    prop_oneof![
        2 => any::<usize>().prop_map(Mutation::DeleteLine),
        2 => any::<usize>().prop_map(Mutation::DuplicateLine),
        1 => (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::SwapLines(a, b)),
        3 => (any::<usize>(), line).prop_map(|(at, l)| Mutation::InsertLine(at, l)),
    ]
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let byte = prop_oneof![0x20u8..0x7f, 0u8..0x20, 0x80u8..=0xff];
    prop_oneof![
        4 => (any::<usize>(), byte).prop_map(|(at, byte)| Mutation::Flip { at, byte }),
        2 => any::<usize>().prop_map(Mutation::DeleteLine),
        2 => any::<usize>().prop_map(Mutation::DuplicateLine),
        2 => (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::SwapLines(a, b)),
        1 => any::<usize>().prop_map(Mutation::Truncate),
        3 => (any::<usize>(), inserted_line()).prop_map(|(at, l)| Mutation::InsertLine(at, l)),
    ]
}

/// Lines with their LF (the real files' CR stays in the line).
fn split_lines(bytes: &[u8]) -> Vec<Vec<u8>> {
    bytes
        .split_inclusive(|&b| b == b'\n')
        .map(<[u8]>::to_vec)
        .collect()
}

fn apply(mut bytes: Vec<u8>, mutations: &[Mutation]) -> Vec<u8> {
    for m in mutations {
        match m {
            Mutation::Flip { at, byte } => {
                if !bytes.is_empty() {
                    let i = at % bytes.len();
                    bytes[i] = *byte;
                }
            }
            Mutation::Truncate(at) => bytes.truncate(at % (bytes.len() + 1)),
            _ => {
                let mut lines = split_lines(&bytes);
                let n = lines.len();
                match m {
                    Mutation::DeleteLine(i) if n > 0 => {
                        lines.remove(i % n);
                    }
                    Mutation::DuplicateLine(i) if n > 0 => {
                        let l = lines[i % n].clone();
                        lines.insert(i % n, l);
                    }
                    Mutation::SwapLines(a, b) if n > 0 => lines.swap(a % n, b % n),
                    Mutation::InsertLine(i, l) => {
                        let mut l = l.clone();
                        l.extend_from_slice(b"\r\n");
                        lines.insert(i % (n + 1), l);
                    }
                    _ => {}
                }
                bytes = lines.concat();
            }
        }
    }
    bytes
}

/// parse_bytes and combine (every option set) must return, quickly, and a success must satisfy
/// the invariants.
fn exercise(bytes: &[u8]) {
    let start = Instant::now();
    let parsed = parse_bytes(bytes);
    match &parsed {
        Ok(f) => {
            check_parsed(bytes, f);
            for zero_point in [ZeroPoint::Auto, ZeroPoint::Fit, ZeroPoint::Fixed] {
                for (light_time, reduce_to_unit_distance) in [(true, true), (false, false)] {
                    let opts = CombineOptions {
                        zero_point,
                        light_time,
                        reduce_to_unit_distance,
                    };
                    match combine(f, &opts) {
                        Ok(c) => check_combined(f, &c),
                        Err(e) => assert!(e.line <= count_lines(bytes), "{e}"),
                    }
                }
            }
        }
        Err(e) => {
            assert!(
                e.line <= count_lines(bytes),
                "{e} beyond {} lines",
                count_lines(bytes)
            );
            assert!(!e.message.is_empty());
            assert!(
                e.message.len() < 1000,
                "messages stay short: {}",
                e.message.len()
            );
        }
    }
    assert!(
        start.elapsed() < Duration::from_millis(500),
        "took {:?}",
        start.elapsed()
    );
}

#[test]
fn seeds_and_all_truncations_of_a_block() {
    for seed in seeds() {
        exercise(&seed);
        assert!(parse_bytes(&seed).is_ok());
    }
    // Every prefix of the synthetic fixture.
    let s = synthetic();
    for end in 0..=s.len() {
        exercise(&s[..end]);
    }
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 512,
        rng_seed: proptest::test_runner::RngSeed::Fixed(20261212),
        ..ProptestConfig::default()
    })]

    /// Mutated real files never panic, return quickly, and successes are consistent.
    #[test]
    fn fuzz_mutated_files(which in 0usize..3, mutations in prop::collection::vec(mutation(), 1..10)) {
        let seeds = seeds();
        let seed = seeds[which % seeds.len()].clone();
        let bytes = apply(seed, &mutations);
        exercise(&bytes);
    }

    /// Lightly mutated files (whole lines moved, or lines of valid content inserted): mostly
    /// successes, so the invariants of parse and combine are exercised.
    #[test]
    fn fuzz_lightly_mutated_files(
        which in 0usize..3,
        mutations in prop::collection::vec(light_mutation(), 1..6),
    ) {
        let seeds = seeds();
        let seed = seeds[which % seeds.len()].clone();
        let bytes = apply(seed, &mutations);
        exercise(&bytes);
    }

    /// Files built block by block from the format's vocabulary, with a little chaos and random
    /// line ends (deep in the state machine).
    #[test]
    fn fuzz_generated_files(
        blocks in prop::collection::vec(generated_block(), 0..6),
        chaos in prop::collection::vec((any::<usize>(), inserted_line()), 0..3),
        ends in prop::collection::vec(prop::sample::select(vec!["\n", "\r\n", "\r"]), 16),
    ) {
        let mut lines: Vec<Vec<u8>> = blocks.concat();
        for (at, l) in chaos {
            let n = lines.len();
            lines.insert(at % (n + 1), l);
        }
        let mut bytes = Vec::new();
        for (i, l) in lines.iter().enumerate() {
            bytes.extend_from_slice(l);
            bytes.extend_from_slice(ends[i % ends.len()].as_bytes());
        }
        exercise(&bytes);
    }

    /// Files made of random lines from the format's vocabulary (deep in the state machine).
    #[test]
    fn fuzz_random_line_soup(
        lines in prop::collection::vec(inserted_line(), 0..60),
        ends in prop::collection::vec(prop::sample::select(vec!["\n", "\r\n", "\r"]), 60),
    ) {
        let mut bytes = b"STARTMETADATA\n".to_vec();
        for (l, e) in lines.iter().zip(&ends) {
            bytes.extend_from_slice(l);
            bytes.extend_from_slice(e.as_bytes());
        }
        exercise(&bytes);
    }
}

/// A file cut at a line boundary: its last block lacks the ENDDATA that ends its other blocks,
/// which is warned of (at the last line, naming the block) with the points kept; a file with no
/// ENDDATA at all (as some exports write) and a whole file give no such warning.
#[test]
fn a_file_cut_short_is_warned_of() {
    let whole = format!("{}{}", block(&[], DATA), block(&[], DATA));
    assert!(ok(&whole).warnings.is_empty());
    let cut = whole.strip_suffix("ENDDATA\n").unwrap();
    let f = ok(cut);
    assert_eq!(f.blocks.len(), 2);
    assert_eq!(f.blocks[1].points.len(), DATA.len());
    assert_eq!(f.warnings.len(), 1, "{:#?}", f.warnings);
    let w = &f.warnings[0];
    assert_eq!(w.line, cut.lines().count());
    assert!(w.message.contains("cut short"), "{}", w.message);
    assert!(
        w.message
            .contains(&format!("line {}", f.blocks[1].start_line)),
        "{}",
        w.message
    );
    let none = whole.replace("ENDDATA\n", "");
    assert!(ok(&none).warnings.is_empty(), "{:#?}", ok(&none).warnings);
}

// ---------------------------------------------------------------------------------------------
// The combined blocks as one time series
// ---------------------------------------------------------------------------------------------

/// `Combined::to_series`: a second block observed before the first comes first in the sorted
/// series, every point keeps its own block (by its magnitude, which is unique here), and the
/// zero-point flags are the ones asked for (all fitted, or all fixed).
#[test]
fn combined_blocks_become_one_sorted_series_with_their_blocks() {
    let early = [
        "DATA=2451909.50000|+16.100|+0.030|1.10",
        "DATA=2451909.51000|+16.200|+0.031|1.11",
        "DATA=2451909.52000|+16.300|+0.032|1.12",
    ];
    let text = block(&[], DATA) + &block(&["SESSIONDATE=2000-12-31"], &early);
    let file = ok(&text);
    for (zero_point, fitted) in [(ZeroPoint::Fit, true), (ZeroPoint::Fixed, false)] {
        let opts = CombineOptions {
            zero_point,
            ..CombineOptions::default()
        };
        let c = combine(&file, &opts).unwrap();
        let s = c.to_series().unwrap();
        // JDs as written (no LTCDAYS in the fixture), in time order: the second block's three,
        // then the first block's two.
        let want_t = [
            2451909.5,
            2451909.51,
            2451909.52,
            2451910.625,
            2451910.62847,
        ];
        assert_eq!(s.t_days(), &want_t[..]);
        assert_eq!(s.mag(), &[16.1, 16.2, 16.3, 17.812, 17.905][..]);
        assert_eq!(s.mag_err(), Some(&[0.03, 0.031, 0.032, 0.021, 0.022][..]));
        assert_eq!(s.blocks(), Some(&[1, 1, 1, 0, 0][..]));
        assert_eq!(s.zero_point_fitted(), &[fitted, fitted][..]);
        assert_eq!(s.input_order(), &[2, 3, 4, 0, 1][..]);
    }
}

/// `looks_like_alcdef`: a STARTMETADATA line (any case, blanks around it) makes a file ALCDEF;
/// a CSV, or the word inside another line, does not.
#[test]
fn alcdef_is_told_from_csv_by_its_startmetadata_line() {
    assert!(tumble::alcdef::looks_like_alcdef(
        block(&[], DATA).as_bytes()
    ));
    assert!(tumble::alcdef::looks_like_alcdef(
        b"# note\n  startmetadata \r\n"
    ));
    assert!(!tumble::alcdef::looks_like_alcdef(
        b"time_days,mag\n0.1,12.0\n# STARTMETADATA is a word here\n"
    ));
    assert!(!tumble::alcdef::looks_like_alcdef(b""));
}

//! One time series from the blocks of an ALCDEF file.

use super::{
    Alcdef, AlcdefBlock, AlcdefError, AlcdefMetadata, BlockSummary, CombineOptions, Combined,
    LtcApp, ReducedMags, ZeroPoint,
};

/// A block with its index in the file.
type Indexed<'a> = (usize, &'a AlcdefBlock);

/// Notes name at most this many blocks, then count the rest.
const MAX_NAMED_BLOCKS: usize = 12;

/// Combine the blocks of one object into one time series, in file order (the caller sorts).
///
/// For each point of a block with data:
/// - `t_jd = JD + LTCDAYS` if `opts.light_time`, the block has `LTCAPP=NONE` and a nonzero
///   `LTCDAYS` (the standard's sign, `JD_asteroid = JD_earth + LTCDAYS`, so the times move to the
///   asteroid's frame); blocks with `LTCAPP=AVERAGE` or `POINT` are already in that frame and kept;
///   blocks with no correction and no (or a zero) `LTCDAYS` stay in the observer's frame (noted;
///   a `warning:` note when the result mixes both frames);
/// - `mag = MAG + MAGADJUST + UCORMAG`, `MAGADJUST` if given, `UCORMAG = -5 log10(r Delta)` only
///   if `REDUCEDMAGS=NONE`, `UCORMAG` is given and `opts.reduce_to_unit_distance` (the magnitudes
///   are then reduced to r = Delta = 1 AU like those already `REDUCEDMAGS=AVERAGE`/`POINT`);
///   magnitudes left at the observed distances are noted (`warning:` when blocks on a fixed zero
///   point mix observed and unit distances);
/// - `mag_err = MAGERR`, kept only if every point has a positive finite error.
///
/// Zero points ([`ZeroPoint`]): `fit_offset` says whether the consumer should fit a constant
/// magnitude offset for the block; [`ZeroPoint::Auto`] fixes blocks on a standard system
/// ([`AlcdefMetadata::is_standard_system`]) and fits the others, [`ZeroPoint::Fit`] fits all,
/// [`ZeroPoint::Fixed`] none (noted as a warning for blocks that are not calibrated). Blocks on a
/// fixed zero point in different `MAGBAND`s are flagged (no colour correction is applied).
///
/// Blocks without data are skipped (noted). Every kind of note is given once, naming its blocks as
/// `block <index in file.blocks> (line <STARTMETADATA line>, <SESSIONDATE>)`.
///
/// # Errors
///
/// - no data points in any block (line 0);
/// - blocks for different objects (compared by `OBJECTNUMBER` when both blocks have one, else
///   `MPCDESIG`, else `OBJECTNAME`, ignoring case and repeated blanks): the error names the line
///   of the first block of the second object;
/// - a corrected time or magnitude that overflows to a non-finite value (the point's line).
pub fn combine(file: &Alcdef, opts: &CombineOptions) -> Result<Combined, AlcdefError> {
    let mut notes = Vec::new();

    let (used, empty): (Vec<Indexed<'_>>, Vec<Indexed<'_>>) = file
        .blocks
        .iter()
        .enumerate()
        .partition(|(_, b)| !b.points.is_empty());
    if !empty.is_empty() {
        notes.push(format!(
            "skipped {} without data: {}",
            count_blocks(empty.len()),
            list(&empty, |&(i, b)| label(i, b))
        ));
    }
    let Some(&(first_index, first)) = used.first() else {
        return Err(AlcdefError::new(
            0,
            if file.blocks.is_empty() {
                "no lightcurve block to combine"
            } else {
                "no data points: every block is empty"
            },
        ));
    };
    for &(i, b) in used.iter().skip(1) {
        if !same_object(&first.metadata, &b.metadata) {
            return Err(AlcdefError::new(
                b.start_line,
                format!(
                    "block {i} (line {}) is for {} but block {first_index} (line {}) is for {}: \
                     combine one object at a time",
                    b.start_line,
                    object_label(&b.metadata),
                    first.start_line,
                    object_label(&first.metadata)
                ),
            ));
        }
    }

    let n_total: usize = used.iter().map(|(_, b)| b.points.len()).sum();
    let mut t_jd = Vec::with_capacity(n_total);
    let mut mag = Vec::with_capacity(n_total);
    let mut mag_err = Vec::with_capacity(n_total);
    let mut n_no_err = 0usize;
    let mut n_bad_err = 0usize;
    let mut block = Vec::with_capacity(n_total);
    let mut blocks = Vec::with_capacity(used.len());

    // What was done, per kind: the blocks (indices into `used` and `blocks`).
    let mut g = Groups::default();
    let mut fixed_unit = 0usize;
    let mut fixed_observed = 0usize;
    let mut fixed_bands: Vec<(String, Vec<usize>)> = Vec::new();

    for (k, &(index, b)) in used.iter().enumerate() {
        let m = &b.metadata;
        if !has_identity(m) {
            g.unnamed.push(k);
        }

        let calibrated = m.is_calibrated();
        let fit_offset = match opts.zero_point {
            ZeroPoint::Auto => !m.is_standard_system(),
            ZeroPoint::Fit => true,
            ZeroPoint::Fixed => false,
        };
        if fit_offset {
            g.fitted.push(k);
        } else {
            g.fixed.push(k);
            if !calibrated {
                g.fixed_uncalibrated.push(k);
            }
            let band = m.mag_band.as_deref().unwrap_or("?");
            match fixed_bands
                .iter_mut()
                .find(|(bd, _)| bd.eq_ignore_ascii_case(band))
            {
                Some((_, ks)) => ks.push(k),
                None => fixed_bands.push((band.to_ascii_uppercase(), vec![k])),
            }
        }

        let mag_adjust_mag = m.mag_adjust.unwrap_or(0.0);
        if mag_adjust_mag != 0.0 {
            g.adjusted.push(k);
        }
        let mut reduction_mag = 0.0;
        let at_unit_distance = match (m.reduced_mags, m.ucor_mag) {
            (ReducedMags::Average | ReducedMags::Point, _) => {
                g.already_reduced.push(k);
                true
            }
            (ReducedMags::None, Some(u)) if opts.reduce_to_unit_distance => {
                reduction_mag = u;
                g.ucor_added.push(k);
                true
            }
            (ReducedMags::None, Some(_)) => {
                g.ucor_off.push(k);
                g.observed_distance.push(k);
                false
            }
            (ReducedMags::None, None) => {
                g.observed_distance.push(k);
                false
            }
        };
        if !fit_offset {
            if at_unit_distance {
                fixed_unit += 1;
            } else {
                fixed_observed += 1;
            }
        }

        let mut light_time_added_days = 0.0;
        match (m.ltc_app, m.ltc_days) {
            (LtcApp::Average | LtcApp::Point, _) => g.ltc_in_file.push(k),
            (LtcApp::None, Some(d)) if d != 0.0 && opts.light_time => {
                light_time_added_days = d;
                g.ltc_added.push(k);
            }
            (LtcApp::None, Some(d)) if d != 0.0 => {
                g.ltc_off.push(k);
                g.observer_frame.push(k);
            }
            (LtcApp::None, _) => g.observer_frame.push(k),
        }

        for p in &b.points {
            let t = p.jd + light_time_added_days;
            let v = p.mag + mag_adjust_mag + reduction_mag;
            if !t.is_finite() {
                return Err(AlcdefError::new(
                    p.line,
                    format!(
                        "JD {} + LTCDAYS {light_time_added_days} is not finite",
                        p.jd
                    ),
                ));
            }
            if !v.is_finite() {
                return Err(AlcdefError::new(
                    p.line,
                    format!(
                        "MAG {} + MAGADJUST {mag_adjust_mag} + UCORMAG {reduction_mag} is not \
                         finite",
                        p.mag
                    ),
                ));
            }
            t_jd.push(t);
            mag.push(v);
            block.push(k);
            match p.mag_err {
                Some(e) if e.is_finite() && e > 0.0 => mag_err.push(e),
                Some(_) => n_bad_err += 1,
                None => n_no_err += 1,
            }
        }

        blocks.push(BlockSummary {
            index,
            start_line: b.start_line,
            object: object_label(m),
            session_date: m.session_date.clone(),
            filter: m.filter.clone(),
            n_points: b.points.len(),
            fit_offset,
            mag_adjust_mag,
            reduction_mag,
            light_time_added_days,
        });
    }

    // Names of the blocks of a group, with an optional detail each; only those shown are built.
    let named = |ks: &[usize], detail: &dyn Fn(&AlcdefBlock, &BlockSummary) -> String| {
        list(ks, |&k| match (used.get(k), blocks.get(k)) {
            (Some(&(i, b)), Some(s)) => {
                let d = detail(b, s);
                if d.is_empty() {
                    label(i, b)
                } else {
                    format!("{}: {d}", label(i, b))
                }
            }
            _ => format!("block #{k}"),
        })
    };
    let plain = |_: &AlcdefBlock, _: &BlockSummary| String::new();
    let n_blocks = blocks.len();

    if !g.unnamed.is_empty() {
        notes.push(format!(
            "warning: {} without OBJECTNUMBER, MPCDESIG or OBJECTNAME taken as the same object: \
             {}",
            count_blocks(g.unnamed.len()),
            named(&g.unnamed, &plain)
        ));
    }

    // Magnitudes.
    if !g.adjusted.is_empty() {
        notes.push(format!(
            "MAGADJUST added to the magnitudes of {}: {}",
            count_blocks(g.adjusted.len()),
            named(&g.adjusted, &|_, s| format!("{:+} mag", s.mag_adjust_mag))
        ));
    }
    if !g.ucor_added.is_empty() {
        notes.push(format!(
            "reduced to unit distances (r = Delta = 1 AU): UCORMAG = -5 log10(r Delta) added to \
             the magnitudes of {} with REDUCEDMAGS=NONE: {}",
            count_blocks(g.ucor_added.len()),
            named(&g.ucor_added, &|_, s| format!("{:+} mag", s.reduction_mag))
        ));
    }
    if !g.already_reduced.is_empty() {
        notes.push(format!(
            "magnitudes already reduced to unit distances in the file for {}: {}",
            count_blocks(g.already_reduced.len()),
            named(&g.already_reduced, &|b, _| format!(
                "REDUCEDMAGS={}",
                b.metadata.reduced_mags.as_str()
            ))
        ));
    }
    if !g.ucor_off.is_empty() {
        notes.push(format!(
            "reduce_to_unit_distance is off: UCORMAG not added for {}: {}",
            count_blocks(g.ucor_off.len()),
            named(&g.ucor_off, &plain)
        ));
    }
    if !g.observed_distance.is_empty() {
        let n_observed = g.observed_distance.len();
        let names = named(&g.observed_distance, &plain);
        if n_observed == n_blocks {
            notes.push(format!(
                "magnitudes of every block kept at the observed distances (REDUCEDMAGS=NONE, no \
                 UCORMAG added): {names}"
            ));
        } else if fixed_unit > 0 && fixed_observed > 0 {
            notes.push(format!(
                "warning: blocks on a fixed zero point mix magnitudes at unit distances and at \
                 the observed distances (they differ by -5 log10(r Delta)); at the observed \
                 distances: {names}"
            ));
        } else {
            notes.push(format!(
                "magnitudes of {} kept at the observed distances (their fitted offsets absorb \
                 -5 log10(r Delta)): {names}",
                count_blocks(n_observed)
            ));
        }
    }

    // Times.
    if !g.ltc_added.is_empty() {
        notes.push(format!(
            "light time: LTCDAYS added to the JDs (JD_asteroid = JD_earth + LTCDAYS) of {}: {}",
            count_blocks(g.ltc_added.len()),
            named(&g.ltc_added, &|_, s| format!(
                "{:+} d",
                s.light_time_added_days
            ))
        ));
    }
    if !g.ltc_in_file.is_empty() {
        notes.push(format!(
            "JDs already light-time corrected in the file for {}: {}",
            count_blocks(g.ltc_in_file.len()),
            named(&g.ltc_in_file, &|b, _| format!(
                "LTCAPP={}",
                b.metadata.ltc_app.as_str()
            ))
        ));
    }
    if !g.ltc_off.is_empty() {
        notes.push(format!(
            "light_time is off: LTCDAYS not added for {}: {}",
            count_blocks(g.ltc_off.len()),
            named(&g.ltc_off, &plain)
        ));
    }
    if !g.observer_frame.is_empty() {
        let n_observer = g.observer_frame.len();
        let names = named(&g.observer_frame, &plain);
        if n_observer == n_blocks {
            notes.push(format!(
                "JDs of every block kept in the observer's frame (no light-time correction \
                 applied): {names}"
            ));
        } else {
            notes.push(format!(
                "warning: the result mixes time frames: JDs of {} are in the observer's frame \
                 (no light-time correction applied), the others in the asteroid's: {names}",
                count_blocks(n_observer)
            ));
        }
    }

    // Zero points.
    let how = match opts.zero_point {
        ZeroPoint::Auto => {
            "zero point (auto: fixed for blocks on a standard system, DIFFERMAGS=FALSE and \
             STANDARD=TRANSFORMED; fitted for the others, INTERNAL included)"
        }
        ZeroPoint::Fit => "zero point (fit)",
        ZeroPoint::Fixed => "zero point (fixed)",
    };
    if g.fixed.is_empty() {
        notes.push(format!(
            "{how}: a magnitude offset is to be fitted for every block (one must be held as the \
             reference): {}",
            named(&g.fitted, &plain)
        ));
    } else if g.fitted.is_empty() {
        notes.push(format!(
            "{how}: every block on its reported magnitudes: {}",
            named(&g.fixed, &plain)
        ));
    } else {
        notes.push(format!(
            "{how}: fixed for {}: {}; a magnitude offset is to be fitted for {}: {}",
            count_blocks(g.fixed.len()),
            named(&g.fixed, &plain),
            count_blocks(g.fitted.len()),
            named(&g.fitted, &plain)
        ));
    }
    if !g.fixed_uncalibrated.is_empty() {
        notes.push(format!(
            "warning: zero point fixed although not calibrated (differential, or STANDARD not \
             INTERNAL/TRANSFORMED) for {}: {}",
            count_blocks(g.fixed_uncalibrated.len()),
            named(&g.fixed_uncalibrated, &plain)
        ));
    }
    if fixed_bands.len() > 1 {
        let parts: Vec<String> = fixed_bands
            .iter()
            .take(MAX_NAMED_BLOCKS)
            .map(|(band, ks)| format!("MAGBAND {band}: {}", named(ks, &plain)))
            .collect();
        notes.push(format!(
            "warning: blocks on a fixed zero point are in {} different bands (no colour \
             correction applied): {}",
            fixed_bands.len(),
            parts.join("; ")
        ));
    }

    // Errors.
    let mag_err = if n_no_err == 0 && n_bad_err == 0 {
        Some(mag_err)
    } else {
        let mut why = Vec::new();
        if n_no_err > 0 {
            why.push(format!("{n_no_err} have no MAGERR"));
        }
        if n_bad_err > 0 {
            why.push(format!("{n_bad_err} have MAGERR = 0"));
        }
        notes.push(format!(
            "mag_err omitted: of {n_total} points, {}",
            why.join(" and ")
        ));
        None
    };

    Ok(Combined {
        t_jd,
        mag,
        mag_err,
        block,
        blocks,
        notes,
    })
}

/// The blocks of each kind of note (indices into the combined blocks).
#[derive(Debug, Default)]
struct Groups {
    unnamed: Vec<usize>,
    adjusted: Vec<usize>,
    ucor_added: Vec<usize>,
    already_reduced: Vec<usize>,
    ucor_off: Vec<usize>,
    observed_distance: Vec<usize>,
    ltc_added: Vec<usize>,
    ltc_in_file: Vec<usize>,
    ltc_off: Vec<usize>,
    observer_frame: Vec<usize>,
    fitted: Vec<usize>,
    fixed: Vec<usize>,
    fixed_uncalibrated: Vec<usize>,
}

/// `block <index> (line <start>, <date>)`.
fn label(index: usize, b: &AlcdefBlock) -> String {
    match &b.metadata.session_date {
        Some(date) => format!("block {index} (line {}, {date})", b.start_line),
        None => format!("block {index} (line {})", b.start_line),
    }
}

/// `1 block`, `n blocks`.
fn count_blocks(n: usize) -> String {
    if n == 1 {
        "1 block".to_owned()
    } else {
        format!("{n} blocks")
    }
}

/// At most [`MAX_NAMED_BLOCKS`] items joined, then how many more (only those shown are built).
fn list<T>(items: &[T], show: impl Fn(&T) -> String) -> String {
    let mut shown: Vec<String> = items.iter().take(MAX_NAMED_BLOCKS).map(show).collect();
    if items.len() > MAX_NAMED_BLOCKS {
        shown.push(format!("and {} more", items.len() - MAX_NAMED_BLOCKS));
    }
    shown.join(", ")
}

/// Upper case, blanks collapsed; `None` if empty.
fn normalized(s: &str) -> Option<String> {
    let words: Vec<&str> = s.split_whitespace().collect();
    if words.is_empty() {
        None
    } else {
        Some(words.join(" ").to_uppercase())
    }
}

fn has_identity(m: &AlcdefMetadata) -> bool {
    m.object_number.is_some()
        || m.mpc_desig.as_deref().and_then(normalized).is_some()
        || normalized(&m.object_name).is_some()
}

/// Same object: by number if both have one, else by designation, else by name; blocks that
/// cannot be compared are taken as the same.
fn same_object(a: &AlcdefMetadata, b: &AlcdefMetadata) -> bool {
    if let (Some(x), Some(y)) = (a.object_number, b.object_number) {
        return x == y;
    }
    let desig = |m: &AlcdefMetadata| m.mpc_desig.as_deref().and_then(normalized);
    if let (Some(x), Some(y)) = (desig(a), desig(b)) {
        return x == y;
    }
    match (normalized(&a.object_name), normalized(&b.object_name)) {
        (Some(x), Some(y)) => x == y,
        _ => true,
    }
}

/// `(999) Zachia`, `Zachia`, `1923 NW` or `an unidentified object`.
fn object_label(m: &AlcdefMetadata) -> String {
    let name = m.object_name.trim();
    match (m.object_number, name.is_empty(), m.mpc_desig.as_deref()) {
        (Some(n), false, _) => format!("({n}) {name}"),
        (Some(n), true, _) => format!("({n})"),
        (None, false, Some(d)) if !d.trim().eq_ignore_ascii_case(name) => {
            format!("{name} ({})", d.trim())
        }
        (None, false, _) => name.to_owned(),
        (None, true, Some(d)) => d.trim().to_owned(),
        (None, true, None) => "an unidentified object".to_owned(),
    }
}

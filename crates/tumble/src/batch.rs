//! Many objects at once: the blind analysis of every lightcurve of a survey, each reduced to one
//! row of results.
//!
//! The input is columnar, as Arrow and Parquet hold it: the points of all objects in flat columns
//! (`t_days`, `mag`, optional `mag_err`, optional `block`) and `offsets`, where object `k` owns
//! points `offsets[k]..offsets[k + 1]` (an Arrow list column's offsets). The front ends (the CLI's
//! `analyze-many` over Parquet, the Python `analyze_many` over Arrow, pandas or Polars, and the
//! Dask and Spark layers over it) hand these columns over without copying them per object, and
//! every one of them calls [`analyze_many`]: the same rows, bit for bit, whichever front end or
//! engine runs it, because each row depends on its object's points and the options alone.
//!
//! One object is analysed exactly as [`crate::analysis::analyze`] analyses one lightcurve (the
//! CLI's `tumble analyze`): the points are sorted by time, a `block` column gives every block its
//! own fitted zero point (blocks numbered in order of first appearance, as the CSV reader's
//! `--block-col` does), and the [`ObjectRow`] keeps the verdict, the adopted two-period fit's
//! frequencies with their standard errors, `Delta BIC` and the best-ranked reading. An object
//! that cannot be analysed (too few points, a NaN, an error of zero) gets a row with its `error`
//! set: one bad lightcurve does not stop a survey.
//!
//! # Presets
//!
//! - [`Preset::Full`] is the analysis of `tumble analyze` with its defaults.
//! - [`Preset::Screen`] is a cheaper search for screening a survey: three periodogram seeds, the
//!   two-period series at order 3 (scans at order 2) and never above it, three candidates, and
//!   the eight simplest readings ranked with the two best refined.
//! - [`Preset::Quick`] is the first stage of a survey: it flags the tumblers and measures their
//!   two periods, and reads nothing (the reading columns are null). Its search is the same
//!   search, narrowed where injection and recovery showed it costs little: two periodogram
//!   seeds, two peaks of the single-period fit's residuals paired with its frequency
//!   ([`SearchOptions::residual_seeds`](crate::fitting::SearchOptions::residual_seeds)), five
//!   prewhitened lines whose relations are searched over the four strongest without aliases,
//!   boxes of `+-0.5/T`, only the best single-period scan and the two best two-period starts
//!   refined (at order 2), and the best refitted once at its best order up to 3
//!   ([`SearchOptions::lean_refits`](crate::fitting::SearchOptions::lean_refits)). The flagged
//!   objects are then read with `screen` or `full`.
//!
//! Measured on the 300 objects of [`synthetic_survey`] (seed 1, at most 300 points each: 246
//! tumblers, 54 principal-axis controls) by `examples/preset_recovery.rs`, one core:
//!
//! | preset | time per object | tumblers flagged | controls flagged | true lattice | best reading true |
//! |---|---|---|---|---|---|
//! | `quick` | 25 ms | 231 (93.9%) | 0 | 205 (83%) | (none read) |
//! | `screen` | 0.9 s | 239 (97.2%) | 0 | 207 (84%) | 37 (15%) |
//!
//! (`full` takes 3 s per object.) The true lattice is the one a reading of the true state
//! needs: both true frequencies are small integer combinations of the adopted pair and back.

use rayon::prelude::*;

use crate::analysis::{self, AnalysisOptions, Report, Verdict};
use crate::fitting::FitData;
use crate::fitting::lines::RelationSearch;
use crate::progress::{NoProgress, Progress};
use crate::timeseries::TimeSeries;

/// Periodogram peaks that seed the full analysis: the default of `tumble analyze --seed-peaks`
/// (a test runs both on one object and compares).
pub const FULL_SEED_PEAKS: usize = 6;

/// Order of the screen's two-period series (the full analysis: 4, and up to 8 for the leading
/// candidates).
pub const SCREEN_ORDER: usize = 3;

/// Periodogram peaks that seed the quick preset (each gives a base and its half).
pub const QUICK_SEED_PEAKS: usize = 2;
/// Peaks of the single-period fit's residuals paired with its frequency (quick preset).
pub const QUICK_RESIDUAL_SEEDS: usize = 2;
/// Box scans refined by Levenberg-Marquardt (quick preset).
pub const QUICK_PAIRS_REFINED: usize = 2;

/// Half width (and step) of the quick preset's scan boxes, in `1/T` (the default: 1, step 0.5).
pub const QUICK_BOX_HALF_WIDTH_RESOLUTIONS: f64 = 0.5;
/// Lines prewhitened by the quick preset (default 10).
pub const QUICK_LINES: usize = 5;
/// Strongest prewhitened lines whose pairs span the quick preset's relation lattices (default 6).
pub const QUICK_RELATION_PAIR_LINES: usize = 4;

/// How thoroughly each object is searched.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Preset {
    /// The analysis of `tumble analyze` with its defaults (six periodogram seeds).
    Full,
    /// The cheaper survey screen (module docs).
    Screen,
    /// The fast first stage of a survey (module docs): flags and periods, no readings.
    Quick,
}

impl Preset {
    pub const ALL: [Preset; 3] = [Preset::Full, Preset::Screen, Preset::Quick];

    /// The preset's name, as the front ends spell it.
    pub fn name(self) -> &'static str {
        match self {
            Preset::Full => "full",
            Preset::Screen => "screen",
            Preset::Quick => "quick",
        }
    }

    /// The preset named `name` (`"full"`, `"screen"` or `"quick"`).
    pub fn from_name(name: &str) -> Result<Preset, BatchError> {
        Preset::ALL
            .into_iter()
            .find(|p| p.name() == name)
            .ok_or_else(|| BatchError::UnknownPreset(name.to_string()))
    }

    /// The analysis options of the preset.
    pub fn options(self) -> AnalysisOptions {
        let mut o = AnalysisOptions::default();
        // `tumble analyze --seed-peaks` defaults to 6.
        o.search.seed_peaks = FULL_SEED_PEAKS;
        if self == Preset::Screen {
            let s = &mut o.search;
            s.order = SCREEN_ORDER;
            s.max_order = SCREEN_ORDER;
            s.single_max_order = s.single_max_order.min(4);
            s.search_order = 2;
            s.seed_peaks = 3;
            s.max_candidates = 3;
            o.max_readings = 8;
            o.rank.refined_readings = 2;
        }
        if self == Preset::Quick {
            let s = &mut o.search;
            // Candidates refined at order 2, the best at its best order up to 3.
            s.order = 2;
            s.max_order = SCREEN_ORDER;
            s.single_max_order = s.single_max_order.min(4);
            s.search_order = 2;
            s.seed_peaks = QUICK_SEED_PEAKS;
            s.box_half_width_resolutions = QUICK_BOX_HALF_WIDTH_RESOLUTIONS;
            s.box_step_resolutions = QUICK_BOX_HALF_WIDTH_RESOLUTIONS;
            s.relations = RelationSearch {
                pair_lines: QUICK_RELATION_PAIR_LINES,
                aliases: 0,
                lines: QUICK_LINES,
            };
            s.residual_seeds = QUICK_RESIDUAL_SEEDS;
            s.single_refined = 1;
            s.pairs_refined = QUICK_PAIRS_REFINED;
            s.max_candidates = QUICK_PAIRS_REFINED;
            s.lean_refits = true;
            o.readings = false;
        }
        o
    }
}

/// What is wrong with a batch as a whole (an object's own failure is its row's `error`).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum BatchError {
    #[error("offsets must start at 0, rise, and end at the number of points ({points}); {what}")]
    Offsets { points: usize, what: String },
    #[error("column {column} has {got} values, but the time column has {points}")]
    ColumnLength {
        column: &'static str,
        got: usize,
        points: usize,
    },
    #[error("unknown preset {0:?} (use \"full\", \"screen\" or \"quick\")")]
    UnknownPreset(String),
    #[error(transparent)]
    Analysis(#[from] analysis::AnalysisError),
}

/// The points of many objects in flat columns (module docs).
#[derive(Debug, Clone, Copy)]
pub struct Objects<'a> {
    offsets: &'a [usize],
    t_days: &'a [f64],
    mag: &'a [f64],
    mag_err: Option<&'a [f64]>,
    block: Option<&'a [i64]>,
}

impl<'a> Objects<'a> {
    /// Check the layout: `offsets` starts at 0, never falls and ends at `t_days.len()`, and every
    /// other column has one value per point. The values themselves are checked per object.
    pub fn new(
        offsets: &'a [usize],
        t_days: &'a [f64],
        mag: &'a [f64],
        mag_err: Option<&'a [f64]>,
        block: Option<&'a [i64]>,
    ) -> Result<Objects<'a>, BatchError> {
        let points = t_days.len();
        let bad = |what: String| Err(BatchError::Offsets { points, what });
        match (offsets.first(), offsets.last()) {
            (Some(0), Some(&last)) if last == points => {}
            (None, _) => return bad("there are none".into()),
            (first, last) => return bad(format!("they run from {first:?} to {last:?}")),
        }
        if let Some(k) = offsets.windows(2).position(|w| w[1] < w[0]) {
            return bad(format!(
                "offset {} ({}) is below offset {k} ({})",
                k + 1,
                offsets[k + 1],
                offsets[k]
            ));
        }
        let lengths = [
            ("mag", Some(mag.len())),
            ("mag_err", mag_err.map(<[f64]>::len)),
            ("block", block.map(<[i64]>::len)),
        ];
        for (column, got) in lengths {
            if let Some(got) = got
                && got != points
            {
                return Err(BatchError::ColumnLength {
                    column,
                    got,
                    points,
                });
            }
        }
        Ok(Objects {
            offsets,
            t_days,
            mag,
            mag_err,
            block,
        })
    }

    /// Number of objects.
    pub fn len(&self) -> usize {
        self.offsets.len() - 1
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The columns of object `k`.
    pub fn object(&self, k: usize) -> ObjectPoints<'a> {
        let r = self.offsets[k]..self.offsets[k + 1];
        ObjectPoints {
            t_days: &self.t_days[r.clone()],
            mag: &self.mag[r.clone()],
            mag_err: self.mag_err.map(|e| &e[r.clone()]),
            block: self.block.map(|b| &b[r]),
        }
    }
}

/// The points of one object.
#[derive(Debug, Clone, Copy)]
pub struct ObjectPoints<'a> {
    pub t_days: &'a [f64],
    pub mag: &'a [f64],
    pub mag_err: Option<&'a [f64]>,
    /// Block labels (any integers); each block gets its own fitted zero point.
    pub block: Option<&'a [i64]>,
}

/// The results of one object: one row of the output table. Absent values (no two-period fit,
/// no reading, an object that failed) are `None`, null in Arrow and Parquet.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ObjectRow {
    pub n_points: u64,
    /// `"tumbling"`, `"one_period"` or `"cannot_answer"` (`None` when the object failed).
    pub verdict: Option<&'static str>,
    /// The verdict is tumbling: two periods are needed.
    pub tumbling: bool,
    /// The data cannot tell (no variation, or blocks too short to test a period).
    pub cannot_answer: bool,
    /// The best single-period fit's frequency (the rotation frequency) and its standard error.
    pub single_freq_cpd: Option<f64>,
    pub sigma_single_freq_cpd: Option<f64>,
    /// The best two-period fit's base frequencies (`f1 < f2`) and their standard errors.
    pub f1_cpd: Option<f64>,
    pub sigma_f1_cpd: Option<f64>,
    pub f2_cpd: Option<f64>,
    pub sigma_f2_cpd: Option<f64>,
    /// `BIC(single) - BIC(two)`.
    pub delta_bic: Option<f64>,
    /// BIC of the nightly-trend null model minus the best period model's (with blocks).
    pub trend_delta_bic: Option<f64>,
    /// The best-ranked reading: its mode (`"LAM"` or `"SAM"`), basis and periods.
    pub reading_mode: Option<&'static str>,
    pub reading_basis: Option<String>,
    pub p_phi_l_days: Option<f64>,
    pub p_phi_s_days: Option<f64>,
    pub p_psi_days: Option<f64>,
    /// Readings ranked, and how many the data do not tell apart from the best.
    pub readings: u64,
    pub indistinguishable_readings: u64,
    /// Why the object could not be analysed.
    pub error: Option<String>,
}

impl ObjectRow {
    /// The row of an object that could not be analysed.
    pub fn failed(n_points: usize, error: String) -> ObjectRow {
        ObjectRow {
            n_points: n_points as u64,
            verdict: None,
            tumbling: false,
            cannot_answer: false,
            single_freq_cpd: None,
            sigma_single_freq_cpd: None,
            f1_cpd: None,
            sigma_f1_cpd: None,
            f2_cpd: None,
            sigma_f2_cpd: None,
            delta_bic: None,
            trend_delta_bic: None,
            reading_mode: None,
            reading_basis: None,
            p_phi_l_days: None,
            p_phi_s_days: None,
            p_psi_days: None,
            readings: 0,
            indistinguishable_readings: 0,
            error: Some(error),
        }
    }

    /// The row of an analysis report.
    pub fn from_report(n_points: usize, report: &Report) -> ObjectRow {
        let single = &report.fit.single;
        let two = report.fit.two.as_ref();
        let best = report.readings_ranked.first();
        ObjectRow {
            n_points: n_points as u64,
            verdict: Some(verdict_name(report.verdict)),
            tumbling: report.verdict == Verdict::Tumbling,
            cannot_answer: report.verdict == Verdict::CannotAnswer,
            single_freq_cpd: single.freqs_cpd.first().copied(),
            sigma_single_freq_cpd: single.sigma_freqs_cpd.first().copied(),
            f1_cpd: two.map(|t| t.freqs_cpd[0]),
            sigma_f1_cpd: two.map(|t| t.sigma_freqs_cpd[0]),
            f2_cpd: two.map(|t| t.freqs_cpd[1]),
            sigma_f2_cpd: two.map(|t| t.sigma_freqs_cpd[1]),
            delta_bic: report.fit.delta_bic,
            trend_delta_bic: report.trend_delta_bic,
            reading_mode: best.map(|r| r.reading.mode.name()),
            reading_basis: best.map(|r| r.basis.clone()),
            p_phi_l_days: best.map(|r| r.reading.p_phi_l_days),
            p_phi_s_days: best.map(|r| r.reading.p_phi_s_days),
            p_psi_days: best.map(|r| r.reading.p_psi_days),
            readings: report.readings_ranked.len() as u64,
            indistinguishable_readings: report.indistinguishable_readings as u64,
            error: None,
        }
    }
}

/// The serde name of a verdict.
fn verdict_name(v: Verdict) -> &'static str {
    match v {
        Verdict::Tumbling => "tumbling",
        Verdict::OnePeriod => "one_period",
        Verdict::CannotAnswer => "cannot_answer",
    }
}

/// The fit data of one object: sorted by time, blocks (if any) numbered in order of first
/// appearance, each with a fitted zero point.
pub fn fit_data(points: &ObjectPoints<'_>) -> Result<FitData, String> {
    let series = TimeSeries::new(
        points.t_days.to_vec(),
        points.mag.to_vec(),
        points.mag_err.map(<[f64]>::to_vec),
    )
    .map_err(|e| e.to_string())?;
    let series = match points.block {
        None => series,
        Some(labels) => {
            let mut names: Vec<i64> = Vec::new();
            let block: Vec<usize> = labels
                .iter()
                .map(|l| match names.iter().position(|n| n == l) {
                    Some(i) => i,
                    None => {
                        names.push(*l);
                        names.len() - 1
                    }
                })
                .collect();
            series
                .with_blocks(&block, &vec![true; names.len()])
                .map_err(|e| e.to_string())?
        }
    };
    FitData::from_series(&series).map_err(|e| e.to_string())
}

/// The row of one object (module docs); never fails, an error goes into the row.
pub fn analyze_object(points: &ObjectPoints<'_>, opts: &AnalysisOptions) -> ObjectRow {
    let n = points.t_days.len();
    let data = match fit_data(points) {
        Ok(d) => d,
        Err(e) => return ObjectRow::failed(n, e),
    };
    match analysis::analyze(&data, opts, &NoProgress) {
        Ok(report) => ObjectRow::from_report(n, &report),
        Err(e) => ObjectRow::failed(n, e.to_string()),
    }
}

/// Every object's row, in object order, the objects in parallel. The options are checked once,
/// before any work; `progress` advances by one per object.
pub fn analyze_many(
    objects: &Objects<'_>,
    opts: &AnalysisOptions,
    progress: &dyn Progress,
) -> Result<Vec<ObjectRow>, BatchError> {
    opts.validate()?;
    progress.start(objects.len() as u64);
    let rows = (0..objects.len())
        .into_par_iter()
        .map(|k| {
            let row = analyze_object(&objects.object(k), opts);
            progress.advance(1);
            row
        })
        .collect();
    Ok(rows)
}

/// A synthetic survey: the injection-recovery harness's random tumblers and principal-axis
/// controls ([`crate::recovery::draw_case`], seeded), each observed with calibrated photometry and
/// thinned to at most `max_points` points (every `ceil(n / max_points)`-th frame), in the flat
/// columns of [`Objects`], with each object's truth.
#[derive(Debug, Clone, PartialEq)]
pub struct Survey {
    pub offsets: Vec<usize>,
    pub t_days: Vec<f64>,
    pub mag: Vec<f64>,
    pub mag_err: Vec<f64>,
    pub truth: Vec<SurveyTruth>,
}

/// What a synthetic object really does.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SurveyTruth {
    /// The harness's case index (the seed of its draw with the survey's seed).
    pub case: u64,
    /// `None` for a principal-axis control.
    pub mode: Option<crate::dynamics::Mode>,
    pub p_phi_l_days: f64,
    pub p_psi_days: f64,
}

impl Survey {
    /// The survey's columns as [`Objects`].
    pub fn objects(&self) -> Objects<'_> {
        Objects {
            offsets: &self.offsets,
            t_days: &self.t_days,
            mag: &self.mag,
            mag_err: Some(&self.mag_err),
            block: None,
        }
    }
}

/// `n_objects` objects of a synthetic survey drawn with `seed` (see [`Survey`]), cases
/// `first_case..first_case + n_objects`, so that a survey can be made in parts; the objects are
/// rendered in parallel and the same arguments give the same bytes. A case whose observation
/// fails (too few frames) is skipped, so a survey may hold fewer objects than asked.
pub fn synthetic_survey(
    n_objects: usize,
    first_case: usize,
    max_points: usize,
    seed: u64,
    progress: &dyn Progress,
) -> Survey {
    let opts = crate::recovery::RecoveryOptions {
        seed,
        ..crate::recovery::RecoveryOptions::default()
    };
    progress.start(n_objects as u64);
    let observed: Vec<_> = (first_case..first_case + n_objects)
        .into_par_iter()
        .map(|index| {
            let mut case = crate::recovery::draw_case(&opts, index);
            case.photometry = crate::recovery::Photometry::Calibrated;
            let out = crate::recovery::observe(&case).ok().map(|obs| {
                let step = obs.t_days.len().div_ceil(max_points.max(1));
                let thin = |v: &[f64]| v.iter().step_by(step).copied().collect::<Vec<f64>>();
                let truth = SurveyTruth {
                    case: index as u64,
                    mode: case.mode,
                    p_phi_l_days: case.p_phi_l_days,
                    p_psi_days: case.p_psi_days,
                };
                (thin(&obs.t_days), thin(&obs.mag), thin(&obs.mag_err), truth)
            });
            progress.advance(1);
            out
        })
        .collect();
    let mut survey = Survey {
        offsets: vec![0],
        t_days: Vec::new(),
        mag: Vec::new(),
        mag_err: Vec::new(),
        truth: Vec::new(),
    };
    for (t, m, e, truth) in observed.into_iter().flatten() {
        survey.t_days.extend(t);
        survey.mag.extend(m);
        survey.mag_err.extend(e);
        survey.offsets.push(survey.t_days.len());
        survey.truth.push(truth);
    }
    survey
}

/// One output column: the values of one field of every row.
#[derive(Debug, Clone, PartialEq)]
pub enum Column {
    U64(Vec<u64>),
    Bool(Vec<bool>),
    /// `None` is null.
    F64(Vec<Option<f64>>),
    /// `None` is null.
    Str(Vec<Option<String>>),
}

/// The rows as columns, named and ordered as [`ROW_COLUMNS`] (for the front ends that write
/// Arrow, Parquet or numpy).
pub fn row_columns(rows: &[ObjectRow]) -> Vec<(&'static str, Column)> {
    let u = |f: fn(&ObjectRow) -> u64| Column::U64(rows.iter().map(f).collect());
    let b = |f: fn(&ObjectRow) -> bool| Column::Bool(rows.iter().map(f).collect());
    let x = |f: fn(&ObjectRow) -> Option<f64>| Column::F64(rows.iter().map(f).collect());
    let s = |f: fn(&ObjectRow) -> Option<String>| Column::Str(rows.iter().map(f).collect());
    let columns = vec![
        u(|r| r.n_points),
        s(|r| r.verdict.map(str::to_string)),
        b(|r| r.tumbling),
        b(|r| r.cannot_answer),
        x(|r| r.single_freq_cpd),
        x(|r| r.sigma_single_freq_cpd),
        x(|r| r.f1_cpd),
        x(|r| r.sigma_f1_cpd),
        x(|r| r.f2_cpd),
        x(|r| r.sigma_f2_cpd),
        x(|r| r.delta_bic),
        x(|r| r.trend_delta_bic),
        s(|r| r.reading_mode.map(str::to_string)),
        s(|r| r.reading_basis.clone()),
        x(|r| r.p_phi_l_days),
        x(|r| r.p_phi_s_days),
        x(|r| r.p_psi_days),
        u(|r| r.readings),
        u(|r| r.indistinguishable_readings),
        s(|r| r.error.clone()),
    ];
    ROW_COLUMNS.into_iter().zip(columns).collect()
}

/// Names of the columns of [`ObjectRow`], in order (the schema of the output tables).
pub const ROW_COLUMNS: [&str; 20] = [
    "n_points",
    "verdict",
    "tumbling",
    "cannot_answer",
    "single_freq_cpd",
    "sigma_single_freq_cpd",
    "f1_cpd",
    "sigma_f1_cpd",
    "f2_cpd",
    "sigma_f2_cpd",
    "delta_bic",
    "trend_delta_bic",
    "reading_mode",
    "reading_basis",
    "p_phi_l_days",
    "p_phi_s_days",
    "p_psi_days",
    "readings",
    "indistinguishable_readings",
    "error",
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn offsets_are_checked() {
        let t = [0.0, 1.0, 2.0];
        let m = [0.0; 3];
        assert!(Objects::new(&[0, 3], &t, &m, None, None).is_ok());
        for bad in [&[][..], &[1, 3], &[0, 2], &[0, 2, 1, 3]] {
            let e = Objects::new(bad, &t, &m, None, None).unwrap_err();
            assert!(matches!(e, BatchError::Offsets { .. }), "{bad:?}: {e}");
        }
        let e = Objects::new(&[0, 3], &t, &m[..2], None, None).unwrap_err();
        assert_eq!(
            e.to_string(),
            "column mag has 2 values, but the time column has 3"
        );
    }

    #[test]
    fn row_columns_are_the_serialized_fields_in_order() {
        let row = ObjectRow::failed(3, "x".into());
        let v = serde_json::to_value(&row).unwrap();
        let keys: Vec<&str> = v.as_object().unwrap().keys().map(String::as_str).collect();
        let mut sorted = ROW_COLUMNS.to_vec();
        sorted.sort_unstable();
        assert_eq!(keys, sorted);
    }

    /// Every column holds, row by row, the value serde writes for that field.
    #[test]
    fn row_columns_hold_the_rows_fields() {
        let mut ok = ObjectRow::failed(5, "bad".into());
        ok.error = None;
        ok.f1_cpd = Some(1.5);
        ok.reading_mode = Some("SAM");
        ok.readings = 7;
        ok.tumbling = true;
        let rows = [ok, ObjectRow::failed(3, "x".into())];
        for (name, column) in row_columns(&rows) {
            for (k, row) in rows.iter().enumerate() {
                let want = serde_json::to_value(row).unwrap()[name].clone();
                let got = match &column {
                    Column::U64(v) => serde_json::json!(v[k]),
                    Column::Bool(v) => serde_json::json!(v[k]),
                    Column::F64(v) => serde_json::json!(v[k]),
                    Column::Str(v) => serde_json::json!(v[k]),
                };
                assert_eq!(got, want, "{name}, row {k}");
            }
        }
    }

    #[test]
    fn presets_parse_and_validate() {
        for p in Preset::ALL {
            assert_eq!(Preset::from_name(p.name()), Ok(p));
            p.options().validate().unwrap();
        }
        assert!(Preset::from_name("fast").is_err());
    }
}

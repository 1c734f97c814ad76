//! The whole analysis of a series as one serialisable summary: the blind analysis ([`analyze`](super::analyze)),
//! the readings of the best lattice and of every competing one, the spectra of the data on the
//! adopted zero points, and the comparison with published values.
//!
//! # Spectra on the adopted zero points
//!
//! The dirty and CLEAN spectra are of the magnitudes with the adopted fit's block zero points
//! applied ([`crate::fitting::Fit::corrected_mag`]), on times from the first point: with floating
//! zero points the raw magnitudes carry a step at every block edge, whose power would leak over
//! the whole spectrum. The spectral window is on a grid from 0 with CLEAN's spacing, and the peaks
//! are told from its aliases ([`find_peaks`]).
//!
//! # Competing lattices and published values
//!
//! Every two-period candidate within [`FIT_BIC_STRONG_EVIDENCE`] of the best (by its BIC at its
//! best order) is read as well: the data do not choose between them, so neither do the readings.
//! A published period (or pair) is compared with the fit directly (difference in hours, percent
//! and standard errors) and through the model: the fit held at the published frequencies, at the
//! best fit's order, and its BIC against the best.
//!
//! # Units and the schema
//!
//! The library works in cycles per day; the summary is in the units observers quote, cycles per
//! hour (`f / 24`) and hours (`24 P`), named in every field. Fields that only exist for some data
//! (the two-period fit, the published comparison, aliases) are absent when they do not apply;
//! fields that are always meaningful but unknown are `null`. Serialised through
//! `serde_json::Value` every object's keys come out sorted (the field order here is alphabetical
//! too, so a direct serialisation gives the same order wherever no reading is flattened in).

use serde::Serialize;

use super::{AnalysisError, AnalysisOptions, RankedReading, ReadingModel, Report, Verdict};
use crate::alcdef::{Alcdef, BlockSummary, Combined};
use crate::fitting::{self, Analysis, Fit, FitData};
use crate::interpretation::{BasisReading, InterpretOptions, Reading, interpret_bases};
use crate::lattice::IBasis;
use crate::progress::Progress;
use crate::spectra::{
    AliasKind, CleanOptions, CleanResult, FreqGrid, Peak, PeakOptions, SumMethod, clean,
    find_peaks, spectral_window,
};
use crate::timeseries::TimeSeries;
use crate::timeseries::csv::CsvSeries;
use crate::tolerances::FIT_BIC_STRONG_EVIDENCE;

fn per_hour(f_cpd: f64) -> f64 {
    f_cpd / 24.0
}

/// Published values to compare the analysis with.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Published {
    /// A single period, hours.
    pub period_hours: Option<f64>,
    /// A pair of base frequencies, cycles/hour (any order).
    pub pair_per_hour: Option<[f64; 2]>,
}

impl Published {
    /// Every value positive and finite.
    pub fn validate(&self) -> Result<(), AnalysisError> {
        let bad = |name, value: f64| AnalysisError::InvalidOption {
            name,
            value,
            reason: "must be positive and finite",
        };
        if let Some(p) = self.period_hours
            && !(p.is_finite() && p > 0.0)
        {
            return Err(bad("published period_hours", p));
        }
        if let Some(v) = self.pair_per_hour
            && let Some(f) = v.iter().find(|f| !(f.is_finite() && **f > 0.0))
        {
            return Err(bad("published pair_per_hour", *f));
        }
        Ok(())
    }
}

/// A block of a series that names its blocks (e.g. a CSV's block column).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NamedBlock {
    pub fit_offset: bool,
    pub index: usize,
    pub n_points: usize,
    pub name: String,
}

/// What the summary says of one block of the input.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum InputBlock {
    /// An ALCDEF block and what was done to it.
    Alcdef(BlockSummary),
    Named(NamedBlock),
}

/// Where the series came from (reported as given).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Source {
    /// The input's name (e.g. its path).
    pub name: String,
    /// The time scale of the series' times (`"JD"`, `"MJD"`, `"days"`).
    pub time_scale: String,
    pub blocks: Vec<InputBlock>,
    /// The reader's notes and warnings.
    pub notes: Vec<String>,
}

impl Source {
    /// An ALCDEF file named `name` and its combined blocks: the parser's warnings (as
    /// `name:line: message`), then the combination's notes.
    pub fn from_alcdef(name: &str, file: &Alcdef, combined: &Combined) -> Source {
        let warnings = file
            .warnings
            .iter()
            .map(|w| format!("{name}:{}: {}", w.line, w.message));
        Source {
            name: name.to_string(),
            time_scale: "JD".into(),
            blocks: combined
                .blocks
                .iter()
                .cloned()
                .map(InputBlock::Alcdef)
                .collect(),
            notes: warnings.chain(combined.notes.iter().cloned()).collect(),
        }
    }

    /// A CSV text named `name`: skipped rows and sorting noted, the blocks of its block column
    /// (or one block, `"all"`, on one zero point).
    pub fn from_csv(name: &str, csv: &CsvSeries) -> Source {
        let mut notes = Vec::new();
        if csv.skipped_rows > 0 {
            notes.push(format!("skipped {} invalid rows", csv.skipped_rows));
        }
        if csv.was_unsorted {
            notes.push("the file is not in time order; sorted".into());
        }
        let s = &csv.series;
        let blocks = match s.blocks() {
            Some(of_point) => csv
                .block_names
                .iter()
                .enumerate()
                .map(|(index, name)| NamedBlock {
                    fit_offset: s.zero_point_fitted()[index],
                    index,
                    n_points: of_point.iter().filter(|&&b| b == index).count(),
                    name: name.clone(),
                })
                .collect(),
            None => vec![NamedBlock {
                fit_offset: false,
                index: 0,
                n_points: s.len(),
                name: "all".into(),
            }],
        };
        Source {
            name: name.to_string(),
            time_scale: csv.time_format.to_string(),
            blocks: blocks.into_iter().map(InputBlock::Named).collect(),
            notes,
        }
    }
}

/// A one- or two-period fit, in hours and cycles/hour.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FitSummary {
    pub bic: f64,
    pub chi2: f64,
    /// BIC less the best of its kind.
    pub delta_bic: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub f1_per_hour: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub f1_sigma_per_hour: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub f2_per_hour: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub f2_sigma_per_hour: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub f_per_hour: Option<f64>,
    pub n_parameters: usize,
    pub order: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub p1_hours: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub p2_hours: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub period_hours: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub period_sigma_hours: Option<f64>,
    pub red_noise_beta: f64,
    pub reduced_chi2: f64,
    pub rms_residual_mag: f64,
}

/// `sigma_P = sigma_f / f^2` of a single-period fit, hours.
fn period_sigma_hours(fit: &Fit) -> f64 {
    24.0 * fit.sigma_freqs_cpd[0] / (fit.freqs_cpd[0] * fit.freqs_cpd[0])
}

impl FitSummary {
    fn new(fit: &Fit, best_bic: f64) -> FitSummary {
        let two = fit.is_two_period();
        let if_two = |v: f64| two.then_some(v);
        let if_one = |v: f64| (!two).then_some(v);
        FitSummary {
            bic: fit.bic,
            chi2: fit.chi2,
            delta_bic: fit.bic - best_bic,
            f1_per_hour: if_two(per_hour(fit.freqs_cpd[0])),
            f1_sigma_per_hour: if_two(per_hour(fit.sigma_freqs_cpd[0])),
            f2_per_hour: two.then(|| per_hour(fit.freqs_cpd[1])),
            f2_sigma_per_hour: two.then(|| per_hour(fit.sigma_freqs_cpd[1])),
            f_per_hour: if_one(per_hour(fit.freqs_cpd[0])),
            n_parameters: fit.n_parameters,
            order: fit.order,
            p1_hours: if_two(24.0 * fit.period_days(0)),
            p2_hours: two.then(|| 24.0 * fit.period_days(1)),
            period_hours: if_one(24.0 * fit.period_days(0)),
            period_sigma_hours: if_one(period_sigma_hours(fit)),
            red_noise_beta: fit.red_noise_beta,
            reduced_chi2: fit.reduced_chi2,
            rms_residual_mag: fit.rms_residual_mag,
        }
    }
}

/// A two-period candidate, ranked by its BIC at its best order.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CandidateSummary {
    pub best_order: usize,
    /// The fit; its `delta_bic` is `rank_bic` less the best candidate's.
    #[serde(flatten)]
    pub fit: FitSummary,
    /// 1 = best.
    pub rank: usize,
    pub rank_bic: f64,
    pub seed_per_hour: [f64; 2],
}

/// One term `j f1 + k f2` of the best two-period fit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TermSummary {
    pub amplitude_mag: f64,
    pub freq_per_hour: f64,
    pub j: i32,
    pub k: i32,
    pub sigma_amplitude_mag: f64,
    pub significant: bool,
    pub snr: f64,
}

/// A reading of a basis of the fitted lattice ([`BasisReading`] in cycles/hour).
#[derive(Debug, Clone, Serialize)]
pub struct ReadingSummary {
    pub basis: String,
    pub g1_per_hour: f64,
    pub g2_per_hour: f64,
    #[serde(flatten)]
    pub reading: Reading,
}

impl From<&BasisReading> for ReadingSummary {
    fn from(r: &BasisReading) -> ReadingSummary {
        ReadingSummary {
            basis: r.basis.clone(),
            g1_per_hour: per_hour(r.g1_cpd),
            g2_per_hour: per_hour(r.g2_cpd),
            reading: r.reading.clone(),
        }
    }
}

/// A ranked reading ([`RankedReading`] in cycles/hour).
#[derive(Debug, Clone, Serialize)]
pub struct RankedSummary {
    pub basis: String,
    pub g1_per_hour: f64,
    pub g2_per_hour: f64,
    pub model: Option<ReadingModel>,
    pub rank: usize,
    #[serde(flatten)]
    pub reading: Reading,
    pub refined: bool,
    pub score: f64,
    pub superlattice: bool,
}

impl From<&RankedReading> for RankedSummary {
    fn from(r: &RankedReading) -> RankedSummary {
        RankedSummary {
            basis: r.basis.clone(),
            g1_per_hour: per_hour(r.g1_cpd),
            g2_per_hour: per_hour(r.g2_cpd),
            model: r.model,
            rank: r.rank,
            reading: r.reading.clone(),
            refined: r.refined,
            score: r.score,
            superlattice: r.superlattice,
        }
    }
}

/// A term of the lattice in its reduced basis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LatticeTerm {
    pub amplitude_mag: f64,
    pub j: i64,
    pub k: i64,
}

/// The lattice of the best fit's significant terms ([`super::LatticeReport`] in cycles/hour).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LatticeSummary {
    pub basis_fit_coordinates: IBasis,
    pub g1_per_hour: f64,
    pub g2_per_hour: f64,
    pub index: i64,
    pub terms: Vec<LatticeTerm>,
}

/// A line of the spectrum's line search.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LineSummary {
    pub amplitude_mag: f64,
    pub freq_per_hour: f64,
    pub sigma_freq_per_hour: f64,
    pub snr: f64,
}

/// A peak of the dirty spectrum on the adopted zero points.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PeakSummary {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub alias_kind: Option<AliasKind>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub alias_of_per_hour: Option<f64>,
    pub freq_per_hour: f64,
    pub period_hours: f64,
    pub power: f64,
    pub snr: f64,
}

impl From<&Peak> for PeakSummary {
    fn from(p: &Peak) -> PeakSummary {
        PeakSummary {
            alias_kind: p.alias_of.as_ref().map(|a| a.kind),
            alias_of_per_hour: p.alias_of.as_ref().map(|a| per_hour(a.parent_freq_cpd)),
            freq_per_hour: per_hour(p.freq_cpd),
            period_hours: 24.0 / p.freq_cpd,
            power: p.power,
            snr: p.snr,
        }
    }
}

/// An admissible reading of a competing candidate.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CompetingReading {
    pub admissible_fraction: f64,
    pub basis: String,
    pub description: String,
    /// Number of significant terms the ellipsoid cannot produce in this mode.
    pub forbidden_terms: usize,
}

/// A candidate the data do not tell from the best, with its admissible readings.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CompetingCandidate {
    pub admissible_readings: Vec<CompetingReading>,
    pub delta_bic: f64,
    pub f1_per_hour: f64,
    pub f2_per_hour: f64,
    pub rank: usize,
}

/// The best single period against a published one.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PublishedSingle {
    /// BIC of the fit held at the published period (same order) less the best single fit's.
    pub bic_at_published_minus_best: f64,
    pub difference_hours: f64,
    pub difference_percent: f64,
    pub difference_sigmas: f64,
    pub fitted_period_hours: f64,
    pub published_period_hours: f64,
}

/// The candidate nearest a published pair (largest of the two differences).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct NearestCandidate {
    pub delta_bic: f64,
    pub f1_difference_sigmas: f64,
    pub f1_minus_published_per_hour: f64,
    pub f1_per_hour: f64,
    pub f2_difference_sigmas: f64,
    pub f2_minus_published_per_hour: f64,
    pub f2_per_hour: f64,
    pub rank: usize,
}

/// The two-period candidates against a published pair.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PublishedPair {
    /// BIC of the fit held at the published pair (the best fit's order) less the best two-period
    /// fit's; `None` when the held fit fails.
    pub bic_at_published_minus_best_two: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub nearest_candidate: Option<NearestCandidate>,
    pub published_f1_per_hour: f64,
    pub published_f2_per_hour: f64,
}

/// The comparison with published values.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PublishedComparison {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pair: Option<PublishedPair>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub single: Option<PublishedSingle>,
}

/// The whole analysis in observers' units (module docs): what `tumble analyze` writes as
/// `summary.json`.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    pub bic_threshold: f64,
    pub blocks: Vec<InputBlock>,
    pub candidates: Vec<CandidateSummary>,
    pub competing_candidates_readings: Vec<CompetingCandidate>,
    pub delta_bic_single_minus_two: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub f1_per_hour: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub f1_sigma_per_hour: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub f2_per_hour: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub f2_sigma_per_hour: Option<f64>,
    pub fmin_per_hour: f64,
    pub global_scan_evaluations: usize,
    pub indistinguishable_readings: usize,
    pub input: String,
    /// The readings of the best two-period fit's lattice.
    pub interpretations: Vec<ReadingSummary>,
    pub lattice: Option<LatticeSummary>,
    pub lines: Vec<LineSummary>,
    pub n_points: usize,
    /// The input's notes, then the analysis'.
    pub notes: Vec<String>,
    pub pairs_scanned: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub published: Option<PublishedComparison>,
    pub readings_ranked: Vec<RankedSummary>,
    pub seed_bases_per_hour: Vec<f64>,
    pub single: FitSummary,
    pub single_candidates: Vec<FitSummary>,
    pub single_period_doubled_from_monomodal: bool,
    pub single_period_hours: f64,
    pub single_period_rejected: bool,
    pub single_period_sigma_hours: f64,
    pub span_days: f64,
    pub spectrum_peaks_per_hour: Vec<PeakSummary>,
    pub time_scale: String,
    pub trend_delta_bic: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub two: Option<FitSummary>,
    pub two_period_preferred_by_bic: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub two_terms: Option<Vec<TermSummary>>,
    pub verdict: Verdict,
}

/// The analysis with everything a front end shows beside its [`Summary`].
#[derive(Debug, Clone)]
pub struct Study {
    pub report: Report,
    /// The readings of the best two-period fit's lattice (empty without one).
    pub readings: Vec<BasisReading>,
    /// The fit data the analysis ran on.
    pub data: FitData,
    /// The data's times as the fit holds them ([`FitData::t_days`]), days.
    pub t_days: Vec<f64>,
    /// The first time, days (the origin of the spectra's times).
    pub t0_days: f64,
    /// The magnitudes on the adopted fit's zero points.
    pub corrected_mag: Vec<f64>,
    /// Dirty and CLEAN spectra of the corrected magnitudes.
    pub clean: CleanResult,
    /// Peaks of the dirty spectrum, aliases marked.
    pub peaks: Vec<Peak>,
    pub summary: Summary,
}

impl Study {
    /// The adopted fit: the best two-period fit when there is one, else the single period.
    pub fn adopted(&self) -> &Fit {
        self.report
            .fit
            .two
            .as_ref()
            .unwrap_or(&self.report.fit.single)
    }
}

/// The readings of a two-period fit's lattice ([`interpret_bases`]).
fn readings_of_lattice(
    two: &Fit,
    fmin_cpd: f64,
    interpret: &InterpretOptions,
) -> Result<Vec<BasisReading>, AnalysisError> {
    let terms: Vec<(i32, i32)> = two.significant_terms().iter().map(|t| (t.j, t.k)).collect();
    Ok(interpret_bases(
        two.freqs_cpd[0],
        two.freqs_cpd[1],
        &terms,
        fmin_cpd,
        interpret,
    )?)
}

/// The analysis of `series` (module docs): [`analyze`](super::analyze) with `progress`, then
/// [`summarize`] with `clean_progress`.
pub fn study(
    series: &TimeSeries,
    source: &Source,
    opts: &AnalysisOptions,
    published: &Published,
    progress: &dyn Progress,
    clean_progress: &dyn Progress,
) -> Result<Study, AnalysisError> {
    published.validate()?;
    let data = FitData::from_series(series)?;
    let report = super::analyze(&data, opts, progress)?;
    summarize(
        series,
        data,
        report,
        source,
        opts,
        published,
        clean_progress,
    )
}

/// Everything after [`analyze`](super::analyze): the readings, the spectra on the adopted zero points, the
/// published comparison and the [`Summary`]. `data` is the fit data of `series` on which `report`
/// was made ([`FitData::from_series`]); the magnitude errors are the series'.
pub fn summarize(
    series: &TimeSeries,
    data: FitData,
    report: Report,
    source: &Source,
    opts: &AnalysisOptions,
    published: &Published,
    progress: &dyn Progress,
) -> Result<Study, AnalysisError> {
    published.validate()?;
    let a = &report.fit;
    let adopted = a.two.as_ref().unwrap_or(&a.single);
    let readings = match &a.two {
        Some(two) => readings_of_lattice(two, a.fmin_cpd, &opts.interpret)?,
        None => Vec::new(),
    };

    let t_days = data.t_days();
    let t0_days = t_days.iter().copied().fold(f64::INFINITY, f64::min);
    let corrected_mag = adopted.corrected_mag(&data);
    let t_rel: Vec<f64> = t_days.iter().map(|t| t - t0_days).collect();
    let on_zero_points = TimeSeries::new(
        t_rel,
        corrected_mag.clone(),
        series.mag_err().map(<[f64]>::to_vec),
    )?;
    let cl = clean(
        &on_zero_points,
        &CleanOptions {
            fmax_cpd: a.fmax_cpd,
            ..CleanOptions::default()
        },
        progress,
    )?;
    let wgrid = FreqGrid::new(0.0, cl.grid.df_cpd(), cl.grid.n())?;
    let window = spectral_window(&on_zero_points, &wgrid, SumMethod::Direct)?.power();
    let peaks = find_peaks(
        &cl.grid,
        &cl.dirty_power,
        Some((&wgrid, &window)),
        &PeakOptions::for_span(on_zero_points.span_days()),
    )?;

    let best_two_bic = a.candidates.first().map_or(f64::NAN, |c| c.rank_bic);
    let competing = competing_readings(a, best_two_bic, &opts.interpret)?;
    let published = compare_published(&data, a, opts.search.order, published)?;
    let summary = Summary {
        bic_threshold: FIT_BIC_STRONG_EVIDENCE,
        blocks: source.blocks.clone(),
        candidates: a
            .candidates
            .iter()
            .enumerate()
            .map(|(i, c)| CandidateSummary {
                best_order: c.best_order,
                fit: FitSummary {
                    // Ranked (and compared) by the BIC at the best order.
                    delta_bic: c.rank_bic - best_two_bic,
                    ..FitSummary::new(&c.fit, best_two_bic)
                },
                rank: i + 1,
                rank_bic: c.rank_bic,
                seed_per_hour: [per_hour(c.seed_cpd[0]), per_hour(c.seed_cpd[1])],
            })
            .collect(),
        competing_candidates_readings: competing,
        delta_bic_single_minus_two: a.delta_bic,
        f1_per_hour: a.two.as_ref().map(|t| per_hour(t.freqs_cpd[0])),
        f1_sigma_per_hour: a.two.as_ref().map(|t| per_hour(t.sigma_freqs_cpd[0])),
        f2_per_hour: a.two.as_ref().map(|t| per_hour(t.freqs_cpd[1])),
        f2_sigma_per_hour: a.two.as_ref().map(|t| per_hour(t.sigma_freqs_cpd[1])),
        fmin_per_hour: per_hour(a.fmin_cpd),
        global_scan_evaluations: a.global_evaluations,
        indistinguishable_readings: report.indistinguishable_readings,
        input: source.name.clone(),
        interpretations: readings.iter().map(ReadingSummary::from).collect(),
        lattice: report.lattice.as_ref().map(|l| LatticeSummary {
            basis_fit_coordinates: l.basis,
            g1_per_hour: per_hour(l.g_cpd[0]),
            g2_per_hour: per_hour(l.g_cpd[1]),
            index: l.index,
            terms: l
                .terms
                .iter()
                .map(|(c, amp)| LatticeTerm {
                    amplitude_mag: *amp,
                    j: c[0],
                    k: c[1],
                })
                .collect(),
        }),
        lines: a
            .lines
            .iter()
            .map(|l| LineSummary {
                amplitude_mag: l.amplitude_mag,
                freq_per_hour: per_hour(l.freq_cpd),
                sigma_freq_per_hour: per_hour(l.sigma_freq_cpd),
                snr: l.snr,
            })
            .collect(),
        n_points: data.len(),
        notes: source.notes.iter().chain(&report.notes).cloned().collect(),
        pairs_scanned: a.pairs_scanned,
        published,
        readings_ranked: report
            .readings_ranked
            .iter()
            .map(RankedSummary::from)
            .collect(),
        seed_bases_per_hour: a.bases_cpd.iter().map(|f| per_hour(*f)).collect(),
        single: FitSummary::new(&a.single, a.single.bic),
        single_candidates: a
            .single_candidates
            .iter()
            .map(|f| FitSummary::new(f, a.single.bic))
            .collect(),
        single_period_doubled_from_monomodal: a.single_monomodal.is_some(),
        single_period_hours: 24.0 * a.single.period_days(0),
        single_period_rejected: report.single_period_rejected,
        single_period_sigma_hours: period_sigma_hours(&a.single),
        span_days: data.span_days(),
        spectrum_peaks_per_hour: peaks.iter().map(PeakSummary::from).collect(),
        time_scale: source.time_scale.clone(),
        trend_delta_bic: report.trend_delta_bic,
        two: a.two.as_ref().map(|t| FitSummary::new(t, t.bic)),
        two_period_preferred_by_bic: a.single_period_rejected,
        two_terms: a.two.as_ref().map(|t| {
            t.terms
                .iter()
                .map(|term| TermSummary {
                    amplitude_mag: term.amplitude_mag,
                    freq_per_hour: per_hour(term.freq_cpd.abs()),
                    j: term.term.j,
                    k: term.term.k,
                    sigma_amplitude_mag: term.sigma_amplitude_mag,
                    significant: term.significant,
                    snr: term.snr,
                })
                .collect()
        }),
        verdict: report.verdict,
    };
    Ok(Study {
        readings,
        t_days,
        t0_days,
        corrected_mag,
        clean: cl,
        peaks,
        summary,
        data,
        report,
    })
}

/// The admissible readings of every candidate within [`FIT_BIC_STRONG_EVIDENCE`] of the best.
fn competing_readings(
    a: &Analysis,
    best_two_bic: f64,
    interpret: &InterpretOptions,
) -> Result<Vec<CompetingCandidate>, AnalysisError> {
    let mut competing = Vec::new();
    for (i, c) in a.candidates.iter().enumerate() {
        if c.rank_bic - best_two_bic >= FIT_BIC_STRONG_EVIDENCE {
            break;
        }
        let r = readings_of_lattice(&c.fit, a.fmin_cpd, interpret)?;
        competing.push(CompetingCandidate {
            admissible_readings: r
                .iter()
                .filter(|r| r.reading.admissible)
                .map(|r| CompetingReading {
                    admissible_fraction: r.reading.admissible_fraction,
                    basis: r.basis.clone(),
                    description: r.reading.description.clone(),
                    forbidden_terms: r.reading.forbidden_terms.len(),
                })
                .collect(),
            delta_bic: c.rank_bic - best_two_bic,
            f1_per_hour: per_hour(c.fit.freqs_cpd[0]),
            f2_per_hour: per_hour(c.fit.freqs_cpd[1]),
            rank: i + 1,
        });
    }
    Ok(competing)
}

/// How close the analysis comes to published values, and how the model rates them (module
/// docs); `order` is the two-period order used when there is no two-period fit.
fn compare_published(
    data: &FitData,
    a: &Analysis,
    order: usize,
    published: &Published,
) -> Result<Option<PublishedComparison>, AnalysisError> {
    let single = match published.period_hours {
        Some(p_h) => {
            let s = &a.single;
            let p = 24.0 * s.period_days(0);
            let sp = period_sigma_hours(s);
            let held = fitting::fit(data, &[24.0 / p_h], s.order, false)?;
            Some(PublishedSingle {
                bic_at_published_minus_best: held.bic - s.bic,
                difference_hours: p - p_h,
                difference_percent: 100.0 * (p / p_h - 1.0),
                difference_sigmas: (p - p_h) / sp,
                fitted_period_hours: p,
                published_period_hours: p_h,
            })
        }
        None => None,
    };
    let pair = published.pair_per_hour.map(|v| {
        let (g1, g2) = (v[0].min(v[1]), v[0].max(v[1]));
        let best_bic = a.candidates.first().map_or(f64::NAN, |c| c.rank_bic);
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
            })
            .map(|(i, c, d1, d2)| NearestCandidate {
                delta_bic: c.rank_bic - best_bic,
                f1_difference_sigmas: d1 / per_hour(c.fit.sigma_freqs_cpd[0]),
                f1_minus_published_per_hour: d1,
                f1_per_hour: per_hour(c.fit.freqs_cpd[0]),
                f2_difference_sigmas: d2 / per_hour(c.fit.sigma_freqs_cpd[1]),
                f2_minus_published_per_hour: d2,
                f2_per_hour: per_hour(c.fit.freqs_cpd[1]),
                rank: i + 1,
            });
        let order = a.two.as_ref().map_or(order, |t| t.order);
        let held = fitting::fit(data, &[24.0 * g1, 24.0 * g2], order, false).ok();
        PublishedPair {
            bic_at_published_minus_best_two: held
                .map(|h| h.bic - a.two.as_ref().map_or(f64::NAN, |t| t.bic)),
            nearest_candidate: nearest,
            published_f1_per_hour: g1,
            published_f2_per_hour: g2,
        }
    });
    Ok((single.is_some() || pair.is_some()).then_some(PublishedComparison { pair, single }))
}

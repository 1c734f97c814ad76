//! The blind analysis of a lightcurve: from photometry to ranked physical readings.
//!
//! The pipeline joins [`crate::fitting`] (one- and two-period Fourier fits, the choice between
//! them), [`crate::lattice`] (the lattice of the significant terms and its bases) and
//! [`crate::interpretation`] (which bases can be `(f_phi, f_psi)` of a torque-free ellipsoid), and
//! ranks the readings. Front ends (the CLI's `analyze`, the injection-recovery harness of
//! [`crate::recovery`]) call [`analyze`] and present its [`Report`]; [`study`] (or [`analyze`]
//! then [`summarize`]) adds the spectra on the adopted zero points, the readings of every
//! competing lattice and the published comparison, as the serialisable [`Summary`]
//! ([`summary`]).
//!
//! # Readings from the lattice
//!
//! The readings are not made from the fit's basis alone. The significant terms of the best
//! two-period fit span a lattice `L`; its reduced basis and every other basis with coefficients of
//! at most [`AnalysisOptions::max_basis_coef`] in it ([`crate::lattice::small_bases`]), and the
//! bases of the three index-2 lattices containing `L` (a weak line can leave the data one index
//! short of what the ellipsoid shows), are each read by [`crate::interpretation::interpret`].
//! Readings that are inadmissible for every shape of the range, or that need a term a triaxial
//! ellipsoid cannot produce, are dropped; the rest are the same physical state whenever their
//! mode, `P_phi_L` and `P_psi` agree (to `SAME_READING_REL` = 1e-6), and are merged.

mod rank;
pub mod summary;

pub use summary::{Published, Source, Study, Summary, study, summarize};

pub use rank::{
    CommonLines, INDISTINGUISHABLE_DCHI2, MisfitDetail, RankOptions, plausible, state_misfit,
};

use rank::{HALF_LINE_SNR, SUPERLATTICE_PENALTY};
use rayon::prelude::*;

use crate::fitting::{self, Analysis, FitData, FitError, SearchOptions};
use crate::interpretation::{InterpretError, InterpretOptions, Reading, interpret};
use crate::lattice::{self, IBasis, IVec};
use crate::progress::Progress;

/// Two readings are one state when mode agrees and `P_phi_L`, `P_psi` agree to this (relative):
/// readings of one lattice differ by integer combinations, i.e. by far more than this.
pub(crate) const SAME_READING_REL: f64 = 1e-6;

/// Options of [`analyze`].
#[derive(Debug, Clone, PartialEq)]
pub struct AnalysisOptions {
    pub search: SearchOptions,
    pub interpret: InterpretOptions,
    /// Largest coefficient, in the reduced basis, of the basis vectors read (default 2).
    pub max_basis_coef: i64,
    /// Most readings returned in [`Report::readings_ranked`] (default 40).
    pub max_readings: usize,
    /// The simulated-content ranking.
    pub rank: RankOptions,
    /// Read the adopted two-period fit physically (default true): its lattice and the ranked
    /// readings. Off, [`Report::lattice`] is `None` and there are no readings: a screen that
    /// only flags tumblers and measures their periods, for the objects to be read later.
    pub readings: bool,
}

impl Default for AnalysisOptions {
    fn default() -> Self {
        AnalysisOptions {
            search: SearchOptions::default(),
            interpret: InterpretOptions::default(),
            max_basis_coef: 2,
            max_readings: 400,
            rank: RankOptions::default(),
            readings: true,
        }
    }
}

/// What went wrong.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum AnalysisError {
    #[error(transparent)]
    Fit(#[from] FitError),
    #[error(transparent)]
    Interpret(#[from] InterpretError),
    #[error(transparent)]
    Spectra(#[from] crate::spectra::SpectraError),
    #[error(transparent)]
    Series(#[from] crate::timeseries::TimeSeriesError),
    #[error("invalid analysis option {name} = {value}: {reason}")]
    InvalidOption {
        name: &'static str,
        value: f64,
        reason: &'static str,
    },
}

/// The lattice of the best two-period fit's significant terms.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct LatticeReport {
    /// The reduced basis in the fit's `(j, k)` coordinates (columns `b1`, `b2`).
    pub basis: IBasis,
    /// Its frequencies `g1 < g2`, c/d.
    pub g_cpd: [f64; 2],
    /// Index of the term lattice in the fit's basis (1: the fit's basis is the lattice's).
    pub index: i64,
    /// The significant terms in the reduced basis, with their amplitudes (mag).
    pub terms: Vec<(IVec, f64)>,
}

/// A physical reading with its place in the ranking.
#[derive(Debug, Clone, serde::Serialize)]
pub struct RankedReading {
    /// 1 = best.
    pub rank: usize,
    /// Lower is better (see [`rank`](self)): the content misfit; comparable between readings with
    /// the same `refined`.
    pub score: f64,
    /// Whether the score is from the full grid with a local refinement (the best readings), or
    /// from the coarse first stage.
    pub refined: bool,
    /// Whether the reading is of an index-2 superlattice of the term lattice.
    pub superlattice: bool,
    /// The basis read, in the fit's `(f1, f2)`, e.g. `"f1, f2 - 2 f1"` or `"f1/2, f2"`.
    pub basis: String,
    pub g1_cpd: f64,
    pub g2_cpd: f64,
    /// The best ellipsoid and geometry of the ranking's comparison (a start for
    /// [`crate::inversion`]); `None` when no grid node could be evaluated.
    pub model: Option<ReadingModel>,
    #[serde(flatten)]
    pub reading: Reading,
}

/// The shape and geometry at which a reading's simulated lines matched the data best.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ReadingModel {
    pub b_over_a: f64,
    pub c_over_a: f64,
    pub aspect_deg: f64,
    pub phase_deg: f64,
    pub sun_position_angle_deg: f64,
}

/// What the data say about the rotation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// Two periods are needed: non-principal-axis rotation.
    Tumbling,
    /// One period is enough.
    OnePeriod,
    /// The data cannot tell (no significant variation, or relative photometry whose blocks are
    /// too short to test the periods the data need).
    CannotAnswer,
}

/// Polynomial degree of the nightly-trend null model of relative photometry (offset, slope,
/// curvature: what a period much longer than a block leaves within it).
pub(crate) const TREND_DEGREE: usize = 2;

/// A fit counts as poor when its reduced chi-square, after the red-noise factor, exceeds this
/// (data with errors): the residuals are larger than both the quoted errors and correlated noise
/// explain, so the model misses signal.
pub(crate) const POOR_FIT_REDUCED_CHI2: f64 = 2.0;

/// The result of [`analyze`].
#[derive(Debug, Clone, serde::Serialize)]
pub struct Report {
    /// The final decision (the fit's `single_period_rejected`, unless the data cannot answer).
    pub verdict: Verdict,
    /// `verdict == Tumbling`.
    pub single_period_rejected: bool,
    /// BIC of the nightly-trend null model minus the best period model's (relative photometry).
    pub trend_delta_bic: Option<f64>,
    pub fit: Analysis,
    pub lattice: Option<LatticeReport>,
    /// Best first.
    pub readings_ranked: Vec<RankedReading>,
    /// Readings the data do not tell apart from the best.
    pub indistinguishable_readings: usize,
    /// What the user should know: poor fits, data that cannot answer, absorbed power.
    pub notes: Vec<String>,
}

impl AnalysisOptions {
    /// Check every option before any work is done.
    pub fn validate(&self) -> Result<(), AnalysisError> {
        if !(1..=6).contains(&self.max_basis_coef) {
            return Err(AnalysisError::InvalidOption {
                name: "max_basis_coef",
                value: self.max_basis_coef as f64,
                reason: "must be in 1..=6",
            });
        }
        self.search.validate()?;
        // An empty or invalid shape range fails now, not after the fit.
        self.interpret.validate()?;
        Ok(())
    }
}

/// The blind analysis of `data` (module docs).
pub fn analyze(
    data: &FitData,
    opts: &AnalysisOptions,
    progress: &dyn Progress,
) -> Result<Report, AnalysisError> {
    opts.validate()?;
    let fit = fitting::analyze(data, &opts.search, progress)?;
    let mut notes = Vec::new();
    let mut verdict = if fit.single_period_rejected {
        Verdict::Tumbling
    } else {
        Verdict::OnePeriod
    };
    if fit.lines.is_empty() && opts.search.line_seeds {
        verdict = Verdict::CannotAnswer;
        notes.push(format!(
            "no line is detected at {} standard errors between {:.4} and {:.4} c/d: the data show no significant variation to analyse",
            fitting::lines::MIN_LINE_SNR,
            fit.fmin_cpd,
            fit.fmax_cpd
        ));
    }
    // Relative photometry: do the periods beat smooth nightly trends?
    let best_period_bic = fit
        .two
        .as_ref()
        .map_or(fit.single.bic, |t| t.bic.min(fit.single.bic));
    let trend_delta_bic =
        fitting::block_trend_fit(data, TREND_DEGREE).map(|(_, _, b)| b - best_period_bic);
    if let Some(d) = trend_delta_bic
        && d < crate::tolerances::FIT_BIC_STRONG_EVIDENCE
    {
        verdict = Verdict::CannotAnswer;
        notes.push(format!(
            "the blocks are too short to test a period: with a free zero point per block, a smooth trend within each block (a polynomial of degree {TREND_DEGREE}) fits the data as well as any period from {:.3} h (BIC difference {d:.1}, below {}); periods longer than about three times the longest block ({:.2} h) are not tested by these data",
            24.0 / fit.fmax_cpd,
            crate::tolerances::FIT_BIC_STRONG_EVIDENCE,
            24.0 * data.longest_fitted_block_days(),
        ));
    }
    // Relative photometry: a strong line may be the window alias of a slow variation below the
    // searched range (the zero points absorb the slow line itself, while its alias reproduces the
    // night-to-night change of the slopes). The slow alternative is fitted as one period: if it
    // fits as well as the adopted model, the data cannot decide; if clearly better, one period.
    let adopted_bic = if fit.single_period_rejected {
        fit.two.as_ref().map_or(fit.single.bic, |t| t.bic)
    } else {
        fit.single.bic
    };
    if data.n_offsets() > 0 {
        let slow = slow_alias_alternative(data, &fit);
        if let Some((f_slow, slow_fit)) = slow {
            let d = slow_fit.bic - adopted_bic;
            if d < -crate::tolerances::FIT_BIC_STRONG_EVIDENCE {
                verdict = Verdict::OnePeriod;
                notes.push(format!(
                    "a single period of {:.4} d (base {f_slow:.5} c/d, below the lowest frequency searched, {:.5} c/d) fits better than every period in range (BIC lower by {:.1}): the lines in range are its harmonics or window aliases; with a free zero point per block it is constrained only by the slopes and curvature within the blocks, so treat it with caution",
                    1.0 / slow_fit.freqs_cpd[0],
                    fit.fmin_cpd,
                    -d
                ));
            } else if d < crate::tolerances::FIT_BIC_STRONG_EVIDENCE {
                verdict = Verdict::CannotAnswer;
                notes.push(format!(
                    "the strongest line may be the window alias of a slow variation (a single period of {:.4} d, below the lowest frequency searched, fits as well: BIC difference {d:.1}): with a free zero point per block the two are not told apart, so neither the period nor tumbling is decided",
                    1.0 / slow_fit.freqs_cpd[0]
                ));
            }
        }
    }
    let adopted = fit
        .two
        .as_ref()
        .filter(|_| fit.single_period_rejected)
        .unwrap_or(&fit.single);
    let quality = adopted.reduced_chi2 / (adopted.red_noise_beta * adopted.red_noise_beta);
    if data.has_errors() && quality > POOR_FIT_REDUCED_CHI2 {
        notes.push(format!(
            "the adopted {} fit is poor: reduced chi-square {:.2}, {:.2} after the red-noise factor {:.2} (above {POOR_FIT_REDUCED_CHI2}): the model misses signal or the errors are underestimated; treat its periods and readings with caution",
            if adopted.is_two_period() { "two-period" } else { "single-period" },
            adopted.reduced_chi2,
            quality,
            adopted.red_noise_beta
        ));
    }
    let (lattice, readings_ranked) = match fit.two.as_ref() {
        Some(two) if verdict != Verdict::CannotAnswer && opts.readings => {
            readings_of(data, &fit, two, opts, 0.0, &mut notes)?
        }
        _ => (None, Vec::new()),
    };
    let indistinguishable_readings = match readings_ranked.first() {
        Some(best) => readings_ranked
            .iter()
            .filter(|r| r.refined && r.score - best.score < INDISTINGUISHABLE_DCHI2)
            .count(),
        None => 0,
    };
    Ok(Report {
        verdict,
        single_period_rejected: verdict == Verdict::Tumbling,
        trend_delta_bic,
        fit,
        lattice,
        readings_ranked,
        indistinguishable_readings,
        notes,
    })
}

/// Most alternative lattices [`alternative_readings`] reads.
pub const MAX_ALTERNATIVE_LATTICES: usize = 12;

/// Relative agreement of two refitted pairs' frequencies under which they are one alternative.
const SAME_PAIR_REL: f64 = 1e-3;

/// Grid steps per resolution element `1/T` of the conditional scans.
const CONDITIONAL_SCAN_STEPS_PER_RESOLUTION: f64 = 4.0;
/// Order of the conditional scans' fits.
const CONDITIONAL_SCAN_ORDER: usize = 4;
/// The conditional scans reach this multiple of the larger adopted frequency (within the
/// searched range): a component frequency far above both base frequencies would have put its
/// own line among the strongest.
const CONDITIONAL_SCAN_REACH: f64 = 3.0;
/// Most grid points of one conditional scan (coarser steps beyond).
const CONDITIONAL_SCAN_MAX_POINTS: usize = 4000;

/// One lattice next to the adopted one ([`alternative_readings`]).
#[derive(Debug, Clone, serde::Serialize)]
pub struct AlternativeLattice {
    /// The refitted pair of base frequencies, c/d.
    pub pair_cpd: [f64; 2],
    /// Its readings, ranked as the adopted lattice's are (best first).
    pub readings: Vec<RankedReading>,
}

/// Which neighbours of the adopted lattice [`alternative_readings`] reads.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AlternativeOptions {
    /// Leading two-period candidates after the best.
    pub candidates: usize,
    /// Strongest prewhitened lines whose pairs are read.
    pub lines: usize,
    /// Best minima of each conditional scan (0: no scans). The scans cost 10-20 s on a
    /// 1500-point campaign.
    pub scan_minima: usize,
    /// Largest share of the significant terms' power (squared amplitudes) that terms an ellipsoid
    /// forbids under a reading may carry for the reading to be kept. The blind analysis keeps
    /// none (0): its readings must explain every term. The neighbouring lattices are refitted at
    /// the adopted order, and a weak term there is often an alias of the pair rather than the
    /// body's, so a reading that is otherwise the truth would be lost; the physical model decides.
    pub forbidden_power_max: f64,
}

/// The default [`AlternativeOptions::forbidden_power_max`].
pub(crate) const ALTERNATIVE_FORBIDDEN_POWER_MAX: f64 = 0.25;

impl Default for AlternativeOptions {
    fn default() -> Self {
        AlternativeOptions {
            candidates: 2,
            lines: 4,
            scan_minima: 2,
            forbidden_power_max: ALTERNATIVE_FORBIDDEN_POWER_MAX,
        }
    }
}

/// The readings of the lattices next to the adopted one, each ranked as [`analyze`] ranks the
/// adopted lattice's. The neighbours, in this order:
/// - the leading two-period candidates after the best;
/// - the conditional scans: each adopted frequency held while the other runs over the searched
///   range (up to `CONDITIONAL_SCAN_REACH` = 3.0 times the larger one) in steps of
///   1/(`CONDITIONAL_SCAN_STEPS_PER_RESOLUTION` T), with that constant 4.0, a linear fit of order
///   `CONDITIONAL_SCAN_ORDER` = 4 at each step, and the best BIC minima (at least `1/T` apart) kept:
///   one frequency of the adopted pair is often right (the strongest lines fix it) while the
///   search paired it with an alias of the other;
/// - the pairs of the strongest prewhitened lines (a pair that spans an index-2 sublattice of
///   the truth's has the truth among its superlattice readings).
///
/// Each pair is refitted at the adopted fit's order. The blind analysis reads one lattice, and
/// when the adopted pair is an alias of the truth every one of its readings is wrong; these are
/// the physical model's second chances. At most [`MAX_ALTERNATIVE_LATTICES`] lattices. Pairs
/// that do not fit (degenerate) or repeat the adopted pair or an earlier one are skipped.
pub fn alternative_readings(
    data: &FitData,
    report: &Report,
    opts: &AnalysisOptions,
    alt: &AlternativeOptions,
    progress: &dyn Progress,
) -> Result<Vec<AlternativeLattice>, AnalysisError> {
    opts.validate()?;
    let Some(two) = report.fit.two.as_ref() else {
        return Ok(Vec::new());
    };
    let adopted = [two.freqs_cpd[0], two.freqs_cpd[1]];
    let mut pairs: Vec<[f64; 2]> = report
        .fit
        .candidates
        .iter()
        .skip(1)
        .take(alt.candidates)
        .map(|c| [c.fit.freqs_cpd[0], c.fit.freqs_cpd[1]])
        .collect();
    if alt.scan_minima > 0 {
        for k in 0..2 {
            let fixed = adopted[k];
            for f in conditional_scan(data, &report.fit, fixed, adopted, alt.scan_minima) {
                pairs.push([fixed.min(f), fixed.max(f)]);
            }
        }
    }
    let strong: Vec<f64> = report
        .fit
        .lines
        .iter()
        .take(alt.lines)
        .map(|l| l.freq_cpd)
        .collect();
    for a in 0..strong.len() {
        for b in a + 1..strong.len() {
            pairs.push([strong[a].min(strong[b]), strong[a].max(strong[b])]);
        }
    }
    let same = |x: &[f64], y: &[f64]| {
        let mut u = [x[0], x[1]];
        let mut v = [y[0], y[1]];
        u.sort_by(f64::total_cmp);
        v.sort_by(f64::total_cmp);
        (u[0] / v[0] - 1.0).abs() < SAME_PAIR_REL && (u[1] / v[1] - 1.0).abs() < SAME_PAIR_REL
    };
    let mut seen: Vec<Vec<f64>> = vec![two.freqs_cpd.clone()];
    let mut out = Vec::new();
    progress.start(pairs.len() as u64);
    for f in pairs {
        progress.advance(1);
        if out.len() == MAX_ALTERNATIVE_LATTICES {
            continue;
        }
        let Ok(refit) = fitting::fit(data, &f, two.order, true) else {
            continue;
        };
        if seen.iter().any(|s| same(s, &refit.freqs_cpd)) {
            continue;
        }
        seen.push(refit.freqs_cpd.clone());
        let mut notes = Vec::new();
        let (_, readings) = readings_of(
            data,
            &report.fit,
            &refit,
            opts,
            alt.forbidden_power_max,
            &mut notes,
        )?;
        if !readings.is_empty() {
            out.push(AlternativeLattice {
                pair_cpd: [refit.freqs_cpd[0], refit.freqs_cpd[1]],
                readings,
            });
        }
    }
    Ok(out)
}

/// The other frequency's best BIC minima with `fixed` held ([`alternative_readings`]), best
/// first, at least `1/T` apart from one another and from both adopted frequencies.
fn conditional_scan(
    data: &FitData,
    fit: &Analysis,
    fixed: f64,
    adopted: [f64; 2],
    minima: usize,
) -> Vec<f64> {
    let res = 1.0 / data.span_days();
    let lo = fit.fmin_cpd;
    let hi = fit
        .fmax_cpd
        .min(CONDITIONAL_SCAN_REACH * adopted[0].max(adopted[1]));
    if hi.partial_cmp(&lo) != Some(std::cmp::Ordering::Greater) {
        return Vec::new();
    }
    let step = (res / CONDITIONAL_SCAN_STEPS_PER_RESOLUTION)
        .max((hi - lo) / CONDITIONAL_SCAN_MAX_POINTS as f64);
    let n = ((hi - lo) / step).floor() as usize + 1;
    let bics: Vec<f64> = (0..n)
        .into_par_iter()
        .map(|i| {
            let f = lo + i as f64 * step;
            fitting::fit(data, &[fixed, f], CONDITIONAL_SCAN_ORDER, false)
                .map_or(f64::INFINITY, |r| r.bic)
        })
        .collect();
    let mut local: Vec<(f64, f64)> = (0..n)
        .filter(|&i| {
            bics[i].is_finite()
                && (i == 0 || bics[i] <= bics[i - 1])
                && (i + 1 == n || bics[i] <= bics[i + 1])
        })
        .map(|i| (bics[i], lo + i as f64 * step))
        .collect();
    local.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut out: Vec<f64> = Vec::new();
    for (_, f) in local {
        if out.len() == minima {
            break;
        }
        let far = |g: f64| (f - g).abs() >= res;
        if far(adopted[0]) && far(adopted[1]) && out.iter().all(|&g| far(g)) {
            out.push(f);
        }
    }
    out
}

/// The best single-period fit at a slow frequency below the searched range that the strongest
/// lines point to (a line there itself, or a window-alias partner `|f - o|`), if any: the
/// alternative a free zero point per block hides.
fn slow_alias_alternative(data: &FitData, fit: &Analysis) -> Option<(f64, fitting::Fit)> {
    let res = 1.0 / data.span_days();
    let mut best: Option<(f64, fitting::Fit)> = None;
    for line in fit.lines.iter().take(SLOW_ALIAS_LINES) {
        // The line itself when it is below the searched range, and its window-alias partners.
        let partners = std::iter::once(line.freq_cpd).chain(
            fit.alias_offsets_cpd
                .iter()
                .map(|o| (line.freq_cpd - o).abs()),
        );
        for g in partners {
            if !(g >= 0.5 * res && g < fit.fmin_cpd) {
                continue;
            }
            // The line may be the fundamental or the second harmonic of the slow period.
            for base in [g, 0.5 * g] {
                if base < 0.5 * res {
                    continue;
                }
                for order in SLOW_ALIAS_ORDERS {
                    if let Ok(f) = fitting::fit(data, &[base], order, true)
                        && f.freqs_cpd[0] < fit.fmin_cpd
                        && best.as_ref().is_none_or(|b| f.bic < b.1.bic)
                    {
                        best = Some((base, f));
                    }
                }
            }
        }
    }
    best
}

/// Strongest lines whose slow alias partners are tried.
const SLOW_ALIAS_LINES: usize = 2;
/// Orders of the slow single-period alternative (a sinusoid, a double wave, a richer curve).
const SLOW_ALIAS_ORDERS: [usize; 3] = [1, 2, 4];

/// A basis to read: integer columns in fit coordinates divided by `scale` (1, or 2 for an index-2
/// superlattice).
struct Candidate {
    basis: IBasis,
    scale: i64,
}

fn basis_label(c: &Candidate) -> String {
    let vec = |v: IVec| -> String {
        let mut parts = Vec::new();
        for (coef, name) in [(v[0], "f1"), (v[1], "f2")] {
            if coef == 0 {
                continue;
            }
            let sign = if coef < 0 { "-" } else { "+" };
            let a = coef.abs();
            let body = if a == 1 {
                name.to_string()
            } else {
                format!("{a} {name}")
            };
            parts.push((sign, body));
        }
        let mut s = String::new();
        for (i, (sign, body)) in parts.iter().enumerate() {
            if i == 0 {
                if *sign == "-" {
                    s.push('-');
                }
            } else {
                s.push_str(&format!(" {sign} "));
            }
            s.push_str(body);
        }
        if c.scale != 1 {
            if parts.len() > 1 {
                s = format!("({s})");
            }
            s.push_str(&format!("/{}", c.scale));
        }
        s
    };
    format!("{}, {}", vec(c.basis[0]), vec(c.basis[1]))
}

fn readings_of(
    data: &FitData,
    fit: &Analysis,
    two: &fitting::Fit,
    opts: &AnalysisOptions,
    forbidden_power_max: f64,
    notes: &mut Vec<String>,
) -> Result<(Option<LatticeReport>, Vec<RankedReading>), AnalysisError> {
    let f = [two.freqs_cpd[0], two.freqs_cpd[1]];
    // The lattice the BIC supports (the fit's, or a sublattice when the fit's basis is finer than
    // the lightcurve's), reduced in the form of its significant terms.
    let supported = fitting::supported_lattice(data, two).unwrap_or([[1, 0], [0, 1]]);
    let sig: Vec<&fitting::TermFit> = two
        .terms
        .iter()
        .filter(|t| {
            t.significant
                && lattice::coefficients(&supported, [i64::from(t.term.j), i64::from(t.term.k)])
                    .is_some()
        })
        .collect();
    let terms: Vec<IVec> = sig
        .iter()
        .map(|t| [i64::from(t.term.j), i64::from(t.term.k)])
        .collect();
    let weights: Vec<f64> = sig.iter().map(|t| t.amplitude_mag.powi(2)).collect();
    let reduced = if terms.len() >= 2 {
        lattice::reduce_lattice(supported, f, &terms, &weights)
    } else {
        None
    };
    let Some(reduced) = reduced else {
        notes.push(
            "the significant terms of the two-period fit lie on one line of the lattice: they do \
             not determine two base frequencies"
                .into(),
        );
        return Ok((None, Vec::new()));
    };
    let lattice_terms = sig
        .iter()
        .zip(&terms)
        .filter_map(|(t, &v)| {
            lattice::coefficients(&reduced.basis, v).map(|c| (c, t.amplitude_mag))
        })
        .collect();
    let report = LatticeReport {
        basis: reduced.basis,
        g_cpd: reduced.g_cpd,
        index: reduced.index,
        terms: lattice_terms,
    };
    let mut candidates: Vec<Candidate> = lattice::small_bases(&reduced, f, opts.max_basis_coef)
        .into_iter()
        .map(|basis| Candidate { basis, scale: 1 })
        .collect();
    // Index-2 superlattices, in doubled coordinates (vectors w mean w/2, at frequencies w . f/2).
    let doubled_terms: Vec<IVec> = terms.iter().map(|t| [2 * t[0], 2 * t[1]]).collect();
    let f_half = [0.5 * f[0], 0.5 * f[1]];
    for sup in lattice::index2_superlattices(&reduced.basis) {
        if let Some(r) = lattice::reduce_lattice(sup, f_half, &doubled_terms, &weights) {
            for basis in lattice::small_bases(&r, f_half, opts.max_basis_coef) {
                candidates.push(Candidate { basis, scale: 2 });
            }
        }
    }
    let mut out: Vec<RankedReading> = Vec::new();
    for c in &candidates {
        let fs = [0, 1].map(|k| lattice::freq_of(c.basis[k], f) / c.scale as f64);
        if !(fs[0] > 0.0 && fs[1] > 0.0) || (fs[0] - fs[1]).abs() <= 1e-9 * fs[1] {
            continue;
        }
        // The terms in this basis: c = scale B^-1 t.
        let mut mapped = Vec::new();
        let mut ok = true;
        let mut amps = Vec::new();
        for (t, tf) in terms.iter().zip(&sig) {
            let tt = [c.scale * t[0], c.scale * t[1]];
            match lattice::coefficients(&c.basis, tt) {
                Some(v)
                    if v[0].abs() <= i64::from(i32::MAX) && v[1].abs() <= i64::from(i32::MAX) =>
                {
                    mapped.push((v[0] as i32, v[1] as i32));
                    amps.push(tf.amplitude_mag);
                }
                _ => ok = false,
            }
        }
        if !ok {
            continue;
        }
        let label = basis_label(c);
        for reading in interpret(fs[0], fs[1], &mapped, &opts.interpret)? {
            if !reading.admissible
                || forbidden_share(&reading.forbidden_terms, &mapped, &amps) > forbidden_power_max
            {
                continue;
            }
            if out.iter().any(|o| same_state(&o.reading, &reading)) {
                continue;
            }
            let score = complexity(&reading, &mapped, &amps);
            let mut reading = reading;
            reading.description = rename_bases(&reading.description, &label);
            out.push(RankedReading {
                rank: 0,
                score,
                refined: false,
                superlattice: c.scale != 1,
                basis: label.clone(),
                g1_cpd: fs[0],
                g2_cpd: fs[1],
                model: None,
                reading,
            });
        }
    }
    // The data's scatter about the adopted fit puts every reading's misfit on one scale.
    let noise_scale = if data.has_errors() {
        two.reduced_chi2.max(1.0)
    } else {
        two.reduced_chi2
    };
    // Simplest first, then the content misfit of the simplest ones decides.
    out.sort_by(|a, b| a.score.total_cmp(&b.score));
    out.truncate(opts.max_readings);
    let common = CommonLines::fit(
        data,
        reduced.g_cpd,
        0.5 / data.span_days(),
        fit.fmax_cpd,
        noise_scale,
    );
    let penalty = if common.half_line_detected(HALF_LINE_SNR) {
        0.0
    } else {
        SUPERLATTICE_PENALTY
    };
    let stage = |out: &mut [RankedReading], refine: bool| {
        let misfits: Vec<Option<rank::MisfitDetail>> = out
            .par_iter()
            .map(|r| {
                state_misfit(
                    &common,
                    r.reading.mode,
                    r.reading.p_phi_l_days,
                    r.reading.p_psi_days,
                    &opts.rank,
                    refine,
                )
            })
            .collect();
        for (r, m) in out.iter_mut().zip(misfits) {
            r.score = m.as_ref().map_or(f64::INFINITY, |d| d.chi2)
                + if r.superlattice { penalty } else { 0.0 };
            r.refined = refine;
            r.model = m.map(|d| ReadingModel {
                b_over_a: d.shape[0],
                c_over_a: d.shape[1],
                aspect_deg: d.aspect_deg,
                phase_deg: d.phase_deg,
                sun_position_angle_deg: d.sun_position_angle_deg,
            });
        }
        out.sort_by(|a, b| a.score.total_cmp(&b.score));
    };
    // Readings that cannot make the strongest lines at low order are not simulated.
    out.retain(|r| {
        rank::plausible(
            &common,
            r.reading.mode,
            r.reading.p_phi_l_days,
            r.reading.p_psi_days,
        )
    });
    // The coarse grid for all, then the full grid with a local refinement for the best.
    stage(&mut out, false);
    let k = opts.rank.refined_readings.min(out.len());
    stage(&mut out[..k], true);
    for (i, r) in out.iter_mut().enumerate() {
        r.rank = i + 1;
    }
    Ok((Some(report), out))
}

/// The share of the terms' power (squared amplitudes) that the forbidden ones carry; any
/// forbidden term counts as all of it when the amplitudes sum to zero.
fn forbidden_share(forbidden: &[(i32, i32)], mapped: &[(i32, i32)], amps: &[f64]) -> f64 {
    if forbidden.is_empty() {
        return 0.0;
    }
    let total: f64 = amps.iter().map(|a| a * a).sum();
    let bad: f64 = mapped
        .iter()
        .zip(amps)
        .filter(|(t, _)| forbidden.contains(t))
        .map(|(_, a)| a * a)
        .sum();
    if total > 0.0 { bad / total } else { 1.0 }
}

/// `interpret` names the bases f1 and f2: say what they are.
fn rename_bases(description: &str, label: &str) -> String {
    format!("{description} [basis {label}]")
}

/// Whether two readings are one state (mode, and both periods to `SAME_READING_REL` = 1e-6).
pub fn same_state(a: &Reading, b: &Reading) -> bool {
    let close = |x: f64, y: f64| (x - y).abs() <= SAME_READING_REL * x.abs().max(y.abs());
    a.mode == b.mode && close(a.p_phi_l_days, b.p_phi_l_days) && close(a.p_psi_days, b.p_psi_days)
}

/// Mean coefficient size of the terms under a reading, weighted by squared amplitude: the
/// number of `f_phi` and `f_psi` steps a term takes in the reading's convention.
fn complexity(reading: &Reading, mapped: &[(i32, i32)], amps: &[f64]) -> f64 {
    let q = f64::from(reading.psi_multiplier);
    let (mut s, mut w) = (0.0, 0.0);
    for (&(j, k), &a) in mapped.iter().zip(amps) {
        let (n, m) = match reading.phi_from {
            crate::interpretation::Base::F1 => (f64::from(j), q * f64::from(k)),
            crate::interpretation::Base::F2 => (f64::from(k), q * f64::from(j)),
        };
        s += a * a * (n.abs() + 0.5 * m.abs());
        w += a * a;
    }
    if w > 0.0 { s / w } else { 0.0 }
}

#[cfg(test)]
mod tests {
    use super::forbidden_share;

    /// Shares of power by hand: amplitudes 0.3, 0.1, 0.2 carry 0.09, 0.01, 0.04 of 0.14.
    #[test]
    fn forbidden_share_is_the_forbidden_terms_share_of_power() {
        let mapped = [(1, 0), (0, 1), (1, 1)];
        let amps = [0.3, 0.1, 0.2];
        assert_eq!(forbidden_share(&[], &mapped, &amps), 0.0);
        let one = forbidden_share(&[(0, 1)], &mapped, &amps);
        assert!((one - 0.01 / 0.14).abs() < 1e-15, "{one}");
        let two = forbidden_share(&[(0, 1), (1, 1)], &mapped, &amps);
        assert!((two - 0.05 / 0.14).abs() < 1e-15, "{two}");
        // No power at all: any forbidden term is all of it.
        assert_eq!(forbidden_share(&[(0, 1)], &mapped, &[0.0; 3]), 1.0);
    }
}

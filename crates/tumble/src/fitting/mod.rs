//! Fourier-series fits of lightcurves with one or two periods (Pravec et al. 2005), the search
//! for the best base frequencies, and the choice between one period and two.
//!
//! # Models
//!
//! With `t` in days from a reference time (the middle of the span) and the data's per-block zero
//! points `z_g`, the two-period series of order `m` is
//!
//! `F(t) = C0 + z_g + sum_{(j,k)} [C_jk cos 2 pi (j f1 + k f2) t + S_jk sin 2 pi (j f1 + k f2) t]`
//!
//! over every `(j, k)` with `|j| + |k| <= m`, `j >= 0` and `k > 0` when `j = 0` (`m (m + 1)`
//! terms: each frequency of the lattice once). The single-period series is the same with `k = 0`,
//! `j = 1..=m`. The zero point of a block is a free parameter when the block's magnitudes are on
//! their own (differential or uncalibrated) system, fixed otherwise ([`FitData::with_groups`]).
//!
//! # Fitting
//!
//! At fixed frequencies the model is linear: weighted least squares (weights `1/sigma^2`, or 1
//! without errors), by the normal equations in the searches and by SVD for a reported fit. The
//! frequencies are then refined by Levenberg-Marquardt on all parameters at once, with the
//! analytic Jacobian `dF/df1 = sum 2 pi j t (-C_jk sin + S_jk cos)`. Standard errors are
//! `sqrt(diag((J^T W J)^-1) chi2/(N - p))`: scaled by the reduced chi-square, so they hold when the
//! quoted errors are only relative (the usual case for photometry) and the model is adequate.
//!
//! # One period or two
//!
//! Models are compared by the Bayesian information criterion of a Gaussian likelihood with an
//! unknown global error scale, `BIC = N ln(chi2/N) + p ln N` (p counts coefficients, fitted zero
//! points and frequencies). The second period is called for when the single-period BIC exceeds the
//! two-period one by more than [`FIT_BIC_STRONG_EVIDENCE`](crate::tolerances::FIT_BIC_STRONG_EVIDENCE).
//! Both sides get their best order: `1..=` [`SearchOptions::single_max_order`] for one period,
//! `2..=` [`SearchOptions::order`] for two, each chosen by its own BIC.
//!
//! # Example
//!
//! ```
//! use tumble::fitting::{fit, FitData};
//! // A double-peaked lightcurve of period 0.3 d, sampled unevenly over 3 nights.
//! let t: Vec<f64> = (0..300).map(|i| (i / 100) as f64 + 0.3 * ((i % 100) as f64) / 100.0).collect();
//! let f = 1.0 / 0.3;
//! let mag: Vec<f64> = t.iter().map(|&t| 0.2 * (2.0 * std::f64::consts::TAU * f * t).cos()
//!     + 0.03 * (std::f64::consts::TAU * f * t).sin()).collect();
//! let data = FitData::new(&t, &mag, None).unwrap();
//! let best = fit(&data, &[f * 1.0001], 2, true).unwrap();
//! assert!((best.freqs_cpd[0] - f).abs() < 1e-9);
//! assert!((best.terms[1].amplitude_mag - 0.2).abs() < 1e-9);
//! ```

pub mod lines;
mod model;
mod search;

use nalgebra::DMatrix;

use crate::timeseries::{TimeSeries, TimeSeriesError};
use crate::tolerances::FIT_MIN_COMBINATION_RESOLUTIONS;

pub use model::{min_combination_cpd, terms};
pub use search::{Analysis, Candidate, SearchOptions, analyze};

use model::Layout;

/// What went wrong in a fit.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum FitError {
    /// Column lengths differ.
    #[error("column lengths differ: {times} times, {mags} magnitudes, {other} {what}")]
    LengthMismatch {
        times: usize,
        mags: usize,
        other: usize,
        what: &'static str,
    },
    /// A value is NaN, infinite, or (errors) not positive.
    #[error("{column} at point {index} (0-based) is invalid: {value}")]
    InvalidValue {
        column: &'static str,
        index: usize,
        value: f64,
    },
    /// More parameters than the data can determine.
    #[error("{points} points cannot determine {parameters} parameters")]
    TooFewPoints { points: usize, parameters: usize },
    /// The data have no time span.
    #[error("the data have no time span")]
    ZeroSpan,
    /// A frequency or an option is out of range.
    #[error("invalid {name} = {value}: {reason}")]
    InvalidParameter {
        name: &'static str,
        value: f64,
        reason: &'static str,
    },
    /// The least-squares problem is singular (degenerate frequencies).
    #[error("{what} is singular: the frequencies are degenerate over the data span")]
    Singular { what: &'static str },
    /// Nothing could be fitted (no spectral peak to start from, or every candidate failed).
    #[error("no {what} could be fitted: {reason}")]
    NoSolution { what: &'static str, reason: String },
    /// The seed spectrum failed.
    #[error(transparent)]
    Spectra(#[from] crate::spectra::SpectraError),
}

/// The checks of a series' columns are [`TimeSeries`]'s; they keep the fit's error variants.
impl From<TimeSeriesError> for FitError {
    fn from(e: TimeSeriesError) -> FitError {
        match e {
            TimeSeriesError::LengthMismatch { times, mags, .. } if mags != times => {
                FitError::LengthMismatch {
                    times,
                    mags,
                    other: mags,
                    what: "magnitudes",
                }
            }
            TimeSeriesError::LengthMismatch { times, mags, errs } => FitError::LengthMismatch {
                times,
                mags,
                other: errs,
                what: "errors",
            },
            TimeSeriesError::NonFinite {
                column,
                index,
                value,
            } => FitError::InvalidValue {
                column,
                index,
                value,
            },
            TimeSeriesError::NonPositiveError { index, value } => FitError::InvalidValue {
                column: "mag_err",
                index,
                value,
            },
            TimeSeriesError::BlockIndex { index, block, .. } => FitError::InvalidValue {
                column: "block index",
                index,
                value: block as f64,
            },
            TimeSeriesError::BlockLength { points, blocks } => FitError::LengthMismatch {
                times: points,
                mags: points,
                other: blocks,
                what: "block indices",
            },
            TimeSeriesError::ZeroSpan { .. } => FitError::ZeroSpan,
            TimeSeriesError::Empty => FitError::TooFewPoints {
                points: 0,
                parameters: 2,
            },
            TimeSeriesError::TooShort {
                actual, minimum, ..
            } => FitError::TooFewPoints {
                points: actual,
                parameters: minimum,
            },
        }
    }
}

/// Data prepared for fitting: times from the middle of the span, magnitudes less their block
/// means (which the reported zero points put back), weights, and the zero-point columns.
#[derive(Debug, Clone, PartialEq)]
pub struct FitData {
    t: Vec<f64>,
    y: Vec<f64>,
    w: Vec<f64>,
    group: Vec<usize>,
    /// Per group: the design column of its zero point, `None` when fixed or the reference.
    offset_col: Vec<Option<usize>>,
    /// Per group: the mean removed from its magnitudes.
    group_mean: Vec<f64>,
    fitted: Vec<bool>,
    t_ref_days: f64,
    span_days: f64,
    has_errors: bool,
}

impl FitData {
    /// One block, zero point common to all points. `mag_err` (if given) must be positive. The
    /// columns are checked by [`TimeSeries::check_columns`] (its errors become [`FitError`]s)
    /// and kept in the order given.
    pub fn new(t_days: &[f64], mag: &[f64], mag_err: Option<&[f64]>) -> Result<FitData, FitError> {
        let n = t_days.len();
        // An empty series comes back as `TooFewPoints` (the `From` below).
        TimeSeries::check_columns(t_days, mag, mag_err)?;
        let w: Vec<f64> = match mag_err {
            Some(e) => e.iter().map(|s| 1.0 / (s * s)).collect(),
            None => vec![1.0; n],
        };
        if n < 2 {
            return Err(FitError::TooFewPoints {
                points: n,
                parameters: 2,
            });
        }
        let (lo, hi) = t_days
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &t| {
                (lo.min(t), hi.max(t))
            });
        let span = hi - lo;
        if span.is_nan() || span <= 0.0 {
            return Err(FitError::ZeroSpan);
        }
        let t_ref = lo + 0.5 * span;
        let mut data = FitData {
            t: t_days.iter().map(|t| t - t_ref).collect(),
            y: mag.to_vec(),
            w,
            group: vec![0; n],
            offset_col: vec![None],
            group_mean: vec![0.0],
            fitted: vec![false],
            t_ref_days: t_ref,
            span_days: span,
            has_errors: mag_err.is_some(),
        };
        data.center();
        Ok(data)
    }

    /// The fit data of a series (in its time order), with its blocks and zero-point flags
    /// ([`TimeSeries::with_blocks`]) when it has them.
    pub fn from_series(series: &TimeSeries) -> Result<FitData, FitError> {
        let data = FitData::new(series.t_days(), series.mag(), series.mag_err())?;
        // One block is grouped too: `with_groups` centres again, and the magnitudes it holds
        // then agree to the last bit with those of data given with blocks.
        let one_block;
        let blocks = match series.blocks() {
            Some(blocks) => blocks,
            None => {
                one_block = vec![0; series.len()];
                &one_block
            }
        };
        data.with_groups(blocks, series.zero_point_fitted())
    }

    /// Assign each point to a block (`group[n] < fit_offset.len()`); blocks with
    /// `fit_offset[g]` get a free zero point. When every block is fitted, the first block with
    /// points is the reference (its zero point is `C0`).
    pub fn with_groups(
        mut self,
        group: &[usize],
        fit_offset: &[bool],
    ) -> Result<FitData, FitError> {
        if group.len() != self.t.len() {
            return Err(FitError::LengthMismatch {
                times: self.t.len(),
                mags: self.y.len(),
                other: group.len(),
                what: "block indices",
            });
        }
        if let Some((index, &g)) = group
            .iter()
            .enumerate()
            .find(|(_, g)| **g >= fit_offset.len())
        {
            return Err(FitError::InvalidValue {
                column: "block index",
                index,
                value: g as f64,
            });
        }
        let mut count = vec![0usize; fit_offset.len()];
        for &g in group {
            count[g] += 1;
        }
        let any_fixed = (0..fit_offset.len()).any(|g| count[g] > 0 && !fit_offset[g]);
        let reference = if any_fixed {
            None
        } else {
            (0..fit_offset.len()).find(|&g| count[g] > 0)
        };
        let mut offset_col = vec![None; fit_offset.len()];
        let mut next = 0;
        for g in 0..fit_offset.len() {
            if fit_offset[g] && count[g] > 0 && Some(g) != reference {
                offset_col[g] = Some(next);
                next += 1;
            }
        }
        // Restore the raw magnitudes, then centre again by block.
        for n in 0..self.y.len() {
            self.y[n] += self.group_mean[self.group[n]];
        }
        self.group = group.to_vec();
        self.offset_col = offset_col;
        self.fitted = fit_offset.to_vec();
        self.group_mean = vec![0.0; fit_offset.len()];
        self.center();
        Ok(self)
    }

    /// Remove the weighted mean of each fitted block and of the fixed blocks together, for the
    /// conditioning of the normal equations (magnitudes of 22 mag would otherwise cancel).
    fn center(&mut self) {
        let ng = self.group_mean.len();
        let mut sw = vec![0.0; ng];
        let mut swy = vec![0.0; ng];
        let (mut fw, mut fwy) = (0.0, 0.0);
        for n in 0..self.y.len() {
            let g = self.group[n];
            if self.fitted[g] {
                sw[g] += self.w[n];
                swy[g] += self.w[n] * self.y[n];
            } else {
                fw += self.w[n];
                fwy += self.w[n] * self.y[n];
            }
        }
        let fixed_mean = if fw > 0.0 { fwy / fw } else { 0.0 };
        for g in 0..ng {
            self.group_mean[g] = if self.fitted[g] && sw[g] > 0.0 {
                swy[g] / sw[g]
            } else {
                fixed_mean
            };
        }
        for n in 0..self.y.len() {
            self.y[n] -= self.group_mean[self.group[n]];
        }
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// Whether there are no points (never true for a constructed `FitData`).
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// Time span, days.
    pub fn span_days(&self) -> f64 {
        self.span_days
    }

    /// The reference time `t0` of the series' phases (the middle of the span), days.
    pub fn t_ref_days(&self) -> f64 {
        self.t_ref_days
    }

    /// Times, days (as given).
    pub fn t_days(&self) -> Vec<f64> {
        self.t.iter().map(|t| t + self.t_ref_days).collect()
    }

    /// Magnitudes as given.
    pub fn mag(&self) -> Vec<f64> {
        (0..self.len())
            .map(|n| self.y[n] + self.group_mean[self.group[n]])
            .collect()
    }

    /// The block of each point.
    pub fn groups(&self) -> &[usize] {
        &self.group
    }

    /// Per block: whether its zero point is free (relative photometry).
    pub fn zero_point_fitted(&self) -> &[bool] {
        &self.fitted
    }

    /// Magnitudes centred by block (the block means of [`FitData::mag`] removed), the fit's `y`.
    pub fn centred_mag(&self) -> &[f64] {
        &self.y
    }

    /// Times relative to [`FitData::t_ref_days`].
    pub fn t_rel_days(&self) -> &[f64] {
        &self.t
    }

    /// Whether the data carry errors (weights) or are unweighted.
    pub fn has_errors(&self) -> bool {
        self.has_errors
    }

    /// The longest time span of a block with a fitted zero point, days (0 if none).
    pub fn longest_fitted_block_days(&self) -> f64 {
        let ng = self.fitted.len();
        let mut lo = vec![f64::INFINITY; ng];
        let mut hi = vec![f64::NEG_INFINITY; ng];
        for (n, &g) in self.group.iter().enumerate() {
            lo[g] = lo[g].min(self.t[n]);
            hi[g] = hi[g].max(self.t[n]);
        }
        (0..ng)
            .filter(|&g| self.fitted[g] && hi[g] >= lo[g])
            .map(|g| hi[g] - lo[g])
            .fold(0.0, f64::max)
    }

    /// The typical spacing of consecutive points within a block (the median), days; `None` if
    /// no block has two distinct times.
    pub fn typical_cadence_days(&self) -> Option<f64> {
        let mut idx: Vec<usize> = (0..self.t.len()).collect();
        idx.sort_by(|&a, &b| {
            (self.group[a], self.t[a])
                .partial_cmp(&(self.group[b], self.t[b]))
                .unwrap_or(std::cmp::Ordering::Equal)
        });
        let mut gaps: Vec<f64> = idx
            .windows(2)
            .filter(|w| self.group[w[0]] == self.group[w[1]])
            .map(|w| self.t[w[1]] - self.t[w[0]])
            .filter(|&d| d > 0.0)
            .collect();
        if gaps.is_empty() {
            return None;
        }
        gaps.sort_by(f64::total_cmp);
        Some(gaps[gaps.len() / 2])
    }

    /// The default highest frequency of a search: the pseudo-Nyquist frequency
    /// `1/(2 typical cadence)` (uneven sampling carries information beyond it, but a lightcurve
    /// sampled at that cadence does not resolve a line above it within a night); for a series
    /// longer than `SINGLE_NIGHT_MAX_SPAN_DAYS` = 1.5 at most `MULTI_NIGHT_FMAX_CPD` = 100.0; and at least
    /// `AUTO_FMAX_MIN_RESOLUTIONS` = 20.0 resolution elements `1/T`.
    pub fn auto_fmax_cpd(&self) -> f64 {
        let floor = AUTO_FMAX_MIN_RESOLUTIONS / self.span_days;
        let nyquist = match self.typical_cadence_days() {
            Some(dt) => 0.5 / dt,
            None => floor,
        };
        let cap = if self.span_days > SINGLE_NIGHT_MAX_SPAN_DAYS {
            MULTI_NIGHT_FMAX_CPD
        } else {
            f64::INFINITY
        };
        nyquist.min(cap).max(floor)
    }

    /// Lowest frequency of a two-period series' term, c/d: with free zero points, a sinusoid
    /// completing less than `TERM_MIN_BLOCK_CYCLES` = 1.0 / 6.0 of a cycle over the longest block is, within
    /// every block, an offset plus a slight slope, so its column is nearly degenerate with the zero
    /// points and its amplitude trades off against them (a spurious large term at a slow
    /// combination frequency). Such terms are left out of the design; 0 without fitted blocks.
    pub fn min_term_cpd(&self) -> f64 {
        let longest = self.longest_fitted_block_days();
        if longest > 0.0 {
            TERM_MIN_BLOCK_CYCLES / longest
        } else {
            0.0
        }
    }

    /// Number of fitted zero points.
    pub fn n_offsets(&self) -> usize {
        self.offset_col.iter().flatten().count()
    }

    /// Magnitudes with each block's own mean removed (fitted blocks) or the fixed blocks' common
    /// mean removed: the input of the seed spectrum.
    pub(crate) fn centered_mag(&self) -> &[f64] {
        &self.y
    }

    pub(crate) fn centered_t(&self) -> &[f64] {
        &self.t
    }

    /// Per block: the design column of its zero point (`None` when fixed or the reference).
    pub(crate) fn offset_columns(&self) -> &[Option<usize>] {
        &self.offset_col
    }

    pub(crate) fn weights(&self) -> &[f64] {
        &self.w
    }

    /// The level of the reference zero point: the fixed blocks' common mean, or the reference
    /// block's mean when every block is fitted.
    fn reference_mean(&self) -> f64 {
        self.reference_group().map_or(0.0, |g| self.group_mean[g])
    }

    fn reference_group(&self) -> Option<usize> {
        let mut count = vec![0usize; self.group_mean.len()];
        for &g in &self.group {
            count[g] += 1;
        }
        (0..count.len()).find(|&g| count[g] > 0 && self.offset_col[g].is_none())
    }
}

/// The automatic highest frequency is at least this many resolution elements `1/T` (sparse data
/// with one point per night would otherwise get a range below its own resolution).
pub(crate) const AUTO_FMAX_MIN_RESOLUTIONS: f64 = 20.0;

/// Fewest cycles over the longest fitted block of a two-period term kept in the design
/// ([`FitData::min_term_cpd`]); half the third of a cycle that a base frequency must complete.
pub(crate) const TERM_MIN_BLOCK_CYCLES: f64 = 1.0 / 6.0;

/// A series up to this long is one night's run, searched up to its pseudo-Nyquist frequency
/// (fast rotators: 2008 TC3 spun in 97 s).
pub(crate) const SINGLE_NIGHT_MAX_SPAN_DAYS: f64 = 1.5;

/// Default upper end of the search for a series of several nights, c/d: a double-peaked
/// lightcurve with a period down to 29 min. A faster rotator is resolved within one night, while
/// the pseudo-Nyquist range of multi-night photometry holds sampling artefacts (the Ceres ALCDEF
/// file has a strong one at 375 c/d, where a 3.8-min "period" would otherwise win).
pub(crate) const MULTI_NIGHT_FMAX_CPD: f64 = 100.0;

/// Fewest bins a bin size of [`Fit::red_noise_beta`] must have: the RMS of 8 bin means is known
/// to about 25%, enough for a factor that only inflates errors.
pub(crate) const RED_NOISE_MIN_BINS: usize = 8;

/// A Fourier term: frequency `j f1 + k f2` (`k = 0` in a single-period series).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub struct Term {
    pub j: i32,
    pub k: i32,
}

/// A fitted term: `C cos + S sin` at `freq_cpd`, amplitude `sqrt(C^2 + S^2)` with its standard
/// error.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct TermFit {
    pub term: Term,
    pub freq_cpd: f64,
    pub cos_mag: f64,
    pub sin_mag: f64,
    pub amplitude_mag: f64,
    pub sigma_amplitude_mag: f64,
    /// `amplitude / sigma`.
    pub snr: f64,
    /// `snr >= FIT_SIGNIFICANT_TERM_SNR`.
    pub significant: bool,
}

/// A block's zero point relative to the reference level `C0`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct BlockOffset {
    pub block: usize,
    pub offset_mag: f64,
    /// Standard error; `None` for fixed zero points.
    pub sigma_mag: Option<f64>,
    pub fitted: bool,
}

/// A fitted Fourier series.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Fit {
    /// `[f]` or `[f1, f2]`, cycles/day.
    pub freqs_cpd: Vec<f64>,
    /// Standard errors of the frequencies (0 when they were held fixed).
    pub sigma_freqs_cpd: Vec<f64>,
    pub order: usize,
    /// The reference level, mag.
    pub c0_mag: f64,
    pub terms: Vec<TermFit>,
    pub offsets: Vec<BlockOffset>,
    /// Weighted chi-square `sum w r^2` (with `w = 1` for data without errors).
    pub chi2: f64,
    /// `chi2 / (N - p)`.
    pub reduced_chi2: f64,
    /// Weighted RMS residual `sqrt(sum w r^2 / sum w)`, mag.
    pub rms_residual_mag: f64,
    pub n_points: usize,
    /// Coefficients, fitted zero points and frequencies.
    pub n_parameters: usize,
    /// `N ln(chi2/N) + p ln N`.
    pub bic: f64,
    /// Levenberg-Marquardt iterations (0 for a linear fit).
    pub iterations: usize,
    /// Reference time of the phases, days (same origin as the data).
    pub t_ref_days: f64,
    /// The factor by which the standard errors were inflated for time-correlated residuals
    /// ([`Fit::with_red_noise`]); 1 for a plain fit.
    pub red_noise_beta: f64,
}

impl Fit {
    /// Whether this is a two-period fit.
    pub fn is_two_period(&self) -> bool {
        self.freqs_cpd.len() == 2
    }

    /// Period `i` (0 or 1), days.
    pub fn period_days(&self, i: usize) -> f64 {
        1.0 / self.freqs_cpd[i]
    }

    /// Model magnitude at `t_days` on the reference zero point.
    pub fn model_mag(&self, t_days: f64) -> f64 {
        self.c0_mag + self.partial_mag(t_days, |_| true)
    }

    /// Sum of the terms selected by `keep` (no constant), mag.
    pub fn partial_mag(&self, t_days: f64, keep: impl Fn(Term) -> bool) -> f64 {
        let t = t_days - self.t_ref_days;
        self.terms
            .iter()
            .filter(|tf| keep(tf.term))
            .map(|tf| {
                let (s, c) = (std::f64::consts::TAU * tf.freq_cpd * t).sin_cos();
                tf.cos_mag * c + tf.sin_mag * s
            })
            .sum()
    }

    /// Zero point of block `g` relative to `C0` (0 for fixed blocks).
    pub fn offset_mag(&self, g: usize) -> f64 {
        self.offsets
            .iter()
            .find(|o| o.block == g)
            .map_or(0.0, |o| o.offset_mag)
    }

    /// The data on the reference zero point: `mag - offset(block)`.
    pub fn corrected_mag(&self, data: &FitData) -> Vec<f64> {
        data.mag()
            .iter()
            .zip(data.groups())
            .map(|(m, &g)| m - self.offset_mag(g))
            .collect()
    }

    /// Residuals `mag - offset - model`, mag, in the data's order.
    pub fn residuals_mag(&self, data: &FitData) -> Vec<f64> {
        let t = data.t_days();
        self.corrected_mag(data)
            .iter()
            .zip(&t)
            .map(|(m, &t)| m - self.model_mag(t))
            .collect()
    }

    /// Number of maxima of the model over one period (single-period fits; sampled at 720 phases,
    /// maxima less prominent than 10% of the peak-to-peak amplitude ignored), and the
    /// peak-to-peak amplitude in mag. Magnitudes: a brightness maximum is a magnitude minimum.
    pub fn maxima_per_cycle(&self) -> (usize, f64) {
        const SAMPLES: usize = 720;
        let p = self.period_days(0);
        let m: Vec<f64> = (0..SAMPLES)
            .map(|i| self.partial_mag(self.t_ref_days + p * i as f64 / SAMPLES as f64, |_| true))
            .collect();
        let (lo, hi) = m
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                (a.min(v), b.max(v))
            });
        let amp = hi - lo;
        // Walk the closed curve from its faintest point and count brightness maxima separated by
        // a rise of at least 10% of the amplitude.
        let start = m
            .iter()
            .enumerate()
            .fold(0, |b, (i, &v)| if v > m[b] { i } else { b });
        let tol = 0.1 * amp;
        let (mut count, mut best, mut seeking_max) = (0, m[start], true);
        for i in 1..=SAMPLES {
            let v = m[(start + i) % SAMPLES];
            if seeking_max {
                best = best.min(v);
                if v > best + tol {
                    count += 1;
                    seeking_max = false;
                    best = v;
                }
            } else {
                best = best.max(v);
                if v < best - tol {
                    seeking_max = true;
                    best = v;
                }
            }
        }
        (count.max(1), amp)
    }

    /// The "time-averaging" red-noise factor of Pont, Zucker & Queloz (2006) and Winn et al.
    /// (2008): the residuals, normalised to unit variance (`r sqrt(w) / sqrt(reduced chi2)`), are
    /// averaged in bins of `n = 2, 4, 8, ...` consecutive points within each block; for white noise
    /// the RMS of the bin means is `sqrt(M/(M - 1)) / sqrt(n)` over `M` bins, and `beta` is the
    /// mean over the bin sizes (with at least `RED_NOISE_MIN_BINS` = 8 bins each) of the measured
    /// RMS over that, floored at 1. The covariance of a least-squares fit assumes independent
    /// errors; residuals that stay correlated over many points (seeing, extinction, an imperfect
    /// model) make its standard errors too small by about `beta`.
    pub fn red_noise_beta(&self, data: &FitData) -> f64 {
        let r = self.residuals_mag(data);
        let scale = self.reduced_chi2.max(f64::MIN_POSITIVE).sqrt();
        let z: Vec<f64> = r
            .iter()
            .zip(&data.w)
            .map(|(r, w)| r * w.sqrt() / scale)
            .collect();
        let mut idx: Vec<usize> = (0..z.len()).collect();
        idx.sort_by(|&a, &b| {
            (data.group[a], data.t[a])
                .partial_cmp(&(data.group[b], data.t[b]))
                .unwrap_or(std::cmp::Ordering::Equal)
        });
        let runs: Vec<&[usize]> = idx
            .chunk_by(|&a, &b| data.group[a] == data.group[b])
            .collect();
        let mut betas = Vec::new();
        let mut n = 2;
        loop {
            let (mut sum_sq, mut m) = (0.0, 0usize);
            for run in &runs {
                for bin in run.chunks_exact(n) {
                    let mean = bin.iter().map(|&i| z[i]).sum::<f64>() / n as f64;
                    sum_sq += mean * mean;
                    m += 1;
                }
            }
            if m < RED_NOISE_MIN_BINS {
                break;
            }
            let measured = (sum_sq / m as f64).sqrt();
            let white = (m as f64 / (m as f64 - 1.0)).sqrt() / (n as f64).sqrt();
            betas.push(measured / white);
            n *= 2;
        }
        if betas.is_empty() {
            return 1.0;
        }
        (betas.iter().sum::<f64>() / betas.len() as f64).max(1.0)
    }

    /// The fit with its standard errors multiplied by [`Fit::red_noise_beta`] (frequencies, zero
    /// points, term amplitudes; term S/N and significance recomputed).
    pub fn with_red_noise(mut self, data: &FitData) -> Fit {
        let beta = self.red_noise_beta(data) / self.red_noise_beta;
        if beta == 1.0 {
            return self;
        }
        for s in &mut self.sigma_freqs_cpd {
            *s *= beta;
        }
        for o in &mut self.offsets {
            if let Some(s) = &mut o.sigma_mag {
                *s *= beta;
            }
        }
        for t in &mut self.terms {
            t.sigma_amplitude_mag *= beta;
            t.snr /= beta;
            t.significant = t.snr >= crate::tolerances::FIT_SIGNIFICANT_TERM_SNR;
        }
        self.red_noise_beta *= beta;
        self
    }

    /// Significant terms.
    pub fn significant_terms(&self) -> Vec<Term> {
        self.terms
            .iter()
            .filter(|t| t.significant)
            .map(|t| t.term)
            .collect()
    }
}

/// Fit a series with base frequencies `freqs_cpd` (one or two, cycles/day) and order `order`;
/// `refine` lets Levenberg-Marquardt move the frequencies (else they are held and get no error).
pub fn fit(data: &FitData, freqs_cpd: &[f64], order: usize, refine: bool) -> Result<Fit, FitError> {
    check_freqs(freqs_cpd, order)?;
    let layout = Layout::new(data, order, freqs_cpd);
    // Near-degenerate bases make two columns one sinusoid over the span: the least-squares
    // problem is then ill-posed however the solver copes, so refuse it before and after the
    // refinement (which can walk towards a degeneracy).
    let degenerate = |f: &[f64]| {
        f.len() == 2
            && min_combination_cpd(f[0], f[1], order)
                < FIT_MIN_COMBINATION_RESOLUTIONS / data.span_days()
    };
    if degenerate(freqs_cpd) {
        return Err(FitError::Singular {
            what: "the two-period design (the base frequencies combine to less than half a resolution element)",
        });
    }
    let r = model::refine(data, &layout, freqs_cpd, refine)?;
    if degenerate(&r.freqs_cpd) {
        return Err(FitError::Singular {
            what: "the refined two-period design (the refinement converged to a degenerate pair)",
        });
    }
    Ok(dress(data, &layout, r, order, refine))
}

fn check_freqs(freqs_cpd: &[f64], order: usize) -> Result<(), FitError> {
    if !(1..=2).contains(&freqs_cpd.len()) {
        return Err(FitError::InvalidParameter {
            name: "number of base frequencies",
            value: freqs_cpd.len() as f64,
            reason: "must be 1 or 2",
        });
    }
    if order == 0 || order > 32 {
        return Err(FitError::InvalidParameter {
            name: "order",
            value: order as f64,
            reason: "must be in 1..=32",
        });
    }
    for &f in freqs_cpd {
        if !(f.is_finite() && f > 0.0) {
            return Err(FitError::InvalidParameter {
                name: "frequency (c/d)",
                value: f,
                reason: "must be positive and finite",
            });
        }
    }
    Ok(())
}

/// Turn the optimiser's parameters into a [`Fit`].
fn dress(data: &FitData, layout: &Layout, r: model::Refined, order: usize, refined: bool) -> Fit {
    let n = data.len();
    let nf = if refined { r.freqs_cpd.len() } else { 0 };
    let p = layout.n_linear() + nf;
    let dof = (n - p).max(1) as f64;
    let scale = r.chi2 / dof;
    let cov: DMatrix<f64> = &r.cov_unscaled * scale;
    let sigma_freqs_cpd = (0..r.freqs_cpd.len())
        .map(|q| {
            if q < nf {
                cov[(layout.n_linear() + q, layout.n_linear() + q)]
                    .max(0.0)
                    .sqrt()
            } else {
                0.0
            }
        })
        .collect();
    let ref_mean = data.reference_mean();
    let mut offsets = Vec::new();
    for g in 0..data.offset_col.len() {
        if !data.group.contains(&g) {
            continue;
        }
        let (offset_mag, sigma_mag) = match data.offset_col[g] {
            Some(c) => (
                data.group_mean[g] - ref_mean + r.lin[1 + c],
                Some(cov[(1 + c, 1 + c)].max(0.0).sqrt()),
            ),
            None => (data.group_mean[g] - ref_mean, data.fitted[g].then_some(0.0)),
        };
        offsets.push(BlockOffset {
            block: g,
            offset_mag,
            sigma_mag,
            fitted: data.fitted[g],
        });
    }
    let sw: f64 = data.w.iter().sum();
    let terms = model::term_fits(layout, &r.lin, &cov, &r.freqs_cpd);
    Fit {
        freqs_cpd: r.freqs_cpd.clone(),
        sigma_freqs_cpd,
        order,
        c0_mag: ref_mean + r.lin[0],
        terms,
        offsets,
        chi2: r.chi2,
        reduced_chi2: scale,
        rms_residual_mag: (r.chi2 / sw).sqrt(),
        n_points: n,
        n_parameters: p,
        bic: bic(r.chi2, n, p),
        iterations: r.iterations,
        red_noise_beta: 1.0,
        t_ref_days: data.t_ref_days,
    }
}

/// The lattice of `(j, k)` the data support for a two-period fit (an integer basis in the fit's
/// coordinates, columns): the fit's own `Z^2`, or the index-2 sublattice (`j` even, `k` even or
/// `j + k` even) whose terms alone give a lower BIC, repeated while it does (at most
/// `MAX_SUBLATTICE_STEPS` = 2 times). A fit whose basis is finer than the lightcurve's lattice (a
/// base at half a true frequency, which can fit better at a given order by reaching more of the
/// lattice along one direction) spends its odd terms on nothing, and the BIC says so. `None` for
/// a single-period fit.
pub fn supported_lattice(data: &FitData, fit: &Fit) -> Option<crate::lattice::IBasis> {
    if !fit.is_two_period() {
        return None;
    }
    let f = [fit.freqs_cpd[0], fit.freqs_cpd[1]];
    let all = Layout::new(data, fit.order, &f);
    let bic_of = |keep: &dyn Fn(Term) -> bool| -> Option<f64> {
        let layout = Layout {
            n_offsets: all.n_offsets,
            terms: all.terms.iter().copied().filter(|&t| keep(t)).collect(),
        };
        if layout.terms.is_empty() {
            return None;
        }
        let p = layout.n_linear() + 2;
        model::chi2_svd(data, &layout, &f).map(|c| bic(c, data.len(), p))
    };
    let mut basis: crate::lattice::IBasis = [[1, 0], [0, 1]];
    let mut current = bic_of(&|_| true)?;
    for _ in 0..MAX_SUBLATTICE_STEPS {
        let mut best: Option<(f64, crate::lattice::IBasis)> = None;
        for sub in crate::lattice::index2_sublattices(&basis) {
            let keep = |t: Term| {
                crate::lattice::coefficients(&sub, [i64::from(t.j), i64::from(t.k)]).is_some()
            };
            if let Some(b) = bic_of(&keep)
                && best.is_none_or(|x| b < x.0)
            {
                best = Some((b, sub));
            }
        }
        match best {
            Some((b, sub)) if b < current => {
                current = b;
                basis = sub;
            }
            _ => break,
        }
    }
    Some(basis)
}

/// Index-2 steps of [`supported_lattice`] (index up to 4).
pub(crate) const MAX_SUBLATTICE_STEPS: usize = 2;

/// The null model of relative photometry: within each block with a free zero point, a polynomial
/// of degree `degree` in time (smooth nightly trends, which is all a period much longer than a
/// block leaves in such data), and one common constant for the fixed blocks. Returns its
/// weighted chi-square, number of parameters and BIC; `None` without fitted blocks.
pub fn block_trend_fit(data: &FitData, degree: usize) -> Option<(f64, usize, f64)> {
    if data.n_offsets() == 0 {
        return None;
    }
    let ng = data.fitted.len();
    let d = degree + 1;
    // Per fitted block: normal equations of the polynomial in (t - block mean time).
    let mut t_mean = vec![(0.0f64, 0.0f64); ng];
    for (i, &g) in data.group.iter().enumerate() {
        t_mean[g].0 += data.t[i];
        t_mean[g].1 += 1.0;
    }
    let mut ata = vec![vec![0.0f64; d * d]; ng];
    let mut aty = vec![vec![0.0f64; d]; ng];
    let (mut fixed_w, mut fixed_wy) = (0.0, 0.0);
    let mut used = vec![false; ng];
    for i in 0..data.len() {
        let g = data.group[i];
        let (w, y) = (data.w[i], data.y[i] + data.group_mean[g]);
        if !data.fitted[g] {
            fixed_w += w;
            fixed_wy += w * y;
            continue;
        }
        used[g] = true;
        let x = data.t[i] - t_mean[g].0 / t_mean[g].1;
        let mut pw = [1.0f64; 8];
        for k in 1..d {
            pw[k] = pw[k - 1] * x;
        }
        for a in 0..d {
            aty[g][a] += w * pw[a] * y;
            for b in 0..d {
                ata[g][a * d + b] += w * pw[a] * pw[b];
            }
        }
    }
    let mut coef = vec![vec![0.0f64; d]; ng];
    let mut params = usize::from(fixed_w > 0.0);
    for g in 0..ng {
        if !used[g] {
            continue;
        }
        let m = DMatrix::from_row_slice(d, d, &ata[g]);
        let b = nalgebra::DVector::from_column_slice(&aty[g]);
        // A block with fewer distinct times than coefficients: the pseudo-inverse fits what it can.
        let svd = m.svd(true, true);
        let tol = svd.singular_values.max() * 1e-12;
        let c = svd.solve(&b, tol).ok()?;
        params += svd.singular_values.iter().filter(|&&v| v > tol).count();
        coef[g] = c.iter().copied().collect();
    }
    let fixed_mean = if fixed_w > 0.0 {
        fixed_wy / fixed_w
    } else {
        0.0
    };
    let mut chi2 = 0.0;
    for i in 0..data.len() {
        let g = data.group[i];
        let y = data.y[i] + data.group_mean[g];
        let model = if data.fitted[g] {
            let x = data.t[i] - t_mean[g].0 / t_mean[g].1;
            coef[g].iter().rev().fold(0.0, |acc, c| acc * x + c)
        } else {
            fixed_mean
        };
        chi2 += data.w[i] * (y - model).powi(2);
    }
    Some((chi2, params, bic(chi2, data.len(), params)))
}

/// `N ln(chi2/N) + p ln N`.
pub fn bic(chi2: f64, n_points: usize, n_parameters: usize) -> f64 {
    let n = n_points as f64;
    n * (chi2.max(f64::MIN_POSITIVE) / n).ln() + n_parameters as f64 * n.ln()
}

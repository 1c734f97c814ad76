//! Uniform frequency grids and the errors of the spectra module.

use crate::timeseries::{TimeSeries, TimeSeriesError};

/// Errors of the spectra module.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SpectraError {
    /// The time series cannot be analysed.
    #[error(transparent)]
    Series(#[from] TimeSeriesError),
    /// A frequency-grid parameter is invalid.
    #[error("invalid frequency grid: {reason}")]
    InvalidGrid { reason: String },
    /// A parameter of a method is out of range.
    #[error("invalid parameter {name} = {value}: {reason}")]
    InvalidParameter {
        name: &'static str,
        value: f64,
        reason: &'static str,
    },
    /// Evenly sampled data are required (FFT power spectrum).
    #[error(
        "the FFT power spectrum needs evenly sampled data: step {index} is {step_days} d, the \
         cadence is {cadence_days} d (relative tolerance {tolerance}); use the dirty spectrum instead"
    )]
    UnevenSampling {
        index: usize,
        step_days: f64,
        cadence_days: f64,
        tolerance: f64,
    },
}

/// Most frequencies a grid built by [`FreqGrid::from_range`] may have (0.8 GB per f64 column).
pub(crate) const MAX_FREQUENCIES: usize = 100_000_000;

/// Largest grid accepted (frequencies): beyond this a spectrum of 16-byte values needs more than
/// 4 GiB, which is a mistake in the grid, not a request.
pub(crate) const MAX_GRID_LEN: usize = 1 << 28;

/// The check of every spectrum: grids too large to allocate are refused (see [`MAX_GRID_LEN`]).
/// Every other property holds by construction: the fields are private and both
/// [`FreqGrid::new`] and deserialisation validate them.
pub(crate) fn check_grid(grid: &FreqGrid) -> Result<(), SpectraError> {
    if grid.n > MAX_GRID_LEN {
        return Err(SpectraError::InvalidGrid {
            reason: format!("{} frequencies exceed the limit of {MAX_GRID_LEN}", grid.n),
        });
    }
    Ok(())
}

/// A uniform frequency grid `f_k = f0 + k df`, `k = 0..n`, in cycles/day. The fields are private
/// so that every grid is valid (finite start, positive finite step, at least one frequency);
/// deserialisation checks them as [`FreqGrid::new`] does.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(try_from = "GridFields")]
pub struct FreqGrid {
    f0_cpd: f64,
    df_cpd: f64,
    n: usize,
}

/// The serialised form of [`FreqGrid`], validated into one by `TryFrom`.
#[derive(serde::Deserialize)]
struct GridFields {
    f0_cpd: f64,
    df_cpd: f64,
    n: usize,
}

impl TryFrom<GridFields> for FreqGrid {
    type Error = SpectraError;

    fn try_from(g: GridFields) -> Result<FreqGrid, SpectraError> {
        FreqGrid::new(g.f0_cpd, g.df_cpd, g.n)
    }
}

impl FreqGrid {
    /// A grid of `n >= 1` frequencies from `f0_cpd` in steps of `df_cpd > 0` (f0 may be negative).
    pub fn new(f0_cpd: f64, df_cpd: f64, n: usize) -> Result<FreqGrid, SpectraError> {
        if !f0_cpd.is_finite() {
            return Err(SpectraError::InvalidGrid {
                reason: format!("start frequency {f0_cpd} is not finite"),
            });
        }
        if !(df_cpd.is_finite() && df_cpd > 0.0) {
            return Err(SpectraError::InvalidGrid {
                reason: format!("step {df_cpd} c/d must be positive and finite"),
            });
        }
        if n == 0 {
            return Err(SpectraError::InvalidGrid {
                reason: "the grid has no frequencies".into(),
            });
        }
        Ok(FreqGrid { f0_cpd, df_cpd, n })
    }

    /// From `fmin` to `fmax` inclusive (up to rounding) in steps of `df`.
    pub fn from_range(fmin_cpd: f64, fmax_cpd: f64, df_cpd: f64) -> Result<FreqGrid, SpectraError> {
        if !(fmin_cpd.is_finite() && fmax_cpd.is_finite() && fmax_cpd >= fmin_cpd) {
            return Err(SpectraError::InvalidGrid {
                reason: format!("range [{fmin_cpd}, {fmax_cpd}] c/d is empty or not finite"),
            });
        }
        let _ = FreqGrid::new(fmin_cpd, df_cpd, 1)?;
        // A relative slack so that a range that is a whole number of steps keeps its end point.
        let n = ((fmax_cpd - fmin_cpd) / df_cpd * (1.0 + 4.0 * f64::EPSILON)).floor() + 1.0;
        if n.is_nan() || n > MAX_FREQUENCIES as f64 {
            return Err(SpectraError::InvalidGrid {
                reason: format!(
                    "[{fmin_cpd}, {fmax_cpd}] c/d in steps of {df_cpd} c/d would be {n:.3e} frequencies, more than {MAX_FREQUENCIES}"
                ),
            });
        }
        FreqGrid::new(fmin_cpd, df_cpd, n as usize)
    }

    /// The grid `fmin..=fmax` with step `1/(oversampling T)` for a series of span T.
    pub fn for_series(
        series: &TimeSeries,
        fmin_cpd: f64,
        fmax_cpd: f64,
        oversampling: f64,
    ) -> Result<FreqGrid, SpectraError> {
        series.require("a frequency grid", 2)?;
        if !(oversampling.is_finite() && oversampling > 0.0) {
            return Err(SpectraError::InvalidParameter {
                name: "oversampling",
                value: oversampling,
                reason: "must be positive",
            });
        }
        FreqGrid::from_range(
            fmin_cpd,
            fmax_cpd,
            1.0 / (oversampling * series.span_days()),
        )
    }

    /// `n >= 1` frequencies of this grid's step from `f0_cpd`, a frequency computed from this grid
    /// (hence finite): the part grids of the Hermitian sums.
    pub(crate) fn with_start(&self, f0_cpd: f64, n: usize) -> FreqGrid {
        debug_assert!(f0_cpd.is_finite() && n >= 1);
        FreqGrid {
            f0_cpd,
            df_cpd: self.df_cpd,
            n,
        }
    }

    /// The first frequency, c/d.
    pub fn f0_cpd(&self) -> f64 {
        self.f0_cpd
    }

    /// The step, c/d.
    pub fn df_cpd(&self) -> f64 {
        self.df_cpd
    }

    /// The number of frequencies (at least 1).
    pub fn n(&self) -> usize {
        self.n
    }

    /// Frequency k, c/d.
    pub fn freq_cpd(&self, k: usize) -> f64 {
        self.f0_cpd + k as f64 * self.df_cpd
    }

    /// The last frequency, c/d.
    pub fn fmax_cpd(&self) -> f64 {
        self.freq_cpd(self.n - 1)
    }

    /// All frequencies, c/d.
    pub fn freqs_cpd(&self) -> Vec<f64> {
        (0..self.n).map(|k| self.freq_cpd(k)).collect()
    }
}

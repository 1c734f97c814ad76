//! Time series of magnitudes: the one input type of the observing-run simulation, every spectrum
//! and every fit.
//!
//! A [`TimeSeries`] is `(t, mag, mag_err)` sorted by time, with optional *blocks*: the night,
//! session or telescope of each point, and per block whether its zero point is on the common
//! calibrated system (fixed) or floats (relative photometry, fitted by [`crate::fitting`]).
//! ALCDEF files ([`crate::alcdef::Combined::to_series`]), CSV text ([`csv::parse`]) and rendered
//! lightcurves ([`crate::rendering::Lightcurve::to_series`]) all arrive here; the fits build on
//! it ([`crate::fitting::FitData::from_series`]) and share its checks
//! ([`TimeSeries::check_columns`]).

pub mod csv;

/// What is wrong with a time series.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum TimeSeriesError {
    /// No points at all.
    #[error("the time series is empty")]
    Empty,
    /// The columns have different lengths.
    #[error("column lengths differ: {times} times, {mags} magnitudes, {errs} errors")]
    LengthMismatch {
        times: usize,
        mags: usize,
        errs: usize,
    },
    /// A value is NaN or infinite.
    #[error("{column} at point {index} (0-based, in input order) is not finite: {value}")]
    NonFinite {
        column: &'static str,
        index: usize,
        value: f64,
    },
    /// A magnitude error is zero or negative.
    #[error("mag_err at point {index} (0-based, in input order) must be positive, got {value}")]
    NonPositiveError { index: usize, value: f64 },
    /// Too few points for the requested operation.
    #[error("{operation} needs at least {minimum} points, the series has {actual}")]
    TooShort {
        operation: &'static str,
        minimum: usize,
        actual: usize,
    },
    /// All times are equal: no time base, no frequency resolution.
    #[error("all {n} points have the same time {t_days} d: the series has no time span")]
    ZeroSpan { n: usize, t_days: f64 },
    /// The block column's length is not the number of points.
    #[error("{blocks} block indices for {points} points")]
    BlockLength { points: usize, blocks: usize },
    /// A point names a block that has no zero-point flag.
    #[error(
        "block {block} at point {index} (0-based, in input order) is not below the {n_blocks} blocks"
    )]
    BlockIndex {
        index: usize,
        block: usize,
        n_blocks: usize,
    },
}

/// The blocks of a series (nights, sessions, telescopes) and their zero points.
#[derive(Debug, Clone, PartialEq)]
struct Blocks {
    /// The block of each point, in time order (an index into `zero_point_fitted`).
    of_point: Vec<usize>,
    /// Per block: `true` when its zero point floats (fitted), `false` when it is on the
    /// calibrated system the fixed blocks share.
    zero_point_fitted: Vec<bool>,
}

/// A time series `(t, mag, mag_err)`, sorted by time (stably, so duplicate times keep their input
/// order). Times are in days on any origin (JD, MJD or days since a start: the spectra only use
/// differences), magnitudes in mag, errors (optional) in mag.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeSeries {
    t_days: Vec<f64>,
    mag: Vec<f64>,
    mag_err: Option<Vec<f64>>,
    /// `order[k]` is the input index of sorted point k.
    order: Vec<usize>,
    /// `None`: one block on one zero point.
    blocks: Option<Blocks>,
}

impl TimeSeries {
    /// Validate and sort. Duplicate times are allowed (two observers at one instant); NaN or
    /// infinite values and non-positive errors are rejected with the input index.
    pub fn new(
        t_days: Vec<f64>,
        mag: Vec<f64>,
        mag_err: Option<Vec<f64>>,
    ) -> Result<TimeSeries, TimeSeriesError> {
        Self::check_columns(&t_days, &mag, mag_err.as_deref())?;
        let mut order: Vec<usize> = (0..t_days.len()).collect();
        order.sort_by(|&a, &b| t_days[a].total_cmp(&t_days[b]));
        let pick = |v: &Vec<f64>| order.iter().map(|&k| v[k]).collect::<Vec<f64>>();
        Ok(TimeSeries {
            t_days: pick(&t_days),
            mag: pick(&mag),
            mag_err: mag_err.as_ref().map(pick),
            order,
            blocks: None,
        })
    }

    /// The checks of [`TimeSeries::new`] alone, for a consumer that keeps its own copy of the
    /// columns (equal lengths, at least one point, finite values, positive errors).
    pub fn check_columns(
        t_days: &[f64],
        mag: &[f64],
        mag_err: Option<&[f64]>,
    ) -> Result<(), TimeSeriesError> {
        let errs = mag_err.map_or(t_days.len(), <[f64]>::len);
        if t_days.len() != mag.len() || errs != t_days.len() {
            return Err(TimeSeriesError::LengthMismatch {
                times: t_days.len(),
                mags: mag.len(),
                errs,
            });
        }
        if t_days.is_empty() {
            return Err(TimeSeriesError::Empty);
        }
        for (column, values) in [("time", t_days), ("mag", mag)] {
            if let Some((index, &value)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
                return Err(TimeSeriesError::NonFinite {
                    column,
                    index,
                    value,
                });
            }
        }
        if let Some(e) = mag_err {
            if let Some((index, &value)) = e.iter().enumerate().find(|(_, v)| !v.is_finite()) {
                return Err(TimeSeriesError::NonFinite {
                    column: "mag_err",
                    index,
                    value,
                });
            }
            if let Some((index, &value)) = e.iter().enumerate().find(|(_, v)| **v <= 0.0) {
                return Err(TimeSeriesError::NonPositiveError { index, value });
            }
        }
        Ok(())
    }

    /// Assign the points to blocks: `block[i]` is the block of input point `i` (the order given to
    /// [`TimeSeries::new`]), `zero_point_fitted[b]` whether block `b`'s zero point floats. Blocks
    /// may be empty (a flag without points).
    pub fn with_blocks(
        mut self,
        block: &[usize],
        zero_point_fitted: &[bool],
    ) -> Result<TimeSeries, TimeSeriesError> {
        if block.len() != self.len() {
            return Err(TimeSeriesError::BlockLength {
                points: self.len(),
                blocks: block.len(),
            });
        }
        if let Some((index, &b)) = block
            .iter()
            .enumerate()
            .find(|(_, b)| **b >= zero_point_fitted.len())
        {
            return Err(TimeSeriesError::BlockIndex {
                index,
                block: b,
                n_blocks: zero_point_fitted.len(),
            });
        }
        self.blocks = Some(Blocks {
            of_point: self.order.iter().map(|&i| block[i]).collect(),
            zero_point_fitted: zero_point_fitted.to_vec(),
        });
        Ok(self)
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.t_days.len()
    }
    /// Never true (an empty series is rejected), provided for API completeness.
    pub fn is_empty(&self) -> bool {
        self.t_days.is_empty()
    }
    /// Times, ascending, days.
    pub fn t_days(&self) -> &[f64] {
        &self.t_days
    }
    /// Magnitudes in time order.
    pub fn mag(&self) -> &[f64] {
        &self.mag
    }
    /// Magnitude errors in time order, when given.
    pub fn mag_err(&self) -> Option<&[f64]> {
        self.mag_err.as_deref()
    }
    /// The block of each point in time order, when blocks were given.
    pub fn blocks(&self) -> Option<&[usize]> {
        self.blocks.as_ref().map(|b| b.of_point.as_slice())
    }
    /// Per block: whether its zero point floats; `[false]` (one calibrated block) without blocks.
    pub fn zero_point_fitted(&self) -> &[bool] {
        self.blocks
            .as_ref()
            .map_or(&[false], |b| b.zero_point_fitted.as_slice())
    }
    /// Input index of each sorted point.
    pub fn input_order(&self) -> &[usize] {
        &self.order
    }
    /// `T = t_max - t_min`, days; the frequency resolution is `1/T`.
    pub fn span_days(&self) -> f64 {
        self.t_days[self.len() - 1] - self.t_days[0]
    }
    /// Number of points that share their time with the previous point.
    pub fn duplicate_times(&self) -> usize {
        self.t_days.windows(2).filter(|w| w[0] == w[1]).count()
    }
    /// Error unless the series has at least `minimum` points and a non-zero span.
    pub fn require(&self, operation: &'static str, minimum: usize) -> Result<(), TimeSeriesError> {
        if self.len() < minimum {
            return Err(TimeSeriesError::TooShort {
                operation,
                minimum,
                actual: self.len(),
            });
        }
        if self.span_days() == 0.0 {
            return Err(TimeSeriesError::ZeroSpan {
                n: self.len(),
                t_days: self.t_days[0],
            });
        }
        Ok(())
    }
}

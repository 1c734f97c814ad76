//! Time series of magnitudes: the input of the observing-run simulation and of every spectrum.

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
}

impl TimeSeries {
    /// Validate and sort. Duplicate times are allowed (two observers at one instant); NaN or
    /// infinite values and non-positive errors are rejected with the input index.
    pub fn new(
        t_days: Vec<f64>,
        mag: Vec<f64>,
        mag_err: Option<Vec<f64>>,
    ) -> Result<TimeSeries, TimeSeriesError> {
        let errs = mag_err.as_ref().map_or(t_days.len(), Vec::len);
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
        for (column, values) in [("time", &t_days), ("mag", &mag)] {
            if let Some((index, &value)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
                return Err(TimeSeriesError::NonFinite {
                    column,
                    index,
                    value,
                });
            }
        }
        if let Some(e) = &mag_err {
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
        let mut order: Vec<usize> = (0..t_days.len()).collect();
        order.sort_by(|&a, &b| t_days[a].total_cmp(&t_days[b]));
        let pick = |v: &Vec<f64>| order.iter().map(|&k| v[k]).collect::<Vec<f64>>();
        Ok(TimeSeries {
            t_days: pick(&t_days),
            mag: pick(&mag),
            mag_err: mag_err.as_ref().map(pick),
            order,
        })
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

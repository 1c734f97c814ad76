//! One spectrum of a series as front ends ask for it: the method, the grid from the series' span,
//! the spectrum, its window and its peaks with their false-alarm probabilities. `tumble spectrum`
//! and the Python `spectrum` both call [`run_spectrum`], so that they give the same numbers for
//! the same series and options.

use super::report::SpectrumMethod;
use super::{
    CleanOptions, CleanResult, FftOptions, FreqGrid, LombScargleOptions, Peak, PeakOptions,
    SpectraError, SumMethod, Taper, annotate_false_alarm, clean, dirty_spectrum,
    exponential_false_alarm, fft_power_spectrum, find_peaks_with_noise, lomb_scargle,
    spectral_window,
};
use crate::progress::Progress;
use crate::timeseries::TimeSeries;

/// What to compute; [`Default`] is what `tumble spectrum` does without flags.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpectrumRequest {
    pub method: SpectrumMethod,
    /// Highest frequency, c/d.
    pub fmax_cpd: f64,
    /// Lowest frequency, c/d (dirty and Lomb-Scargle; the FFT and CLEAN start at 0).
    pub fmin_cpd: f64,
    /// Frequency step as a fraction of the resolution: `df = 1/(oversampling T)`.
    pub oversampling: f64,
    /// `Some(tol)`: the non-uniform FFT at this relative accuracy instead of the direct sums.
    pub fast_rel_tol: Option<f64>,
    /// CLEAN gain, iteration limit and the residual amplitude (mag) it stops at.
    pub gain: f64,
    pub max_iterations: usize,
    pub noise_threshold_mag: Option<f64>,
    /// FFT zero padding factor (1 = none) and taper.
    pub zero_pad: usize,
    pub taper: Taper,
    /// Peaks below this signal-to-noise ratio are not reported.
    pub min_snr: f64,
    /// Width of the peaks' local noise estimate, c/d (`None`: 2, or 8 resolution elements for a
    /// short series).
    pub noise_window_cpd: Option<f64>,
    /// At most this many peaks.
    pub max_peaks: usize,
}

impl Default for SpectrumRequest {
    fn default() -> Self {
        SpectrumRequest {
            method: SpectrumMethod::LombScargle,
            fmax_cpd: 20.0,
            fmin_cpd: 0.0,
            oversampling: 10.0,
            fast_rel_tol: None,
            gain: 0.5,
            max_iterations: 500,
            noise_threshold_mag: None,
            zero_pad: 4,
            taper: Taper::None,
            min_snr: 4.0,
            noise_window_cpd: None,
            max_peaks: 30,
        }
    }
}

/// A spectrum, its window, its peaks and the series it was computed on.
#[derive(Debug, Clone)]
pub struct SpectrumRun {
    /// The series with times from its first time (what the spectra saw).
    pub series: TimeSeries,
    /// The time subtracted, days on the input's axis.
    pub time_origin_days: f64,
    pub grid: FreqGrid,
    pub power: Vec<f64>,
    /// The amplitude of a sinusoid at each frequency, mag (FFT, dirty, CLEAN).
    pub amplitude: Option<Vec<f64>>,
    /// The spectral window's grid and power (dirty, CLEAN).
    pub window: Option<(FreqGrid, Vec<f64>)>,
    /// CLEAN's whole result (components, dirty and residual spectra).
    pub clean: Option<CleanResult>,
    pub peaks: Vec<Peak>,
}

fn invalid(name: &'static str, value: f64, reason: &'static str) -> SpectraError {
    SpectraError::InvalidParameter {
        name,
        value,
        reason,
    }
}

impl SpectrumRequest {
    /// Every option in range (before any work).
    pub fn validate(&self) -> Result<(), SpectraError> {
        let (fmin, fmax, over) = (self.fmin_cpd, self.fmax_cpd, self.oversampling);
        if !(fmax.is_finite() && fmax > 0.0) {
            return Err(invalid("fmax_cpd", fmax, "must be positive"));
        }
        if !(over.is_finite() && over > 0.0) {
            return Err(invalid("oversampling", over, "must be a positive number"));
        }
        if !(fmin.is_finite() && fmin < fmax) {
            return Err(invalid(
                "fmin_cpd",
                fmin,
                "must be finite and below fmax_cpd",
            ));
        }
        if let Some(t) = self.fast_rel_tol
            && !(t.is_finite() && t > 0.0 && t < 1.0)
        {
            return Err(invalid("fast_rel_tol", t, "must be in (0, 1)"));
        }
        if let Some(w) = self.noise_window_cpd
            && !(w.is_finite() && w > 0.0)
        {
            return Err(invalid("noise_window_cpd", w, "must be positive"));
        }
        Ok(())
    }

    fn sum_method(&self) -> SumMethod {
        match self.fast_rel_tol {
            None => SumMethod::Direct,
            Some(rel_tol) => SumMethod::Fast { rel_tol },
        }
    }
}

/// The spectra only use time differences: shift to the first time so that JD inputs keep their
/// phase accuracy (f t with t ~ 2.4e6 d would cost 9 digits).
fn relative_times(series: &TimeSeries) -> Result<(TimeSeries, f64), SpectraError> {
    let t0 = series.t_days()[0];
    let t: Vec<f64> = series.t_days().iter().map(|t| t - t0).collect();
    let s = TimeSeries::new(
        t,
        series.mag().to_vec(),
        series.mag_err().map(<[f64]>::to_vec),
    )?;
    Ok((s, t0))
}

/// The spectrum `request` asks for of `series` (at least 3 points over a non-zero span), with
/// its peaks; `progress` follows CLEAN's iterations.
pub fn run_spectrum(
    series: &TimeSeries,
    request: &SpectrumRequest,
    progress: &dyn Progress,
) -> Result<SpectrumRun, SpectraError> {
    request.validate()?;
    let (series, t0) = relative_times(series)?;
    series.require("a spectrum", 3)?;
    let r = request;
    let method = r.sum_method();
    let span = series.span_days();
    let resolution = 1.0 / span;
    let ls_opts = LombScargleOptions {
        method,
        ..LombScargleOptions::default()
    };
    // CLEAN's peaks are measured against the clean spectrum's noise floor (see
    // `CleanResult::noise_floor`); the other spectra against themselves.
    let mut noise_floor: Option<Vec<f64>> = None;
    let mut clean_result = None;
    let (grid, power, amplitude, window) = match r.method {
        SpectrumMethod::Fft => {
            let opts = FftOptions {
                zero_pad_factor: r.zero_pad,
                taper: r.taper,
                ..FftOptions::default()
            };
            let ps = fft_power_spectrum(&series, &opts)?;
            // Keep the requested range.
            let keep = (0..ps.grid.n())
                .filter(|&k| ps.grid.freq_cpd(k) <= r.fmax_cpd)
                .count()
                .max(1);
            let grid = FreqGrid::new(ps.grid.f0_cpd(), ps.grid.df_cpd(), keep)?;
            (
                grid,
                ps.power()[..keep].to_vec(),
                ps.amplitude().map(|a| a[..keep].to_vec()),
                None,
            )
        }
        SpectrumMethod::Dirty => {
            let grid =
                FreqGrid::from_range(r.fmin_cpd.max(0.0), r.fmax_cpd, resolution / r.oversampling)?;
            let d = dirty_spectrum(&series, &grid, method)?;
            let wgrid = FreqGrid::new(
                0.0,
                grid.df_cpd(),
                ((r.fmax_cpd / grid.df_cpd()).floor() as usize) + 1,
            )?;
            let w = spectral_window(&series, &wgrid, method)?;
            let p = d.power();
            let amp = p.iter().map(|v| 2.0 * v.sqrt()).collect();
            (grid, p, Some(amp), Some((wgrid, w.power())))
        }
        SpectrumMethod::Clean => {
            let opts = CleanOptions {
                fmax_cpd: r.fmax_cpd,
                oversampling: r.oversampling,
                gain: r.gain,
                max_iterations: r.max_iterations,
                noise_threshold: r.noise_threshold_mag,
                method,
                ..CleanOptions::default()
            };
            let c = clean(&series, &opts, progress)?;
            let amp = c.clean_power.iter().map(|v| 2.0 * v.sqrt()).collect();
            noise_floor = Some(c.noise_floor());
            let out = (
                c.grid,
                c.clean_power.clone(),
                Some(amp),
                Some((c.window.grid, c.window.power())),
            );
            clean_result = Some(c);
            out
        }
        SpectrumMethod::LombScargle => {
            let grid = FreqGrid::from_range(
                r.fmin_cpd.max(resolution / r.oversampling),
                r.fmax_cpd,
                resolution / r.oversampling,
            )?;
            let p = lomb_scargle(&series, &grid, &ls_opts)?;
            (grid, p.values, None, None)
        }
    };

    let peak_opts = PeakOptions {
        // Short series: the noise window must span several resolution elements.
        noise_window_cpd: r.noise_window_cpd.unwrap_or(2.0f64.max(8.0 * resolution)),
        min_snr: r.min_snr,
        max_peaks: r.max_peaks,
        ..PeakOptions::for_span(span)
    };
    // The FFT's window (for flagging its sidelobes) is that of the even sampling; with a taper the
    // sidelobes are suppressed and none is needed.
    let fft_window = if r.method == SpectrumMethod::Fft && r.taper == Taper::None {
        let wgrid = FreqGrid::new(0.0, grid.df_cpd(), grid.n())?;
        Some((
            wgrid,
            spectral_window(&series, &wgrid, SumMethod::Fast { rel_tol: 1e-9 })?.power(),
        ))
    } else {
        None
    };
    let wref = window
        .as_ref()
        .or(fft_window.as_ref())
        .map(|(g, p)| (g, p.as_slice()));
    let mut peaks = find_peaks_with_noise(
        &grid,
        &power,
        noise_floor.as_deref().unwrap_or(&power),
        wref,
        &peak_opts,
    )?;
    match r.method {
        SpectrumMethod::LombScargle => annotate_false_alarm(&mut peaks, &series, &grid, &ls_opts),
        SpectrumMethod::Fft | SpectrumMethod::Dirty => {
            let n_independent = ((grid.fmax_cpd() - grid.f0_cpd()) * span).max(1.0);
            for p in &mut peaks {
                p.false_alarm = Some(exponential_false_alarm(p.snr, n_independent));
            }
        }
        // CLEAN's restored spectrum has no simple noise statistics.
        SpectrumMethod::Clean => {}
    }
    Ok(SpectrumRun {
        series,
        time_origin_days: t0,
        grid,
        power,
        amplitude,
        window,
        clean: clean_result,
        peaks,
    })
}

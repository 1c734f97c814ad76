//! `tumble spectrum`: FFT power spectrum, dirty spectrum, CLEAN or Lomb-Scargle of a time series,
//! with peaks, a plot and the data behind it. This file parses the flags and calls the library;
//! [`report`] writes the files.

mod report;

use std::path::PathBuf;

use anyhow::{Result, bail};
use clap::{Args, ValueEnum};
use tumble::spectra::report::SpectrumMethod;
use tumble::spectra::{
    CleanOptions, FftOptions, FreqGrid, LombScargleOptions, PeakOptions, SumMethod, Taper,
    annotate_false_alarm, clean, dirty_spectrum, exponential_false_alarm, fft_power_spectrum,
    find_peaks_with_noise, lomb_scargle, spectral_window,
};
use tumble::timeseries::TimeSeries;

use crate::csvio::{CsvColumns, read_series};
use crate::output::{Staging, check_out};
use crate::progress_bar::Bar;

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Method {
    /// Power spectrum of evenly sampled data by real FFT (the paper's Figures 1-2).
    Fft,
    /// Dirty spectrum (direct Fourier transform of the gapped data) and its spectral window.
    Dirty,
    /// CLEAN (Roberts, Lehar & Dreher 1987): dirty, clean and residual spectra, components.
    Clean,
    /// Generalised (floating-mean, weighted) Lomb-Scargle periodogram.
    LombScargle,
}

impl From<Method> for SpectrumMethod {
    fn from(m: Method) -> SpectrumMethod {
        match m {
            Method::Fft => SpectrumMethod::Fft,
            Method::Dirty => SpectrumMethod::Dirty,
            Method::Clean => SpectrumMethod::Clean,
            Method::LombScargle => SpectrumMethod::LombScargle,
        }
    }
}

#[derive(Args)]
pub struct SpectrumArgs {
    /// Time-series CSV (header line; time, magnitude and optional error columns).
    pub input: PathBuf,
    /// Output folder: spectrum.csv, window.csv (dirty/clean), peaks.json, spectrum.png/.svg.
    #[arg(long)]
    pub out: PathBuf,
    #[arg(long, value_enum, default_value_t = Method::LombScargle)]
    pub method: Method,
    /// Plot the power on a logarithmic axis (weak lines beside strong ones; the CSV is the same).
    #[arg(long)]
    pub log_power: bool,
    /// Highest frequency, cycles/day.
    #[arg(long, default_value_t = 20.0)]
    pub fmax_cpd: f64,
    /// Lowest frequency, cycles/day (not for fft and clean, which start at 0).
    #[arg(long, default_value_t = 0.0)]
    pub fmin_cpd: f64,
    /// Frequency step as a fraction of the resolution 1/T: df = 1/(oversampling T).
    #[arg(long, default_value_t = 10.0)]
    pub oversampling: f64,
    /// Use the fast (non-uniform FFT) path instead of the direct sums, at this relative accuracy.
    #[arg(long)]
    pub fast_rel_tol: Option<f64>,
    /// CLEAN gain.
    #[arg(long, default_value_t = 0.5)]
    pub gain: f64,
    /// CLEAN iteration limit.
    #[arg(long, default_value_t = 500)]
    pub max_iterations: usize,
    /// CLEAN stops when the highest residual amplitude falls below this (mag).
    #[arg(long)]
    pub noise_threshold_mag: Option<f64>,
    /// FFT zero padding factor (1 = none).
    #[arg(long, default_value_t = 4)]
    pub zero_pad: usize,
    /// FFT taper.
    #[arg(long, value_enum, default_value_t = TaperArg::None)]
    pub taper: TaperArg,
    /// Peaks below this signal-to-noise ratio are not reported.
    #[arg(long, default_value_t = 4.0)]
    pub min_snr: f64,
    /// Width of the local noise estimate for the peaks' SNR, c/d (default: 2, or 8 resolution
    /// elements for short series).
    #[arg(long)]
    pub noise_window_cpd: Option<f64>,
    /// At most this many peaks.
    #[arg(long, default_value_t = 30)]
    pub max_peaks: usize,
    #[command(flatten)]
    pub columns: CsvColumns,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum TaperArg {
    None,
    Hann,
}

fn sum_method(args: &SpectrumArgs) -> Result<SumMethod> {
    match args.fast_rel_tol {
        None => Ok(SumMethod::Direct),
        Some(t) if t.is_finite() && t > 0.0 && t < 1.0 => Ok(SumMethod::Fast { rel_tol: t }),
        Some(t) => bail!("--fast-rel-tol must be in (0, 1), got {t}"),
    }
}

/// The spectra only use time differences: shift to the first time so that JD inputs keep their
/// phase accuracy (f t with t ~ 2.4e6 d would cost 9 digits).
fn relative_times(series: &TimeSeries) -> Result<(TimeSeries, f64)> {
    let t0 = series.t_days()[0];
    let t: Vec<f64> = series.t_days().iter().map(|t| t - t0).collect();
    let s = TimeSeries::new(
        t,
        series.mag().to_vec(),
        series.mag_err().map(<[f64]>::to_vec),
    )?;
    Ok((s, t0))
}

/// Grid, power, amplitude (where it applies), the window's grid and power (dirty, clean), and a
/// second panel above the main one (the dirty spectrum for CLEAN).
type Computed = (
    FreqGrid,
    Vec<f64>,
    Option<Vec<f64>>,
    Option<(FreqGrid, Vec<f64>)>,
    Option<(String, Vec<f64>)>,
);

pub fn run_spectrum(args: &SpectrumArgs) -> Result<()> {
    check_out(&args.out)?;
    let read = read_series(&args.input, &args.columns)?;
    report::print_read_notes(&read, &args.input);
    let (series, t0) = relative_times(&read.series)?;
    series.require("a spectrum", 3)?;
    let (fmin, fmax, over) = (args.fmin_cpd, args.fmax_cpd, args.oversampling);
    if !(fmax.is_finite() && fmax > 0.0) {
        bail!("--fmax-cpd must be positive, got {fmax}");
    }
    if !(over.is_finite() && over > 0.0) {
        bail!("--oversampling must be a positive number, got {over}");
    }
    if !(fmin.is_finite() && fmin < fmax) {
        bail!("--fmin-cpd must be finite and below --fmax-cpd, got {fmin}");
    }
    let method = sum_method(args)?;
    let span = series.span_days();
    let resolution = 1.0 / span;
    let stage = Staging::begin(&args.out)?;
    let out = |name: &str| stage.join(name);
    let ls_opts = LombScargleOptions {
        method,
        ..LombScargleOptions::default()
    };
    // CLEAN's peaks are measured against the clean spectrum's noise floor (see
    // `CleanResult::noise_floor`); the other spectra against themselves.
    let mut noise_floor: Option<Vec<f64>> = None;
    let (grid, power, amplitude, window, extra_panel): Computed = match args.method {
        Method::Fft => {
            let opts = FftOptions {
                zero_pad_factor: args.zero_pad,
                taper: match args.taper {
                    TaperArg::None => Taper::None,
                    TaperArg::Hann => Taper::Hann,
                },
                ..FftOptions::default()
            };
            let ps = fft_power_spectrum(&series, &opts)?;
            // Keep the requested range.
            let keep = (0..ps.grid.n())
                .filter(|&k| ps.grid.freq_cpd(k) <= args.fmax_cpd)
                .count()
                .max(1);
            let grid = FreqGrid::new(ps.grid.f0_cpd(), ps.grid.df_cpd(), keep)?;
            (
                grid,
                ps.power()[..keep].to_vec(),
                ps.amplitude().map(|a| a[..keep].to_vec()),
                None,
                None,
            )
        }
        Method::Dirty => {
            let grid = FreqGrid::from_range(
                args.fmin_cpd.max(0.0),
                args.fmax_cpd,
                resolution / args.oversampling,
            )?;
            let d = dirty_spectrum(&series, &grid, method)?;
            let wgrid = FreqGrid::new(
                0.0,
                grid.df_cpd(),
                ((args.fmax_cpd / grid.df_cpd()).floor() as usize) + 1,
            )?;
            let w = spectral_window(&series, &wgrid, method)?;
            let p = d.power();
            let amp = p.iter().map(|v| 2.0 * v.sqrt()).collect();
            (grid, p, Some(amp), Some((wgrid, w.power())), None)
        }
        Method::Clean => {
            let bar = Bar::new("CLEAN");
            let opts = CleanOptions {
                fmax_cpd: args.fmax_cpd,
                oversampling: args.oversampling,
                gain: args.gain,
                max_iterations: args.max_iterations,
                noise_threshold: args.noise_threshold_mag,
                method,
                ..CleanOptions::default()
            };
            let r = clean(&series, &opts, &bar)?;
            bar.finish();
            report::write_clean_files(&out, &r)?;
            let amp = r.clean_power.iter().map(|v| 2.0 * v.sqrt()).collect();
            noise_floor = Some(r.noise_floor());
            (
                r.grid,
                r.clean_power.clone(),
                Some(amp),
                Some((r.window.grid, r.window.power())),
                Some(("dirty".into(), r.dirty_power)),
            )
        }
        Method::LombScargle => {
            let grid = FreqGrid::from_range(
                args.fmin_cpd.max(resolution / args.oversampling),
                args.fmax_cpd,
                resolution / args.oversampling,
            )?;
            let p = lomb_scargle(&series, &grid, &ls_opts)?;
            (grid, p.values, None, None, None)
        }
    };

    report::write_tables(&out, &grid, &power, amplitude.as_deref(), window.as_ref())?;

    let peak_opts = PeakOptions {
        // Short series: the noise window must span several resolution elements.
        noise_window_cpd: args
            .noise_window_cpd
            .unwrap_or(2.0f64.max(8.0 * resolution)),
        min_snr: args.min_snr,
        max_peaks: args.max_peaks,
        ..PeakOptions::for_span(span)
    };
    // The FFT's window (for flagging its sidelobes) is that of the even sampling; with a taper the
    // sidelobes are suppressed and none is needed.
    let fft_window = if args.method == Method::Fft && args.taper == TaperArg::None {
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
    match args.method {
        Method::LombScargle => annotate_false_alarm(&mut peaks, &series, &grid, &ls_opts),
        Method::Fft | Method::Dirty => {
            let n_independent = ((grid.fmax_cpd() - grid.f0_cpd()) * span).max(1.0);
            for p in &mut peaks {
                p.false_alarm = Some(exponential_false_alarm(p.snr, n_independent));
            }
        }
        // CLEAN's restored spectrum has no simple noise statistics.
        Method::Clean => {}
    }
    report::write_plot(
        &out,
        report::PlotInput {
            args,
            grid: &grid,
            power: &power,
            extra_panel,
            peaks: &peaks,
        },
    )?;
    report::write_reports(&out, args, &read, t0, &grid, &peaks)?;
    stage.commit()?;
    report::print_summary(&series, &peaks, &args.out);
    Ok(())
}

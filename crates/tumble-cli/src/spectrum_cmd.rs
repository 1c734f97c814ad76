//! `tumble spectrum`: FFT power spectrum, dirty spectrum, CLEAN or Lomb-Scargle of a time series,
//! with peaks, a plot and the data behind it. This file parses the flags and calls the library;
//! [`report`] writes the files.

mod report;

use std::path::PathBuf;

use anyhow::{Result, bail};
use clap::{Args, ValueEnum};
use tumble::spectra::report::SpectrumMethod;
use tumble::spectra::{SpectrumRequest, Taper};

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

impl SpectrumArgs {
    /// The library's request for these flags.
    fn request(&self) -> SpectrumRequest {
        SpectrumRequest {
            method: self.method.into(),
            fmax_cpd: self.fmax_cpd,
            fmin_cpd: self.fmin_cpd,
            oversampling: self.oversampling,
            fast_rel_tol: self.fast_rel_tol,
            gain: self.gain,
            max_iterations: self.max_iterations,
            noise_threshold_mag: self.noise_threshold_mag,
            zero_pad: self.zero_pad,
            taper: match self.taper {
                TaperArg::None => Taper::None,
                TaperArg::Hann => Taper::Hann,
            },
            min_snr: self.min_snr,
            noise_window_cpd: self.noise_window_cpd,
            max_peaks: self.max_peaks,
        }
    }
}

pub fn run_spectrum(args: &SpectrumArgs) -> Result<()> {
    check_out(&args.out)?;
    let read = read_series(&args.input, &args.columns)?;
    report::print_read_notes(&read, &args.input);
    // The flags' own messages; the library checks the same again (naming its fields).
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
    if let Some(t) = args.fast_rel_tol
        && !(t.is_finite() && t > 0.0 && t < 1.0)
    {
        bail!("--fast-rel-tol must be in (0, 1), got {t}");
    }
    let bar = Bar::new("CLEAN");
    let run = tumble::spectra::run_spectrum(&read.series, &args.request(), &bar)?;
    bar.finish();
    let stage = Staging::begin(&args.out)?;
    let out = |name: &str| stage.join(name);
    if let Some(r) = &run.clean {
        report::write_clean_files(&out, r)?;
    }
    report::write_tables(
        &out,
        &run.grid,
        &run.power,
        run.amplitude.as_deref(),
        run.window.as_ref(),
    )?;
    let (grid, power, peaks, series, t0) = (
        &run.grid,
        &run.power,
        &run.peaks,
        &run.series,
        run.time_origin_days,
    );
    let extra_panel = run
        .clean
        .as_ref()
        .map(|r| ("dirty".to_string(), r.dirty_power.clone()));
    report::write_plot(
        &out,
        report::PlotInput {
            args,
            grid,
            power,
            extra_panel,
            peaks,
        },
    )?;
    report::write_reports(&out, args, &read, t0, grid, peaks)?;
    stage.commit()?;
    report::print_summary(series, peaks, &args.out);
    Ok(())
}

//! Spectra of time series: FFT power spectra of evenly sampled data, the dirty spectrum and the
//! spectral window of arbitrary sampling, CLEAN (Roberts, Lehar & Dreher 1987), the generalized
//! Lomb-Scargle periodogram, fast paths beside the direct sums, and peaks.
//!
//! Frequencies are in cycles/day (`freq_cpd`), times in days.

mod grid;
pub(crate) use grid::check_grid;
pub use grid::{FreqGrid, MAX_FREQUENCIES, MAX_GRID_LEN, SpectraError};

// --- direct sums, window, CLEAN, FFT, fast path (one engineer) ---
mod clean;
mod direct;
mod fft;
mod nufft;
pub use clean::{CleanComponent, CleanOptions, CleanResult, StopReason, clean};
pub use direct::{
    ComplexSpectrum, FAST_MIN_REL_TOL, SEED_EVERY, SumMethod, dirty_spectrum, spectral_window,
};
pub use fft::{DEFAULT_CADENCE_REL_TOL, FftOptions, PowerSpectrum, Taper, fft_power_spectrum};

// --- Lomb-Scargle and peaks (another engineer) ---
mod lomb_scargle;
mod peaks;
pub use lomb_scargle::{
    LombScargleOptions, LsMethod, LsNormalization, Periodogram, false_alarm_probability,
    fast_half_width, lomb_scargle,
};
pub use peaks::{
    Alias, AliasKind, MAX_SIDELOBES, Peak, PeakOptions, SIDELOBE_MIN_REL_POWER,
    SIDELOBE_POWER_FACTOR, annotate_false_alarm, exponential_false_alarm, find_peaks,
    find_peaks_with_noise, window_sidelobes,
};

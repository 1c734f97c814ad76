//! Spectra of time series: FFT power spectra of evenly sampled data, the dirty spectrum and the
//! spectral window of arbitrary sampling, CLEAN (Roberts, Lehar & Dreher 1987), the generalized
//! Lomb-Scargle periodogram, fast paths beside the direct sums, peaks, and the reports of a
//! spectrum's peaks and run ([`report`]).
//!
//! Frequencies are in cycles/day (`freq_cpd`), times in days.

// Tuning constants are private to the crate (documented where they are defined), except those
// the integration tests write their bounds in.
mod cache;
mod grid;
pub use grid::{FreqGrid, SpectraError};
pub(crate) use grid::{MAX_GRID_LEN, check_grid};

// --- direct sums, window, CLEAN, FFT, fast path ---
mod clean;
mod direct;
mod fft;
mod nufft;
mod phasor;
pub use clean::{CleanComponent, CleanOptions, CleanResult, StopReason, clean};
/// Public because the error bounds of the integration tests are written in it.
pub use direct::SEED_EVERY;
pub use direct::{SumMethod, dirty_spectrum, spectral_window};
pub use fft::{FftOptions, Taper, fft_power_spectrum};

// --- the one result type ---
mod spectrum;
pub use spectrum::{Spectrum, SpectrumKind};

// --- Lomb-Scargle and peaks ---
mod lomb_scargle;
mod peaks;
pub use lomb_scargle::{
    LombScargleOptions, LsMethod, LsNormalization, false_alarm_probability, lomb_scargle,
};
/// Public because `tests/spectra_peaks.rs` checks the sidelobe rule against it.
pub use peaks::SIDELOBE_MIN_REL_POWER;
pub use peaks::{
    Alias, AliasKind, Peak, PeakOptions, annotate_false_alarm, exponential_false_alarm, find_peaks,
    find_peaks_with_noise, window_sidelobes,
};

// --- what front ends write, and the one spectrum they ask for ---
pub mod report;
mod run;
pub use run::{SpectrumRequest, SpectrumRun, run_spectrum};

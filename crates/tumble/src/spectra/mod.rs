//! Spectra of time series: FFT power spectra of evenly sampled data, the dirty spectrum and the
//! spectral window of arbitrary sampling, CLEAN (Roberts, Lehar & Dreher 1987), the generalized
//! Lomb-Scargle periodogram, fast paths beside the direct sums, and peaks.
//!
//! Frequencies are in cycles/day (`freq_cpd`), times in days.

mod grid;
pub use grid::{FreqGrid, SpectraError};

// --- direct sums, window, CLEAN, FFT, fast path (one engineer) ---

// --- Lomb-Scargle and peaks (another engineer) ---

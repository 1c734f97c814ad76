//! The one result type of every spectrum: values on a uniform frequency grid, what they are, and
//! the time origin of their phases.
//!
//! The Fourier sums (the dirty spectrum and the window of Roberts et al. 1987) are complex,
//! `Spectrum<Complex64>`, because CLEAN needs their phases; the powers (the FFT power spectrum,
//! Lomb-Scargle) are real, `Spectrum<f64>`. A complex spectrum gives its power with
//! [`Spectrum::power`] (or [`Spectrum::to_power`], the same as a real spectrum), so that a caller
//! (the CLI, a binding) handles every method with one type.

use num_complex::Complex64;

use super::{FreqGrid, LsNormalization, Taper};

/// What a spectrum's values are.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum SpectrumKind {
    /// `D(nu) = (1/N) sum_r (y_r - mean) exp(-2 pi i nu (t_r - t_ref))`; power `|D|^2`, the
    /// amplitude of an isolated sinusoid `2 |D|` (mag).
    Dirty,
    /// `W(nu) = (1/N) sum_r exp(-2 pi i nu (t_r - t_ref))`; power `|W|^2`.
    Window,
    /// `|X_k / sum w|^2` of the real FFT of evenly sampled data (mean subtracted, tapered), `0..=`
    /// Nyquist: without taper `|D(f_k)|^2`.
    Fft {
        taper: Taper,
        /// Length of the (zero-padded) transform, `M`.
        transform_len: usize,
    },
    /// The generalised Lomb-Scargle power in its normalisation.
    LombScargle { normalization: LsNormalization },
}

/// Values on a uniform frequency grid: `values[k]` at `grid.freq_cpd(k)`.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Spectrum<V = f64> {
    pub grid: FreqGrid,
    pub values: Vec<V>,
    pub kind: SpectrumKind,
    /// Time origin of the phases (the first time of the series), days; a power does not depend
    /// on it.
    pub t_ref_days: f64,
}

impl Spectrum<Complex64> {
    /// `|v|^2` at every frequency.
    pub fn power(&self) -> Vec<f64> {
        self.values.iter().map(|v| v.norm_sqr()).collect()
    }

    /// `2 |v|`: for the dirty spectrum, the amplitude (mag) of an isolated sinusoid at that
    /// frequency.
    pub fn amplitude(&self) -> Vec<f64> {
        self.values.iter().map(|v| 2.0 * v.norm()).collect()
    }

    /// The power as a real spectrum of the same kind, grid and origin.
    pub fn to_power(&self) -> Spectrum<f64> {
        Spectrum {
            grid: self.grid,
            values: self.power(),
            kind: self.kind,
            t_ref_days: self.t_ref_days,
        }
    }
}

impl Spectrum<f64> {
    /// The power at every frequency (the values).
    pub fn power(&self) -> &[f64] {
        &self.values
    }

    /// For an FFT power spectrum, the amplitude (mag) of a sinusoid at each frequency: `2
    /// sqrt(power)`, `sqrt(power)` at 0 and at the Nyquist bin of an even transform (where the
    /// sinusoid and its mirror coincide). `None` for the other kinds: a Lomb-Scargle power is no
    /// amplitude, and a complex spectrum has [`Spectrum::amplitude`] of its own.
    pub fn amplitude(&self) -> Option<Vec<f64>> {
        let SpectrumKind::Fft { transform_len, .. } = self.kind else {
            return None;
        };
        let nyquist = transform_len.is_multiple_of(2).then_some(transform_len / 2);
        Some(
            self.values
                .iter()
                .enumerate()
                .map(|(k, p)| {
                    let one_sided = if k == 0 || Some(k) == nyquist {
                        1.0
                    } else {
                        2.0
                    };
                    one_sided * p.sqrt()
                })
                .collect(),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectra::{
        FftOptions, LombScargleOptions, SumMethod, dirty_spectrum, fft_power_spectrum, lomb_scargle,
    };
    use crate::timeseries::TimeSeries;
    use std::f64::consts::TAU;

    /// Rounding of an N-point FFT of O(1) values, relative: a few ulps times log2 N.
    const FFT_REL_TOL: f64 = 1e-13;

    fn cosine(n: usize, bin: usize, amp_mag: f64) -> TimeSeries {
        let t: Vec<f64> = (0..n).map(|j| j as f64 * 0.01).collect();
        let mag = (0..n)
            .map(|j| amp_mag * (TAU * (bin * j) as f64 / n as f64).cos())
            .collect();
        TimeSeries::new(t, mag, None).unwrap()
    }

    /// A cosine of amplitude a on an FFT bin has `|X_k| = N a / 2` (two-sided) except at the
    /// Nyquist bin of an even N, where `X = N a` and the one-sided factor is 1: either way the
    /// amplitude is a, and the last bin of an odd transform is an ordinary bin.
    #[test]
    fn fft_amplitude_is_the_cosine_amplitude_at_every_kind_of_bin() {
        let a = 0.3;
        for (n, bin) in [(16, 3), (16, 8), (15, 7), (15, 2)] {
            let ps = fft_power_spectrum(&cosine(n, bin, a), &FftOptions::default()).unwrap();
            assert_eq!(
                ps.kind,
                SpectrumKind::Fft {
                    taper: Taper::None,
                    transform_len: n
                }
            );
            let amp = ps.amplitude().unwrap();
            assert!(
                (amp[bin] - a).abs() < FFT_REL_TOL,
                "n {n} bin {bin}: {}",
                amp[bin]
            );
            let half_power = if 2 * bin == n { a * a } else { a * a / 4.0 };
            assert!((ps.power()[bin] - half_power).abs() < FFT_REL_TOL);
        }
    }

    #[test]
    fn complex_spectra_give_their_power_and_kind() {
        let s = cosine(40, 5, 0.2);
        let grid = FreqGrid::new(0.0, 1.0, 30).unwrap();
        let d = dirty_spectrum(&s, &grid, SumMethod::Direct).unwrap();
        assert_eq!(d.kind, SpectrumKind::Dirty);
        assert_eq!(d.t_ref_days, 0.0);
        let p = d.to_power();
        assert_eq!(p.values, d.power());
        assert_eq!((p.grid, p.kind), (d.grid, d.kind));
        for (amp, pow) in d.amplitude().iter().zip(p.power()) {
            assert!((amp - 2.0 * pow.sqrt()).abs() <= 4.0 * f64::EPSILON * amp.max(1.0));
        }
        // A real spectrum of another kind has no FFT amplitude.
        assert!(p.amplitude().is_none());
        let grid = FreqGrid::new(0.5, 0.5, 20).unwrap();
        let ls = lomb_scargle(&s, &grid, &LombScargleOptions::default()).unwrap();
        assert!(matches!(ls.kind, SpectrumKind::LombScargle { .. }));
        assert!(ls.amplitude().is_none());
    }
}

//! Power spectrum of evenly sampled data by real FFT (zero padding, optional Hann taper), normalised
//! like the dirty spectrum: without taper, `power = |D(f_k)|^2` on the FFT grid `f_k = k / (M dt)`.

use num_complex::Complex64;
use realfft::RealFftPlanner;

use super::{FreqGrid, SpectraError, Spectrum, SpectrumKind};
use crate::timeseries::TimeSeries;

/// Taper applied before the transform.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub enum Taper {
    #[default]
    None,
    /// `w_j = sin^2(pi j / (N - 1))`, zero at both ends.
    Hann,
}

/// Options of [`fft_power_spectrum`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FftOptions {
    /// Transform length over the number of points, >= 1.
    pub zero_pad_factor: usize,
    pub taper: Taper,
    /// Largest `|step - cadence| / cadence` accepted as even sampling.
    pub cadence_rel_tol: f64,
}

/// Times written with 8 decimals (as the benchmark data) at a 5-minute cadence jitter by up to
/// 1e-8 d / 3.5e-3 d ≈ 3e-6 of the step; 1e-5 accepts that, and the phase it ignores at the Nyquist
/// frequency, `pi * 1e-5`, is far below any spectral feature.
pub(crate) const DEFAULT_CADENCE_REL_TOL: f64 = 1e-5;

impl Default for FftOptions {
    fn default() -> Self {
        FftOptions {
            zero_pad_factor: 1,
            taper: Taper::None,
            cadence_rel_tol: DEFAULT_CADENCE_REL_TOL,
        }
    }
}

/// Smallest `2^a 3^b 5^c >= n` (sizes rustfft handles with its fastest butterflies): the length
/// of every oversampled NUFFT grid.
pub(crate) fn next_fast_len(n: usize) -> usize {
    let mut m = n.max(1);
    loop {
        let mut r = m;
        for p in [2, 3, 5] {
            while r.is_multiple_of(p) {
                r /= p;
            }
        }
        if r == 1 {
            return m;
        }
        m += 1;
    }
}

/// The complex FFT plan of `len` points in `direction`, cached for the process (planning costs
/// as much as a transform of the benchmark sizes). Each plan comes from a fresh planner: a shared
/// rustfft planner reuses the inner transforms it already holds, so the plan of a length, and the
/// last bits of its output, depended on what the process had planned before (found by
/// `analyze-many`, whose rows changed with the objects analysed before them).
pub(crate) fn fft_plan(
    len: usize,
    direction: rustfft::FftDirection,
) -> std::sync::Arc<dyn rustfft::Fft<f64>> {
    static PLANS: super::cache::RecentCache<
        (usize, rustfft::FftDirection),
        std::sync::Arc<dyn rustfft::Fft<f64>>,
    > = super::cache::RecentCache::new(FFT_PLAN_CACHE);
    PLANS.get_or_make((len, direction), || {
        rustfft::FftPlanner::new().plan_fft(len, direction)
    })
}

/// FFT plans kept, most recent first.
const FFT_PLAN_CACHE: usize = 64;

/// The FFT power spectrum of an evenly sampled series (mean subtracted), `0..=` Nyquist:
/// `|X_k / sum w|^2` ([`SpectrumKind::Fft`]; [`Spectrum::amplitude`] gives the amplitudes).
pub fn fft_power_spectrum(
    series: &TimeSeries,
    opts: &FftOptions,
) -> Result<Spectrum<f64>, SpectraError> {
    if opts.zero_pad_factor == 0 {
        return Err(SpectraError::InvalidParameter {
            name: "zero_pad_factor",
            value: 0.0,
            reason: "must be at least 1",
        });
    }
    if !(opts.cadence_rel_tol.is_finite()
        && opts.cadence_rel_tol >= 0.0
        && opts.cadence_rel_tol < 0.5)
    {
        return Err(SpectraError::InvalidParameter {
            name: "cadence_rel_tol",
            value: opts.cadence_rel_tol,
            reason: "must be in [0, 0.5)",
        });
    }
    // The Hann taper vanishes at both ends, so it needs an interior point.
    let minimum = if opts.taper == Taper::Hann { 3 } else { 2 };
    series.require("the FFT power spectrum", minimum)?;
    let t = series.t_days();
    let n = t.len();
    // The median step names the offending step of a gapped series (the mean would blame the first);
    // once every step is within tolerance of it, the mean step is the grid's cadence.
    let mut steps: Vec<f64> = t.windows(2).map(|s| s[1] - s[0]).collect();
    let (_, &mut median_days, _) = steps.select_nth_unstable_by(n / 2 - 1, f64::total_cmp);
    let cadence_days = median_days;
    for (i, s) in t.windows(2).enumerate() {
        let step_days = s[1] - s[0];
        if (step_days - cadence_days).abs() > opts.cadence_rel_tol * cadence_days {
            return Err(SpectraError::UnevenSampling {
                index: i + 1,
                step_days,
                cadence_days,
                tolerance: opts.cadence_rel_tol,
            });
        }
    }
    let len = n
        .checked_mul(opts.zero_pad_factor)
        .ok_or(SpectraError::InvalidParameter {
            name: "zero_pad_factor",
            value: opts.zero_pad_factor as f64,
            reason: "the padded length overflows",
        })?;
    // A transform longer than the largest grid is a mistake in the factor, not a request: refused
    // here rather than failing to allocate (which aborts the process).
    if len > super::MAX_GRID_LEN {
        return Err(SpectraError::InvalidParameter {
            name: "zero_pad_factor",
            value: opts.zero_pad_factor as f64,
            reason: "the padded transform would exceed 2^28 points",
        });
    }
    let mean = series.mag().iter().sum::<f64>() / n as f64;
    let taper = |j: usize| match opts.taper {
        Taper::None => 1.0,
        Taper::Hann => {
            let s = (std::f64::consts::PI * j as f64 / (n - 1) as f64).sin();
            s * s
        }
    };
    let mut input = vec![0.0; len];
    let mut wsum = 0.0;
    for (j, (x, m)) in input.iter_mut().zip(series.mag()).enumerate() {
        let w = taper(j);
        wsum += w;
        *x = w * (m - mean);
    }
    let fft = RealFftPlanner::<f64>::new().plan_fft_forward(len);
    let mut spectrum = vec![Complex64::ZERO; len / 2 + 1];
    fft.process(&mut input, &mut spectrum)
        .expect("buffer lengths come from the plan");
    let power = spectrum
        .iter()
        .map(|x| x.norm_sqr() / (wsum * wsum))
        .collect();
    let mean_step_days = series.span_days() / (n - 1) as f64;
    Ok(Spectrum {
        grid: FreqGrid::new(0.0, 1.0 / (len as f64 * mean_step_days), len / 2 + 1)?,
        values: power,
        kind: SpectrumKind::Fft {
            taper: opts.taper,
            transform_len: len,
        },
        t_ref_days: t[0],
    })
}
#[cfg(test)]
mod tests {
    use super::{fft_plan, next_fast_len};
    use num_complex::Complex64;
    use rustfft::FftDirection;

    /// Every transform length the NUFFT can ask for (up to 4096), planned after all the others:
    /// its output must be bit for bit that of a plan from a fresh planner. A shared planner failed
    /// this (its plans reuse the inner transforms it already holds).
    #[test]
    fn fft_plans_do_not_depend_on_what_was_planned_before() {
        let mut lens: Vec<usize> = (8..=4096).map(next_fast_len).collect();
        lens.dedup();
        for &len in lens.iter().rev() {
            fft_plan(len, FftDirection::Inverse);
        }
        for &len in &lens {
            let input: Vec<Complex64> = (0..len)
                .map(|k| Complex64::new((k as f64 * 0.37).sin(), (k as f64 * 1.3).cos()))
                .collect();
            let mut a = input.clone();
            fft_plan(len, FftDirection::Inverse).process(&mut a);
            let mut b = input;
            rustfft::FftPlanner::new()
                .plan_fft(len, FftDirection::Inverse)
                .process(&mut b);
            assert!(
                a.iter()
                    .zip(&b)
                    .all(|(x, y)| x.re.to_bits() == y.re.to_bits()
                        && x.im.to_bits() == y.im.to_bits()),
                "length {len}"
            );
        }
    }
}

//! Direct sums, fast path and FFT against exact references: the naive `sin_cos` sum (the reference,
//! checked first against a closed form), the analytic window of nightly sampling, and typed errors.

use num_complex::Complex64;
use rand::{RngExt, SeedableRng};
use rand_distr::StandardNormal;
use rand_pcg::Pcg64Mcg;
use std::f64::consts::{PI, TAU};
use tumble::spectra::{
    FftOptions, FreqGrid, SEED_EVERY, SpectraError, SumMethod, Taper, dirty_spectrum,
    fft_power_spectrum, spectral_window,
};
use tumble::timeseries::{TimeSeries, TimeSeriesError};

const EPS: f64 = f64::EPSILON;

/// The reference: one `sin_cos` per term, times from the first one, mean subtracted.
fn naive(series: &TimeSeries, grid: &FreqGrid, window: bool) -> Vec<Complex64> {
    let t0 = series.t_days()[0];
    let n = series.len() as f64;
    let mean = series.mag().iter().sum::<f64>() / n;
    (0..grid.n())
        .map(|k| {
            let f = grid.freq_cpd(k);
            series
                .t_days()
                .iter()
                .zip(series.mag())
                .map(|(t, m)| {
                    let q = if window { 1.0 / n } else { (m - mean) / n };
                    let (s, c) = (TAU * f * (t - t0)).sin_cos();
                    Complex64::new(q * c, -q * s)
                })
                .sum()
        })
        .collect()
}

/// Worst-case error of either sum per unit of `sum |q_r|`: the argument `2 pi nu tau` is rounded
/// (product, times 2 pi, and `f0 + k df` itself: ~4 eps |nu tau| turns, for each of the two sums),
/// and the recurrence adds <= 2 eps per step over a block of `SEED_EVERY` steps (complex multiply by a
/// unit step rounded to 1 ulp: 2 eps, doubled for margin).
fn sum_error_bound(fmax_cpd: f64, span_days: f64) -> f64 {
    EPS * (2.0 * TAU * 4.0 * fmax_cpd * span_days + 4.0 * SEED_EVERY as f64)
}

fn max_abs_diff(a: &[Complex64], b: &[Complex64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).norm())
        .fold(0.0, f64::max)
}

fn max_abs(a: &[Complex64]) -> f64 {
    a.iter().map(|x| x.norm()).fold(0.0, f64::max)
}

/// Random times in [t0, t0 + span], Gaussian magnitudes.
fn random_series(seed: u64, n: usize, t0: f64, span: f64) -> TimeSeries {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let mut t: Vec<f64> = (0..n).map(|_| t0 + span * rng.random::<f64>()).collect();
    t[0] = t0;
    t[1] = t0 + span;
    let mag = (0..n)
        .map(|_| rng.sample::<f64, _>(StandardNormal))
        .collect();
    TimeSeries::new(t, mag, None).unwrap()
}

/// `(1/K) sum_{k<K} exp(-2 pi i nu k h)` in closed form, with the argument reduced exactly near the
/// poles so the ratio keeps full relative accuracy.
fn dirichlet(nu: f64, k: usize, h: f64) -> Complex64 {
    let x = nu * h;
    let m = x.round();
    let xr = x - m;
    let sign = if (m as i64 * (k as i64 - 1)).rem_euclid(2) == 0 {
        1.0
    } else {
        -1.0
    };
    let ratio = if xr == 0.0 {
        sign
    } else {
        sign * (PI * xr * k as f64).sin() / (k as f64 * (PI * xr).sin())
    };
    let y = x * (k as f64 - 1.0);
    let (s, c) = (PI * (y - 2.0 * (y / 2.0).round())).sin_cos();
    Complex64::new(c, -s) * ratio
}

/// The reference itself against a closed form: the window of evenly sampled times.
#[test]
fn naive_reference_matches_the_dirichlet_kernel() {
    let (k, h) = (500, 0.013);
    let t: Vec<f64> = (0..k).map(|j| j as f64 * h).collect();
    let s = TimeSeries::new(t, vec![0.0; k], None).unwrap();
    let grid = FreqGrid::new(-30.0, 0.0137, 4380).unwrap();
    let w = naive(&s, &grid, true);
    let exact: Vec<Complex64> = grid
        .freqs_cpd()
        .iter()
        .map(|&f| dirichlet(f, k, h))
        .collect();
    let err = max_abs_diff(&w, &exact);
    // Each term's phase is good to ~4 eps |nu t| turns; the closed form to a few eps of that.
    let tol = sum_error_bound(30.0, s.span_days());
    eprintln!("naive vs Dirichlet: {err:.2e} (bound {tol:.2e})");
    assert!(err <= tol);
}

#[test]
fn direct_sum_matches_naive_sum() {
    for (seed, n, t0, span, f0, df, nf) in [
        (1, 300, 0.0, 30.0, 0.01, 0.1 / 30.0, 1500),
        (2, 257, 2_451_545.25, 7.5, 0.0, 0.0133, 1300), // JD-sized times
        (3, 64, 10.0, 100.0, -5.0, 0.001, 10_001),      // symmetric grid: mirrored reuse
        (4, 123, 0.0, 12.0, -3.3, 0.0217, 700),         // negative part off the positive grid
        (5, 9, 0.0, 1.0, 2.0, 0.5, 3),                  // fewer points than a lane row
    ] {
        let s = random_series(seed, n, t0, span);
        let grid = FreqGrid::new(f0, df, nf).unwrap();
        let fmax = grid.f0_cpd().abs().max(grid.fmax_cpd().abs());
        let l1: f64 = {
            let mean = s.mag().iter().sum::<f64>() / n as f64;
            s.mag().iter().map(|m| (m - mean).abs()).sum::<f64>() / n as f64
        };
        for window in [false, true] {
            let got = if window {
                spectral_window(&s, &grid, SumMethod::Direct).unwrap()
            } else {
                dirty_spectrum(&s, &grid, SumMethod::Direct).unwrap()
            };
            assert_eq!(got.t_ref_days, t0);
            let want = naive(&s, &grid, window);
            let err = max_abs_diff(&got.values, &want);
            let tol = (if window { 1.0 } else { l1 }) * sum_error_bound(fmax, span);
            eprintln!(
                "seed {seed} window {window}: |direct - naive| = {err:.2e} (bound {tol:.2e})"
            );
            assert!(err <= tol, "seed {seed}: {err:e} > {tol:e}");
        }
    }
}

/// A pure sine sampled K nights x J slots (8 h per night, no losses): the dirty spectrum is the
/// analytic window (a product of two Dirichlet kernels, with its +-1 c/d aliases) shifted to +-nu0,
/// minus the window at zero times the sample mean (the mean is subtracted before the transform).
#[test]
fn dirty_spectrum_of_a_sine_is_the_shifted_analytic_window() {
    let (nights, slots, cadence) = (20usize, 96usize, 5.0 / 1440.0);
    let (amp, nu0, phi) = (0.2, 3.37, 0.8);
    let t: Vec<f64> = (0..nights)
        .flat_map(|k| (0..slots).map(move |j| k as f64 + j as f64 * cadence))
        .collect();
    let mag = t
        .iter()
        .map(|t| amp * (TAU * nu0 * t + phi).cos())
        .collect();
    let s = TimeSeries::new(t, mag, None).unwrap();
    let w_an = |nu: f64| dirichlet(nu, nights, 1.0) * dirichlet(nu, slots, cadence);
    let e = Complex64::from_polar(0.5 * amp, phi);
    // (1/N) sum A cos(2 pi nu0 t + phi) = Re(A e^{i phi} W*(nu0)).
    let mean = amp * (Complex64::from_polar(1.0, phi) * w_an(nu0).conj()).re;
    let fmax = 10.0;
    let grid = FreqGrid::from_range(-fmax, fmax, 0.1 / s.span_days()).unwrap();
    let want: Vec<Complex64> = grid
        .freqs_cpd()
        .iter()
        .map(|&f| e * w_an(f - nu0) + e.conj() * w_an(f + nu0) - mean * w_an(f))
        .collect();
    // The direct-sum bound (sum|q| <= amp + |mean|) plus the same argument rounding in the closed form
    // (hence the factor 2).
    let tol = 2.0 * (amp + mean.abs()) * sum_error_bound(fmax + nu0, s.span_days());
    let direct = dirty_spectrum(&s, &grid, SumMethod::Direct).unwrap();
    let err = max_abs_diff(&direct.values, &want);
    eprintln!(
        "sine vs analytic window: {err:.2e} (bound {tol:.2e}); max |D| {:.3}",
        max_abs(&want)
    );
    assert!(err <= tol);
    // Both signs: the peaks sit at +-nu0 with height A/2 and daily aliases at +-(nu0 +- 1).
    let at = |f: f64| direct.values[((f - grid.f0_cpd()) / grid.df_cpd()).round() as usize].norm();
    assert!((at(nu0) - 0.5 * amp).abs() < 0.01 && (at(-nu0) - 0.5 * amp).abs() < 0.01);
    assert!(at(nu0 + 1.0) > 0.5 * at(nu0) && at(-nu0 - 1.0) > 0.5 * at(nu0));
    // The fast path on the same case, to its tolerance.
    let fast = dirty_spectrum(&s, &grid, SumMethod::Fast { rel_tol: 1e-9 }).unwrap();
    let err = max_abs_diff(&fast.values, &want);
    eprintln!(
        "fast (1e-9) vs analytic: {:.2e} of max",
        err / max_abs(&want)
    );
    assert!(err <= 1e-9 * max_abs(&want));
}

#[test]
fn fast_path_matches_direct_sum_on_random_data() {
    let mut worst = 0.0f64;
    for (seed, n, span, f0, nf) in [
        (11, 3000, 50.0, 0.01, 10_000),
        (12, 1000, 7.0, -20.0, 2801), // both signs, odd length
        (13, 500, 200.0, 0.0, 40_000),
        (14, 40, 3.0, 5.0, 2),
        (15, 700, 30.0, 100.0, 1), // a single, high frequency
    ] {
        let s = random_series(seed, n, 0.0, span);
        let grid = FreqGrid::new(f0, 0.1 / span, nf).unwrap();
        for window in [false, true] {
            let direct = if window {
                spectral_window(&s, &grid, SumMethod::Direct).unwrap()
            } else {
                dirty_spectrum(&s, &grid, SumMethod::Direct).unwrap()
            };
            let scale = max_abs(&direct.values);
            for rel_tol in [1e-4, 1e-6, 1e-9, 1e-11] {
                let m = SumMethod::Fast { rel_tol };
                let fast = if window {
                    spectral_window(&s, &grid, m).unwrap()
                } else {
                    dirty_spectrum(&s, &grid, m).unwrap()
                };
                let rel = max_abs_diff(&fast.values, &direct.values) / scale;
                eprintln!(
                    "seed {seed} window {window} rel_tol {rel_tol:.0e}: error {rel:.2e} of max"
                );
                assert!(rel <= rel_tol, "seed {seed}: {rel:e} > {rel_tol:e}");
                if rel_tol == 1e-6 {
                    worst = worst.max(rel);
                }
            }
        }
    }
    eprintln!("worst fast-path error at rel_tol 1e-6: {worst:.2e}");
}

/// Evenly sampled data: the FFT spectrum is the dirty spectrum on the FFT grid.
#[test]
fn fft_power_matches_direct_sum_on_even_sampling() {
    for (n, pad) in [(1000usize, 1usize), (999, 3), (257, 2)] {
        let dt = 0.01;
        let mut rng = Pcg64Mcg::seed_from_u64(n as u64);
        let t: Vec<f64> = (0..n).map(|j| 3.0 + j as f64 * dt).collect();
        let mag = t
            .iter()
            .map(|t| {
                0.3 * (TAU * 7.3 * t).cos()
                    + 0.1 * (TAU * 21.1 * t + 1.0).sin()
                    + 0.05 * rng.random::<f64>()
            })
            .collect();
        let s = TimeSeries::new(t, mag, None).unwrap();
        let opts = FftOptions {
            zero_pad_factor: pad,
            ..FftOptions::default()
        };
        let ps = fft_power_spectrum(&s, &opts).unwrap();
        assert_eq!(ps.grid.n(), n * pad / 2 + 1);
        let d = dirty_spectrum(&s, &ps.grid, SumMethod::Direct).unwrap();
        let dp = d.power();
        let scale = dp.iter().cloned().fold(0.0, f64::max);
        let err = ps
            .values
            .iter()
            .zip(&dp)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        // |D|^2 error <= 2 |D| dD: the direct-sum bound (sum|q| <= 0.5) plus FFT rounding (~eps log2 M
        // per unit of sum|q|, far below it).
        let tol = 2.0 * scale.sqrt() * 0.5 * sum_error_bound(ps.grid.fmax_cpd(), s.span_days());
        eprintln!(
            "fft n {n} pad {pad}: |P_fft - P_direct| {err:.2e} (bound {tol:.2e}, max P {scale:.2e})"
        );
        assert!(err <= tol);
    }
}

#[test]
fn fft_amplitude_of_a_sine_on_a_bin() {
    let (n, dt) = (2000usize, 0.005);
    let f_bin = 123.0 / (n as f64 * dt);
    let t: Vec<f64> = (0..n).map(|j| j as f64 * dt).collect();
    let mag = t
        .iter()
        .map(|t| 0.25 * (TAU * f_bin * t + 0.3).cos())
        .collect();
    let s = TimeSeries::new(t, mag, None).unwrap();
    let plain = fft_power_spectrum(&s, &FftOptions::default())
        .unwrap()
        .amplitude()
        .unwrap();
    // On a bin the rectangular window has no leakage: exact to rounding.
    assert!((plain[123] - 0.25).abs() < 1e-12, "{}", plain[123]);
    let hann = fft_power_spectrum(
        &s,
        &FftOptions {
            taper: Taper::Hann,
            ..FftOptions::default()
        },
    )
    .unwrap()
    .amplitude()
    .unwrap();
    // Hann (symmetric, over N-1 steps) is off-bin by 1/(N-1) of a bin: the coherent-gain normalisation
    // is right to O(1/N).
    assert!(
        (hann[123] - 0.25).abs() < 0.25 * 5.0 / n as f64,
        "{}",
        hann[123]
    );
}

#[test]
fn bad_input_is_rejected_with_typed_errors() {
    let mut t: Vec<f64> = (0..100).map(|j| j as f64 * 0.01).collect();
    t.remove(40);
    let s = TimeSeries::new(t, vec![0.1; 99], None).unwrap();
    match fft_power_spectrum(&s, &FftOptions::default()) {
        Err(SpectraError::UnevenSampling {
            index, step_days, ..
        }) => {
            assert_eq!(index, 40);
            assert!((step_days - 0.02).abs() < 1e-12);
        }
        other => panic!("expected UnevenSampling, got {other:?}"),
    }
    let even = TimeSeries::new(vec![0.0, 1.0, 2.0], vec![0.0, 1.0, 0.0], None).unwrap();
    let bad = FftOptions {
        zero_pad_factor: 0,
        ..FftOptions::default()
    };
    assert!(matches!(
        fft_power_spectrum(&even, &bad),
        Err(SpectraError::InvalidParameter {
            name: "zero_pad_factor",
            ..
        })
    ));
    let bad = FftOptions {
        cadence_rel_tol: f64::NAN,
        ..FftOptions::default()
    };
    assert!(matches!(
        fft_power_spectrum(&even, &bad),
        Err(SpectraError::InvalidParameter {
            name: "cadence_rel_tol",
            ..
        })
    ));
    let grid = FreqGrid::new(0.0, 0.1, 10).unwrap();
    for rel_tol in [0.0, -1e-6, 1.0, f64::NAN] {
        assert!(matches!(
            dirty_spectrum(&even, &grid, SumMethod::Fast { rel_tol }),
            Err(SpectraError::InvalidParameter {
                name: "rel_tol",
                ..
            })
        ));
    }
    let one = TimeSeries::new(vec![1.0], vec![0.0], None).unwrap();
    assert!(matches!(
        dirty_spectrum(&one, &grid, SumMethod::Direct),
        Err(SpectraError::Series(TimeSeriesError::TooShort { .. }))
    ));
    let same = TimeSeries::new(vec![1.0, 1.0], vec![0.0, 1.0], None).unwrap();
    assert!(matches!(
        spectral_window(&same, &grid, SumMethod::Direct),
        Err(SpectraError::Series(TimeSeriesError::ZeroSpan { .. }))
    ));
    let huge = FreqGrid::new(0.0, 1e-9, 1 << 30).unwrap();
    assert!(matches!(
        dirty_spectrum(&even, &huge, SumMethod::Direct),
        Err(SpectraError::InvalidGrid { .. })
    ));
}

/// The ideal benchmark set (5-min cadence, times with 8 decimals) passes the default cadence check.
#[test]
fn benchmark_ideal_set_is_even_at_the_default_tolerance() {
    let (t, m, _) = tumble::benchmark::points(tumble::benchmark::BenchmarkSet::Ideal);
    let s = TimeSeries::new(t, m, None).unwrap();
    let ps = fft_power_spectrum(&s, &FftOptions::default()).unwrap();
    // The strongest term of the answer key, 0.30 mag at 11.696 c/d.
    let k = ps
        .values
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .unwrap()
        .0;
    assert!((ps.grid.freq_cpd(k) - 11.696).abs() < ps.grid.df_cpd());
}

/// The window of even sampling between its aliases is ~1/N, far below `||q||_2 = 1/sqrt N`: the fast
/// path must widen its kernel (or fall back) to keep its bound relative to the small values.
#[test]
fn fast_path_keeps_its_bound_on_a_band_of_small_values() {
    let n = 4000;
    let t: Vec<f64> = (0..n).map(|j| j as f64 * 0.01).collect();
    let s = TimeSeries::new(t, vec![0.0; n], None).unwrap();
    let grid = FreqGrid::new(37.3, 0.1 / s.span_days(), 200).unwrap();
    let direct = spectral_window(&s, &grid, SumMethod::Direct).unwrap();
    let scale = max_abs(&direct.values);
    assert!(
        scale < 10.0 / n as f64,
        "the band holds only small values: {scale:e}"
    );
    for rel_tol in [1e-6, 1e-9] {
        let fast = spectral_window(&s, &grid, SumMethod::Fast { rel_tol }).unwrap();
        let rel = max_abs_diff(&fast.values, &direct.values) / scale;
        eprintln!("small band, rel_tol {rel_tol:.0e}: error {rel:.2e} of max {scale:.2e}");
        assert!(rel <= rel_tol);
    }
}

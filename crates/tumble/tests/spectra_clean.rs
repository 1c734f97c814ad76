//! CLEAN (Roberts, Lehar & Dreher 1987): exact recovery of a noiseless sine, recovery of a
//! multi-sine signal with nightly gaps and noise (and removal of its daily aliases), stopping rules,
//! progress, option errors, and the benchmark data's answer key.

use rand::{RngExt, SeedableRng};
use rand_distr::StandardNormal;
use rand_pcg::Pcg64Mcg;
use std::f64::consts::TAU;
use std::sync::atomic::{AtomicU64, Ordering};
use tumble::progress::{NoProgress, Progress};
use tumble::spectra::{CleanOptions, CleanResult, SpectraError, StopReason, SumMethod, clean};
use tumble::timeseries::TimeSeries;

/// Half width at half maximum of a Gaussian over its sigma.
const HWHM_OVER_SIGMA: f64 = 1.177_410_023;

/// `nights` nights of `hours` hours at `cadence_min`, a fraction `drop` lost at random, Gaussian
/// noise `sigma`: the observing conditions that make the dirty spectrum dirty.
fn nightly(
    seed: u64,
    nights: usize,
    hours: f64,
    cadence_min: f64,
    drop: f64,
    sigma: f64,
    terms: &[(f64, f64, f64)],
) -> TimeSeries {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let slots = (hours * 60.0 / cadence_min).round() as usize;
    let (mut t, mut m) = (Vec::new(), Vec::new());
    for k in 0..nights {
        for j in 0..slots {
            let tj = k as f64 + j as f64 * cadence_min / 1440.0;
            if rng.random::<f64>() < drop {
                continue;
            }
            let signal: f64 = terms
                .iter()
                .map(|&(f, a, p)| a * (TAU * f * tj + p).cos())
                .sum();
            t.push(tj);
            m.push(signal + sigma * rng.sample::<f64, _>(StandardNormal));
        }
    }
    TimeSeries::new(t, m, None).unwrap()
}

/// Largest power within `half_width` of `f`.
fn max_power_near(r: &CleanResult, power: &[f64], f: f64, half_width: f64) -> f64 {
    (0..r.grid.n())
        .filter(|&k| (r.grid.freq_cpd(k) - f).abs() <= half_width)
        .map(|k| power[k])
        .fold(0.0, f64::max)
}

#[test]
fn noiseless_sine_on_a_bin_is_recovered_exactly() {
    // On a grid bin the first subtraction is exact, so the residual falls by (1 - gain) per
    // iteration; 80 iterations at gain 0.5 leave 2^-80 of it (then rounding).
    let s0 = nightly(1, 10, 8.0, 10.0, 0.0, 0.0, &[]);
    let df = 0.1 / s0.span_days();
    let f = 300.0 * df;
    let (amp, phase) = (0.17, 2.2);
    let s = nightly(1, 10, 8.0, 10.0, 0.0, 0.0, &[(f, amp, phase)]);
    let opts = CleanOptions {
        fmax_cpd: 8.0,
        df_cpd: Some(df),
        max_iterations: 80,
        ..CleanOptions::default()
    };
    let r = clean(&s, &opts, &NoProgress).unwrap();
    let c = r.components[0];
    eprintln!("sine on bin: {c:?}, beam sigma {:.4} c/d", r.beam_sigma_cpd);
    assert!((c.freq_cpd - f).abs() < 1e-12);
    // Mean subtraction leaves -mean W(nu), cleaned as a (small) zero-frequency component; its
    // window tails bias the line by ~|mean| |W(f)|, which the exactness bound must allow:
    // |mean| <= amp |W(f)| ~ amp/(f T) by the Dirichlet kernel, so the bias is <~ amp/(f T)^2.
    let tol = 1e-9_f64.max(amp / (f * s.span_days()).powi(2));
    assert!(
        (c.amplitude_mag - amp).abs() < tol,
        "{} vs {amp}",
        c.amplitude_mag
    );
    assert!(
        (c.phase_rad - phase).abs() < tol / amp,
        "{} vs {phase}",
        c.phase_rad
    );
    let k = (f / df).round() as usize;
    let res_max = r.residual_power.iter().cloned().fold(0.0, f64::max);
    assert!(res_max < 1e-20, "residual power {res_max:e}");
    // Restored peak: the component (beam peak 1) plus a negligible residual.
    assert!((r.clean_power[k].sqrt() - 0.5 * amp).abs() < tol);
    assert_eq!(r.stop_reason, StopReason::IterationLimit);
}

#[test]
fn multi_sine_with_nightly_gaps_is_recovered_and_aliases_removed() {
    let terms = [
        (3.17, 0.25, 0.4),
        (5.48, 0.15, 2.0),
        (7.91, 0.10, 4.1),
        (11.30, 0.06, 5.5),
    ];
    let sigma = 0.02;
    let s = nightly(20240101, 20, 8.0, 5.0, 0.2, sigma, &terms);
    let t_span = s.span_days();
    let res = 1.0 / t_span;
    let opts = CleanOptions {
        fmax_cpd: 15.0,
        ..CleanOptions::default()
    };
    let r = clean(&s, &opts, &NoProgress).unwrap();
    let merged = r.merged_components(HWHM_OVER_SIGMA * r.beam_sigma_cpd);
    eprintln!(
        "N {} T {t_span:.2} d, beam sigma {:.4} c/d = {:.3}/T, {} iterations, {} bins",
        s.len(),
        r.beam_sigma_cpd,
        r.beam_sigma_cpd * t_span,
        r.iterations,
        r.components.len()
    );
    for &(f, a, _) in &terms {
        let c = merged
            .iter()
            .filter(|c| (c.freq_cpd - f).abs() < 0.5 * res)
            .max_by(|x, y| x.amplitude_mag.total_cmp(&y.amplitude_mag))
            .expect("a component near every injected frequency");
        let (df_res, da) = ((c.freq_cpd - f) / res, (c.amplitude_mag - a) / a);
        eprintln!(
            "f {f}: found {:.5} c/d ({df_res:+.4} /T), amplitude {:.4} ({da:+.4})",
            c.freq_cpd, c.amplitude_mag
        );
        assert!(df_res.abs() <= 0.1 && da.abs() <= 0.1);
    }
    // The injected lines are the four strongest merged components.
    for c in &merged[..4] {
        assert!(
            terms
                .iter()
                .any(|&(f, _, _)| (c.freq_cpd - f).abs() < 0.1 * res)
        );
    }
    // Daily aliases: the dirty spectrum shows them at a large fraction of the line, the clean one does
    // not. The noise floor of |D|^2 is ~sigma^2/N; we ask for the alias to fall under 3% of the
    // line power in the clean spectrum and by 20x from the dirty one.
    for &(f, _, _) in &terms {
        let line_dirty = max_power_near(&r, &r.dirty_power, f, 0.5 * res);
        for alias in [f - 1.0, f + 1.0] {
            let dirty = max_power_near(&r, &r.dirty_power, alias, 0.5 * res);
            let cleaned = max_power_near(&r, &r.clean_power, alias, 0.5 * res);
            eprintln!(
                "alias {alias:.2} of {f}: dirty {:.3} of line, clean {:.2e} of line (suppression {:.0}x)",
                dirty / line_dirty,
                cleaned / line_dirty,
                dirty / cleaned
            );
            assert!(
                dirty > 0.3 * line_dirty,
                "the dirty spectrum shows the alias"
            );
            assert!(cleaned < 0.03 * line_dirty && cleaned < dirty / 20.0);
        }
    }
}

#[derive(Default)]
struct Count {
    total: AtomicU64,
    done: AtomicU64,
}
impl Progress for Count {
    fn start(&self, total: u64) {
        self.total.store(total, Ordering::Relaxed);
    }
    fn advance(&self, done: u64) {
        self.done.fetch_add(done, Ordering::Relaxed);
    }
}

#[test]
fn noise_threshold_stops_and_progress_completes() {
    let sigma = 0.02;
    let s = nightly(7, 15, 8.0, 5.0, 0.3, sigma, &[(4.2, 0.1, 1.0)]);
    // Pure-noise amplitude 2|D| ~ 2 sigma / sqrt(N) per bin; 5x that is above the noise maxima.
    let threshold = 5.0 * 2.0 * sigma / (s.len() as f64).sqrt();
    let opts = CleanOptions {
        fmax_cpd: 10.0,
        noise_threshold: Some(threshold),
        ..CleanOptions::default()
    };
    let count = Count::default();
    let r = clean(&s, &opts, &count).unwrap();
    eprintln!(
        "threshold {threshold:.4}: stopped after {} iterations ({:?})",
        r.iterations, r.stop_reason
    );
    assert_eq!(r.stop_reason, StopReason::NoiseThreshold);
    // A lone line of amplitude A falls below the threshold after ~log2(A/threshold) halvings.
    let expected = (0.1 / threshold).log2().ceil() as usize;
    assert!(
        r.iterations.abs_diff(expected) <= 2,
        "{} vs ~{expected}",
        r.iterations
    );
    assert!(r.residual_power.iter().all(|&p| 2.0 * p.sqrt() < threshold));
    assert!((r.components[0].freq_cpd - 4.2).abs() < 0.1 / s.span_days());
    assert_eq!(
        count.total.load(Ordering::Relaxed),
        count.done.load(Ordering::Relaxed)
    );
    // Fast sums give the same CLEAN to their accuracy.
    let fast = clean(
        &s,
        &CleanOptions {
            method: SumMethod::Fast { rel_tol: 1e-10 },
            ..opts
        },
        &NoProgress,
    )
    .unwrap();
    assert_eq!(fast.iterations, r.iterations);
    assert!((fast.components[0].amplitude_mag - r.components[0].amplitude_mag).abs() < 1e-8);
}

#[test]
fn bad_options_are_typed_errors() {
    let s = nightly(3, 3, 8.0, 10.0, 0.0, 0.01, &[(2.0, 0.1, 0.0)]);
    let base = CleanOptions {
        fmax_cpd: 5.0,
        ..CleanOptions::default()
    };
    let cases: [(CleanOptions, &str); 8] = [
        (CleanOptions { gain: 0.0, ..base }, "gain"),
        (CleanOptions { gain: 1.5, ..base }, "gain"),
        (
            CleanOptions {
                gain: f64::NAN,
                ..base
            },
            "gain",
        ),
        (
            CleanOptions {
                fmax_cpd: -1.0,
                ..base
            },
            "fmax_cpd",
        ),
        (
            CleanOptions {
                oversampling: 0.0,
                ..base
            },
            "oversampling",
        ),
        (
            CleanOptions {
                df_cpd: Some(-0.1),
                ..base
            },
            "df_cpd",
        ),
        (
            CleanOptions {
                noise_threshold: Some(f64::INFINITY),
                ..base
            },
            "noise_threshold",
        ),
        (
            CleanOptions {
                method: SumMethod::Fast { rel_tol: 2.0 },
                ..base
            },
            "rel_tol",
        ),
    ];
    for (opts, want) in cases {
        match clean(&s, &opts, &NoProgress) {
            Err(SpectraError::InvalidParameter { name, .. }) => assert_eq!(name, want),
            other => panic!("{want}: expected InvalidParameter, got {other:?}"),
        }
    }
    // A grid too coarse to see the window's main lobe.
    let coarse = CleanOptions {
        df_cpd: Some(2.0),
        ..base
    };
    assert!(matches!(
        clean(&s, &coarse, &NoProgress),
        Err(SpectraError::InvalidParameter { name: "df_cpd", .. })
    ));
    let huge = CleanOptions {
        df_cpd: Some(1e-9),
        ..base
    };
    assert!(matches!(
        clean(&s, &huge, &NoProgress),
        Err(SpectraError::InvalidGrid { .. })
    ));
}

/// The answer key of [`tumble::benchmark::ANSWER_KEY`]: frequencies (c/d) and amplitudes (mag).
fn key() -> [(f64, f64); 8] {
    tumble::benchmark::ANSWER_KEY.map(|k| (k.freq_cpd, k.amplitude_mag))
}

/// The answer-key term nearest `freq_cpd`: its index, frequency and amplitude.
fn nearest_key(freq_cpd: f64) -> (usize, f64, f64) {
    let (i, &(f, a)) = key()
        .iter()
        .enumerate()
        .min_by(|x, y| {
            (x.1.0 - freq_cpd)
                .abs()
                .total_cmp(&(y.1.0 - freq_cpd).abs())
        })
        .unwrap();
    (i, f, a)
}

/// A benchmark set of [`tumble::benchmark`] (the project's own seeded generator), unweighted.
fn bench_series(name: &str) -> TimeSeries {
    let set = match name {
        "small" => tumble::benchmark::BenchmarkSet::Small,
        _ => tumble::benchmark::BenchmarkSet::Large,
    };
    let (t, m, _) = tumble::benchmark::points(set);
    TimeSeries::new(t, m, None).unwrap()
}

/// CLEAN's five strongest components (merged over the beam) are true terms, each within a tenth of
/// the resolution of its key frequency and matched to distinct terms.
fn five_strongest_are_true(name: &str, method: SumMethod) {
    let s = bench_series(name);
    let res = 1.0 / s.span_days();
    let opts = CleanOptions {
        fmax_cpd: 20.0,
        method,
        ..CleanOptions::default()
    };
    let r = clean(&s, &opts, &NoProgress).unwrap();
    let merged = r.merged_components(HWHM_OVER_SIGMA * r.beam_sigma_cpd);
    let mut used = Vec::new();
    for c in &merged[..5] {
        let (i, f, a) = nearest_key(c.freq_cpd);
        eprintln!(
            "{name}: {:.5} c/d amp {:.4} -> key {f} ({a}): {:+.4}/T, amplitude {:+.3}",
            c.freq_cpd,
            c.amplitude_mag,
            (c.freq_cpd - f) / res,
            (c.amplitude_mag - a) / a
        );
        assert!(
            (c.freq_cpd - f).abs() <= 0.1 * res,
            "{name}: {} is not a true term",
            c.freq_cpd
        );
        assert!(!used.contains(&i));
        used.push(i);
    }
}

#[test]
fn bench_small_five_strongest_are_true_terms() {
    five_strongest_are_true("small", SumMethod::Direct);
}

#[test]
fn bench_large_five_strongest_are_true_terms_fast() {
    five_strongest_are_true("large", SumMethod::Fast { rel_tol: 1e-9 });
}

#[test]
#[ignore = "direct sums on 25k points x 72k frequencies (~1 s in the test profile)"]
fn bench_large_five_strongest_are_true_terms_direct() {
    five_strongest_are_true("large", SumMethod::Direct);
}

/// The peaks of a CLEAN spectrum with their SNR against its noise floor, every one down to SNR 0,
/// aliases of the window flagged.
fn clean_peaks(r: &CleanResult, span: f64) -> Vec<tumble::spectra::Peak> {
    let opts = tumble::spectra::PeakOptions {
        min_snr: 0.0,
        max_peaks: 10_000,
        ..tumble::spectra::PeakOptions::for_span(span)
    };
    let wpow: Vec<f64> = r.window.values.iter().map(|w| w.norm_sqr()).collect();
    tumble::spectra::find_peaks_with_noise(
        &r.grid,
        &r.clean_power,
        &r.noise_floor(),
        Some((&r.window.grid, &wpow)),
        &opts,
    )
    .unwrap()
}

/// The restored clean spectrum of `large` at the data's mean epoch: its five strongest peaks lie
/// on five distinct answer-key terms, each with the key's power `(a/2)^2` within 3%. (The
/// noise's share: 0.05 mag on 25,249 points puts an amplitude error of 0.05 sqrt(2/N) = 4.4e-4
/// mag on each term, 1.8% of power for the weakest of the five, 0.05 mag; beam and grid, below
/// 1%.) Restored at the first time instead, the split components of a line interfere and peaks
/// come out up to 11% low.
#[test]
fn bench_large_restored_peaks_have_the_answer_keys_powers() {
    let s = bench_series("large");
    let span = s.span_days();
    let opts = CleanOptions {
        fmax_cpd: 20.0,
        method: SumMethod::Fast { rel_tol: 1e-9 },
        ..CleanOptions::default()
    };
    let r = clean(&s, &opts, &NoProgress).unwrap();
    let peaks = clean_peaks(&r, span);
    let mut used = Vec::new();
    for p in &peaks[..5] {
        let (i, f, a) = nearest_key(p.freq_cpd);
        let want = (0.5 * a) * (0.5 * a);
        eprintln!(
            "large: peak {:.5} c/d power {:.4e} (SNR {:.0}) -> key {f}: power {want:.4e} ({:+.2}%)",
            p.freq_cpd,
            p.power,
            p.snr,
            100.0 * (p.power / want - 1.0)
        );
        assert!(
            (p.freq_cpd - f).abs() <= 0.1 / span,
            "{} is not {f}",
            p.freq_cpd
        );
        assert!((p.power / want - 1.0).abs() <= 0.03, "{p:?} against {want}");
        assert!(!used.contains(&i));
        used.push(i);
    }
}

/// CLEAN's peak SNRs, measured against the clean spectrum's noise floor, separate the answer
/// key's terms from the noise on `small`:
/// - every term the noise leaves well above it (amplitude >= 0.02 mag; 0.01 mag has an expected
///   SNR of ~30) stands above every peak that is not a term;
/// - peaks that are neither terms nor daily aliases of terms (CLEAN's leftovers of unresolved
///   alias pairs, which the peak finder flags when it can) are as strong as pure noise makes them:
///   below the strongest peak of CLEAN on pure Gaussian noise of the same sigma at the same times,
///   over 5 seeds (the 5 maxima printed; at these SNRs one seed in 5 is the 80% level of the
///   maximum over the spectrum's `fmax T` = 587 resolution elements).
///
/// Measured against the clean spectrum's own median, the SNRs ran to 1e5 and told nothing.
#[test]
fn bench_small_clean_snr_separates_terms_from_noise() {
    let s = bench_series("small");
    let span = s.span_days();
    let r = clean(&s, &CleanOptions::default(), &NoProgress).unwrap();
    let peaks = clean_peaks(&r, span);
    let tol = 0.5 / span;
    let is_term = |f: f64| key().iter().any(|&(k, _)| (f - k).abs() <= tol);
    let daily_alias_of_term = |f: f64| {
        key().iter().any(|&(k, _)| {
            [-2.0, -1.0, 1.0, 2.0]
                .iter()
                .any(|n| (f - k - n).abs() <= tol)
        })
    };
    let mut term_min = f64::INFINITY;
    for &(f, a) in key().iter().filter(|k| k.1 >= 0.02) {
        let p = peaks
            .iter()
            .filter(|p| (p.freq_cpd - f).abs() <= tol)
            .max_by(|x, y| x.snr.total_cmp(&y.snr))
            .unwrap_or_else(|| panic!("no peak at {f}"));
        eprintln!("small: term {f} ({a} mag): SNR {:.1}", p.snr);
        term_min = term_min.min(p.snr);
    }
    let not_term_max = peaks
        .iter()
        .filter(|p| !is_term(p.freq_cpd))
        .map(|p| p.snr)
        .fold(0.0, f64::max);
    let noise_max = peaks
        .iter()
        .filter(|p| {
            !is_term(p.freq_cpd) && p.alias_of.is_none() && !daily_alias_of_term(p.freq_cpd)
        })
        .map(|p| p.snr)
        .fold(0.0, f64::max);
    let mut pure_max: f64 = 0.0;
    for seed in 0..5u64 {
        let mut rng = Pcg64Mcg::seed_from_u64(100 + seed);
        let y: Vec<f64> = (0..s.len())
            .map(|_| 0.05 * rng.sample::<f64, _>(StandardNormal))
            .collect();
        let ns = TimeSeries::new(s.t_days().to_vec(), y, None).unwrap();
        let rn = clean(&ns, &CleanOptions::default(), &NoProgress).unwrap();
        let top = clean_peaks(&rn, span)
            .iter()
            .map(|p| p.snr)
            .fold(0.0, f64::max);
        eprintln!("small: pure noise, seed {seed}: strongest peak SNR {top:.1}");
        pure_max = pure_max.max(top);
    }
    eprintln!(
        "small: weakest term SNR {term_min:.1}; strongest peak not a term {not_term_max:.1}; \
         strongest noise peak {noise_max:.1}; pure noise at the same times reaches {pure_max:.1}"
    );
    assert!(term_min > not_term_max, "{term_min} <= {not_term_max}");
    assert!(term_min > pure_max, "{term_min} <= {pure_max}");
    assert!(noise_max < pure_max, "{noise_max} >= {pure_max}");
}

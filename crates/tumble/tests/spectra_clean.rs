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
    (0..r.grid.n)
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
    assert!((c.amplitude - amp).abs() < tol, "{} vs {amp}", c.amplitude);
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
            .max_by(|x, y| x.amplitude.total_cmp(&y.amplitude))
            .expect("a component near every injected frequency");
        let (df_res, da) = ((c.freq_cpd - f) / res, (c.amplitude - a) / a);
        eprintln!(
            "f {f}: found {:.5} c/d ({df_res:+.4} /T), amplitude {:.4} ({da:+.4})",
            c.freq_cpd, c.amplitude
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
    assert!((fast.components[0].amplitude - r.components[0].amplitude).abs() < 1e-8);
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

/// The answer key of ../shared/bench-data/README.md: frequencies (c/d) and amplitudes (mag).
const KEY: [(f64, f64); 8] = [
    (11.696, 0.30),
    (4.056, 0.20),
    (5.848, 0.12),
    (7.640, 0.08),
    (7.876, 0.05),
    (15.752, 0.03),
    (2.028, 0.02),
    (17.544, 0.01),
];

fn bench_series(name: &str) -> Option<TimeSeries> {
    let path = format!(
        "{}/../../../shared/bench-data/{name}.csv",
        env!("CARGO_MANIFEST_DIR")
    );
    let Ok(text) = std::fs::read_to_string(&path) else {
        eprintln!("SKIP: benchmark data {path} not found");
        return None;
    };
    let (mut t, mut m) = (Vec::new(), Vec::new());
    for line in text.lines().skip(1) {
        let mut f = line
            .split(',')
            .map(|x| x.trim().parse::<f64>().expect("numeric CSV"));
        t.push(f.next().unwrap());
        m.push(f.next().unwrap());
    }
    Some(TimeSeries::new(t, m, None).unwrap())
}

/// CLEAN's five strongest components (merged over the beam) are true terms, each within a tenth of
/// the resolution of its key frequency and matched to distinct terms.
fn five_strongest_are_true(name: &str, method: SumMethod) {
    let Some(s) = bench_series(name) else { return };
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
        let (i, &(f, a)) = KEY
            .iter()
            .enumerate()
            .min_by(|x, y| {
                (x.1.0 - c.freq_cpd)
                    .abs()
                    .total_cmp(&(y.1.0 - c.freq_cpd).abs())
            })
            .unwrap();
        eprintln!(
            "{name}: {:.5} c/d amp {:.4} -> key {f} ({a}): {:+.4}/T, amplitude {:+.3}",
            c.freq_cpd,
            c.amplitude,
            (c.freq_cpd - f) / res,
            (c.amplitude - a) / a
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

//! Lomb-Scargle: agreement with astropy on committed data, direct sums against a naive reference,
//! the fast path against the direct sums, the benchmark data, and bad input.
//!
//! The committed data in `tests/data/lomb_scargle/` come from `scripts/lomb_scargle_reference.py`
//! (astropy 8.0.3, numpy 2.4.6). Its core, for the record:
//! ```python
//! rng = np.random.default_rng(20261212)
//! slots = np.concatenate([k + np.arange(36) * (10 / 1440) for k in range(12)])
//! t = slots[rng.random(slots.size) < 0.37][:160]; n = t.size
//! dy = rng.uniform(0.02, 0.08, n)
//! y = 14 + 0.15 cos(2 pi 3.217 t + 0.4) + 0.05 cos(4 pi 3.217 t + 1.1) + dy * rng.standard_normal(n)
//! freq = 0.05 + np.arange(250) * 0.04
//! LombScargle(t, y, dy or None, fit_mean=fm, center_data=cd, normalization=norm)
//!     .power(freq, method="cython")
//! LombScargle(t, y, dy or None).false_alarm_probability(z, method="baluev",
//!     samples_per_peak=1 / (0.04 T), minimum_frequency=freq[0], maximum_frequency=freq[-1])
//! ```

use rand::RngExt;
use rand::SeedableRng;
use rand_distr::{Distribution, StandardNormal};
use rand_pcg::Pcg64;
use tumble::spectra::{
    AliasKind, FreqGrid, LombScargleOptions, LsMethod, LsNormalization, PeakOptions, SpectraError,
    false_alarm_probability, find_peaks, lomb_scargle,
};
use tumble::timeseries::{TimeSeries, TimeSeriesError};

const DATA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/lomb_scargle");

fn read_csv(path: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let mut lines = text.lines();
    let header = lines
        .next()
        .expect("header")
        .split(',')
        .map(str::to_owned)
        .collect::<Vec<_>>();
    let mut cols = vec![Vec::new(); header.len()];
    for line in lines {
        for (c, v) in cols.iter_mut().zip(line.split(',')) {
            c.push(v.parse::<f64>().expect("number"));
        }
    }
    (header, cols)
}

fn reference_series(with_errors: bool) -> TimeSeries {
    let (_, c) = read_csv(&format!("{DATA}/series.csv"));
    TimeSeries::new(
        c[0].clone(),
        c[1].clone(),
        with_errors.then(|| c[2].clone()),
    )
    .unwrap()
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// Both implementations evaluate the same closed form in double precision. Each phase 2 pi f t
/// (f <= 10 c/d, t <= 12 d) carries ~eps * 2 pi f t ~ 2e-13 rad of rounding, the 160-term sums ~N eps;
/// amplified by the 2x2 solve and, for `model`/`log`, by 1/(1-z)^2 <= 20 at the highest power
/// (0.77), this stays below 1e-11 of the column's largest value. The tolerance leaves 10x headroom.
const ASTROPY_REL_TOL: f64 = 1e-10;

#[test]
fn agrees_with_astropy_on_committed_data() {
    let (names, cols) = read_csv(&format!("{DATA}/power.csv"));
    let freqs = &cols[0];
    let grid = FreqGrid::new(freqs[0], 0.04, freqs.len()).unwrap();
    for (k, f) in freqs.iter().enumerate() {
        assert!((grid.freq_cpd(k) - f).abs() < 1e-12, "grid mismatch at {k}");
    }
    let mut worst = 0.0f64;
    for (name, reference) in names.iter().zip(&cols).skip(1) {
        let parts: Vec<&str> = name.split('_').collect();
        let normalization = match parts[0] {
            "standard" => LsNormalization::Standard,
            "model" => LsNormalization::Model,
            "log" => LsNormalization::Log,
            "psd" => LsNormalization::Psd,
            other => panic!("unknown normalisation {other}"),
        };
        let with_errors = parts[3] == "err";
        let series = reference_series(with_errors);
        for method in [LsMethod::Direct, LsMethod::Fast { rel_tol: 1e-9 }] {
            let opts = LombScargleOptions {
                floating_mean: parts[1] == "1",
                center_data: parts[2] == "1",
                use_errors: true,
                normalization,
                method,
            };
            let p = lomb_scargle(&series, &grid, &opts).unwrap();
            let scale = max_abs(reference);
            let err = p
                .values
                .iter()
                .zip(reference)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max)
                / scale;
            // The fast path at rel_tol 1e-9 is held to its own tolerance, relative to the largest power.
            let tol = match method {
                LsMethod::Direct => ASTROPY_REL_TOL,
                LsMethod::Fast { rel_tol } => rel_tol + ASTROPY_REL_TOL,
            };
            assert!(
                err <= tol,
                "{name} {method:?}: max error {err:e} of the largest power"
            );
            if method == LsMethod::Direct {
                worst = worst.max(err);
            }
        }
    }
    println!("largest direct-vs-astropy difference: {worst:e} of the column maximum");
}

/// Astropy's Baluev FAP uses the same closed form; the only differences are ln Gamma (ours good to
/// ~1e-15 relative, on arguments ~80) and powf, so 1e-10 relative is generous.
#[test]
fn false_alarm_matches_astropy_baluev() {
    let (_, cols) = read_csv(&format!("{DATA}/fap.csv"));
    let (_, pc) = read_csv(&format!("{DATA}/power.csv"));
    let grid = FreqGrid::new(pc[0][0], 0.04, pc[0].len()).unwrap();
    for (col, with_errors) in [(1, true), (2, false)] {
        let series = reference_series(with_errors);
        for (z, want) in cols[0].iter().zip(&cols[col]) {
            let got = false_alarm_probability(*z, &series, &grid, &LombScargleOptions::default());
            assert!(
                (got - want).abs() <= 1e-10 * want,
                "z = {z}: {got} vs astropy {want}"
            );
        }
    }
}

/// An independent, naive generalised LS: `sin_cos` for every pair, astropy's tau-shifted form
/// (Zechmeister & Kürster 2009 eqs. 5-15 rotated to make CS vanish). Standard normalisation.
fn naive_power(t: &[f64], y: &[f64], dy: &[f64], freqs: &[f64]) -> Vec<f64> {
    let wsum: f64 = dy.iter().map(|d| d.powi(-2)).sum();
    let w: Vec<f64> = dy.iter().map(|d| d.powi(-2) / wsum).collect();
    let ymean: f64 = w.iter().zip(y).map(|(w, y)| w * y).sum();
    let yc: Vec<f64> = y.iter().map(|y| y - ymean).collect();
    let yy: f64 = w.iter().zip(&yc).map(|(w, y)| w * y * y).sum();
    freqs
        .iter()
        .map(|&f| {
            let om = std::f64::consts::TAU * f;
            let (mut s2, mut c2, mut s, mut c) = (0.0, 0.0, 0.0, 0.0);
            for (ti, wi) in t.iter().zip(&w) {
                let (sn, cs) = (om * ti).sin_cos();
                s2 += wi * 2.0 * sn * cs;
                c2 += wi * (cs * cs - sn * sn);
                s += wi * sn;
                c += wi * cs;
            }
            s2 -= 2.0 * s * c;
            c2 -= c * c - s * s;
            let tau = 0.5 * s2.atan2(c2);
            let (mut ycs, mut yss, mut cc, mut ss, mut ct, mut st) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
            for ((ti, wi), yi) in t.iter().zip(&w).zip(&yc) {
                let (sn, cs) = (om * ti - tau).sin_cos();
                ycs += wi * yi * cs;
                yss += wi * yi * sn;
                cc += wi * cs * cs;
                ss += wi * sn * sn;
                ct += wi * cs;
                st += wi * sn;
            }
            cc -= ct * ct;
            ss -= st * st;
            (ycs * ycs / cc + yss * yss / ss) / yy
        })
        .collect()
}

/// Random uneven sampling with nightly gaps, a two-term signal and noise.
fn random_series(seed: u64, n: usize, span_days: f64) -> TimeSeries {
    let mut rng = Pcg64::seed_from_u64(seed);
    let mut t = Vec::with_capacity(n);
    while t.len() < n {
        let x: f64 = rng.random::<f64>() * span_days;
        if x.fract() < 0.35 {
            t.push(x);
        }
    }
    let f1 = 1.0 + 9.0 * rng.random::<f64>();
    let y: Vec<f64> = t
        .iter()
        .map(|&t| {
            let noise: f64 = StandardNormal.sample(&mut rng);
            0.2 * (std::f64::consts::TAU * f1 * t).cos()
                + 0.05 * (std::f64::consts::TAU * 2.3 * f1 * t).sin()
                + 0.1 * noise
        })
        .collect();
    let dy: Vec<f64> = (0..n).map(|_| 0.05 + 0.1 * rng.random::<f64>()).collect();
    TimeSeries::new(t, y, Some(dy)).unwrap()
}

/// The recurrence re-seeds every 512 steps, each step adding a few eps of phase error: the sums
/// are good to ~1e-13, the power (ratios of sums ~1/sqrt(N) of their scale) to ~1e-11 of its
/// maximum. The naive reference itself rounds phases 2 pi f t at ~eps * 2 pi * 10 * 30 ~ 4e-13 rad.
const DIRECT_VS_NAIVE_TOL: f64 = 1e-10;

#[test]
fn direct_sums_match_naive_reference() {
    let series = random_series(7, 700, 30.0);
    // 1500 frequencies: three re-seed blocks, so the block seams are exercised.
    let grid = FreqGrid::new(0.01, 0.1 / series.span_days(), 1500).unwrap();
    let p = lomb_scargle(&series, &grid, &LombScargleOptions::default()).unwrap();
    let naive = naive_power(
        series.t_days(),
        series.mag(),
        series.mag_err().unwrap(),
        &grid.freqs_cpd(),
    );
    let scale = max_abs(&naive);
    let err = p
        .values
        .iter()
        .zip(&naive)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max)
        / scale;
    println!("direct vs naive: {err:e} of the largest power");
    assert!(err <= DIRECT_VS_NAIVE_TOL, "direct vs naive: {err:e}");
    assert!(
        p.values.iter().all(|&z| (0.0..=1.0).contains(&z)),
        "standard power outside [0, 1]"
    );
}

/// Fast-vs-direct error: largest absolute difference relative to the largest power, and the
/// largest pointwise relative difference over the frequencies whose power is at least 1e-3 of the
/// maximum (below that a relative error measures nothing but the sums' absolute error).
fn fast_vs_direct(series: &TimeSeries, grid: &FreqGrid, rel_tol: f64) -> (f64, f64) {
    let direct = lomb_scargle(series, grid, &LombScargleOptions::default()).unwrap();
    let opts = LombScargleOptions {
        method: LsMethod::Fast { rel_tol },
        ..Default::default()
    };
    let fast = lomb_scargle(series, grid, &opts).unwrap();
    let scale = max_abs(&direct.values);
    let mut max_rel_to_peak = 0.0f64;
    let mut max_pointwise = 0.0f64;
    for (a, b) in fast.values.iter().zip(&direct.values) {
        let d = (a - b).abs();
        max_rel_to_peak = max_rel_to_peak.max(d / scale);
        if *b >= 1e-3 * scale {
            max_pointwise = max_pointwise.max(d / b);
        }
    }
    (max_rel_to_peak, max_pointwise)
}

#[test]
fn fast_matches_direct_on_random_data() {
    for (seed, n, span, nf) in [
        (1u64, 2001usize, 29.3, 5863usize),
        (2, 500, 10.0, 1000),
        (3, 3000, 60.0, 8000),
    ] {
        let series = random_series(seed, n, span);
        let grid = FreqGrid::new(0.01, 0.1 / series.span_days(), nf).unwrap();
        for rel_tol in [1e-2, 1e-3, 1e-4, 1e-6, 1e-9] {
            let (e_peak, e_point) = fast_vs_direct(&series, &grid, rel_tol);
            println!(
                "seed {seed} N {n} Nf {nf} rel_tol {rel_tol:e}: {e_peak:.2e} of max, pointwise {e_point:.2e}"
            );
            assert!(
                e_peak <= rel_tol,
                "seed {seed} rel_tol {rel_tol}: {e_peak:e}"
            );
        }
        // Tiny grids (the NUFFT grid's minimum size, the kernel wrapping around it).
        for n_tiny in [1, 2, 3, 17] {
            let tiny = FreqGrid::new(1.3, 0.1 / series.span_days(), n_tiny).unwrap();
            let (e_peak, _) = fast_vs_direct(&series, &tiny, 1e-6);
            assert!(e_peak <= 1e-6, "seed {seed} Nf {n_tiny}: {e_peak:e}");
        }
        // The target of the issue: 1e-6 pointwise where the power is not negligible.
        let (_, e_point) = fast_vs_direct(&series, &grid, 1e-6);
        assert!(e_point <= 1e-6, "seed {seed}: pointwise {e_point:e}");
    }
}

/// Bench-sized random data (N 25204, Nf 23871) and grids that do not start near 0, wider steps
/// (df > 1/T aliases the NUFFT grid's periodic time domain) and an odd Nf.
#[test]
#[ignore = "heavy: 6e8 direct pairs; run with --ignored"]
fn fast_matches_direct_large() {
    let series = random_series(11, 25204, 119.4);
    let grid = FreqGrid::new(0.01, 0.1 / series.span_days(), 23871).unwrap();
    let (e_peak, e_point) = fast_vs_direct(&series, &grid, 1e-6);
    println!("large: {e_peak:.2e} of max, pointwise {e_point:.2e}");
    assert!(e_peak <= 1e-6 && e_point <= 1e-6);
    let series = random_series(12, 3000, 40.0);
    for grid in [
        FreqGrid::new(5.3, 0.7 / 40.0, 3001).unwrap(),
        FreqGrid::new(-3.0, 2.5 / 40.0, 777).unwrap(),
    ] {
        let (e_peak, e_point) = fast_vs_direct(&series, &grid, 1e-6);
        println!("{grid:?}: {e_peak:.2e} of max, pointwise {e_point:.2e}");
        assert!(e_peak <= 1e-6 && e_point <= 1e-6);
    }
}

#[test]
fn noiseless_sine_gives_unit_power_and_origin_does_not_matter() {
    let f_true = 2.5;
    let t: Vec<f64> = (0..400)
        .map(|k| 0.013 * k as f64 + 0.2 * (k / 50) as f64)
        .collect();
    let y: Vec<f64> = t
        .iter()
        .map(|t| 3.0 + 0.4 * (std::f64::consts::TAU * f_true * t + 0.3).sin())
        .collect();
    let series = TimeSeries::new(t.clone(), y.clone(), None).unwrap();
    let grid = FreqGrid::new(2.0, 0.01, 101).unwrap(); // f_true is grid point 50
    let p = lomb_scargle(&series, &grid, &LombScargleOptions::default()).unwrap();
    // A perfect fit: chi2 = 0 up to rounding of sums of O(1) terms (~N eps).
    assert!((p.values[50] - 1.0).abs() < 1e-12, "{}", p.values[50]);
    // Shift the origin by 1000.25 d (exact in binary): t + 1000.25 rounds to ~1e-13 d, a phase
    // change of 2 pi * 3 c/d * 1e-13 ~ 2e-12 rad, so the power must agree to ~1e-10.
    let shifted = TimeSeries::new(t.iter().map(|t| t + 1000.25).collect(), y, None).unwrap();
    let q = lomb_scargle(&shifted, &grid, &LombScargleOptions::default()).unwrap();
    let err = p
        .values
        .iter()
        .zip(&q.values)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(err < 1e-10, "origin shift changed the power by {err:e}");
}

/// A benchmark set of [`tumble::benchmark`] (the project's own seeded generator).
fn bench_series(name: &str) -> TimeSeries {
    let set = match name {
        "small" => tumble::benchmark::BenchmarkSet::Small,
        "large" => tumble::benchmark::BenchmarkSet::Large,
        _ => tumble::benchmark::BenchmarkSet::Ideal,
    };
    tumble::benchmark::series(set)
}

/// `|W|^2` of the spectral window `W(f) = (1/N) sum exp(2 pi i f t)` on `f = k df`, `k = 0..n`:
/// phasor recurrence per point, re-seeded by `sin_cos` every 256 steps (error ~256 eps, irrelevant
/// for locating sidelobes).
fn window_power(t: &[f64], df: f64, n: usize) -> (FreqGrid, Vec<f64>) {
    let mut re = vec![0.0; n];
    let mut im = vec![0.0; n];
    for &ti in t {
        let (sd, cd) = (std::f64::consts::TAU * df * ti).sin_cos();
        let (mut s, mut c) = (0.0, 1.0);
        for k in 0..n {
            if k % 256 == 0 {
                (s, c) = (std::f64::consts::TAU * (k as f64 * df * ti).fract()).sin_cos();
            }
            re[k] += c;
            im[k] += s;
            (c, s) = (c * cd - s * sd, s * cd + c * sd);
        }
    }
    let n_pts = t.len() as f64;
    let power = re
        .iter()
        .zip(&im)
        .map(|(r, i)| (r * r + i * i) / (n_pts * n_pts))
        .collect();
    (FreqGrid::new(0.0, df, n).unwrap(), power)
}

/// Answer key of `bench-data/README.md`: the terms with amplitude >= 0.05 mag.
const STRONG_TERMS_CPD: [f64; 5] = [11.696, 4.056, 5.848, 7.640, 7.876];

#[test]
fn strong_terms_are_the_answer_keys() {
    let key: Vec<f64> = tumble::benchmark::ANSWER_KEY
        .iter()
        .filter(|k| k.amplitude_mag >= 0.05)
        .map(|k| k.freq_cpd)
        .collect();
    assert_eq!(key, STRONG_TERMS_CPD);
}

#[test]
fn peaks_of_small_find_the_strong_answer_key_terms() {
    let series = bench_series("small");
    let span = series.span_days();
    let grid = FreqGrid::from_range(0.01, 20.0, 0.1 / span).unwrap();
    // T = 29.32986 d (the last kept slot of night 29): 1 + (20 - 0.01) / (0.1 / T) = 5864.04.
    assert_eq!(grid.n(), 5864);
    let ls = lomb_scargle(&series, &grid, &LombScargleOptions::default()).unwrap();
    let peaks = find_peaks(&grid, &ls.values, None, &PeakOptions::for_span(span)).unwrap();
    // A single-sinusoid periodogram of a multi-term signal is pulled by the other terms' leakage;
    // in `small` three terms have an alias of another term within one resolution element (README),
    // and 7.876 is pulled by 0.34/T. Half a resolution element still names each term uniquely
    // (the closest pair of terms is 7/T apart). `large` is resolved: 0.1/T there (test below).
    let tol = 0.5 / span;
    for f in STRONG_TERMS_CPD {
        let p = peaks.iter().find(|p| (p.freq_cpd - f).abs() <= tol);
        let p = p.unwrap_or_else(|| panic!("term {f} c/d not found within {tol} in {peaks:#?}"));
        assert!(p.snr > 10.0, "{p:?}");
        match p.alias_of {
            None => {}
            // README: (f1 + f2) - 2 = 5.876 is within 1/T of f1 = 5.848 in `small`, so 7.876 sits
            // on the +2 c/d alias of the (stronger) 5.848 peak: a correct, unresolvable flag.
            Some(a) if f == 7.876 => {
                assert_eq!(a.kind, AliasKind::Daily { cycles_per_day: 2 });
                assert!((a.parent_freq_cpd - 5.848).abs() <= tol);
            }
            Some(a) => panic!("true term {f} flagged as alias of {a:?}"),
        }
    }
    assert!(
        (peaks[0].freq_cpd - 11.696).abs() <= 0.1 / span,
        "{:?}",
        peaks[0]
    );
    // The daily aliases of the strongest term are among the flagged peaks.
    for n in [-1, 1] {
        assert!(
            peaks.iter().any(|p| p
                .alias_of
                .is_some_and(|a| (a.parent_freq_cpd - 11.696).abs() <= tol
                    && a.kind == AliasKind::Daily { cycles_per_day: n })),
            "no {n} c/d alias of 11.696 flagged"
        );
    }
}

#[test]
fn fast_large_bench_data_finds_the_same_peaks() {
    let series = bench_series("large");
    let span = series.span_days();
    let grid = FreqGrid::from_range(0.01, 20.0, 0.1 / span).unwrap();
    assert_eq!(grid.n(), 23871);
    let opts = LombScargleOptions {
        method: LsMethod::Fast { rel_tol: 1e-6 },
        ..Default::default()
    };
    let ls = lomb_scargle(&series, &grid, &opts).unwrap();
    let (wgrid, wpow) = window_power(
        series.t_days(),
        grid.df_cpd(),
        (4.5 / grid.df_cpd()) as usize,
    );
    let window = Some((&wgrid, wpow.as_slice()));
    println!(
        "window sidelobes of large: {:?}",
        tumble::spectra::window_sidelobes(&wgrid, &wpow).unwrap()
    );
    let peaks = find_peaks(&grid, &ls.values, window, &PeakOptions::for_span(span)).unwrap();
    // The main lobe's first sidelobe (~1.43/T) of the strongest term is flagged, not a new term,
    // and as leakage (the sinc^2 lobe of the span, first at 1.4303/T), not as a window alias.
    let side = peaks.iter().find(|p| {
        (p.freq_cpd - 11.696).abs() > 1.0 / span && (p.freq_cpd - 11.696).abs() < 2.0 / span
    });
    eprintln!("first sidelobe of 11.696: {side:?}");
    if let Some(p) = side {
        assert!(
            matches!(
                p.alias_of.map(|a| a.kind),
                Some(AliasKind::Leakage { offset_cpd }) if (offset_cpd.abs() * span - 1.43).abs() < 0.15
            ),
            "{p:?}"
        );
    }
    // Resolved data: each strong term within a tenth of the resolution, unflagged.
    let tol = 0.1 / span;
    for f in STRONG_TERMS_CPD {
        let found = peaks
            .iter()
            .any(|p| (p.freq_cpd - f).abs() <= tol && p.alias_of.is_none());
        assert!(found, "{f} not found");
    }
    // ... and the five strongest unflagged peaks are exactly these terms.
    for p in peaks.iter().filter(|p| p.alias_of.is_none()).take(5) {
        let is_term = STRONG_TERMS_CPD
            .iter()
            .any(|f| (p.freq_cpd - f).abs() <= tol);
        assert!(is_term, "{p:?} is not a strong term");
    }
}

#[test]
fn bad_input_gives_typed_errors() {
    let opts = LombScargleOptions::default();
    let grid = FreqGrid::new(0.1, 0.1, 10).unwrap();
    // Two points cannot fit mean + sinusoid.
    let two = TimeSeries::new(vec![0.0, 1.0], vec![1.0, 2.0], None).unwrap();
    assert!(matches!(
        lomb_scargle(&two, &grid, &opts),
        Err(SpectraError::Series(TimeSeriesError::TooShort {
            minimum: 3,
            actual: 2,
            ..
        }))
    ));
    // No time span.
    let same = TimeSeries::new(vec![1.0; 5], vec![1.0, 2.0, 3.0, 4.0, 5.0], None).unwrap();
    assert!(matches!(
        lomb_scargle(&same, &grid, &opts),
        Err(SpectraError::Series(TimeSeriesError::ZeroSpan { .. }))
    ));
    // Constant magnitudes.
    let flat = TimeSeries::new(vec![0.0, 1.0, 2.5, 4.0], vec![7.0; 4], None).unwrap();
    assert!(matches!(
        lomb_scargle(&flat, &grid, &opts),
        Err(SpectraError::InvalidParameter { .. })
    ));
    let ok = TimeSeries::new(vec![0.0, 1.0, 2.5, 4.0], vec![1.0, 2.0, 0.0, 1.0], None).unwrap();
    // An invalid grid cannot be built: the fields are private, and both the constructor and
    // deserialisation (the only other way in) refuse these, so no spectrum ever sees one.
    for (f0_cpd, df_cpd, n) in [(0.0, 0.1, 0usize), (0.0, -1.0, 3), (f64::NAN, 0.1, 3)] {
        assert!(
            matches!(
                FreqGrid::new(f0_cpd, df_cpd, n),
                Err(SpectraError::InvalidGrid { .. })
            ),
            "{f0_cpd} {df_cpd} {n}"
        );
    }
    for text in [
        r#"{"f0_cpd":0.0,"df_cpd":0.1,"n":0}"#,
        r#"{"f0_cpd":0.0,"df_cpd":-1.0,"n":3}"#,
        r#"{"f0_cpd":0.0,"df_cpd":0.0,"n":3}"#,
    ] {
        let err = serde_json::from_str::<FreqGrid>(text).expect_err(text);
        assert!(err.to_string().contains("invalid frequency grid"), "{err}");
    }
    let good = FreqGrid::new(-0.5, 0.25, 7).unwrap();
    let text = serde_json::to_string(&good).unwrap();
    assert_eq!(text, r#"{"f0_cpd":-0.5,"df_cpd":0.25,"n":7}"#);
    assert_eq!(serde_json::from_str::<FreqGrid>(&text).unwrap(), good);
    // Fast-path tolerance out of range.
    for rel_tol in [0.0, -1e-6, 0.5, f64::NAN] {
        let o = LombScargleOptions {
            method: LsMethod::Fast { rel_tol },
            ..Default::default()
        };
        assert!(matches!(
            lomb_scargle(&ok, &grid, &o),
            Err(SpectraError::InvalidParameter {
                name: "rel_tol",
                ..
            })
        ));
    }
    // FAP of impossible powers is NaN, never a panic.
    for z in [f64::NAN, -0.1, 1.5] {
        assert!(
            false_alarm_probability(z, &ok, &grid, &opts).is_nan(),
            "{z}"
        );
    }
    assert!(false_alarm_probability(0.5, &two, &grid, &opts).is_nan());
}

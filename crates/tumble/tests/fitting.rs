//! Fourier-series fits of one- and two-period lightcurves (`tumble::fitting`): the linear fit at
//! fixed frequencies against an independent weighted QR solve, noise-free recovery of a
//! two-period series by Levenberg-Marquardt, honest uncertainties (pulls over noise
//! realisations), block zero points, the end-to-end search `analyze` on synthetic principal-axis
//! and tumbling lightcurves, the maxima count, the degeneracy measure and the BIC against
//! brute force and their formulas, and the typed errors.

use nalgebra::{DMatrix, DVector};
use rand::{RngExt, SeedableRng};
use rand_distr::StandardNormal;
use rand_pcg::Pcg64Mcg;
use std::f64::consts::TAU;
use std::time::Instant;
use tumble::fitting::{
    Analysis, FitData, FitError, SearchOptions, Term, analyze, bic, fit, min_combination_cpd, terms,
};
use tumble::progress::NoProgress;
use tumble::tolerances::{
    EPS, FIT_BIC_STRONG_EVIDENCE, FIT_LM_MAX_ITERATIONS, MONOMODAL_MAX_AMPLITUDE_MAG,
};

// ---------------------------------------------------------------------------------------------
// Synthetic data
// ---------------------------------------------------------------------------------------------

/// A Fourier series `c0 + sum C cos 2 pi nu (t - t0) + S sin 2 pi nu (t - t0)`, `nu = j f1 + k f2`
/// (`f2` ignored for a single period).
#[derive(Debug, Clone)]
struct Series {
    freqs: Vec<f64>,
    t0: f64,
    c0: f64,
    /// `(term, C, S)`.
    coef: Vec<(Term, f64, f64)>,
}

impl Series {
    fn nu(&self, term: Term) -> f64 {
        f64::from(term.j) * self.freqs[0]
            + self.freqs.get(1).map_or(0.0, |f2| f64::from(term.k) * f2)
    }

    fn at(&self, t: f64) -> f64 {
        self.c0
            + self
                .coef
                .iter()
                .map(|&(term, c, s)| {
                    let (sn, cs) = (TAU * self.nu(term) * (t - self.t0)).sin_cos();
                    c * cs + s * sn
                })
                .sum::<f64>()
    }

    fn amplitude(&self, term: Term) -> f64 {
        self.coef
            .iter()
            .find(|(t, _, _)| *t == term)
            .map_or(0.0, |&(_, c, s)| c.hypot(s))
    }
}

/// Times of nights starting at `starts` (days), `hours` long, one point per `cadence_min` with a
/// jitter of +-0.3 cadence and a fraction `drop` of the slots lost at random: uneven sampling
/// with the daily gaps of ground-based photometry.
fn nights(rng: &mut Pcg64Mcg, starts: &[f64], hours: f64, cadence_min: f64, drop: f64) -> Vec<f64> {
    let dt = cadence_min / 1440.0;
    let slots = (hours * 60.0 / cadence_min).round() as usize;
    let mut t = Vec::new();
    for &s in starts {
        for i in 0..slots {
            let jitter = rng.random_range(-0.3..0.3) * dt;
            if rng.random::<f64>() < drop {
                continue;
            }
            t.push(s + (i as f64 + 0.5) * dt + jitter);
        }
    }
    t
}

fn normal(rng: &mut Pcg64Mcg) -> f64 {
    rng.sample::<f64, _>(StandardNormal)
}

/// The two-period reference case of the fixed-frequency and recovery tests: f1 = 5.3 c/d,
/// f2 = 1.7 c/d (incommensurate: the smallest `|a f1 + b f2|` over `|a| + |b| <= 6` is
/// `|5.3 - 3 * 1.7| = 0.2` c/d, above one resolution of the ~7-day span), order 3, every one of
/// the 12 terms present with an amplitude between 0.01 and 0.1 mag.
fn reference_series(rng: &mut Pcg64Mcg, t0: f64) -> Series {
    let coef = terms(3, true)
        .into_iter()
        .map(|term| {
            let a = rng.random_range(0.01..0.1);
            let p = rng.random_range(0.0..TAU);
            (term, a * p.cos(), a * p.sin())
        })
        .collect();
    Series {
        freqs: vec![5.3, 1.7],
        t0,
        c0: 15.7,
        coef,
    }
}

/// Six nights (one skipped) of 6 h at 6-min cadence, 15% of the slots lost: ~300 points over
/// ~6.2 days.
fn reference_times(rng: &mut Pcg64Mcg) -> Vec<f64> {
    nights(rng, &[2.31, 3.30, 4.33, 6.29, 7.32, 8.30], 6.0, 6.0, 0.15)
}

/// A term's reported frequency against `j f1 + k f2` recomputed: two roundings on values
/// <~ 30 c/d, ~1e-15 relative; a mislabelled (e.g. wrongly swapped) term is off by O(1).
const TERM_FREQ_REL_TOL: f64 = 1e-12;
/// BIC against its formula evaluated in the test from the same chi-square: the logarithms and
/// products round a few times on values of order `N ln N ~ 1e3`, ~1e-15 relative; 1e-12 leaves
/// a margin (a wrong parameter count is off by `ln N ~ 6`).
const BIC_REL_TOL: f64 = 1e-12;
/// Loose checks against the truth in noisy tests: 6 standard errors, exceeded by chance with
/// probability 2e-9 per comparison.
const SANITY_SIGMAS: f64 = 6.0;

fn rel_diff(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

// ---------------------------------------------------------------------------------------------
// 1. Linear fit at fixed frequencies against an independent weighted QR solve
// ---------------------------------------------------------------------------------------------

/// Relative agreement of the library's SVD solve with the test's QR solve, for chi-square,
/// amplitudes (relative to the largest), the constant and the model values. Both solves are
/// backward stable, so their coefficients agree to `~cond(A) eps`; the test asserts
/// `cond(A) < MAX_COND = 1e4` for its design, i.e. `~2e-12`, and 1e-9 leaves a factor ~500 for the
/// different column scaling (the library's times are centred, ours are not: the sin/cos columns
/// are rotated, not rescaled, so the condition number is the same) and for the sums.
/// Chi-square is stationary at the optimum, so it is first-order insensitive to coefficient
/// errors and agrees even better.
const LINEAR_REL_TOL: f64 = 1e-9;
/// Condition bound of the fixed-frequency designs that `LINEAR_REL_TOL` is derived for.
const MAX_COND: f64 = 1e4;
/// Standard errors of the amplitudes: `(R^T R)^-1` from the test's QR against the library's
/// inverse of the normal matrix `J^T W J`, each accurate to `~cond^2 eps ~ 2e-8` relative at
/// `MAX_COND` (the normal matrix squares the condition number); 1e-6 is well above that.
const SIGMA_REL_TOL: f64 = 1e-6;

/// The independent weighted least-squares solve: design written out column by column,
/// `[1, block indicators (blocks 1.., block 0 the reference), cos, sin of each term]` with time
/// from `origin`, rows scaled by `1/sigma`, solved by Householder QR.
struct Reference {
    x: DVector<f64>,
    cov: DMatrix<f64>,
    chi2: f64,
    cond: f64,
    /// The unweighted model at the data times.
    model: Vec<f64>,
}

fn reference_solve(
    t: &[f64],
    mag: &[f64],
    err: &[f64],
    blocks: Option<(&[usize], usize)>,
    freqs: &[f64; 2],
    tms: &[Term],
    origin: f64,
) -> Reference {
    let n = t.len();
    let n_ind = blocks.map_or(0, |(_, count)| count - 1);
    let p = 1 + n_ind + 2 * tms.len();
    let mut a = DMatrix::<f64>::zeros(n, p);
    for r in 0..n {
        a[(r, 0)] = 1.0;
        if let Some((b, _)) = blocks
            && b[r] > 0
        {
            a[(r, b[r])] = 1.0;
        }
        for (i, term) in tms.iter().enumerate() {
            let nu = f64::from(term.j) * freqs[0] + f64::from(term.k) * freqs[1];
            let ph = TAU * nu * (t[r] - origin);
            a[(r, 1 + n_ind + 2 * i)] = ph.cos();
            a[(r, 2 + n_ind + 2 * i)] = ph.sin();
        }
    }
    let mut aw = a.clone();
    for r in 0..n {
        for c in 0..p {
            aw[(r, c)] /= err[r];
        }
    }
    let bw = DVector::from_iterator(n, (0..n).map(|r| mag[r] / err[r]));
    let sv = aw.clone().singular_values();
    let cond = sv.max() / sv.min();
    let qr = aw.clone().qr();
    let (q, rr) = (qr.q(), qr.r());
    let x = rr
        .solve_upper_triangular(&(q.transpose() * &bw))
        .expect("R is regular");
    let rinv = rr
        .solve_upper_triangular(&DMatrix::identity(p, p))
        .expect("R is regular");
    let resid = &aw * &x - &bw;
    let chi2 = resid.norm_squared();
    let cov = (&rinv * rinv.transpose()) * (chi2 / (n - p) as f64);
    let model = (&a * &x).iter().copied().collect();
    Reference {
        x,
        cov,
        chi2,
        cond,
        model,
    }
}

/// Delta-method standard error of `hypot(C, S)` from a 2x2 block of a covariance.
fn amplitude_sigma(c: f64, s: f64, vcc: f64, vss: f64, vcs: f64) -> f64 {
    ((c * c * vcc + s * s * vss + 2.0 * c * s * vcs) / (c * c + s * s)).sqrt()
}

#[test]
fn linear_fit_matches_independent_weighted_qr() {
    let mut rng = Pcg64Mcg::seed_from_u64(101);
    let t = reference_times(&mut rng);
    let truth = reference_series(&mut rng, 4.0);
    let err: Vec<f64> = t.iter().map(|_| rng.random_range(0.005..0.03)).collect();
    let mag: Vec<f64> = t
        .iter()
        .zip(&err)
        .map(|(&t, &e)| truth.at(t) + e * normal(&mut rng))
        .collect();
    let tms = terms(3, true);
    assert_eq!(
        tms.len(),
        12,
        "order 3 two-period series has m (m + 1) = 12 terms"
    );

    let data = FitData::new(&t, &mag, Some(&err)).unwrap();
    let f = fit(&data, &[5.3, 1.7], 3, false).unwrap();
    // Origin 0 (the raw times), on purpose unlike the library's mid-span origin.
    let r = reference_solve(&t, &mag, &err, None, &[5.3, 1.7], &tms, 0.0);
    eprintln!(
        "linear fit: N = {}, cond = {:.3e}, chi2 {} vs {}",
        t.len(),
        r.cond,
        f.chi2,
        r.chi2
    );
    assert!(r.cond < MAX_COND, "cond {:.3e}", r.cond);
    let p = 1 + 2 * tms.len();
    assert_eq!(f.n_parameters, p);
    assert_eq!(f.n_points, t.len());
    assert_eq!(f.iterations, 0);
    assert_eq!(f.sigma_freqs_cpd, vec![0.0, 0.0]);
    assert_eq!(f.freqs_cpd, vec![5.3, 1.7]);
    assert!(rel_diff(f.chi2, r.chi2) < LINEAR_REL_TOL);
    assert!(rel_diff(f.reduced_chi2, r.chi2 / (t.len() - p) as f64) < LINEAR_REL_TOL);
    let sw: f64 = err.iter().map(|e| 1.0 / (e * e)).sum();
    assert!(rel_diff(f.rms_residual_mag, (r.chi2 / sw).sqrt()) < LINEAR_REL_TOL);
    // The constant is origin-independent.
    assert!(rel_diff(f.c0_mag, r.x[0]) < LINEAR_REL_TOL);
    let amp_scale = (0..tms.len())
        .map(|i| r.x[1 + 2 * i].hypot(r.x[2 + 2 * i]))
        .fold(0.0, f64::max);
    assert_eq!(f.terms.len(), tms.len());
    for (i, term) in tms.iter().enumerate() {
        let tf = f
            .terms
            .iter()
            .find(|tf| tf.term == *term)
            .expect("term present");
        let (c, s) = (r.x[1 + 2 * i], r.x[2 + 2 * i]);
        let amp = c.hypot(s);
        assert!(
            (tf.amplitude_mag - amp).abs() < LINEAR_REL_TOL * amp_scale,
            "{term:?}: {} vs {amp}",
            tf.amplitude_mag
        );
        let nu = f64::from(term.j) * 5.3 + f64::from(term.k) * 1.7;
        assert!((tf.freq_cpd - nu).abs() < TERM_FREQ_REL_TOL * nu.abs().max(1.0));
        // The amplitude's standard error is invariant under the rotation of (C, S) that a change of
        // origin makes, so it is compared too.
        let (ci, si) = (1 + 2 * i, 2 + 2 * i);
        let sa = amplitude_sigma(c, s, r.cov[(ci, ci)], r.cov[(si, si)], r.cov[(ci, si)]);
        assert!(
            rel_diff(tf.sigma_amplitude_mag, sa) < SIGMA_REL_TOL,
            "{term:?}: sigma {} vs {sa}",
            tf.sigma_amplitude_mag
        );
        assert!((tf.snr - amp / sa).abs() < SIGMA_REL_TOL * amp / sa);
        // The true amplitude (0.01..0.1 mag) against a sigma of ~1e-3: a loose sanity bound.
        assert!(
            (amp - truth.amplitude(*term)).abs() < SANITY_SIGMAS * sa,
            "{term:?}"
        );
    }
    // Model values at the data times are origin-independent.
    for (n, &tn) in t.iter().enumerate() {
        assert!(
            (f.model_mag(tn) - r.model[n]).abs() < LINEAR_REL_TOL * amp_scale,
            "point {n}"
        );
    }
    // BIC from its formula with the parameter count written out.
    let nn = t.len() as f64;
    let want = nn * (r.chi2 / nn).ln() + p as f64 * nn.ln();
    assert!((f.bic - want).abs() < LINEAR_REL_TOL * want.abs());
}

#[test]
fn linear_fit_with_block_zero_points_matches_independent_qr() {
    let mut rng = Pcg64Mcg::seed_from_u64(102);
    let t = reference_times(&mut rng);
    let truth = reference_series(&mut rng, 0.0);
    let err: Vec<f64> = t.iter().map(|_| rng.random_range(0.005..0.03)).collect();
    // Blocks of two nights each, with their own zero points.
    let block: Vec<usize> = t
        .iter()
        .map(|&t| {
            if t < 4.0 {
                0
            } else if t < 7.0 {
                1
            } else {
                2
            }
        })
        .collect();
    let z = [0.0, 0.41, -0.27];
    let mag: Vec<f64> = t
        .iter()
        .zip(&err)
        .zip(&block)
        .map(|((&t, &e), &g)| truth.at(t) + z[g] + e * normal(&mut rng))
        .collect();
    let tms = terms(3, true);
    let data = FitData::new(&t, &mag, Some(&err))
        .unwrap()
        .with_groups(&block, &[true, true, true])
        .unwrap();
    assert_eq!(data.n_offsets(), 2);
    let f = fit(&data, &[5.3, 1.7], 3, false).unwrap();
    let r = reference_solve(&t, &mag, &err, Some((&block, 3)), &[5.3, 1.7], &tms, 1.0);
    eprintln!("linear fit with blocks: cond = {:.3e}", r.cond);
    assert!(r.cond < MAX_COND, "cond {:.3e}", r.cond);
    assert_eq!(f.n_parameters, 1 + 2 + 2 * tms.len());
    assert!(rel_diff(f.chi2, r.chi2) < LINEAR_REL_TOL);
    assert!(rel_diff(f.c0_mag, r.x[0]) < LINEAR_REL_TOL);
    // Offsets: the indicator coefficients (block 0 the reference, offset 0).
    assert_eq!(f.offsets.len(), 3);
    assert_eq!(f.offset_mag(0), 0.0);
    for (g, &zg) in z.iter().enumerate().skip(1) {
        let o = f.offsets.iter().find(|o| o.block == g).unwrap();
        assert!(o.fitted);
        assert!((o.offset_mag - r.x[g]).abs() < LINEAR_REL_TOL, "block {g}");
        let want_sigma = r.cov[(g, g)].sqrt();
        assert!(rel_diff(o.sigma_mag.unwrap(), want_sigma) < SIGMA_REL_TOL);
        // The true offsets within 6 sigma (sanity).
        assert!(
            (o.offset_mag - zg).abs() < SANITY_SIGMAS * want_sigma,
            "block {g}"
        );
    }
    for (i, term) in tms.iter().enumerate() {
        let tf = f.terms.iter().find(|tf| tf.term == *term).unwrap();
        let amp = r.x[3 + 2 * i].hypot(r.x[4 + 2 * i]);
        assert!(
            (tf.amplitude_mag - amp).abs() < LINEAR_REL_TOL * 0.1,
            "{term:?}"
        );
    }
    // Residuals from the reference model on the reference zero point.
    let res = f.residuals_mag(&data);
    for n in 0..t.len() {
        assert!(
            (res[n] - (mag[n] - r.model[n])).abs() < LINEAR_REL_TOL,
            "point {n}"
        );
    }
}

// ---------------------------------------------------------------------------------------------
// 2. Noise-free recovery by Levenberg-Marquardt
// ---------------------------------------------------------------------------------------------

/// Noise-free data are fitted exactly by the true parameters, so LM must land on them to the
/// rounding level of chi-square: the brief asks for 1e-9 relative in frequency. (A frequency error
/// `df` shifts the phase of term (j, k) by `2 pi j df t`, so 1e-9 relative on 5.3 c/d over
/// +-3.5 d is a phase error of at most 3 * 2 pi * 5.3e-9 * 3.5 ~ 3.5e-7 rad; the amplitude is
/// second-order in it.)
const RECOVERY_FREQ_REL_TOL: f64 = 1e-9;
/// Amplitudes and model values of the recovered series, mag (a few 1e-9 of 0.1 mag terms would
/// already be a phase error far above what 1e-9 in frequency allows).
const RECOVERY_MAG_TOL: f64 = 1e-9;

#[test]
fn noise_free_two_period_series_is_recovered_from_an_offset_start() {
    let mut rng = Pcg64Mcg::seed_from_u64(201);
    let t = reference_times(&mut rng);
    let truth = reference_series(&mut rng, 5.17);
    let mag: Vec<f64> = t.iter().map(|&t| truth.at(t)).collect();
    let data = FitData::new(&t, &mag, None).unwrap();
    let res = 1.0 / data.span_days();
    let start = [5.3 + 0.1 * res, 1.7 - 0.1 * res];
    let f = fit(&data, &start, 3, true).unwrap();
    eprintln!(
        "noise-free: {} iterations, f = {:?}, errors {:.2e} {:.2e}, chi2 {:.2e}",
        f.iterations,
        f.freqs_cpd,
        f.freqs_cpd[0] / 5.3 - 1.0,
        f.freqs_cpd[1] / 1.7 - 1.0,
        f.chi2
    );
    assert!(f.iterations > 0 && f.iterations < FIT_LM_MAX_ITERATIONS);
    assert!(rel_diff(f.freqs_cpd[0], 5.3) < RECOVERY_FREQ_REL_TOL);
    assert!(rel_diff(f.freqs_cpd[1], 1.7) < RECOVERY_FREQ_REL_TOL);
    assert!(f.sigma_freqs_cpd.iter().all(|s| (0.0..1e-9).contains(s)));
    assert_eq!(f.n_parameters, 1 + 24 + 2);
    for &(term, _, _) in &truth.coef {
        let tf = f
            .terms
            .iter()
            .find(|tf| tf.term == term)
            .expect("term present");
        assert!(
            (tf.amplitude_mag - truth.amplitude(term)).abs() < RECOVERY_MAG_TOL,
            "{term:?}: {} vs {}",
            tf.amplitude_mag,
            truth.amplitude(term)
        );
    }
    assert!((f.c0_mag - truth.c0).abs() < RECOVERY_MAG_TOL);
    // Phases too: the model at times in the gaps between nights and inside them.
    let (t_lo, t_hi) = (t[0], t[t.len() - 1]);
    for i in 0..=200 {
        let tt = t_lo + (t_hi - t_lo) * i as f64 / 200.0;
        assert!(
            (f.model_mag(tt) - truth.at(tt)).abs() < RECOVERY_MAG_TOL,
            "t = {tt}: {} vs {}",
            f.model_mag(tt),
            truth.at(tt)
        );
    }
}

#[test]
fn noise_free_single_period_series_is_recovered_from_an_offset_start() {
    let mut rng = Pcg64Mcg::seed_from_u64(202);
    let t = reference_times(&mut rng);
    let truth = Series {
        freqs: vec![24.0 / 5.5],
        t0: 3.0,
        c0: 12.3,
        coef: (1..=5)
            .map(|j| {
                let a = 0.2 / f64::from(j);
                let p = 0.7 * f64::from(j);
                (Term { j, k: 0 }, a * p.cos(), a * p.sin())
            })
            .collect(),
    };
    let mag: Vec<f64> = t.iter().map(|&t| truth.at(t)).collect();
    let data = FitData::new(&t, &mag, None).unwrap();
    let start = [truth.freqs[0] - 0.1 / data.span_days()];
    let f = fit(&data, &start, 5, true).unwrap();
    assert!(rel_diff(f.freqs_cpd[0], truth.freqs[0]) < RECOVERY_FREQ_REL_TOL);
    for &(term, _, _) in &truth.coef {
        let tf = f.terms.iter().find(|tf| tf.term == term).unwrap();
        assert!((tf.amplitude_mag - truth.amplitude(term)).abs() < RECOVERY_MAG_TOL);
    }
    for i in 0..=100 {
        let tt = t[0] + (t[t.len() - 1] - t[0]) * i as f64 / 100.0;
        assert!((f.model_mag(tt) - truth.at(tt)).abs() < RECOVERY_MAG_TOL);
    }
}

// ---------------------------------------------------------------------------------------------
// 3. Honest uncertainties
// ---------------------------------------------------------------------------------------------

/// Realisations of the pull test.
const PULL_DRAWS: usize = 40;
/// The sample mean of 40 unit-normal pulls has standard deviation `1/sqrt(40) = 0.158`; three of
/// them is 0.47, so |mean| < 0.5.
const PULL_MEAN_TOL: f64 = 0.5;
/// The sample standard deviation of 40 unit-normal draws has standard deviation
/// `~1/sqrt(2 * 40) = 0.11`; three of them is 0.34, so the pull std must lie in 1 +- 0.35.
const PULL_STD_TOL: f64 = 0.35;

#[test]
fn frequency_errors_are_honest_over_noise_realisations() {
    let mut rng = Pcg64Mcg::seed_from_u64(301);
    let t = reference_times(&mut rng);
    let truth = reference_series(&mut rng, 5.0);
    let n = t.len();
    let p = 1 + 24 + 2;
    let mut pulls = [Vec::new(), Vec::new()];
    let mut reduced = Vec::new();
    let mut amp_pulls = Vec::new();
    let strongest = truth
        .coef
        .iter()
        .map(|c| c.0)
        .max_by(|a, b| truth.amplitude(*a).total_cmp(&truth.amplitude(*b)))
        .unwrap();
    for _ in 0..PULL_DRAWS {
        // Heteroscedastic errors, quoted exactly.
        let err: Vec<f64> = t.iter().map(|_| rng.random_range(0.01..0.03)).collect();
        let mag: Vec<f64> = t
            .iter()
            .zip(&err)
            .map(|(&t, &e)| truth.at(t) + e * normal(&mut rng))
            .collect();
        let data = FitData::new(&t, &mag, Some(&err)).unwrap();
        let f = fit(&data, &truth.freqs, 3, true).unwrap();
        assert_eq!(f.n_parameters, p);
        for (q, pull) in pulls.iter_mut().enumerate() {
            assert!(f.sigma_freqs_cpd[q] > 0.0);
            pull.push((f.freqs_cpd[q] - truth.freqs[q]) / f.sigma_freqs_cpd[q]);
        }
        let tf = f.terms.iter().find(|tf| tf.term == strongest).unwrap();
        amp_pulls.push((tf.amplitude_mag - truth.amplitude(strongest)) / tf.sigma_amplitude_mag);
        reduced.push(f.reduced_chi2);
    }
    let stats = |v: &[f64]| {
        let m = v.iter().sum::<f64>() / v.len() as f64;
        let s = (v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (v.len() - 1) as f64).sqrt();
        (m, s)
    };
    for (q, v) in pulls.iter().enumerate() {
        let (m, s) = stats(v);
        eprintln!("pull f{}: mean {m:.3}, std {s:.3}", q + 1);
        assert!(m.abs() < PULL_MEAN_TOL, "f{} pull mean {m}", q + 1);
        assert!((s - 1.0).abs() < PULL_STD_TOL, "f{} pull std {s}", q + 1);
    }
    let (am, asd) = stats(&amp_pulls);
    eprintln!("pull amplitude {strongest:?}: mean {am:.3}, std {asd:.3}");
    assert!(am.abs() < PULL_MEAN_TOL);
    assert!((asd - 1.0).abs() < PULL_STD_TOL);
    // Reduced chi-square: each has sd sqrt(2/(N - p)); the mean of 40 has sd
    // sqrt(2/(40 (N - p))) (~0.013 for N ~ 290), and the bound is 4 of those.
    let (rm, _) = stats(&reduced);
    let tol = 4.0 * (2.0 / (PULL_DRAWS * (n - p)) as f64).sqrt();
    eprintln!("mean reduced chi2 {rm:.4} (tolerance {tol:.4})");
    assert!((rm - 1.0).abs() < tol, "mean reduced chi2 {rm}");
}

// ---------------------------------------------------------------------------------------------
// 4. Block zero points
// ---------------------------------------------------------------------------------------------

/// Noise-free zero points and magnitudes: exact up to the rounding of a well-conditioned solve
/// (see `LINEAR_REL_TOL`), on magnitudes of ~15 mag.
const BLOCK_TOL: f64 = 1e-9;

#[test]
fn block_zero_points_are_recovered_relative_to_the_reference_block() {
    let mut rng = Pcg64Mcg::seed_from_u64(401);
    let t = reference_times(&mut rng);
    let mut truth = reference_series(&mut rng, 5.5);
    truth.c0 = 14.2;
    let block: Vec<usize> = t
        .iter()
        .map(|&t| {
            if t < 4.0 {
                0
            } else if t < 7.0 {
                1
            } else {
                2
            }
        })
        .collect();
    let z = [0.3, -0.2, 0.0];
    let mag: Vec<f64> = t
        .iter()
        .zip(&block)
        .map(|(&t, &g)| truth.at(t) + z[g])
        .collect();
    let base = FitData::new(&t, &mag, None).unwrap();
    let res = 1.0 / base.span_days();
    let start = [5.3 - 0.05 * res, 1.7 + 0.05 * res];

    // (fit_offset, the block whose zero point is the reference level)
    let cases: [([bool; 3], usize); 3] = [
        ([true, true, true], 0),
        ([false, true, true], 0),
        ([true, false, true], 1),
    ];
    for (fit_offset, reference) in cases {
        let data = base.clone().with_groups(&block, &fit_offset).unwrap();
        assert_eq!(data.n_offsets(), 2);
        assert_eq!(data.mag(), mag, "with_groups keeps the magnitudes as given");
        for refine in [false, true] {
            let freqs = if refine { start } else { [5.3, 1.7] };
            let f = fit(&data, &freqs, 3, refine).unwrap();
            let label = format!("{fit_offset:?} refine {refine}");
            assert_eq!(
                f.n_parameters,
                1 + 2 + 24 + if refine { 2 } else { 0 },
                "{label}"
            );
            assert!(
                (f.c0_mag - (truth.c0 + z[reference])).abs() < BLOCK_TOL,
                "{label}: c0 {}",
                f.c0_mag
            );
            assert_eq!(f.offsets.len(), 3);
            for g in 0..3 {
                let o = f.offsets.iter().find(|o| o.block == g).unwrap();
                assert_eq!(o.fitted, fit_offset[g], "{label}");
                assert!(
                    (o.offset_mag - (z[g] - z[reference])).abs() < BLOCK_TOL,
                    "{label}: block {g} offset {} want {}",
                    o.offset_mag,
                    z[g] - z[reference]
                );
                assert_eq!(f.offset_mag(g), o.offset_mag);
                match (fit_offset[g], g == reference) {
                    (false, _) => assert_eq!(o.sigma_mag, None, "{label}: fixed block {g}"),
                    (true, true) => assert_eq!(o.sigma_mag, Some(0.0), "{label}: reference {g}"),
                    (true, false) => assert!(o.sigma_mag.unwrap() >= 0.0),
                }
            }
            // On the reference zero point the data are the series alone.
            let corrected = f.corrected_mag(&data);
            let residuals = f.residuals_mag(&data);
            for n in 0..t.len() {
                let want = truth.at(t[n]) + z[reference];
                assert!(
                    (corrected[n] - want).abs() < BLOCK_TOL,
                    "{label}: point {n}"
                );
                assert!(
                    (corrected[n] - f.model_mag(t[n])).abs() < BLOCK_TOL,
                    "{label}: point {n}"
                );
                assert!(residuals[n].abs() < BLOCK_TOL, "{label}: point {n}");
            }
            if refine {
                assert!(
                    rel_diff(f.freqs_cpd[0], 5.3) < RECOVERY_FREQ_REL_TOL,
                    "{label}"
                );
                assert!(
                    rel_diff(f.freqs_cpd[1], 1.7) < RECOVERY_FREQ_REL_TOL,
                    "{label}"
                );
            }
        }
    }
    // Blocks without points are not reported, and one fitted block alone has no free offset.
    let data = base
        .clone()
        .with_groups(&vec![1; t.len()], &[true, true])
        .unwrap();
    assert_eq!(data.n_offsets(), 0);
    let f = fit(&data, &[5.3, 1.7], 3, false).unwrap();
    assert_eq!(f.offsets.len(), 1);
    assert_eq!(f.offsets[0].block, 1);
    assert_eq!(f.offsets[0].offset_mag, 0.0);
}

// ---------------------------------------------------------------------------------------------
// 5. `analyze` end to end
// ---------------------------------------------------------------------------------------------

/// A frequency "found" lies within this many of its standard errors of the truth (the errors are
/// honest, see the pull test: a 3-sigma miss has probability 0.3%).
const FOUND_SIGMAS: f64 = 3.0;

/// Consecutive nights starting at 0.2 d.
fn consecutive_nights(rng: &mut Pcg64Mcg, count: usize, hours: f64, cadence_min: f64) -> Vec<f64> {
    let starts: Vec<f64> = (0..count).map(|k| 0.2 + k as f64).collect();
    nights(rng, &starts, hours, cadence_min, 0.1)
}

/// `N ln(chi2/N) + p ln N` with `p` = coefficients + zero points + frequencies, counted by hand
/// for a fit with one block.
fn bic_by_hand(chi2: f64, n: usize, order: usize, two: bool) -> f64 {
    let n_terms = if two { order * (order + 1) } else { order };
    let p = 1 + 2 * n_terms + if two { 2 } else { 1 };
    let nf = n as f64;
    nf * (chi2 / nf).ln() + p as f64 * nf.ln()
}

fn check_bic_bookkeeping(a: &Analysis) {
    let s = &a.single;
    assert!(!s.is_two_period());
    let bs = bic_by_hand(s.chi2, s.n_points, s.order, false);
    assert!(
        (s.bic - bs).abs() < BIC_REL_TOL * bs.abs().max(1.0),
        "single bic {} vs {bs}",
        s.bic
    );
    if let Some(two) = &a.two {
        assert!(two.is_two_period());
        let bt = bic_by_hand(two.chi2, two.n_points, two.order, true);
        assert!(
            (two.bic - bt).abs() < BIC_REL_TOL * bt.abs().max(1.0),
            "two bic {} vs {bt}",
            two.bic
        );
        let d = a.delta_bic.expect("delta with a two-period fit");
        assert_eq!(d, s.bic - two.bic);
        assert!((d - (bs - bt)).abs() < BIC_REL_TOL * bs.abs().max(bt.abs()));
        assert_eq!(a.single_period_rejected, d > FIT_BIC_STRONG_EVIDENCE);
        assert!(two.freqs_cpd[0] < two.freqs_cpd[1], "normalised f1 < f2");
    } else {
        assert_eq!(a.delta_bic, None);
        assert!(!a.single_period_rejected);
    }
    for c in &a.candidates {
        let f = &c.fit;
        assert!(
            f.freqs_cpd[0] < f.freqs_cpd[1],
            "candidates normalised to f1 < f2"
        );
        // After normalisation every term's frequency is still j f1 + k f2.
        for tf in &f.terms {
            let nu = f64::from(tf.term.j) * f.freqs_cpd[0] + f64::from(tf.term.k) * f.freqs_cpd[1];
            assert!(
                (tf.freq_cpd - nu).abs() < TERM_FREQ_REL_TOL * nu.abs().max(1.0),
                "{:?}",
                tf.term
            );
            assert!(
                tf.term.j > 0 || (tf.term.j == 0 && tf.term.k > 0),
                "{:?}",
                tf.term
            );
        }
    }
    for w in a.candidates.windows(2) {
        assert!(w[0].rank_bic <= w[1].rank_bic, "candidates best first");
    }
    for c in &a.candidates {
        assert!(
            c.rank_bic <= c.fit.bic,
            "the rank BIC is the better of the two"
        );
    }
}

/// A principal-axis rotator, P = 7 h, double-peaked (2nd harmonic dominant, 0.15 mag, so 0.3 mag
/// peak to peak) with small odd harmonics that make the two halves differ; 5 nights of 6 h,
/// noise 0.01 mag.
#[test]
fn analyze_principal_axis_double_peaked() {
    principal_axis_case(501);
}

fn principal_axis_case(seed: u64) {
    let clock = Instant::now();
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let t = consecutive_nights(&mut rng, 5, 6.0, 5.0);
    let f0 = 24.0 / 7.0;
    let truth = Series {
        freqs: vec![f0],
        t0: 0.0,
        c0: 16.0,
        coef: vec![
            (Term { j: 1, k: 0 }, 0.025, 0.01),
            (Term { j: 2, k: 0 }, 0.15, 0.0),
            (Term { j: 3, k: 0 }, 0.0, 0.015),
            (Term { j: 4, k: 0 }, 0.02, 0.02),
        ],
    };
    let sigma = 0.01;
    let mag: Vec<f64> = t
        .iter()
        .map(|&t| truth.at(t) + sigma * normal(&mut rng))
        .collect();
    let err = vec![sigma; t.len()];
    let data = FitData::new(&t, &mag, Some(&err)).unwrap();
    let a = analyze(&data, &SearchOptions::default(), &NoProgress).unwrap();
    let s = &a.single;
    eprintln!(
        "PA rotator ({} points, {:.2} s): single f = {:.6} +- {:.2e} (order {}), P = {:.5} h, \
         delta BIC {:?}, two {:?}, bases {:?}",
        t.len(),
        clock.elapsed().as_secs_f64(),
        s.freqs_cpd[0],
        s.sigma_freqs_cpd[0],
        s.order,
        24.0 * s.period_days(0),
        a.delta_bic,
        a.two.as_ref().map(|f| f.freqs_cpd.clone()),
        a.bases_cpd
    );
    assert!(!a.single_period_rejected);
    // The 3-sigma check is only meaningful if sigma is small: over 4.3 d the resolution is 0.23 c/d
    // and a 0.3 mag signal at S/N ~ 30 per point locates its phase to well under 1e-3 of f.
    assert!(s.sigma_freqs_cpd[0] > 0.0 && s.sigma_freqs_cpd[0] < 1e-3 * f0);
    assert!(
        (s.freqs_cpd[0] - f0).abs() < FOUND_SIGMAS * s.sigma_freqs_cpd[0],
        "f = {} vs {f0}",
        s.freqs_cpd[0]
    );
    // Double-peaked at 7 h: the monomodal rule has nothing to do.
    assert!(a.single_monomodal.is_none());
    assert_eq!(s.maxima_per_cycle().0, 2);
    // The errors are quoted exactly and the truth is in the model (order 4): the reduced
    // chi-square has sd sqrt(2/(N - p)); allow 4 of them.
    let dof = (s.n_points - s.n_parameters) as f64;
    assert!((s.reduced_chi2 - 1.0).abs() < 4.0 * (2.0 / dof).sqrt());
    check_bic_bookkeeping(&a);
}

/// The symmetric double-peaked lightcurve (even harmonics only) is fitted best at twice the
/// frequency, single-peaked with 0.3 mag peak to peak: the monomodal rule must double the period
/// back to 7 h and keep the half-period fit.
#[test]
fn analyze_symmetric_double_peaked_is_doubled_back() {
    symmetric_case(502);
}

fn symmetric_case(seed: u64) {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let t = consecutive_nights(&mut rng, 5, 6.0, 5.0);
    let f0 = 24.0 / 7.0;
    let truth = Series {
        freqs: vec![f0],
        t0: 0.0,
        c0: 16.0,
        coef: vec![
            (Term { j: 2, k: 0 }, 0.15, 0.0),
            (Term { j: 4, k: 0 }, 0.02, 0.02),
        ],
    };
    let sigma = 0.01;
    let mag: Vec<f64> = t
        .iter()
        .map(|&t| truth.at(t) + sigma * normal(&mut rng))
        .collect();
    let data = FitData::new(&t, &mag, Some(&vec![sigma; t.len()])).unwrap();
    let a = analyze(&data, &SearchOptions::default(), &NoProgress).unwrap();
    let s = &a.single;
    let mono = a
        .single_monomodal
        .as_ref()
        .expect("the half-period fit is kept");
    eprintln!(
        "symmetric: single P = {:.5} h (order {}), monomodal P = {:.5} h, amplitude {:.3}",
        24.0 * s.period_days(0),
        s.order,
        24.0 * mono.period_days(0),
        mono.maxima_per_cycle().1
    );
    let (maxima, amp) = mono.maxima_per_cycle();
    assert_eq!(maxima, 1);
    assert!(amp > MONOMODAL_MAX_AMPLITUDE_MAG);
    assert!((mono.freqs_cpd[0] - 2.0 * f0).abs() < FOUND_SIGMAS * mono.sigma_freqs_cpd[0]);
    assert!((s.freqs_cpd[0] - f0).abs() < FOUND_SIGMAS * s.sigma_freqs_cpd[0]);
    assert_eq!(s.maxima_per_cycle().0, 2);
    assert!(!a.single_period_rejected);
    check_bic_bookkeeping(&a);
}

/// A tumbler: f1 = 0.126 * 24 and f2 = 0.135 * 24 c/d (2 resolutions apart over the 9.3-day
/// span), 0.5 mag peak to peak in terms up to order 4, 10 nights of 8 h, noise 0.02 mag.
#[test]
fn analyze_two_period_tumbler() {
    tumbler_case(503);
}

fn tumbler_case(seed: u64) {
    let clock = Instant::now();
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let t = consecutive_nights(&mut rng, 10, 8.0, 10.0);
    let (f1, f2) = (0.126 * 24.0, 0.135 * 24.0);
    let truth = Series {
        freqs: vec![f1, f2],
        t0: 0.0,
        c0: 17.0,
        coef: vec![
            (Term { j: 2, k: 0 }, 0.16, 0.04),
            (Term { j: 0, k: 2 }, -0.05, 0.11),
            (Term { j: 1, k: 1 }, 0.05, -0.03),
            (Term { j: 1, k: -1 }, 0.04, 0.03),
            (Term { j: 2, k: 2 }, 0.02, 0.02),
            (Term { j: 1, k: 0 }, 0.0, 0.03),
        ],
    };
    let sigma = 0.02;
    let mag: Vec<f64> = t
        .iter()
        .map(|&t| truth.at(t) + sigma * normal(&mut rng))
        .collect();
    let data = FitData::new(&t, &mag, Some(&vec![sigma; t.len()])).unwrap();
    let ptp = {
        let v: Vec<f64> = (0..20000)
            .map(|i| truth.at(10.0 * i as f64 / 20000.0))
            .collect();
        v.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
            - v.iter().cloned().fold(f64::INFINITY, f64::min)
    };
    let a = analyze(&data, &SearchOptions::default(), &NoProgress).unwrap();
    eprintln!(
        "tumbler ({} points, ptp {ptp:.3} mag, {:.2} s): single f = {:.5}, delta BIC {:?}, \
         pairs {}, bases {:?}",
        t.len(),
        clock.elapsed().as_secs_f64(),
        a.single.freqs_cpd[0],
        a.delta_bic,
        a.pairs_scanned,
        a.bases_cpd
    );
    for c in &a.candidates {
        eprintln!(
            "  candidate {:?} +- {:?} order {} bic {:.1} (seed {:?})",
            c.fit.freqs_cpd, c.fit.sigma_freqs_cpd, c.fit.order, c.fit.bic, c.seed_cpd
        );
    }
    assert!(a.single_period_rejected);
    let near = |fit: &tumble::fitting::Fit| {
        (fit.freqs_cpd[0] - f1).abs() < FOUND_SIGMAS * fit.sigma_freqs_cpd[0]
            && (fit.freqs_cpd[1] - f2).abs() < FOUND_SIGMAS * fit.sigma_freqs_cpd[1]
    };
    assert!(
        a.candidates.iter().any(|c| near(&c.fit)),
        "no candidate within {FOUND_SIGMAS} sigma of ({f1}, {f2})"
    );
    let two = a.two.as_ref().unwrap();
    eprintln!(
        "  two: {:?} +- {:?} order {}, reduced chi2 {:.3}",
        two.freqs_cpd, two.sigma_freqs_cpd, two.order, two.reduced_chi2
    );
    check_bic_bookkeeping(&a);
}

// ---------------------------------------------------------------------------------------------
// 6. Maxima per cycle
// ---------------------------------------------------------------------------------------------

/// Peak-to-peak amplitude of `sum A_h cos(h phi + p_h)`, by dense sampling (1e5 phases: the
/// sampling error is far below `ptp_sampling_bound`).
fn ptp_dense(coef: &[(i32, f64, f64)]) -> f64 {
    let m: Vec<f64> = (0..100_000)
        .map(|i| {
            let x = TAU * i as f64 / 100_000.0;
            coef.iter()
                .map(|&(h, a, p)| a * (f64::from(h) * x + p).cos())
                .sum()
        })
        .collect();
    m.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
        - m.iter().cloned().fold(f64::INFINITY, f64::min)
}

/// The library samples 720 phases: an extremum is at most half a step (1/1440 cycle) from a
/// sample, where the curve differs from the extremum by at most `max|m''| d^2 / 2` with
/// `max|m''| <= sum A_h (2 pi h)^2`; both extremes can be missed.
fn ptp_sampling_bound(coef: &[(i32, f64, f64)]) -> f64 {
    let d = 1.0 / 1440.0;
    let m2: f64 = coef
        .iter()
        .map(|&(h, a, _)| a.abs() * (TAU * f64::from(h)).powi(2))
        .sum();
    2.0 * 0.5 * m2 * d * d + 1e-12
}

/// Fit noiseless `sum A_h cos(2 pi h f (t - 0.37) + p_h)` at the base frequency `f`, order
/// `max h`, frequencies fixed.
fn maxima_of(coef: &[(i32, f64, f64)]) -> (usize, f64) {
    let mut rng = Pcg64Mcg::seed_from_u64(601);
    let t = nights(&mut rng, &[0.0, 1.0, 2.0], 7.0, 4.0, 0.0);
    let f = 2.7;
    let mag: Vec<f64> = t
        .iter()
        .map(|&t| {
            13.0 + coef
                .iter()
                .map(|&(h, a, p)| a * (TAU * f64::from(h) * f * (t - 0.37) + p).cos())
                .sum::<f64>()
        })
        .collect();
    let data = FitData::new(&t, &mag, None).unwrap();
    let order = coef.iter().map(|c| c.0).max().unwrap() as usize;
    let fitted = fit(&data, &[f], order, false).unwrap();
    let (count, amp) = fitted.maxima_per_cycle();
    let want = ptp_dense(coef);
    assert!(
        (amp - want).abs() < ptp_sampling_bound(coef),
        "{coef:?}: amplitude {amp} vs {want}"
    );
    (count, amp)
}

#[test]
fn maxima_per_cycle_counts_brightness_maxima() {
    assert_eq!(maxima_of(&[(1, 0.2, 0.0)]).0, 1);
    assert_eq!(maxima_of(&[(1, 0.03, 0.5), (2, 0.2, 0.0)]).0, 2);
    assert_eq!(maxima_of(&[(3, 0.1, 1.0)]).0, 3);
    // m = cos x + b cos 2x: for b > 1/4 two equal brightness maxima (magnitude minima) at
    // cos x = -1/(4b), m = -b - 1/(8b), separated by a faint bump at x = pi, m = b - 1; the bump's
    // prominence is 2b - 1 + 1/(8b) against the peak to peak 1 + 2b + 1/(8b). The library ignores
    // bumps under 10% of the peak to peak: b = 0.46 gives 8.7% (one maximum), b = 0.5 11.1% (two).
    for (b, want) in [(0.46_f64, 1), (0.5, 2), (0.3, 1), (0.8, 2)] {
        let prominence = 2.0 * b - 1.0 + 1.0 / (8.0 * b);
        let ptp = 1.0 + 2.0 * b + 1.0 / (8.0 * b);
        let frac = prominence / ptp;
        assert!(
            (frac - 0.1).abs() > 0.01,
            "b = {b} too close to the 10% threshold"
        );
        assert_eq!(want, if frac > 0.1 { 2 } else { 1 });
        let (count, amp) = maxima_of(&[(1, 0.1, 0.0), (2, 0.1 * b, 0.0)]);
        let bound = ptp_sampling_bound(&[(1, 0.1, 0.0), (2, 0.1 * b, 0.0)]);
        assert!(
            (amp - 0.1 * ptp).abs() < bound,
            "b = {b}: {amp} vs {}",
            0.1 * ptp
        );
        assert_eq!(
            count,
            want,
            "b = {b} (bump {:.1}% of the amplitude)",
            100.0 * frac
        );
    }
}

// ---------------------------------------------------------------------------------------------
// 7. Degeneracy measure and BIC
// ---------------------------------------------------------------------------------------------

/// The design's column frequencies `|j f1 + k f2|` over `|j| + |k| <= order` (each pair of signs,
/// which name the same sinusoid) and the constant's 0: the smallest gap between two distinct
/// columns.
fn min_combination_brute(f1: f64, f2: f64, order: usize) -> f64 {
    let m = order as i32;
    let mut cols: Vec<((i32, i32), f64)> = vec![((0, 0), 0.0)];
    for j in -m..=m {
        for k in -m..=m {
            if j.abs() + k.abs() > m || (j, k) == (0, 0) {
                continue;
            }
            // (j, k) and (-j, -k) are one column.
            let key = if j > 0 || (j == 0 && k > 0) {
                (j, k)
            } else {
                (-j, -k)
            };
            if !cols.iter().any(|(c, _)| *c == key) {
                cols.push((key, (f64::from(j) * f1 + f64::from(k) * f2).abs()));
            }
        }
    }
    let mut best = f64::INFINITY;
    for (i, (_, a)) in cols.iter().enumerate() {
        for (_, b) in &cols[i + 1..] {
            best = best.min((a - b).abs());
        }
    }
    best
}

#[test]
fn min_combination_matches_brute_force() {
    let mut rng = Pcg64Mcg::seed_from_u64(701);
    for _ in 0..300 {
        let f1 = rng.random_range(0.05..20.0);
        let f2 = rng.random_range(0.05..20.0);
        let order = rng.random_range(1..=6);
        // The two routes round differently (sums of up to 2 order terms of size <= 20 order).
        let (lib, brute) = (
            min_combination_cpd(f1, f2, order),
            min_combination_brute(f1, f2, order),
        );
        assert!(
            (lib - brute).abs() <= 64.0 * EPS * (f1 + f2) * order as f64,
            "{f1} {f2} {order}: {lib} vs {brute}"
        );
    }
    // Exact resonances: 2 f1 = f2 puts (2, 0) on (0, 1) from order 2; 3 f1 = 2 f2 puts (3, 0) on
    // (0, 2) from order 3.
    assert_eq!(min_combination_cpd(1.0, 2.0, 1), 1.0);
    assert_eq!(min_combination_cpd(1.0, 2.0, 2), 0.0);
    assert_eq!(min_combination_cpd(2.0, 3.0, 2), 1.0);
    assert_eq!(min_combination_cpd(2.0, 3.0, 3), 0.0);
    // The reference case of the fixed-frequency tests: |5.3 - 3 * 1.7| = 0.2 at order 3.
    assert!((min_combination_cpd(5.3, 1.7, 3) - 0.2).abs() < TERM_FREQ_REL_TOL);
}

#[test]
fn bic_matches_its_formula() {
    // 10 ln(12.5/10) + 3 ln 10 and 7 ln(0.3/7) + 4 ln 7, evaluated in Python; the two sides
    // differ by a few roundings of terms up to ~20 in size (8 eps each, generously).
    assert!((bic(12.5, 10, 3) - 9.139190792124236).abs() < 8.0 * EPS * 10.0);
    assert!((bic(0.3, 7, 4) - -14.26554007744749).abs() < 8.0 * EPS * 20.0);
    // A reported fit: N ln(chi2/N) + p ln N with p = 1 + 2 order + 1 counted by hand.
    let t: Vec<f64> = (0..40)
        .map(|i| 0.013 * i as f64 + if i >= 20 { 1.0 } else { 0.0 })
        .collect();
    let mut rng = Pcg64Mcg::seed_from_u64(702);
    let mag: Vec<f64> = t
        .iter()
        .map(|&t| 0.1 * (TAU * 3.1 * t).cos() + 0.01 * normal(&mut rng))
        .collect();
    let data = FitData::new(&t, &mag, None).unwrap();
    let f = fit(&data, &[3.1], 2, true).unwrap();
    assert_eq!(f.n_parameters, 6);
    let n = 40.0_f64;
    let want = n * (f.chi2 / n).ln() + 6.0 * n.ln();
    assert!((f.bic - want).abs() < BIC_REL_TOL * want.abs().max(1.0));
}

// ---------------------------------------------------------------------------------------------
// 8. Errors
// ---------------------------------------------------------------------------------------------

#[test]
fn bad_input_gives_typed_errors() {
    let t = [0.0, 0.1, 0.2, 0.3, 0.4, 0.5];
    let m = [1.0, 1.1, 0.9, 1.0, 1.2, 0.8];
    let e = [0.01; 6];
    assert!(matches!(
        FitData::new(&t, &m[..5], None),
        Err(FitError::LengthMismatch {
            times: 6,
            mags: 5,
            what: "magnitudes",
            ..
        })
    ));
    assert!(matches!(
        FitData::new(&t, &m, Some(&e[..4])),
        Err(FitError::LengthMismatch {
            times: 6,
            mags: 6,
            other: 4,
            what: "errors"
        })
    ));
    let mut tn = t;
    tn[3] = f64::NAN;
    assert!(matches!(
        FitData::new(&tn, &m, None),
        Err(FitError::InvalidValue {
            column: "time",
            index: 3,
            ..
        })
    ));
    let mut mn = m;
    mn[2] = f64::INFINITY;
    assert!(matches!(
        FitData::new(&t, &mn, None),
        Err(FitError::InvalidValue {
            column: "mag",
            index: 2,
            ..
        })
    ));
    mn[2] = f64::NAN;
    assert!(matches!(
        FitData::new(&t, &mn, None),
        Err(FitError::InvalidValue {
            column: "mag",
            index: 2,
            ..
        })
    ));
    for bad in [0.0, -0.01, f64::NAN, f64::INFINITY] {
        let mut en = e;
        en[4] = bad;
        assert!(
            matches!(
                FitData::new(&t, &m, Some(&en)),
                Err(FitError::InvalidValue {
                    column: "mag_err",
                    index: 4,
                    ..
                })
            ),
            "error {bad}"
        );
    }
    assert!(matches!(
        FitData::new(&[2.0; 6], &m, None),
        Err(FitError::ZeroSpan)
    ));
    assert!(matches!(
        FitData::new(&[1.0], &[1.0], None),
        Err(FitError::TooFewPoints { points: 1, .. })
    ));
    assert!(matches!(
        FitData::new(&[], &[], None),
        Err(FitError::TooFewPoints { points: 0, .. })
    ));
    let data = FitData::new(&t, &m, None).unwrap();
    assert!(matches!(
        data.clone().with_groups(&[0, 0, 1], &[true, true]),
        Err(FitError::LengthMismatch {
            other: 3,
            what: "block indices",
            ..
        })
    ));
    assert!(matches!(
        data.clone().with_groups(&[0, 0, 1, 1, 2, 0], &[true, true]),
        Err(FitError::InvalidValue {
            column: "block index",
            index: 4,
            ..
        })
    ));

    for order in [0, 33] {
        assert!(
            matches!(
                fit(&data, &[2.0], order, false),
                Err(FitError::InvalidParameter { name: "order", .. })
            ),
            "order {order}"
        );
    }
    for f in [-1.0, 0.0, f64::NAN, f64::INFINITY] {
        assert!(
            matches!(
                fit(&data, &[2.0, f], 1, false),
                Err(FitError::InvalidParameter {
                    name: "frequency (c/d)",
                    ..
                })
            ),
            "frequency {f}"
        );
    }
    assert!(matches!(
        fit(&data, &[], 1, false),
        Err(FitError::InvalidParameter {
            name: "number of base frequencies",
            ..
        })
    ));
    assert!(matches!(
        fit(&data, &[1.0, 2.0, 3.0], 1, false),
        Err(FitError::InvalidParameter {
            name: "number of base frequencies",
            ..
        })
    ));
    // 6 points: order 2 has 5 linear parameters (fits), 6 with the frequency (does not: N > p
    // is required); order 3 has 7.
    assert!(fit(&data, &[1.3], 2, false).is_ok());
    assert!(matches!(
        fit(&data, &[1.3], 2, true),
        Err(FitError::TooFewPoints {
            points: 6,
            parameters: 6
        })
    ));
    assert!(matches!(
        fit(&data, &[1.3], 3, false),
        Err(FitError::TooFewPoints {
            points: 6,
            parameters: 7
        })
    ));
    // Two periods, order 1: terms (0, 1) and (1, 0), 5 linear parameters, 7 with the frequencies
    // (1.3 and 3.6 c/d are 2.3 c/d apart, beyond half the resolution 1/(0.5 d)).
    assert!(fit(&data, &[1.3, 3.6], 1, false).is_ok());
    assert!(matches!(
        fit(&data, &[1.3, 3.6], 1, true),
        Err(FitError::TooFewPoints {
            points: 6,
            parameters: 7
        })
    ));

    // Search options out of range.
    let mut rng = Pcg64Mcg::seed_from_u64(801);
    let tt = consecutive_nights(&mut rng, 2, 4.0, 10.0);
    let mm: Vec<f64> = tt.iter().map(|&t| (TAU * 3.0 * t).cos()).collect();
    let d = FitData::new(&tt, &mm, None).unwrap();
    let bad_opts = [
        SearchOptions {
            order: 1,
            ..SearchOptions::default()
        },
        SearchOptions {
            search_order: 5,
            ..SearchOptions::default()
        },
        SearchOptions {
            single_max_order: 0,
            ..SearchOptions::default()
        },
        SearchOptions {
            fmax_cpd: Some(-1.0),
            ..SearchOptions::default()
        },
        SearchOptions {
            fmin_cpd: Some(60.0),
            fmax_cpd: Some(50.0),
            ..SearchOptions::default()
        },
        SearchOptions {
            seed_peaks: 0,
            ..SearchOptions::default()
        },
        SearchOptions {
            max_candidates: 0,
            ..SearchOptions::default()
        },
        SearchOptions {
            box_half_width_resolutions: 0.0,
            ..SearchOptions::default()
        },
        SearchOptions {
            box_step_resolutions: 2.0,
            ..SearchOptions::default()
        },
        SearchOptions {
            single_refined: 0,
            ..SearchOptions::default()
        },
        SearchOptions {
            pairs_refined: 0,
            ..SearchOptions::default()
        },
        SearchOptions {
            residual_seeds: 11,
            ..SearchOptions::default()
        },
    ];
    for o in &bad_opts {
        assert!(
            matches!(
                analyze(&d, o, &NoProgress),
                Err(FitError::InvalidParameter { .. })
            ),
            "{o:?}"
        );
    }
}

/// SUSPECTED LIBRARY BUG (left failing, ignored): `fit` at base frequencies that are degenerate
/// over the span but not bit-identical returns `Ok` with meaningless numbers instead of
/// `FitError::Singular`. Here `|f2 - f1| = 1e-9` c/d against a resolution `1/T` of 0.16 c/d
/// (6e-9 resolutions; `analyze` rejects anything under `FIT_MIN_COMBINATION_RESOLUTIONS = 0.5`):
/// the SVD's cut-off `smax N eps` keeps the ~1e-9 singular value, so the two terms get cancelling
/// amplitudes of 6.5e4 mag; `try_inverse` of the near-singular `J^T J` succeeds, the
/// delta-method variance from it comes out <= 0 (the inverse is not positive semi-definite to
/// rounding), and `term_fits` clamps it (`var.max(0.0)`) to a standard error of exactly 0, so `snr = inf` and both 6.5e4-mag terms are flagged `significant`. Either the error
/// `Singular` (e.g. `min_combination_cpd(f1, f2, order) < FIT_MIN_COMBINATION_RESOLUTIONS / T`
/// checked in `fit` as in `analyze`, or a relative singular-value cut-off) or at least a
/// non-zero / NaN standard error would be honest.
#[test]
fn near_degenerate_frequencies_are_reported_not_fitted() {
    let mut rng = Pcg64Mcg::seed_from_u64(9);
    let t = reference_times(&mut rng);
    let mag: Vec<f64> = t
        .iter()
        .map(|&t| 0.1 * (TAU * 2.0 * t).cos() + 0.01 * normal(&mut rng))
        .collect();
    let data = FitData::new(&t, &mag, None).unwrap();
    match fit(&data, &[2.0, 2.0 + 1e-9], 1, false) {
        Err(FitError::Singular { .. }) => {}
        Err(e) => panic!("unexpected error {e:?}"),
        Ok(f) => {
            for tf in &f.terms {
                assert!(
                    !(tf.sigma_amplitude_mag == 0.0 && tf.amplitude_mag > 0.0),
                    "{:?}: amplitude {:.3e} mag with sigma 0 (snr {}, significant {})",
                    tf.term,
                    tf.amplitude_mag,
                    tf.snr,
                    tf.significant
                );
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// 9. Red noise
// ---------------------------------------------------------------------------------------------

/// AR(1) noise of unit marginal variance and lag-1 correlation `rho` over consecutive points,
/// restarted at each night.
fn ar1(rng: &mut Pcg64Mcg, t: &[f64], rho: f64) -> Vec<f64> {
    let mut out = Vec::with_capacity(t.len());
    let mut x = normal(rng);
    for i in 0..t.len() {
        if i > 0 && t[i] - t[i - 1] > 0.2 {
            x = normal(rng);
        } else if i > 0 {
            x = rho * x + (1.0 - rho * rho).sqrt() * normal(rng);
        }
        out.push(x);
    }
    out
}

/// Pull widths of the frequency over realisations, against the independent truth of the
/// simulation: with white noise `beta` stays near 1; with AR(1) noise (rho = 0.9, correlation
/// length ~10 points) the plain standard errors are too small by a factor of about 2 (measured:
/// pull RMS 2.0), and the red-noise factor brings the pull width back near 1 (measured 0.79: the
/// time-averaging estimate is conservative). Tolerances: 40 draws fix a pull width to ~11%
/// (1/sqrt(80)), i.e. 3 sigma ~ 0.35; beta itself is an estimate good to ~25% (8+ bins per
/// size), so the inflated pulls are required within [0.6, 1.4] and the plain ones to exceed
/// 1 + 0.35 + 0.25 = 1.6.
#[test]
fn red_noise_factor_restores_honest_errors() {
    let mut rng = Pcg64Mcg::seed_from_u64(9001);
    // 8 nights x 6 h at 5 min: 576 points.
    let t: Vec<f64> = (0..8)
        .flat_map(|night| (0..72).map(move |i| f64::from(night) + f64::from(i) * 5.0 / 1440.0))
        .collect();
    let f_true = 24.0 / 5.3;
    let signal = |t: f64| 0.2 * (2.0 * TAU * f_true * t).cos() + 0.05 * (TAU * f_true * t).sin();
    let (mut plain, mut inflated, mut betas_white, mut betas_red) =
        (vec![], vec![], vec![], vec![]);
    for _ in 0..PULL_DRAWS {
        let white: Vec<f64> = t
            .iter()
            .map(|&t| signal(t) + 0.01 * normal(&mut rng))
            .collect();
        let d = FitData::new(&t, &white, Some(&vec![0.01; t.len()])).unwrap();
        let f = fit(&d, &[f_true], 2, true).unwrap();
        betas_white.push(f.red_noise_beta(&d));
        let noise = ar1(&mut rng, &t, 0.9);
        let red: Vec<f64> = t
            .iter()
            .zip(&noise)
            .map(|(&t, n)| signal(t) + 0.01 * n)
            .collect();
        let d = FitData::new(&t, &red, Some(&vec![0.01; t.len()])).unwrap();
        let f = fit(&d, &[f_true], 2, true).unwrap();
        let sigma = f.sigma_freqs_cpd[0];
        plain.push((f.freqs_cpd[0] - f_true) / sigma);
        let g = f.clone().with_red_noise(&d);
        betas_red.push(g.red_noise_beta);
        assert!((g.sigma_freqs_cpd[0] / sigma - g.red_noise_beta).abs() < 1e-12);
        inflated.push((g.freqs_cpd[0] - f_true) / g.sigma_freqs_cpd[0]);
    }
    let rms = |v: &[f64]| (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt();
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    eprintln!(
        "beta white {:.3}, beta red {:.3}; pull rms plain {:.3}, inflated {:.3}",
        mean(&betas_white),
        mean(&betas_red),
        rms(&plain),
        rms(&inflated)
    );
    assert!(
        mean(&betas_white) < 1.15,
        "white noise: beta {}",
        mean(&betas_white)
    );
    assert!(rms(&plain) > 1.6, "plain pulls {}", rms(&plain));
    let w = rms(&inflated);
    assert!((0.6..=1.4).contains(&w), "inflated pulls {w}");
}

/// The global scan finds a pair that no seed points to: the same tumbler as
/// `analyze_two_period_tumbler`, but the only seed is a base far from both frequencies
/// (`seed_peaks = 0`, one extra seed at 1 c/d, no line seeds), so the seeded search alone cannot reach the truth
/// and the global scan up to 4 c/d must.
#[test]
fn global_scan_finds_an_unseeded_pair() {
    let mut rng = Pcg64Mcg::seed_from_u64(504);
    let t = consecutive_nights(&mut rng, 10, 8.0, 10.0);
    let (f1, f2) = (0.126 * 24.0, 0.135 * 24.0);
    let mag: Vec<f64> = t
        .iter()
        .map(|&t| {
            let (a, b) = (TAU * f1 * t, TAU * f2 * t);
            17.0 + 0.16 * (2.0 * a).cos()
                + 0.11 * (2.0 * b).sin()
                + 0.05 * (a + b).cos()
                + 0.04 * (a - b).sin()
                + 0.02 * normal(&mut rng)
        })
        .collect();
    let data = FitData::new(&t, &mag, Some(&vec![0.02; t.len()])).unwrap();
    let seeded = SearchOptions {
        seed_peaks: 0,
        extra_seeds_cpd: vec![1.0],
        line_seeds: false,
        ..SearchOptions::default()
    };
    let a = analyze(&data, &seeded, &NoProgress).unwrap();
    assert!(a.candidates.is_empty(), "one seed makes no pair");
    assert_eq!(a.global_evaluations, 0);
    let global = SearchOptions {
        global_scan: true,
        global_fmax_cpd: Some(4.0),
        ..seeded
    };
    let a = analyze(&data, &global, &NoProgress).unwrap();
    assert!(a.global_evaluations > 1000);
    let best = &a.candidates[0].fit;
    eprintln!(
        "global scan: best {:?} +- {:?}",
        best.freqs_cpd, best.sigma_freqs_cpd
    );
    assert!(
        (best.freqs_cpd[0] - f1).abs() < FOUND_SIGMAS * best.sigma_freqs_cpd[0]
            && (best.freqs_cpd[1] - f2).abs() < FOUND_SIGMAS * best.sigma_freqs_cpd[1],
        "best {:?}, truth ({f1}, {f2})",
        best.freqs_cpd
    );
    assert!(a.single_period_rejected);
}

/// A strong single period, and a weak second period whose lines the periodogram's strongest
/// peak does not name: seeded by one peak (a base and its half, which make no usable pair) and
/// no prewhitened lines, the search has no pair to try and keeps one
/// period. One peak of the single fit's residuals, paired with its frequency, finds the second
/// period.
#[test]
fn residual_seeds_find_a_second_period_the_seed_peaks_miss() {
    let mut rng = Pcg64Mcg::seed_from_u64(4242);
    let t = consecutive_nights(&mut rng, 8, 6.0, 10.0);
    // A double-peaked rotation at 1.55 c/d (its strongest line at 3.1 c/d) and a weak second
    // period at 1.37 c/d with a combination line.
    let (f1, f2) = (1.55, 1.37);
    let mag: Vec<f64> = t
        .iter()
        .map(|&t| {
            0.20 * (TAU * 2.0 * f1 * t).cos()
                + 0.03 * (TAU * f1 * t + 0.4).cos()
                + 0.05 * (TAU * f2 * t + 1.0).cos()
                + 0.03 * (TAU * (2.0 * f1 + f2) * t + 2.0).cos()
                + 0.004 * rng.sample::<f64, _>(StandardNormal)
        })
        .collect();
    let err = vec![0.004; t.len()];
    let data = FitData::new(&t, &mag, Some(&err)).unwrap();
    let base = SearchOptions {
        seed_peaks: 1,
        line_seeds: false,
        ..SearchOptions::default()
    };
    let without = tumble::fitting::analyze(&data, &base, &NoProgress).unwrap();
    assert!(!without.single_period_rejected, "{:?}", without.delta_bic);
    let with = tumble::fitting::analyze(
        &data,
        &SearchOptions {
            residual_seeds: 2,
            ..base
        },
        &NoProgress,
    )
    .unwrap();
    assert!(with.single_period_rejected, "{:?}", with.delta_bic);
    let two = with.two.as_ref().unwrap();
    // The pair spans the lattice of (f2, f1): each true frequency an integer combination of the
    // fitted pair, to well within a resolution element.
    let res = 1.0 / data.span_days();
    for truth in [f1, f2] {
        let on = (-3i32..=3).any(|a| {
            (-3i32..=3).any(|b| {
                (f64::from(a) * two.freqs_cpd[0] + f64::from(b) * two.freqs_cpd[1] - truth).abs()
                    < 0.05 * res
            })
        });
        assert!(on, "{truth} is not on the lattice of {:?}", two.freqs_cpd);
    }
}

/// Refining the best `pairs_refined` starts, with the bound above their number, is the search
/// that refines all: the same analysis, bit for bit (the choice keeps the starts' order).
#[test]
fn refining_every_start_by_count_is_the_default_search() {
    let mut rng = Pcg64Mcg::seed_from_u64(77);
    let t = consecutive_nights(&mut rng, 5, 6.0, 10.0);
    let mag: Vec<f64> = t
        .iter()
        .map(|&t| {
            0.2 * (TAU * 2.3 * t).cos()
                + 0.1 * (TAU * 3.9 * t + 0.5).cos()
                + 0.05 * (TAU * 6.2 * t + 1.5).cos()
                + 0.005 * rng.sample::<f64, _>(StandardNormal)
        })
        .collect();
    let data = FitData::new(&t, &mag, None).unwrap();
    let all = tumble::fitting::analyze(&data, &SearchOptions::default(), &NoProgress).unwrap();
    assert!(all.pairs_scanned > 1);
    let by_count = SearchOptions {
        pairs_refined: 10_000,
        single_refined: 10_000,
        ..SearchOptions::default()
    };
    let counted = tumble::fitting::analyze(&data, &by_count, &NoProgress).unwrap();
    // Relation seeds are ranked by their own chi-square when counted, last when not: with
    // every start refined the order of the candidates is the same.
    assert_eq!(counted, all);
    // One refined start: at most one candidate from the box scans and relations.
    let one = SearchOptions {
        pairs_refined: 1,
        ..SearchOptions::default()
    };
    let single_start = tumble::fitting::analyze(&data, &one, &NoProgress).unwrap();
    assert!(single_start.candidates.len() <= 1);
    assert_eq!(single_start.single, all.single);
}

/// Prewhitening stopped after `k` lines finds the first `k` lines of the full run: each line is
/// found in the residuals of the joint fit of the lines before it.
#[test]
fn prewhitening_at_most_k_lines_finds_the_first_k() {
    let mut rng = Pcg64Mcg::seed_from_u64(9);
    let t = consecutive_nights(&mut rng, 6, 6.0, 10.0);
    let freqs = [1.7, 2.9, 4.4, 5.3, 7.1];
    let mag: Vec<f64> = t
        .iter()
        .map(|&t| {
            freqs
                .iter()
                .enumerate()
                .map(|(i, &f)| 0.2 / (i + 1) as f64 * (TAU * f * t + i as f64).cos())
                .sum::<f64>()
                + 0.003 * rng.sample::<f64, _>(StandardNormal)
        })
        .collect();
    let data = FitData::new(&t, &mag, None).unwrap();
    let full = tumble::fitting::lines::prewhiten(&data, 0.5, 10.0);
    assert!(full.len() >= 5, "{}", full.len());
    for k in [1, 3] {
        let some = tumble::fitting::lines::prewhiten_at_most(&data, 0.5, 10.0, k);
        assert_eq!(some.len(), k);
        for l in &some {
            assert!(
                full.iter().any(|m| m.freq_cpd == l.freq_cpd),
                "{} not among {:?}",
                l.freq_cpd,
                full.iter().map(|m| m.freq_cpd).collect::<Vec<_>>()
            );
        }
    }
}

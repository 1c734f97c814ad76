//! The generalised (floating-mean, weighted) Lomb-Scargle periodogram of Zechmeister & Kürster
//! (2009, A&A 496, 577), with astropy's four normalisations and Baluev's (2008) false-alarm bound.
//!
//! # Definition
//! With weights `w_i = (1/sigma_i^2) / sum(1/sigma^2)` (or `1/N` without errors), data
//! `y_i` centred on their weighted mean (always with the floating mean, optionally without it) and
//! `theta_i = 2 pi f (t_i - t_mid)`, every normalisation is built from six sums per frequency:
//! `C = sum w cos`, `S = sum w sin`, `YC = sum w y cos`, `YS = sum w y sin`, `C2 = sum w cos 2theta`,
//! `S2 = sum w sin 2theta`. With `CC = (1 + C2)/2 - C^2`, `SS = (1 - C2)/2 - S^2`,
//! `CS = S2/2 - C S` (the `C^2`, `S^2`, `C S` terms only with the floating mean) the reduction of
//! chi^2 by the best sinusoid is `P = (SS YC^2 + CC YS^2 - 2 CS YC YS) / (CC SS - CS^2)`, and with
//! `YY = sum w y^2`:
//! - `Standard`: `P / YY = 1 - chi2 / chi2_ref`, in `[0, 1]`;
//! - `Model`: `P / (YY - P) = chi2_ref / chi2 - 1`;
//! - `Log`: `-ln(1 - P / YY)`;
//! - `Psd`: `P / 2 * sum(1/sigma^2)` (`sum = N` without errors), as astropy's "psd".
//!
//! These are the definitions of astropy's `LombScargle` (`fit_mean`, `center_data`), against
//! which the tests check committed values. Times enter only as differences, so the series is
//! centred on its mid-time, which halves the phase arguments and their rounding.
//!
//! # Methods
//! - [`SumMethod::Direct`]: exact sums. For each point the phasor `exp(2 pi i f_k t)` is advanced
//!   along the uniform grid by one complex multiplication per step, and re-seeded from an exact
//!   sine and cosine every [`SEED_EVERY`] steps, so the recurrence error stays below
//!   ~`SEED_EVERY * eps` of the sums. Frequency blocks run in parallel (rayon); points are
//!   processed in L1-sized blocks by one lane kernel compiled for each instruction set of
//!   [`crate::simd`] (same bits on all), two frequencies per pass over the points.
//! - [`SumMethod::Fast`]: the same sums as three complex ones, `sum w e^{i theta}`,
//!   `sum w y e^{i theta}` and `sum w e^{2 i theta}`, by the one type-1 NUFFT of `nufft.rs` (its
//!   width rule, cached plans, one spreading pass: the first two share the kernel, the third is
//!   spread at the doubled phase), then the normalisation above. The sums are asked for
//!   `FAST_SUM_MARGIN` x `rel_tol` (relative to the normalised weights; see there why); the tests
//!   check the power against the direct sums.
//!
//! The false-alarm probability is Baluev's (2008, MNRAS 385, 1279, eq. 6) "alias-free" upper bound,
//! as astropy's `method="baluev"`.

use num_complex::Complex64;
use rayon::prelude::*;

use super::phasor::{round_fast, sin_cos_turns};
use super::{
    FreqGrid, SEED_EVERY, SpectraError, Spectrum, SpectrumKind, SumMethod, check_grid, nufft,
};
use crate::simd;
use crate::timeseries::TimeSeries;

/// Normalisation of the power (astropy's names).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub enum LsNormalization {
    /// `1 - chi2/chi2_ref`, in `[0, 1]`.
    #[default]
    Standard,
    /// `chi2_ref/chi2 - 1`.
    Model,
    /// `-ln(chi2/chi2_ref)`.
    Log,
    /// Half the chi^2 reduction in units of the (unnormalised) weights: a power spectral density.
    Psd,
}

/// How the sums are evaluated: the spectra's one method enum, [`SumMethod`] (the name kept for
/// callers). `Direct`: exact sums (trig recurrence along the grid, re-seeded); `Fast { rel_tol }`:
/// non-uniform FFT, `rel_tol` in `(0, 0.01]` the target accuracy of the power relative to the
/// largest power of the periodogram.
pub type LsMethod = SumMethod;

/// Options of [`lomb_scargle`].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LombScargleOptions {
    /// Fit a constant with the sinusoid at every frequency (generalised LS). Default true.
    pub floating_mean: bool,
    /// Weight by `1/mag_err^2` when the series has errors. Default true.
    pub use_errors: bool,
    /// Subtract the weighted mean before fitting when `floating_mean` is false (astropy's
    /// `center_data`; irrelevant with the floating mean). Default true. Not in the original
    /// contract: added so that all of astropy's variants can be reproduced.
    pub center_data: bool,
    pub normalization: LsNormalization,
    pub method: LsMethod,
}

impl Default for LombScargleOptions {
    fn default() -> Self {
        LombScargleOptions {
            floating_mean: true,
            use_errors: true,
            center_data: true,
            normalization: LsNormalization::Standard,
            method: LsMethod::Direct,
        }
    }
}

/// Points per block of the direct sums: the block's state (8 arrays of 512 doubles, 32 kB) stays
/// in L1/L2 while the block sweeps its frequencies.
const POINT_BLOCK: usize = 512;

/// Points are padded to a multiple of this (zero weights), so that blocks hold whole lanes.
const LANES: usize = 8;

/// Independent accumulator lanes of the direct kernel: one AVX2 register. Every instruction set
/// runs the same lanes so that each lane adds its points in the same order and the sums have the
/// same bits everywhere (AVX-512 thus gains only from its wider encodings, not from 8 lanes).
const KERNEL_LANES: usize = 4;

/// The six sums at one frequency: `[C, S, YC, YS, C2, S2]`.
type Sums = [f64; 6];

/// The weighted data of one periodogram. Not the dirty spectrum's `direct::Prepared`: that one
/// measures times from the first point, the origin of its complex values' phases, while a power
/// does not depend on the origin, so the mid-time is taken here, which halves the largest `|t|`
/// the seeds and the NUFFT see.
struct Weighted {
    /// Times minus the mid-time, days.
    t_days: Vec<f64>,
    /// Normalised weights (sum 1).
    w: Vec<f64>,
    /// `w * y` with y centred when the options ask for it.
    wy: Vec<f64>,
    /// `sum w y^2` (the reference chi^2 per unit weight).
    yy: f64,
    /// `sum 1/sigma^2` (N without errors), for the PSD normalisation.
    w_total: f64,
    floating_mean: bool,
}

fn prepare(series: &TimeSeries, opts: &LombScargleOptions) -> Result<Weighted, SpectraError> {
    // Three parameters with the floating mean (mean, cos, sin), two without.
    let minimum = if opts.floating_mean { 3 } else { 2 };
    series.require("the Lomb-Scargle periodogram", minimum)?;
    let t = series.t_days();
    let t_mid = 0.5 * (t[0] + t[t.len() - 1]);
    let raw_w: Vec<f64> = match (opts.use_errors, series.mag_err()) {
        (true, Some(err)) => err.iter().map(|e| 1.0 / (e * e)).collect(),
        _ => vec![1.0; series.len()],
    };
    let w_total: f64 = raw_w.iter().sum();
    if !(w_total.is_finite() && w_total > 0.0) {
        return Err(SpectraError::InvalidParameter {
            name: "sum of weights 1/mag_err^2",
            value: w_total,
            reason: "must be positive and finite (errors too small or too large)",
        });
    }
    let w: Vec<f64> = raw_w.iter().map(|x| x / w_total).collect();
    let y = series.mag();
    let y_mean = if opts.floating_mean || opts.center_data {
        w.iter().zip(y).map(|(w, y)| w * y).sum::<f64>()
    } else {
        0.0
    };
    let wy: Vec<f64> = w.iter().zip(y).map(|(w, y)| w * (y - y_mean)).collect();
    let yy: f64 = w
        .iter()
        .zip(y)
        .map(|(w, y)| w * (y - y_mean) * (y - y_mean))
        .sum();
    // Relative to the data scale: constant data leave only rounding in yy.
    let scale: f64 = w.iter().zip(y).map(|(w, y)| w * y * y).sum();
    if !(yy > 1e-24 * scale && yy > 0.0) {
        return Err(SpectraError::InvalidParameter {
            name: "weighted variance of mag",
            value: yy,
            reason: "the magnitudes are constant: the periodogram is undefined",
        });
    }
    Ok(Weighted {
        t_days: t.iter().map(|t| t - t_mid).collect(),
        w,
        wy,
        yy,
        w_total,
        floating_mean: opts.floating_mean,
    })
}

/// The generalised Lomb-Scargle periodogram of `series` on `grid`.
///
/// Errors: too few points (3 with the floating mean, else 2) or no time span, constant
/// magnitudes, an invalid grid, or `rel_tol` outside `(0, 0.01]`.
pub fn lomb_scargle(
    series: &TimeSeries,
    grid: &FreqGrid,
    opts: &LombScargleOptions,
) -> Result<Spectrum<f64>, SpectraError> {
    check_grid(grid)?;
    if let LsMethod::Fast { rel_tol } = opts.method
        && !(rel_tol.is_finite() && rel_tol > 0.0 && rel_tol <= 0.01)
    {
        return Err(SpectraError::InvalidParameter {
            name: "rel_tol",
            value: rel_tol,
            reason: "the fast path needs a relative tolerance in (0, 0.01]",
        });
    }
    let prep = prepare(series, opts)?;
    let sums = match opts.method {
        LsMethod::Direct => direct_sums(&prep, grid),
        LsMethod::Fast { rel_tol } => fast_sums(&prep, grid, rel_tol),
    };
    let power = sums
        .par_iter()
        .with_min_len(4096)
        .map(|s| {
            normalise(
                chi2_reduction(s, prep.floating_mean),
                &prep,
                opts.normalization,
            )
        })
        .collect();
    Ok(Spectrum {
        grid: *grid,
        values: power,
        kind: SpectrumKind::LombScargle {
            normalization: opts.normalization,
        },
        t_ref_days: series.t_days()[0],
    })
}

/// `P`, the weighted chi^2 reduction by the best sinusoid (per unit total weight).
fn chi2_reduction(s: &Sums, floating_mean: bool) -> f64 {
    let [c, sn, yc, ys, c2, s2] = *s;
    let (mut cc, mut ss, mut cs) = (0.5 * (1.0 + c2), 0.5 * (1.0 - c2), 0.5 * s2);
    if floating_mean {
        cc -= c * c;
        ss -= sn * sn;
        cs -= c * sn;
    }
    let det = cc * ss - cs * cs;
    let trace = cc + ss;
    // A (nearly) singular normal matrix (f = 0, or the Nyquist frequency of even sampling where
    // the sine column vanishes): fit along the remaining direction only. The threshold is far above
    // the rounding of det (a few eps * trace^2) and far below any well-posed grid point.
    if det > 1e-10 * trace * trace {
        ((ss * yc * yc + cc * ys * ys - 2.0 * cs * yc * ys) / det).max(0.0)
    } else if trace > 0.0 {
        // Rank one: M = trace u u^T with u the unit column of the larger diagonal element.
        let (a, b) = if cc >= ss { (cc, cs) } else { (cs, ss) };
        let norm = (a * a + b * b).sqrt();
        if norm == 0.0 {
            return 0.0;
        }
        let proj = (a * yc + b * ys) / norm;
        proj * proj / trace
    } else {
        0.0
    }
}

fn normalise(p: f64, prep: &Weighted, normalization: LsNormalization) -> f64 {
    // Rounding can push p a hair above yy at a perfect fit.
    let z = (p / prep.yy).min(1.0);
    match normalization {
        LsNormalization::Standard => z,
        LsNormalization::Model => p / (prep.yy - p).max(0.0),
        LsNormalization::Log => -(-z).ln_1p(),
        LsNormalization::Psd => 0.5 * p * prep.w_total,
    }
}

// ---------------------------------------------------------------------------------------------
// Direct sums
// ---------------------------------------------------------------------------------------------

fn direct_sums(prep: &Weighted, grid: &FreqGrid) -> Vec<Sums> {
    let n_pad = prep.t_days.len().div_ceil(LANES) * LANES;
    // Padding points carry zero weight, so they add nothing to any sum.
    let pad = |v: &[f64]| {
        let mut out = v.to_vec();
        out.resize(n_pad, 0.0);
        out
    };
    let t = pad(&prep.t_days);
    let w = pad(&prep.w);
    let wy = pad(&prep.wy);
    let (sd, cd): (Vec<f64>, Vec<f64>) =
        t.iter().map(|&t| sin_cos_turns(grid.df_cpd() * t)).unzip();
    let mut out = vec![[0.0; 6]; grid.n()];
    out.par_chunks_mut(SEED_EVERY)
        .enumerate()
        .for_each(|(b, chunk)| {
            let f_start = grid.freq_cpd(b * SEED_EVERY);
            let mut c = vec![0.0; POINT_BLOCK];
            let mut s = vec![0.0; POINT_BLOCK];
            for start in (0..n_pad).step_by(POINT_BLOCK) {
                let end = (start + POINT_BLOCK).min(n_pad);
                let len = end - start;
                for (i, (c, s)) in c[..len].iter_mut().zip(&mut s[..len]).enumerate() {
                    (*s, *c) = sin_cos_turns(f_start * t[start + i]);
                }
                let block = Block {
                    c: &mut c[..len],
                    s: &mut s[..len],
                    cd: &cd[start..end],
                    sd: &sd[start..end],
                    w: &w[start..end],
                    wy: &wy[start..end],
                };
                run_kernel(block, chunk);
            }
            for o in chunk.iter_mut() {
                o[4] -= 1.0; // sum w = 1: see `add_sums`
            }
        });
    out
}

struct Block<'a> {
    c: &'a mut [f64],
    s: &'a mut [f64],
    cd: &'a [f64],
    sd: &'a [f64],
    w: &'a [f64],
    wy: &'a [f64],
}

/// The direct kernel on the instruction set of [`simd::isa`].
fn run_kernel(block: Block<'_>, out: &mut [Sums]) {
    // SAFETY: `simd::isa()` returns only instruction sets this CPU supports.
    unsafe { run_kernel_on(simd::isa(), block, out) }
}

/// The direct kernel for `isa`: [`kernel_lanes`] (portable) on the scalar set, `kernel_m256`
/// (explicit AVX2 intrinsics: the compiler does not reach their speed from the portable form)
/// on the others; the two give the same bits (unit tests).
///
/// # Safety
/// The CPU must support `isa` ([`simd::Isa::is_supported`]).
unsafe fn run_kernel_on(isa: simd::Isa, block: Block<'_>, out: &mut [Sums]) {
    match isa {
        // AVX-512 runs the 256-bit kernel too (its bits are the scalar twin's); a CPU with
        // AVX-512F has AVX2 and FMA, so the one AVX2 entry serves both.
        #[cfg(target_arch = "x86_64")]
        simd::Isa::Avx512Fma | simd::Isa::Avx2Fma => {
            /// # Safety
            /// The CPU must have AVX2 and FMA.
            #[target_feature(enable = "avx2,fma")]
            unsafe fn avx2(block: Block<'_>, out: &mut [Sums]) {
                // SAFETY: AVX2 and FMA are enabled here.
                unsafe { kernel_m256(block, out) }
            }
            // SAFETY: the caller guarantees the CPU supports `isa`, which includes AVX2 + FMA.
            unsafe { avx2(block, out) }
        }
        _ => kernel_lanes(block, out),
    }
}

/// Stores the per-lane accumulators `acc` (sums over lanes) into `o`: `[C, S, YC, YS, C2, S2]`
/// from `[sum w c, sum w s, sum wy c, sum wy s, sum w c^2, sum w c s]`, except that `C2` lacks its
/// `- sum w = -1` (subtracted once at the end): `cos 2theta = 2 c^2 - 1` uses `c^2 + s^2 = 1`, exact
/// up to the phasors' magnitude drift (~SEED_EVERY eps, as their phase).
#[inline(always)]
fn add_sums(o: &mut Sums, acc: [f64; 6]) {
    o[0] += acc[0];
    o[1] += acc[1];
    o[2] += acc[2];
    o[3] += acc[3];
    o[4] += 2.0 * acc[4];
    o[5] += 2.0 * acc[5];
}

/// The direct kernel, portable: adds the sums of one point block to consecutive frequencies `out` (two per
/// pass over the points, halving the state loads and stores), and advances the phasors. Per point
/// and frequency: 2 mul, 2 add, 4 FMA for the sums, 2 mul and 2 FMA for the rotation, in
/// [`KERNEL_LANES`] lanes that the compiler maps onto vector registers; explicit `mul_add` and a
/// fixed order (lanes summed left to right at the end) give the same bits on every instruction
/// set.
#[inline(always)]
fn kernel_lanes(block: Block<'_>, out: &mut [Sums]) {
    const L: usize = KERNEL_LANES;
    let Block {
        c,
        s,
        cd,
        sd,
        w,
        wy,
    } = block;
    let n = c.len();
    assert!(n % L == 0 && [s.len(), cd.len(), sd.len(), w.len(), wy.len()] == [n; 5]);
    let lanes = |v: &[f64], i: usize| -> [f64; L] { std::array::from_fn(|l| v[i + l]) };
    for pair in out.chunks_mut(2) {
        let mut a = [[0.0f64; L]; 12];
        for i in (0..n).step_by(L) {
            let (mut cv, mut sv) = (lanes(c, i), lanes(s, i));
            let (cdv, sdv, wv, wyv) = (lanes(cd, i), lanes(sd, i), lanes(w, i), lanes(wy, i));
            // Both frequencies of the pair, even when `pair` has one (the extra rotation is
            // discarded with the block's phasors).
            for f in 0..2 {
                let a = &mut a[6 * f..6 * f + 6];
                for l in 0..L {
                    let wc = wv[l] * cv[l];
                    a[0][l] += wc;
                    a[1][l] = wv[l].mul_add(sv[l], a[1][l]);
                    a[2][l] = wyv[l].mul_add(cv[l], a[2][l]);
                    a[3][l] = wyv[l].mul_add(sv[l], a[3][l]);
                    a[4][l] = wc.mul_add(cv[l], a[4][l]);
                    a[5][l] = wc.mul_add(sv[l], a[5][l]);
                    let nc = cv[l].mul_add(cdv[l], -(sv[l] * sdv[l]));
                    sv[l] = sv[l].mul_add(cdv[l], cv[l] * sdv[l]);
                    cv[l] = nc;
                }
            }
            c[i..i + L].copy_from_slice(&cv);
            s[i..i + L].copy_from_slice(&sv);
        }
        for (f, o) in pair.iter_mut().enumerate() {
            add_sums(o, std::array::from_fn(|q| a[6 * f + q].iter().sum()));
        }
    }
}

/// [`kernel_lanes`] with AVX2 intrinsics, operation for operation (same lanes, same fused and
/// unfused operations, lanes summed left to right), hence the same bits.
///
/// # Safety
/// The CPU must have AVX2 and FMA, and the caller must be compiled with them enabled.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
unsafe fn kernel_m256(block: Block<'_>, out: &mut [Sums]) {
    use std::arch::x86_64::*;
    const L: usize = KERNEL_LANES;
    let Block {
        c,
        s,
        cd,
        sd,
        w,
        wy,
    } = block;
    let n = c.len();
    assert!(n % L == 0 && [s.len(), cd.len(), sd.len(), w.len(), wy.len()] == [n; 5]);
    let (pc, ps) = (c.as_mut_ptr(), s.as_mut_ptr());
    let (pcd, psd, pw, pwy) = (cd.as_ptr(), sd.as_ptr(), w.as_ptr(), wy.as_ptr());
    for pair in out.chunks_mut(2) {
        // SAFETY (all blocks below): the caller has AVX2 and FMA; i + L <= n, the length of all
        // six slices (asserted above); `lanes` holds exactly one vector.
        let mut a = [unsafe { _mm256_setzero_pd() }; 12];
        for i in (0..n).step_by(L) {
            unsafe {
                let mut cv = _mm256_loadu_pd(pc.add(i));
                let mut sv = _mm256_loadu_pd(ps.add(i));
                let cdv = _mm256_loadu_pd(pcd.add(i));
                let sdv = _mm256_loadu_pd(psd.add(i));
                let wv = _mm256_loadu_pd(pw.add(i));
                let wyv = _mm256_loadu_pd(pwy.add(i));
                for f in 0..2 {
                    let wc = _mm256_mul_pd(wv, cv);
                    a[6 * f] = _mm256_add_pd(a[6 * f], wc);
                    a[6 * f + 1] = _mm256_fmadd_pd(wv, sv, a[6 * f + 1]);
                    a[6 * f + 2] = _mm256_fmadd_pd(wyv, cv, a[6 * f + 2]);
                    a[6 * f + 3] = _mm256_fmadd_pd(wyv, sv, a[6 * f + 3]);
                    a[6 * f + 4] = _mm256_fmadd_pd(wc, cv, a[6 * f + 4]);
                    a[6 * f + 5] = _mm256_fmadd_pd(wc, sv, a[6 * f + 5]);
                    let nc = _mm256_fmsub_pd(cv, cdv, _mm256_mul_pd(sv, sdv));
                    sv = _mm256_fmadd_pd(sv, cdv, _mm256_mul_pd(cv, sdv));
                    cv = nc;
                }
                _mm256_storeu_pd(pc.add(i), cv);
                _mm256_storeu_pd(ps.add(i), sv);
            }
        }
        for (f, o) in pair.iter_mut().enumerate() {
            let mut acc = [0.0; 6];
            for (q, total) in acc.iter_mut().enumerate() {
                let mut lanes = [0.0f64; L];
                unsafe { _mm256_storeu_pd(lanes.as_mut_ptr(), a[6 * f + q]) };
                *total = lanes.iter().sum();
            }
            add_sums(o, acc);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Fast sums: type-1 NUFFT by Gaussian gridding
// ---------------------------------------------------------------------------------------------

/// How much finer than `rel_tol` the fast path asks the sums to be (relative to the normalised
/// weights, `sum |w| = 1`; `sum |w y| <= sqrt(YY)` for the data sums). To first order a sum error
/// `eps` moves the standard power by `<~ 4 eps (sqrt(z) + z) / (2 lambda_min)`, `lambda_min ~ 1/2`
/// the smaller eigenvalue of the normal matrix: up to `~8 eps`, hence one digit. Relative to a
/// largest power `z_max` as small as the noise level `~10/N` the `sqrt(z)` term grows further, as
/// `sqrt(N / z_max)`; that is left to the pessimism of the width bound of `nufft.rs` (it assumes
/// `4 e^{-2.09 w}` where Greengard & Lee measure `~e^{-2.36 w}`, 10-100x less at the widths used;
/// the tests `fast_matches_direct_*` measure errors 50-10^4 x below `rel_tol`, up to N = 25204).
/// With this margin the rule gives the half-widths of the earlier empirical rule at
/// `rel_tol` = 1e-3, 1e-4, 1e-6 and 1e-9 (6, 7, 9 and 12 cells), so the speed is kept; 1e-2 would
/// cost a cell more (~20% on the large benchmark). Either is within `rel_tol`; the bits differ
/// from the earlier engine's (Zachia's ALCDEF analysis then ranks two distant candidates, 7 and 8
/// at Delta BIC ~89, the other way round: the fit from one seed pair, moved by 4e-12, ends in a
/// neighbouring minimum).
const FAST_SUM_MARGIN: f64 = 0.1;

/// Points per parallel task of the fast path's preparation.
const FAST_MIN_POINTS_PER_TASK: usize = 4096;

/// The six sums by the NUFFT: three complex sums, `sum w e^{i theta}`, `sum w y e^{i theta}`
/// (one kernel evaluation for both) and `sum w e^{2 i theta}` at the doubled phase, in one pass.
fn fast_sums(prep: &Weighted, grid: &FreqGrid, rel_tol: f64) -> Vec<Sums> {
    let modes = grid.n().max(2);
    let kc = grid.n() / 2;
    // A `rel_tol` too small for the rule runs at the widest kernel, the rounding floor.
    let w = nufft::width_for(FAST_SUM_MARGIN * rel_tol, 1.0).unwrap_or(nufft::MAX_HALF_WIDTH);
    let f_c = grid.freq_cpd(kc);
    // x = df t (mod 1) and 2x; strengths carry the phase of the central frequency f_c.
    let pts: Vec<nufft::Point<2, 1>> = (0..prep.t_days.len())
        .into_par_iter()
        .with_min_len(FAST_MIN_POINTS_PER_TASK)
        .map(|j| {
            let t = prep.t_days[j];
            let u = grid.df_cpd() * t;
            let (s, c) = sin_cos_turns(f_c * t);
            let e = Complex64::new(c, s);
            // Fractional parts in [0, 1] (1 only by rounding; the plan clamps the cell).
            let frac = |v: f64| {
                let r = v - round_fast(v);
                if r < 0.0 { r + 1.0 } else { r }
            };
            nufft::Point {
                x: frac(u),
                a: [e * prep.w[j], e * prep.wy[j]],
                x2: frac(2.0 * u),
                b: [e * e * prep.w[j]],
            }
        })
        .collect();
    let spectra = nufft::plan(modes, kc, w).transform(&pts, nufft::spread_two_doubled);
    let [g1, g2, g3] = [&spectra[0], &spectra[1], &spectra[2]];
    (0..grid.n())
        .map(|k| [g1[k].re, g1[k].im, g2[k].re, g2[k].im, g3[k].re, g3[k].im])
        .collect()
}

// ---------------------------------------------------------------------------------------------
// False-alarm probability
// ---------------------------------------------------------------------------------------------

/// Baluev's (2008, eq. 6) alias-free upper bound on the probability that pure noise gives a peak
/// of at least `power` anywhere in `[0, grid.fmax]`:
/// `FAP = 1 - (1 - FAP_single(z)) exp(-tau(z))`, with `z` the power converted to the standard
/// normalisation, `FAP_single = (1 - z)^((N - 3)/2)` and
/// `tau = gamma(N - 1) W (1 - z)^((N - 4)/2) sqrt((N - 1) z / 2)`,
/// `gamma(n) = sqrt(2/n) Gamma(n/2) / Gamma((n-1)/2)`, `W = fmax sqrt(4 pi var_w(t))` (the weighted
/// variance of the times). These are astropy's `method="baluev"` formulas (dH = 1, dK = 3; without
/// floating mean and without centring dH = 0, dK = 2). It is an upper bound, tight for small FAP.
///
/// Returns NaN when the series is unusable (see [`lomb_scargle`]) or `power` is not a valid power
/// of the normalisation; results are clamped to `[0, 1]`.
pub fn false_alarm_probability(
    power: f64,
    series: &TimeSeries,
    grid: &FreqGrid,
    opts: &LombScargleOptions,
) -> f64 {
    let Ok(prep) = prepare(series, opts) else {
        return f64::NAN;
    };
    if check_grid(grid).is_err() || !power.is_finite() || power < 0.0 {
        return f64::NAN;
    }
    let z = match opts.normalization {
        LsNormalization::Standard => power,
        LsNormalization::Model => power / (1.0 + power),
        LsNormalization::Log => -(-power).exp_m1(),
        LsNormalization::Psd => power / (0.5 * prep.yy * prep.w_total),
    };
    if !(0.0..=1.0).contains(&z) {
        return f64::NAN;
    }
    let n = series.len() as f64;
    let (dh, dk) = if opts.floating_mean || opts.center_data {
        (1.0, 3.0)
    } else {
        (0.0, 2.0)
    };
    let (nh, nk) = (n - dh, n - dk);
    // Weighted variance of the (centred) times.
    let mean_t: f64 = prep.w.iter().zip(&prep.t_days).map(|(w, t)| w * t).sum();
    let var_t: f64 = prep
        .w
        .iter()
        .zip(&prep.t_days)
        .map(|(w, t)| w * (t - mean_t) * (t - mean_t))
        .sum();
    let w_band = grid.fmax_cpd().abs() * (4.0 * std::f64::consts::PI * var_t).sqrt();
    let one_minus = 1.0 - z;
    let fap_single = one_minus.powf(0.5 * nk);
    let gamma = (2.0 / nh).sqrt() * (ln_gamma(0.5 * nh) - ln_gamma(0.5 * (nh - 1.0))).exp();
    let tau = gamma * w_band * one_minus.powf(0.5 * (nk - 1.0)) * (0.5 * nh * z).sqrt();
    // 1 - (1 - a) e^-tau written without cancellation for small values.
    (-(-tau).exp_m1() + fap_single * (-tau).exp()).clamp(0.0, 1.0)
}

/// `ln Gamma(x)` for `x > 0`: Stirling's series (Bernoulli terms through `1/(1188 z^9)`) at
/// `z = x + k >= 15`, shifted down by the recurrence. The first omitted term,
/// `691/(360360 z^11)`, is below 2.2e-16 there.
fn ln_gamma(x: f64) -> f64 {
    let mut shift = 0.0;
    let mut z = x;
    while z < 15.0 {
        shift += z.ln();
        z += 1.0;
    }
    let inv = 1.0 / z;
    let inv2 = inv * inv;
    let series = inv
        * (1.0 / 12.0
            - inv2 * (1.0 / 360.0 - inv2 * (1.0 / 1260.0 - inv2 * (1.0 / 1680.0 - inv2 / 1188.0))));
    (z - 0.5) * z.ln() - z + 0.5 * (std::f64::consts::TAU).ln() + series - shift
}

#[cfg(test)]
mod tests {
    use super::super::fft::next_fast_len;
    use super::*;

    #[test]
    fn ln_gamma_matches_factorials() {
        // Gamma(n) = (n-1)!, exact in f64 for these n; Gamma(1/2) = sqrt(pi).
        let mut fact = 1.0f64;
        for n in 1..25 {
            let err = (ln_gamma(n as f64) - fact.ln()).abs();
            assert!(err < 1e-13 * fact.ln().abs().max(1.0), "n = {n}: {err}");
            fact *= n as f64;
        }
        assert!((ln_gamma(0.5) - std::f64::consts::PI.sqrt().ln()).abs() < 1e-14);
    }

    /// Every instruction set this CPU runs gives the scalar variant's bits, and the sums match
    /// one libm `sin_cos` per term: the recurrence over 37 frequencies adds a few eps per step to
    /// sums of 64 terms of magnitude <= 1/64, so 1e-14 absolute is ~50x the expected error. 37
    /// frequencies exercise the odd remainder of the two-frequency passes.
    #[test]
    fn direct_kernel_every_isa_same_bits_and_matches_naive_sums() {
        use rand::{RngExt, SeedableRng};
        let mut rng = rand_pcg::Pcg64::seed_from_u64(9);
        let n = 64;
        let (f0, df) = (1.7, 0.003);
        let t: Vec<f64> = (0..n).map(|_| rng.random::<f64>() * 30.0 - 15.0).collect();
        let w: Vec<f64> = (0..n).map(|_| rng.random::<f64>() / n as f64).collect();
        let wy: Vec<f64> = w.iter().map(|w| w * (rng.random::<f64>() - 0.5)).collect();
        let (sd, cd): (Vec<f64>, Vec<f64>) = t.iter().map(|&t| sin_cos_turns(df * t)).unzip();
        let run = |isa: simd::Isa| {
            let (mut s, mut c): (Vec<f64>, Vec<f64>) =
                t.iter().map(|&t| sin_cos_turns(f0 * t)).unzip();
            let mut out = vec![[0.0; 6]; 37];
            let block = Block {
                c: &mut c,
                s: &mut s,
                cd: &cd,
                sd: &sd,
                w: &w,
                wy: &wy,
            };
            // SAFETY: `isa` comes from `simd::available`.
            unsafe { run_kernel_on(isa, block, &mut out) };
            out
        };
        // [C, S, YC, YS, 2 sum w c^2, 2 sum w c s] (the kernel leaves out C2's -sum w).
        let naive: Vec<Sums> = (0..37)
            .map(|k| {
                let f = f0 + k as f64 * df;
                let mut o = [0.0; 6];
                for i in 0..n {
                    let (sn, cs) = (std::f64::consts::TAU * f * t[i]).sin_cos();
                    let terms = [w[i] * cs, w[i] * sn, wy[i] * cs, wy[i] * sn];
                    for q in 0..4 {
                        o[q] += terms[q];
                    }
                    o[4] += 2.0 * w[i] * cs * cs;
                    o[5] += 2.0 * w[i] * cs * sn;
                }
                o
            })
            .collect();
        let reference = run(simd::Isa::Scalar);
        for (a, b) in reference.iter().flatten().zip(naive.iter().flatten()) {
            assert!((a - b).abs() < 1e-14, "{a} vs {b}");
        }
        let bits = |v: &[Sums]| -> Vec<u64> { v.iter().flatten().map(|x| x.to_bits()).collect() };
        for isa in simd::available() {
            assert_eq!(bits(&run(isa)), bits(&reference), "direct kernel on {isa}");
        }
        println!("{} instruction sets compared", simd::available().len());
    }

    #[test]
    fn smooth_sizes() {
        // 14 = 2 * 7 is not 5-smooth, 15 = 3 * 5 is; 7 = 7 is not, 8 = 2^3 is.
        assert_eq!(next_fast_len(14), 15);
        assert_eq!(next_fast_len(7), 8);
        assert_eq!(next_fast_len(0), 1);
        // 2 * 5863 (the `small` grid): 12000 = 2^5 3 5^3 is the next 5-smooth size.
        assert_eq!(next_fast_len(11726), 12000);
    }
}

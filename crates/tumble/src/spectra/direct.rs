//! The dirty spectrum and the spectral window of Roberts, Lehar & Dreher (1987, AJ 93, 968), by
//! direct summation or by the non-uniform FFT of `spectra/nufft.rs`:
//!
//! `D(nu) = (1/N) sum_r y_r exp(-2 pi i nu tau_r)`, `y` mean-subtracted, and
//! `W(nu) = (1/N) sum_r exp(-2 pi i nu tau_r)`,
//!
//! with `tau_r = t_r - t_ref` and `t_ref` the first time of the series (so that JD-sized times lose
//! no digits; phases refer to `t_ref`, reported as `t_ref_days`). Both are Hermitian,
//! `D(-nu) = D*(nu)`: negative frequencies are taken from the mirrored non-negative ones.
//!
//! The direct sum avoids one `sin_cos` per term: along the uniform grid the phasor of point r is
//! advanced by the fixed step `exp(-2 pi i df tau_r)`, and re-seeded exactly (`sin_cos` of the
//! argument reduced to one turn) every [`SEED_EVERY`] frequencies so rounding cannot accumulate.
//! Each complex multiply by a rounded unit step adds at most ~2 eps of relative error, so a block
//! ends within `~2 SEED_EVERY eps` ≈ 2.3e-13 (relative, per term) of the exact phasor.

use num_complex::Complex64;
use rayon::prelude::*;

use super::phasor::sin_cos_turns;
use super::{FreqGrid, SpectraError, Spectrum, SpectrumKind, check_grid, nufft};
use crate::simd::{self, Isa};
use crate::timeseries::TimeSeries;

/// Frequencies between exact re-seeds of the phasor recurrences of the direct sums here and of
/// Lomb-Scargle (and their unit of parallel work). Longer blocks amortise the seeding `sin_cos`
/// (one per point per block, ~80 terms' worth of time) but let the recurrence error grow
/// linearly; 512 keeps the seeds below ~15% of the time and the recurrence error below ~2.3e-13.
/// Public because the error bounds of `tests/spectra_direct.rs` are written in it.
pub const SEED_EVERY: usize = 512;

/// Points per lane row: the widest vector (AVX-512, 8 f64); narrower units take it as 2 or 4
/// vectors.
const LANES: usize = 8;

/// Below this requested relative accuracy the fast path cannot deliver (the Gaussian spreading
/// kernel is capped at 2 x 16 grid cells and the FFT rounding, amplified ~e^4 by the
/// deconvolution, sits near 1e-13 of sum |q|), so [`SumMethod::Fast`] falls back to the direct
/// sum.
pub(crate) const FAST_MIN_REL_TOL: f64 = 1e-11;

/// How the Fourier sums are evaluated: one enum for the dirty spectrum, the window, CLEAN and
/// Lomb-Scargle (which accepts `rel_tol` in `(0, 0.01]` only, see [`super::lomb_scargle()`]).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub enum SumMethod {
    /// Direct summation (phasor recurrence with exact re-seeding), O(N Nf), accurate to ~1e-12.
    #[default]
    Direct,
    /// Non-uniform FFT, O(N + Nf log Nf), with error bound `rel_tol` relative to the largest
    /// `|value|` on the grid (the derived bound of `spectra/nufft.rs`, checked after the transform;
    /// measured errors are 100-1000x below it). `rel_tol` below `FAST_MIN_REL_TOL` (1e-11), or a grid
    /// whose values are too small for the kernel to reach that bound, falls back to
    /// [`SumMethod::Direct`].
    Fast { rel_tol: f64 },
}

impl SumMethod {
    /// Error unless the parameters are usable.
    pub fn validate(&self) -> Result<(), SpectraError> {
        match *self {
            SumMethod::Direct => Ok(()),
            SumMethod::Fast { rel_tol } => {
                if rel_tol.is_finite() && rel_tol > 0.0 && rel_tol < 1.0 {
                    Ok(())
                } else {
                    Err(SpectraError::InvalidParameter {
                        name: "rel_tol",
                        value: rel_tol,
                        reason: "must be in (0, 1)",
                    })
                }
            }
        }
    }
}

/// The dirty spectrum `D(nu)` of Roberts et al. (1987) on `grid` (any sign of frequency).
pub fn dirty_spectrum(
    series: &TimeSeries,
    grid: &FreqGrid,
    method: SumMethod,
) -> Result<Spectrum<Complex64>, SpectraError> {
    let prep = Prepared::new(series, "the dirty spectrum")?;
    let weights = prep.centred_weights(series);
    spectrum(&prep, &weights, grid, method, SpectrumKind::Dirty)
}

/// The spectral window `W(nu)` of Roberts et al. (1987) on `grid` (any sign of frequency).
pub fn spectral_window(
    series: &TimeSeries,
    grid: &FreqGrid,
    method: SumMethod,
) -> Result<Spectrum<Complex64>, SpectraError> {
    let prep = Prepared::new(series, "the spectral window")?;
    let weights = vec![1.0 / series.len() as f64; series.len()];
    spectrum(&prep, &weights, grid, method, SpectrumKind::Window)
}

/// Times relative to the first one, after validation.
pub(crate) struct Prepared {
    pub tau_days: Vec<f64>,
    pub t_ref_days: f64,
}

impl Prepared {
    pub(crate) fn new(
        series: &TimeSeries,
        operation: &'static str,
    ) -> Result<Prepared, SpectraError> {
        series.require(operation, 2)?;
        let t_ref_days = series.t_days()[0];
        let tau_days = series.t_days().iter().map(|t| t - t_ref_days).collect();
        Ok(Prepared {
            tau_days,
            t_ref_days,
        })
    }

    /// `(y_r - mean)/N`.
    pub(crate) fn centred_weights(&self, series: &TimeSeries) -> Vec<f64> {
        let n = series.len() as f64;
        let mean = series.mag().iter().sum::<f64>() / n;
        series.mag().iter().map(|m| (m - mean) / n).collect()
    }
}

fn spectrum(
    prep: &Prepared,
    weights: &[f64],
    grid: &FreqGrid,
    method: SumMethod,
    kind: SpectrumKind,
) -> Result<Spectrum<Complex64>, SpectraError> {
    method.validate()?;
    check_grid(grid)?;
    let values = hermitian_sum(&prep.tau_days, weights, grid, method);
    Ok(Spectrum {
        grid: *grid,
        values,
        kind,
        t_ref_days: prep.t_ref_days,
    })
}

/// `sum_r q_r exp(-2 pi i nu_k tau_r)` for real weights `q` on any grid: the non-negative part
/// directly, the negative part as the conjugate of the mirrored frequencies (reusing the
/// non-negative values when the mirrored grid falls on them, as for a symmetric grid).
pub(crate) fn hermitian_sum(
    tau: &[f64],
    q: &[f64],
    grid: &FreqGrid,
    method: SumMethod,
) -> Vec<Complex64> {
    // Number of negative frequencies.
    let mut k_neg = if grid.f0_cpd() < 0.0 {
        ((-grid.f0_cpd() / grid.df_cpd()).ceil() as usize).min(grid.n())
    } else {
        0
    };
    while k_neg < grid.n() && grid.freq_cpd(k_neg) < 0.0 {
        k_neg += 1;
    }
    while k_neg > 0 && grid.freq_cpd(k_neg - 1) >= 0.0 {
        k_neg -= 1;
    }
    let mut out = vec![Complex64::ZERO; grid.n()];
    let n_pos = grid.n() - k_neg;
    let pos = (n_pos > 0).then(|| {
        let g = grid.with_start(grid.freq_cpd(k_neg), n_pos);
        (g, uniform_sum(tau, q, &g, method))
    });
    if k_neg > 0 {
        // Mirrored negative part, ascending: m_j = -nu_{k_neg-1-j}.
        let m0 = -grid.freq_cpd(k_neg - 1);
        // Frequencies agree to the rounding of `f0 + k df`.
        let slack = 64.0 * f64::EPSILON * grid.f0_cpd().abs().max(grid.fmax_cpd().abs());
        let reuse = pos.as_ref().and_then(|(g, v)| {
            let i0 = ((m0 - g.f0_cpd()) / g.df_cpd()).round();
            (i0 >= 0.0
                && (i0 as usize) + k_neg <= g.n()
                && (g.freq_cpd(i0 as usize) - m0).abs() <= slack)
                .then(|| v[i0 as usize..i0 as usize + k_neg].to_vec())
        });
        let mirror = reuse.unwrap_or_else(|| {
            let g = grid.with_start(m0, k_neg);
            uniform_sum(tau, q, &g, method)
        });
        for (k, o) in out[..k_neg].iter_mut().enumerate() {
            *o = mirror[k_neg - 1 - k].conj();
        }
    }
    if let Some((_, v)) = pos {
        out[k_neg..].copy_from_slice(&v);
    }
    out
}

/// The sum on a uniform grid by the requested method.
pub(crate) fn uniform_sum(
    tau: &[f64],
    q: &[f64],
    grid: &FreqGrid,
    method: SumMethod,
) -> Vec<Complex64> {
    match method {
        SumMethod::Fast { rel_tol } if rel_tol >= FAST_MIN_REL_TOL => {
            nufft::uniform_sum(tau, q, grid, rel_tol).unwrap_or_else(|| direct_sum(tau, q, grid))
        }
        _ => direct_sum(tau, q, grid),
    }
}

/// Direct sum `sum_r q_r exp(-2 pi i nu_k tau_r)` on a uniform grid.
///
/// Work is split into blocks of [`SEED_EVERY`] frequencies (in parallel); within a block, groups of
/// [`GROUP`] points keep their phasors in registers while the frequencies sweep, adding into
/// lane-wide partial sums per frequency (no horizontal reduction in the hot loop, so it vectorises
/// without reassociation), reduced once per block.
pub(crate) fn direct_sum(tau: &[f64], q: &[f64], grid: &FreqGrid) -> Vec<Complex64> {
    // SAFETY: `simd::isa()` returns only instruction sets this CPU supports.
    unsafe { direct_sum_with(tau, q, grid, simd::isa()) }
}

/// [`direct_sum`] with the kernels compiled for `isa`.
///
/// # Safety
/// The CPU must support `isa` (any set from [`simd::isa`] or [`simd::available`]).
unsafe fn direct_sum_with(tau: &[f64], q: &[f64], grid: &FreqGrid, isa: Isa) -> Vec<Complex64> {
    debug_assert_eq!(tau.len(), q.len());
    let (tau_p, q_p) = (padded(tau), padded(q));
    let steps = steps(&tau_p, grid.df_cpd());
    let mut out = vec![Complex64::ZERO; grid.n()];
    out.par_chunks_mut(SEED_EVERY)
        .enumerate()
        .for_each(|(b, block)| {
            let f_start = grid.freq_cpd(b * SEED_EVERY);
            // SAFETY: the caller guarantees `isa`.
            unsafe { single_block(&tau_p, &q_p, &steps, f_start, block, isa) }
        });
    out
}

/// Padded to whole groups with zeros (zero weights contribute nothing).
fn padded(v: &[f64]) -> Vec<f64> {
    let mut p = v.to_vec();
    p.resize(v.len().div_ceil(GROUP) * GROUP, 0.0);
    p
}

/// Per-point phasor steps `exp(-2 pi i df tau)`, exact to rounding, by group.
fn steps(tau_p: &[f64], df_cpd: f64) -> Vec<Phasors> {
    tau_p
        .chunks_exact(GROUP)
        .map(|t| {
            let mut p = Phasors::default();
            for (i, &t) in t.iter().enumerate() {
                let (s, c) = sin_cos_turns(df_cpd * t);
                p.re[i / LANES][i % LANES] = c;
                p.im[i / LANES][i % LANES] = -s;
            }
            p
        })
        .collect()
}

/// Exact seeds `q_r exp(-2 pi i f tau_r)` of group g.
fn seeds(tau_p: &[f64], q_p: &[f64], g: usize, f_cpd: f64) -> Phasors {
    let mut c = Phasors::default();
    for i in 0..GROUP {
        let r = g * GROUP + i;
        let (s, co) = sin_cos_turns(f_cpd * tau_p[r]);
        let w = q_p[r];
        c.re[i / LANES][i % LANES] = w * co;
        c.im[i / LANES][i % LANES] = -w * s;
    }
    c
}

/// One block of frequencies from `f_start`, all groups of points.
///
/// # Safety
/// The CPU must support `isa`.
unsafe fn single_block(
    tau_p: &[f64],
    q_p: &[f64],
    steps: &[Phasors],
    f_start: f64,
    block: &mut [Complex64],
    isa: Isa,
) {
    let mut part_re = vec![[0.0; LANES]; block.len()];
    let mut part_im = vec![[0.0; LANES]; block.len()];
    for (g, step) in steps.iter().enumerate() {
        let c = seeds(tau_p, q_p, g, f_start);
        // SAFETY: the caller guarantees `isa`.
        unsafe { sweep_on(isa, &c, step, &mut part_re, &mut part_im) };
    }
    for ((o, pr), pi) in block.iter_mut().zip(&part_re).zip(&part_im) {
        *o = Complex64::new(pr.iter().sum(), pi.iter().sum());
    }
}

/// The dirty spectrum (weights `q`) on the first `n_dirty` frequencies of `grid` and the window
/// (constant weight `w_const`) on all of it, from one phasor recurrence where both are needed:
/// 8 flops per term for the pair instead of 12 for two sums.
pub(crate) fn dirty_and_window_direct(
    tau: &[f64],
    q: &[f64],
    w_const: f64,
    grid: &FreqGrid,
    n_dirty: usize,
) -> (Vec<Complex64>, Vec<Complex64>) {
    // SAFETY: `simd::isa()` returns only instruction sets this CPU supports.
    unsafe { direct_pair_with(tau, q, w_const, grid, n_dirty, simd::isa()) }
}

/// [`dirty_and_window_direct`] with the kernels compiled for `isa`.
///
/// # Safety
/// The CPU must support `isa` (any set from [`simd::isa`] or [`simd::available`]).
unsafe fn direct_pair_with(
    tau: &[f64],
    q: &[f64],
    w_const: f64,
    grid: &FreqGrid,
    n_dirty: usize,
    isa: Isa,
) -> (Vec<Complex64>, Vec<Complex64>) {
    debug_assert!(n_dirty <= grid.n() && tau.len() == q.len());
    let (tau_p, q_p) = (padded(tau), padded(q));
    let w_p = padded(&vec![w_const; tau.len()]);
    // Unit phasors for the pair, zero on the padding.
    let ones_p = padded(&vec![1.0; tau.len()]);
    let steps = steps(&tau_p, grid.df_cpd());
    let mut window = vec![Complex64::ZERO; grid.n()];
    // Whole blocks, so that every block of the window up to n_dirty has its dirty partner.
    let mut dirty = vec![Complex64::ZERO; n_dirty.div_ceil(SEED_EVERY) * SEED_EVERY];
    let partners = dirty
        .chunks_mut(SEED_EVERY)
        .map(Some)
        .chain(std::iter::repeat_with(|| None));
    let blocks: Vec<_> = window.chunks_mut(SEED_EVERY).zip(partners).collect();
    blocks
        .into_par_iter()
        .enumerate()
        .for_each(|(b, (wb, db))| {
            let f_start = grid.freq_cpd(b * SEED_EVERY);
            let Some(db) = db else {
                // SAFETY: the caller guarantees `isa`.
                return unsafe { single_block(&tau_p, &w_p, &steps, f_start, wb, isa) };
            };
            let mut parts = vec![[[0.0; LANES]; 4]; wb.len()];
            for (g, step) in steps.iter().enumerate() {
                let mut y = [[0.0; LANES]; ROWS];
                for (i, &v) in q_p[g * GROUP..(g + 1) * GROUP].iter().enumerate() {
                    y[i / LANES][i % LANES] = v;
                }
                let c = seeds(&tau_p, &ones_p, g, f_start);
                // SAFETY: the caller guarantees `isa`.
                unsafe { pair_sweep_on(isa, &c, &y, step, &mut parts) };
            }
            for ((d, w), p) in db.iter_mut().zip(wb.iter_mut()).zip(&parts) {
                *d = Complex64::new(p[0].iter().sum(), p[1].iter().sum());
                *w = w_const * Complex64::new(p[2].iter().sum(), p[3].iter().sum());
            }
        });
    dirty.truncate(n_dirty);
    (dirty, window)
}

/// Lane rows of one group of points.
const ROWS: usize = 2;
/// Points per group: two rows of [`LANES`] keep 8 vector registers of state (phasor and step, re
/// and im) and halve the partial-sum traffic per term against one row.
const GROUP: usize = ROWS * LANES;

#[derive(Clone, Copy, Default)]
struct Phasors {
    re: [[f64; LANES]; ROWS],
    im: [[f64; LANES]; ROWS],
}

simd::simd_dispatch!(
    unsafe fn sweep_on => kernel_generic(
        c: &Phasors,
        s: &Phasors,
        part_re: &mut [[f64; LANES]],
        part_im: &mut [[f64; LANES]],
    )
);

simd::simd_dispatch!(
    unsafe fn pair_sweep_on => pair_generic(
        c: &Phasors,
        y: &[[f64; LANES]; ROWS],
        s: &Phasors,
        parts: &mut [[[f64; LANES]; 4]],
    )
);

/// As [`kernel_generic`] with unweighted phasors, accumulating `y c` (dirty: parts 0, 1) and `c`
/// (window: parts 2, 3).
#[inline(always)]
fn pair_generic(
    c: &Phasors,
    y: &[[f64; LANES]; ROWS],
    s: &Phasors,
    parts: &mut [[[f64; LANES]; 4]],
) {
    let fma = |a: f64, b: f64, c: f64| a.mul_add(b, c);
    let mul_sub = |a: f64, b: f64, c: f64, d: f64| a.mul_add(b, -(c * d));
    let mul_add = |a: f64, b: f64, c: f64, d: f64| a.mul_add(b, c * d);
    let (mut cr, mut ci) = (c.re, c.im);
    let (sr, si) = (s.re, s.im);
    for p in parts.iter_mut() {
        for l in 0..LANES {
            p[0][l] = fma(y[1][l], cr[1][l], fma(y[0][l], cr[0][l], p[0][l]));
            p[1][l] = fma(y[1][l], ci[1][l], fma(y[0][l], ci[0][l], p[1][l]));
            p[2][l] += cr[0][l] + cr[1][l];
            p[3][l] += ci[0][l] + ci[1][l];
        }
        for g in 0..ROWS {
            for l in 0..LANES {
                let (x, z) = (cr[g][l], ci[g][l]);
                cr[g][l] = mul_sub(x, sr[g][l], z, si[g][l]);
                ci[g][l] = mul_add(x, si[g][l], z, sr[g][l]);
            }
        }
    }
}

/// For each frequency of the block: add the group's phasors into the lane-wide partial sums, then
/// advance each phasor by its step. Explicit `mul_add` and a fixed order, so that every
/// instruction set of [`simd`] gives the same bits.
#[inline(always)]
fn kernel_generic(
    c: &Phasors,
    s: &Phasors,
    part_re: &mut [[f64; LANES]],
    part_im: &mut [[f64; LANES]],
) {
    let mul_sub = |a: f64, b: f64, c: f64, d: f64| a.mul_add(b, -(c * d));
    let mul_add = |a: f64, b: f64, c: f64, d: f64| a.mul_add(b, c * d);
    let (mut cr, mut ci) = (c.re, c.im);
    let (sr, si) = (s.re, s.im);
    for (pr, pi) in part_re.iter_mut().zip(part_im.iter_mut()) {
        for l in 0..LANES {
            pr[l] += cr[0][l] + cr[1][l];
            pi[l] += ci[0][l] + ci[1][l];
        }
        for g in 0..ROWS {
            for l in 0..LANES {
                let (x, y) = (cr[g][l], ci[g][l]);
                cr[g][l] = mul_sub(x, sr[g][l], y, si[g][l]);
                ci[g][l] = mul_add(x, si[g][l], y, sr[g][l]);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every instruction set this CPU runs (the dispatcher picks only one) against one `sin_cos`
    /// per term, and bit for bit against the scalar variant.
    #[test]
    fn all_kernels_match_the_naive_sum() {
        let n = 237;
        // A deterministic scatter of times over 40 d and weights in [-1, 1].
        let tau: Vec<f64> = (0..n)
            .map(|r| 40.0 * ((r as f64 * 0.618_033_988_75).fract()))
            .collect();
        let q: Vec<f64> = (0..n)
            .map(|r| ((r * 7919) % 201) as f64 / 100.0 - 1.0)
            .collect();
        let grid = FreqGrid::new(0.013, 0.0025, 3 * SEED_EVERY + 17).unwrap();
        let naive: Vec<Complex64> = grid
            .freqs_cpd()
            .iter()
            .map(|&f| {
                tau.iter()
                    .zip(&q)
                    .map(|(&t, &w)| {
                        let (s, c) = (std::f64::consts::TAU * f * t).sin_cos();
                        Complex64::new(w * c, -w * s)
                    })
                    .sum()
            })
            .collect();
        // Per unit of sum |q|: argument rounding ~4 eps |nu tau| turns in each sum, plus <= 2 eps per
        // recurrence step over a block (doubled), as in tests/spectra_direct.rs.
        let l1: f64 = q.iter().map(|v| v.abs()).sum();
        let tol = l1
            * f64::EPSILON
            * (2.0 * std::f64::consts::TAU * 4.0 * grid.fmax_cpd() * 40.0
                + 4.0 * SEED_EVERY as f64);
        let naive_w: Vec<Complex64> = grid
            .freqs_cpd()
            .iter()
            .map(|&f| {
                tau.iter()
                    .map(|&t| {
                        let (s, c) = (std::f64::consts::TAU * f * t).sin_cos();
                        Complex64::new(c, -s) / n as f64
                    })
                    .sum()
            })
            .collect();
        let max_err = |a: &[Complex64], b: &[Complex64]| {
            a.iter()
                .zip(b)
                .map(|(x, y)| (x - y).norm())
                .fold(0.0, f64::max)
        };
        // The window's weights sum to 1.
        let tol_w = tol / l1;
        let bits = |v: &[Complex64]| -> Vec<[u64; 2]> {
            v.iter().map(|c| [c.re.to_bits(), c.im.to_bits()]).collect()
        };
        // The pair: dirty on a prefix that ends inside a block, window on the whole grid.
        let n_dirty = SEED_EVERY + 100;
        let mut scalar = None;
        for isa in simd::available() {
            // SAFETY: `available` lists only sets this CPU supports.
            let got = unsafe { direct_sum_with(&tau, &q, &grid, isa) };
            let err = max_err(&got, &naive);
            assert!(err <= tol, "{isa}: {err:e} > {tol:e}");
            // SAFETY: as above.
            let (d, w) = unsafe { direct_pair_with(&tau, &q, 1.0 / n as f64, &grid, n_dirty, isa) };
            assert_eq!((d.len(), w.len()), (n_dirty, grid.n()));
            let (ed, ew) = (max_err(&d, &naive[..n_dirty]), max_err(&w, &naive_w));
            assert!(ed <= tol && ew <= tol_w, "{isa} pair: {ed:e}, {ew:e}");
            let these = (bits(&got), bits(&d), bits(&w));
            match &scalar {
                None => scalar = Some(these),
                Some(reference) => assert!(these == *reference, "{isa} differs from scalar"),
            }
        }
    }
}

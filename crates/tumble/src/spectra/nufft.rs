//! The one non-uniform FFT of the spectra: a type-1 NUFFT by Gaussian gridding (Dutt & Rokhlin
//! 1993; Greengard & Lee 2004, SIAM Rev. 46, 443, with their fast exponential factorisation),
//! written from the derivation below. The dirty spectrum, the window and CLEAN's fast path
//! ([`uniform_sum`]) and the fast Lomb-Scargle sums all run through [`Plan::transform`].
//!
//! # The transform
//! For points at `x_j` (turns, in `[0, 1]`) with complex strengths `a_j`, and the modes
//! `m = -kc .. modes - kc`, it returns `F(m) = sum_j a_j exp(+2 pi i m x_j)`. A sum on a uniform
//! frequency grid `f_k = f_c + (k - kc) df` becomes one by `x_j = frac(df t_j)` and
//! `a_j = q_j exp(2 pi i f_c t_j)` (the phase of the central frequency). Several strength vectors
//! at the same points share one kernel evaluation and one pass; a vector at the **doubled phase**
//! `2 x_j` (Lomb-Scargle's `sum w exp(2 i theta)`) is spread in the same pass, onto its own grid of
//! the same plan.
//!
//! Strengths are spread onto `M = R' modes` cells (`R' >= R = 2`, `M` 5-smooth) with the
//! periodised Gaussian `exp(-X^2/(4 tau))`, `X` the distance in radians (`2 pi` per turn), whose
//! Fourier coefficients are `~exp(-m^2 tau)`; after the FFT each mode is divided by that
//! (the deconvolution). With `tau = pi w / (modes^2 R (R - 1/2))` (Greengard & Lee's choice for
//! half-width `w` cells):
//! - aliasing of mode `m` by `m +- M`, worst at `|m| = modes/2`:
//!   `exp(-tau ((M - modes/2)^2 - (modes/2)^2)) = exp(-tau M (M - modes))
//!   = exp(-pi w (R - 1)/(R - 1/2))`;
//! - truncating the kernel beyond `w` cells (`X = 2 pi w / M`), amplified by the deconvolution
//!   `exp(tau modes^2 / 4)` at the band edge:
//!   `exp(-pi^2 w^2/(M^2 tau) + tau modes^2/4) = exp(-pi w ((R - 1/2)/R - 1/(4 R (R - 1/2))))
//!   = exp(-pi w (R - 1)/(R - 1/2))`, the same.
//!
//! Both decay as `exp(-RATE w)`, `RATE = 2 pi (R - 1)/(2R - 1)` = `2 pi / 3` at `R = 2` (one digit
//! per 1.1 cells of half-width; a larger `R` gains little rate for a larger FFT, and the actual
//! `R' >= 2` only improves it). The error of `F(m)` is bounded relative to the 1-norm
//! `l1 = sum |a_j|`; with a factor 4 for the constants the derivation drops (two tails of each
//! term), the **one width rule** is
//!
//! `error <= 4 l1 exp(-RATE w)`, so `w = ceil(ln(4 l1 / abs_tol) / RATE)`, at least 2, at most
//! [`MAX_HALF_WIDTH`] = 16 (`4 e^{-2.09 x 16}` ≈ 1e-14, the rounding floor of the FFT and the
//! deconvolution).
//!
//! Each caller turns its own `rel_tol` into `abs_tol`: [`uniform_sum`] relative to the largest
//! `|S|` it computes (widening when that is smaller than first assumed), Lomb-Scargle relative to
//! the normalised weights (see `lomb_scargle.rs`).
//!
//! # Plans and bits
//! A [`Plan`] (grid size, kernel tables, deconvolution factors, the FFT plan) depends only on
//! `(modes, kc, w)` and is cached, so repeated spectra of one grid (CLEAN, the analysis) plan once.
//! Spreading runs on the instruction set of [`crate::simd`] with plain multiplies and adds, so
//! every set gives the same bits (unit test). Points are spread in at most [`SPREAD_TASKS`]
//! parallel chunks whose grids are summed in chunk order, so the result does not depend on the
//! number of threads either.

use std::sync::Arc;

use num_complex::Complex64;
use rayon::prelude::*;

use super::FreqGrid;
use super::fft::{fft_plan, next_fast_len};
use super::phasor::sin_cos_turns;
use crate::simd;

/// Oversampling of the fine grid (its size over the number of modes), at least.
const OVERSAMPLING: usize = 2;

/// Largest spreading half-width (cells): `4 e^{-RATE 16}` ≈ 1e-14, the rounding floor.
pub(crate) const MAX_HALF_WIDTH: usize = 16;

/// Decay rate of the error with the half-width, `2 pi (R - 1)/(2R - 1)` at `R = 2` (module docs).
const RATE: f64 =
    std::f64::consts::TAU * (OVERSAMPLING as f64 - 1.0) / (2.0 * OVERSAMPLING as f64 - 1.0);

/// Most chunks the points are spread in (each with its own grids, summed in order afterwards): a
/// fixed number, so that the bits do not depend on the thread count. Two: each extra chunk costs
/// its grids' allocation and summation, which on two cores outweighs the parallel spreading.
const SPREAD_TASKS: usize = 2;

/// Fewest points per spreading chunk (a chunk's grids cost a pass of their own to sum).
const MIN_POINTS_PER_TASK: usize = 4096;

/// Plans kept in the cache (most recent first).
const PLAN_CACHE: usize = 8;

/// The absolute error bound of half-width `w` for strengths of 1-norm `l1`: `4 l1 e^{-RATE w}`.
pub(crate) fn error_bound(l1: f64, w: usize) -> f64 {
    4.0 * l1 * (-RATE * w as f64).exp()
}

/// The one width rule: the smallest half-width whose [`error_bound`] is at most `abs_tol`, if
/// within [`MAX_HALF_WIDTH`].
pub(crate) fn width_for(abs_tol: f64, l1: f64) -> Option<usize> {
    let w = ((4.0 * l1 / abs_tol).ln() / RATE).ceil().max(2.0);
    (w.is_finite() && w <= MAX_HALF_WIDTH as f64).then_some(w as usize)
}

/// A point of the transform: position `x` (turns, in `[0, 1]`) with `K` strengths, and `D`
/// strengths at the doubled phase `x2 = frac(2 x)` (`D` is 0 or 1; `x2` unused when 0).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Point<const K: usize, const D: usize> {
    pub x: f64,
    pub a: [Complex64; K],
    pub x2: f64,
    pub b: [Complex64; D],
}

/// Gaussian gridding plan for `modes` output modes `m = -kc .. modes - kc` and half-width `w`.
pub(crate) struct Plan {
    modes: usize,
    kc: usize,
    /// Fine-grid size (>= 2 modes, 5-smooth for the FFT).
    mr: usize,
    /// Half-width of the kernel in cells.
    msp: usize,
    /// `h^2 / (4 tau)`: the kernel is `exp(-c d^2)` for a distance of `d` cells.
    c: f64,
    /// `exp(-c l^2)` for `l = -msp+1 ..= msp` (index `l + msp - 1`).
    e3: Vec<f64>,
    /// `sqrt(pi/tau)/mr exp(m^2 tau)` for the modes in output order.
    deconv: Vec<f64>,
    fft: Arc<dyn rustfft::Fft<f64>>,
}

impl std::fmt::Debug for Plan {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Plan")
            .field("modes", &self.modes)
            .field("kc", &self.kc)
            .field("mr", &self.mr)
            .field("msp", &self.msp)
            .finish_non_exhaustive()
    }
}

/// The plan of `(modes, kc, w)`, from the process's cache (built once per key while it stays
/// among the [`PLAN_CACHE`] most recent). `modes >= 2`, `kc < modes`, `2 <= w <=`
/// [`MAX_HALF_WIDTH`].
pub(crate) fn plan(modes: usize, kc: usize, w: usize) -> Arc<Plan> {
    static CACHE: super::cache::RecentCache<(usize, usize, usize), Arc<Plan>> =
        super::cache::RecentCache::new(PLAN_CACHE);
    CACHE.get_or_make((modes, kc, w), || Arc::new(Plan::new(modes, kc, w)))
}

impl Plan {
    fn new(modes: usize, kc: usize, msp: usize) -> Plan {
        debug_assert!(modes >= 2 && kc < modes && (2..=MAX_HALF_WIDTH).contains(&msp));
        // At least R modes and room for the kernel to wrap only once.
        let mr = next_fast_len((OVERSAMPLING * modes).max(4 * msp + 4).max(8));
        let r = mr as f64 / modes as f64;
        let m = modes as f64;
        let tau = std::f64::consts::PI * msp as f64 / (m * m * r * (r - 0.5));
        let h = std::f64::consts::TAU / mr as f64;
        let c = h * h / (4.0 * tau);
        let e3 = (-(msp as i64) + 1..=msp as i64)
            .map(|l| (-c * (l * l) as f64).exp())
            .collect();
        let scale = (std::f64::consts::PI / tau).sqrt() / mr as f64;
        let deconv = (0..modes)
            .map(|k| {
                let m = (k as i64 - kc as i64) as f64;
                scale * (m * m * tau).exp()
            })
            .collect();
        Plan {
            modes,
            kc,
            mr,
            msp,
            c,
            e3,
            deconv,
            fft: fft_plan(mr, rustfft::FftDirection::Inverse),
        }
    }

    /// Kernel weights of a point at `x` turns: returns the first padded cell index and fills `v`
    /// (length `2 msp`). Padded cell `q` is periodic cell `(q - msp) mod mr`.
    #[inline(always)]
    fn weights(&self, x: f64, v: &mut [f64]) -> usize {
        let pos = x * self.mr as f64;
        // x = 1 (by rounding) clamps to the last cell, one cell from it: still within the kernel.
        let m0 = (pos as usize).min(self.mr - 1);
        let d = pos - m0 as f64;
        let e1 = (-self.c * d * d).exp();
        let e2 = (2.0 * self.c * d).exp();
        let inv = 1.0 / e2;
        // Factorised Gaussian (Greengard & Lee): exp(-c (d - l)^2) = e1 e2^l e3(l).
        let msp = self.msp;
        let mut p = e1;
        for l in 0..msp {
            v[msp - 1 + l] = p * self.e3[msp - 1 + l];
            p *= e2;
        }
        v[2 * msp - 1] = p * self.e3[2 * msp - 1];
        let mut p = e1 * inv;
        for l in 1..msp {
            v[msp - 1 - l] = p * self.e3[msp - 1 - l];
            p *= inv;
        }
        // Cells l = -msp+1 ..= msp around m0, padded by msp.
        m0 + 1
    }

    /// Spreads `pts` onto `K + D` padded grids (the `K` strengths share one kernel evaluation).
    /// Plain multiplies and adds (no fusion on any instruction set), so every set of [`simd`]
    /// gives the same bits.
    #[inline(always)]
    fn spread_generic<const K: usize, const D: usize>(
        &self,
        pts: &[Point<K, D>],
    ) -> Vec<Vec<Complex64>> {
        let width = 2 * self.msp;
        let len = self.mr + 2 * self.msp + 1;
        let mut grids = vec![vec![Complex64::ZERO; len]; K + D];
        let mut v = vec![0.0; width];
        let add = |g: &mut [Complex64], c: Complex64, v: &[f64]| {
            for (cell, &vl) in g.iter_mut().zip(v) {
                // Plain mul + add: `mul_add` is a libm call without the FMA target feature.
                cell.re += c.re * vl;
                cell.im += c.im * vl;
            }
        };
        let (near, doubled) = grids.split_at_mut(K);
        for p in pts {
            let q = self.weights(p.x, &mut v);
            for (g, &a) in near.iter_mut().zip(&p.a) {
                add(&mut g[q..q + width], a, &v);
            }
            for (g, &b) in doubled.iter_mut().zip(&p.b) {
                let q = self.weights(p.x2, &mut v);
                add(&mut g[q..q + width], b, &v);
            }
        }
        grids
    }

    /// Folds a padded grid, transforms it, and returns `F(m)` for `m = -kc .. modes - kc`.
    fn finish(&self, padded: &[Complex64]) -> Vec<Complex64> {
        let (mr, msp, kc) = (self.mr, self.msp, self.kc);
        // Padded cell q is cell (q - msp) mod mr; mr > 2 msp + 1 (see `new`), so the two
        // overhangs wrap once.
        let mut buf = padded[msp..msp + mr].to_vec();
        for (b, p) in buf[mr - msp..].iter_mut().zip(&padded[..msp]) {
            *b += p;
        }
        for (b, p) in buf.iter_mut().zip(&padded[msp + mr..]) {
            *b += p;
        }
        // Inverse direction: sum_p g_p exp(+2 pi i m p / mr).
        let mut scratch = vec![Complex64::ZERO; self.fft.get_inplace_scratch_len()];
        self.fft.process_with_scratch(&mut buf, &mut scratch);
        // Modes -kc..0 sit at the end of the FFT output, 0..modes-kc at its start.
        let negative = buf[mr - kc..].iter();
        let positive = buf[..self.modes - kc].iter();
        negative
            .chain(positive)
            .zip(&self.deconv)
            .map(|(b, d)| b * d)
            .collect()
    }

    /// The transform of every strength vector of `pts` (`K` at `x`, then `D` at `2x`), each
    /// `modes` long, with `spread` one of the dispatched spreading kernels below.
    pub(crate) fn transform<const K: usize, const D: usize>(
        &self,
        pts: &[Point<K, D>],
        spread: fn(&Plan, &[Point<K, D>]) -> Vec<Vec<Complex64>>,
    ) -> Vec<Vec<Complex64>> {
        let tasks = SPREAD_TASKS
            .min(pts.len().div_ceil(MIN_POINTS_PER_TASK))
            .max(1);
        let per_task = pts.len().div_ceil(tasks).max(1);
        let mut parts: Vec<Vec<Vec<Complex64>>> = pts
            .par_chunks(per_task)
            .map(|chunk| spread(self, chunk))
            .collect();
        let mut grids = if parts.is_empty() {
            vec![vec![Complex64::ZERO; self.mr + 2 * self.msp + 1]; K + D]
        } else {
            parts.remove(0)
        };
        // In chunk order: the same bits for any number of threads.
        for part in &parts {
            for (ga, gb) in grids.iter_mut().zip(part) {
                for (x, y) in ga.iter_mut().zip(gb) {
                    *x += y;
                }
            }
        }
        grids.par_iter().map(|g| self.finish(g)).collect()
    }
}

#[inline(always)]
fn spread_1_0(plan: &Plan, pts: &[Point<1, 0>]) -> Vec<Vec<Complex64>> {
    plan.spread_generic(pts)
}

#[inline(always)]
fn spread_2_1(plan: &Plan, pts: &[Point<2, 1>]) -> Vec<Vec<Complex64>> {
    plan.spread_generic(pts)
}

simd::simd_dispatch!(
    /// One strength vector ([`Plan::spread_generic`]) on the instruction set of [`simd::isa`].
    pub(crate) fn spread_one / spread_one_on => spread_1_0(plan: &Plan, pts: &[Point<1, 0>])
        -> Vec<Vec<Complex64>>
);

simd::simd_dispatch!(
    /// Two strength vectors and one at the doubled phase (Lomb-Scargle) on the instruction set of
    /// [`simd::isa`].
    pub(crate) fn spread_two_doubled / spread_two_doubled_on
        => spread_2_1(plan: &Plan, pts: &[Point<2, 1>]) -> Vec<Vec<Complex64>>
);

/// `sum_r q_r exp(-2 pi i nu_k tau_r)` for real `q` on a uniform grid, with error bound at most
/// `rel_tol` of the largest `|value|`; `None` when that needs more than [`MAX_HALF_WIDTH`] (use
/// the direct sum).
///
/// The width is first chosen for `max |S| ~ ||q||_2` (usually `max |S| >~ ||q||_2`: Parseval over
/// a grid that resolves the sampling), then checked against the computed `max |S|` and widened if
/// the grid holds only small values (a narrow band between the sidelobes of an evenly sampled
/// series, say).
pub(crate) fn uniform_sum(
    tau: &[f64],
    q: &[f64],
    grid: &FreqGrid,
    rel_tol: f64,
) -> Option<Vec<Complex64>> {
    let l1: f64 = q.iter().map(|v| v.abs()).sum();
    let l2 = q.iter().map(|v| v * v).sum::<f64>().sqrt();
    if l2 == 0.0 {
        return Some(vec![Complex64::ZERO; grid.n()]);
    }
    let n = grid.n();
    let (modes, kc) = (n.max(2), n / 2);
    let f_centre = grid.freq_cpd(kc);
    let df = grid.df_cpd();
    // exp(-2 pi i f t) = conj(exp(+2 pi i f t)) for real q: the transform of a_r =
    // q_r exp(2 pi i f_c tau_r) at x_r = frac(df tau_r), conjugated.
    let pts: Vec<Point<1, 0>> = tau
        .par_iter()
        .zip(q)
        .with_min_len(MIN_POINTS_PER_TASK)
        .map(|(&t, &qr)| {
            let xt = df * t;
            let (s, c) = sin_cos_turns(f_centre * t);
            Point {
                x: xt - xt.floor(),
                a: [Complex64::new(qr * c, qr * s)],
                x2: 0.0,
                b: [],
            }
        })
        .collect();
    let mut w = width_for(rel_tol * l2, l1)?;
    loop {
        let f = plan(modes, kc, w).transform(&pts, spread_one);
        let s: Vec<Complex64> = f[0][..n].iter().map(|v| v.conj()).collect();
        let max = s.iter().map(|v| v.norm()).fold(0.0, f64::max);
        if error_bound(l1, w) <= rel_tol * max {
            return Some(s);
        }
        let wider = width_for(rel_tol * max, l1)?;
        if wider <= w {
            return Some(s);
        }
        w = wider;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The spreading gives the scalar variant's bits on every instruction set (seeded points, a
    /// width and size where the kernel wraps around the periodic grid), for both kernels.
    #[test]
    fn spreading_every_isa_same_bits() {
        use rand::{RngExt, SeedableRng};
        let mut rng = rand_pcg::Pcg64::seed_from_u64(21);
        let plan = plan(300, 150, width_for(1e-11, 1.0).unwrap());
        let mut c = || Complex64::new(rng.random::<f64>() - 0.5, rng.random::<f64>() - 0.5);
        let strengths: Vec<[Complex64; 3]> = (0..500).map(|_| [c(), c(), c()]).collect();
        // Points near both ends of the period as well as inside.
        let x = |k: usize| (k as f64 * 0.618_033_988_75).fract();
        let two: Vec<Point<2, 1>> = strengths
            .iter()
            .enumerate()
            .map(|(k, a)| Point {
                x: x(k),
                a: [a[0], a[1]],
                x2: (2.0 * x(k)).fract(),
                b: [a[2]],
            })
            .collect();
        let one: Vec<Point<1, 0>> = strengths
            .iter()
            .enumerate()
            .map(|(k, a)| Point {
                x: x(k),
                a: [a[0]],
                x2: 0.0,
                b: [],
            })
            .collect();
        let bits = |g: Vec<Vec<Complex64>>| -> Vec<u64> {
            g.iter()
                .flatten()
                .flat_map(|z| [z.re.to_bits(), z.im.to_bits()])
                .collect()
        };
        // SAFETY: every set comes from `simd::available`.
        let ref_two = bits(unsafe { spread_two_doubled_on(simd::Isa::Scalar, &plan, &two) });
        let ref_one = bits(unsafe { spread_one_on(simd::Isa::Scalar, &plan, &one) });
        assert!(ref_two.iter().any(|&b| b != 0) && ref_one.iter().any(|&b| b != 0));
        for isa in simd::available() {
            let got = bits(unsafe { spread_two_doubled_on(isa, &plan, &two) });
            assert!(got == ref_two, "spreading (2 + doubled) on {isa}");
            let got = bits(unsafe { spread_one_on(isa, &plan, &one) });
            assert!(got == ref_one, "spreading (1) on {isa}");
        }
    }

    /// The transform against the naive sum `sum_j a_j exp(2 pi i m x_j)` at every width of the
    /// rule, within its bound, for both kernels (the doubled phase included); one serial chunk
    /// agrees with the chunked spreading to rounding.
    #[test]
    fn transform_matches_naive_sum_within_the_bound() {
        use rand::{RngExt, SeedableRng};
        let mut rng = rand_pcg::Pcg64::seed_from_u64(3);
        let (modes, kc) = (37, 18);
        let n_pts = 9000; // more than one spreading chunk
        let pts: Vec<Point<2, 1>> = (0..n_pts)
            .map(|_| {
                let x: f64 = rng.random();
                let mut c = || Complex64::new(rng.random::<f64>() - 0.5, rng.random::<f64>() - 0.5);
                Point {
                    x,
                    a: [c(), c()],
                    x2: (2.0 * x).fract(),
                    b: [c()],
                }
            })
            .collect();
        let naive = |vec: usize, m: i64| -> Complex64 {
            pts.iter()
                .map(|p| {
                    let (a, x) = match vec {
                        0 | 1 => (p.a[vec], p.x),
                        _ => (p.b[0], p.x2),
                    };
                    let (s, c) = (std::f64::consts::TAU * m as f64 * x).sin_cos();
                    a * Complex64::new(c, s)
                })
                .sum()
        };
        let exact: Vec<Vec<Complex64>> = (0..3)
            .map(|v| (0..modes).map(|k| naive(v, k as i64 - kc as i64)).collect())
            .collect();
        let l1: Vec<f64> = (0..3)
            .map(|v| {
                pts.iter()
                    .map(|p| if v < 2 { p.a[v].norm() } else { p.b[0].norm() })
                    .sum()
            })
            .collect();
        for w in [2, 4, 7, 10, 13, MAX_HALF_WIDTH] {
            let p = plan(modes, kc, w);
            let got = p.transform(&pts, spread_two_doubled);
            for v in 0..3 {
                let err = got[v]
                    .iter()
                    .zip(&exact[v])
                    .map(|(a, b)| (a - b).norm())
                    .fold(0.0, f64::max);
                // Rounding of the naive sums and the FFT: ~1e-13 of l1 (9000 terms).
                let bound = error_bound(l1[v], w) + 1e-13 * l1[v];
                assert!(err <= bound, "w {w} vector {v}: {err:e} > {bound:e}");
            }
            let serial = spread_two_doubled(&p, &pts);
            let serial: Vec<Vec<Complex64>> = serial.iter().map(|g| p.finish(g)).collect();
            for (a, b) in serial.iter().flatten().zip(got.iter().flatten()) {
                assert!((a - b).norm() <= 1e-12 * l1[0], "{a} vs {b}");
            }
        }
    }

    #[test]
    fn width_rule() {
        // 4 e^{-2.094 w} <= tol: ln(4e4) / 2.094 = 5.06, so w = 6 for 1e-4 (l1 = 1); the bound
        // holds at the chosen width and fails one narrower.
        for tol in [1e-2, 1e-4, 1e-7, 1e-10, 1e-13] {
            let w = width_for(tol, 1.0).unwrap();
            assert!(error_bound(1.0, w) <= tol);
            assert!(w == 2 || error_bound(1.0, w - 1) > tol, "{tol}: {w}");
        }
        assert_eq!(width_for(1e-4, 1.0), Some(6));
        assert_eq!(width_for(1e-20, 1.0), None);
    }
}

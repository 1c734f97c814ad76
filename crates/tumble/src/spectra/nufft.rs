//! Non-uniform FFT of the Fourier sums on a uniform frequency grid (Gaussian gridding in the manner
//! of Dutt & Rokhlin 1993 and Greengard & Lee 2004; written from the derivation below).
//!
//! We want `S_k = sum_r q_r exp(-2 pi i (f0 + k df) tau_r)`, `k = 0..n`. With the centre index
//! `kc = n/2`, `k' = k - kc`, `x_r = frac(df tau_r)` and `q''_r = q_r exp(-2 pi i (f0 + kc df) tau_r)`,
//! this is the type-1 NUFFT `F(k') = sum_r q''_r exp(-2 pi i k' x_r)`, `|k'| <= n'/2`, of points
//! on the unit circle (period 1 in x, since k' is an integer).
//!
//! Spread `u(x) = sum_r q''_r g(x - x_r)` with the periodised Gaussian `g(x) = sum_l
//! exp(-(x-l)^2/(2 s^2))`, whose Fourier coefficients are `g^(k) = s sqrt(2 pi) exp(-2 pi^2 s^2 k^2)`,
//! so `F(k) = u^(k) / g^(k)`. `u^(k)` comes from the FFT of u on `M = R n'` points. Two errors,
//! relative to `sum |q|` (after the division by `g^(k)`, worst at `|k| = n'/2`):
//! - aliasing of `u^(k +- M)`: `exp(-2 pi^2 s^2 M (M - n'))`;
//! - truncating g to `w` grid points either side: `~exp(-(w/M)^2/(2 s^2) + pi^2 s^2 n'^2/2)`.
//!
//! With `v = pi^2 s^2 n'^2`, equal exponents give `v = pi w / (R (2R - 1))` and the error
//! `~exp(-2 pi w (R - 1)/(2R - 1))`: for R = 2, `e^{-2.09 w}` (one digit per ~1.1 grid points of
//! half-width; doubling R to 4 would only gain a factor 1.29 in the rate for a 2x larger FFT).
//! The bound is relative to `sum |q|`; the output is judged relative to `max |S|`, which is usually
//! `>~ ||q||_2` (Parseval over a grid that resolves the sampling), so `w` is first chosen for that,
//! with a factor 4 of margin for the constants, and widened if the computed `max |S|` is smaller.

use num_complex::Complex64;

use super::FreqGrid;
use super::direct::sin_cos_turns;
use super::fft::{fft_plan, next_fast_len};

/// Oversampling of the fine grid (its size over the number of modes).
const OVERSAMPLING: f64 = 2.0;

/// Largest spreading half-width (grid points): `e^{-2.09 x 16}` ≈ 3e-15, the rounding floor.
const MAX_HALF_WIDTH: usize = 16;

/// Decay rate of the error with the half-width, `2 pi (R - 1)/(2R - 1)` (see the module docs).
const RATE: f64 = std::f64::consts::TAU * (OVERSAMPLING - 1.0) / (2.0 * OVERSAMPLING - 1.0);

/// Absolute error bound of half-width `w` for weights of 1-norm `l1`: `4 l1 e^{-RATE w}` (4: margin
/// for the constants of the two error terms, which the derivation drops).
fn error_bound(l1: f64, w: usize) -> f64 {
    4.0 * l1 * (-RATE * w as f64).exp()
}

/// Smallest half-width whose bound is at most `abs_tol`, if within [`MAX_HALF_WIDTH`].
fn width_for(abs_tol: f64, l1: f64) -> Option<usize> {
    let w = ((4.0 * l1 / abs_tol).ln() / RATE).ceil().max(2.0);
    (w.is_finite() && w <= MAX_HALF_WIDTH as f64).then_some(w as usize)
}

/// `sum_r q_r exp(-2 pi i nu_k tau_r)` on a uniform grid, with error bound at most `rel_tol` of the
/// largest value; `None` when that needs more than [`MAX_HALF_WIDTH`] (use the direct sum).
///
/// The width is first chosen for `max |S| ~ ||q||_2`, then checked against the computed `max |S|`
/// and widened if the grid holds only small values (a narrow band between the sidelobes of an
/// evenly sampled series, say).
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
    let mut w = width_for(rel_tol * l2, l1)?;
    loop {
        let s = sum_with_width(tau, q, grid, w);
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

/// The NUFFT with spreading half-width `w`.
fn sum_with_width(tau: &[f64], q: &[f64], grid: &FreqGrid, w: usize) -> Vec<Complex64> {
    let n = grid.n();
    let kc = n / 2;
    // Modes k' in [-kc, n - 1 - kc]; the analysis uses the symmetric band |k'| <= n'/2.
    let n_modes = (2 * kc.max(n - 1 - kc)).max(1);
    let m = next_fast_len(((OVERSAMPLING * n_modes as f64).ceil() as usize).max(4 * (2 * w + 1)));
    let r_actual = m as f64 / n_modes as f64;
    // Balanced width for the actual oversampling (>= 2, so the error only improves).
    let v = std::f64::consts::PI * w as f64 / (r_actual * (2.0 * r_actual - 1.0));
    let s2 = v / (std::f64::consts::PI.powi(2) * (n_modes as f64).powi(2));
    let mf = m as f64;

    // Spreading with the factorisation exp(-(j/M - d)^2/2s^2) = e^{-d^2/2s^2} (e^{d/(M s^2)})^j
    // e^{-j^2/(2 M^2 s^2)}: two exp per point instead of 2w + 1.
    let tail: Vec<f64> = (0..=w)
        .map(|j| (-((j * j) as f64) / (2.0 * mf * mf * s2)).exp())
        .collect();
    let f_centre = grid.freq_cpd(kc);
    let mut fine = vec![Complex64::ZERO; m];
    let wi = w as isize;
    for (&t, &qr) in tau.iter().zip(q) {
        let xt = grid.df_cpd() * t;
        let x = xt - xt.floor();
        let (s, c) = sin_cos_turns(f_centre * t);
        let qq = Complex64::new(qr * c, -qr * s);
        let pos = x * mf;
        let m0 = pos.round();
        let d = (pos - m0) / mf;
        let e1 = (-d * d / (2.0 * s2)).exp();
        let e2 = (d / (mf * s2)).exp();
        let m0 = m0 as isize;
        // j = 0 and j > 0 with e2^j, j < 0 with e2^-j.
        let base = qq * e1;
        let (mut up, mut down) = (1.0, 1.0);
        let inv_e2 = 1.0 / e2;
        fine[m0.rem_euclid(m as isize) as usize] += base;
        for j in 1..=wi {
            up *= e2;
            down *= inv_e2;
            let tj = tail[j as usize];
            fine[(m0 + j).rem_euclid(m as isize) as usize] += base * (up * tj);
            fine[(m0 - j).rem_euclid(m as isize) as usize] += base * (down * tj);
        }
    }
    fft_plan(m, rustfft::FftDirection::Forward).process(&mut fine);

    let g_scale = (s2 * std::f64::consts::TAU).sqrt();
    (0..n)
        .map(|k| {
            let kp = k as isize - kc as isize;
            let g_hat =
                g_scale * (-2.0 * std::f64::consts::PI.powi(2) * s2 * (kp * kp) as f64).exp();
            fine[kp.rem_euclid(m as isize) as usize] / (mf * g_hat)
        })
        .collect()
}

//! CLEAN deconvolution of the dirty spectrum (Roberts, Lehar & Dreher 1987, AJ 93, 968).
//!
//! The residual starts as the dirty spectrum `D` on `0..=fmax`. Each iteration takes the frequency
//! `nu_p` of the largest `|R|`, solves `R(nu_p) = a + a* W(2 nu_p)` for the complex amplitude of the
//! `+nu_p` component (the `-nu_p` mirror leaks into `+nu_p` through the window),
//! `a = [R(nu_p) - R*(nu_p) W(2 nu_p)] / (1 - |W(2 nu_p)|^2)`, and subtracts `g a W(nu - nu_p) +
//! g a* W(nu + nu_p)` (gain g). The window is needed on `0..=2 fmax` (and by Hermitian symmetry at
//! negative frequencies). The clean spectrum is the components convolved with a Gaussian beam fitted
//! to the window's main lobe, plus the residual, both at the data's mean epoch.

use num_complex::Complex64;
use rayon::prelude::*;

use super::direct::{Prepared, dirty_and_window_direct, hermitian_sum};
use super::{FreqGrid, SpectraError, Spectrum, SpectrumKind, SumMethod};
use super::{MAX_GRID_LEN, check_grid};
use crate::progress::Progress;
use crate::timeseries::TimeSeries;

/// Below this `1 - |W(2 nu_p)|^2` the component and its mirror are not separable (`nu_p` within
/// ~1e-6/T of zero, or exactly 0); the peak is then split evenly, `a = R/2`, which is exact at
/// `nu_p = 0` where `W(2 nu_p) = 1` and `R(0)` is real.
const MIRROR_DENOM_MIN: f64 = 1e-12;

/// The beam is truncated where it falls below `exp(-BEAM_CUTOFF_SIGMAS^2 / 2)` ≈ 1.3e-14 of its
/// peak, below the rounding of the residual it is added to.
const BEAM_CUTOFF_SIGMAS: f64 = 8.0;

/// Options of [`clean`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CleanOptions {
    /// Highest frequency of the clean spectrum, c/d.
    pub fmax_cpd: f64,
    /// Grid step, c/d, at most `1/(2T)`; default `1/(oversampling T)`.
    pub df_cpd: Option<f64>,
    /// Points per resolution element `1/T` when `df_cpd` is not given, at least 2.
    pub oversampling: f64,
    /// Fraction of each peak removed per iteration, in (0, 1].
    pub gain: f64,
    /// Iteration limit.
    pub max_iterations: usize,
    /// Stop when the largest residual sinusoid amplitude `2 |R|` (mag) falls below this.
    pub noise_threshold: Option<f64>,
    /// How the dirty spectrum and the window are summed.
    pub method: SumMethod,
}

impl Default for CleanOptions {
    fn default() -> Self {
        CleanOptions {
            fmax_cpd: 20.0,
            df_cpd: None,
            oversampling: 10.0,
            gain: 0.5,
            max_iterations: 500,
            noise_threshold: None,
            method: SumMethod::Direct,
        }
    }
}

/// One clean component: the real sinusoid `amplitude cos(2 pi freq (t - t_ref) + phase)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CleanComponent {
    pub freq_cpd: f64,
    /// Of the real sinusoid, mag.
    pub amplitude_mag: f64,
    /// At `t_ref_days` of the result, rad.
    pub phase_rad: f64,
}

/// Why CLEAN stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StopReason {
    /// `max_iterations` were made.
    IterationLimit,
    /// The largest residual amplitude fell below `noise_threshold`.
    NoiseThreshold,
    /// The residual is exactly zero (nothing left to clean).
    ZeroResidual,
}

/// Output of [`clean`].
#[derive(Debug, Clone, PartialEq)]
pub struct CleanResult {
    /// `0..=fmax`, non-negative frequencies.
    pub grid: FreqGrid,
    pub dirty_power: Vec<f64>,
    pub clean_power: Vec<f64>,
    pub residual_power: Vec<f64>,
    /// Over `0..=2 fmax` (Hermitian: `W(-nu) = W*(nu)`).
    pub window: Spectrum<Complex64>,
    /// Merged per frequency bin, strongest first.
    pub components: Vec<CleanComponent>,
    /// Standard deviation of the Gaussian clean beam (in the complex amplitude), c/d.
    pub beam_sigma_cpd: f64,
    pub iterations: usize,
    pub stop_reason: StopReason,
    /// Time origin of the phases (the first time of the series), days.
    pub t_ref_days: f64,
    /// Weighted mean time of the data relative to `t_ref_days`, days: components are merged at this
    /// epoch, where the phase of a line is least correlated with its frequency.
    pub t_mid_rel_days: f64,
}

impl CleanResult {
    /// Components merged into one sinusoid per line: the strongest remaining component absorbs every
    /// remaining one within `radius_cpd` of it (no chaining, so a weak bridge of noise components
    /// cannot join two lines), complex amplitudes summed at the data's mean epoch (so that a line
    /// falling between grid bins, split by CLEAN over neighbouring bins, is counted whole),
    /// frequency the amplitude-weighted mean. A radius of the beam's half width at half maximum
    /// (`1.18 beam_sigma_cpd`, about the resolution limit) merges a line's bins without merging
    /// resolved lines. Strongest first.
    pub fn merged_components(&self, radius_cpd: f64) -> Vec<CleanComponent> {
        let at_mid = |c: &CleanComponent| {
            Complex64::from_polar(
                0.5 * c.amplitude_mag,
                c.phase_rad + std::f64::consts::TAU * c.freq_cpd * self.t_mid_rel_days,
            )
        };
        // `components` is strongest first.
        let mut used = vec![false; self.components.len()];
        let mut out: Vec<CleanComponent> = Vec::new();
        for (i, head) in self.components.iter().enumerate() {
            if used[i] {
                continue;
            }
            let (mut sum, mut weight, mut moment) = (Complex64::ZERO, 0.0, 0.0);
            for (j, c) in self.components.iter().enumerate().skip(i) {
                if !used[j] && (c.freq_cpd - head.freq_cpd).abs() <= radius_cpd {
                    used[j] = true;
                    sum += at_mid(c);
                    weight += c.amplitude_mag;
                    moment += c.amplitude_mag * c.freq_cpd;
                }
            }
            let freq = moment / weight;
            out.push(CleanComponent {
                freq_cpd: freq,
                amplitude_mag: 2.0 * sum.norm(),
                phase_rad: wrap_phase(
                    sum.arg() - std::f64::consts::TAU * freq * self.t_mid_rel_days,
                ),
            });
        }
        out.sort_by(|a, b| b.amplitude_mag.total_cmp(&a.amplitude_mag));
        out
    }
}

impl CleanResult {
    /// The noise floor of the clean spectrum, for the SNR of its peaks
    /// ([`super::find_peaks_with_noise`]`(grid, clean_power, noise_floor(), ..)`): the upper
    /// envelope of `clean_power`, straight lines through its local maxima (flat beyond the first
    /// and last). CLEAN takes the noise out of the residual along with the lines (after 500
    /// iterations the residual is far below the noise), and the noise comes back as restored
    /// beams of the components it placed on noise peaks; between those beams the spectrum is near
    /// zero. So neither the residual nor the clean spectrum's median measures the noise (SNRs of
    /// 1e5 with 0.05 mag of noise), while the median of this envelope near a line is the height of
    /// the typical restored noise peak beside it.
    pub fn noise_floor(&self) -> Vec<f64> {
        let p = &self.clean_power;
        let n = p.len();
        let maxima: Vec<usize> = (0..n)
            .filter(|&k| (k == 0 || p[k] >= p[k - 1]) && (k + 1 == n || p[k] > p[k + 1]))
            .collect();
        let mut out = vec![0.0; n];
        let (Some(&first), Some(&last)) = (maxima.first(), maxima.last()) else {
            return p.clone();
        };
        out[..=first].fill(p[first]);
        out[last..].fill(p[last]);
        for w in maxima.windows(2) {
            let (a, b) = (w[0], w[1]);
            for (k, o) in out.iter_mut().enumerate().take(b + 1).skip(a) {
                let x = (k - a) as f64 / (b - a) as f64;
                *o = p[a] + x * (p[b] - p[a]);
            }
        }
        out
    }
}

fn wrap_phase(p: f64) -> f64 {
    p.rem_euclid(std::f64::consts::TAU)
}

fn invalid(name: &'static str, value: f64, reason: &'static str) -> SpectraError {
    SpectraError::InvalidParameter {
        name,
        value,
        reason,
    }
}

impl CleanOptions {
    /// Error unless every option is in range.
    pub fn validate(&self) -> Result<(), SpectraError> {
        if !(self.fmax_cpd.is_finite() && self.fmax_cpd > 0.0) {
            return Err(invalid(
                "fmax_cpd",
                self.fmax_cpd,
                "must be positive and finite",
            ));
        }
        if let Some(df) = self.df_cpd {
            if !(df.is_finite() && df > 0.0) {
                return Err(invalid("df_cpd", df, "must be positive and finite"));
            }
        } else if !(self.oversampling.is_finite() && self.oversampling > 0.0) {
            return Err(invalid(
                "oversampling",
                self.oversampling,
                "must be positive and finite",
            ));
        }
        if !(self.gain > 0.0 && self.gain <= 1.0) {
            return Err(invalid("gain", self.gain, "must be in (0, 1]"));
        }
        if let Some(th) = self.noise_threshold
            && !(th.is_finite() && th >= 0.0)
        {
            return Err(invalid(
                "noise_threshold",
                th,
                "must be non-negative and finite",
            ));
        }
        self.method.validate()
    }
}

/// CLEAN the dirty spectrum of `series` (Roberts et al. 1987). Progress: one unit per sum (dirty
/// spectrum, window), per iteration and for the restoration.
pub fn clean(
    series: &TimeSeries,
    opts: &CleanOptions,
    progress: &dyn Progress,
) -> Result<CleanResult, SpectraError> {
    opts.validate()?;
    let prep = Prepared::new(series, "CLEAN")?;
    let span = series.span_days();
    let df = opts.df_cpd.unwrap_or(1.0 / (opts.oversampling * span));
    // Times lie within T/2 of their centre, so every phasor of W(nu) stays within a quarter turn of
    // the others for nu < 1/(2T): the main lobe reaches at least that far, and a grid step up to it
    // puts a sample on the lobe for the beam fit. A coarser step may land on an alias instead.
    if df * span > 0.5 {
        return Err(match opts.df_cpd {
            Some(d) => invalid(
                "df_cpd",
                d,
                "must be at most 1/(2T) to resolve the window's main lobe",
            ),
            None => invalid(
                "oversampling",
                opts.oversampling,
                "must be at least 2 to resolve the window's main lobe",
            ),
        });
    }
    if opts.fmax_cpd / df >= (MAX_GRID_LEN / 2) as f64 {
        return Err(SpectraError::InvalidGrid {
            reason: format!(
                "fmax {} c/d at step {df} c/d needs more than {} frequencies",
                opts.fmax_cpd,
                MAX_GRID_LEN / 2
            ),
        });
    }
    let grid = FreqGrid::from_range(0.0, opts.fmax_cpd, df)?;
    let n = grid.n();
    let wgrid = FreqGrid::new(0.0, df, 2 * n - 1)?;
    check_grid(&wgrid)?;
    progress.start(opts.max_iterations as u64 + 3);

    let q = prep.centred_weights(series);
    let inv_n = 1.0 / series.len() as f64;
    let (dirty, w) = match opts.method {
        // One recurrence for both sums on 0..=fmax (both grids start at 0 with the same step).
        SumMethod::Direct => {
            let pair = dirty_and_window_direct(&prep.tau_days, &q, inv_n, &wgrid, n);
            progress.advance(2);
            pair
        }
        SumMethod::Fast { .. } => {
            let dirty = hermitian_sum(&prep.tau_days, &q, &grid, opts.method);
            progress.advance(1);
            let w = hermitian_sum(
                &prep.tau_days,
                &vec![inv_n; series.len()],
                &wgrid,
                opts.method,
            );
            progress.advance(1);
            (dirty, w)
        }
    };
    let t_mid_rel_days = prep.tau_days.iter().sum::<f64>() * inv_n;

    // Structure of arrays: the update below vectorises (8 flops per bin).
    let (mut res_re, mut res_im): (Vec<f64>, Vec<f64>) = dirty.iter().map(|v| (v.re, v.im)).unzip();
    let (w_re, w_im): (Vec<f64>, Vec<f64>) = w.iter().map(|v| (v.re, v.im)).unzip();
    let mut power: Vec<f64> = dirty.iter().map(|v| v.norm_sqr()).collect();
    let mut best = argmax(&power);
    let mut bins = vec![Complex64::ZERO; n];
    let mut iterations = 0;
    let threshold2 = opts.noise_threshold.map(|t| 0.25 * t * t);
    let stop_reason = loop {
        if iterations == opts.max_iterations {
            break StopReason::IterationLimit;
        }
        let (p, peak2) = best;
        if peak2 <= 0.0 {
            break StopReason::ZeroResidual;
        }
        if threshold2.is_some_and(|t2| peak2 < t2) {
            break StopReason::NoiseThreshold;
        }
        let rp = Complex64::new(res_re[p], res_im[p]);
        let w2 = w[2 * p];
        let denom = 1.0 - w2.norm_sqr();
        let a = if denom > MIRROR_DENOM_MIN {
            (rp - rp.conj() * w2) / denom
        } else {
            0.5 * rp
        };
        let c = opts.gain * a;
        bins[p] += c;
        // R_k -= c W(nu_k - nu_p) + c* W(nu_k + nu_p), W(-nu) = W*(nu). Large grids are split
        // over threads (each slice then stays in its core's cache); the elementwise update and the
        // first-index maximum give the same bits either way.
        best = if n >= PARALLEL_MIN_BINS {
            let chunk = n
                .div_ceil(rayon::current_num_threads())
                .max(PARALLEL_MIN_BINS / 4);
            res_re
                .par_chunks_mut(chunk)
                .zip(res_im.par_chunks_mut(chunk))
                .zip(power.par_chunks_mut(chunk))
                .enumerate()
                .map(|(i, ((rr, ri), pw))| {
                    subtract(i * chunk, rr, ri, pw, p, c, &w_re, &w_im);
                    let (k, m) = argmax(pw);
                    (i * chunk + k, m)
                })
                .reduce(
                    || (usize::MAX, f64::NEG_INFINITY),
                    |a, b| {
                        if b.1 > a.1 || (b.1 == a.1 && b.0 < a.0) {
                            b
                        } else {
                            a
                        }
                    },
                )
        } else {
            subtract(0, &mut res_re, &mut res_im, &mut power, p, c, &w_re, &w_im);
            argmax(&power)
        };
        iterations += 1;
        progress.advance(1);
    };
    let residual: Vec<Complex64> = res_re
        .iter()
        .zip(&res_im)
        .map(|(&re, &im)| Complex64::new(re, im))
        .collect();
    if iterations < opts.max_iterations {
        progress.advance((opts.max_iterations - iterations) as u64);
    }

    let beam_sigma_cpd = fit_beam(&w, df)?;
    // Restored at the data's mean epoch, as VARTOOLS restores and as `merged_components` sums: a
    // line between two grid bins is split by CLEAN over both, and their phases referred to the
    // first time differ by 2 pi df t_mid, so summed there under one beam they interfere (peaks up
    // to 11% low on the `large` benchmark). The power of each bin is the same at either epoch.
    let to_mid = |k: usize| {
        let turns = (grid.freq_cpd(k) * t_mid_rel_days).fract();
        Complex64::from_polar(1.0, std::f64::consts::TAU * turns)
    };
    let mut restored: Vec<Complex64> = residual
        .iter()
        .enumerate()
        .map(|(k, r)| r * to_mid(k))
        .collect();
    let half = (BEAM_CUTOFF_SIGMAS * beam_sigma_cpd / df).ceil() as usize;
    let beam: Vec<f64> = (0..=half)
        .map(|j| {
            let x = j as f64 * df / beam_sigma_cpd;
            (-0.5 * x * x).exp()
        })
        .collect();
    for (p, &c) in bins
        .iter()
        .enumerate()
        .filter(|(_, c)| **c != Complex64::ZERO)
    {
        let c = c * to_mid(p);
        let lo = p.saturating_sub(half);
        let hi = (p + half).min(n - 1);
        for (k, r) in restored.iter_mut().enumerate().take(hi + 1).skip(lo) {
            *r += c * beam[k.abs_diff(p)];
        }
        // The mirror component at -nu_p reaches k >= 0 when p <= half.
        for (k, r) in restored
            .iter_mut()
            .enumerate()
            .take((half + 1).saturating_sub(p).min(n))
        {
            *r += c.conj() * beam[k + p];
        }
    }
    progress.advance(1);

    let mut components: Vec<CleanComponent> = bins
        .iter()
        .enumerate()
        .filter(|(_, c)| **c != Complex64::ZERO)
        .map(|(p, c)| CleanComponent {
            freq_cpd: grid.freq_cpd(p),
            amplitude_mag: 2.0 * c.norm(),
            phase_rad: wrap_phase(c.arg()),
        })
        .collect();
    components.sort_by(|a, b| b.amplitude_mag.total_cmp(&a.amplitude_mag));

    let power = |v: &[Complex64]| v.iter().map(|z| z.norm_sqr()).collect::<Vec<f64>>();
    Ok(CleanResult {
        grid,
        dirty_power: power(&dirty),
        clean_power: power(&restored),
        residual_power: power(&residual),
        window: Spectrum {
            grid: wgrid,
            values: w,
            kind: SpectrumKind::Window,
            t_ref_days: prep.t_ref_days,
        },
        components,
        beam_sigma_cpd,
        iterations,
        stop_reason,
        t_ref_days: prep.t_ref_days,
        t_mid_rel_days,
    })
}

/// Grids from this size update the residual in parallel (below it the rayon hand-off, ~10 us per
/// iteration, outweighs the work).
const PARALLEL_MIN_BINS: usize = 16_384;

/// `R_k -= c W(nu_k - nu_p) + c* W(nu_k + nu_p)` and `|R_k|^2` for bins `k0..k0 + len`. With
/// `W- = W(nu_k - nu_p)`, `W+ = W(nu_k + nu_p)`: `Re = cr (W-r + W+r) + ci (W+i - W-i)`,
/// `Im = cr (W-i + W+i) + ci (W-r - W+r)` (8 flops). Split at `k = p` so neither loop branches on
/// the sign of `nu_k - nu_p`.
#[allow(clippy::too_many_arguments)]
fn subtract(
    k0: usize,
    res_re: &mut [f64],
    res_im: &mut [f64],
    power: &mut [f64],
    p: usize,
    c: Complex64,
    w_re: &[f64],
    w_im: &[f64],
) {
    let (cr, ci) = (c.re, c.im);
    let upd = |rr: &mut f64, ri: &mut f64, pw: &mut f64, mr: f64, mi: f64, pr: f64, pi: f64| {
        *rr -= cr * (mr + pr) + ci * (pi - mi);
        *ri -= cr * (mi + pi) + ci * (mr - pr);
        *pw = *rr * *rr + *ri * *ri;
    };
    let len = res_re.len();
    let split = p.saturating_sub(k0).min(len);
    // k < p: W- = conj(W[p - k]), W+ = W[k + p].
    for (j, ((rr, ri), pw)) in res_re[..split]
        .iter_mut()
        .zip(&mut res_im[..split])
        .zip(&mut power[..split])
        .enumerate()
    {
        let k = k0 + j;
        upd(
            rr,
            ri,
            pw,
            w_re[p - k],
            -w_im[p - k],
            w_re[k + p],
            w_im[k + p],
        );
    }
    // k >= p: W- = W[k - p], W+ = W[k + p] (none when the slice ends below p).
    if split == len {
        return;
    }
    let (a, m) = (k0 + split - p, len - split);
    let b = k0 + split + p;
    for (((((rr, ri), pw), (mr, mi)), pr), pi) in res_re[split..]
        .iter_mut()
        .zip(&mut res_im[split..])
        .zip(&mut power[split..])
        .zip(w_re[a..a + m].iter().zip(&w_im[a..a + m]))
        .zip(&w_re[b..b + m])
        .zip(&w_im[b..b + m])
    {
        upd(rr, ri, pw, *mr, *mi, *pr, *pi);
    }
}

/// First index of the largest power (ties to the lower frequency, reproducibly) and that power. The
/// maximum is found lane-wise (vectorisable: max is exact in any order), then its first index.
fn argmax(power: &[f64]) -> (usize, f64) {
    const L: usize = 8;
    let mut lanes = [f64::NEG_INFINITY; L];
    let chunks = power.chunks_exact(L);
    let tail = chunks.remainder();
    for ch in chunks {
        for l in 0..L {
            lanes[l] = if ch[l] > lanes[l] { ch[l] } else { lanes[l] };
        }
    }
    let max = lanes
        .iter()
        .chain(tail)
        .fold(f64::NEG_INFINITY, |a, &b| if b > a { b } else { a });
    let k = power.iter().position(|&p| p == max).unwrap_or(0);
    (k, if power.is_empty() { -1.0 } else { max })
}

/// Gaussian `exp(-nu^2 / (2 sigma^2))` fitted to `|W|` on its main lobe above half maximum: least
/// squares of `ln |W|` against `-nu^2/(2 sigma^2)` (a line through the origin, since W(0) = 1), so an
/// exact Gaussian lobe is recovered exactly whatever the grid step.
fn fit_beam(w: &[Complex64], df: f64) -> Result<f64, SpectraError> {
    let (mut sxx, mut sxy) = (0.0, 0.0);
    let mut prev = 1.0;
    for (k, v) in w.iter().enumerate().skip(1) {
        let a = v.norm();
        // The lobe ends at half maximum or where |W| stops falling; keep at least the first sample.
        if k > 1 && (a < 0.5 || a >= prev) {
            break;
        }
        if !(a > 0.0 && a < 1.0) {
            break;
        }
        let x = -0.5 * (k as f64 * df).powi(2);
        sxx += x * x;
        sxy += x * a.ln();
        prev = a;
    }
    // sxy / sxx estimates 1/sigma^2.
    if !(sxx > 0.0 && sxy > 0.0) {
        return Err(SpectraError::InvalidParameter {
            name: "df_cpd",
            value: df,
            reason: "the grid does not resolve the main lobe of the spectral window",
        });
    }
    Ok((sxx / sxy).sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The chunked (parallel) update is the serial one, bit for bit, whatever the chunking and the
    /// peak's position relative to the chunks.
    #[test]
    fn chunked_subtraction_equals_serial() {
        let n = 301;
        let val = |k: usize, s: f64| ((k as f64 * s).sin() * 0.3, (k as f64 * s * 1.7).cos() * 0.2);
        let (w_re, w_im): (Vec<f64>, Vec<f64>) = (0..2 * n - 1).map(|k| val(k, 0.37)).unzip();
        let (r_re, r_im): (Vec<f64>, Vec<f64>) = (0..n).map(|k| val(k, 0.11)).unzip();
        let c = Complex64::new(0.013, -0.007);
        for p in [0, 1, 37, 150, n - 1] {
            let (mut sr, mut si, mut sp) = (r_re.clone(), r_im.clone(), vec![0.0; n]);
            subtract(0, &mut sr, &mut si, &mut sp, p, c, &w_re, &w_im);
            // Against the complex formula at a few bins.
            for k in [0, p, n - 1] {
                let wm = if k >= p {
                    Complex64::new(w_re[k - p], w_im[k - p])
                } else {
                    Complex64::new(w_re[p - k], -w_im[p - k])
                };
                let wp = Complex64::new(w_re[k + p], w_im[k + p]);
                let want = Complex64::new(r_re[k], r_im[k]) - (c * wm + c.conj() * wp);
                assert!((Complex64::new(sr[k], si[k]) - want).norm() < 1e-15);
            }
            for chunk in [1, 7, 100, n] {
                let (mut cr, mut ci, mut cp) = (r_re.clone(), r_im.clone(), vec![0.0; n]);
                for (i, ((a, b), d)) in cr
                    .chunks_mut(chunk)
                    .zip(ci.chunks_mut(chunk))
                    .zip(cp.chunks_mut(chunk))
                    .enumerate()
                {
                    subtract(i * chunk, a, b, d, p, c, &w_re, &w_im);
                }
                assert!(cr == sr && ci == si && cp == sp, "p {p} chunk {chunk}");
            }
        }
    }
}

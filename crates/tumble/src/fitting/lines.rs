//! The cheap global stage of the two-period search: the lines of the lightcurve by prewhitening,
//! and the lattices their integer relations suggest.
//!
//! # Prewhitening
//!
//! The strongest peak of the generalised Lomb-Scargle periodogram of the residuals is taken as a
//! line; its frequency is refined on a fine local grid of the joint fit; all lines found so far and
//! the free zero points are fitted together (linear least squares at fixed frequencies), and the
//! residuals go round again. It stops at `MAX_LINES` = 10 lines or when the new line's amplitude is
//! below `MIN_LINE_SNR` = 4.5 standard errors. This finds lines a periodogram of the raw data hides
//! under the sidelobes of a strong one, and it works from the data's span and cadence alone.
//!
//! # Relations
//!
//! A two-period lightcurve's lines lie on a lattice `j g1 + k g2`. Any two independent lines
//! `nu_a`, `nu_b` span a sublattice of it of some small index `d`, so the lattice is one of the
//! superlattices of `span(nu_a, nu_b)` of index `d = 1..=MAX_RELATION_INDEX` (duals of the
//! sublattices of `Z^2` of index d, in Hermite normal form). Each candidate is reduced so that
//! `nu_a` and `nu_b` have small coefficients, and every other line is tested as a lattice point of
//! order at most `MAX_RELATION_ORDER` = 6 within its frequency tolerance. A candidate is scored by the
//! description length it saves: a line explained at order `o` costs `2 ln(2 o + 1)` nats (which
//! combination) instead of `ln(range / (2 tol))` (where it is), so dense lattices and high orders,
//! which explain anything by chance, gain nothing. The best few candidates seed the Fourier fits.

use std::f64::consts::TAU;

use nalgebra::{DMatrix, DVector};

use super::FitData;
use crate::lattice::{self, IBasis, IVec};
use crate::spectra::{
    FreqGrid, LombScargleOptions, LsMethod, SumMethod, lomb_scargle, spectral_window,
    window_sidelobes,
};
use crate::timeseries::TimeSeries;

/// Most lines prewhitened.
pub(crate) const MAX_LINES: usize = 10;
/// A line is kept while its amplitude is at least this many standard errors (from the covariance
/// of the joint fit with the zero points, about `sigma sqrt(2/N)` for an isolated line in white
/// noise); 4.5 keeps the false-alarm rate per line below ~1e-4 over ~1e4 independent frequencies.
pub(crate) const MIN_LINE_SNR: f64 = 4.5;
/// Largest index of a relation lattice over the span of two lines.
pub(crate) const MAX_RELATION_INDEX: i64 = 4;
/// Largest order `|j| + |k|` of a line in a relation lattice's reduced basis.
pub(crate) const MAX_RELATION_ORDER: i64 = 6;
/// Window aliases tried per line in the relation search (the strongest sidelobes, each sign).
const RELATION_ALIASES: usize = 2;
/// Lines whose pairs generate relation candidates (the strongest).
const RELATION_PAIR_LINES: usize = 6;
/// Frequency tolerance of a relation: the line's standard error times this, plus
/// [`RELATION_TOL_RESOLUTIONS`] of the resolution (blends and aliasing move a line by a fraction of
/// `1/T`).
const RELATION_TOL_SIGMAS: f64 = 4.0;
const RELATION_TOL_RESOLUTIONS: f64 = 0.1;
/// Oversampling of the prewhitening periodograms and of the local refinement grid.
const PREWHITEN_OVERSAMPLING: f64 = 5.0;
const REFINE_STEPS: i64 = 10;

/// A prewhitened line.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct LineEstimate {
    pub freq_cpd: f64,
    pub amplitude_mag: f64,
    /// Standard error of the frequency for an isolated sinusoid in white noise,
    /// `sqrt(6/N) sigma / (pi A T)` (Montgomery & O'Donoghue 1999), with the residual scatter.
    pub sigma_freq_cpd: f64,
    pub snr: f64,
}

/// Weighted linear fit of sinusoids at `freqs` plus the zero points; returns the residuals,
/// amplitudes and the weighted residual variance per point.
/// A joint fit of sinusoids: residuals, amplitudes, the amplitudes' standard errors from the
/// covariance (with the zero points: a slow line that trades off against them gets a large one),
/// and the weighted residual variance per point.
struct SinusoidFit {
    resid: Vec<f64>,
    amps: Vec<f64>,
    sigma_amps: Vec<f64>,
    var: f64,
}

fn fit_sinusoids(data: &FitData, freqs: &[f64]) -> Option<SinusoidFit> {
    let n = data.len();
    let n_off = 1 + data.n_offsets();
    let p = n_off + 2 * freqs.len();
    if n <= p + 2 {
        return None;
    }
    let mut ata = DMatrix::<f64>::zeros(p, p);
    let mut aty = DVector::<f64>::zeros(p);
    let mut row = vec![0.0; p];
    let fill = |i: usize, row: &mut [f64]| {
        row.fill(0.0);
        row[0] = 1.0;
        if let Some(c) = data.offset_col[data.group[i]] {
            row[1 + c] = 1.0;
        }
        for (k, f) in freqs.iter().enumerate() {
            let (s, c) = (TAU * f * data.t[i]).sin_cos();
            row[n_off + 2 * k] = c;
            row[n_off + 2 * k + 1] = s;
        }
    };
    for i in 0..n {
        fill(i, &mut row);
        let w = data.w[i];
        for a in 0..p {
            let wa = w * row[a];
            if wa == 0.0 {
                continue;
            }
            aty[a] += wa * data.y[i];
            for b in a..p {
                ata[(a, b)] += wa * row[b];
            }
        }
    }
    for a in 0..p {
        for b in 0..a {
            ata[(a, b)] = ata[(b, a)];
        }
    }
    let chol = ata.cholesky()?;
    let coef = chol.solve(&aty);
    let inv = chol.inverse();
    let (mut chi2, mut sw) = (0.0, 0.0);
    let resid: Vec<f64> = (0..n)
        .map(|i| {
            fill(i, &mut row);
            let m: f64 = row.iter().zip(coef.iter()).map(|(a, c)| a * c).sum();
            let r = data.y[i] - m;
            chi2 += data.w[i] * r * r;
            sw += data.w[i];
            r
        })
        .collect();
    let amps: Vec<f64> = (0..freqs.len())
        .map(|k| coef[n_off + 2 * k].hypot(coef[n_off + 2 * k + 1]))
        .collect();
    // Covariance (A^T W A)^-1 scaled by the reduced chi-square (errors may be relative only).
    let scale = chi2 / (n - p) as f64;
    let sigma_amps = (0..freqs.len())
        .map(|k| {
            let (ic, is) = (n_off + 2 * k, n_off + 2 * k + 1);
            let (c, s) = (coef[ic], coef[is]);
            let a2 = c * c + s * s;
            let var = if a2 > 0.0 {
                (c * c * inv[(ic, ic)] + s * s * inv[(is, is)] + 2.0 * c * s * inv[(ic, is)]) / a2
            } else {
                0.5 * (inv[(ic, ic)] + inv[(is, is)])
            };
            (var.max(0.0) * scale).sqrt()
        })
        .collect();
    Some(SinusoidFit {
        resid,
        amps,
        sigma_amps,
        var: chi2 / sw,
    })
}

/// Weighted chi-square of the best single sinusoid at `f` plus the zero points fitted to `resid`
/// (the residuals of the lines so far): O(N), by centring the columns within each zero-point group
/// (each fitted block, and the fixed blocks together) and solving the 2 x 2 normal equations.
fn single_chi2(data: &FitData, resid: &[f64], f_cpd: f64) -> f64 {
    let cs: Vec<(f64, f64)> = data
        .t
        .iter()
        .map(|&t| {
            let (s, c) = (TAU * f_cpd * t).sin_cos();
            (c, s)
        })
        .collect();
    single_chi2_of(data, resid, &cs)
}

/// [`single_chi2`] at the frequencies `f_first + k step`, `k = 0..n`, the sinusoids advanced from
/// one frequency to the next by a phasor product (`e^{i 2 pi (f + step) t} = e^{i 2 pi f t}
/// e^{i 2 pi step t}`) instead of a `sin_cos` per point and frequency. Each product adds an eps or
/// so to values of size 1, so after `n` steps the sinusoids are good to ~`n` eps; tested against
/// [`single_chi2`].
fn single_chi2_scan(data: &FitData, resid: &[f64], f_first: f64, step: f64, n: usize) -> Vec<f64> {
    let mut z: Vec<(f64, f64)> = Vec::with_capacity(data.len());
    let mut dz: Vec<(f64, f64)> = Vec::with_capacity(data.len());
    for &t in &data.t {
        let (s, c) = (TAU * f_first * t).sin_cos();
        z.push((c, s));
        let (s, c) = (TAU * step * t).sin_cos();
        dz.push((c, s));
    }
    let mut out = Vec::with_capacity(n);
    for k in 0..n {
        if k > 0 {
            for (a, d) in z.iter_mut().zip(&dz) {
                *a = (a.0 * d.0 - a.1 * d.1, a.0 * d.1 + a.1 * d.0);
            }
        }
        out.push(single_chi2_of(data, resid, &z));
    }
    out
}

/// [`single_chi2`] with the sinusoids `(cos, sin)` at every point given.
fn single_chi2_of(data: &FitData, resid: &[f64], cs: &[(f64, f64)]) -> f64 {
    let ng = data.offset_col.len() + 1;
    let key = |i: usize| {
        let g = data.group[i];
        if data.fitted[g] { g } else { ng - 1 }
    };
    // Per group: sum w, w c, w s, w r.
    let mut acc = vec![[0.0f64; 4]; ng];
    for i in 0..data.len() {
        let (c, s) = cs[i];
        let w = data.w[i];
        let a = &mut acc[key(i)];
        a[0] += w;
        a[1] += w * c;
        a[2] += w * s;
        a[3] += w * resid[i];
    }
    let (mut scc, mut sss, mut scs, mut scr, mut ssr, mut srr) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    for i in 0..data.len() {
        let a = &acc[key(i)];
        let inv = if a[0] > 0.0 { 1.0 / a[0] } else { 0.0 };
        let (c, s) = cs[i];
        let (c, s, r) = (c - a[1] * inv, s - a[2] * inv, resid[i] - a[3] * inv);
        let w = data.w[i];
        scc += w * c * c;
        sss += w * s * s;
        scs += w * c * s;
        scr += w * c * r;
        ssr += w * s * r;
        srr += w * r * r;
    }
    let det = scc * sss - scs * scs;
    if det.is_nan() || det <= 0.0 {
        return srr;
    }
    let a = (sss * scr - scs * ssr) / det;
    let b = (scc * ssr - scs * scr) / det;
    srr - a * scr - b * ssr
}

/// Offsets (c/d) of the strong sidelobes of the data's spectral window, where a line's aliases lie
/// (the daily aliases of nightly runs, the monthly ones of a campaign).
pub fn alias_offsets(data: &FitData) -> Vec<f64> {
    let span = data.span_days();
    let fmax = ALIAS_WINDOW_MAX_CPD.max(4.0 / span);
    let Ok(grid) = FreqGrid::from_range(0.0, fmax, 0.1 / span) else {
        return Vec::new();
    };
    let Ok(series) = TimeSeries::new(data.t.clone(), vec![0.0; data.len()], None) else {
        return Vec::new();
    };
    let Ok(w) = spectral_window(&series, &grid, SumMethod::Direct) else {
        return Vec::new();
    };
    let power = w.power();
    match window_sidelobes(&grid, &power) {
        Ok(lobes) => lobes
            .into_iter()
            .filter(|&(o, p)| p >= ALIAS_MIN_REL_POWER && o > 1.5 / span)
            .take(MAX_ALIASES)
            .map(|(o, _)| o)
            .collect(),
        Err(_) => Vec::new(),
    }
}

/// Window sidelobes searched for aliases up to this offset (c/d): the daily aliases +-1, +-2.
const ALIAS_WINDOW_MAX_CPD: f64 = 2.5;
/// A sidelobe is an alias worth testing when its power is at least this fraction of the main lobe.
const ALIAS_MIN_REL_POWER: f64 = 0.25;
/// Most alias offsets tested per line.
const MAX_ALIASES: usize = 4;

/// The frequency near `f0` (within `REFINE_STEPS` fine steps) that best fits `resid`, and its
/// chi-square.
fn refine_line(data: &FitData, resid: &[f64], f0: f64, step: f64) -> (f64, f64) {
    let mut best = (f64::INFINITY, f0);
    let first = f0 - REFINE_STEPS as f64 * step;
    let scan = single_chi2_scan(data, resid, first, step, (2 * REFINE_STEPS + 1) as usize);
    for (i, v) in (-REFINE_STEPS..=REFINE_STEPS).zip(scan) {
        let f = f0 + i as f64 * step;
        if f <= 0.0 {
            continue;
        }
        if v < best.0 {
            best = (v, f);
        }
    }
    // Parabolic vertex through the best step and its neighbours.
    let (c0, f) = best;
    let (cm, cp) = (
        single_chi2(data, resid, f - step),
        single_chi2(data, resid, f + step),
    );
    let den = cm - 2.0 * c0 + cp;
    let f = if den > 0.0 {
        f + 0.5 * step * (cm - cp) / den
    } else {
        f
    };
    (single_chi2(data, resid, f), f)
}

/// Prewhiten `data` between `fmin_cpd` and `fmax_cpd` (module docs).
pub fn prewhiten(data: &FitData, fmin_cpd: f64, fmax_cpd: f64) -> Vec<LineEstimate> {
    prewhiten_at_most(data, fmin_cpd, fmax_cpd, MAX_LINES)
}

/// [`prewhiten`], stopping after `max_lines` lines (at most `MAX_LINES` = 10).
pub fn prewhiten_at_most(
    data: &FitData,
    fmin_cpd: f64,
    fmax_cpd: f64,
    max_lines: usize,
) -> Vec<LineEstimate> {
    let n = data.len();
    let span = data.span_days();
    let res = 1.0 / span;
    let Ok(grid) = FreqGrid::from_range(fmin_cpd, fmax_cpd, res / PREWHITEN_OVERSAMPLING) else {
        return Vec::new();
    };
    let opts = LombScargleOptions {
        method: LsMethod::Fast { rel_tol: 1e-4 },
        ..LombScargleOptions::default()
    };
    let err: Option<Vec<f64>> = data
        .has_errors
        .then(|| data.w.iter().map(|w| 1.0 / w.sqrt()).collect());
    let aliases = alias_offsets(data);
    let step = res / (PREWHITEN_OVERSAMPLING * REFINE_STEPS as f64);
    let in_range = |f: f64| f >= fmin_cpd && f <= fmax_cpd;
    let mut freqs: Vec<f64> = Vec::new();
    let mut resid = data.y.clone();
    let mut out: Vec<LineEstimate> = Vec::new();
    for _ in 0..max_lines.min(MAX_LINES) {
        let Ok(series) = TimeSeries::new(data.t.clone(), resid.clone(), err.clone()) else {
            break;
        };
        let Ok(pg) = lomb_scargle(&series, &grid, &opts) else {
            break;
        };
        let Some((k, _)) = pg
            .values
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
        else {
            break;
        };
        // The peak and its aliases through the window's strong sidelobes: the one that fits best.
        let f0 = grid.freq_cpd(k);
        let mut best = refine_line(data, &resid, f0, step);
        for &o in &aliases {
            for f in [f0 - o, f0 + o] {
                if in_range(f) {
                    let c = refine_line(data, &resid, f, step);
                    if c.0 < best.0 {
                        best = c;
                    }
                }
            }
        }
        if !best.0.is_finite() {
            break;
        }
        freqs.push(best.1);
        let Some(fitted) = fit_sinusoids(data, &freqs) else {
            freqs.pop();
            break;
        };
        let k = freqs.len() - 1;
        let snr = fitted.amps[k] / fitted.sigma_amps[k];
        if snr.is_nan() || snr < MIN_LINE_SNR {
            freqs.pop();
            break;
        }
        let var = fitted.var;
        out = freqs
            .iter()
            .zip(fitted.amps.iter().zip(&fitted.sigma_amps))
            .map(|(&f, (&a, &sa))| LineEstimate {
                freq_cpd: f,
                amplitude_mag: a,
                sigma_freq_cpd: (6.0 / n as f64).sqrt() * var.sqrt()
                    / (std::f64::consts::PI * a.max(f64::MIN_POSITIVE) * span),
                snr: a / sa,
            })
            .collect();
        resid = fitted.resid;
    }
    out.sort_by(|a, b| b.amplitude_mag.total_cmp(&a.amplitude_mag));
    out
}

/// How widely [`relation_lattices`] looks: the cost grows as `pair_lines^2 (1 + 2 aliases)^2`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct RelationSearch {
    /// The strongest lines whose pairs span the trial lattices (default 6).
    pub pair_lines: usize,
    /// Window aliases (each side) at which a line is also tried (default 2).
    pub aliases: usize,
    /// Most lines prewhitened (default and at most `MAX_LINES` = 10).
    pub lines: usize,
}

impl Default for RelationSearch {
    fn default() -> Self {
        RelationSearch {
            pair_lines: RELATION_PAIR_LINES,
            aliases: RELATION_ALIASES,
            lines: MAX_LINES,
        }
    }
}

/// A lattice suggested by the lines.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct RelationLattice {
    /// Reduced basis frequencies `g1 < g2`, c/d.
    pub g_cpd: [f64; 2],
    /// Description length saved, nats (higher is better).
    pub score: f64,
    /// Lines explained, with their `(j, k)` in the basis.
    pub explained: Vec<(usize, IVec)>,
}

/// Sublattices of `Z^2` of index `d` in Hermite normal form `[[a, b], [0, c]]` (rows), `a c = d`,
/// `0 <= b < c`.
fn hnf_of_index(d: i64) -> Vec<[[i64; 2]; 2]> {
    let mut out = Vec::new();
    for a in 1..=d {
        if d % a != 0 {
            continue;
        }
        let c = d / a;
        for b in 0..c {
            out.push([[a, b], [0, c]]);
        }
    }
    out
}

/// Candidate lattices from the integer relations of `lines` (module docs), best first, at most
/// `max_out`.
pub fn relation_lattices(
    lines: &[LineEstimate],
    span_days: f64,
    fmax_cpd: f64,
    max_out: usize,
    alias_offsets_cpd: &[f64],
    search: RelationSearch,
) -> Vec<RelationLattice> {
    let res = 1.0 / span_days;
    let tol: Vec<f64> = lines
        .iter()
        .map(|l| RELATION_TOL_SIGMAS * l.sigma_freq_cpd + RELATION_TOL_RESOLUTIONS * res)
        .collect();
    // Each line where it was found, or at one of its window aliases (a prewhitened peak of gapped
    // data is often an alias): the positions tried, with their extra description cost.
    let mut shifts: Vec<(f64, f64)> = vec![(0.0, 0.0)];
    let alias_bits = (1.0 + 2.0 * alias_offsets_cpd.len() as f64).ln();
    for &o in alias_offsets_cpd.iter().take(search.aliases) {
        shifts.push((o, alias_bits));
        shifts.push((-o, alias_bits));
    }
    let positions = |l: usize| -> Vec<(f64, f64)> {
        shifts
            .iter()
            .map(|&(o, bits)| (lines[l].freq_cpd + o, bits))
            .filter(|p| p.0 > 0.0)
            .collect()
    };
    let top = lines.len().min(search.pair_lines);
    let mut found: Vec<RelationLattice> = Vec::new();
    let mut pairs: Vec<(usize, usize, f64, f64)> = Vec::new();
    for a in 0..top {
        for b in a + 1..top {
            for (na, _) in positions(a) {
                for (nb, _) in positions(b) {
                    pairs.push((a, b, na, nb));
                }
            }
        }
    }
    for (a, b, na, nb) in pairs {
        {
            for d in 1..=MAX_RELATION_INDEX {
                for h in hnf_of_index(d) {
                    // The sublattice spanned by the rows (a, b), (0, c) has the basis matrix
                    // B = [[a, 0], [b, c]] (columns); its dual, the superlattice, has the basis
                    // B^-T = (1/d) [[c, -b], [0, a]], i.e. the columns (c, 0)/d and (-b, a)/d
                    // in (nu_a, nu_b) coordinates: integral in units of nu/d.
                    let [[ha, hb], [_, hc]] = h;
                    let basis: IBasis = [[hc, 0], [-hb, ha]];
                    let f_scaled = [na / d as f64, nb / d as f64];
                    // Reduce with nu_a = (d, 0), nu_b = (0, d) as the terms.
                    let Some(red) = lattice::reduce_lattice(
                        basis,
                        f_scaled,
                        &[[d, 0], [0, d]],
                        &[
                            lines[a].amplitude_mag.powi(2),
                            lines[b].amplitude_mag.powi(2),
                        ],
                    ) else {
                        continue;
                    };
                    let g = red.g_cpd;
                    if g[0].is_nan() || g[0] <= 0.0 || (g[1] - g[0]).abs() < 0.5 * res {
                        continue;
                    }
                    let mut score = 0.0;
                    let mut explained = Vec::new();
                    for (l, &tol_l) in tol.iter().enumerate() {
                        // The best position of the line on this lattice (lowest cost).
                        let mut best: Option<(f64, IVec)> = None;
                        for (pos, extra) in positions(l) {
                            let Some((c, _)) =
                                lattice::nearest_combination(pos, g, MAX_RELATION_ORDER, tol_l)
                            else {
                                continue;
                            };
                            let order = c[0].abs() + c[1].abs();
                            if order > MAX_RELATION_ORDER || order == 0 {
                                continue;
                            }
                            let cost = 2.0 * (2.0 * order as f64 + 1.0).ln() + extra;
                            if best.is_none_or(|b| cost < b.0) {
                                best = Some((cost, c));
                            }
                        }
                        if let Some((cost, c)) = best {
                            let where_bits = (fmax_cpd / (2.0 * tol_l)).max(1.0).ln();
                            score += where_bits - cost;
                            explained.push((l, c));
                        }
                    }
                    // The two bases themselves cost two frequencies.
                    score -= 2.0 * (fmax_cpd / res).max(1.0).ln();
                    if explained.len() < 3 {
                        continue;
                    }
                    let same = found.iter_mut().find(|o| {
                        (o.g_cpd[0] - g[0]).abs() < 0.25 * res
                            && (o.g_cpd[1] - g[1]).abs() < 0.25 * res
                    });
                    match same {
                        Some(o) if o.score >= score => {}
                        Some(o) => {
                            *o = RelationLattice {
                                g_cpd: g,
                                score,
                                explained,
                            }
                        }
                        None => found.push(RelationLattice {
                            g_cpd: g,
                            score,
                            explained,
                        }),
                    }
                }
            }
        }
    }
    found.sort_by(|a, b| b.score.total_cmp(&a.score));
    found.truncate(max_out);
    found
}

#[cfg(test)]
mod tests {
    use super::{FitData, TAU, single_chi2, single_chi2_scan};

    /// The phasor scan against a `sin_cos` per point. Over a 30-day span at ~5 c/d the phases
    /// reach ~1000 rad, where `sin_cos` itself is good to ~`1000 eps` = 2e-13 absolute; the 40
    /// phasor products add ~40 eps. The chi-squares (sums over 300 points of residuals ~0.01 mag
    /// after removing a 0.1 mag line) then agree to ~1e-11 relative: 1e-9 leaves a hundredfold
    /// margin and is still far below any difference that moves the scan's minimum.
    const SCAN_CHI2_REL_TOL: f64 = 1e-9;

    #[test]
    fn the_phasor_scan_matches_a_sin_cos_per_frequency() {
        // A portable LCG for irregular times and noise.
        let mut state = 12345u64;
        let mut unif = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let n = 300;
        let t: Vec<f64> = (0..n).map(|_| 30.0 * unif()).collect();
        let mag: Vec<f64> = t
            .iter()
            .map(|&t| 0.1 * (TAU * 4.9 * t).sin() + 0.01 * (unif() - 0.5))
            .collect();
        let err = vec![0.01; n];
        for blocks in [false, true] {
            let data = FitData::new(&t, &mag, Some(&err)).unwrap();
            let data = if blocks {
                let group: Vec<usize> = t.iter().map(|&t| (t / 10.0) as usize).collect();
                data.with_groups(&group, &[true, false, true]).unwrap()
            } else {
                data
            };
            let resid = data.y.clone();
            let (first, step, steps) = (4.8, 0.01, 41);
            let scan = single_chi2_scan(&data, &resid, first, step, steps);
            assert_eq!(scan.len(), steps);
            for (k, &v) in scan.iter().enumerate() {
                let direct = single_chi2(&data, &resid, first + k as f64 * step);
                let rel = (v - direct).abs() / direct;
                assert!(
                    rel < SCAN_CHI2_REL_TOL,
                    "blocks {blocks}, step {k}: scan {v}, direct {direct}, rel {rel:e}"
                );
            }
            // The scan finds the line.
            let best = (0..steps)
                .min_by(|&a, &b| scan[a].total_cmp(&scan[b]))
                .unwrap();
            assert_eq!(best, 10, "the minimum is at 4.9 c/d");
        }
    }
}

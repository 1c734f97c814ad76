//! Fourier-series models at fixed frequencies: design, weighted linear least squares, and the
//! Levenberg-Marquardt refinement of the frequencies with all coefficients.

use std::f64::consts::TAU;

use nalgebra::{DMatrix, DVector};

use super::{FitData, FitError, Term, TermFit};
use crate::tolerances::{FIT_LM_MAX_ITERATIONS, FIT_LM_REL_CHI2_CHANGE, FIT_SIGNIFICANT_TERM_SNR};

/// The Fourier terms of a one- (`two = false`) or two-period series of (total) order `order`:
/// `(j, 0)` for `j = 1..=order`, or every `(j, k)` with `|j| + |k| <= order`, `j >= 0`, and `k > 0`
/// when `j = 0` (each frequency once, with the sign that makes it positive when `f1 < f2` would
/// not matter: cosine and sine of `-f` span the same space as those of `f`).
pub fn terms(order: usize, two: bool) -> Vec<Term> {
    let m = order as i32;
    let mut out = Vec::new();
    if !two {
        for j in 1..=m {
            out.push(Term { j, k: 0 });
        }
        return out;
    }
    for k in 1..=m {
        out.push(Term { j: 0, k });
    }
    for j in 1..=m {
        let r = m - j;
        for k in -r..=r {
            out.push(Term { j, k });
        }
    }
    out
}

/// Column layout of a design: `[C0, offsets..., cos_1, sin_1, cos_2, sin_2, ...]`.
pub(super) struct Layout {
    pub n_offsets: usize,
    pub terms: Vec<Term>,
}

impl Layout {
    /// The terms of a series of `order` at `freqs_cpd` without those the data's free zero points
    /// absorb (two-period series only; see [`FitData::min_term_cpd`]).
    pub fn new(data: &FitData, order: usize, freqs_cpd: &[f64]) -> Layout {
        let two = freqs_cpd.len() == 2;
        let mut ts = terms(order, two);
        let min = data.min_term_cpd();
        if two && min > 0.0 {
            ts.retain(|t| {
                (f64::from(t.j) * freqs_cpd[0] + f64::from(t.k) * freqs_cpd[1]).abs() >= min
            });
        }
        Layout {
            n_offsets: data.n_offsets(),
            terms: ts,
        }
    }

    pub fn n_linear(&self) -> usize {
        1 + self.n_offsets + 2 * self.terms.len()
    }
    fn term_col(&self, i: usize) -> usize {
        1 + self.n_offsets + 2 * i
    }
}

/// Phase of term `(j, k)` in radians at `t` (days from the reference time).
#[cfg(test)]
#[inline]
fn phase(term: Term, freqs_cpd: &[f64], t: f64) -> f64 {
    let f = f64::from(term.j) * freqs_cpd[0]
        + if freqs_cpd.len() > 1 {
            f64::from(term.k) * freqs_cpd[1]
        } else {
            0.0
        };
    TAU * f * t
}

/// Highest `|j|` or `|k|` of a layout's terms.
fn max_index(layout: &Layout) -> usize {
    layout
        .terms
        .iter()
        .map(|t| t.j.unsigned_abs().max(t.k.unsigned_abs()) as usize)
        .max()
        .unwrap_or(0)
}

/// Fill one design row; `row.len() == layout.n_linear()`. The sinusoids come from phasor
/// products ([`design_row_fast`]); `design_row_direct` (one `sin_cos` per term) is the reference
/// it is tested against.
#[inline]
fn design_row(data: &FitData, layout: &Layout, freqs_cpd: &[f64], n: usize, row: &mut [f64]) {
    // Orders are at most 32 (`fit` checks).
    let mut pow1 = [(1.0, 0.0); 33];
    let mut pow2 = [(1.0, 0.0); 33];
    let m = max_index(layout).min(32);
    design_row_fast(
        data,
        layout,
        freqs_cpd,
        n,
        &mut pow1[..=m],
        &mut pow2[..=m],
        row,
    );
}

/// One `sin_cos` per term: the reference of [`design_row`].
#[cfg(test)]
fn design_row_direct(
    data: &FitData,
    layout: &Layout,
    freqs_cpd: &[f64],
    n: usize,
    row: &mut [f64],
) {
    row.fill(0.0);
    row[0] = 1.0;
    if let Some(col) = data.offset_col[data.group[n]] {
        row[1 + col] = 1.0;
    }
    let t = data.t[n];
    for (i, &term) in layout.terms.iter().enumerate() {
        let (s, c) = phase(term, freqs_cpd, t).sin_cos();
        let col = layout.term_col(i);
        row[col] = c;
        row[col + 1] = s;
    }
}

/// A design row by phasor products: `e^{i(j a + k b)} = (e^{ia})^j (e^{ib})^k` from two `sin_cos`
/// per point instead of one per term. Each product adds an eps or so, so a row of order `m` is good
/// to ~`2m` eps (absolute, on values of size 1); tested against `design_row_direct`.
#[inline]
fn design_row_fast(
    data: &FitData,
    layout: &Layout,
    freqs_cpd: &[f64],
    n: usize,
    pow1: &mut [(f64, f64)],
    pow2: &mut [(f64, f64)],
    row: &mut [f64],
) {
    row.fill(0.0);
    row[0] = 1.0;
    if let Some(col) = data.offset_col[data.group[n]] {
        row[1 + col] = 1.0;
    }
    let t = data.t[n];
    let mul = |a: (f64, f64), b: (f64, f64)| (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0);
    let fill = |pow: &mut [(f64, f64)], f: f64| {
        let (s, c) = (TAU * f * t).sin_cos();
        pow[0] = (1.0, 0.0);
        for q in 1..pow.len() {
            pow[q] = mul(pow[q - 1], (c, s));
        }
    };
    fill(pow1, freqs_cpd[0]);
    if freqs_cpd.len() > 1 {
        fill(pow2, freqs_cpd[1]);
    }
    for (i, &term) in layout.terms.iter().enumerate() {
        let z1 = pow1[term.j.unsigned_abs() as usize];
        let z1 = if term.j < 0 { (z1.0, -z1.1) } else { z1 };
        let z = if term.k == 0 {
            z1
        } else {
            let z2 = pow2[term.k.unsigned_abs() as usize];
            mul(z1, if term.k < 0 { (z2.0, -z2.1) } else { z2 })
        };
        let col = layout.term_col(i);
        row[col] = z.0;
        row[col + 1] = z.1;
    }
}

/// Weighted chi-square of the best linear fit at fixed frequencies, by the normal equations
/// (the fast route of the searches). `None` when the normal matrix is not positive definite
/// (degenerate frequencies or too few points).
pub(super) fn chi2_at(data: &FitData, layout: &Layout, freqs_cpd: &[f64]) -> Option<f64> {
    let p = layout.n_linear();
    if data.len() <= p {
        return None;
    }
    let mut normal = vec![0.0; p * p];
    let mut rhs = vec![0.0; p];
    let mut yy = 0.0;
    let mut row = vec![0.0; p];
    for n in 0..data.len() {
        design_row(data, layout, freqs_cpd, n, &mut row);
        let w = data.w[n];
        let y = data.y[n];
        yy += w * y * y;
        for a in 0..p {
            let wa = w * row[a];
            if wa == 0.0 {
                continue;
            }
            rhs[a] += wa * y;
            let dst = &mut normal[a * p..a * p + p];
            for (d, &rb) in dst[a..].iter_mut().zip(&row[a..]) {
                *d += wa * rb;
            }
        }
    }
    for a in 0..p {
        for b in 0..a {
            normal[a * p + b] = normal[b * p + a];
        }
    }
    let m = DMatrix::from_row_slice(p, p, &normal);
    let chol = m.cholesky()?;
    let b = DVector::from_vec(rhs);
    let c = chol.solve(&b);
    let chi2 = yy - b.dot(&c);
    // Rounding can push a near-perfect fit slightly below zero.
    Some(chi2.max(0.0))
}

/// Weighted chi-square of the linear fit at fixed frequencies by SVD: slower than [`chi2_at`]
/// but robust where the normal equations of a high-order design lose positive definiteness.
pub(super) fn chi2_svd(data: &FitData, layout: &Layout, freqs_cpd: &[f64]) -> Option<f64> {
    if data.len() <= layout.n_linear() {
        return None;
    }
    let (a, y) = weighted_design(data, layout, freqs_cpd);
    let svd = a.clone().svd(true, true);
    let smax = svd.singular_values.max();
    let eps = smax * (data.len().max(layout.n_linear()) as f64) * f64::EPSILON;
    let c = svd.solve(&y, eps).ok()?;
    Some((&y - &a * &c).norm_squared())
}

/// The full weighted design matrix `sqrt(w) A` and `sqrt(w) y`.
fn weighted_design(
    data: &FitData,
    layout: &Layout,
    freqs_cpd: &[f64],
) -> (DMatrix<f64>, DVector<f64>) {
    let p = layout.n_linear();
    let mut a = DMatrix::zeros(data.len(), p);
    let mut row = vec![0.0; p];
    for n in 0..data.len() {
        design_row(data, layout, freqs_cpd, n, &mut row);
        let sw = data.w[n].sqrt();
        for (col, &v) in row.iter().enumerate() {
            a[(n, col)] = sw * v;
        }
    }
    let y = DVector::from_iterator(
        data.len(),
        (0..data.len()).map(|n| data.w[n].sqrt() * data.y[n]),
    );
    (a, y)
}

/// Linear coefficients by SVD (robust to near-degenerate columns), at fixed frequencies.
fn linear_coefficients(
    data: &FitData,
    layout: &Layout,
    freqs_cpd: &[f64],
) -> Result<DVector<f64>, FitError> {
    let (a, y) = weighted_design(data, layout, freqs_cpd);
    let svd = a.svd(true, true);
    let smax = svd.singular_values.max();
    let eps = smax * (data.len().max(layout.n_linear()) as f64) * f64::EPSILON;
    svd.solve(&y, eps).map_err(|_| FitError::Singular {
        what: "the linear least-squares problem",
    })
}

/// Model values (without the data's mean, which `FitData` removed) for parameters
/// `[linear..., freqs...]`, and the Jacobian if asked.
fn model_and_jacobian(
    data: &FitData,
    layout: &Layout,
    lin: &[f64],
    freqs_cpd: &[f64],
    jac: Option<&mut DMatrix<f64>>,
) -> Vec<f64> {
    let p = layout.n_linear();
    let nf = freqs_cpd.len();
    let mut out = vec![0.0; data.len()];
    let mut row = vec![0.0; p];
    let mut jac = jac;
    for n in 0..data.len() {
        design_row(data, layout, freqs_cpd, n, &mut row);
        let value: f64 = row.iter().zip(lin).map(|(a, c)| a * c).sum();
        out[n] = value;
        if let Some(j) = jac.as_deref_mut() {
            let sw = data.w[n].sqrt();
            for (col, &v) in row.iter().enumerate() {
                j[(n, col)] = sw * v;
            }
            let t = data.t[n];
            let mut df = [0.0; 2];
            for (i, &term) in layout.terms.iter().enumerate() {
                let col = layout.term_col(i);
                let (c, s) = (row[col], row[col + 1]);
                // d/dphi of C cos(phi) + S sin(phi); dphi/df_q = 2 pi mult_q t.
                let d = -lin[col] * s + lin[col + 1] * c;
                df[0] += d * TAU * f64::from(term.j) * t;
                if nf > 1 {
                    df[1] += d * TAU * f64::from(term.k) * t;
                }
            }
            for (q, &v) in df.iter().take(nf).enumerate() {
                j[(n, p + q)] = sw * v;
            }
        }
    }
    out
}

fn chi2_of(data: &FitData, model: &[f64]) -> f64 {
    model
        .iter()
        .enumerate()
        .map(|(n, m)| {
            let r = data.y[n] - m;
            data.w[n] * r * r
        })
        .sum()
}

/// Result of a refinement, before it is dressed as a [`super::Fit`].
pub(super) struct Refined {
    pub lin: Vec<f64>,
    pub freqs_cpd: Vec<f64>,
    pub chi2: f64,
    /// Covariance of `[linear..., freqs...]`, unscaled: `(J^T W J)^-1`.
    pub cov_unscaled: DMatrix<f64>,
    pub iterations: usize,
}

/// Levenberg-Marquardt on all parameters (coefficients and frequencies), started from the
/// linear solution at `freqs_cpd`. With `refine_freqs = false` the frequencies stay fixed and the
/// result is the linear fit with its covariance.
pub(super) fn refine(
    data: &FitData,
    layout: &Layout,
    freqs_cpd: &[f64],
    refine_freqs: bool,
) -> Result<Refined, FitError> {
    let p = layout.n_linear();
    let nf = if refine_freqs { freqs_cpd.len() } else { 0 };
    let np = p + nf;
    if data.len() <= np {
        return Err(FitError::TooFewPoints {
            points: data.len(),
            parameters: np,
        });
    }
    let mut lin: Vec<f64> = linear_coefficients(data, layout, freqs_cpd)?
        .iter()
        .copied()
        .collect();
    let mut freqs = freqs_cpd.to_vec();
    let mut jac = DMatrix::zeros(data.len(), p + freqs.len());
    let mut model = model_and_jacobian(data, layout, &lin, &freqs, Some(&mut jac));
    let mut chi2 = chi2_of(data, &model);
    let mut lambda = 1e-3;
    let mut iterations = 0;
    if nf > 0 {
        for it in 0..FIT_LM_MAX_ITERATIONS {
            iterations = it + 1;
            let j = jac.columns(0, np);
            let jtj = j.transpose() * j;
            let r = DVector::from_iterator(
                data.len(),
                (0..data.len()).map(|n| data.w[n].sqrt() * (data.y[n] - model[n])),
            );
            let g = j.transpose() * r;
            let mut improved = false;
            for _ in 0..20 {
                let mut a = jtj.clone();
                for d in 0..np {
                    a[(d, d)] += lambda * jtj[(d, d)].max(f64::MIN_POSITIVE);
                }
                let Some(chol) = a.cholesky() else {
                    lambda *= 10.0;
                    continue;
                };
                let step = chol.solve(&g);
                let trial_lin: Vec<f64> = (0..p).map(|i| lin[i] + step[i]).collect();
                let trial_f: Vec<f64> = (0..nf).map(|q| freqs[q] + step[p + q]).collect();
                let trial_model = model_and_jacobian(data, layout, &trial_lin, &trial_f, None);
                let trial_chi2 = chi2_of(data, &trial_model);
                if trial_chi2.is_finite() && trial_chi2 <= chi2 {
                    let rel = (chi2 - trial_chi2) / chi2.max(f64::MIN_POSITIVE);
                    lin = trial_lin;
                    freqs = trial_f;
                    model = model_and_jacobian(data, layout, &lin, &freqs, Some(&mut jac));
                    chi2 = trial_chi2;
                    lambda = (lambda * 0.1).max(1e-12);
                    improved = rel > FIT_LM_REL_CHI2_CHANGE;
                    break;
                }
                lambda *= 10.0;
            }
            if !improved {
                break;
            }
        }
    }
    let j = jac.columns(0, np);
    let jtj = j.transpose() * j;
    let cov_unscaled = jtj.try_inverse().ok_or(FitError::Singular {
        what: "the covariance (normal) matrix",
    })?;
    Ok(Refined {
        lin,
        freqs_cpd: freqs,
        chi2,
        cov_unscaled,
        iterations,
    })
}

/// Amplitude `sqrt(C^2 + S^2)` of each term with its standard error by the delta method, and the
/// significance flag `amplitude / sigma >= FIT_SIGNIFICANT_TERM_SNR`.
pub(super) fn term_fits(
    layout: &Layout,
    lin: &[f64],
    cov: &DMatrix<f64>,
    freqs_cpd: &[f64],
) -> Vec<TermFit> {
    layout
        .terms
        .iter()
        .enumerate()
        .map(|(i, &term)| {
            let col = layout.term_col(i);
            let (c, s) = (lin[col], lin[col + 1]);
            let amp = c.hypot(s);
            let var = if amp > 0.0 {
                (c * c * cov[(col, col)]
                    + s * s * cov[(col + 1, col + 1)]
                    + 2.0 * c * s * cov[(col, col + 1)])
                    / (amp * amp)
            } else {
                0.5 * (cov[(col, col)] + cov[(col + 1, col + 1)])
            };
            // A negative variance means the covariance is numerically meaningless: say so (NaN)
            // rather than claim an exact amplitude. Zero is an exact fit (chi-square 0).
            let sigma = if var >= 0.0 { var.sqrt() } else { f64::NAN };
            let snr = if sigma > 0.0 {
                amp / sigma
            } else if sigma == 0.0 {
                f64::INFINITY
            } else {
                f64::NAN
            };
            let freq = f64::from(term.j) * freqs_cpd[0]
                + freqs_cpd.get(1).map_or(0.0, |f2| f64::from(term.k) * f2);
            TermFit {
                term,
                freq_cpd: freq,
                cos_mag: c,
                sin_mag: s,
                amplitude_mag: amp,
                sigma_amplitude_mag: sigma,
                snr,
                significant: snr >= FIT_SIGNIFICANT_TERM_SNR,
            }
        })
        .collect()
}

/// The smallest frequency gap between two columns of the two-period design of order `order`
/// (or between a column and the constant): `|(t - t') . (f1, f2)|` and `|(t + t') . (f1, f2)|`
/// over distinct terms `t, t'` (a sinusoid at `-f` is the one at `f`). Below about half a
/// resolution element two columns are the same sinusoid over the data span and the fit is
/// degenerate.
pub fn min_combination_cpd(f1_cpd: f64, f2_cpd: f64, order: usize) -> f64 {
    let ts = terms(order, true);
    let freq = |j: i32, k: i32| (f64::from(j) * f1_cpd + f64::from(k) * f2_cpd).abs();
    let mut best = f64::INFINITY;
    for (i, a) in ts.iter().enumerate() {
        best = best.min(freq(a.j, a.k));
        for b in &ts[i + 1..] {
            best = best
                .min(freq(a.j - b.j, a.k - b.k))
                .min(freq(a.j + b.j, a.k + b.k));
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The phasor rows against one `sin_cos` per term, for orders up to 12 over a span of 30 d at
    /// frequencies up to 20 c/d (phases up to ~2e4 rad, where `sin_cos` itself rounds the phase
    /// to ~2e4 eps): agreement to 1e-11 absolute covers both routes' rounding.
    #[test]
    fn phasor_rows_match_direct_sin_cos() {
        let t: Vec<f64> = (0..200)
            .map(|i| 30.0 * (f64::from(i) / 199.0).powf(1.3))
            .collect();
        let mag = vec![0.0; t.len()];
        let data = FitData::new(&t, &mag, None).expect("valid");
        for (order, f) in [(1usize, [0.7, 3.1]), (4, [5.3, 1.7]), (12, [19.9, 0.13])] {
            for two in [false, true] {
                let layout = Layout {
                    n_offsets: 0,
                    terms: terms(order, two),
                };
                let freqs: &[f64] = if two { &f } else { &f[..1] };
                let p = layout.n_linear();
                let (mut a, mut b) = (vec![0.0; p], vec![0.0; p]);
                for n in 0..data.len() {
                    design_row(&data, &layout, freqs, n, &mut a);
                    design_row_direct(&data, &layout, freqs, n, &mut b);
                    for (x, y) in a.iter().zip(&b) {
                        assert!((x - y).abs() < 1e-11, "order {order}: {x} vs {y}");
                    }
                }
            }
        }
    }
}

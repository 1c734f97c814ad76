//! The exact Fourier content of a torque-free lightcurve: the amplitude and phase of every line
//! `n f_phi_L + m f_psi`, from a two-dimensional FFT on the (phi, psi) torus.
//!
//! # Why a torus
//!
//! The attitude factors as `R(t) = Rz(phi_L(t)) K(t)` with `K = Rx(theta_L) Rz(psi_L) P^-1`
//! periodic in `P_psi` (theta_L librates with `P_psi/2` or `P_psi`; psi_L circulates once per
//! `P_psi` in LAM and librates in SAM), and `phi_L(t) = 2 pi f_phi_L t + p(t)` with `p` periodic in
//! `P_psi` (docs/CONVENTIONS.md). So
//!
//! `R(t) = Rz(2 pi f_phi_L t) Q(t)`, `Q(t) = Rz(-2 pi f_phi_L t) R(t)` periodic in `P_psi`,
//!
//! and in a fixed geometry (observer and Sun fixed in the inertial frame) the brightness is
//! `B(t) = H(2 pi f_phi_L t, 2 pi f_psi t)` with
//!
//! `H(a, b) = F(Rz(a) Q(b P_psi / 2 pi))`,
//!
//! a smooth function on the torus (`F` is the disk-integrated flux of the body at attitude
//! `Rz(a) Q`, i.e. with body-frame directions `Q^T Rz(-a) o` and `Q^T Rz(-a) s`). Its Fourier
//! coefficients `c_nm` are exactly the lines of the lightcurve at `n f_phi_L + m f_psi`: no span,
//! window or leakage enters, and the magnitudes `-2.5 log10(H / <H>)` are expanded the same way
//! (a pointwise function of H). The time average `<H>` over a quasi-periodic orbit equals the torus
//! average, so the magnitude zero point is the one of [`crate::rendering::render`] over a long span.
//!
//! The coefficients come from an `N_a x N_b` grid and a 2-D FFT; their aliasing error is the sum of
//! the coefficients beyond the grid. H is analytic where the flux is (away from the grazing
//! terminator, where facet sums are only piecewise smooth), so the coefficients decay fast, and the
//! grid is doubled along an axis until the largest coefficient in the outer half of that axis is
//! below [`ContentOptions::rel_tol`] of the largest line.
//!
//! Lines are reported folded to positive frequency: the real lightcurve is
//! `mag(t) = mean_mag + sum_lines A cos(2 pi f t + phase)` with `t` in days from the state's time
//! origin (checked against the time-domain render in `tests/content.rs`).

use std::f64::consts::TAU;

use num_complex::Complex64;
use rustfft::FftPlanner;

use crate::dynamics::{Convention, SpinState};
use crate::vec3::mat_t_vec;

/// Options of [`torus_content`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContentOptions {
    /// Initial samples along phi (a power of two, at least 8).
    pub n_phi: usize,
    /// Initial samples along psi (a power of two, at least 8).
    pub n_psi: usize,
    /// Largest samples along either axis.
    pub max_samples: usize,
    /// Convergence: the largest coefficient in the outer half of an axis, relative to the largest.
    pub rel_tol: f64,
    /// Lines below this fraction of the strongest are not returned.
    pub min_rel_amplitude: f64,
}

impl Default for ContentOptions {
    fn default() -> Self {
        ContentOptions {
            n_phi: 32,
            n_psi: 64,
            max_samples: 2048,
            rel_tol: 1e-7,
            min_rel_amplitude: 1e-6,
        }
    }
}

/// A line of the lightcurve: `amplitude_mag cos(2 pi freq_cpd t + phase_rad)`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Line {
    /// L-convention coefficients: `freq = n_l f_phi_L + m_l f_psi`.
    pub n_l: i32,
    pub m_l: i32,
    pub freq_cpd: f64,
    pub amplitude_mag: f64,
    pub phase_rad: f64,
}

/// The Fourier content of a lightcurve.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Content {
    pub f_phi_l_cpd: f64,
    pub f_psi_cpd: f64,
    /// Strongest first.
    pub lines: Vec<Line>,
    /// Grid used, `[n_phi, n_psi]`.
    pub grid: [usize; 2],
    /// Largest outer-half coefficient relative to the largest line (the convergence measure).
    pub edge_rel: f64,
    /// Torus (= long-time) mean flux, in the flux function's units.
    pub mean_flux: f64,
    /// The constant term `c_00`: the mean of `-2.5 log10(flux / mean_flux)` (not 0: the logarithm
    /// of a mean is not the mean of the logarithms). `mag(t) = mean_mag + sum of the lines`.
    pub mean_mag: f64,
}

/// What went wrong in [`torus_content`].
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ContentError {
    #[error("invalid content option {name} = {value}: {reason}")]
    InvalidOption {
        name: &'static str,
        value: f64,
        reason: &'static str,
    },
    #[error(
        "the flux is zero or not finite at some attitudes (first at phi = {phi_rad} rad, psi-phase \
         = {psi_phase_rad} rad): the magnitude is undefined there"
    )]
    DarkAttitude { phi_rad: f64, psi_phase_rad: f64 },
    #[error(
        "the coefficients did not converge on a {n_phi} x {n_psi} grid (outer-half level {edge_rel:e} \
         of the strongest line); the state is too close to the separatrix or the flux is not smooth"
    )]
    NotConverged {
        n_phi: usize,
        n_psi: usize,
        edge_rel: f64,
    },
}

fn rz_t_apply(angle_rad: f64, v: [f64; 3]) -> [f64; 3] {
    // Rz(-angle) v.
    let (s, c) = angle_rad.sin_cos();
    [c * v[0] + s * v[1], -s * v[0] + c * v[1], v[2]]
}

/// The lines of the lightcurve of `state` seen from the fixed inertial unit vectors `observer` and
/// `sun` (Z along M), with `flux(sun_body, observer_body)` the disk-integrated flux at one
/// attitude (body-frame unit vectors). See the module docs.
pub fn torus_content(
    state: &SpinState,
    observer: [f64; 3],
    sun: [f64; 3],
    flux: &(dyn Fn([f64; 3], [f64; 3]) -> f64 + Sync),
    opts: &ContentOptions,
) -> Result<Content, ContentError> {
    for (name, v) in [
        ("n_phi", opts.n_phi),
        ("n_psi", opts.n_psi),
        ("max_samples", opts.max_samples),
    ] {
        if v < 8 || !v.is_power_of_two() {
            return Err(ContentError::InvalidOption {
                name,
                value: v as f64,
                reason: "must be a power of two >= 8",
            });
        }
    }
    if !(opts.rel_tol > 0.0 && opts.rel_tol < 1.0) {
        return Err(ContentError::InvalidOption {
            name: "rel_tol",
            value: opts.rel_tol,
            reason: "must be in (0, 1)",
        });
    }
    let f_phi = state.mean_phi_rate_rad_per_day(Convention::L) / TAU;
    let p_psi = state.periods().psi_days;
    let f_psi = 1.0 / p_psi;
    let (mut na, mut nb) = (opts.n_phi, opts.n_psi);
    loop {
        let c = grid_coefficients(state, observer, sun, flux, f_phi, p_psi, na, nb)?;
        let (coef, mean_flux) = c;
        let idx = |n: i64, m: i64| -> usize {
            (n.rem_euclid(na as i64) as usize) * nb + m.rem_euclid(nb as i64) as usize
        };
        let mut max_all = 0.0f64;
        let (mut edge_a, mut edge_b) = (0.0f64, 0.0f64);
        let (ha, hb) = (na as i64 / 2, nb as i64 / 2);
        for n in -ha..ha {
            for m in -hb..hb {
                if n == 0 && m == 0 {
                    continue;
                }
                let v = coef[idx(n, m)].norm();
                max_all = max_all.max(v);
                if n.abs() >= ha / 2 {
                    edge_a = edge_a.max(v);
                }
                if m.abs() >= hb / 2 {
                    edge_b = edge_b.max(v);
                }
            }
        }
        let rel = |e: f64| if max_all > 0.0 { e / max_all } else { 0.0 };
        let (ra, rb) = (rel(edge_a), rel(edge_b));
        let grow_a = ra > opts.rel_tol && na < opts.max_samples;
        let grow_b = rb > opts.rel_tol && nb < opts.max_samples;
        if grow_a || grow_b {
            if grow_a {
                na *= 2;
            }
            if grow_b {
                nb *= 2;
            }
            continue;
        }
        let edge_rel = ra.max(rb);
        if edge_rel > opts.rel_tol {
            return Err(ContentError::NotConverged {
                n_phi: na,
                n_psi: nb,
                edge_rel,
            });
        }
        // Lines in the inner half of the grid, folded to f > 0 (or n > 0 at f = 0).
        let mut lines = Vec::new();
        for n in -ha / 2..ha / 2 {
            for m in -hb / 2..hb / 2 {
                let f = n as f64 * f_phi + m as f64 * f_psi;
                let canonical = f > 0.0 || (f == 0.0 && (n > 0 || (n == 0 && m > 0)));
                if !canonical {
                    continue;
                }
                let c = coef[idx(n, m)];
                let amp = 2.0 * c.norm();
                if amp > opts.min_rel_amplitude * 2.0 * max_all {
                    lines.push(Line {
                        n_l: n as i32,
                        m_l: m as i32,
                        freq_cpd: f,
                        amplitude_mag: amp,
                        phase_rad: c.arg(),
                    });
                }
            }
        }
        lines.sort_by(|a, b| b.amplitude_mag.total_cmp(&a.amplitude_mag));
        let mean_mag = coef[0].re;
        return Ok(Content {
            mean_mag,
            f_phi_l_cpd: f_phi,
            f_psi_cpd: f_psi,
            lines,
            grid: [na, nb],
            edge_rel,
            mean_flux,
        });
    }
}

/// `c_nm` of the magnitudes on an `na x nb` grid (row-major `[n][m]`) and the mean flux.
#[allow(clippy::too_many_arguments)]
fn grid_coefficients(
    state: &SpinState,
    observer: [f64; 3],
    sun: [f64; 3],
    flux: &(dyn Fn([f64; 3], [f64; 3]) -> f64 + Sync),
    f_phi: f64,
    p_psi: f64,
    na: usize,
    nb: usize,
) -> Result<(Vec<Complex64>, f64), ContentError> {
    use rayon::prelude::*;
    // Column b: Q(t_b) once, then every a.
    let columns: Vec<Result<Vec<f64>, ContentError>> = (0..nb)
        .into_par_iter()
        .map(|ib| {
            let t_b = p_psi * ib as f64 / nb as f64;
            let r = state.attitude(t_b).matrix;
            // Q = Rz(-2 pi f_phi t_b) R: body directions Q^T Rz(-a) v = R^T Rz(2 pi f t_b - a) v.
            let shift = TAU * f_phi * t_b;
            (0..na)
                .map(|ia| {
                    let a = TAU * ia as f64 / na as f64;
                    let o = mat_t_vec(&r, rz_t_apply(a - shift, observer));
                    let s = mat_t_vec(&r, rz_t_apply(a - shift, sun));
                    let v = flux(s, o);
                    if v.is_finite() && v > 0.0 {
                        Ok(v)
                    } else {
                        Err(ContentError::DarkAttitude {
                            phi_rad: a,
                            psi_phase_rad: TAU * ib as f64 / nb as f64,
                        })
                    }
                })
                .collect()
        })
        .collect();
    let mut h = vec![0.0; na * nb];
    for (ib, col) in columns.into_iter().enumerate() {
        for (ia, v) in col?.into_iter().enumerate() {
            h[ia * nb + ib] = v;
        }
    }
    let mean_flux = h.iter().sum::<f64>() / h.len() as f64;
    let mut data: Vec<Complex64> = h
        .iter()
        .map(|&v| Complex64::new(-2.5 * (v / mean_flux).log10(), 0.0))
        .collect();
    let mut planner = FftPlanner::<f64>::new();
    let fb = planner.plan_fft_forward(nb);
    for row in data.chunks_exact_mut(nb) {
        fb.process(row);
    }
    let fa = planner.plan_fft_forward(na);
    let mut col = vec![Complex64::new(0.0, 0.0); na];
    for ib in 0..nb {
        for ia in 0..na {
            col[ia] = data[ia * nb + ib];
        }
        fa.process(&mut col);
        for ia in 0..na {
            data[ia * nb + ib] = col[ia];
        }
    }
    let norm = 1.0 / (na * nb) as f64;
    for c in &mut data {
        *c *= norm;
    }
    Ok((data, mean_flux))
}

/// A state's attitudes on a fixed torus grid, reused for many geometries and flux functions (the
/// ranking of readings tries many of both for each state). Sequential: callers parallelise over
/// states.
pub struct TorusSampler {
    na: usize,
    nb: usize,
    /// `R(t_b)` and the phi shift `2 pi f_phi_L t_b` of each psi column.
    columns: Vec<([[f64; 3]; 3], f64)>,
    fft_a: std::sync::Arc<dyn rustfft::Fft<f64>>,
    fft_b: std::sync::Arc<dyn rustfft::Fft<f64>>,
}

impl TorusSampler {
    /// `na x nb` samples (each a power of two, at least 4) of `state`'s torus.
    pub fn new(state: &SpinState, na: usize, nb: usize) -> Result<TorusSampler, ContentError> {
        for (name, v) in [("n_phi", na), ("n_psi", nb)] {
            if v < 4 || !v.is_power_of_two() {
                return Err(ContentError::InvalidOption {
                    name,
                    value: v as f64,
                    reason: "must be a power of two >= 4",
                });
            }
        }
        let f_phi = state.mean_phi_rate_rad_per_day(Convention::L) / TAU;
        let p_psi = state.periods().psi_days;
        let columns = (0..nb)
            .map(|ib| {
                let t_b = p_psi * ib as f64 / nb as f64;
                (state.attitude(t_b).matrix, TAU * f_phi * t_b)
            })
            .collect();
        let mut planner = FftPlanner::<f64>::new();
        Ok(TorusSampler {
            na,
            nb,
            columns,
            fft_a: planner.plan_fft_forward(na),
            fft_b: planner.plan_fft_forward(nb),
        })
    }

    /// The magnitude coefficients `c_nm` (see the module docs) seen from the fixed inertial
    /// `observer` and `sun`, or `None` if the flux vanishes somewhere. Index with [`Self::coef`].
    pub fn coefficients(
        &self,
        observer: [f64; 3],
        sun: [f64; 3],
        flux: impl Fn([f64; 3], [f64; 3]) -> f64,
    ) -> Option<Vec<Complex64>> {
        let (na, nb) = (self.na, self.nb);
        let mut data = vec![Complex64::new(0.0, 0.0); na * nb];
        let mut sum = 0.0;
        for (ib, (r, shift)) in self.columns.iter().enumerate() {
            for ia in 0..na {
                let a = TAU * ia as f64 / na as f64;
                let o = mat_t_vec(r, rz_t_apply(a - shift, observer));
                let s = mat_t_vec(r, rz_t_apply(a - shift, sun));
                let v = flux(s, o);
                if !(v.is_finite() && v > 0.0) {
                    return None;
                }
                data[ia * nb + ib].re = v;
                sum += v;
            }
        }
        let mean = sum / (na * nb) as f64;
        let norm = 1.0 / (na * nb) as f64;
        for c in &mut data {
            *c = Complex64::new(-2.5 * (c.re / mean).log10() * norm, 0.0);
        }
        for row in data.chunks_exact_mut(nb) {
            self.fft_b.process(row);
        }
        let mut col = vec![Complex64::new(0.0, 0.0); na];
        for ib in 0..nb {
            for ia in 0..na {
                col[ia] = data[ia * nb + ib];
            }
            self.fft_a.process(&mut col);
            for ia in 0..na {
                data[ia * nb + ib] = col[ia];
            }
        }
        Some(data)
    }

    /// `c_nm` from [`Self::coefficients`]; zero beyond the grid's Nyquist index (`|n| >= n_phi/2`
    /// or `|m| >= n_psi/2`, where coefficients alias). The line at `n f_phi_L + m f_psi > 0` is
    /// `2 |c_nm| cos(2 pi f t + arg c_nm)`.
    pub fn coef(&self, c: &[Complex64], n: i32, m: i32) -> Complex64 {
        let (na, nb) = (self.na as i64, self.nb as i64);
        let (n, m) = (i64::from(n), i64::from(m));
        if n.abs() >= na / 2 || m.abs() >= nb / 2 {
            return Complex64::new(0.0, 0.0);
        }
        c[(n.rem_euclid(na) * nb + m.rem_euclid(nb)) as usize]
    }
}

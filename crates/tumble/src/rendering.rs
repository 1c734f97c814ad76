//! Disk-integrated brightness of a tumbling body: shape + spin state + geometry + scattering law
//! -> lightcurve.
//!
//! At each observation time t the geometry gives the unit vectors to the observer `o` and the Sun
//! `s` (inertial frame, Z along M) and the time the light left the body; the attitude R there turns
//! them into the body frame, `o_b = R^T o`, `s_b = R^T s`. The flux is the sum over facets
//!
//! `F(t) = sum_f A_f mu_f r(mu0_f, mu_f, alpha) [mu0_f > 0 and mu_f > 0] / (d_sun^2 d_obs^2)`
//!
//! with `mu0 = n_f . s_b`, `mu = n_f . o_b`, r the bidirectional reflectance (1/sr) of the law and
//! the distances in AU (1 for a fixed geometry): radiance times projected area, per unit solar
//! irradiance at 1 AU. The magnitude is relative to the run's mean flux,
//! `mag = -2.5 log10(F / <F>)`.
//!
//! **What is modelled.** Every facet that faces both the Sun and the observer contributes: this is
//! exact for convex shapes. For non-convex shapes, facets shadowed by or hidden behind other parts
//! of the body are counted as lit and visible (no self-shadowing, no occultation, no multiple
//! reflections between facets); see the shapes module docs.
//!
//! **Paths.** [`RenderPath::Exact`] evaluates the law facet by facet in f64 in facet order (the
//! reference). [`RenderPath::Fast`] lays the facets out as arrays (normals, areas), specialises
//! the Lambert and Lommel-Seeliger sums into lane-parallel loops that the compiler vectorises
//! (with AVX2 where the CPU has it, detected at run time), and runs times in parallel. Both paths
//! use the same arithmetic (no fused multiply-add, fixed summation order per path), so each path
//! gives the same result on every machine; they differ from each other by summation order only
//! (relative ~1e-15 x sqrt(facets)), which `tests/rendering_*.rs` bounds.

use rayon::prelude::*;

use crate::dynamics::SpinState;
use crate::geometry::{Geometry, GeometryError};
use crate::progress::Progress;
use crate::scattering::{ScatteringError, ScatteringLaw};
use crate::shapes::Mesh;

/// Errors of rendering.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum RenderError {
    #[error(transparent)]
    Geometry(#[from] GeometryError),
    #[error(transparent)]
    Scattering(#[from] ScatteringError),
    /// A time is not finite.
    #[error("time {index} = {value} d is not finite")]
    InvalidTime { index: usize, value: f64 },
    /// No time given.
    #[error("no times to render")]
    NoTimes,
    /// The body is dark at every time (Sun and observer on opposite sides of every facet).
    #[error(
        "the body reflects no light towards the observer at any time (phase angle near 180 deg?)"
    )]
    NoFlux,
}

/// Which evaluation path to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub enum RenderPath {
    /// Facet by facet through the scattering law, f64, sequential over facets (the reference).
    Exact,
    /// Vectorised sums for Lambert and Lommel-Seeliger, parallel over times.
    #[default]
    Fast,
}

/// A rendered lightcurve.
#[derive(Debug, Clone, PartialEq)]
pub struct Lightcurve {
    pub time_days: Vec<f64>,
    /// Reflected flux per unit solar irradiance at 1 AU, km^2/sr, scaled by the inverse squares of
    /// the distances (AU) for an ephemeris geometry.
    pub flux: Vec<f64>,
    /// `-2.5 log10(flux / mean flux)`.
    pub mag: Vec<f64>,
    /// Phase angle at each time, rad.
    pub phase_rad: Vec<f64>,
}

/// What is rendered.
#[derive(Debug, Clone, Copy)]
pub struct Scene<'a> {
    /// The shape in the body frame of the dynamics (x, y, z = l, i, s principal axes).
    pub mesh: &'a Mesh,
    pub state: &'a SpinState,
    pub geometry: &'a Geometry,
    pub law: &'a ScatteringLaw,
}

/// Facets as arrays, for the vectorised sums.
struct FacetArrays {
    nx: Vec<f64>,
    ny: Vec<f64>,
    nz: Vec<f64>,
    area: Vec<f64>,
}

impl FacetArrays {
    fn new(mesh: &Mesh) -> FacetArrays {
        let n = mesh.normals();
        // Pad to a multiple of the lane count with zero-area facets (they add exactly 0).
        let len = n.len().div_ceil(LANES) * LANES;
        let mut fa = FacetArrays {
            nx: vec![0.0; len],
            ny: vec![0.0; len],
            nz: vec![0.0; len],
            area: vec![0.0; len],
        };
        for (k, (v, a)) in n.iter().zip(mesh.areas_km2()).enumerate() {
            fa.nx[k] = v[0];
            fa.ny[k] = v[1];
            fa.nz[k] = v[2];
            fa.area[k] = *a;
        }
        fa
    }
}

/// Lane count of the vectorised sums (8 f64 = one AVX-512 register, two AVX2 registers).
const LANES: usize = 8;

#[derive(Clone, Copy)]
enum Kernel {
    /// `r = (albedo/pi) mu0`: F = (albedo/pi) sum A mu0 mu.
    Lambert { scale: f64 },
    /// `r = (w/4pi) mu0/(mu0 + mu)`.
    LommelSeeliger { scale: f64 },
}

/// `sum_f A mu0 mu` (Lambert) or `sum_f A mu0 mu/(mu0 + mu)` (Lommel-Seeliger) over lit, visible
/// facets, in LANES parallel partial sums combined in a fixed order.
#[inline(always)]
fn lane_sum(fa: &FacetArrays, s: [f64; 3], o: [f64; 3], ls: bool) -> f64 {
    let mut acc = [0.0f64; LANES];
    let chunks = fa.nx.len() / LANES;
    for c in 0..chunks {
        let base = c * LANES;
        let nx = &fa.nx[base..base + LANES];
        let ny = &fa.ny[base..base + LANES];
        let nz = &fa.nz[base..base + LANES];
        let ar = &fa.area[base..base + LANES];
        for l in 0..LANES {
            let mu0 = nx[l] * s[0] + ny[l] * s[1] + nz[l] * s[2];
            let mu = nx[l] * o[0] + ny[l] * o[1] + nz[l] * o[2];
            let mu0p = mu0.max(0.0);
            let mup = mu.max(0.0);
            let term = if ls {
                // Guard the 0/0 of unlit-and-invisible facets without a branch.
                ar[l] * mu0p * mup / (mu0p + mup).max(f64::MIN_POSITIVE)
            } else {
                ar[l] * mu0p * mup
            };
            acc[l] += term;
        }
    }
    // Pairwise, fixed order.
    let mut w = LANES;
    while w > 1 {
        w /= 2;
        for l in 0..w {
            acc[l] += acc[l + w];
        }
    }
    acc[0]
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn lane_sum_avx2(fa: &FacetArrays, s: [f64; 3], o: [f64; 3], ls: bool) -> f64 {
    lane_sum(fa, s, o, ls)
}

fn kernel_sum(fa: &FacetArrays, s: [f64; 3], o: [f64; 3], ls: bool) -> f64 {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2 (checked just above); the function only does
            // arithmetic on slices it bounds-checks.
            return unsafe { lane_sum_avx2(fa, s, o, ls) };
        }
    }
    lane_sum(fa, s, o, ls)
}

fn mat_t_vec(r: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|j| r[0][j] * v[0] + r[1][j] * v[1] + r[2][j] * v[2])
}

/// Flux at one time by the exact path: every facet through the law.
fn flux_exact(scene: &Scene<'_>, t_days: f64) -> Result<(f64, f64), RenderError> {
    let d = scene.geometry.at(t_days)?;
    let r = scene.state.attitude(d.emission_time_days).matrix;
    let s = mat_t_vec(&r, d.sun);
    let o = mat_t_vec(&r, d.observer);
    let law = scene.law.at_phase(d.phase_rad);
    let mut sum = 0.0;
    for (n, a) in scene.mesh.normals().iter().zip(scene.mesh.areas_km2()) {
        let mu0 = n[0] * s[0] + n[1] * s[1] + n[2] * s[2];
        let mu = n[0] * o[0] + n[1] * o[1] + n[2] * o[2];
        if mu0 > 0.0 && mu > 0.0 {
            sum += a * mu * law.reflectance(mu0, mu);
        }
    }
    let dist2 = (d.sun_distance_au * d.observer_distance_au).powi(2);
    Ok((sum / dist2, d.phase_rad))
}

fn flux_fast(
    scene: &Scene<'_>,
    fa: &FacetArrays,
    kernel: Option<Kernel>,
    t_days: f64,
) -> Result<(f64, f64), RenderError> {
    let Some(kernel) = kernel else {
        return flux_exact(scene, t_days);
    };
    let d = scene.geometry.at(t_days)?;
    let r = scene.state.attitude(d.emission_time_days).matrix;
    let s = mat_t_vec(&r, d.sun);
    let o = mat_t_vec(&r, d.observer);
    let sum = match kernel {
        Kernel::Lambert { scale } => scale * kernel_sum(fa, s, o, false),
        Kernel::LommelSeeliger { scale } => scale * kernel_sum(fa, s, o, true),
    };
    let dist2 = (d.sun_distance_au * d.observer_distance_au).powi(2);
    Ok((sum / dist2, d.phase_rad))
}

/// Render the lightcurve at `times_days` (observation times).
pub fn render(
    scene: &Scene<'_>,
    times_days: &[f64],
    path: RenderPath,
    progress: &dyn Progress,
) -> Result<Lightcurve, RenderError> {
    if times_days.is_empty() {
        return Err(RenderError::NoTimes);
    }
    if let Some((index, &value)) = times_days.iter().enumerate().find(|(_, t)| !t.is_finite()) {
        return Err(RenderError::InvalidTime { index, value });
    }
    scene.law.validate()?;
    progress.start(times_days.len() as u64);
    const CHUNK: usize = 256;
    let results: Vec<Result<(f64, f64), RenderError>> = match path {
        RenderPath::Exact => times_days
            .chunks(CHUNK)
            .flat_map(|c| {
                let v: Vec<_> = c.iter().map(|&t| flux_exact(scene, t)).collect();
                progress.advance(c.len() as u64);
                v
            })
            .collect(),
        RenderPath::Fast => {
            let fa = FacetArrays::new(scene.mesh);
            let kernel = match scene.law {
                ScatteringLaw::Lambert { albedo } => Some(Kernel::Lambert {
                    scale: albedo / std::f64::consts::PI,
                }),
                ScatteringLaw::LommelSeeliger { w } => Some(Kernel::LommelSeeliger {
                    scale: w / (4.0 * std::f64::consts::PI),
                }),
                _ => None,
            };
            times_days
                .par_chunks(CHUNK)
                .flat_map_iter(|c| {
                    let v: Vec<_> = c
                        .iter()
                        .map(|&t| flux_fast(scene, &fa, kernel, t))
                        .collect();
                    progress.advance(c.len() as u64);
                    v
                })
                .collect()
        }
    };
    let mut flux = Vec::with_capacity(times_days.len());
    let mut phase = Vec::with_capacity(times_days.len());
    for r in results {
        let (f, p) = r?;
        flux.push(f);
        phase.push(p);
    }
    let mean = flux.iter().sum::<f64>() / flux.len() as f64;
    if mean.is_nan() || mean <= 0.0 {
        return Err(RenderError::NoFlux);
    }
    let mag = flux.iter().map(|f| -2.5 * (f / mean).log10()).collect();
    Ok(Lightcurve {
        time_days: times_days.to_vec(),
        flux,
        mag,
        phase_rad: phase,
    })
}

/// Evenly spaced times from `start_days` to `end_days` inclusive (up to rounding) with `step_days`.
pub fn even_times(start_days: f64, end_days: f64, step_days: f64) -> Vec<f64> {
    if !(step_days > 0.0 && end_days >= start_days) {
        return Vec::new();
    }
    let n = ((end_days - start_days) / step_days * (1.0 + 4.0 * f64::EPSILON)).floor() as usize + 1;
    (0..n).map(|k| start_days + k as f64 * step_days).collect()
}

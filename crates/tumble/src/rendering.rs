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
//! (for the instruction set of [`crate::simd::isa`]: AVX-512 or AVX2 with FMA where the CPU has
//! them), and runs times in parallel. For Hapke at a constant phase angle of at least `TABLE_MIN_PHASE_RAD` the fast path
//! tabulates `g = r/mu0` on a `TABLE_SIZE` = 512^2 grid over (mu0, mu) once per run and interpolates it
//! bilinearly ([`TABULATED_REL_TOL`] bounds the flux error against the exact path, measured in
//! `tests/rendering_lightcurves.rs`); with a time-varying or smaller phase angle it takes the exact
//! route (in parallel over times).
//! Each path has a fixed summation order and uses `mul_add` identically in every kernel
//! variant, so it gives the same bits on every machine; the two paths differ from each other by
//! rounding only (relative ~1e-15 x sqrt(facets)), which `tests/rendering_*.rs` bounds.
//!
//! For a Lommel-Seeliger ellipsoid, [`crate::ls_ellipsoid`] gives the limit of the facet sum in
//! closed form (O(1) per time; the tessellated sum is low by ~`1/resolution^2`).

use rayon::prelude::*;

use crate::dynamics::SpinState;
use crate::geometry::{Geometry, GeometryError};
use crate::progress::Progress;
use crate::scattering::{ScatteringError, ScatteringLaw};
use crate::shapes::{Mesh, ShapeError};
use crate::vec3::{dot, mat_t_vec};

/// Errors of rendering.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum RenderError {
    #[error(transparent)]
    Geometry(#[from] GeometryError),
    #[error(transparent)]
    Scattering(#[from] ScatteringError),
    /// The shape's parameters are invalid (the semi-axes of
    /// [`crate::ls_ellipsoid::render_ls_ellipsoid`]).
    #[error(transparent)]
    Shape(#[from] ShapeError),
    /// A time is not finite.
    #[error("time {index} = {value} d is not finite")]
    InvalidTime { index: usize, value: f64 },
    /// No time given.
    #[error("no times to render")]
    NoTimes,
    /// The body is dark at every time (a zero albedo, or no facet both lit and visible).
    #[error(
        "the body reflects no light towards the observer at any time (zero albedo, or no facet both lit and visible)"
    )]
    NoFlux,
    /// Some times have zero flux, where the magnitude is undefined.
    #[error(
        "{count} of the times have zero flux (no facet both lit and visible, e.g. at a phase angle near \
         180 deg or with a coarse tessellation), first at t = {first_time_days} d: the magnitude is undefined there"
    )]
    DarkTimes { count: usize, first_time_days: f64 },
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

impl Lightcurve {
    /// The magnitudes as a [`TimeSeries`](crate::timeseries::TimeSeries) (no errors, one
    /// block): the input of the spectra and fits.
    pub fn to_series(
        &self,
    ) -> Result<crate::timeseries::TimeSeries, crate::timeseries::TimeSeriesError> {
        crate::timeseries::TimeSeries::new(self.time_days.clone(), self.mag.clone(), None)
    }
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

/// Lane count of the vectorised sums: 16 f64 = two AVX-512 (four AVX2) registers of partial sums
/// per time; with [`TIME_BLOCK`] times per pass there are enough independent accumulators to hide
/// the latency of the additions.
const LANES: usize = 16;

#[derive(Clone, Copy)]
enum Kernel {
    /// `r = (albedo/pi) mu0`: F = (albedo/pi) sum A mu0 mu.
    Lambert { scale: f64 },
    /// `r = (w/4pi) mu0/(mu0 + mu)`.
    LommelSeeliger { scale: f64 },
}

/// Grid size of the reflectance table of the fast path (per axis, nodes at k/(N-1)).
pub(crate) const TABLE_SIZE: usize = 512;

/// Relative flux error of the tabulated path against the exact one. Bilinear interpolation of a
/// smooth g has error h^2 |g''|/8 with h = 1/(N-1); but at phase angle alpha every lit, visible facet
/// has |i - e| <= alpha, a band of width ~alpha about the diagonal mu0 = mu (which also carries the
/// kink of Hapke's roughness branches), and cells straddling the band's edges interpolate towards
/// values of geometrically impossible (mu0, mu) pairs. The error therefore grows like h/alpha at
/// small phase. Measured (N = 512, C- and S-type, LAM and SAM lightcurves): 6.6e-5 at 0.5 deg,
/// 3.7e-5 at 1 deg, 2.0e-5 at 2 deg, <= 5e-6 from 10 to 80 deg. Below `TABLE_MIN_PHASE_RAD` the
/// fast path uses the exact route.
pub const TABULATED_REL_TOL: f64 = 1e-4;

/// Smallest phase angle (rad) at which the fast path tabulates the law (0.5 deg).
pub(crate) const TABLE_MIN_PHASE_RAD: f64 = 0.5 * std::f64::consts::PI / 180.0;

/// `g(mu0, mu) = r(mu0, mu)/mu0` on a grid at one phase angle.
struct ReflectanceTable {
    n: usize,
    scale: f64,
    g: Vec<f64>,
}

impl ReflectanceTable {
    fn new(law: &crate::scattering::PhaseLaw, n: usize) -> ReflectanceTable {
        // Nodes on the boundary are evaluated just inside it (r/mu0 has a finite limit there).
        const INSIDE: f64 = 1e-9;
        let node = |k: usize| (k as f64 / (n - 1) as f64).max(INSIDE);
        let mut g = vec![0.0; n * n];
        for i in 0..n {
            let mu0 = node(i);
            for j in 0..n {
                g[i * n + j] = law.reflectance(mu0, node(j)) / mu0;
            }
        }
        ReflectanceTable {
            n,
            scale: (n - 1) as f64,
            g,
        }
    }

    #[inline(always)]
    fn g(&self, mu0: f64, mu: f64) -> f64 {
        let x = mu0 * self.scale;
        let y = mu * self.scale;
        // mu0, mu in (0, 1]: the cell index is at most n - 2.
        let i = (x as usize).min(self.n - 2);
        let j = (y as usize).min(self.n - 2);
        let fx = x - i as f64;
        let fy = y - j as f64;
        let row = i * self.n + j;
        let (g00, g01) = (self.g[row], self.g[row + 1]);
        let (g10, g11) = (self.g[row + self.n], self.g[row + self.n + 1]);
        let a = g00 + fy * (g01 - g00);
        let b = g10 + fy * (g11 - g10);
        a + fx * (b - a)
    }
}

/// Partial sums of the table kernel: a smaller chunk than [`LANES`] skips dark or hidden parts
/// of the body at a finer grain.
const TABLE_LANES: usize = 8;

/// `sum_f A mu0 mu g(mu0, mu)` over lit, visible facets with the table, in TABLE_LANES partial
/// sums. Within a chunk it is branch-free (unlit or invisible facets get weight 0 and a clamped,
/// harmless table index), so it vectorises with gathers; chunks with no lit, visible facet are
/// skipped. The skip only drops exact zeros, so the sum is the same as without it.
#[inline(always)]
fn table_sum(fa: &FacetArrays, table: &ReflectanceTable, s: [f64; 3], o: [f64; 3]) -> f64 {
    let mut acc = [0.0f64; TABLE_LANES];
    let chunks = fa.nx.len() / TABLE_LANES;
    for c in 0..chunks {
        let base = c * TABLE_LANES;
        // Cosines first (vectorised); tessellations are spatially coherent, so whole chunks are
        // often dark or hidden and skip the table lookups.
        let mut mu0 = [0.0f64; TABLE_LANES];
        let mut mu = [0.0f64; TABLE_LANES];
        let mut any = false;
        for l in 0..TABLE_LANES {
            let k = base + l;
            let (nx, ny, nz) = (fa.nx[k], fa.ny[k], fa.nz[k]);
            mu0[l] = nx
                .mul_add(s[0], ny.mul_add(s[1], nz * s[2]))
                .clamp(0.0, 1.0);
            mu[l] = nx
                .mul_add(o[0], ny.mul_add(o[1], nz * o[2]))
                .clamp(0.0, 1.0);
            any |= mu0[l] * mu[l] > 0.0;
        }
        if !any {
            continue;
        }
        for (l, a) in acc.iter_mut().enumerate() {
            *a += fa.area[base + l] * mu0[l] * mu[l] * table.g(mu0[l], mu[l]);
        }
    }
    let mut w = TABLE_LANES;
    while w > 1 {
        w /= 2;
        for l in 0..w {
            acc[l] += acc[l + w];
        }
    }
    acc[0]
}

/// Times evaluated per pass over the facets: each facet's normal and area are loaded once for
/// this many times, which keeps large meshes from being bound by memory bandwidth.
const TIME_BLOCK: usize = 4;

/// For each of TIME_BLOCK (Sun, observer) pairs, `sum_f A mu0 mu` (Lambert) or
/// `sum_f A mu0 mu/(mu0 + mu)` (Lommel-Seeliger) over lit, visible facets, in LANES partial sums
/// per time combined in a fixed order. The dot products use `mul_add` in every variant, so the
/// FMA-capable kernels and the generic one (where `mul_add` is the correctly rounded software fma)
/// give the same bits; a time's sum does not depend on which other times share its block.
#[inline(always)]
fn lane_sum(
    fa: &FacetArrays,
    s: &[[f64; 3]; TIME_BLOCK],
    o: &[[f64; 3]; TIME_BLOCK],
    ls: bool,
) -> [f64; TIME_BLOCK] {
    let mut acc = [[0.0f64; LANES]; TIME_BLOCK];
    let chunks = fa.nx.len() / LANES;
    for c in 0..chunks {
        let base = c * LANES;
        let nx = &fa.nx[base..base + LANES];
        let ny = &fa.ny[base..base + LANES];
        let nz = &fa.nz[base..base + LANES];
        let ar = &fa.area[base..base + LANES];
        for b in 0..TIME_BLOCK {
            let (sb, ob) = (s[b], o[b]);
            for l in 0..LANES {
                let mu0 = nx[l].mul_add(sb[0], ny[l].mul_add(sb[1], nz[l] * sb[2]));
                let mu = nx[l].mul_add(ob[0], ny[l].mul_add(ob[1], nz[l] * ob[2]));
                let mu0p = mu0.max(0.0);
                let mup = mu.max(0.0);
                let term = if ls {
                    // Guard the 0/0 of unlit-and-invisible facets without a branch.
                    ar[l] * mu0p * mup / (mu0p + mup).max(f64::MIN_POSITIVE)
                } else {
                    ar[l] * mu0p * mup
                };
                acc[b][l] += term;
            }
        }
    }
    // Pairwise, fixed order.
    acc.map(|mut a| {
        let mut w = LANES;
        while w > 1 {
            w /= 2;
            for l in 0..w {
                a[l] += a[l + w];
            }
        }
        a[0]
    })
}

crate::simd::simd_dispatch!(
    /// [`table_sum`] on the instruction set of [`crate::simd::isa`].
    fn table_kernel / table_kernel_on
        => table_sum(fa: &FacetArrays, table: &ReflectanceTable, s: [f64; 3], o: [f64; 3]) -> f64
);
crate::simd::simd_dispatch!(
    /// [`lane_sum`] on the instruction set of [`crate::simd::isa`].
    fn kernel_sum / kernel_sum_on => lane_sum(
        fa: &FacetArrays,
        s: &[[f64; 3]; TIME_BLOCK],
        o: &[[f64; 3]; TIME_BLOCK],
        ls: bool,
    ) -> [f64; TIME_BLOCK]
);

/// Flux of `mesh` at one attitude, given the body-frame unit vectors to the Sun and the observer:
/// every facet through `law` (the exact path of [`render`], without distances). For callers that
/// sample attitudes rather than times, e.g. [`crate::content::torus_content`].
pub fn flux_at_attitude(
    mesh: &Mesh,
    law: &crate::scattering::PhaseLaw,
    sun_body: [f64; 3],
    observer_body: [f64; 3],
) -> f64 {
    let (s, o) = (sun_body, observer_body);
    let mut sum = 0.0;
    for (n, a) in mesh.normals().iter().zip(mesh.areas_km2()) {
        let mu0 = dot(*n, s);
        let mu = dot(*n, o);
        if mu0 > 0.0 && mu > 0.0 {
            sum += a * mu * law.reflectance(mu0, mu);
        }
    }
    sum
}

/// Flux at one time by the exact path: every facet through the law.
fn flux_exact(scene: &Scene<'_>, t_days: f64) -> Result<(f64, f64), RenderError> {
    let f = body_frame(scene.state, scene.geometry, t_days)?;
    let law = scene.law.at_phase(f.phase_rad);
    let sum = flux_at_attitude(scene.mesh, &law, f.sun, f.observer);
    Ok((sum / f.dist2, f.phase_rad))
}

/// The geometry of one time in the body frame.
#[derive(Debug, Clone, Copy)]
pub(crate) struct BodyFrame {
    /// Unit vector to the Sun, body frame.
    pub sun: [f64; 3],
    /// Unit vector to the observer, body frame.
    pub observer: [f64; 3],
    /// `(d_sun d_obs)^2` in AU^4 (1 for a fixed geometry): fluxes are divided by it.
    pub dist2: f64,
    pub phase_rad: f64,
}

/// Body-frame Sun and observer directions, inverse-square factor and phase angle at one time
/// (the attitude is taken at the emission time).
pub(crate) fn body_frame(
    state: &SpinState,
    geometry: &Geometry,
    t_days: f64,
) -> Result<BodyFrame, RenderError> {
    let d = geometry.at(t_days)?;
    let r = state.attitude(d.emission_time_days).matrix;
    Ok(BodyFrame {
        sun: mat_t_vec(&r, d.sun),
        observer: mat_t_vec(&r, d.observer),
        dist2: (d.sun_distance_au * d.observer_distance_au).powi(2),
        phase_rad: d.phase_rad,
    })
}

/// Fluxes of a run of times by the vectorised kernels, TIME_BLOCK times per pass over the facets.
fn flux_fast_block(
    scene: &Scene<'_>,
    fa: &FacetArrays,
    kernel: Kernel,
    times: &[f64],
) -> Vec<Result<(f64, f64), RenderError>> {
    let (scale, ls) = match kernel {
        Kernel::Lambert { scale } => (scale, false),
        Kernel::LommelSeeliger { scale } => (scale, true),
    };
    let mut out = Vec::with_capacity(times.len());
    for group in times.chunks(TIME_BLOCK) {
        let frames: Vec<_> = group
            .iter()
            .map(|&t| body_frame(scene.state, scene.geometry, t))
            .collect();
        // Unused slots of a short last group (and failed times) get a dummy direction.
        let mut s = [[0.0; 3]; TIME_BLOCK];
        let mut o = [[0.0; 3]; TIME_BLOCK];
        for (b, f) in frames.iter().enumerate() {
            if let Ok(f) = f {
                s[b] = f.sun;
                o[b] = f.observer;
            }
        }
        let sums = kernel_sum(fa, &s, &o, ls);
        for (b, f) in frames.into_iter().enumerate() {
            out.push(f.map(|f| (scale * sums[b] / f.dist2, f.phase_rad)));
        }
    }
    out
}

/// Render the lightcurve at `times_days` (observation times).
pub fn render(
    scene: &Scene<'_>,
    times_days: &[f64],
    path: RenderPath,
    progress: &dyn Progress,
) -> Result<Lightcurve, RenderError> {
    check_times(times_days)?;
    scene.law.validate()?;
    progress.start(times_days.len() as u64);
    let results: Vec<Result<(f64, f64), RenderError>> = match path {
        RenderPath::Exact => times_days
            .chunks(TIME_CHUNK)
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
            // Other laws: tabulate when the phase angle is the same at every time.
            let table = match (kernel, scene.geometry) {
                (None, Geometry::Fixed { .. }) => {
                    let alpha = scene.geometry.at(times_days[0])?.phase_rad;
                    (alpha >= TABLE_MIN_PHASE_RAD)
                        .then(|| ReflectanceTable::new(&scene.law.at_phase(alpha), TABLE_SIZE))
                }
                _ => None,
            };
            times_days
                .par_chunks(TIME_CHUNK)
                .flat_map_iter(|c| {
                    let v: Vec<_> = match (kernel, &table) {
                        (Some(k), _) => flux_fast_block(scene, &fa, k, c),
                        (None, Some(tab)) => c
                            .iter()
                            .map(|&t| {
                                body_frame(scene.state, scene.geometry, t).map(|f| {
                                    (
                                        table_kernel(&fa, tab, f.sun, f.observer) / f.dist2,
                                        f.phase_rad,
                                    )
                                })
                            })
                            .collect(),
                        (None, None) => c.iter().map(|&t| flux_exact(scene, t)).collect(),
                    };
                    progress.advance(c.len() as u64);
                    v
                })
                .collect()
        }
    };
    lightcurve_from(times_days, results)
}

/// Times per parallel work item (and per progress report): large enough that the scheduling
/// cost is negligible even for the O(1) closed-form models.
pub(crate) const TIME_CHUNK: usize = 256;

/// The times must be non-empty and finite.
pub(crate) fn check_times(times_days: &[f64]) -> Result<(), RenderError> {
    if times_days.is_empty() {
        return Err(RenderError::NoTimes);
    }
    if let Some((index, &value)) = times_days.iter().enumerate().find(|(_, t)| !t.is_finite()) {
        return Err(RenderError::InvalidTime { index, value });
    }
    Ok(())
}

/// The lightcurve from per-time `(flux, phase_rad)`: the first error if any, else magnitudes
/// relative to the mean flux, refusing a dark run or dark times (where the magnitude is undefined).
pub(crate) fn lightcurve_from(
    times_days: &[f64],
    results: Vec<Result<(f64, f64), RenderError>>,
) -> Result<Lightcurve, RenderError> {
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
    let dark: Vec<usize> = (0..flux.len()).filter(|&k| flux[k] <= 0.0).collect();
    if let Some(&first) = dark.first() {
        return Err(RenderError::DarkTimes {
            count: dark.len(),
            first_time_days: times_days[first],
        });
    }
    let mag = flux.iter().map(|f| -2.5 * (f / mean).log10()).collect();
    Ok(Lightcurve {
        time_days: times_days.to_vec(),
        flux,
        mag,
        phase_rad: phase,
    })
}

/// Most times [`even_times`] will produce (8 GB of f64).
pub const MAX_EVEN_TIMES: usize = 1_000_000_000;

/// Evenly spaced times from `start_days` to `end_days` inclusive (up to rounding) with `step_days`.
/// Empty when the range or step is invalid or would give more than [`MAX_EVEN_TIMES`] times
/// ([`even_times_count`] tells the count without allocating).
pub fn even_times(start_days: f64, end_days: f64, step_days: f64) -> Vec<f64> {
    match even_times_count(start_days, end_days, step_days) {
        Some(n) if n <= MAX_EVEN_TIMES => {
            (0..n).map(|k| start_days + k as f64 * step_days).collect()
        }
        _ => Vec::new(),
    }
}

/// How many times [`even_times`] gives for this range, or `None` for an invalid range or step or a
/// count beyond `usize`.
pub fn even_times_count(start_days: f64, end_days: f64, step_days: f64) -> Option<usize> {
    if !(start_days.is_finite()
        && end_days.is_finite()
        && step_days.is_finite()
        && step_days > 0.0
        && end_days >= start_days)
    {
        return None;
    }
    let n = ((end_days - start_days) / step_days * (1.0 + 4.0 * f64::EPSILON)).floor() + 1.0;
    (n < usize::MAX as f64).then_some(n as usize)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simd::{Isa, available};
    use rand::{RngExt, SeedableRng};

    /// Seeded facets (unit normals, a count that is not a multiple of the lanes, so padding is
    /// exercised) and unit Sun/observer directions.
    fn facets(rng: &mut rand_pcg::Pcg64, n: usize) -> FacetArrays {
        let normals: Vec<[f64; 3]> = (0..n).map(|_| unit(rng)).collect();
        let len = n.div_ceil(LANES) * LANES;
        let mut fa = FacetArrays {
            nx: vec![0.0; len],
            ny: vec![0.0; len],
            nz: vec![0.0; len],
            area: vec![0.0; len],
        };
        for (k, v) in normals.iter().enumerate() {
            (fa.nx[k], fa.ny[k], fa.nz[k]) = (v[0], v[1], v[2]);
            fa.area[k] = 0.1 + rng.random::<f64>();
        }
        fa
    }

    fn unit(rng: &mut rand_pcg::Pcg64) -> [f64; 3] {
        let v: [f64; 3] = std::array::from_fn(|_| 2.0 * rng.random::<f64>() - 1.0);
        let r = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt().max(1e-3);
        v.map(|x| x / r)
    }

    /// Every variant of both rendering kernels this CPU runs returns the scalar variant's bits
    /// (the promise of `crate::simd`), on seeded facets and directions.
    #[test]
    fn every_isa_gives_the_scalar_bits() {
        let mut rng = rand_pcg::Pcg64::seed_from_u64(12);
        let fa = facets(&mut rng, 1001);
        let n = 33;
        let table = ReflectanceTable {
            n,
            scale: (n - 1) as f64,
            g: (0..n * n).map(|_| rng.random::<f64>()).collect(),
        };
        let isas = available();
        for trial in 0..20 {
            let s: [[f64; 3]; TIME_BLOCK] = std::array::from_fn(|_| unit(&mut rng));
            let o: [[f64; 3]; TIME_BLOCK] = std::array::from_fn(|_| unit(&mut rng));
            for ls in [false, true] {
                // SAFETY: `available` lists only sets this CPU supports.
                let reference = unsafe { kernel_sum_on(Isa::Scalar, &fa, &s, &o, ls) };
                for &isa in &isas {
                    let got = unsafe { kernel_sum_on(isa, &fa, &s, &o, ls) };
                    assert_eq!(
                        got.map(f64::to_bits),
                        reference.map(f64::to_bits),
                        "lane_sum on {isa}, trial {trial}, ls {ls}"
                    );
                }
            }
            // SAFETY: as above.
            let reference = unsafe { table_kernel_on(Isa::Scalar, &fa, &table, s[0], o[0]) };
            assert!(reference > 0.0);
            for &isa in &isas {
                let got = unsafe { table_kernel_on(isa, &fa, &table, s[0], o[0]) };
                assert_eq!(got.to_bits(), reference.to_bits(), "table_sum on {isa}");
            }
        }
        println!("rendering kernels: {} sets compared", isas.len());
    }
}

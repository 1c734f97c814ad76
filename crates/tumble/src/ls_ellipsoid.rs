//! Disk-integrated brightness of a Lommel-Seeliger triaxial ellipsoid in closed form.
//!
//! For [`ScatteringLaw::LommelSeeliger`] (`r = (w/4 pi) mu0/(mu0 + mu)`) the facet sum of
//! [`crate::rendering::render`] over a tessellated ellipsoid tends, as the tessellation is
//! refined, to `(w/4 pi) I` with
//!
//! `I = Int_{mu0 > 0, mu > 0} mu0 mu / (mu0 + mu) dA`   (km^2),
//!
//! which has a closed form: O(1) per time instead of O(facets). This module evaluates `I`
//! ([`ls_integral_km2`]), the flux ([`ls_flux`]), a lightcurve that mirrors `render`
//! ([`render_ls_ellipsoid`]) and the gradient of `I` for a Levenberg-Marquardt inversion
//! ([`ls_integral_and_gradient`]).
//!
//! Body frame of the dynamics: x, y, z along the long, intermediate and short axes, semi-axes
//! `a, b, c` along them, `A = diag(a, b, c)`; `e0`, `e` are the unit vectors to the Sun and to the
//! observer in body coordinates. (The formula does not need `a >= b >= c`; it holds for positive
//! semi-axes in any order along x, y, z.)
//!
//! # Derivation (after Muinonen & Lumme 2015, checked against quadrature, then simplified)
//!
//! **Affine map.** Put `x = A u` with `u` on the unit sphere. The ellipsoid's outward normal at
//! `A n` is `A^-1 n / N`, `N = |A^-1 n|`, and its area element is `dA = abc N dOmega` (Nanson:
//! `dA = det A |A^-T n| dOmega`). With `u0 = A^-1 e0`, `u = A^-1 e`, `T0 = |u0|`, `T = |u|`,
//! `e0' = u0/T0`, `e' = u/T`, `cos alpha' = e0'.e'`: `mu0 = T0 (e0'.n)/N`, `mu = T (e'.n)/N`, and
//! `N` cancels:
//!
//! `I = abc T0 T Int_{e0'.n > 0, e'.n > 0} (e0'.n)(e'.n) / (T0 e0'.n + T e'.n) dOmega`.
//!
//! (Because `A^-1` is positive definite, lit and visible on the ellipsoid is lit and visible for
//! the mapped directions on the sphere.) The denominator is `S cos(lambda - lambda_s)` with
//! `S = |u0 + u| = sqrt(T0^2 + T^2 + 2 T0 T cos alpha')`,
//! `S sin lambda_s = T0 sin alpha'`, `S cos lambda_s = T + T0 cos alpha'`.
//!
//! **Sphere integral.** Latitude `beta`, longitude `lambda` with `e'` at `lambda = 0` and `e0'` at
//! `lambda = alpha'`: `e'.n = cos beta cos lambda`, `e0'.n = cos beta cos(lambda - alpha')`,
//! `dOmega = cos beta dbeta dlambda`, the region is `alpha' - pi/2 < lambda < pi/2` for every
//! `beta`, and `Int cos^2 beta dbeta = pi/2`. With `mu = lambda - lambda_s` and
//! `phi = 2 lambda_s - alpha'` the longitude integrand is
//! `cos lambda cos(lambda - alpha') / cos mu = cos(mu) cos(phi) - sin(mu) sin(phi) +
//! (cos alpha' - cos phi)/(2 cos mu)`, which integrates to the spec's
//!
//! `G(mu) = cos(phi) sin(mu) + sin(phi) cos(mu) + sin(lambda_s) sin(lambda_s - alpha') ln(sec mu + tan mu)`,
//!
//! `I = abc (T0 T / S)(pi/2) [G]` from `mu = alpha' - pi/2 - lambda_s` to `pi/2 - lambda_s`.
//! **This checks.** It simplifies a long way, though:
//!
//! 1. With `p = lambda_s` and `q = alpha' - lambda_s` (the angles from `e'` and from `e0'` to
//!    `s = (u0 + u)/S`, both in `[0, alpha']`), `sec mu + tan mu` is `cot(p/2)` at the upper
//!    limit and `tan(q/2)` at the lower one, and the trigonometric part collapses
//!    (`cos(p - q)(cos p + cos q) + sin(p - q)(sin p - sin q) = cos p + cos q`):
//!
//!    `[G] = K = cos p + cos q - sin p sin q ln(cot(p/2) cot(q/2))`.
//!
//!    Symmetric in `p <-> q` together with `T0 <-> T`, so `I(e0, e) = I(e, e0)` is manifest.
//! 2. Half angles: with `C = cos(alpha'/2)` and `D = cos((p - q)/2)`,
//!    `cos p + cos q = 2 C D`, `sin p sin q = D^2 - C^2` and
//!    `cot(p/2) cot(q/2) = (D + C)/(D - C)`, so with `x = C/D`
//!
//!    `K = 2 D^2 h(x)`,  `h(x) = x - (1 - x^2) atanh x`.
//! 3. From `S sin p = T0 sin alpha'` and `S sin q = T sin alpha'`,
//!    `sin p sin q = T0 T sin^2 alpha' / S^2`, and `S^2 + 4 T0 T sin^2(alpha'/2) = (T0 + T)^2`,
//!    which gives `D = C (T0 + T)/S` and **`x = S/(T0 + T) = |u0 + u| / (|u0| + |u|)`**. Then
//!
//!    **`I = pi abc * T0 T/(T0 + T) * cos^2(alpha'/2) * H(x)`**,
//!    `H(x) = h(x)/x^3 = sum_{k>=1} 2 x^(2k-2) / ((2k-1)(2k+1)) = 2/3 + 2x^2/15 + 2x^4/35 + ...`,
//!
//!    `H(1) = 1`, `H(0) = 2/3`, H increasing, `x` in `[|T0 - T|/(T0 + T), 1]`.
//!
//! Checks: at zero phase `x = 1` and `I = pi abc T/2`, half the projected area
//! `pi abc |A^-1 e|` (every lit point has `mu0 = mu`, so the integrand is `mu/2`); a sphere
//! of radius R has `T0 = T = 1/R` and `x = cos(alpha/2)`, which gives the classical
//! Lommel-Seeliger phase law `I = (pi R^2/2)[1 - sin(alpha/2) tan(alpha/2) ln cot(alpha/4)]`
//! (the same law as in [`crate::scattering`]). The structure (an `S`-denominator, a
//! `sin sin ln cot cot` term) is that of Muinonen & Lumme (2015, A&A 584, A23); their formula was
//! not compared term by term here either.
//!
//! # Numerics: where accuracy is and is not at risk
//!
//! - **Zero phase** (`alpha' -> 0`): the spec's `0 * infinity` (`sin lambda_s -> 0` while
//!   `ln(sec + tan)` diverges) is here `(1 - x^2) atanh x -> 0`. `1 - x^2` is formed as
//!   `T0 T |e0' - e'|^2/(T0 + T)^2` (no cancellation) and `atanh x` as
//!   `ln((1 + x)^2/(1 - x^2))/2`, so the product is accurate down to subnormal `1 - x^2`, and
//!   exactly 0 is the limit 0. Relative accuracy near zero phase was never really at risk: the
//!   log term is a correction of relative size `~alpha'^2 ln(1/alpha')` to an O(1) sum, so no
//!   expansion in alpha' is needed. (What does lose accuracy there is forming alpha' as the
//!   `acos` of a dot product, with an absolute error ~`sqrt(eps)`; no angle is formed here.)
//! - **Phase angle -> pi** is where the spec's form cancels catastrophically: the trigonometric
//!   terms and the log term cancel to the result, which is smaller by ~`cos^2(alpha'/2)`. For a
//!   unit sphere, the spec's form in f64 (alpha' from `acos`, which adds its own `sqrt(eps)`
//!   error near -1) is off by 8e-11 relative at 179 deg, 6e-8 at 179.9 deg and 1e-3 at
//!   179.999 deg (against 40-digit mpmath); the form here by under 2e-16. Here `cos^2(alpha'/2) =
//!   |e0' + e'|^2/4` and `H(x)` are positive factors; `h(x) = x - (1 - x^2) atanh x` itself
//!   cancels for small x, so `H` is summed from its series below `SERIES_MAX_X` = 0.5. At exactly
//!   opposite vectors `I = 0`. The remaining error there is the problem's own conditioning:
//!   directions rounded to eps fix `cos(alpha'/2)` only to ~eps absolute.
//! - The spec names `lambda_s -> 0` only at zero phase; it also happens at `alpha' -> pi` when
//!   `T > T0` (then `q -> pi`), where both limits of the `mu` integral run into the log
//!   singularity at `pi/2`. The `H` form has no singular limit: `x -> |T0 - T|/(T0 + T)` there.
//! - **Units of the flux**: `render` gives `(w/4 pi) I / (d_sun d_obs)^2` (distances in AU, 1 for
//!   a fixed geometry): the spec's `/Delta^2` misses the heliocentric distance, and this project's
//!   Lommel-Seeliger law has no phase function `P(alpha)` (it is 1).
//! - **Cost**: five square roots, one logarithm (none below `SERIES_MAX_X` = 0.5), ten divisions and
//!   some 60 other flops; no `atan2` and no angle at all.
//!
//! # Gradient
//!
//! Write `I = B Q H(x)` with `W = T0 + T`, `B = (pi/2) abc / W`,
//! `Q = 2 T0 T cos^2(alpha'/2) = T0 T + u0.u`, `x = |u0 + u|/W`. With respect to `u0`
//! (and symmetrically `u`):
//! `dT0 = e0'`, `dQ = T (e0' + e')`, `dW = e0'`, `dx = ((u0 + u)/W - x^2 e0')/(x W)`, so
//!
//! `dI/du0 = B [H T (e0' + e') - (Q H/W) e0' + (Q/W) (H'(x)/x) ((u0 + u)/W - x^2 e0')]`,
//!
//! with `H'(x)/x = 2 atanh(x)/x^3 - 3 H/x^2 = sum_{k>=2} 4(k-1) x^(2k-4)/((2k-1)(2k+1))`.
//! `H'` diverges like `ln(1/(1 - x))` at zero phase, but its factor is O(alpha'), so the
//! gradient is continuous there (the term is dropped at exactly `1 - x^2 = 0`; the second
//! derivative is log-singular). Then `u0_i = e0_i/a_i` gives
//! `dI/da_i = (I - u0_i dI/du0_i - u_i dI/du_i)/a_i` (the `I/a_i` from `abc`), and
//! `dI/de0_i = (dI/du0_i)/a_i` projected onto the tangent plane of the unit sphere: `I` depends on
//! the directions only, so the gradient has no radial part. Euler's theorem is a check:
//! `sum_i a_i dI/da_i = 2 I`.
//!
//! # Why only Lommel-Seeliger
//!
//! For Lambert (`mu0 mu dA`) the factor N does not cancel (the integrand keeps `1/N`) and no such
//! closed form follows; Lambert and Hapke ellipsoids need a facet sum or a quadrature.

use rayon::prelude::*;

use crate::dynamics::SpinState;
use crate::geometry::Geometry;
use crate::rendering::{self, Lightcurve, RenderError};
use crate::scattering::ScatteringLaw;
use crate::shapes::check_semi_axes;
use crate::vec3::{dot, norm};

/// Below this `x = |u0 + u|/(T0 + T)`, `H(x)` and `H'(x)/x` are summed from their series.
/// The direct `h(x) = x - (1 - x^2) atanh x` loses the factor `x/h(x)`, 5.7 at `x = 1/2`
/// (under 3 bits), growing like `3/(2 x^2)` below; the series in `y = x^2 <= 1/4` converges
/// geometrically (see [`SERIES_TERMS`]). Only phase angles near 180 deg with `T0 ~ T` reach it.
pub(crate) const SERIES_MAX_X: f64 = 0.5;

/// Terms of both series. Their coefficients decrease, so at `y <= 1/4` the remainder after
/// n terms is below the next coefficient times `y^n/(1 - y)`: for `H` (coefficients
/// `2/((2k-1)(2k+1))`, value >= 2/3) that is 3e-19 relative after 26 terms, and for `H'/x`
/// (coefficients `4(j+1)/((2j+3)(2j+5))`, value >= 4/15) 3.8e-17 relative, below eps/4.
pub(crate) const SERIES_TERMS: usize = 26;

/// `H(x) = sum_k H_SERIES[k] x^(2k)`.
const H_SERIES: [f64; SERIES_TERMS] = {
    let mut c = [0.0; SERIES_TERMS];
    let mut k = 0;
    while k < SERIES_TERMS {
        let n = (k + 1) as f64;
        c[k] = 2.0 / ((2.0 * n - 1.0) * (2.0 * n + 1.0));
        k += 1;
    }
    c
};

/// `H'(x)/x = sum_j SLOPE_SERIES[j] x^(2j)`.
const SLOPE_SERIES: [f64; SERIES_TERMS] = {
    let mut d = [0.0; SERIES_TERMS];
    let mut j = 0;
    while j < SERIES_TERMS {
        let n = j as f64;
        d[j] = 4.0 * (n + 1.0) / ((2.0 * n + 3.0) * (2.0 * n + 5.0));
        j += 1;
    }
    d
};

fn horner(coefficients: &[f64], y: f64) -> f64 {
    coefficients
        .iter()
        .rev()
        .fold(0.0, |acc, &c| acc.mul_add(y, c))
}

/// `atanh x = ln((1 + x)^2/(1 - x^2))/2`, from the separately formed `1 - x^2 > 0`: accurate
/// as x -> 1 (the direct `ln((1 + x)/(1 - x))/2` loses `1 - x` to cancellation). One
/// logarithm while the quotient (at most `4/(1 - x^2)`) cannot overflow, i.e. for normal
/// `1 - x^2 >= 4 MIN_POSITIVE`; two below (phase angles under ~1e-154 rad).
fn atanh_from(x: f64, one_minus_x2: f64) -> f64 {
    if one_minus_x2 >= 4.0 * f64::MIN_POSITIVE {
        let p = 1.0 + x;
        0.5 * (p * p / one_minus_x2).ln()
    } else {
        x.ln_1p() - 0.5 * one_minus_x2.ln()
    }
}

/// `H(x) = (x - (1 - x^2) atanh x)/x^3`, with `1 - x^2` given (formed without cancellation).
#[inline]
fn reduced_lune(x: f64, one_minus_x2: f64) -> f64 {
    if x < SERIES_MAX_X {
        horner(&H_SERIES, x * x)
    } else if one_minus_x2 > 0.0 {
        direct_lune(x, one_minus_x2, atanh_from(x, one_minus_x2))
    } else {
        // Zero phase: (1 - x^2) atanh x -> 0; x is 1 to rounding.
        1.0 / (x * x)
    }
}

#[inline]
fn direct_lune(x: f64, one_minus_x2: f64, atanh_x: f64) -> f64 {
    (x - one_minus_x2 * atanh_x) / (x * x * x)
}

/// `H(x)` (bit-identical to [`reduced_lune`]) and `H'(x)/x = 2 atanh(x)/x^3 - 3 H(x)/x^2`,
/// sharing the logarithm; the slope is `None` at `1 - x^2 = 0`, where it is infinite. Above
/// [`SERIES_MAX_X`] its two terms cancel by up to a factor 26 (at x = 1/2): ample for a gradient.
fn lune_with_slope(x: f64, one_minus_x2: f64) -> (f64, Option<f64>) {
    if x < SERIES_MAX_X {
        let y = x * x;
        (horner(&H_SERIES, y), Some(horner(&SLOPE_SERIES, y)))
    } else if one_minus_x2 > 0.0 {
        let atanh_x = atanh_from(x, one_minus_x2);
        let h = direct_lune(x, one_minus_x2, atanh_x);
        (h, Some((2.0 * atanh_x / x - 3.0 * h) / (x * x)))
    } else {
        (reduced_lune(x, one_minus_x2), None)
    }
}

/// The shared terms of the closed form, named as in the module doc.
struct Terms {
    /// `pi a b c`, km^3.
    pi_abc_km3: f64,
    /// `1/a, 1/b, 1/c`.
    inv_axes_per_km: [f64; 3],
    /// `u0 = A^-1 e0` and `u = A^-1 e` for the unit vectors, 1/km.
    u_sun_per_km: [f64; 3],
    u_obs_per_km: [f64; 3],
    /// `T0 = |u0|`, `T = |u|`, 1/km.
    t_sun_per_km: f64,
    t_obs_per_km: f64,
    /// `e0' = u0/T0`, `e' = u/T`.
    f_sun: [f64; 3],
    f_obs: [f64; 3],
    /// Unit input directions.
    sun_unit: [f64; 3],
    obs_unit: [f64; 3],
    /// Input lengths `|e0|`, `|e|` (1 for unit vectors).
    sun_len: f64,
    obs_len: f64,
    /// `1/W = 1/(T0 + T)`, km.
    inv_t_sum_km: f64,
    /// `cos^2(alpha'/2) = |e0' + e'|^2/4`.
    cos2_half: f64,
    x: f64,
    /// `1 - x^2 = T0 T |e0' - e'|^2 / W^2`.
    one_minus_x2: f64,
}

impl Terms {
    #[inline]
    fn new(semi_axes_km: [f64; 3], sun_body: [f64; 3], obs_body: [f64; 3]) -> Terms {
        let [a, b, c] = semi_axes_km;
        // Reciprocals once: multiplications are several times cheaper than divisions, for one
        // extra rounding each.
        let inv_axes = [1.0 / a, 1.0 / b, 1.0 / c];
        let map = |v: [f64; 3]| {
            let len = norm(v);
            let inv_len = 1.0 / len;
            let e = v.map(|x| x * inv_len);
            let u = [0, 1, 2].map(|k| e[k] * inv_axes[k]);
            let t = norm(u);
            let inv_t = 1.0 / t;
            (len, e, u, t, u.map(|x| x * inv_t))
        };
        let (sun_len, sun_unit, u_sun, t_sun, f_sun) = map(sun_body);
        let (obs_len, obs_unit, u_obs, t_obs, f_obs) = map(obs_body);
        let t_sum = t_sun + t_obs;
        let inv_t_sum = 1.0 / t_sum;
        let sum = [0, 1, 2].map(|k| f_sun[k] + f_obs[k]);
        let dif = [0, 1, 2].map(|k| f_sun[k] - f_obs[k]);
        let z = [0, 1, 2].map(|k| u_sun[k] + u_obs[k]);
        Terms {
            pi_abc_km3: std::f64::consts::PI * a * b * c,
            inv_axes_per_km: inv_axes,
            u_sun_per_km: u_sun,
            u_obs_per_km: u_obs,
            t_sun_per_km: t_sun,
            t_obs_per_km: t_obs,
            f_sun,
            f_obs,
            sun_unit,
            obs_unit,
            sun_len,
            obs_len,
            inv_t_sum_km: inv_t_sum,
            cos2_half: 0.25 * dot(sum, sum),
            x: norm(z) * inv_t_sum,
            one_minus_x2: (t_sun * inv_t_sum) * (t_obs * inv_t_sum) * dot(dif, dif),
        }
    }

    /// `I = pi abc T0 T/W cos^2(alpha'/2) H`. Every step is symmetric under Sun <-> observer
    /// (commutative operations on swapped operands) and under sign flips of components, so those
    /// symmetries hold bit for bit.
    #[inline]
    fn integral_km2(&self, h: f64) -> f64 {
        self.pi_abc_km3
            * (self.t_sun_per_km * self.t_obs_per_km * self.inv_t_sum_km)
            * self.cos2_half
            * h
    }
}

/// `I = Int mu0 mu/(mu0 + mu) dA` over the lit and visible surface of the ellipsoid with
/// `semi_axes_km` along the body x, y, z axes, for the directions to the Sun (`sun_body`) and the
/// observer (`obs_body`) in body coordinates; km^2.
///
/// The directions need not be normalised (only their directions count). Valid for finite,
/// positive semi-axes (within ~1e+-90 km, so that `abc` and `1/a` stay in range) and finite,
/// non-zero vectors; these are not checked here (this is the inner loop of a fit), and a zero
/// vector gives NaN. Every phase angle in `[0, pi]` is valid, including exactly 0 and exactly
/// opposite vectors (0), with full relative accuracy (see the module doc for the one exception,
/// the conditioning near 180 deg).
pub fn ls_integral_km2(semi_axes_km: [f64; 3], sun_body: [f64; 3], obs_body: [f64; 3]) -> f64 {
    let t = Terms::new(semi_axes_km, sun_body, obs_body);
    t.integral_km2(reduced_lune(t.x, t.one_minus_x2))
}

/// The Lommel-Seeliger flux `(w/4 pi) I` of the ellipsoid, in the units of
/// [`crate::rendering::render`]'s flux for `ScatteringLaw::LommelSeeliger { w }` at unit
/// distances (km^2/sr per unit solar irradiance): the limit of its facet sum over a refined
/// tessellation. `w` is not checked (see [`render_ls_ellipsoid`] for the validated route).
pub fn ls_flux(semi_axes_km: [f64; 3], w: f64, sun_body: [f64; 3], obs_body: [f64; 3]) -> f64 {
    w / (4.0 * std::f64::consts::PI) * ls_integral_km2(semi_axes_km, sun_body, obs_body)
}

/// `I` and its gradient, see [`ls_integral_and_gradient`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LsIntegralGradient {
    /// `I`, km^2 (bit-identical to [`ls_integral_km2`]).
    pub integral_km2: f64,
    /// `dI/d(a, b, c)`, km^2/km.
    pub d_semi_axes_km: [f64; 3],
    /// `dI/d(sun_body)`, km^2 per unit of the vector: tangent to the sphere at the direction.
    pub d_sun_body_km2: [f64; 3],
    /// `dI/d(obs_body)`, km^2 per unit of the vector: tangent to the sphere at the direction.
    pub d_obs_body_km2: [f64; 3],
}

/// `I` (as [`ls_integral_km2`]) and its analytic gradient with respect to the semi-axes and the
/// two body-frame vectors (chain rule, derived in the module doc). `I` depends only on the
/// directions of the vectors, so their gradients are tangent to the unit sphere (scaled by
/// `1/|v|`); for a rotation parametrisation `v = R^T s`, `dI/dtheta = d_sun . dv/dtheta`.
///
/// The gradient is continuous at zero phase (where the second derivative is log-singular) and
/// vanishes at exactly opposite vectors. Same validity as [`ls_integral_km2`].
pub fn ls_integral_and_gradient(
    semi_axes_km: [f64; 3],
    sun_body: [f64; 3],
    obs_body: [f64; 3],
) -> LsIntegralGradient {
    let t = Terms::new(semi_axes_km, sun_body, obs_body);
    let (h, slope_over_x) = lune_with_slope(t.x, t.one_minus_x2);
    let integral = t.integral_km2(h);
    let inv_w = t.inv_t_sum_km;
    let b = 0.5 * t.pi_abc_km3 * inv_w;
    let q = 2.0 * t.t_sun_per_km * t.t_obs_per_km * t.cos2_half;
    let qh_w = q * h * inv_w;
    // H' is infinite at exactly zero phase, where its factor vanishes: drop the product (its limit).
    let slope = slope_over_x.map_or(0.0, |s| q * inv_w * s);
    let x2 = t.x * t.x;
    let grad_u = |t_other: f64, f_self: [f64; 3]| {
        [0, 1, 2].map(|k| {
            let sum = t.f_sun[k] + t.f_obs[k];
            let zw = (t.u_sun_per_km[k] + t.u_obs_per_km[k]) * inv_w;
            b * (h * t_other * sum - qh_w * f_self[k] + slope * (zw - x2 * f_self[k]))
        })
    };
    let g_sun = grad_u(t.t_obs_per_km, t.f_sun);
    let g_obs = grad_u(t.t_sun_per_km, t.f_obs);
    let tangent = |g_u: [f64; 3], unit: [f64; 3], len: f64| {
        let g = [0, 1, 2].map(|k| g_u[k] * t.inv_axes_per_km[k]);
        let radial = dot(g, unit);
        let inv_len = 1.0 / len;
        [0, 1, 2].map(|k| (g[k] - radial * unit[k]) * inv_len)
    };
    LsIntegralGradient {
        integral_km2: integral,
        d_semi_axes_km: [0, 1, 2].map(|k| {
            (integral - t.u_sun_per_km[k] * g_sun[k] - t.u_obs_per_km[k] * g_obs[k])
                * t.inv_axes_per_km[k]
        }),
        d_sun_body_km2: tangent(g_sun, t.sun_unit, t.sun_len),
        d_obs_body_km2: tangent(g_obs, t.obs_unit, t.obs_len),
    }
}

/// The lightcurve of a Lommel-Seeliger ellipsoid by the closed form: what
/// [`crate::rendering::render`] gives for `Mesh::ellipsoid(semi_axes_km, n)` with
/// `ScatteringLaw::LommelSeeliger { w }` in the limit of large n (at n the render's flux is low by
/// ~`1/n^2` relative: 0.9/n^2 measured for 6 x 5 x 3 km at 35 deg phase, see
/// `tests/ls_ellipsoid.rs`).
///
/// The same validation (times, then `w`, then the semi-axes), the same body-frame directions at
/// the emission time, inverse-square scaling, magnitudes relative to the mean flux, phase angles
/// and errors (`NoFlux`, `DarkTimes`, e.g. at 180 deg phase) as `render`; parallel over times.
pub fn render_ls_ellipsoid(
    semi_axes_km: [f64; 3],
    w: f64,
    state: &SpinState,
    geometry: &Geometry,
    times_days: &[f64],
) -> Result<Lightcurve, RenderError> {
    rendering::check_times(times_days)?;
    ScatteringLaw::LommelSeeliger { w }.validate()?;
    check_semi_axes(semi_axes_km)?;
    let results: Vec<Result<(f64, f64), RenderError>> = times_days
        .par_chunks(rendering::TIME_CHUNK)
        .flat_map_iter(|chunk| {
            chunk.iter().map(|&t| {
                let f = rendering::body_frame(state, geometry, t)?;
                Ok((
                    ls_flux(semi_axes_km, w, f.sun, f.observer) / f.dist2,
                    f.phase_rad,
                ))
            })
        })
        .collect();
    rendering::lightcurve_from(times_days, results)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tolerances::EPS;

    /// The series and the direct forms meet at the switch: the direct H loses a factor 5.7 there
    /// (a few ulps), its slope a factor ~26 on top of H's error.
    #[test]
    fn series_meet_the_direct_forms_at_the_switch() {
        for x in [SERIES_MAX_X, 0.45, 0.4] {
            let omx2 = (1.0 - x) * (1.0 + x);
            let direct = (x - omx2 * atanh_from(x, omx2)) / (x * x * x);
            let series = horner(&H_SERIES, x * x);
            assert!(
                (direct - series).abs() <= 16.0 * EPS * series,
                "H({x}): {direct} vs {series}"
            );
            let direct_slope = (2.0 * atanh_from(x, omx2) / x - 3.0 * direct) / (x * x);
            // The shared-logarithm route gives the same bits as the separate one.
            let omx2_above = (1.0 - 0.6) * (1.0 + 0.6);
            assert_eq!(
                lune_with_slope(0.6, omx2_above).0,
                reduced_lune(0.6, omx2_above)
            );
            let series_slope = horner(&SLOPE_SERIES, x * x);
            assert!(
                (direct_slope - series_slope).abs() <= 512.0 * EPS * series_slope,
                "H'/x({x}): {direct_slope} vs {series_slope}"
            );
        }
        assert_eq!(horner(&H_SERIES, 0.0), 2.0 / 3.0);
        assert_eq!(reduced_lune(1.0, 0.0), 1.0);
        assert_eq!(lune_with_slope(1.0, 0.0), (1.0, None));
    }
}

//! Kernels of the Hapke law: per-phase precomputation and the per-facet reflectance.

use std::f64::consts::{FRAC_1_PI, PI};

use super::{HFunction, HapkeParams, Kind};

/// Below this product `sin i sin e` the azimuth psi is irrelevant (every term it enters is
/// multiplied by the sine, E1 or E2 of the angle that is zero); the floor only keeps the division
/// finite, the clamp of `cos psi` then does the rest.
const SIN_PRODUCT_FLOOR: f64 = 1e-300;

/// Smallest argument of the 2002 H function: `x ln((1+x)/x) -> 0` as `x -> 0`, and at this floor
/// the product is below 1e-297, i.e. `H = 1` to the last bit.
const H2002_X_FLOOR: f64 = 1e-300;

/// Smooth (`theta_bar = 0`) Hapke with the 1981 H function: one division per facet.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Smooth1981 {
    /// `w / (4 pi)`.
    k: f64,
    /// `(1 + B(alpha)) P(alpha) - 1`.
    pb: f64,
    /// `2 sqrt(1 - w)`.
    two_gamma: f64,
}

impl Smooth1981 {
    #[inline]
    pub(super) fn reflectance(&self, mu0: f64, mu: f64) -> f64 {
        if !(mu0 > 0.0 && mu > 0.0) {
            return 0.0;
        }
        // H(mu0) H(mu) = num/den; folding the bracket over den leaves a single division.
        let num = (1.0 + 2.0 * mu0) * (1.0 + 2.0 * mu);
        let den = (1.0 + self.two_gamma * mu0) * (1.0 + self.two_gamma * mu);
        self.k * mu0 * (self.pb * den + num) / ((mu0 + mu) * den)
    }
}

/// Roughness constants that depend on theta-bar only.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Rough {
    chi: f64,
    tan_tb: f64,
    /// `(2/pi) cot theta_bar`, so `E1(x) = exp(-k1 cot x)`.
    k1: f64,
    /// `(1/pi) cot^2 theta_bar`, so `E2(x) = exp(-k2 cot^2 x)`.
    k2: f64,
}

/// General Hapke: roughness and/or the 2002 H function.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct General {
    k: f64,
    pb: f64,
    cos_alpha: f64,
    h_function: HFunction,
    w: f64,
    /// `sqrt(1 - w)` (1981 H).
    gamma: f64,
    /// `(1 - gamma)/(1 + gamma)` (2002 H).
    r0: f64,
    rough: Option<Rough>,
}

pub(super) fn precompute(p: &HapkeParams, alpha_rad: f64) -> Kind {
    let cos_alpha = alpha_rad.cos();
    let k = p.w / (4.0 * PI);
    let pb = (1.0 + p.opposition_surge(alpha_rad)) * p.phase_function(cos_alpha) - 1.0;
    let gamma = (1.0 - p.w).max(0.0).sqrt();
    let tb = p.theta_bar_rad;
    if tb <= 0.0 && p.h_function == HFunction::Hapke1981 {
        return Kind::HapkeSmooth1981(Smooth1981 {
            k,
            pb,
            two_gamma: 2.0 * gamma,
        });
    }
    let rough = (tb > 0.0).then(|| {
        let tan_tb = tb.tan();
        let cot_tb = 1.0 / tan_tb;
        Rough {
            chi: 1.0 / (1.0 + PI * tan_tb * tan_tb).sqrt(),
            tan_tb,
            k1: 2.0 * FRAC_1_PI * cot_tb,
            k2: FRAC_1_PI * cot_tb * cot_tb,
        }
    });
    Kind::Hapke(Box::new(General {
        k,
        pb,
        cos_alpha,
        h_function: p.h_function,
        w: p.w,
        gamma,
        r0: (1.0 - gamma) / (1.0 + gamma),
        rough,
    }))
}

impl General {
    #[inline]
    fn h_product(&self, x: f64, y: f64) -> f64 {
        match self.h_function {
            HFunction::Hapke1981 => {
                (1.0 + 2.0 * x) * (1.0 + 2.0 * y)
                    / ((1.0 + 2.0 * self.gamma * x) * (1.0 + 2.0 * self.gamma * y))
            }
            HFunction::Hapke2002 => {
                let h = |x: f64| {
                    let x = x.max(H2002_X_FLOOR);
                    let l = ((1.0 + x) / x).ln();
                    1.0 / (1.0 - self.w * x * (self.r0 + 0.5 * (1.0 - 2.0 * self.r0 * x) * l))
                };
                h(x) * h(y)
            }
        }
    }

    #[inline]
    pub(super) fn reflectance(&self, mu0: f64, mu: f64) -> f64 {
        if !(mu0 > 0.0 && mu > 0.0) {
            return 0.0;
        }
        let Some(rg) = self.rough else {
            return self.k * mu0 / (mu0 + mu) * (self.pb + self.h_product(mu0, mu));
        };
        let mu0 = mu0.min(1.0);
        let mu = mu.min(1.0);
        let sin_i = (1.0 - mu0 * mu0).max(0.0).sqrt();
        let sin_e = (1.0 - mu * mu).max(0.0).sqrt();
        // cot x = cos x / sin x is +inf at x = 0, where E1 = E2 = exp(-inf) = 0 as they should.
        let cot_i = mu0 / sin_i;
        let cot_e = mu / sin_e;
        let e1_i = (-rg.k1 * cot_i).exp();
        let e2_i = (-rg.k2 * cot_i * cot_i).exp();
        let e1_e = (-rg.k1 * cot_e).exp();
        let e2_e = (-rg.k2 * cot_e * cot_e).exp();

        let cos_psi =
            ((self.cos_alpha - mu0 * mu) / (sin_i * sin_e).max(SIN_PRODUCT_FLOOR)).clamp(-1.0, 1.0);
        let psi_over_pi = cos_psi.acos() * FRAC_1_PI;
        let sin2_half_psi = 0.5 * (1.0 - cos_psi);
        // tan(psi/2) without trig; +inf at psi = pi, where f = 0.
        let tan_half_psi = ((1.0 - cos_psi) / (1.0 + cos_psi)).sqrt();
        let f = (-2.0 * tan_half_psi).exp();

        // sin x * E2 vanishes where cot x is infinite (x = 0), so no 0 * inf arises.
        let eta_i = rg.chi * (mu0 + sin_i * rg.tan_tb * e2_i / (2.0 - e1_i));
        let eta_e = rg.chi * (mu + sin_e * rg.tan_tb * e2_e / (2.0 - e1_e));

        // The two branches of Hapke's formulas map into each other under i <-> e (with
        // mu0e <-> mue), so evaluate one with "a" = the smaller angle, "b" = the larger one.
        let i_small = mu0 >= mu;
        let (cos_a, sin_a, e1_a, e2_a, eta_a) = if i_small {
            (mu0, sin_i, e1_i, e2_i, eta_i)
        } else {
            (mu, sin_e, e1_e, e2_e, eta_e)
        };
        let (cos_b, sin_b, e1_b, e2_b) = if i_small {
            (mu, sin_e, e1_e, e2_e)
        } else {
            (mu0, sin_i, e1_i, e2_i)
        };
        let t = rg.tan_tb / (2.0 - e1_b - psi_over_pi * e1_a);
        let mu_a_eff = rg.chi * (cos_a + sin_a * t * (cos_psi * e2_b + sin2_half_psi * e2_a));
        let mu_b_eff = rg.chi * (cos_b + sin_b * t * (e2_b - sin2_half_psi * e2_a));
        let (mu0e, mue) = if i_small {
            (mu_a_eff, mu_b_eff)
        } else {
            (mu_b_eff, mu_a_eff)
        };

        let s = mue * mu0 * rg.chi / (eta_e * eta_i * (1.0 - f + f * rg.chi * cos_a / eta_a));
        self.k * mu0e / (mu0e + mue) * (self.pb + self.h_product(mu0e, mue)) * s
    }
}

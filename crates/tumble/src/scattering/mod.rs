//! Scattering laws: the bidirectional reflectance `r(mu0, mu, alpha)` of a surface element.
//!
//! Local geometry of a facet: `mu0 = cos i` (towards the Sun), `mu = cos e` (towards the
//! observer) and the phase angle `alpha`, the same for every facet of a distant body at one time.
//! All reflectances here are the bidirectional reflectance `r` in 1/sr (Hapke's definition:
//! radiance over the collimated irradiance on a plane normal to the beam), so
//! `RADF = I/F = pi r` and `BRDF = r / mu0`. A renderer sums `area * mu * r` over lit and visible
//! facets; for a unit sphere `p(alpha) = (1/pi) Int (pi r) mu dA` is the geometric albedo at
//! `alpha = 0` (see [`disk_integrated_phase_function`]).
//!
//! # Laws
//!
//! * [`ScatteringLaw::Lambert`]: `r = A mu0 / pi` (BRDF `A/pi`); a sphere has `p(0) = 2A/3` and
//!   `p(alpha)/p(0) = (sin alpha + (pi - alpha) cos alpha)/pi`.
//! * [`ScatteringLaw::LommelSeeliger`]: `r = (w / 4 pi) mu0 / (mu0 + mu)`; a sphere has
//!   `p(0) = w/8` and `p(alpha)/p(0) = 1 - sin(alpha/2) tan(alpha/2) ln cot(alpha/4)` (derived in
//!   the tests' comments).
//! * [`ScatteringLaw::Hapke`]: Hapke (1981) isotropic multiple scattering with a one-term (or
//!   optional two-term) Henyey-Greenstein single-particle phase function, the Hapke (1986)
//!   shadow-hiding opposition effect and the Hapke (1984) macroscopic roughness correction
//!   (Hapke 2012, *Theory of Reflectance and Emittance Spectroscopy*, eqs. 12.45-12.54):
//!
//!   `r = w/(4 pi) * mu0e/(mu0e + mue) * [(1 + B(alpha)) P(alpha) - 1 + H(mu0e) H(mue)] * S`
//!
//!   - `P(alpha) = (1 - g^2)/(1 + 2 g cos alpha + g^2)^1.5`, **g < 0 is backscattering**;
//!     two-term: see [`TwoTermHg`].
//!   - `B(alpha) = B0 / (1 + tan(alpha/2)/h)`; `h = 0` means no surge (as in USGS ISIS).
//!   - `H(x) = (1 + 2x)/(1 + 2x sqrt(1-w))` ([`HFunction::Hapke1981`], default) or
//!     `H(x) = 1/(1 - w x [r0 + (1 - 2 r0 x)/2 ln((1+x)/x)])`, `r0 = (1-sqrt(1-w))/(1+sqrt(1-w))`
//!     ([`HFunction::Hapke2002`]).
//!   - Roughness with `tb = theta_bar`: `chi = 1/sqrt(1 + pi tan^2 tb)`,
//!     `E1(x) = exp(-(2/pi) cot tb cot x)`, `E2(x) = exp(-(1/pi) cot^2 tb cot^2 x)`,
//!     `f(psi) = exp(-2 tan(psi/2))`, `eta(x) = chi [cos x + sin x tan tb E2(x)/(2 - E1(x))]`.
//!     For `i <= e`: `D = 2 - E1(e) - (psi/pi) E1(i)`,
//!     `mu0e = chi [cos i + sin i tan tb (cos psi E2(e) + sin^2(psi/2) E2(i))/D]`,
//!     `mue = chi [cos e + sin e tan tb (E2(e) - sin^2(psi/2) E2(i))/D]`,
//!     `S = (mue/eta(e)) (mu0/eta(i)) chi / (1 - f + f chi mu0/eta(i))`; for `i >= e` exchange
//!     the roles of `i` and `e` (and of `mu0e`, `mue`); the f-term then uses `mu/eta(e)`.
//!     Without roughness (`theta_bar = 0`) `S = 1`, `mu0e = mu0`, `mue = mu`.
//!   - `psi` is the azimuth between the tangent-plane projections of the Sun and observer
//!     directions, from `cos alpha = mu0 mu + sin i sin e cos psi` (clamped into `[-1, 1]`):
//!     `psi = 0` is the backscatter side. At `i = 0` or `e = 0` it does not matter.
//!
//! Reciprocity: for all three laws `r(mu0, mu)/mu0` (the BRDF) is symmetric under
//! `mu0 <-> mu` (Lambert trivially, Hapke also with roughness); `r` itself is not.
//!
//! # Presets (Helfenstein & Veverka 1989, *Asteroids II*, 557-593)
//!
//! [`HapkeParams::c_type`] (the paper's default, "average C-type asteroid") and
//! [`HapkeParams::s_type`]; see their docs for what is and is not verified. All fields are public
//! so presets can be overridden.
//!
//! # Cost
//!
//! [`ScatteringLaw::at_phase`] precomputes everything that depends on the phase angle only
//! (`P`, `B`, the roughness constants), so [`PhaseLaw::reflectance`] pays per facet only for the
//! facet-dependent parts: none for Lambert, one division for Lommel-Seeliger and smooth Hapke
//! 1981, and for rough Hapke four `exp` for `E1`, `E2`, one `exp` for `f(psi)`, one `acos` and
//! three square roots.
//!
//! # Example
//!
//! ```
//! use tumble::scattering::{HapkeParams, ScatteringLaw, disk_integrated_phase_function};
//!
//! let law = ScatteringLaw::Hapke(HapkeParams::c_type());
//! law.validate().unwrap();
//! let at_20deg = law.at_phase(20f64.to_radians());
//! // i = 30 deg, e = 10 deg: a lit and visible facet.
//! let r = at_20deg.reflectance(30f64.to_radians().cos(), 10f64.to_radians().cos());
//! assert!(r > 0.0 && r < 0.05);
//! // The geometric albedo of a C-type sphere is about 0.049.
//! let p0 = disk_integrated_phase_function(&law, 0.0);
//! assert!((p0 - 0.049).abs() < 0.001);
//! ```

mod hapke;
mod quadrature;

use std::f64::consts::{FRAC_PI_2, PI};

use serde::{Deserialize, Serialize};

pub use quadrature::{disk_integrated_phase_function, disk_integrated_phase_function_with_nodes};

/// Errors of scattering-law parameters; each names the offending parameter.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ScatteringError {
    /// A parameter is NaN or infinite.
    #[error("scattering parameter `{name}` must be a finite number, got {value}")]
    NotFinite {
        /// Parameter name, as the struct field (e.g. `theta_bar_rad`, `two_term.b`).
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A parameter is finite but outside its allowed range.
    #[error("scattering parameter `{name}` = {value} is out of range: must be {range}")]
    OutOfRange {
        /// Parameter name, as the struct field.
        name: &'static str,
        /// The value given.
        value: f64,
        /// The allowed range, in words.
        range: &'static str,
    },
}

/// Approximation of Chandrasekhar's H function used by the Hapke law.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum HFunction {
    /// Hapke (1981): `H(x) = (1 + 2x)/(1 + 2x sqrt(1-w))`, error below about 4 % (the form of
    /// USGS ISIS and of most asteroid fits, so the default).
    #[default]
    Hapke1981,
    /// Hapke (2002): `H(x) = 1/(1 - w x [r0 + (1 - 2 r0 x)/2 ln((1+x)/x)])`, error below 1 %.
    Hapke2002,
}

/// Two-term Henyey-Greenstein phase function in Hapke's (2012, eq. 6.7) form:
///
/// `P(alpha) = (1+c)/2 (1-b^2)/(1 - 2b cos alpha + b^2)^1.5 + (1-c)/2 (1-b^2)/(1 + 2b cos alpha + b^2)^1.5`
///
/// with `0 <= b < 1` the lobe width and `-1 <= c <= 1` the partition: the first lobe peaks at
/// `alpha = 0`, so **c > 0 is backscattering**. `c = 1` is the one-term function with `g = -b`.
///
/// USGS ISIS `HapkeHen` writes `(1 - Hg2) HG(Hg1) + Hg2 HG(-Hg1)` with
/// `HG(x) = (1-x^2)/(1 + 2x cos alpha + x^2)^1.5`; [`TwoTermHg::from_isis`] converts.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TwoTermHg {
    /// Lobe width, `0 <= b < 1`.
    pub b: f64,
    /// Backscatter partition, `-1 <= c <= 1` (`c > 0`: backscattering).
    pub c: f64,
}

impl TwoTermHg {
    /// From ISIS `HapkeHen` parameters (`Hg1` in (-1, 1), `Hg2` in [0, 1]): `b = |Hg1|`, and
    /// `c = 2 Hg2 - 1` when `Hg1 >= 0` (the `Hg2` lobe is then the backscatter one), else
    /// `c = 1 - 2 Hg2`.
    pub fn from_isis(hg1: f64, hg2: f64) -> Self {
        if hg1 >= 0.0 {
            Self {
                b: hg1,
                c: 2.0 * hg2 - 1.0,
            }
        } else {
            Self {
                b: -hg1,
                c: 1.0 - 2.0 * hg2,
            }
        }
    }

    /// `P(alpha)` from `cos alpha`.
    pub fn phase_function(&self, cos_alpha: f64) -> f64 {
        let b2 = self.b * self.b;
        let back = (1.0 - b2) / (1.0 - 2.0 * self.b * cos_alpha + b2).powf(1.5);
        let fwd = (1.0 - b2) / (1.0 + 2.0 * self.b * cos_alpha + b2).powf(1.5);
        0.5 * (1.0 + self.c) * back + 0.5 * (1.0 - self.c) * fwd
    }
}

/// Parameters of the Hapke law (see the module docs for the formulas).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HapkeParams {
    /// Single-scattering albedo, `0 < w <= 1`.
    pub w: f64,
    /// One-term Henyey-Greenstein asymmetry, `|g| < 1`, **g < 0 backscattering** (asteroids).
    /// Ignored (but still validated) when [`HapkeParams::two_term`] is set.
    pub g: f64,
    /// Optional two-term Henyey-Greenstein function; replaces `g` when `Some`.
    #[serde(default)]
    pub two_term: Option<TwoTermHg>,
    /// Width of the shadow-hiding opposition surge, `h >= 0` (`h = 0`: no surge).
    pub h: f64,
    /// Amplitude of the shadow-hiding opposition surge, `B0 >= 0` (values above 1 are normal for
    /// fitted asteroid parameters and are not clamped).
    pub b0: f64,
    /// Mean slope angle of the macroscopic roughness in radians, `0 <= theta_bar < pi/2`.
    pub theta_bar_rad: f64,
    /// H-function approximation.
    #[serde(default)]
    pub h_function: HFunction,
}

impl HapkeParams {
    /// The average C-type asteroid of Helfenstein & Veverka (1989, *Asteroids II*, 557-593), the
    /// paper's default: `w = 0.037, g = -0.47, h = 0.025, B0 = 1.03, theta_bar = 20 deg`.
    ///
    /// Provenance: the commonly quoted set; **not verified against the printed table** (neither
    /// the chapter nor a secondary table quoting it could be reached). No source contradicting
    /// any value was found. It is consistent with C types: geometric albedo `p_V = 0.049` and a
    /// 10-30 deg phase slope of 0.041 mag/deg (checked in the tests). Cite as "as commonly
    /// quoted".
    pub fn c_type() -> Self {
        Self {
            w: 0.037,
            g: -0.47,
            two_term: None,
            h: 0.025,
            b0: 1.03,
            theta_bar_rad: 20f64.to_radians(),
            h_function: HFunction::Hapke1981,
        }
    }

    /// The average S-type asteroid attributed to Helfenstein & Veverka (1989):
    /// `w = 0.23, g = -0.35, h = 0.02, B0 = 1.32, theta_bar = 20 deg`.
    ///
    /// Provenance: an **unverified reconstruction**. Indirect support only: Helfenstein et al.
    /// (1996, Icarus 120, 48, abstract) give Ida w = 0.22, h = 0.020, B0 = 1.5, g = -0.33,
    /// theta_bar = 18 deg and say Ida is closer to the "average S asteroid" of H&V 1989 than
    /// Gaspra is (w = 0.36, h = 0.06, B0 = 1.63, g = -0.18, theta_bar = 29 deg); a public SHAPE
    /// wrapper defaults to (B0, g, h, theta_bar) = (1.32, -0.35, 0.02, 20 deg) without citation.
    /// An alternative set sometimes remembered (h = 0.08, B0 = 1.6, g = -0.27) could not be
    /// confirmed either. Check against the book before publishing results that depend on it.
    pub fn s_type() -> Self {
        Self {
            w: 0.23,
            g: -0.35,
            two_term: None,
            h: 0.02,
            b0: 1.32,
            theta_bar_rad: 20f64.to_radians(),
            h_function: HFunction::Hapke1981,
        }
    }

    /// Checks every parameter's range; the error names the first bad one.
    pub fn validate(&self) -> Result<(), ScatteringError> {
        check("w", self.w, |v| v > 0.0 && v <= 1.0, "in (0, 1]")?;
        check("g", self.g, |v| v.abs() < 1.0, "in (-1, 1)")?;
        if let Some(tt) = &self.two_term {
            check("two_term.b", tt.b, |v| (0.0..1.0).contains(&v), "in [0, 1)")?;
            check(
                "two_term.c",
                tt.c,
                |v| (-1.0..=1.0).contains(&v),
                "in [-1, 1]",
            )?;
        }
        check("h", self.h, |v| v >= 0.0, ">= 0")?;
        check("b0", self.b0, |v| v >= 0.0, ">= 0")?;
        check(
            "theta_bar_rad",
            self.theta_bar_rad,
            |v| (0.0..FRAC_PI_2).contains(&v),
            "in [0, pi/2) rad",
        )?;
        Ok(())
    }

    /// The single-particle phase function `P(alpha)` from `cos alpha`.
    pub fn phase_function(&self, cos_alpha: f64) -> f64 {
        match &self.two_term {
            Some(tt) => tt.phase_function(cos_alpha),
            None => {
                let g = self.g;
                (1.0 - g * g) / (1.0 + 2.0 * g * cos_alpha + g * g).powf(1.5)
            }
        }
    }

    /// The shadow-hiding opposition term `B(alpha) = B0/(1 + tan(alpha/2)/h)`, 0 when `h = 0`.
    pub fn opposition_surge(&self, alpha_rad: f64) -> f64 {
        if self.h > 0.0 {
            self.b0 / (1.0 + (0.5 * alpha_rad).tan() / self.h)
        } else {
            0.0
        }
    }
}

fn check(
    name: &'static str,
    value: f64,
    ok: impl Fn(f64) -> bool,
    range: &'static str,
) -> Result<(), ScatteringError> {
    if !value.is_finite() {
        Err(ScatteringError::NotFinite { name, value })
    } else if !ok(value) {
        Err(ScatteringError::OutOfRange { name, value, range })
    } else {
        Ok(())
    }
}

/// A scattering law with its parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum ScatteringLaw {
    /// Lambert: `r = albedo mu0 / pi`, `albedo` in [0, 1] (the hemispherical albedo).
    Lambert {
        /// Lambert albedo, in [0, 1].
        albedo: f64,
    },
    /// Lommel-Seeliger: `r = (w / 4 pi) mu0/(mu0 + mu)`, `w` in (0, 1].
    LommelSeeliger {
        /// Single-scattering albedo, in (0, 1].
        w: f64,
    },
    /// Hapke (1981 + 1984 roughness + 1986 shadow-hiding opposition effect).
    Hapke(HapkeParams),
}

impl ScatteringLaw {
    /// Checks the parameters; the error names the first bad one.
    pub fn validate(&self) -> Result<(), ScatteringError> {
        match self {
            Self::Lambert { albedo } => {
                check("albedo", *albedo, |v| (0.0..=1.0).contains(&v), "in [0, 1]")
            }
            Self::LommelSeeliger { w } => check("w", *w, |v| v > 0.0 && v <= 1.0, "in (0, 1]"),
            Self::Hapke(p) => p.validate(),
        }
    }

    /// Everything that depends only on the phase angle, precomputed once per time.
    ///
    /// `alpha_rad` is taken as `|alpha_rad|` clamped to `[0, pi]`. The law should have passed
    /// [`ScatteringLaw::validate`]; invalid parameters give meaningless (but never panicking)
    /// values.
    pub fn at_phase(&self, alpha_rad: f64) -> PhaseLaw {
        let alpha_rad = alpha_rad.abs().min(PI);
        let kind = match self {
            Self::Lambert { albedo } => Kind::Lambert { k: albedo / PI },
            Self::LommelSeeliger { w } => Kind::LommelSeeliger { k: w / (4.0 * PI) },
            Self::Hapke(p) => hapke::precompute(p, alpha_rad),
        };
        PhaseLaw { alpha_rad, kind }
    }
}

/// A scattering law at one phase angle (from [`ScatteringLaw::at_phase`]).
#[derive(Debug, Clone, PartialEq)]
pub struct PhaseLaw {
    alpha_rad: f64,
    kind: Kind,
}

#[derive(Debug, Clone, PartialEq)]
enum Kind {
    Lambert { k: f64 },
    LommelSeeliger { k: f64 },
    HapkeSmooth1981(hapke::Smooth1981),
    Hapke(Box<hapke::General>),
}

impl PhaseLaw {
    /// The phase angle this was built for, in radians in `[0, pi]`.
    pub fn alpha_rad(&self) -> f64 {
        self.alpha_rad
    }

    /// Bidirectional reflectance `r` in 1/sr for `mu0 = cos i > 0`, `mu = cos e > 0` (callers
    /// skip unlit or invisible facets; `0` is returned when `mu0 <= 0` or `mu <= 0`). Cosines
    /// above 1 (rounding) are treated as 1.
    #[inline]
    pub fn reflectance(&self, mu0: f64, mu: f64) -> f64 {
        match &self.kind {
            Kind::Lambert { k } => {
                if mu > 0.0 {
                    k * mu0.max(0.0)
                } else {
                    0.0
                }
            }
            Kind::LommelSeeliger { k } => {
                if mu0 > 0.0 && mu > 0.0 {
                    k * mu0 / (mu0 + mu)
                } else {
                    0.0
                }
            }
            Kind::HapkeSmooth1981(s) => s.reflectance(mu0, mu),
            Kind::Hapke(general) => general.reflectance(mu0, mu),
        }
    }
}

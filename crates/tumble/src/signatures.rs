//! Periodicity signatures: naming spectral peaks as combinations of the component frequencies, and
//! which combinations a triaxial ellipsoid can never show.
//!
//! # Combinations and the two conventions
//!
//! With the L-convention base frequencies `f_phi_L = 1/P_phi_L` and `f_psi = 1/P_psi` (the same
//! in both conventions, eq 9) a signature is
//!
//! `f = n_L f_phi_L + m_L f_psi`.
//!
//! Eq (10), `f_phi_S = f_phi_L + f_psi`, turns it into the S-convention form
//! `f = n_S f_phi_S + m_S f_psi` with `n_S = n_L` and `m_S = m_L - n_L`. The paper's Table 2 labels
//! (L-convention `(n_L, m_L)`): A (1, 0) = 1/P_phi_L, B (2, 0), C (0, 2) = 2/P_psi,
//! D (1, 1) = 1/P_phi_S, E (2, 2) = 2/P_phi_S, F (1, 2) = 1/P_phi_S + 1/P_psi.
//!
//! **Folding.** A power spectrum of a real signal is even in f, so `(n, m)` and `(-n, -m)` are the
//! same peak. Candidates are enumerated over `|n_L| <= max_n`, `|m_L| <= max_m` and stored with
//! the sign that makes `f >= 0` (at `f = 0` exactly: `n > 0`, or `n = 0, m > 0`). So a low
//! frequency such as `3 f_psi - f_phi_L` is named `-1/P_phi_L + 3/P_psi`.
//!
//! # Identification rule
//!
//! For each peak at `f`, the candidates are the combinations with misfit `d = |f_c - f| <=
//! tolerance_cpd` (normally half the resolution `1/T`: two lines closer than `1/T` are one peak).
//! None: [`Identification::Unexplained`]. Otherwise, with `d0` the smallest misfit, every candidate
//! with `d <= ambiguity_ratio * max(d0, tolerance_cpd * MISFIT_FLOOR_FRACTION)` competes. The floor
//! is there because a refined peak frequency is not exact (and a line blended with another within
//! the resolution is shifted): a peak that happens to land exactly on one combination says nothing
//! against a second one a hair away. One competitor: [`Identification::Named`]; more:
//! [`Identification::Ambiguous`], never a silent choice.
//!
//! The competitors of an ambiguous peak are listed by preference ("simplest" first):
//! 1. smaller order `min(|n_L| + |m_L|, |n_S| + |m_S|)`: no convention is privileged, so
//!    1/P_phi_S (D, order 1 in S) is as simple as 1/P_phi_L (A, order 1 in L);
//! 2. then smaller order summed over both conventions;
//! 3. then a Table-2 label first, but only if its misfit is no worse;
//! 4. then smaller misfit.
//!
//! Harmonics of 1/P_psi (`n = 0`) are ordinary candidates.
//!
//! # Symmetry selection rule of a triaxial ellipsoid
//!
//! **Claim.** For a centrally symmetric body with the three mirror symmetries of a triaxial
//! ellipsoid, observed in any fixed geometry with any scattering law that depends only on the
//! local cosines and the phase angle, the lightcurve of a LAM contains only `m_L` even, and that of
//! a SAM only `m_S = m_L - n_L` even, i.e. `n_L + m_L` even. Hence D (1, 1) can never appear in a
//! LAM, and A (1, 0) and F (1, 2) never in a SAM; B, C and E are allowed in both (see
//! [`ellipsoid_forbids`]). This matches the paper's Table 2 (no D among the LAMs, no A or F among
//! the SAMs).
//!
//! **Proof.** Take the convention whose psi circulates (L for LAM, S for SAM) and write
//! `R = Rz(phi) Rx(theta) Rz(psi) P^-1` (P the permutation of that convention, identity for S).
//! The body-frame directions to the observer and the Sun are
//! `P Rz(-psi) Rx(-theta) Rz(-phi) {o, s}`, so the brightness is `B(t) = G(phi, theta, psi)` with
//! G 2 pi-periodic in phi and psi. A half-turn about the convention's z axis (the circulating axis)
//! maps the ellipsoid onto itself, facet onto facet, so `G(phi, theta, psi + pi) = G(phi, theta,
//! psi)`. Expanding `G = sum_{n,m} g_nm(theta) e^{i(n phi + m psi)}`, only even m survive.
//! Now the motion: over half a period of sn (`tau -> tau + 2K`, i.e. `t -> t + P_psi/2`),
//! `sn, cn -> -sn, -cn` and `dn -> dn`. In LAM, `psi_L = atan2(M_i, M_s)` with `(M_i, M_s)`
//! proportional to `(sn, cn)` flips sign, so `psi_L(t + P_psi/2) = psi_L(t) + pi` (continuous and
//! adding to 2 pi over a full period), while `cos theta_L ~ dn` and `phidot_L` (a function of
//! `W_i^2, W_s^2`) repeat. In SAM the same holds for `psi_S = atan2(M_l, M_i) ~ (cn, sn)`,
//! `cos theta_S ~ dn`, `phidot_S(W_l^2, W_i^2)`. So `phi = 2 pi f_phi t + p(t)`,
//! `psi = 2 pi f_psi t + q(t)` and `theta(t)` with p, q, theta periodic in `P_psi/2`, and every
//! term `g_nm(theta) e^{i(n p + m q)}` has frequencies `2 k f_psi`. The lightcurve's frequencies are
//! therefore `n f_phi + (m + 2k) f_psi` with m even: the psi coefficient is even **in that
//! convention**. Magnitudes are a pointwise function of B, so they obey the same rule. QED.
//! The rule needs only the half-turn about the circulating axis; the mirror symmetries relate a
//! lightcurve to that of the time-reversed motion and forbid nothing more in a general geometry.
//!
//! **Principal-axis limit.** At `x = 0` the body spins about one principal axis at the constant
//! rate `M/I` with `R(t) = Rz(2 pi f_rot t) R0`; the half-turn about that axis gives
//! `B(t + 1/(2 f_rot)) = B(t)`, so only even harmonics of `f_rot` appear.
//!
//! Numerical check (`tests/signatures_symmetry.rs`): ideal Hapke C-type and Lambert lightcurves of
//! the four Table-1 states (60 d at 5 min, 2 deg phase, four geometries from pole-on to
//! equator-on), FFT with a sin^4 window. The power at every forbidden combination
//! (`|n|, |m| <= 4`) is at most 6e-11 of the strongest peak (test threshold 1e-8), while every
//! allowed Table-2 label exceeds 1e-6; tilting the mesh by 15 deg against the principal axes
//! brings D (LAM) and A (SAM) up to 0.08 and 0.2. Principal-axis rotators: odd harmonics <= 7e-12.
//!
//! # Example
//!
//! ```
//! use tumble::signatures::{identify, BaseFrequencies, Identification, IdentifyOptions, Label};
//! let base = BaseFrequencies::new(1.0 / 0.171, 1.0 / 0.493).unwrap();
//! let opts = IdentifyOptions::for_resolution(1.0 / 60.0);
//! // 2/P_phi_S (E) and 1/P_phi_L (A), slightly off, and a frequency nothing explains.
//! let e = 2.0 * base.f_phi_s_cpd() + 0.002;
//! let a = base.f_phi_l_cpd - 0.001;
//! let ids = identify(&[(e, 3.0), (a, 1.0), (0.9, 0.1)], &base, &opts).unwrap();
//! match &ids[0].identification {
//!     Identification::Named(c) => {
//!         assert_eq!(c.label, Some(Label::E));
//!         assert_eq!(c.description_s, "2/P_phi_S");
//!         assert_eq!(c.description_l, "2/P_phi_L + 2/P_psi");
//!     }
//!     other => panic!("{other:?}"),
//! }
//! assert!(matches!(&ids[1].identification, Identification::Named(c) if c.label == Some(Label::A)));
//! assert_eq!(ids[2].identification, Identification::Unexplained);
//! assert!((ids[1].relative_power - 1.0 / 3.0).abs() < 1e-15);
//! ```

use std::cmp::Ordering;
use std::fmt;

use crate::dynamics::{Mode, Periods};

/// Errors of signature identification.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SignatureError {
    /// A base frequency is not positive and finite.
    #[error("base frequency {name} = {value} c/d must be positive and finite")]
    InvalidBaseFrequency { name: &'static str, value: f64 },
    /// An option is out of range.
    #[error("invalid option {name} = {value}: {reason}")]
    InvalidOption {
        name: &'static str,
        value: f64,
        reason: &'static str,
    },
    /// A peak has a negative or non-finite frequency or power.
    #[error("peak {index} (freq {freq_cpd} c/d, power {power}): {reason}")]
    InvalidPeak {
        index: usize,
        freq_cpd: f64,
        power: f64,
        reason: &'static str,
    },
}

/// Misfits below `MISFIT_FLOOR_FRACTION * tolerance_cpd` count as equal when testing ambiguity.
/// With the default tolerance `1/(2T)` the floor is `1/(8T)`: a refined peak is located to a small
/// fraction of the step, but a neighbouring line within the resolution pulls it by a fraction of
/// `1/T`, so closer agreement than about `1/(8T)` is not evidence for one combination over another.
pub const MISFIT_FLOOR_FRACTION: f64 = 0.25;

/// Largest accepted `max_n`, `max_m`: the candidate list has `(2 max_n + 1)(2 max_m + 1)` entries
/// and beyond this order a combination explains any frequency by accident.
pub(crate) const MAX_ORDER: i32 = 64;

/// The two independent component frequencies, L-convention: `f_phi_S = f_phi_L + f_psi` (eq 10).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct BaseFrequencies {
    pub f_phi_l_cpd: f64,
    pub f_psi_cpd: f64,
}

impl BaseFrequencies {
    /// From the component periods of a state (all positive by construction).
    pub fn from_periods(p: &Periods) -> Self {
        BaseFrequencies {
            f_phi_l_cpd: 1.0 / p.phi_l_days,
            f_psi_cpd: 1.0 / p.psi_days,
        }
    }

    /// Checked: both frequencies positive and finite.
    pub fn new(f_phi_l_cpd: f64, f_psi_cpd: f64) -> Result<Self, SignatureError> {
        let base = BaseFrequencies {
            f_phi_l_cpd,
            f_psi_cpd,
        };
        base.validate()?;
        Ok(base)
    }

    /// `f_phi_S = f_phi_L + f_psi`, c/d.
    pub fn f_phi_s_cpd(&self) -> f64 {
        self.f_phi_l_cpd + self.f_psi_cpd
    }

    fn validate(&self) -> Result<(), SignatureError> {
        for (name, value) in [
            ("f_phi_l_cpd", self.f_phi_l_cpd),
            ("f_psi_cpd", self.f_psi_cpd),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(SignatureError::InvalidBaseFrequency { name, value });
            }
        }
        Ok(())
    }
}

/// Options of [`identify`].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct IdentifyOptions {
    /// Largest misfit `|f_peak - f_combination|` accepted, c/d (normally resolution / 2).
    pub tolerance_cpd: f64,
    /// Candidates have `|n_L| <= max_n` ...
    pub max_n: i32,
    /// ... and `|m_L| <= max_m`.
    pub max_m: i32,
    /// Candidates whose (floored) misfits are within this factor of the best are ambiguous; >= 1.
    pub ambiguity_ratio: f64,
}

impl IdentifyOptions {
    /// Tolerance half the resolution (lines closer than the resolution `1/T` merge into one peak,
    /// so a peak is within `1/(2T)` of the line it stands for), `|n|, |m| <= 4`, ratio 2.
    pub fn for_resolution(resolution_cpd: f64) -> Self {
        IdentifyOptions {
            tolerance_cpd: 0.5 * resolution_cpd,
            max_n: 4,
            max_m: 4,
            ambiguity_ratio: 2.0,
        }
    }

    fn validate(&self) -> Result<(), SignatureError> {
        let bad = |name, value: f64, reason| {
            Err(SignatureError::InvalidOption {
                name,
                value,
                reason,
            })
        };
        if !(self.tolerance_cpd.is_finite() && self.tolerance_cpd > 0.0) {
            return bad(
                "tolerance_cpd",
                self.tolerance_cpd,
                "must be positive and finite",
            );
        }
        for (name, v) in [("max_n", self.max_n), ("max_m", self.max_m)] {
            if !(0..=MAX_ORDER).contains(&v) {
                return bad(name, v as f64, "must be in 0..=MAX_ORDER (64)");
            }
        }
        if self.max_n == 0 && self.max_m == 0 {
            return bad("max_n", 0.0, "max_n and max_m cannot both be 0");
        }
        if !(self.ambiguity_ratio.is_finite() && self.ambiguity_ratio >= 1.0) {
            return bad(
                "ambiguity_ratio",
                self.ambiguity_ratio,
                "must be finite and >= 1",
            );
        }
        Ok(())
    }
}

/// The signatures of the paper's Table 2.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum Label {
    /// 1/P_phi_L, L (1, 0).
    A,
    /// 2/P_phi_L, L (2, 0).
    B,
    /// 2/P_psi, L (0, 2).
    C,
    /// 1/P_phi_S, L (1, 1).
    D,
    /// 2/P_phi_S, L (2, 2).
    E,
    /// 1/P_phi_S + 1/P_psi, L (1, 2).
    F,
}

impl Label {
    /// All labels with their L-convention `(n_L, m_L)`.
    pub const ALL: [(Label, i32, i32); 6] = [
        (Label::A, 1, 0),
        (Label::B, 2, 0),
        (Label::C, 0, 2),
        (Label::D, 1, 1),
        (Label::E, 2, 2),
        (Label::F, 1, 2),
    ];

    /// The label of an L-convention `(n_L, m_L)` with `f >= 0`, if it has one.
    pub fn of(n_l: i32, m_l: i32) -> Option<Label> {
        Label::ALL
            .iter()
            .find(|&&(_, n, m)| (n, m) == (n_l, m_l))
            .map(|&(l, _, _)| l)
    }

    /// L-convention `(n_L, m_L)`.
    pub fn nm_l(self) -> (i32, i32) {
        let &(_, n, m) = Label::ALL.iter().find(|(l, _, _)| *l == self).expect("all");
        (n, m)
    }
}

impl fmt::Display for Label {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self, f)
    }
}

/// A combination `n_L f_phi_L + m_L f_psi = n_S f_phi_S + m_S f_psi`.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Combination {
    pub n_l: i32,
    pub m_l: i32,
    /// `n_S = n_L`.
    pub n_s: i32,
    /// `m_S = m_L - n_L`.
    pub m_s: i32,
    /// `n_L f_phi_L + m_L f_psi`, c/d (not folded: [`combination`] keeps the signs given).
    pub freq_cpd: f64,
    pub label: Option<Label>,
    /// e.g. `"1/P_phi_L + 2/P_psi"`.
    pub description_l: String,
    /// e.g. `"1/P_phi_S + 1/P_psi"`.
    pub description_s: String,
}

impl Combination {
    /// `min(|n_L| + |m_L|, |n_S| + |m_S|)`: the order in the convention where it is simpler.
    pub fn order(&self) -> i32 {
        (self.n_l.abs() + self.m_l.abs()).min(self.n_s.abs() + self.m_s.abs())
    }

    fn total_order(&self) -> i32 {
        self.n_l.abs() + self.m_l.abs() + self.n_s.abs() + self.m_s.abs()
    }
}

/// What a peak is.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Identification {
    Named(Combination),
    /// Two or more combinations explain it about equally well, in order of preference.
    Ambiguous(Vec<Combination>),
    Unexplained,
    /// Flagged by the peak finder as an alias of a stronger peak (a daily alias or a window
    /// sidelobe): that line's leakage through the window, not a line of the body. It is not
    /// named: a combination that happens to fall there (often one an ellipsoid forbids) would
    /// be a false signature. See [`identify_flagged`].
    Alias(crate::spectra::Alias),
}

/// A peak with its identification.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct IdentifiedPeak {
    pub freq_cpd: f64,
    pub power: f64,
    /// Power over the strongest peak of the list (0 if all powers are 0).
    pub relative_power: f64,
    pub identification: Identification,
    /// `|f_peak - f_c|` of the named (or best ambiguous) combination; `None` if unexplained.
    pub misfit_cpd: Option<f64>,
}

/// An identified peak as front ends write it (`tumble identify --json`): the identification
/// flattened into a `kind`-tagged object, the label as its letter, and whether a triaxial
/// ellipsoid in the given mode forbids the named combination (`None` without a mode).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct PeakReport {
    pub freq_cpd: f64,
    pub power: f64,
    pub relative_power: f64,
    pub misfit_cpd: Option<f64>,
    pub identification: IdentificationReport,
}

/// [`Identification`] as written by [`PeakReport`].
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum IdentificationReport {
    Named {
        n_l: i32,
        m_l: i32,
        n_s: i32,
        m_s: i32,
        label: Option<String>,
        signature_l: String,
        signature_s: String,
        forbidden_by_ellipsoid: Option<bool>,
    },
    Ambiguous {
        candidates: Vec<CandidateReport>,
    },
    Unexplained,
    Alias {
        alias_of: f64,
        alias_kind: crate::spectra::AliasKind,
    },
}

/// One candidate of an ambiguous peak.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CandidateReport {
    pub n_l: i32,
    pub m_l: i32,
    pub signature_l: String,
    pub signature_s: String,
}

/// The reports of identified peaks; `mode` decides `forbidden_by_ellipsoid`.
pub fn peak_reports(peaks: &[IdentifiedPeak], mode: Option<Mode>) -> Vec<PeakReport> {
    peaks
        .iter()
        .map(|p| PeakReport {
            freq_cpd: p.freq_cpd,
            power: p.power,
            relative_power: p.relative_power,
            misfit_cpd: p.misfit_cpd,
            identification: match &p.identification {
                Identification::Named(c) => IdentificationReport::Named {
                    n_l: c.n_l,
                    m_l: c.m_l,
                    n_s: c.n_s,
                    m_s: c.m_s,
                    label: c.label.map(|l| l.to_string()),
                    signature_l: c.description_l.clone(),
                    signature_s: c.description_s.clone(),
                    forbidden_by_ellipsoid: mode.map(|m| ellipsoid_forbids(m, c.n_l, c.m_l)),
                },
                Identification::Ambiguous(cs) => IdentificationReport::Ambiguous {
                    candidates: cs
                        .iter()
                        .map(|c| CandidateReport {
                            n_l: c.n_l,
                            m_l: c.m_l,
                            signature_l: c.description_l.clone(),
                            signature_s: c.description_s.clone(),
                        })
                        .collect(),
                },
                Identification::Unexplained => IdentificationReport::Unexplained,
                Identification::Alias(a) => IdentificationReport::Alias {
                    alias_of: a.parent_freq_cpd,
                    alias_kind: a.kind,
                },
            },
        })
        .collect()
}

/// `"n/P_phi_X + m/P_psi"` with zero terms dropped and the sign of m written as the operator.
fn describe(n: i32, m: i32, phi: &str) -> String {
    match (n, m) {
        (0, 0) => "0".to_string(),
        (n, 0) => format!("{n}/{phi}"),
        (0, m) => format!("{m}/P_psi"),
        (n, m) if m > 0 => format!("{n}/{phi} + {m}/P_psi"),
        (n, m) => format!("{n}/{phi} - {}/P_psi", -m),
    }
}

/// The combination `n_L f_phi_L + m_L f_psi` with both conventions' descriptions and its label.
/// The signs are kept as given (no folding); the label is set only for Table 2's `(n_L, m_L)`.
pub fn combination(n_l: i32, m_l: i32, base: &BaseFrequencies) -> Combination {
    let (n_s, m_s) = (n_l, m_l - n_l);
    Combination {
        n_l,
        m_l,
        n_s,
        m_s,
        freq_cpd: n_l as f64 * base.f_phi_l_cpd + m_l as f64 * base.f_psi_cpd,
        label: Label::of(n_l, m_l),
        description_l: describe(n_l, m_l, "P_phi_L"),
        description_s: describe(n_s, m_s, "P_phi_S"),
    }
}

/// True if a triaxial ellipsoid's lightcurve in `mode` can never contain `n_L f_phi_L + m_L f_psi`
/// (see the module docs): LAM forbids odd `m_L`, SAM odd `m_S = m_L - n_L`.
pub fn ellipsoid_forbids(mode: Mode, n_l: i32, m_l: i32) -> bool {
    match mode {
        Mode::Lam => m_l.rem_euclid(2) == 1,
        Mode::Sam => (m_l - n_l).rem_euclid(2) == 1,
    }
}

/// All combinations of the option's range, folded to `f >= 0`, without `(0, 0)`.
pub fn candidates(base: &BaseFrequencies, max_n: i32, max_m: i32) -> Vec<Combination> {
    let mut out = Vec::new();
    for n in -max_n..=max_n {
        for m in -max_m..=max_m {
            let f = n as f64 * base.f_phi_l_cpd + m as f64 * base.f_psi_cpd;
            // The range is symmetric, so (-n, -m) is enumerated too: keep the canonical one.
            let canonical = f > 0.0 || (f == 0.0 && (n > 0 || (n == 0 && m > 0)));
            if canonical {
                out.push(combination(n, m, base));
            }
        }
    }
    out
}

/// Preference among competing candidates (module docs, "Identification rule").
fn preference(a: &(Combination, f64), b: &(Combination, f64)) -> Ordering {
    let (ca, da) = a;
    let (cb, db) = b;
    ca.order()
        .cmp(&cb.order())
        .then(ca.total_order().cmp(&cb.total_order()))
        .then_with(|| match (ca.label.is_some(), cb.label.is_some()) {
            (true, false) if da <= db => Ordering::Less,
            (false, true) if db <= da => Ordering::Greater,
            _ => Ordering::Equal,
        })
        .then(da.total_cmp(db))
}

/// As [`identify`], for peaks that carry the peak finder's alias flags
/// ([`crate::spectra::Peak::alias_of`]): a flagged peak is [`Identification::Alias`], without a
/// misfit; the others are named as [`identify`] names them (their relative powers are over the
/// strongest peak of the whole list).
pub fn identify_flagged(
    peaks: &[(f64, f64, Option<crate::spectra::Alias>)],
    base: &BaseFrequencies,
    opts: &IdentifyOptions,
) -> Result<Vec<IdentifiedPeak>, SignatureError> {
    let plain: Vec<(f64, f64)> = peaks.iter().map(|p| (p.0, p.1)).collect();
    let mut out = identify(&plain, base, opts)?;
    for (o, p) in out.iter_mut().zip(peaks) {
        if let Some(a) = p.2 {
            o.identification = Identification::Alias(a);
            o.misfit_cpd = None;
        }
    }
    Ok(out)
}

/// Name each peak `(freq_cpd, power)` as a combination of the base frequencies (module docs).
/// The output has the peaks' order.
pub fn identify(
    peaks: &[(f64, f64)],
    base: &BaseFrequencies,
    opts: &IdentifyOptions,
) -> Result<Vec<IdentifiedPeak>, SignatureError> {
    base.validate()?;
    opts.validate()?;
    for (index, &(freq_cpd, power)) in peaks.iter().enumerate() {
        let bad = |reason| SignatureError::InvalidPeak {
            index,
            freq_cpd,
            power,
            reason,
        };
        if !(freq_cpd.is_finite() && freq_cpd >= 0.0) {
            return Err(bad("the frequency must be finite and >= 0"));
        }
        if !(power.is_finite() && power >= 0.0) {
            return Err(bad("the power must be finite and >= 0"));
        }
    }
    let cands = candidates(base, opts.max_n, opts.max_m);
    let max_power = peaks.iter().map(|p| p.1).fold(0.0, f64::max);
    let floor_cpd = MISFIT_FLOOR_FRACTION * opts.tolerance_cpd;
    Ok(peaks
        .iter()
        .map(|&(freq_cpd, power)| {
            let within: Vec<(Combination, f64)> = cands
                .iter()
                .map(|c| (c, (c.freq_cpd - freq_cpd).abs()))
                .filter(|&(_, d)| d <= opts.tolerance_cpd)
                .map(|(c, d)| (c.clone(), d))
                .collect();
            let best = within.iter().map(|x| x.1).fold(f64::INFINITY, f64::min);
            let limit = opts.ambiguity_ratio * best.max(floor_cpd);
            let mut competing: Vec<(Combination, f64)> =
                within.into_iter().filter(|x| x.1 <= limit).collect();
            competing.sort_by(preference);
            let (identification, misfit_cpd) = match competing.len() {
                0 => (Identification::Unexplained, None),
                1 => {
                    let (c, d) = competing.pop().expect("one");
                    (Identification::Named(c), Some(d))
                }
                _ => (
                    Identification::Ambiguous(competing.into_iter().map(|x| x.0).collect()),
                    Some(best),
                ),
            };
            IdentifiedPeak {
                freq_cpd,
                power,
                relative_power: if max_power > 0.0 {
                    power / max_power
                } else {
                    0.0
                },
                identification,
                misfit_cpd,
            }
        })
        .collect())
}

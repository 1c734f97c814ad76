//! Recovery rates with their uncertainties, and the SNR at which tumblers are recognised.
//!
//! - A fraction `k/n` is given with its Wilson score interval at 95% (z = 1.96), which keeps its
//!   coverage near 0 and 1 where the normal interval fails (Brown, Cai & DasGupta 2001).
//! - The recognition curve is a logistic regression of "single period rejected" on `log10 SNR`
//!   of the weakest needed line, `p = 1/(1 + exp(-(a + b log10 SNR)))`, fitted by maximum likelihood
//!   (Newton's method on the two parameters). `SNR_q = 10^((logit(q) - a)/b)`; its standard error
//!   comes from the inverse Fisher information by the delta method, reported as a factor on SNR.
//! - [`recognition_curves`] gives, per sampling pattern, that curve on a grid beside the binned
//!   fractions it was fitted to (half-decade bins of `log10 SNR` from 0 to 3), for plotting.

use super::{CaseResult, LatticeMatch, Pattern, Photometry};

/// z of a two-sided 95% interval.
pub(crate) const Z95: f64 = 1.959_963_984_540_054;

/// The SNR above which a tumbler counts as "well measured" for the headline rates.
pub(crate) const HEADLINE_SNR: f64 = 10.0;

/// A fraction with its Wilson 95% interval.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Rate {
    pub k: usize,
    pub n: usize,
    pub fraction: f64,
    pub lo: f64,
    pub hi: f64,
}

impl Rate {
    pub fn new(k: usize, n: usize) -> Rate {
        if n == 0 {
            return Rate {
                k,
                n,
                fraction: f64::NAN,
                lo: 0.0,
                hi: 1.0,
            };
        }
        let (kf, nf) = (k as f64, n as f64);
        let p = kf / nf;
        let z2 = Z95 * Z95;
        let denom = 1.0 + z2 / nf;
        let centre = (p + z2 / (2.0 * nf)) / denom;
        let half = Z95 * (p * (1.0 - p) / nf + z2 / (4.0 * nf * nf)).sqrt() / denom;
        Rate {
            k,
            n,
            fraction: p,
            lo: (centre - half).max(0.0),
            hi: (centre + half).min(1.0),
        }
    }

    fn count<'a>(
        cases: impl Iterator<Item = &'a CaseResult>,
        pred: impl Fn(&CaseResult) -> bool,
    ) -> Rate {
        let (mut k, mut n) = (0, 0);
        for c in cases {
            n += 1;
            if pred(c) {
                k += 1;
            }
        }
        Rate::new(k, n)
    }
}

/// SNR at which a fraction of tumblers is recognised.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SnrCurve {
    /// Logistic intercept and slope in `log10 SNR`.
    pub a: f64,
    pub b: f64,
    pub snr50: f64,
    pub snr90: f64,
    /// One-sigma multiplicative uncertainty of `snr50`, `snr90` (`10^sigma(log10 SNR_q)`).
    pub snr50_factor: f64,
    pub snr90_factor: f64,
    pub n: usize,
}

/// A bin of a recovery-against-variable table.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Bin {
    pub lo: f64,
    pub hi: f64,
    pub recognised: Rate,
    pub lattice: Rate,
    pub reading_first: Rate,
    pub reading_top3: Rate,
}

/// Rates of one group of cases (a pattern and photometry, or all).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct PatternSummary {
    pub pattern: String,
    pub photometry: String,
    pub tumblers: usize,
    pub controls: usize,
    pub errors: usize,
    /// Among tumblers with weakest needed SNR >= HEADLINE_SNR:
    pub strong_tumblers: usize,
    pub single_rejected: Rate,
    pub lattice_from_fit: Rate,
    pub lattice_from_terms: Rate,
    pub reading_first: Rate,
    pub reading_top3: Rate,
    pub reading_listed: Rate,
    /// Among all tumblers:
    pub recognised_all: Rate,
    /// Controls called tumblers.
    pub controls_called_tumblers: Rate,
    pub snr_curve: Option<SnrCurve>,
    /// Rates against the weakest needed SNR.
    pub by_snr: Vec<Bin>,
}

/// The harness summary.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Summary {
    pub cases: usize,
    pub headline_snr: f64,
    pub all: PatternSummary,
    pub by_pattern: Vec<PatternSummary>,
    /// Among tumblers with SNR >= HEADLINE_SNR: against noise, x, aspect and span.
    pub by_noise_mag: Vec<Bin>,
    pub by_x: Vec<Bin>,
    pub by_aspect_deg: Vec<Bin>,
    pub by_span_days: Vec<Bin>,
}

fn bin_of(cases: &[&CaseResult], edges: &[f64], value: impl Fn(&CaseResult) -> f64) -> Vec<Bin> {
    edges
        .windows(2)
        .map(|w| {
            let inside: Vec<&CaseResult> = cases
                .iter()
                .copied()
                .filter(|c| {
                    let v = value(c);
                    v >= w[0] && v < w[1]
                })
                .collect();
            Bin {
                lo: w[0],
                hi: w[1],
                recognised: Rate::count(inside.iter().copied(), |c| c.recognised()),
                lattice: Rate::count(inside.iter().copied(), lattice_ok),
                reading_first: Rate::count(inside.iter().copied(), |c| {
                    c.true_reading_rank == Some(1)
                }),
                reading_top3: Rate::count(inside.iter().copied(), |c| {
                    c.true_reading_rank.is_some_and(|r| r <= 3)
                }),
            }
        })
        .collect()
}

fn lattice_ok(c: &CaseResult) -> bool {
    c.lattice_from_fit != LatticeMatch::None
}

/// Logistic fit of `recognised` on `log10 snr` (module docs); `None` with too few cases or no
/// contrast (all recognised or none).
pub fn snr_curve(cases: &[&CaseResult]) -> Option<SnrCurve> {
    let data: Vec<(f64, bool)> = cases
        .iter()
        .filter(|c| c.weakest_needed_snr > 0.0)
        .map(|c| (c.weakest_needed_snr, c.recognised()))
        .collect();
    logistic_snr_curve(&data)
}

/// The logistic fit of `(snr, recognised)` pairs (module docs).
pub fn logistic_snr_curve(points: &[(f64, bool)]) -> Option<SnrCurve> {
    let data: Vec<(f64, f64)> = points
        .iter()
        .filter(|p| p.0 > 0.0 && p.0.is_finite())
        .map(|&(snr, r)| (snr.log10(), if r { 1.0 } else { 0.0 }))
        .collect();
    let n = data.len();
    let k: f64 = data.iter().map(|d| d.1).sum();
    if n < 10 || k == 0.0 || k == n as f64 {
        return None;
    }
    let (mut a, mut b) = (0.0f64, 1.0f64);
    let mut info = [[0.0f64; 2]; 2];
    for _ in 0..100 {
        let (mut g0, mut g1) = (0.0, 0.0);
        let mut h = [[0.0f64; 2]; 2];
        for &(x, y) in &data {
            let p = 1.0 / (1.0 + (-(a + b * x)).exp());
            let w = p * (1.0 - p);
            g0 += y - p;
            g1 += (y - p) * x;
            h[0][0] += w;
            h[0][1] += w * x;
            h[1][1] += w * x * x;
        }
        h[1][0] = h[0][1];
        info = h;
        let det = h[0][0] * h[1][1] - h[0][1] * h[1][0];
        if !(det.is_finite() && det > 0.0) {
            return None;
        }
        let da = (h[1][1] * g0 - h[0][1] * g1) / det;
        let db = (-h[1][0] * g0 + h[0][0] * g1) / det;
        // Separable data drive the slope to infinity: cap it (a step of 1 in log10 SNR then
        // spans essentially 0 to 1) and stop.
        a += da;
        b += db;
        if b.abs() > 50.0 {
            b = 50.0f64.copysign(b);
            break;
        }
        if da.abs() < 1e-10 && db.abs() < 1e-10 {
            break;
        }
    }
    if b <= 0.0 {
        return None;
    }
    let det = info[0][0] * info[1][1] - info[0][1] * info[1][0];
    let cov = [
        [info[1][1] / det, -info[0][1] / det],
        [-info[1][0] / det, info[0][0] / det],
    ];
    let at = |q: f64| {
        let l = (q / (1.0 - q)).ln();
        let x = (l - a) / b;
        // d x/d a = -1/b, d x/d b = -(l - a)/b^2.
        let (ga, gb) = (-1.0 / b, -(l - a) / (b * b));
        let var = ga * ga * cov[0][0] + 2.0 * ga * gb * cov[0][1] + gb * gb * cov[1][1];
        (10f64.powf(x), 10f64.powf(var.max(0.0).sqrt()))
    };
    let (snr50, f50) = at(0.5);
    let (snr90, f90) = at(0.9);
    Some(SnrCurve {
        a,
        b,
        snr50,
        snr90,
        snr50_factor: f50,
        snr90_factor: f90,
        n,
    })
}

/// Edges of the SNR table (log-spaced).
const SNR_EDGES: [f64; 9] = [0.0, 1.0, 2.0, 3.0, 5.0, 10.0, 20.0, 50.0, f64::INFINITY];

fn group(pattern: &str, photometry: &str, cases: &[&CaseResult]) -> PatternSummary {
    let ok: Vec<&CaseResult> = cases
        .iter()
        .copied()
        .filter(|c| c.error.is_none())
        .collect();
    let tumblers: Vec<&CaseResult> = ok
        .iter()
        .copied()
        .filter(|c| !c.case.is_control())
        .collect();
    let controls: Vec<&CaseResult> = ok.iter().copied().filter(|c| c.case.is_control()).collect();
    let strong: Vec<&CaseResult> = tumblers
        .iter()
        .copied()
        .filter(|c| c.weakest_needed_snr >= HEADLINE_SNR)
        .collect();
    let s = || strong.iter().copied();
    PatternSummary {
        pattern: pattern.into(),
        photometry: photometry.into(),
        tumblers: tumblers.len(),
        controls: controls.len(),
        errors: cases.len() - ok.len(),
        strong_tumblers: strong.len(),
        single_rejected: Rate::count(s(), |c| c.recognised()),
        lattice_from_fit: Rate::count(s(), lattice_ok),
        lattice_from_terms: Rate::count(s(), |c| c.lattice_from_terms != LatticeMatch::None),
        reading_first: Rate::count(s(), |c| c.true_reading_rank == Some(1)),
        reading_top3: Rate::count(s(), |c| c.true_reading_rank.is_some_and(|r| r <= 3)),
        reading_listed: Rate::count(s(), |c| c.true_reading_rank.is_some()),
        recognised_all: Rate::count(tumblers.iter().copied(), |c| c.recognised()),
        controls_called_tumblers: Rate::count(controls.iter().copied(), |c| c.recognised()),
        snr_curve: snr_curve(&tumblers),
        by_snr: bin_of(&tumblers, &SNR_EDGES, |c| c.weakest_needed_snr),
    }
}

/// Summarise a run.
pub fn summarize(results: &[CaseResult]) -> Summary {
    let all: Vec<&CaseResult> = results.iter().collect();
    let mut by_pattern = Vec::new();
    for p in Pattern::ALL {
        for ph in [Photometry::Calibrated, Photometry::Relative] {
            let sel: Vec<&CaseResult> = all
                .iter()
                .copied()
                .filter(|c| c.case.pattern == p && c.case.photometry == ph)
                .collect();
            if !sel.is_empty() {
                by_pattern.push(group(p.name(), ph.name(), &sel));
            }
        }
    }
    let strong: Vec<&CaseResult> = all
        .iter()
        .copied()
        .filter(|c| {
            c.error.is_none() && !c.case.is_control() && c.weakest_needed_snr >= HEADLINE_SNR
        })
        .collect();
    Summary {
        cases: results.len(),
        headline_snr: HEADLINE_SNR,
        all: group("all", "all", &all),
        by_pattern,
        by_noise_mag: bin_of(&strong, &[0.005, 0.01, 0.02, 0.0501], |c| c.case.noise_mag),
        by_x: bin_of(&strong, &[0.0, 0.2, 0.4, 0.6, 0.8, 1.0], |c| c.case.x),
        by_aspect_deg: bin_of(
            &strong,
            &[0.0, 30.0, 60.0, 90.0, 120.0, 150.0, 180.01],
            |c| c.case.aspect_deg,
        ),
        by_span_days: bin_of(&strong, &[0.0, 1.0, 10.0, 50.0, 200.0], |c| {
            c.case.span_days()
        }),
    }
}

/// The recognised fraction of one pattern's tumblers against `log10 SNR` of the weakest needed
/// line: binned, and the logistic fit ([`snr_curve`]) on a grid.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct RecognitionCurve {
    pub pattern: Pattern,
    /// Centres of the half-decade bins that hold cases, and the recognised fraction in each.
    pub binned_log10_snr: Vec<f64>,
    pub binned_fraction: Vec<f64>,
    /// `log10 SNR` from -0.5 to 3.1 in steps of 0.06, and the fitted fraction (`NaN` where no
    /// curve could be fitted).
    pub fit_log10_snr: Vec<f64>,
    pub fit_fraction: Vec<f64>,
}

/// Edges of the half-decade bins of `log10 SNR`.
const LOG10_SNR_BIN_EDGES: [f64; 7] = [0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0];

/// Per sampling pattern with analysed tumblers (in [`Pattern::ALL`] order): the recognised
/// fraction against `log10 SNR`, binned and fitted.
pub fn recognition_curves(results: &[CaseResult]) -> Vec<RecognitionCurve> {
    let mut out = Vec::new();
    for p in Pattern::ALL {
        let sel: Vec<&CaseResult> = results
            .iter()
            .filter(|c| c.case.pattern == p && !c.case.is_control() && c.error.is_none())
            .collect();
        if sel.is_empty() {
            continue;
        }
        let curve = snr_curve(&sel);
        let (mut bx, mut by) = (Vec::new(), Vec::new());
        for w in LOG10_SNR_BIN_EDGES.windows(2) {
            let inside: Vec<&&CaseResult> = sel
                .iter()
                .filter(|c| {
                    let l = c.weakest_needed_snr.max(1e-3).log10();
                    l >= w[0] && l < w[1]
                })
                .collect();
            if !inside.is_empty() {
                bx.push(0.5 * (w[0] + w[1]));
                by.push(
                    inside.iter().filter(|c| c.recognised()).count() as f64 / inside.len() as f64,
                );
            }
        }
        let cx: Vec<f64> = (0..=60).map(|i| -0.5 + 0.06 * i as f64).collect();
        let cy: Vec<f64> = match curve {
            Some(c) => cx
                .iter()
                .map(|&x| 1.0 / (1.0 + (-(c.a + c.b * x)).exp()))
                .collect(),
            None => vec![f64::NAN; cx.len()],
        };
        out.push(RecognitionCurve {
            pattern: p,
            binned_log10_snr: bx,
            binned_fraction: by,
            fit_log10_snr: cx,
            fit_fraction: cy,
        });
    }
    out
}

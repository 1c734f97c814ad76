//! The benchmark series with a known answer, made by the project's own seeded generator.
//!
//! Three sets of one multi-periodic signal, `mag(t) = sum_k a_k cos(2 pi f_k t + p_k)` with the
//! eight terms of [`ANSWER_KEY`] on two base frequencies ([`F1_CPD`], [`F2_CPD`]):
//! - [`BenchmarkSet::Small`]: 5-min cadence, 8 h a night, 30 nights, 30% of the slots dropped,
//!   Gaussian noise of 0.05 mag (about 2000 points over 29.3 d);
//! - [`BenchmarkSet::Large`]: 2-min cadence, 10 h a night, 120 nights, 30% dropped, 0.05 mag
//!   (about 25,000 points over 119.4 d);
//! - [`BenchmarkSet::Ideal`]: 5-min cadence for 30 d without gaps or noise (8640 points).
//!
//! Night `k` starts at `t = k` d. Times are rounded to 1e-8 d, as a CSV with eight decimals
//! holds them. The design (and the answer key) is that of the benchmark series the spectra were
//! first checked on; the draws are this generator's own ([`rand_pcg::Pcg64Mcg`], one seed per
//! set, the slot's keep draw before its noise draw), so the same set gives the same bytes on
//! every machine. The daily-alias near-coincidences the design holds on purpose: `f2` is
//! 0.028 c/d from 2 c/d, so `f2 + 2` sits 0.028 c/d from `2 f2`, `(f1 + f2) - 2` from `f1`, and
//! `2 f1 - 4` 0.056 c/d from `2 f1 - 2 f2`; in `Small` (`1/T` = 0.034 c/d) the first two are
//! unresolved.
//!
//! `cargo run -p tumble --example benchmark_series -- DIR` writes the three as CSV
//! (`t_days,mag,err`).

use rand::{RngExt, SeedableRng};
use rand_distr::StandardNormal;
use rand_pcg::Pcg64Mcg;

use crate::timeseries::TimeSeries;

/// The first base frequency, c/d (P1 = 4.1040 h).
pub const F1_CPD: f64 = 5.848;
/// The second base frequency, c/d (P2 = 11.8343 h).
pub const F2_CPD: f64 = 2.028;

/// One term of the benchmark signal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Term {
    /// Multiple of [`F1_CPD`].
    pub n: i32,
    /// Multiple of [`F2_CPD`].
    pub m: i32,
    /// `n f1 + m f2`, c/d.
    pub freq_cpd: f64,
    /// Semi-amplitude, mag.
    pub amplitude_mag: f64,
    /// Phase at `t = 0`, rad.
    pub phase_rad: f64,
}

/// The eight terms, strongest first.
pub const ANSWER_KEY: [Term; 8] = [
    term(2, 0, 11.696, 0.30, 3.711841),
    term(0, 2, 4.056, 0.20, 0.618666),
    term(1, 0, 5.848, 0.12, 1.448124),
    term(2, -2, 7.640, 0.08, 0.432936),
    term(1, 1, 7.876, 0.05, 3.400396),
    term(2, 2, 15.752, 0.03, 3.516574),
    term(0, 1, 2.028, 0.02, 1.888359),
    term(3, 0, 17.544, 0.01, 0.576318),
];

const fn term(n: i32, m: i32, freq_cpd: f64, amplitude_mag: f64, phase_rad: f64) -> Term {
    Term {
        n,
        m,
        freq_cpd,
        amplitude_mag,
        phase_rad,
    }
}

/// Which benchmark set.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BenchmarkSet {
    /// 30 nights of 8 h at 5 min, 30% dropped, 0.05 mag noise.
    Small,
    /// 120 nights of 10 h at 2 min, 30% dropped, 0.05 mag noise.
    Large,
    /// 30 d continuous at 5 min, no noise.
    Ideal,
}

impl BenchmarkSet {
    /// All three, in order.
    pub const ALL: [BenchmarkSet; 3] = [
        BenchmarkSet::Small,
        BenchmarkSet::Large,
        BenchmarkSet::Ideal,
    ];

    /// The set's name (`small`, `large`, `ideal`).
    pub fn name(self) -> &'static str {
        match self {
            BenchmarkSet::Small => "small",
            BenchmarkSet::Large => "large",
            BenchmarkSet::Ideal => "ideal",
        }
    }

    /// (cadence min, slots a night, nights, drop fraction, noise mag, seed).
    fn design(self) -> (f64, usize, usize, f64, f64, u64) {
        match self {
            BenchmarkSet::Small => (5.0, 96, 30, 0.30, 0.05, 1),
            BenchmarkSet::Large => (2.0, 300, 120, 0.30, 0.05, 2),
            // One "night" of 30 d.
            BenchmarkSet::Ideal => (5.0, 8640, 1, 0.0, 0.0, 3),
        }
    }

    /// The noise, mag (the `err` of every point; 0 for `Ideal`).
    pub fn noise_mag(self) -> f64 {
        self.design().4
    }
}

/// The noise-free signal at `t_days`, mag.
pub fn signal_mag(t_days: f64) -> f64 {
    ANSWER_KEY
        .iter()
        .map(|k| {
            // The phase in turns is reduced before the multiplication by 2 pi, so that 120 days
            // of 17.5 c/d lose no digits.
            let turns = (k.freq_cpd * t_days).fract();
            k.amplitude_mag * (std::f64::consts::TAU * turns + k.phase_rad).cos()
        })
        .sum()
}

/// The set's points: times (d), magnitudes and their errors (mag), in time order.
pub fn points(set: BenchmarkSet) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let (cadence_min, slots, nights, drop, noise, seed) = set.design();
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let (mut t, mut y, mut e) = (Vec::new(), Vec::new(), Vec::new());
    for night in 0..nights {
        for slot in 0..slots {
            let keep = drop == 0.0 || rng.random::<f64>() >= drop;
            let eps = if noise > 0.0 {
                noise * rng.sample::<f64, _>(StandardNormal)
            } else {
                0.0
            };
            if !keep {
                continue;
            }
            let ti = night as f64 + slot as f64 * cadence_min / 1440.0;
            let ti = (ti * 1e8).round() / 1e8;
            t.push(ti);
            y.push(signal_mag(ti) + eps);
            e.push(noise);
        }
    }
    (t, y, e)
}

/// The set as a series (with its errors, except for the noise-free `Ideal`).
pub fn series(set: BenchmarkSet) -> TimeSeries {
    let (t, y, e) = points(set);
    let err = (set.noise_mag() > 0.0).then_some(e);
    TimeSeries::new(t, y, err).expect("the benchmark design makes a valid series")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn key_frequencies_are_the_combinations_of_the_bases() {
        for k in ANSWER_KEY {
            let f = f64::from(k.n) * F1_CPD + f64::from(k.m) * F2_CPD;
            assert!((f - k.freq_cpd).abs() < 1e-12, "{k:?}");
        }
    }

    #[test]
    fn sizes_and_spans_follow_the_design() {
        // Kept slots are binomial: 30 x 96 x 0.7 = 2016 +- 25 (1 sigma); 5 sigma.
        let (t, y, e) = points(BenchmarkSet::Small);
        assert!((t.len() as f64 - 2016.0).abs() < 125.0, "{}", t.len());
        assert!(t.windows(2).all(|w| w[1] > w[0]));
        assert!(t[t.len() - 1] < 29.0 + 96.0 * 5.0 / 1440.0);
        assert!(e.iter().all(|&x| x == 0.05));
        // Residuals about the signal: their sample sigma within 5 standard errors of 0.05.
        let n = t.len() as f64;
        let var = t
            .iter()
            .zip(&y)
            .map(|(&ti, &yi)| (yi - signal_mag(ti)).powi(2))
            .sum::<f64>()
            / n;
        let se = 0.05 / (2.0 * n).sqrt();
        assert!((var.sqrt() - 0.05).abs() < 5.0 * se, "{}", var.sqrt());
        let (t, y, _) = points(BenchmarkSet::Ideal);
        assert_eq!(t.len(), 8640);
        assert!((t[8639] - 8639.0 * 5.0 / 1440.0).abs() < 1e-8);
        assert!(
            (y[0]
                - ANSWER_KEY
                    .iter()
                    .map(|k| k.amplitude_mag * k.phase_rad.cos())
                    .sum::<f64>())
            .abs()
                < 1e-15
        );
    }

    /// FNV-1a over the bits of every time and magnitude.
    fn fnv(t: &[f64], y: &[f64]) -> u64 {
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        for x in t.iter().chain(y) {
            for b in x.to_bits().to_le_bytes() {
                h = (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
            }
        }
        h
    }

    /// The draws are pinned: a change of generator, seed or draw order (or a platform whose
    /// arithmetic differs) changes these, and the benchmark files with them.
    #[test]
    fn the_sets_are_pinned_to_the_bit() {
        let (t, y, _) = points(BenchmarkSet::Small);
        assert_eq!((t.len(), fnv(&t, &y)), (2033, 8203982115900615713));
        let (t, y, _) = points(BenchmarkSet::Large);
        assert_eq!((t.len(), fnv(&t, &y)), (25249, 5979551984968048709));
    }
}

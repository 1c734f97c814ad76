//! Observing runs: what a ground-based campaign keeps of an ideal lightcurve (the paper's
//! Section 3): data only inside nightly windows (or an explicit list of windows, e.g. from an
//! observing log), a random fraction of the remaining points lost, Gaussian noise in magnitude.
//!
//! Every random draw comes from a [`rand_pcg::Pcg64Mcg`] seeded by [`ObservingRun::seed`], in a fixed
//! order (one uniform draw per point inside a window, then one normal draw per kept point), so a
//! seed reproduces the same run on every machine. The normal deviates use `rand_distr`'s
//! ziggurat, whose tables are exact and whose fallback uses `exp`/`ln` from the platform's libm: on
//! the rare fallback path (about 1 draw in 100) results are reproducible to the last bit only on
//! one libm; everywhere they agree to ~1 ulp.
//!
//! ```
//! use tumble::observing::{ObservingRun, Windows};
//! use tumble::timeseries::TimeSeries;
//! let t: Vec<f64> = (0..8640).map(|k| k as f64 * 5.0 / 1440.0).collect();
//! let mag: Vec<f64> = t.iter().map(|t| 0.3 * (2.0 * std::f64::consts::PI * 5.8 * t).cos()).collect();
//! let ideal = TimeSeries::new(t, mag, None).unwrap();
//! let run = ObservingRun { windows: Windows::nightly(8.0, 0.0), drop_fraction: 0.3, noise_mag: 0.05, seed: 1 };
//! let observed = run.apply(&ideal).unwrap();
//! assert!(observed.len() < ideal.len() / 3);
//! assert_eq!(observed.mag_err().unwrap()[0], 0.05);
//! ```

use rand::{RngExt, SeedableRng};
use rand_distr::StandardNormal;
use rand_pcg::Pcg64Mcg;

use crate::timeseries::{TimeSeries, TimeSeriesError};

/// Errors of an observing-run specification.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ObservingError {
    /// A parameter is out of range.
    #[error("invalid observing run: {name} = {value} ({reason})")]
    InvalidParameter {
        name: &'static str,
        value: f64,
        reason: &'static str,
    },
    /// A window of an explicit list is empty, reversed or not finite.
    #[error("observing window {index} [{start_days}, {end_days}] d must have finite start < end")]
    InvalidWindow {
        index: usize,
        start_days: f64,
        end_days: f64,
    },
    /// Nothing of the lightcurve falls inside the windows (or everything was dropped).
    #[error("the observing run keeps no data: {reason}")]
    NothingKept { reason: &'static str },
    /// The resulting series is invalid.
    #[error(transparent)]
    Series(#[from] TimeSeriesError),
}

/// When the telescope observes.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Windows {
    /// Every night (a period of one day) from `night_start_days` (the phase of the night's start
    /// within each day, in days, e.g. 0.0 or 0.8) for `hours_per_night`.
    Nightly {
        hours_per_night: f64,
        night_start_days: f64,
    },
    /// An explicit list of `[start, end)` windows in days (an observing log).
    List(Vec<(f64, f64)>),
    /// Keep everything (an ideal run with only losses and noise).
    Always,
}

impl Windows {
    /// Nightly windows of `hours_per_night` starting at `night_start_days` (mod 1 day).
    pub fn nightly(hours_per_night: f64, night_start_days: f64) -> Windows {
        Windows::Nightly {
            hours_per_night,
            night_start_days,
        }
    }

    fn validate(&self) -> Result<(), ObservingError> {
        match self {
            Windows::Nightly {
                hours_per_night,
                night_start_days,
            } => {
                if !(hours_per_night.is_finite()
                    && *hours_per_night > 0.0
                    && *hours_per_night <= 24.0)
                {
                    return Err(ObservingError::InvalidParameter {
                        name: "hours_per_night",
                        value: *hours_per_night,
                        reason: "must be in (0, 24]",
                    });
                }
                if !night_start_days.is_finite() {
                    return Err(ObservingError::InvalidParameter {
                        name: "night_start_days",
                        value: *night_start_days,
                        reason: "must be finite",
                    });
                }
            }
            Windows::List(list) => {
                for (index, &(start_days, end_days)) in list.iter().enumerate() {
                    if !(start_days.is_finite() && end_days.is_finite() && start_days < end_days) {
                        return Err(ObservingError::InvalidWindow {
                            index,
                            start_days,
                            end_days,
                        });
                    }
                }
            }
            Windows::Always => {}
        }
        Ok(())
    }

    /// Whether time `t_days` is inside a window.
    pub fn contains(&self, t_days: f64) -> bool {
        match self {
            Windows::Nightly {
                hours_per_night,
                night_start_days,
            } => (t_days - night_start_days).rem_euclid(1.0) < hours_per_night / 24.0,
            Windows::List(list) => list.iter().any(|&(a, b)| t_days >= a && t_days < b),
            Windows::Always => true,
        }
    }
}

/// An observing run: windows, random losses and Gaussian noise, reproducible from a seed.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ObservingRun {
    pub windows: Windows,
    /// Fraction of the points inside the windows that is lost at random, in [0, 1).
    pub drop_fraction: f64,
    /// Standard deviation of the Gaussian noise added to each kept magnitude (mag), >= 0; it is
    /// also the `mag_err` of the output.
    pub noise_mag: f64,
    pub seed: u64,
}

impl ObservingRun {
    /// The paper's Section 3 run: 8 h per night, about 30% dropped, 0.05 mag noise.
    pub fn paper_section3(seed: u64) -> ObservingRun {
        ObservingRun {
            windows: Windows::nightly(8.0, 0.0),
            drop_fraction: 0.3,
            noise_mag: 0.05,
            seed,
        }
    }

    fn validate(&self) -> Result<(), ObservingError> {
        self.windows.validate()?;
        if !(self.drop_fraction.is_finite() && (0.0..1.0).contains(&self.drop_fraction)) {
            return Err(ObservingError::InvalidParameter {
                name: "drop_fraction",
                value: self.drop_fraction,
                reason: "must be in [0, 1)",
            });
        }
        if !(self.noise_mag.is_finite() && self.noise_mag >= 0.0) {
            return Err(ObservingError::InvalidParameter {
                name: "noise_mag",
                value: self.noise_mag,
                reason: "must be >= 0",
            });
        }
        Ok(())
    }

    /// Which points of `t_days` the run keeps (windows and random losses), in order. Draws one
    /// uniform number per point inside a window.
    fn keep_mask(&self, t_days: &[f64], rng: &mut Pcg64Mcg) -> Vec<bool> {
        t_days
            .iter()
            .map(|&t| self.windows.contains(t) && rng.random::<f64>() >= self.drop_fraction)
            .collect()
    }

    /// Apply the run to an ideal lightcurve: keep, drop, add noise. The output's `mag_err` is
    /// `noise_mag` (or, for a noiseless run, the input's errors where it has them).
    pub fn apply(&self, ideal: &TimeSeries) -> Result<TimeSeries, ObservingError> {
        self.validate()?;
        let mut rng = Pcg64Mcg::seed_from_u64(self.seed);
        let keep = self.keep_mask(ideal.t_days(), &mut rng);
        if !keep.iter().any(|&k| k) {
            return Err(ObservingError::NothingKept {
                reason: "no point of the lightcurve is inside the windows and survives the losses",
            });
        }
        let mut t = Vec::new();
        let mut mag = Vec::new();
        let mut err = Vec::new();
        for (k, &kept) in keep.iter().enumerate() {
            if !kept {
                continue;
            }
            t.push(ideal.t_days()[k]);
            let noise: f64 = if self.noise_mag > 0.0 {
                self.noise_mag * rng.sample::<f64, _>(StandardNormal)
            } else {
                0.0
            };
            mag.push(ideal.mag()[k] + noise);
            err.push(match (self.noise_mag > 0.0, ideal.mag_err()) {
                (true, _) => self.noise_mag,
                (false, Some(e)) => e[k],
                (false, None) => f64::NAN,
            });
        }
        let err = if err.iter().all(|e| e.is_finite()) {
            Some(err)
        } else {
            None
        };
        Ok(TimeSeries::new(t, mag, err)?)
    }

    /// Apply the run to a model evaluated at the given times (e.g. a renderer): the model is only
    /// evaluated at the kept times.
    pub fn apply_to_model(
        &self,
        t_days: &[f64],
        model_mag: impl Fn(f64) -> f64,
    ) -> Result<TimeSeries, ObservingError> {
        self.validate()?;
        let mut rng = Pcg64Mcg::seed_from_u64(self.seed);
        let keep = self.keep_mask(t_days, &mut rng);
        let t: Vec<f64> = t_days
            .iter()
            .zip(&keep)
            .filter(|(_, k)| **k)
            .map(|(t, _)| *t)
            .collect();
        if t.is_empty() {
            return Err(ObservingError::NothingKept {
                reason: "no time is inside the windows and survives the losses",
            });
        }
        let mag: Vec<f64> = t
            .iter()
            .map(|&tt| {
                let noise: f64 = if self.noise_mag > 0.0 {
                    self.noise_mag * rng.sample::<f64, _>(StandardNormal)
                } else {
                    0.0
                };
                model_mag(tt) + noise
            })
            .collect();
        let err = (self.noise_mag > 0.0).then(|| vec![self.noise_mag; t.len()]);
        Ok(TimeSeries::new(t, mag, err)?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ideal(n: usize, cadence_days: f64) -> TimeSeries {
        let t: Vec<f64> = (0..n).map(|k| k as f64 * cadence_days).collect();
        let mag = t.iter().map(|t| (7.0 * t).sin()).collect();
        TimeSeries::new(t, mag, None).unwrap()
    }

    #[test]
    fn windows_losses_and_noise() {
        let lc = ideal(8640 * 2, 5.0 / 1440.0);
        let run = ObservingRun::paper_section3(7);
        let obs = run.apply(&lc).unwrap();
        // Every kept time is inside a night: t mod 1 < 8 h.
        assert!(obs.t_days().iter().all(|t| t.rem_euclid(1.0) < 8.0 / 24.0));
        // Inside the windows 96 of 288 slots a day; 30% of them lost. Binomial sd of the kept
        // count is sqrt(n p (1-p)) ~ 22 for n = 5760: allow 5 sd.
        let inside = 5760.0;
        let kept = obs.len() as f64;
        assert!(
            (kept - 0.7 * inside).abs() < 5.0 * (inside * 0.3 * 0.7f64).sqrt(),
            "{kept}"
        );
        // Noise: residuals have sd 0.05 within 5 sd of its sampling error (sd/sqrt(2n)).
        let res: Vec<f64> = obs
            .t_days()
            .iter()
            .zip(obs.mag())
            .map(|(t, m)| m - (7.0 * t).sin())
            .collect();
        let sd = (res.iter().map(|r| r * r).sum::<f64>() / res.len() as f64).sqrt();
        assert!((sd - 0.05).abs() < 5.0 * 0.05 / (2.0 * kept).sqrt(), "{sd}");
        assert!(obs.mag_err().unwrap().iter().all(|&e| e == 0.05));
    }

    #[test]
    fn seed_reproduces_and_differs() {
        let lc = ideal(3000, 0.003);
        let run = ObservingRun::paper_section3(42);
        assert_eq!(run.apply(&lc).unwrap(), run.apply(&lc).unwrap());
        let other = ObservingRun {
            seed: 43,
            ..run.clone()
        };
        assert_ne!(run.apply(&lc).unwrap(), other.apply(&lc).unwrap());
        // The model form draws the same numbers in the same order as the series form.
        let from_model = run
            .apply_to_model(lc.t_days(), |t| (7.0 * t).sin())
            .unwrap();
        assert_eq!(from_model, run.apply(&lc).unwrap());
    }

    #[test]
    fn explicit_windows() {
        let lc = ideal(1000, 0.01);
        let run = ObservingRun {
            windows: Windows::List(vec![(1.0, 2.0), (5.5, 6.0)]),
            drop_fraction: 0.0,
            noise_mag: 0.0,
            seed: 0,
        };
        let obs = run.apply(&lc).unwrap();
        assert_eq!(obs.len(), 100 + 50);
        assert!(obs.mag_err().is_none());
    }

    #[test]
    fn bad_runs() {
        let lc = ideal(100, 0.01);
        let bad = |run: ObservingRun| run.apply(&lc).unwrap_err();
        let base = ObservingRun::paper_section3(1);
        assert!(matches!(
            bad(ObservingRun {
                drop_fraction: 1.0,
                ..base.clone()
            }),
            ObservingError::InvalidParameter {
                name: "drop_fraction",
                ..
            }
        ));
        assert!(matches!(
            bad(ObservingRun {
                noise_mag: f64::NAN,
                ..base.clone()
            }),
            ObservingError::InvalidParameter {
                name: "noise_mag",
                ..
            }
        ));
        assert!(matches!(
            bad(ObservingRun {
                windows: Windows::nightly(0.0, 0.0),
                ..base.clone()
            }),
            ObservingError::InvalidParameter {
                name: "hours_per_night",
                ..
            }
        ));
        assert!(matches!(
            bad(ObservingRun {
                windows: Windows::List(vec![(2.0, 1.0)]),
                ..base.clone()
            }),
            ObservingError::InvalidWindow { index: 0, .. }
        ));
        assert!(matches!(
            bad(ObservingRun {
                windows: Windows::List(vec![(50.0, 60.0)]),
                ..base
            }),
            ObservingError::NothingKept { .. }
        ));
    }
}

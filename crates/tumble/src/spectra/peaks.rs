//! Peaks of a spectrum on a uniform grid: local maxima, refined, merged within the resolution,
//! with a signal-to-noise ratio against the local noise and alias flags.
//!
//! Choices, in the order they are applied:
//! 1. **Candidates** are the interior strict local maxima of the sampled power
//!    (`p[k-1] < p[k] >= p[k+1]`; the first point of a plateau). Grid end points are never peaks:
//!    a maximum there is not located.
//! 2. **Refinement**: the parabola through the three samples around the maximum gives the
//!    frequency (within half a step of the grid point) and the power at its vertex. On an oversampled
//!    grid (step `1/(10 T)` or finer) the peak is locally quadratic, so this is accurate to a small
//!    fraction of the step.
//! 3. **Merging**: candidates are taken by decreasing power; one closer than `resolution_cpd`
//!    (normally `1/T`) to a stronger peak already kept is dropped (it is the same unresolved
//!    feature, a noise bump on its flank).
//! 4. **Noise and SNR**: the noise is the median of the sampled power within
//!    `|f - f_peak| <= noise_window_cpd / 2`, excluding the peak's own resolution element
//!    `|f - f_peak| < resolution_cpd`; the median ignores the few other peaks inside the window.
//!    If the window holds no sample (tiny grids) the median of the whole spectrum is used.
//!    `snr = power / noise` is a ratio of **powers** (for amplitudes take the square root).
//!    Peaks with `snr < min_snr` are dropped but still suppress weaker neighbours (step 3).
//! 5. **Aliases**: a peak is flagged as an alias of a stronger, itself unflagged, peak at `f_p` when
//!    it lies within `alias_tolerance_cpd` of `f_p + n` for `n = -2, -1, 1, 2` c/d (daily aliases,
//!    checked first), or of `f_p +- o` for a sidelobe offset `o` of the spectral window (see
//!    [`window_sidelobes`]) when its power is at most [`SIDELOBE_POWER_FACTOR`] times the leakage
//!    `|W(o)|^2 / |W(0)|^2` of the parent's power; a sidelobe within
//!    [`LEAKAGE_MAX_RESOLUTIONS`] resolution elements is the main lobe's own (leakage, not an
//!    alias of the sampling) and is reported as [`AliasKind::Leakage`]. The strongest matching
//!    parent is reported. Aliases are flagged, not
//!    removed: a true weaker term can coincide with an alias, and the user decides.
//! 6. Peaks are returned by decreasing power, at most `max_peaks` of them.
//!
//! False-alarm probabilities need the series; [`annotate_false_alarm`] fills them in for a
//! Lomb-Scargle spectrum.

use super::lomb_scargle::{LombScargleOptions, false_alarm_probability};
use super::{FreqGrid, SpectraError};
use crate::timeseries::TimeSeries;

/// Window sidelobes down to this fraction of the main lobe are used. Leakage of a parent of power
/// `P` through a sidelobe of relative power `r` gives a peak of about `r P`, so with `P` up to ~100
/// times the noise floor, sidelobes of 1 % still make peaks above it: the +-1..+-4 c/d lobes of
/// nightly runs (0.55, 0.035, 0.034, 0.028 for `large`) and the first sidelobe of the main lobe
/// (the sinc^2 sidelobe 0.047 at ~1.43/T, which survives merging because it is beyond 1/T).
pub const SIDELOBE_MIN_REL_POWER: f64 = 0.01;

/// At most this many sidelobe offsets (the strongest) are used for alias flags.
pub(crate) const MAX_SIDELOBES: usize = 16;

/// A peak near a sidelobe offset `o` of a parent of power `P` is flagged only if its power is at
/// most this factor times `r(o) P`, the leakage expected through that sidelobe: interference with
/// noise and other terms can raise an alias by a factor ~2; a true term much stronger than the
/// leakage is not an alias. (Daily aliases +-1, +-2 c/d are flagged without this test.)
pub(crate) const SIDELOBE_POWER_FACTOR: f64 = 3.0;

/// The default noise window spans at least this many resolution elements: enough samples of the
/// local noise outside the peak's own element (2 of them) for a stable median.
pub(crate) const NOISE_WINDOW_MIN_RESOLUTIONS: f64 = 16.0;

/// Options of [`find_peaks`].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PeakOptions {
    /// Peaks closer than this are merged (normally `1/T`), c/d.
    pub resolution_cpd: f64,
    /// Full width of the local noise estimate, c/d (must exceed `2 resolution_cpd`).
    pub noise_window_cpd: f64,
    /// Minimum `power / local noise`.
    pub min_snr: f64,
    /// At most this many peaks are returned.
    pub max_peaks: usize,
    /// Alias matching tolerance, c/d; `None` means `resolution_cpd`.
    pub alias_tolerance_cpd: Option<f64>,
}

impl PeakOptions {
    /// Defaults for a series of span `T`: resolution `1/T`, a noise window of 2 c/d (+-1 c/d, the
    /// daily aliases' distance) or `NOISE_WINDOW_MIN_RESOLUTIONS` = 16.0 resolution elements, whichever
    /// is wider (a run of hours resolves only tens of c/d), `min_snr` 4, 20 peaks, alias tolerance
    /// = resolution.
    pub fn for_span(span_days: f64) -> PeakOptions {
        PeakOptions {
            resolution_cpd: 1.0 / span_days,
            noise_window_cpd: 2f64.max(NOISE_WINDOW_MIN_RESOLUTIONS / span_days),
            min_snr: 4.0,
            max_peaks: 20,
            alias_tolerance_cpd: None,
        }
    }
}

/// How a peak is related to a stronger one.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum AliasKind {
    /// At `parent + cycles_per_day` (+-1, +-2).
    Daily { cycles_per_day: i32 },
    /// At `parent + offset_cpd`, a strong sidelobe of the spectral window away from its main
    /// lobe: an alias made by the sampling pattern.
    WindowSidelobe { offset_cpd: f64 },
    /// At `parent + offset_cpd` with `|offset_cpd|` within `LEAKAGE_MAX_RESOLUTIONS` = 4.0
    /// resolution elements: a sidelobe of the main lobe itself (the sinc^2 lobes of a finite
    /// span, at ~1.43/T and ~2.46/T), leakage of the parent rather than an alias.
    Leakage { offset_cpd: f64 },
}

/// Window sidelobes within this many resolution elements `1/T` of the main lobe are its own
/// sidelobes ([`AliasKind::Leakage`]): the sinc^2 lobes of a span T lie at 1.43, 2.46, 3.47/T
/// with relative powers 0.047, 0.016, 0.008, so the last one used ([`SIDELOBE_MIN_REL_POWER`])
/// is within 3.5/T.
pub(crate) const LEAKAGE_MAX_RESOLUTIONS: f64 = 4.0;

/// The stronger peak a peak is an alias of.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Alias {
    pub parent_freq_cpd: f64,
    pub kind: AliasKind,
}

/// A peak of a spectrum.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Peak {
    /// Refined frequency, c/d.
    pub freq_cpd: f64,
    /// Refined power (vertex of the parabola), in the spectrum's units.
    pub power: f64,
    /// `power / noise`.
    pub snr: f64,
    /// Local noise level (median power), spectrum units.
    pub noise: f64,
    /// Grid index of the sampled maximum.
    pub index: usize,
    /// False-alarm probability, when computed (see [`annotate_false_alarm`]).
    pub false_alarm: Option<f64>,
    pub alias_of: Option<Alias>,
}

fn invalid(name: &'static str, value: f64, reason: &'static str) -> SpectraError {
    SpectraError::InvalidParameter {
        name,
        value,
        reason,
    }
}

fn check_spectrum(grid: &FreqGrid, power: &[f64], what: &'static str) -> Result<(), SpectraError> {
    FreqGrid::new(grid.f0_cpd(), grid.df_cpd(), grid.n())?;
    if power.len() != grid.n() {
        return Err(invalid(
            what,
            power.len() as f64,
            "the number of powers differs from the grid size",
        ));
    }
    if let Some(&bad) = power.iter().find(|p| !p.is_finite()) {
        return Err(invalid(what, bad, "powers must be finite"));
    }
    Ok(())
}

/// Parabolic vertex through `(−1, a), (0, b), (1, c)`: offset in steps (clamped to +-1/2) and value.
fn parabola(a: f64, b: f64, c: f64) -> (f64, f64) {
    let denom = a - 2.0 * b + c;
    if denom >= 0.0 {
        return (0.0, b);
    }
    let delta = (0.5 * (a - c) / denom).clamp(-0.5, 0.5);
    (delta, b - 0.25 * (a - c) * delta)
}

/// Refined interior local maxima `(freq_cpd, power, index)`.
fn local_maxima(grid: &FreqGrid, power: &[f64]) -> Vec<(f64, f64, usize)> {
    let mut out = Vec::new();
    for k in 1..power.len().saturating_sub(1) {
        if power[k - 1] < power[k] && power[k] >= power[k + 1] {
            let (delta, p) = parabola(power[k - 1], power[k], power[k + 1]);
            out.push((grid.freq_cpd(k) + delta * grid.df_cpd(), p, k));
        }
    }
    out
}

/// Strong sidelobes of a spectral window `|W|^2` given on a grid starting at 0 c/d: offsets (c/d,
/// positive) and powers relative to `W(0)`, strongest first. The main lobe ends at the first local
/// minimum; sidelobes are the refined local maxima beyond it with relative power at least
/// [`SIDELOBE_MIN_REL_POWER`], at most `MAX_SIDELOBES` (16) of them.
pub fn window_sidelobes(
    grid: &FreqGrid,
    window_power: &[f64],
) -> Result<Vec<(f64, f64)>, SpectraError> {
    check_spectrum(grid, window_power, "window power")?;
    if grid.f0_cpd().abs() > 0.5 * grid.df_cpd() {
        return Err(invalid(
            "window grid start (c/d)",
            grid.f0_cpd(),
            "the window must be given on a grid starting at 0",
        ));
    }
    let w0 = window_power[0];
    if w0 <= 0.0 {
        return Err(invalid("window power at 0", w0, "must be positive"));
    }
    let first_min = (1..window_power.len()).find(|&k| {
        window_power[k] <= window_power[k - 1]
            && (k + 1 == window_power.len() || window_power[k] <= window_power[k + 1])
    });
    let Some(first_min) = first_min else {
        return Ok(Vec::new());
    };
    let mut lobes: Vec<(f64, f64)> = local_maxima(grid, window_power)
        .into_iter()
        .filter(|&(_, p, k)| k > first_min && p >= SIDELOBE_MIN_REL_POWER * w0)
        .map(|(f, p, _)| (f, p / w0))
        .collect();
    lobes.sort_by(|a, b| b.1.total_cmp(&a.1));
    lobes.truncate(MAX_SIDELOBES);
    Ok(lobes)
}

fn median(v: &mut [f64]) -> f64 {
    let n = v.len();
    let mid = n / 2;
    let (_, &mut upper, _) = v.select_nth_unstable_by(mid, f64::total_cmp);
    if n % 2 == 1 {
        upper
    } else {
        let lower = v[..mid].iter().copied().fold(f64::NEG_INFINITY, f64::max);
        0.5 * (lower + upper)
    }
}

/// The peaks of `power` on `grid` (see the module docs for the procedure).
///
/// `window_power` is `|W|^2` of the spectral window on a grid starting at 0, used to flag sidelobe
/// aliases. Errors: a power vector whose length differs from the grid, non-finite powers, or
/// options out of range.
pub fn find_peaks(
    grid: &FreqGrid,
    power: &[f64],
    window_power: Option<(&FreqGrid, &[f64])>,
    opts: &PeakOptions,
) -> Result<Vec<Peak>, SpectraError> {
    find_peaks_with_noise(grid, power, power, window_power, opts)
}

/// As [`find_peaks`], with the local noise (and so the SNR) measured on `noise_power`, on the
/// same grid, instead of on `power`. For CLEAN: the restored spectrum holds the clean lines on
/// the residual, and once the components have taken the lines and their aliases out, the median
/// of the restored spectrum near a line is the beams of its neighbours' components rather than
/// the noise, so its SNRs run to 1e5 whatever the noise; the residual spectrum
/// ([`super::CleanResult::residual_power`]) is what is left of the noise.
pub fn find_peaks_with_noise(
    grid: &FreqGrid,
    power: &[f64],
    noise_power: &[f64],
    window_power: Option<(&FreqGrid, &[f64])>,
    opts: &PeakOptions,
) -> Result<Vec<Peak>, SpectraError> {
    check_spectrum(grid, power, "power")?;
    check_spectrum(grid, noise_power, "noise_power")?;
    let res = opts.resolution_cpd;
    if !(res.is_finite() && res > 0.0) {
        return Err(invalid(
            "resolution_cpd",
            res,
            "must be positive and finite",
        ));
    }
    if !(opts.noise_window_cpd.is_finite() && opts.noise_window_cpd > 2.0 * res) {
        return Err(invalid(
            "noise_window_cpd",
            opts.noise_window_cpd,
            "must be finite and wider than twice the resolution",
        ));
    }
    if !(opts.min_snr.is_finite() && opts.min_snr >= 0.0) {
        return Err(invalid(
            "min_snr",
            opts.min_snr,
            "must be finite and non-negative",
        ));
    }
    let tol = opts.alias_tolerance_cpd.unwrap_or(res);
    if !(tol.is_finite() && tol >= 0.0) {
        return Err(invalid(
            "alias_tolerance_cpd",
            tol,
            "must be finite and non-negative",
        ));
    }
    let sidelobes = match window_power {
        Some((wgrid, wpow)) => window_sidelobes(wgrid, wpow)?,
        None => Vec::new(),
    };
    // Daily aliases are checked before sidelobes, so a sidelobe at +-1 or +-2 c/d is reported as Daily.

    let mut candidates = local_maxima(grid, power);
    candidates.sort_by(|a, b| b.1.total_cmp(&a.1));

    let global_noise = {
        let mut all = noise_power.to_vec();
        median(&mut all)
    };
    let half = 0.5 * opts.noise_window_cpd;
    let mut occupied: Vec<f64> = Vec::new(); // sorted frequencies of the peaks kept so far
    let mut peaks: Vec<Peak> = Vec::new();
    let mut scratch = Vec::new();
    for (f, p, index) in candidates {
        if peaks.len() >= opts.max_peaks {
            break;
        }
        let pos = occupied.partition_point(|&g| g < f);
        let near = |i: usize| occupied.get(i).is_some_and(|&g| (g - f).abs() < res);
        if near(pos) || (pos > 0 && near(pos - 1)) {
            continue;
        }
        occupied.insert(pos, f);

        let lo = (((f - half - grid.f0_cpd()) / grid.df_cpd()).ceil().max(0.0)) as usize;
        let hi = ((((f + half - grid.f0_cpd()) / grid.df_cpd()).floor()) as isize)
            .min(grid.n() as isize - 1);
        scratch.clear();
        if hi >= lo as isize {
            scratch.extend(
                (lo..=hi as usize)
                    .filter(|&k| (grid.freq_cpd(k) - f).abs() >= res)
                    .map(|k| noise_power[k]),
            );
        }
        let noise = if scratch.is_empty() {
            global_noise
        } else {
            median(&mut scratch)
        };
        let snr = if noise > 0.0 {
            p / noise
        } else if p > 0.0 {
            f64::INFINITY
        } else {
            0.0
        };
        if snr < opts.min_snr {
            continue;
        }
        let alias_of = flag_alias(f, p, &peaks, &sidelobes, tol, opts.resolution_cpd);
        peaks.push(Peak {
            freq_cpd: f,
            power: p,
            snr,
            noise,
            index,
            false_alarm: None,
            alias_of,
        });
    }
    Ok(peaks)
}

/// The strongest unflagged peak in `stronger` that `f` is an alias of.
fn flag_alias(
    f: f64,
    power: f64,
    stronger: &[Peak],
    sidelobes: &[(f64, f64)],
    tol: f64,
    resolution_cpd: f64,
) -> Option<Alias> {
    for parent in stronger.iter().filter(|p| p.alias_of.is_none()) {
        let d = f - parent.freq_cpd;
        for n in [-2i32, -1, 1, 2] {
            if (d - f64::from(n)).abs() <= tol {
                return Some(Alias {
                    parent_freq_cpd: parent.freq_cpd,
                    kind: AliasKind::Daily { cycles_per_day: n },
                });
            }
        }
        for &(o, rel) in sidelobes {
            if power > SIDELOBE_POWER_FACTOR * rel * parent.power {
                continue;
            }
            for offset in [o, -o] {
                if (d - offset).abs() <= tol {
                    let kind = if offset.abs() <= LEAKAGE_MAX_RESOLUTIONS * resolution_cpd {
                        AliasKind::Leakage { offset_cpd: offset }
                    } else {
                        AliasKind::WindowSidelobe { offset_cpd: offset }
                    };
                    return Some(Alias {
                        parent_freq_cpd: parent.freq_cpd,
                        kind,
                    });
                }
            }
        }
    }
    None
}

/// Fills `false_alarm` of each peak with the Lomb-Scargle false-alarm probability of its power
/// (see [`false_alarm_probability`]); `grid` and `opts` must be those of the periodogram.
pub fn annotate_false_alarm(
    peaks: &mut [Peak],
    series: &TimeSeries,
    grid: &FreqGrid,
    opts: &LombScargleOptions,
) {
    for p in peaks {
        p.false_alarm = Some(false_alarm_probability(p.power, series, grid, opts));
    }
}

/// False-alarm estimate for a peak of a Fourier power spectrum (dirty or FFT) of data with
/// Gaussian noise: noise power at one frequency is exponentially distributed, so with the local
/// noise level measured as a *median* (as [`find_peaks`] does), `P(power > snr x median) = 2^-snr`;
/// over `n_independent` independent frequencies (the number of resolution elements `(fmax - fmin) T`)
/// the probability that noise alone makes at least one such peak is `1 - (1 - 2^-snr)^n`.
/// An estimate, not a bound: gaps correlate neighbouring frequencies and the median of a window
/// that holds other signals overestimates the noise. For Lomb-Scargle use
/// [`annotate_false_alarm`] (Baluev 2008) instead.
pub fn exponential_false_alarm(snr: f64, n_independent: f64) -> f64 {
    if !(snr.is_finite() && n_independent.is_finite()) || n_independent < 1.0 {
        return f64::NAN;
    }
    let single = (-snr * std::f64::consts::LN_2).exp();
    // 1 - (1 - p)^n without cancellation for small p.
    -(n_independent * (-single).ln_1p()).exp_m1()
}

#[cfg(test)]
mod fap_tests {
    use super::exponential_false_alarm;

    #[test]
    fn exponential_false_alarm_limits() {
        // One frequency: exactly 2^-snr.
        assert!((exponential_false_alarm(3.0, 1.0) - 0.125).abs() < 1e-15);
        // Small p: n p.
        let f = exponential_false_alarm(40.0, 1000.0);
        assert!((f / (1000.0 * 2f64.powi(-40)) - 1.0).abs() < 1e-9);
        // Many frequencies and a weak peak: certain.
        assert!(exponential_false_alarm(1.0, 1e4) > 0.999_999);
        assert!(exponential_false_alarm(f64::NAN, 10.0).is_nan());
    }
}

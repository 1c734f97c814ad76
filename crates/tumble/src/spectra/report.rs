//! A spectrum's peaks and run as front ends write them: the schemas of `tumble spectrum`'s
//! `peaks.json` (a list of [`PeakReport`], built by [`peak_reports`]) and `summary.json`
//! ([`SpectrumSummary::new`]).
//!
//! Frequencies are in c/d, periods and times in days; powers are in the spectrum's own units
//! (mag^2, or normalised for Lomb-Scargle). A value left undefined (a non-finite number) is
//! written as JSON `null`.
//!
//! Field order: both files were first written through `serde_json::Value` maps, which sort their
//! keys, so the structs list their fields alphabetically; front ends write them through a `Value`
//! as well, which also sorts the keys of the library types inside (the [`FreqGrid`]), and the
//! files keep their bytes.

use serde::Serialize;

use super::{AliasKind, FreqGrid, Peak};
use crate::timeseries::csv::CsvSeries;

/// One peak of `peaks.json`. `tumble identify` reads `freq_cpd`, `power` and the alias flag back.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PeakReport {
    /// How the peak relates to the stronger one at `alias_of`; only for a flagged alias.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub alias_kind: Option<AliasKind>,
    /// The frequency of the stronger peak this one is an alias of, c/d (the key has no unit
    /// suffix: it is the schema's first name, and readers of the files use it).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub alias_of: Option<f64>,
    /// False-alarm probability, where the spectrum has one ([`Peak::false_alarm`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub false_alarm: Option<f64>,
    pub freq_cpd: f64,
    /// `1 / freq_cpd`.
    pub period_days: f64,
    pub power: f64,
    /// `power / noise`, a ratio of powers.
    pub snr: f64,
}

impl From<&Peak> for PeakReport {
    fn from(p: &Peak) -> PeakReport {
        PeakReport {
            alias_kind: p.alias_of.map(|a| a.kind),
            alias_of: p.alias_of.map(|a| a.parent_freq_cpd),
            false_alarm: p.false_alarm,
            freq_cpd: p.freq_cpd,
            period_days: 1.0 / p.freq_cpd,
            power: p.power,
            snr: p.snr,
        }
    }
}

/// The reports of a spectrum's peaks, in their order.
pub fn peak_reports(peaks: &[Peak]) -> Vec<PeakReport> {
    peaks.iter().map(PeakReport::from).collect()
}

/// Which spectrum a [`SpectrumSummary`] describes (written as the variant's name).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum SpectrumMethod {
    /// FFT power spectrum of evenly sampled data ([`super::fft_power_spectrum`]).
    Fft,
    /// Dirty spectrum of arbitrary sampling ([`super::dirty_spectrum`]).
    Dirty,
    /// CLEAN's restored spectrum ([`super::clean`]).
    Clean,
    /// Generalised Lomb-Scargle periodogram ([`super::lomb_scargle`]).
    LombScargle,
}

/// `summary.json`: the series read, the grid and the number of peaks.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SpectrumSummary {
    pub grid: FreqGrid,
    /// The input as the front end names it (the CLI: the file's path).
    pub input: String,
    pub method: SpectrumMethod,
    /// Number of peaks reported.
    pub peaks: usize,
    /// Number of points of the series.
    pub points: usize,
    /// `1 / span_days`, c/d.
    pub resolution_cpd: f64,
    pub span_days: f64,
    /// The header of the time column read.
    pub time_column: String,
    /// How the time column counts days (`JD`, `MJD`, `days`).
    pub time_format: String,
    /// The time subtracted from the series before the spectrum, in the input's time scale.
    pub time_origin_days: f64,
}

impl SpectrumSummary {
    /// The summary of a spectrum of `read`'s series (shifted by `time_origin_days`, which keeps
    /// its span and points) on `grid` with `peaks`.
    pub fn new(
        input: &str,
        read: &CsvSeries,
        time_origin_days: f64,
        method: SpectrumMethod,
        grid: &FreqGrid,
        peaks: &[Peak],
    ) -> SpectrumSummary {
        let span = read.series.span_days();
        SpectrumSummary {
            grid: *grid,
            input: input.to_string(),
            method,
            peaks: peaks.len(),
            points: read.series.len(),
            resolution_cpd: 1.0 / span,
            span_days: span,
            time_column: read.time_col.clone(),
            time_format: read.time_format.to_string(),
            time_origin_days,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectra::{
        Alias, LombScargleOptions, PeakOptions, annotate_false_alarm, find_peaks, lomb_scargle,
    };
    use crate::timeseries::TimeSeries;
    use crate::timeseries::csv::{CsvOptions, parse};
    use serde_json::Value;

    /// A 0.1-mag sinusoid at 2.5 c/d over 10 d, sampled unevenly, with a little deterministic
    /// "noise" so that the spectrum has a floor.
    fn sinusoid() -> TimeSeries {
        let t: Vec<f64> = (0..400)
            .map(|k| 0.025 * k as f64 + 0.004 * ((k * 7919) % 13) as f64)
            .collect();
        let mag = t
            .iter()
            .enumerate()
            .map(|(k, t)| {
                0.1 * (std::f64::consts::TAU * 2.5 * t).sin()
                    + 0.01 * (((k * 104_729) % 101) as f64 / 50.0 - 1.0)
            })
            .collect();
        TimeSeries::new(t, mag, None).unwrap()
    }

    fn keys(v: &Value) -> Vec<&str> {
        v.as_object().unwrap().keys().map(String::as_str).collect()
    }

    #[test]
    fn peaks_of_a_known_spectrum_are_reported_with_their_keys_and_values() {
        let series = sinusoid();
        let grid = FreqGrid::from_range(0.01, 10.0, 0.01).unwrap();
        let opts = LombScargleOptions::default();
        let p = lomb_scargle(&series, &grid, &opts).unwrap();
        let mut peaks = find_peaks(&grid, p.power(), None, &PeakOptions::for_span(10.0)).unwrap();
        annotate_false_alarm(&mut peaks, &series, &grid, &opts);
        let reports = peak_reports(&peaks);
        assert_eq!(reports.len(), peaks.len());
        let top = &reports[0];
        assert!((top.freq_cpd - 2.5).abs() < 0.01, "{top:?}");
        assert_eq!(top.period_days, 1.0 / peaks[0].freq_cpd);
        assert_eq!(
            (top.power, top.snr, top.false_alarm),
            (peaks[0].power, peaks[0].snr, peaks[0].false_alarm)
        );
        assert!(top.false_alarm.unwrap() < 1e-10, "{top:?}");
        let v = serde_json::to_value(top).unwrap();
        assert_eq!(
            keys(&v),
            ["false_alarm", "freq_cpd", "period_days", "power", "snr"]
        );
        assert_eq!(v["freq_cpd"].as_f64(), Some(peaks[0].freq_cpd));
        assert_eq!(v["period_days"].as_f64(), Some(top.period_days));
    }

    #[test]
    fn an_alias_carries_its_parent_and_kind_and_no_false_alarm_is_omitted() {
        let peak = Peak {
            freq_cpd: 3.5,
            power: 0.25,
            snr: 6.0,
            noise: 0.04,
            index: 350,
            false_alarm: None,
            alias_of: Some(Alias {
                parent_freq_cpd: 2.5,
                kind: AliasKind::Daily { cycles_per_day: 1 },
            }),
        };
        let text = serde_json::to_string(&PeakReport::from(&peak)).unwrap();
        assert_eq!(
            text,
            r#"{"alias_kind":{"Daily":{"cycles_per_day":1}},"alias_of":2.5,"freq_cpd":3.5,"period_days":0.2857142857142857,"power":0.25,"snr":6.0}"#
        );
        // Writing the struct and writing its sorted map give the same bytes.
        let sorted = serde_json::to_string(&serde_json::to_value(PeakReport::from(&peak)).unwrap());
        assert_eq!(text, sorted.unwrap());
    }

    #[test]
    fn the_summary_describes_the_series_read_and_the_grid() {
        let csv = "jd,mag\n2450000.0,1.0\n2450000.5,1.2\n2450002.0,0.9\n2450004.0,1.1\n";
        let read = parse(csv, &CsvOptions::default()).unwrap();
        let grid = FreqGrid::new(0.0, 0.025, 81).unwrap();
        let s = SpectrumSummary::new(
            "data.csv",
            &read,
            2_450_000.0,
            SpectrumMethod::LombScargle,
            &grid,
            &[],
        );
        assert_eq!((s.points, s.peaks, s.span_days), (4, 0, 4.0));
        assert_eq!(s.resolution_cpd, 0.25);
        let v = serde_json::to_value(&s).unwrap();
        assert_eq!(
            keys(&v),
            [
                "grid",
                "input",
                "method",
                "peaks",
                "points",
                "resolution_cpd",
                "span_days",
                "time_column",
                "time_format",
                "time_origin_days"
            ]
        );
        assert_eq!(v["method"], "LombScargle");
        assert_eq!(v["time_format"], "JD");
        assert_eq!(v["time_column"], "jd");
        assert_eq!(v["time_origin_days"].as_f64(), Some(2_450_000.0));
        // Sorted as the file has it: a `Value` map sorts the grid's keys too.
        assert_eq!(
            serde_json::to_string(&v["grid"]).unwrap(),
            r#"{"df_cpd":0.025,"f0_cpd":0.0,"n":81}"#
        );
    }
}

//! The files of `tumble spectrum` beyond the computation: CSV tables, the plot, `peaks.json` and
//! `summary.json` (the library's [`tumble::spectra::report`]) and the terminal summary.

use std::path::{Path, PathBuf};

use anyhow::Result;
use tumble::spectra::report::{SpectrumSummary, peak_reports};
use tumble::spectra::{CleanResult, FreqGrid, Peak};
use tumble::timeseries::TimeSeries;

use super::{Method, SpectrumArgs};
use crate::csvio::{ReadSeries, csv_text, write_atomic};
use crate::output::pretty_json;
use crate::plot::{self, Panel, Series};

/// Notes on what reading the input changed.
pub(super) fn print_read_notes(read: &ReadSeries, input: &Path) {
    if read.skipped_rows > 0 {
        eprintln!(
            "note: skipped {} invalid rows of {}",
            read.skipped_rows,
            input.display()
        );
    }
    if read.was_unsorted {
        eprintln!("note: {} is not in time order; sorted", input.display());
    }
    let dups = read.series.duplicate_times();
    if dups > 0 {
        eprintln!("note: {dups} points share their time with another point");
    }
}

/// CLEAN's own files, `components.csv` and `clean_dirty_residual.csv`, and its terminal line.
pub(super) fn write_clean_files(out: &dyn Fn(&str) -> PathBuf, r: &CleanResult) -> Result<()> {
    let comps = r
        .components
        .iter()
        .map(|c| vec![c.freq_cpd, c.amplitude_mag, c.phase_rad]);
    write_atomic(
        &out("components.csv"),
        csv_text(&["freq_cpd", "amplitude", "phase_rad"], comps).as_bytes(),
    )?;
    let rows = (0..r.grid.n()).map(|k| {
        vec![
            r.grid.freq_cpd(k),
            r.dirty_power[k],
            r.clean_power[k],
            r.residual_power[k],
        ]
    });
    write_atomic(
        &out("clean_dirty_residual.csv"),
        csv_text(
            &["freq_cpd", "dirty_power", "clean_power", "residual_power"],
            rows,
        )
        .as_bytes(),
    )?;
    eprintln!(
        "CLEAN: {} iterations ({:?}), {} components, clean beam sigma {:.5} c/d",
        r.iterations,
        r.stop_reason,
        r.components.len(),
        r.beam_sigma_cpd
    );
    Ok(())
}

/// `spectrum.csv` (with the amplitude where it applies) and `window.csv` (dirty, clean).
pub(super) fn write_tables(
    out: &dyn Fn(&str) -> PathBuf,
    grid: &FreqGrid,
    power: &[f64],
    amplitude: Option<&[f64]>,
    window: Option<&(FreqGrid, Vec<f64>)>,
) -> Result<()> {
    let rows = (0..grid.n()).map(|k| {
        let mut row = vec![grid.freq_cpd(k), power[k]];
        if let Some(a) = amplitude {
            row.push(a[k]);
        }
        row
    });
    let header: &[&str] = if amplitude.is_some() {
        &["freq_cpd", "power", "amplitude"]
    } else {
        &["freq_cpd", "power"]
    };
    write_atomic(&out("spectrum.csv"), csv_text(header, rows).as_bytes())?;
    if let Some((wg, wp)) = window {
        let rows = (0..wg.n()).map(|k| vec![wg.freq_cpd(k), wp[k]]);
        write_atomic(
            &out("window.csv"),
            csv_text(&["freq_cpd", "power"], rows).as_bytes(),
        )?;
    }
    Ok(())
}

/// What the plot shows.
pub(super) struct PlotInput<'a> {
    pub args: &'a SpectrumArgs,
    pub grid: &'a FreqGrid,
    pub power: &'a [f64],
    /// A second panel above the main one (the dirty spectrum for CLEAN): label and power.
    pub extra_panel: Option<(String, Vec<f64>)>,
    pub peaks: &'a [Peak],
}

/// `spectrum.png` and `spectrum.svg`.
pub(super) fn write_plot(out: &dyn Fn(&str) -> PathBuf, p: PlotInput<'_>) -> Result<()> {
    let (input, method) = (p.args.input.as_path(), p.args.method);
    let freqs = p.grid.freqs_cpd();
    let mut panels = Vec::new();
    let extra_y;
    if let Some((label, y)) = p.extra_panel {
        extra_y = y;
        panels.push(Panel {
            title: format!("{} ({label} spectrum)", file_label(input)),
            x_label: "frequency [cycles/day]",
            y_label: "power [mag^2]",
            series: vec![Series {
                label: "dirty",
                x: &freqs,
                y: &extra_y,
                points: false,
                color: plot::GREY,
                err: None,
            }],
            markers: vec![],
            invert_y: false,
            log_y: false,
        });
    }
    let name = match method {
        Method::Fft => "FFT power",
        Method::Dirty => "dirty spectrum",
        Method::Clean => "clean spectrum",
        Method::LombScargle => "Lomb-Scargle",
    };
    panels.push(Panel {
        title: format!("{} ({name})", file_label(input)),
        x_label: "frequency [cycles/day]",
        y_label: if method == Method::LombScargle {
            "power (normalised)"
        } else {
            "power [mag^2]"
        },
        series: vec![Series {
            label: name,
            x: &freqs,
            y: p.power,
            points: false,
            color: if method == Method::Clean {
                plot::RED
            } else {
                plot::BLUE
            },
            err: None,
        }],
        markers: p
            .peaks
            .iter()
            .filter(|p| p.alias_of.is_none())
            .take(8)
            .map(|p| (p.freq_cpd, format!("{:.4}", p.freq_cpd)))
            .collect(),
        invert_y: false,
        log_y: p.args.log_power,
    });
    plot::plot_panels(&out("spectrum"), &panels)
}

/// `peaks.json` and `summary.json`, the library's reports of the peaks and the run.
pub(super) fn write_reports(
    out: &dyn Fn(&str) -> PathBuf,
    args: &SpectrumArgs,
    read: &ReadSeries,
    t0_days: f64,
    grid: &FreqGrid,
    peaks: &[Peak],
) -> Result<()> {
    write_atomic(
        &out("peaks.json"),
        pretty_json(&peak_reports(peaks))?.as_bytes(),
    )?;
    let summary = SpectrumSummary::new(
        &args.input.display().to_string(),
        read,
        t0_days,
        args.method.into(),
        grid,
        peaks,
    );
    write_atomic(&out("summary.json"), pretty_json(&summary)?.as_bytes())?;
    Ok(())
}

/// The terminal summary: the run and the five strongest peaks.
pub(super) fn print_summary(series: &TimeSeries, peaks: &[Peak], out_dir: &Path) {
    let span = series.span_days();
    eprintln!(
        "{} points over {:.3} d (resolution {:.5} c/d); {} peaks; wrote {}",
        series.len(),
        span,
        1.0 / span,
        peaks.len(),
        out_dir.display()
    );
    for p in peaks.iter().take(5) {
        eprintln!(
            "  {:>10.5} c/d  P = {:>10.6} d  power {:.4e}  SNR {:.1}{}",
            p.freq_cpd,
            1.0 / p.freq_cpd,
            p.power,
            p.snr,
            p.alias_of
                .as_ref()
                .map(|a| format!("  (alias of {:.5})", a.parent_freq_cpd))
                .unwrap_or_default()
        );
    }
}

fn file_label(p: &Path) -> String {
    p.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default()
}

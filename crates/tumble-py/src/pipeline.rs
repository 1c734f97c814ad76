//! The pipeline's functions: `simulate`, `observe`, `spectrum`, `identify`, `analyze`, `invert`,
//! each the library call of the CLI command of the same name, on arrays instead of files.

use std::path::{Path, PathBuf};

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString};
use serde_json::Value;
use tumble::analysis::summary::{InputBlock, NamedBlock};
use tumble::analysis::{AnalysisOptions, Published, Source};
use tumble::dynamics::Mode;
use tumble::fitting::{FitData, SearchOptions};
use tumble::interpretation::{AxisRatioRange, InterpretOptions};
use tumble::inversion::{
    InversionData, InversionOptions, InversionReport, LawPreset, Seed, SeedChoice,
    parse_seed_hours, seeds_from_analysis, seeds_from_summary_json,
};
use tumble::observing::{ObservingRun, Windows};
use tumble::progress::NoProgress;
use tumble::scenario::{Files, RenderScenarioError, Scenario};
use tumble::signatures::{BaseFrequencies, IdentifyOptions, identify_flagged, peak_reports};
use tumble::spectra::report::{SpectrumMethod, peak_reports as spectrum_peak_reports};
use tumble::spectra::{Alias, AliasKind, SpectrumRequest, Taper};
use tumble::timeseries::TimeSeries;

use crate::convert::{
    Columns, array, block_labels, columns, error, finite, float_array, from_py, lib_err,
    report_to_py,
};
use crate::dynamics::PySpinState;

/// Reads the files a scenario names from disk (the library does no file I/O).
struct DiskFiles;

impl Files for DiskFiles {
    fn read_to_string(&self, path: &Path) -> Result<String, String> {
        std::fs::read_to_string(path).map_err(|e| e.to_string())
    }

    fn absolute(&self, path: &Path) -> PathBuf {
        std::fs::canonicalize(path)
            .unwrap_or_else(|_| std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf()))
    }
}

/// A rendered lightcurve: ``t_days``, ``flux`` (km^2/sr per unit solar irradiance at 1 AU),
/// ``mag`` (``-2.5 log10(flux / mean flux)``) and ``phase_rad``, the resolved spin ``state``
/// and the scenario with every default filled in (``resolved_toml``).
#[pyclass(name = "Lightcurve", module = "tumble", frozen, get_all)]
pub struct PyLightcurve {
    t_days: Py<PyAny>,
    flux: Py<PyAny>,
    mag: Py<PyAny>,
    phase_rad: Py<PyAny>,
    state: Py<PySpinState>,
    resolved_toml: String,
}

#[pymethods]
impl PyLightcurve {
    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let n = self.t_days.bind(py).len()?;
        Ok(format!("Lightcurve({n} points)"))
    }
}

/// The scenario argument: a dict, a TOML text, or a path to a TOML file; the folder its paths are
/// relative to.
fn scenario_of(
    scenario: &Bound<'_, PyAny>,
    base_dir: Option<PathBuf>,
) -> PyResult<(Scenario, PathBuf, String)> {
    if let Ok(d) = scenario.cast::<PyDict>() {
        let v = from_py(d.as_any(), "")?;
        let s: Scenario = serde_json::from_value(v).map_err(|e| error(format!("scenario: {e}")))?;
        return Ok((s, base_dir.unwrap_or_default(), "scenario".into()));
    }
    let text_given = scenario
        .cast::<PyString>()
        .ok()
        .map(|s| s.to_string())
        .filter(|s| s.contains('\n'));
    if let Some(text) = text_given {
        let s = Scenario::parse(&text).map_err(|e| error(format!("scenario: {e}")))?;
        return Ok((s, base_dir.unwrap_or_default(), "scenario".into()));
    }
    let path: PathBuf = if scenario.hasattr("__fspath__")? || scenario.is_instance_of::<PyString>()
    {
        let fs: String = scenario
            .py()
            .import("os")?
            .call_method1("fspath", (scenario,))?
            .extract()?;
        PathBuf::from(fs)
    } else {
        return Err(error(
            "scenario must be a dict, a TOML text or the path of a TOML file",
        ));
    };
    let name = path.display().to_string();
    let text =
        std::fs::read_to_string(&path).map_err(|e| error(format!("cannot read {name}: {e}")))?;
    let s = Scenario::parse(&text).map_err(|e| error(format!("{name}: {e}")))?;
    let base = base_dir.unwrap_or_else(|| path.parent().map(PathBuf::from).unwrap_or_default());
    Ok((s, base, name))
}

/// Render a scenario (``docs/SCENARIO.md``) as ``tumble simulate`` does: the same numbers as its
/// ``lightcurve.csv``.
///
/// ``scenario`` is a dict with the TOML's tables as keys (``shape``, ``spin``, ``geometry``,
/// ``scattering``, ``times``, ``render``), a TOML text (a string with a newline), or the path of a
/// TOML file. Files the scenario names are relative to ``base_dir`` (default: the TOML file's
/// folder, or the current directory for a dict or a text).
#[pyfunction]
#[pyo3(signature = (scenario, *, base_dir = None))]
pub fn simulate(
    py: Python<'_>,
    scenario: &Bound<'_, PyAny>,
    base_dir: Option<PathBuf>,
) -> PyResult<PyLightcurve> {
    let (s, base, name) = scenario_of(scenario, base_dir)?;
    let rendered =
        py.detach(|| tumble::scenario::render_scenario(s, &base, &DiskFiles, &NoProgress));
    let (resolved, lc) = rendered.map_err(|e| match e {
        RenderScenarioError::Scenario(e) => error(format!("{name}: {e}")),
        RenderScenarioError::Render(e) => error(format!("{name}: rendering: {e}")),
    })?;
    let resolved_toml = resolved.scenario.to_toml().map_err(lib_err)?;
    Ok(PyLightcurve {
        t_days: array(py, lc.time_days).into_any().unbind(),
        flux: array(py, lc.flux).into_any().unbind(),
        mag: array(py, lc.mag).into_any().unbind(),
        phase_rad: array(py, lc.phase_rad).into_any().unbind(),
        state: Py::new(py, PySpinState::from(resolved.state))?,
        resolved_toml,
    })
}

/// The observation windows: a list of ``(start_days, end_days)`` pairs.
fn windows_of(py: Python<'_>, w: &Bound<'_, PyAny>) -> PyResult<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    for (k, item) in w.try_iter()?.enumerate() {
        let item = item?;
        let [start, end] = crate::convert::fixed::<2>(py, &item, &format!("windows[{k}]"))?;
        if start >= end {
            return Err(error(format!(
                "windows[{k}] = [{start}, {end}] must have start_days < end_days"
            )));
        }
        out.push((start, end));
    }
    if out.is_empty() {
        return Err(error("windows: no windows"));
    }
    Ok(out)
}

/// Apply an observing run (nightly windows or an observing log, random losses, Gaussian noise)
/// to a lightcurve, as ``tumble observe`` does: the same seed gives the same output.
///
/// Returns a dict of arrays ``t_days``, ``mag`` and ``mag_err`` (``None`` for a noiseless run of
/// a series without errors).
#[pyfunction]
#[pyo3(signature = (t_days, mag, err = None, *, seed, hours_per_night = 8.0, night_start_days = 0.0, windows = None, drop_fraction = 0.3, noise_mag = 0.05))]
#[allow(clippy::too_many_arguments)]
pub fn observe(
    py: Python<'_>,
    t_days: &Bound<'_, PyAny>,
    mag: &Bound<'_, PyAny>,
    err: Option<&Bound<'_, PyAny>>,
    seed: u64,
    hours_per_night: f64,
    night_start_days: f64,
    windows: Option<&Bound<'_, PyAny>>,
    drop_fraction: f64,
    noise_mag: f64,
) -> PyResult<Py<PyAny>> {
    let Columns { t_days, mag, err } = columns(py, t_days, mag, err)?;
    let windows = match windows {
        Some(w) if !w.is_none() => Windows::List(windows_of(py, w)?),
        _ => Windows::nightly(hours_per_night, night_start_days),
    };
    let run = ObservingRun {
        windows,
        drop_fraction,
        noise_mag,
        seed,
    };
    let observed = py
        .detach(|| {
            let series = TimeSeries::new(t_days, mag, err).map_err(|e| e.to_string())?;
            run.apply(&series).map_err(|e| e.to_string())
        })
        .map_err(error)?;
    let d = PyDict::new(py);
    d.set_item("t_days", array(py, observed.t_days().to_vec()))?;
    d.set_item("mag", array(py, observed.mag().to_vec()))?;
    match observed.mag_err() {
        Some(e) => d.set_item("mag_err", array(py, e.to_vec()))?,
        None => d.set_item("mag_err", py.None())?,
    }
    Ok(d.into_any().unbind())
}

/// A spectrum with its peaks, as ``tumble spectrum`` computes it.
///
/// ``freq_cpd``, ``power`` and ``amplitude`` (mag; ``None`` for Lomb-Scargle) are its
/// ``spectrum.csv``; ``window_freq_cpd`` and ``window_power`` its ``window.csv`` (dirty and
/// CLEAN, else ``None``); ``peaks`` its ``peaks.json`` (a list of dicts: ``freq_cpd``,
/// ``period_days``, ``power``, ``snr`` and, where defined, ``false_alarm``, ``alias_of``,
/// ``alias_kind``); ``clean`` CLEAN's components and spectra (a dict, else ``None``).
/// ``time_origin_days`` is the first time (subtracted before the spectrum), ``span_days`` and
/// ``resolution_cpd = 1/span_days`` describe the series.
#[pyclass(name = "Spectrum", module = "tumble", frozen, get_all)]
pub struct PySpectrum {
    method: String,
    freq_cpd: Py<PyAny>,
    power: Py<PyAny>,
    amplitude: Py<PyAny>,
    window_freq_cpd: Py<PyAny>,
    window_power: Py<PyAny>,
    peaks: Py<PyAny>,
    clean: Py<PyAny>,
    time_origin_days: f64,
    span_days: f64,
    resolution_cpd: f64,
}

#[pymethods]
impl PySpectrum {
    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        Ok(format!(
            "Spectrum(method={:?}, {} frequencies, {} peaks)",
            self.method,
            self.freq_cpd.bind(py).len()?,
            self.peaks.bind(py).len()?
        ))
    }
}

fn method_of(name: &str) -> PyResult<SpectrumMethod> {
    Ok(match name.to_ascii_lowercase().as_str() {
        "fft" => SpectrumMethod::Fft,
        "dirty" => SpectrumMethod::Dirty,
        "clean" => SpectrumMethod::Clean,
        "lomb-scargle" | "lomb_scargle" | "ls" => SpectrumMethod::LombScargle,
        _ => {
            return Err(error(format!(
                "method must be \"dirty\", \"clean\", \"lomb-scargle\" or \"fft\", got {name:?}"
            )));
        }
    })
}

/// The spectrum of a series as ``tumble spectrum`` computes it (same options, same numbers).
///
/// ``method`` is ``"lomb-scargle"`` (default), ``"dirty"``, ``"clean"`` or ``"fft"`` (evenly
/// sampled data). Frequencies in cycles/day; ``fast_rel_tol`` selects the non-uniform FFT path
/// at that relative accuracy instead of the direct sums.
#[pyfunction]
#[pyo3(signature = (t_days, mag, err = None, *, method = "lomb-scargle", fmax_cpd = 20.0, fmin_cpd = 0.0, oversampling = 10.0, fast_rel_tol = None, gain = 0.5, max_iterations = 500, noise_threshold_mag = None, zero_pad = 4, taper = "none", min_snr = 4.0, noise_window_cpd = None, max_peaks = 30))]
#[allow(clippy::too_many_arguments)]
pub fn spectrum(
    py: Python<'_>,
    t_days: &Bound<'_, PyAny>,
    mag: &Bound<'_, PyAny>,
    err: Option<&Bound<'_, PyAny>>,
    method: &str,
    fmax_cpd: f64,
    fmin_cpd: f64,
    oversampling: f64,
    fast_rel_tol: Option<f64>,
    gain: f64,
    max_iterations: usize,
    noise_threshold_mag: Option<f64>,
    zero_pad: usize,
    taper: &str,
    min_snr: f64,
    noise_window_cpd: Option<f64>,
    max_peaks: usize,
) -> PyResult<PySpectrum> {
    let Columns { t_days, mag, err } = columns(py, t_days, mag, err)?;
    let request = SpectrumRequest {
        method: method_of(method)?,
        fmax_cpd,
        fmin_cpd,
        oversampling,
        fast_rel_tol,
        gain: finite("gain", gain)?,
        max_iterations,
        noise_threshold_mag,
        zero_pad,
        taper: match taper.to_ascii_lowercase().as_str() {
            "none" => Taper::None,
            "hann" => Taper::Hann,
            _ => {
                return Err(error(format!(
                    "taper must be \"none\" or \"hann\", got {taper:?}"
                )));
            }
        },
        min_snr: finite("min_snr", min_snr)?,
        noise_window_cpd,
        max_peaks,
    };
    let run = py
        .detach(|| {
            let series = TimeSeries::new(t_days, mag, err).map_err(|e| e.to_string())?;
            tumble::spectra::run_spectrum(&series, &request, &NoProgress).map_err(|e| e.to_string())
        })
        .map_err(error)?;
    let none = || py.None();
    let (window_freq_cpd, window_power) = match &run.window {
        Some((g, p)) => (
            array(py, g.freqs_cpd()).into_any().unbind(),
            array(py, p.clone()).into_any().unbind(),
        ),
        None => (none(), none()),
    };
    let clean = match &run.clean {
        Some(c) => {
            let d = PyDict::new(py);
            let comps = &c.components;
            d.set_item(
                "component_freq_cpd",
                array(py, comps.iter().map(|c| c.freq_cpd).collect()),
            )?;
            d.set_item(
                "component_amplitude_mag",
                array(py, comps.iter().map(|c| c.amplitude_mag).collect()),
            )?;
            d.set_item(
                "component_phase_rad",
                array(py, comps.iter().map(|c| c.phase_rad).collect()),
            )?;
            d.set_item("dirty_power", array(py, c.dirty_power.clone()))?;
            d.set_item("clean_power", array(py, c.clean_power.clone()))?;
            d.set_item("residual_power", array(py, c.residual_power.clone()))?;
            d.set_item("beam_sigma_cpd", c.beam_sigma_cpd)?;
            d.set_item("iterations", c.iterations)?;
            d.set_item("stop_reason", format!("{:?}", c.stop_reason))?;
            d.into_any().unbind()
        }
        None => none(),
    };
    // peaks.json's list, kept a list of dicts (one per peak).
    let peaks = PyList::empty(py);
    for p in spectrum_peak_reports(&run.peaks) {
        peaks.append(report_to_py(py, &p)?)?;
    }
    let span = run.series.span_days();
    Ok(PySpectrum {
        method: method.to_string(),
        freq_cpd: array(py, run.grid.freqs_cpd()).into_any().unbind(),
        power: array(py, run.power).into_any().unbind(),
        amplitude: run
            .amplitude
            .map_or_else(none, |a| array(py, a).into_any().unbind()),
        window_freq_cpd,
        window_power,
        peaks: peaks.into_any().unbind(),
        clean,
        time_origin_days: run.time_origin_days,
        span_days: span,
        resolution_cpd: 1.0 / span,
    })
}

fn positive(name: &str, v: f64) -> PyResult<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(error(format!(
            "{name} must be a positive number of days, got {v}"
        )))
    }
}

/// Peaks for `identify`: dicts (or objects) with `freq_cpd`, `power` and the alias flag, or
/// plain frequencies with `power`.
fn peaks_of(
    py: Python<'_>,
    peaks: &Bound<'_, PyAny>,
    power: Option<&Bound<'_, PyAny>>,
) -> PyResult<Vec<(f64, f64, Option<Alias>)>> {
    let is_dicts = peaks
        .try_iter()?
        .next()
        .transpose()?
        .is_some_and(|p| p.is_instance_of::<PyDict>());
    if !is_dicts {
        let (f, _) = float_array(py, peaks, "peaks", true)?;
        let p = match power {
            Some(p) if !p.is_none() => float_array(py, p, "power", true)?.0,
            _ => vec![1.0; f.len()],
        };
        if p.len() != f.len() {
            return Err(error(format!(
                "power has {} values for {} frequencies",
                p.len(),
                f.len()
            )));
        }
        return Ok(f.into_iter().zip(p).map(|(f, p)| (f, p, None)).collect());
    }
    let mut out = Vec::new();
    for (k, item) in peaks.try_iter()?.enumerate() {
        let v = from_py(&item?, &format!("peaks[{k}]"))?;
        let get = |key: &str| -> PyResult<f64> {
            v.get(key)
                .and_then(Value::as_f64)
                .ok_or_else(|| error(format!("peak {k} has no number {key:?}")))
        };
        // The peak finder's alias flag: an alias is not named as a combination.
        let alias = match v.get("alias_of") {
            None | Some(Value::Null) => None,
            Some(_) => {
                let kind: AliasKind = v
                    .get("alias_kind")
                    .and_then(|k| serde_json::from_value(k.clone()).ok())
                    .ok_or_else(|| {
                        error(format!(
                            "peak {k} has alias_of but no valid alias_kind (e.g. \
                             {{\"Daily\": {{\"cycles_per_day\": 1}}}})"
                        ))
                    })?;
                Some(Alias {
                    parent_freq_cpd: get("alias_of")?,
                    kind,
                })
            }
        };
        out.push((get("freq_cpd")?, get("power")?, alias));
    }
    Ok(out)
}

/// Name spectral peaks as ``n/P_phi + m/P_psi`` in both conventions, as ``tumble identify
/// --json`` does; returns its list of dicts.
///
/// ``peaks`` is ``Spectrum.peaks`` (dicts with ``freq_cpd``, ``power`` and the alias flags) or
/// an array of frequencies (c/d, with ``power`` or equal powers). Give ``p_psi_days`` with one of
/// ``p_phi_l_days`` and ``p_phi_s_days``; ``resolution_cpd`` is the spectral resolution (normally
/// ``Spectrum.resolution_cpd``); ``mode`` (``"LAM"``/``"SAM"``) marks what an ellipsoid forbids.
#[pyfunction]
#[pyo3(signature = (peaks, *, p_psi_days, resolution_cpd, p_phi_l_days = None, p_phi_s_days = None, mode = None, power = None))]
#[allow(clippy::too_many_arguments)]
pub fn identify(
    py: Python<'_>,
    peaks: &Bound<'_, PyAny>,
    p_psi_days: f64,
    resolution_cpd: f64,
    p_phi_l_days: Option<f64>,
    p_phi_s_days: Option<f64>,
    mode: Option<&str>,
    power: Option<&Bound<'_, PyAny>>,
) -> PyResult<Py<PyAny>> {
    let peaks = peaks_of(py, peaks, power)?;
    let mode = mode
        .map(|m| m.parse::<Mode>().map_err(lib_err))
        .transpose()?;
    let p_psi = positive("p_psi_days", p_psi_days)?;
    let f_phi_l = match (p_phi_l_days, p_phi_s_days) {
        (Some(p), None) => 1.0 / positive("p_phi_l_days", p)?,
        (None, Some(p)) => 1.0 / positive("p_phi_s_days", p)? - 1.0 / p_psi,
        _ => {
            return Err(error(
                "give one of p_phi_l_days and p_phi_s_days (with p_psi_days)",
            ));
        }
    };
    if !(resolution_cpd.is_finite() && resolution_cpd > 0.0) {
        return Err(error(format!(
            "resolution_cpd must be positive, got {resolution_cpd}"
        )));
    }
    let base = BaseFrequencies::new(f_phi_l, 1.0 / p_psi).map_err(lib_err)?;
    let ids = py
        .detach(|| {
            identify_flagged(
                &peaks,
                &base,
                &IdentifyOptions::for_resolution(resolution_cpd),
            )
        })
        .map_err(lib_err)?;
    report_to_py(py, &peak_reports(&ids, mode))
}

/// The analysis options of `analyze` and `invert` (the flags of `tumble analyze`).
pub struct AnalysisArgs {
    pub order: usize,
    pub fmax_per_hour: Option<f64>,
    pub fmin_per_hour: Option<f64>,
    pub seed_peaks: usize,
    pub seed_per_hour: Vec<f64>,
    pub global_scan: bool,
    pub global_fmax_per_hour: Option<f64>,
    pub candidates: usize,
    pub b_over_a: [f64; 2],
    pub c_over_a: [f64; 2],
    pub semi_axes_km: Option<[f64; 3]>,
}

impl AnalysisArgs {
    fn options(&self) -> PyResult<AnalysisOptions> {
        if let Some(f) = self.fmax_per_hour
            && !(f.is_finite() && f > 0.0)
        {
            return Err(error(format!("fmax_per_hour must be positive, got {f}")));
        }
        let per_day = |f: f64| 24.0 * f;
        let options = AnalysisOptions {
            search: SearchOptions {
                order: self.order,
                fmax_cpd: self.fmax_per_hour.map(per_day),
                fmin_cpd: self.fmin_per_hour.map(per_day),
                seed_peaks: self.seed_peaks,
                extra_seeds_cpd: self.seed_per_hour.iter().copied().map(per_day).collect(),
                max_candidates: self.candidates,
                global_scan: self.global_scan,
                global_fmax_cpd: self.global_fmax_per_hour.map(per_day),
                ..SearchOptions::default()
            },
            interpret: InterpretOptions {
                axis_ratios: AxisRatioRange {
                    b_over_a: self.b_over_a,
                    c_over_a: self.c_over_a,
                },
                nominal_semi_axes_km: self.semi_axes_km,
                ..InterpretOptions::default()
            },
            ..AnalysisOptions::default()
        };
        options.validate().map_err(lib_err)?;
        Ok(options)
    }
}

/// The series of `analyze`/`invert` with its blocks, and its source for the summary.
pub struct Loaded {
    pub series: TimeSeries,
    pub source: Source,
}

#[allow(clippy::too_many_arguments)]
pub fn load(
    py: Python<'_>,
    t_days: &Bound<'_, PyAny>,
    mag: &Bound<'_, PyAny>,
    err: Option<&Bound<'_, PyAny>>,
    block: Option<&Bound<'_, PyAny>>,
    zero_point: &str,
    name: &str,
    time_scale: &str,
) -> PyResult<Loaded> {
    let Columns { t_days, mag, err } = columns(py, t_days, mag, err)?;
    let n = t_days.len();
    let unsorted = t_days.windows(2).any(|w| w[1] < w[0]);
    let fitted = match zero_point.to_ascii_lowercase().as_str() {
        // As `tumble analyze` reads a CSV's block column: auto fits them.
        "auto" | "fit" => true,
        "fixed" => false,
        _ => {
            return Err(error(format!(
                "zero_point must be \"auto\", \"fit\" or \"fixed\", got {zero_point:?}"
            )));
        }
    };
    let blocks = match block {
        Some(b) if !b.is_none() => Some(block_labels(b, n)?),
        _ => None,
    };
    let mut series = TimeSeries::new(t_days, mag, err).map_err(lib_err)?;
    let named = match &blocks {
        Some((index, names)) => {
            series = series
                .with_blocks(index, &vec![fitted; names.len()])
                .map_err(lib_err)?;
            names
                .iter()
                .enumerate()
                .map(|(k, name)| NamedBlock {
                    fit_offset: fitted,
                    index: k,
                    n_points: index.iter().filter(|&&b| b == k).count(),
                    name: name.clone(),
                })
                .collect()
        }
        None => vec![NamedBlock {
            fit_offset: false,
            index: 0,
            n_points: n,
            name: "all".into(),
        }],
    };
    let mut notes = Vec::new();
    if unsorted {
        notes.push("the input is not in time order; sorted".into());
    }
    Ok(Loaded {
        series,
        source: Source {
            name: name.to_string(),
            time_scale: time_scale.to_string(),
            blocks: named.into_iter().map(InputBlock::Named).collect(),
            notes,
        },
    })
}

fn pair(py: Python<'_>, obj: &Bound<'_, PyAny>, name: &str) -> PyResult<[f64; 2]> {
    crate::convert::fixed::<2>(py, obj, name)
}

/// The blind analysis of a lightcurve, as ``tumble analyze`` does: its ``summary.json`` as a
/// dict (lists of numbers as float64 arrays, ``null`` as NaN inside them).
///
/// Frequencies are in cycles/hour and periods in hours, as the summary has them. ``block``
/// labels each point's block (night, telescope); with ``zero_point="auto"`` or ``"fit"`` each
/// block gets its own zero point. ``name`` and ``time_scale`` are reported in the summary as the
/// input's name and time scale.
#[pyfunction]
#[pyo3(signature = (t_days, mag, err = None, *, block = None, zero_point = "auto", order = 4, fmax_per_hour = None, fmin_per_hour = None, seed_peaks = 6, seed_per_hour = None, global_scan = false, global_fmax_per_hour = None, candidates = 10, b_over_a = None, c_over_a = None, semi_axes_km = None, published_period_hours = None, published_per_hour = None, name = "array", time_scale = "days"))]
#[allow(clippy::too_many_arguments)]
pub fn analyze(
    py: Python<'_>,
    t_days: &Bound<'_, PyAny>,
    mag: &Bound<'_, PyAny>,
    err: Option<&Bound<'_, PyAny>>,
    block: Option<&Bound<'_, PyAny>>,
    zero_point: &str,
    order: usize,
    fmax_per_hour: Option<f64>,
    fmin_per_hour: Option<f64>,
    seed_peaks: usize,
    seed_per_hour: Option<&Bound<'_, PyAny>>,
    global_scan: bool,
    global_fmax_per_hour: Option<f64>,
    candidates: usize,
    b_over_a: Option<&Bound<'_, PyAny>>,
    c_over_a: Option<&Bound<'_, PyAny>>,
    semi_axes_km: Option<&Bound<'_, PyAny>>,
    published_period_hours: Option<f64>,
    published_per_hour: Option<&Bound<'_, PyAny>>,
    name: &str,
    time_scale: &str,
) -> PyResult<Py<PyAny>> {
    let args = analysis_args(
        py,
        order,
        fmax_per_hour,
        fmin_per_hour,
        seed_peaks,
        seed_per_hour,
        global_scan,
        global_fmax_per_hour,
        candidates,
        b_over_a,
        c_over_a,
        semi_axes_km,
    )?;
    let options = args.options()?;
    let published = Published {
        period_hours: published_period_hours,
        pair_per_hour: published_per_hour
            .filter(|p| !p.is_none())
            .map(|p| pair(py, p, "published_per_hour"))
            .transpose()?,
    };
    published.validate().map_err(lib_err)?;
    let loaded = load(py, t_days, mag, err, block, zero_point, name, time_scale)?;
    let study = py
        .detach(|| {
            let data = FitData::from_series(&loaded.series)?;
            let report = tumble::analysis::analyze(&data, &options, &NoProgress)?;
            tumble::analysis::summarize(
                &loaded.series,
                data,
                report,
                &loaded.source,
                &options,
                &published,
                &NoProgress,
            )
        })
        .map_err(lib_err)?;
    report_to_py(py, &study.summary)
}

#[allow(clippy::too_many_arguments)]
fn analysis_args(
    py: Python<'_>,
    order: usize,
    fmax_per_hour: Option<f64>,
    fmin_per_hour: Option<f64>,
    seed_peaks: usize,
    seed_per_hour: Option<&Bound<'_, PyAny>>,
    global_scan: bool,
    global_fmax_per_hour: Option<f64>,
    candidates: usize,
    b_over_a: Option<&Bound<'_, PyAny>>,
    c_over_a: Option<&Bound<'_, PyAny>>,
    semi_axes_km: Option<&Bound<'_, PyAny>>,
) -> PyResult<AnalysisArgs> {
    Ok(AnalysisArgs {
        order,
        fmax_per_hour,
        fmin_per_hour,
        seed_peaks,
        seed_per_hour: match seed_per_hour {
            Some(s) if !s.is_none() => float_array(py, s, "seed_per_hour", true)?.0,
            _ => Vec::new(),
        },
        global_scan,
        global_fmax_per_hour,
        candidates,
        // `tumble analyze`'s defaults: any ratio from 0.1 to 1.
        b_over_a: match b_over_a {
            Some(r) if !r.is_none() => pair(py, r, "b_over_a")?,
            _ => [0.1, 1.0],
        },
        c_over_a: match c_over_a {
            Some(r) if !r.is_none() => pair(py, r, "c_over_a")?,
            _ => [0.1, 1.0],
        },
        semi_axes_km: semi_axes_km
            .filter(|s| !s.is_none())
            .map(|s| crate::convert::fixed::<3>(py, s, "semi_axes_km"))
            .transpose()?,
    })
}

fn law_of(name: &str) -> PyResult<LawPreset> {
    Ok(match name.to_ascii_lowercase().as_str() {
        "lommel-seeliger" => LawPreset::LommelSeeliger,
        "lambert" => LawPreset::Lambert,
        "hapke-c" => LawPreset::HapkeC,
        "hapke-s" => LawPreset::HapkeS,
        _ => {
            return Err(error(format!(
                "law must be \"lommel-seeliger\", \"lambert\", \"hapke-c\" or \"hapke-s\", got {name:?}"
            )));
        }
    })
}

/// The physical-model inversion of a lightcurve (a torque-free ellipsoid, its pole and phases
/// fitted), seeded by the blind analysis, as ``tumble invert`` does with a fixed geometry:
/// its ``solutions.json`` report as a dict.
///
/// The analysis options are ``analyze``'s. ``phase_deg`` fixes the phase angle (fitted when
/// ``None``); ``seed_hours`` adds seeds ``"MODE:P_PHI_L,P_PSI"`` in hours (``"PA:P"`` for a
/// principal-axis rotator); ``analysis_summary`` (a summary dict from ``analyze`` or its JSON
/// text) seeds from a prior analysis instead of running it; ``restart_above_reduced_chi2=None``
/// never restarts the search.
#[pyfunction]
#[pyo3(signature = (t_days, mag, err = None, *, block = None, zero_point = "auto", order = 4, fmax_per_hour = None, fmin_per_hour = None, seed_peaks = 6, seed_per_hour = None, global_scan = false, global_fmax_per_hour = None, candidates = 10, b_over_a = None, c_over_a = None, semi_axes_km = None, phase_deg = None, seeds = 200, search_seed = 1, noise_widths = 1.0, law = "lommel-seeliger", facet_resolution = 12, min_axis_ratio = tumble::inversion::DEFAULT_MIN_AXIS_RATIO, profiled = 1, random_starts = 24, fits_per_seed = 3, polished_per_model = 4, restart_above_reduced_chi2 = Some(tumble::inversion::RESTART_REDUCED_CHI2), seed_hours = None, lattice_seeds = false, alternative_seeds = 0, analysis_summary = None))]
#[allow(clippy::too_many_arguments)]
pub fn invert(
    py: Python<'_>,
    t_days: &Bound<'_, PyAny>,
    mag: &Bound<'_, PyAny>,
    err: Option<&Bound<'_, PyAny>>,
    block: Option<&Bound<'_, PyAny>>,
    zero_point: &str,
    order: usize,
    fmax_per_hour: Option<f64>,
    fmin_per_hour: Option<f64>,
    seed_peaks: usize,
    seed_per_hour: Option<&Bound<'_, PyAny>>,
    global_scan: bool,
    global_fmax_per_hour: Option<f64>,
    candidates: usize,
    b_over_a: Option<&Bound<'_, PyAny>>,
    c_over_a: Option<&Bound<'_, PyAny>>,
    semi_axes_km: Option<&Bound<'_, PyAny>>,
    phase_deg: Option<f64>,
    seeds: usize,
    search_seed: u64,
    noise_widths: f64,
    law: &str,
    facet_resolution: usize,
    min_axis_ratio: f64,
    profiled: usize,
    random_starts: usize,
    fits_per_seed: usize,
    polished_per_model: usize,
    restart_above_reduced_chi2: Option<f64>,
    seed_hours: Option<Vec<String>>,
    lattice_seeds: bool,
    alternative_seeds: usize,
    analysis_summary: Option<&Bound<'_, PyAny>>,
) -> PyResult<Py<PyAny>> {
    let preset = law_of(law)?;
    let opts = InversionOptions {
        phase_deg,
        noise_widths,
        seed: search_seed,
        law: preset.law(),
        facet_resolution,
        min_axis_ratio,
        profiled,
        random_starts,
        fits_per_seed,
        polished_per_model,
        restart_above_reduced_chi2,
        ..InversionOptions::default()
    };
    opts.validate().map_err(lib_err)?;
    if seeds == 0 {
        return Err(error("seeds must be at least 1"));
    }
    let extra: Vec<Seed> = seed_hours
        .unwrap_or_default()
        .iter()
        .map(|s| parse_seed_hours(s).map_err(|e| error(format!("seed_hours {s:?}: {e}"))))
        .collect::<PyResult<_>>()?;
    let prior = match analysis_summary {
        Some(a) if !a.is_none() => {
            let text = match a.cast::<PyString>() {
                Ok(s) => s.to_string(),
                Err(_) => {
                    // A summary dict (as `analyze` returns it, arrays and all): back to JSON.
                    let v = from_py(a, "analysis_summary")?;
                    v.to_string()
                }
            };
            Some(
                seeds_from_summary_json(&text, seeds)
                    .map_err(|e| error(format!("analysis_summary: {e}")))?,
            )
        }
        _ => None,
    };
    if prior.is_some() && (lattice_seeds || alternative_seeds > 0) {
        return Err(error(
            "lattice_seeds and alternative_seeds need the analysis, not analysis_summary",
        ));
    }
    let args = analysis_args(
        py,
        order,
        fmax_per_hour,
        fmin_per_hour,
        seed_peaks,
        seed_per_hour,
        global_scan,
        global_fmax_per_hour,
        candidates,
        b_over_a,
        c_over_a,
        semi_axes_km,
    )?;
    let options = args.options()?;
    let loaded = load(py, t_days, mag, err, block, zero_point, "array", "days")?;
    let report = py
        .detach(|| -> Result<InversionReport, String> {
            let s = |e: &dyn std::fmt::Display| e.to_string();
            let data = FitData::from_series(&loaded.series).map_err(|e| s(&e))?;
            let inv_data = InversionData::from_fit_data(&data).map_err(|e| s(&e))?;
            let (analysis, mut seeds) = match prior {
                Some(seeds) => (None, seeds),
                None => {
                    let report = tumble::analysis::analyze(&data, &options, &NoProgress)
                        .map_err(|e| s(&e))?;
                    let choice = SeedChoice {
                        ranked: seeds,
                        lattice: lattice_seeds,
                        alternative_per_lattice: alternative_seeds,
                    };
                    let seeds = seeds_from_analysis(&data, &report, &options, choice, &NoProgress)
                        .map_err(|e| s(&e))?;
                    (Some(report), seeds)
                }
            };
            seeds.extend(extra);
            if seeds.is_empty() {
                return Err(
                    "the blind analysis found no period to start the inversion from".into(),
                );
            }
            let t = std::time::Instant::now();
            let inv = tumble::inversion::invert(&inv_data, &seeds, &opts, &NoProgress)
                .map_err(|e| s(&e))?;
            let elapsed = t.elapsed().as_secs_f64();
            Ok(InversionReport::new(
                &inv,
                &inv_data,
                &seeds,
                analysis.as_ref().map(|r| r.verdict),
                preset.description(),
                elapsed,
            ))
        })
        .map_err(error)?;
    report_to_py(py, &report)
}

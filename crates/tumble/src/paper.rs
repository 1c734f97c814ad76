//! The paper's Section 3 (Samarasinha & Mueller) as data and as one library function: Table 1
//! (the eight cases), the four viewing geometries, Table 2 (which signatures the paper lists for
//! which cases), and [`run_study`], which regenerates every case on the built-in defaults.
//!
//! # The study, case by case
//!
//! Each case is a triaxial ellipsoid (tessellated with `8 RESOLUTION^2` facets) in the state
//! solved from its L-convention periods `(P_phi_L, P_psi)` (Table 1), seen at the case's geometry
//! at [`PHASE_DEG`] phase:
//!
//! 1. *ideal* lightcurves on an even 5-minute grid of `days` days, with Hapke C-type and (as a
//!    check that signatures do not depend on the law) Lambert scattering;
//! 2. their FFT power spectra (zero-padded 4x, Hann taper: the ideal curves have no noise, so the
//!    spectral floor is the window's leakage and the taper lowers it), cut at [`FMAX_CPD`], every
//!    combination up to order (2, 2) of the Table-1 states lying below it;
//! 3. simulated observations of the Hapke curve ([`ObservingRun::paper_section3`], seed
//!    `seed + k` for case `k`), and their dirty and CLEAN spectra;
//! 4. the peaks of the four spectra identified as combinations `n/P_phi_L + m/P_psi`.
//!
//! Peak selection differs by data kind because the floors differ: the ideal spectra keep every
//! non-alias peak above [`MIN_RELATIVE_POWER`] of the strongest (their floor is leakage, many
//! decades down); the dirty spectrum of the observations keeps non-alias peaks above 5% of the
//! strongest (window sidelobes of strong lines reach a few percent); the clean spectrum, whose
//! residual floor is the noise, keeps peaks above 2%.
//!
//! The library does no I/O: [`Study`] holds every number behind the tables and figures, and the
//! CLI writes them.

use serde::Serialize;

use crate::dynamics::report::StateReport;
use crate::dynamics::{Body, DynamicsError, Mode, Periods, SpinState};
use crate::geometry::{Geometry, GeometryError};
use crate::observing::{ObservingError, ObservingRun};
use crate::progress::{NoProgress, Progress};
use crate::rendering::{RenderError, RenderPath, Scene, even_times, render};
use crate::scattering::{HapkeParams, ScatteringLaw};
use crate::shapes::{Mesh, ShapeError};
use crate::signatures::{
    BaseFrequencies, Identification, IdentifiedPeak, IdentifyOptions, Label, SignatureError,
    identify,
};
use crate::spectra::{
    CleanOptions, FftOptions, FreqGrid, PeakOptions, SpectraError, SumMethod, Taper, clean,
    dirty_spectrum, fft_power_spectrum, find_peaks, find_peaks_with_noise,
};
use crate::timeseries::{TimeSeries, TimeSeriesError};

/// One of the paper's viewing geometries.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PaperGeometry {
    pub name: &'static str,
    /// Angle between M and the line of sight, deg.
    pub aspect_deg: f64,
    /// The Sun's position angle about the line of sight, measured from the sky projection of M, deg.
    pub sun_position_angle_deg: f64,
}

/// The four geometries (phase angle [`PHASE_DEG`] in all).
pub const GEOMETRIES: [PaperGeometry; 4] = [
    // M within a few degrees of the line of sight.
    geo("geo1", 3.0, 0.0),
    // M within a few degrees of perpendicular to it.
    geo("geo2", 87.0, 0.0),
    // The paper's "arbitrary" ones, not given numerically there.
    geo("geo3", 40.0, 30.0),
    geo("geo4", 65.0, 120.0),
];

const fn geo(name: &'static str, aspect_deg: f64, sun_position_angle_deg: f64) -> PaperGeometry {
    PaperGeometry {
        name,
        aspect_deg,
        sun_position_angle_deg,
    }
}

/// Phase angle of every case, deg.
pub const PHASE_DEG: f64 = 2.0;

/// A case of Table 1.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Case {
    /// `lam1` ... `sam4`.
    pub id: &'static str,
    pub mode: Mode,
    /// The case's number within its mode (1 to 4).
    pub number: u8,
    /// Shape 1 (6 x 5 x 3 km) or 2 (6 x 3.5 x 3 km).
    pub shape: u8,
    pub semi_axes_km: [f64; 3],
    pub p_phi_l_days: f64,
    pub p_psi_days: f64,
    /// Index into [`GEOMETRIES`].
    pub geometry: usize,
}

impl Case {
    pub fn geometry(&self) -> &'static PaperGeometry {
        &GEOMETRIES[self.geometry]
    }

    /// The spin state solved from the case's L-convention periods.
    pub fn state(&self) -> Result<SpinState, PaperError> {
        let wrap = |error| PaperError::State {
            case: self.id,
            error,
        };
        let body = Body::from_semi_axes_km(self.semi_axes_km).map_err(wrap)?;
        SpinState::from_periods_l(&body, self.mode, self.p_phi_l_days, self.p_psi_days)
            .map_err(wrap)
    }
}

#[allow(clippy::too_many_arguments)]
const fn case(
    id: &'static str,
    mode: Mode,
    number: u8,
    shape: u8,
    semi_axes_km: [f64; 3],
    p_phi_l_days: f64,
    p_psi_days: f64,
    geometry: usize,
) -> Case {
    Case {
        id,
        mode,
        number,
        shape,
        semi_axes_km,
        p_phi_l_days,
        p_psi_days,
        geometry,
    }
}

const SHAPE1: [f64; 3] = [6.0, 5.0, 3.0];
const SHAPE2: [f64; 3] = [6.0, 3.5, 3.0];

/// Table 1 of the paper: each pair of cases shares a shape and a state, and differs in geometry.
pub const CASES: [Case; 8] = [
    case("lam1", Mode::Lam, 1, 1, SHAPE1, 0.171, 0.493, 1),
    case("lam2", Mode::Lam, 2, 1, SHAPE1, 0.171, 0.493, 3),
    case("lam3", Mode::Lam, 3, 2, SHAPE2, 0.317, 0.377, 1),
    case("lam4", Mode::Lam, 4, 2, SHAPE2, 0.317, 0.377, 2),
    case("sam1", Mode::Sam, 1, 1, SHAPE1, 0.317, 0.692, 0),
    case("sam2", Mode::Sam, 2, 1, SHAPE1, 0.317, 0.692, 1),
    case("sam3", Mode::Sam, 3, 2, SHAPE2, 0.171, 0.613, 2),
    case("sam4", Mode::Sam, 4, 2, SHAPE2, 0.171, 0.613, 3),
];

/// One distinct state of Table 1 with the cases that share it.
#[derive(Debug, Clone, PartialEq)]
pub struct Table1State {
    pub mode: Mode,
    pub semi_axes_km: [f64; 3],
    pub p_phi_l_days: f64,
    pub p_psi_days: f64,
    /// e.g. `"LAM cases 1, 2"`.
    pub cases: String,
}

/// The distinct states of Table 1 (four), in the order of [`CASES`].
pub fn table1_states() -> Vec<Table1State> {
    let mut out: Vec<(Table1State, Vec<u8>)> = Vec::new();
    for c in &CASES {
        let same = |s: &Table1State| {
            s.mode == c.mode
                && s.semi_axes_km == c.semi_axes_km
                && s.p_phi_l_days == c.p_phi_l_days
                && s.p_psi_days == c.p_psi_days
        };
        match out.iter_mut().find(|(s, _)| same(s)) {
            Some((_, numbers)) => numbers.push(c.number),
            None => out.push((
                Table1State {
                    mode: c.mode,
                    semi_axes_km: c.semi_axes_km,
                    p_phi_l_days: c.p_phi_l_days,
                    p_psi_days: c.p_psi_days,
                    cases: String::new(),
                },
                vec![c.number],
            )),
        }
    }
    out.into_iter()
        .map(|(mut s, numbers)| {
            s.cases = format!("{} cases {}", s.mode, join(&numbers));
            s
        })
        .collect()
}

/// A state of Table 1 as `tumble table1 --json` writes it: the state solved from the row's
/// periods ([`StateReport`], flattened in) with the row's cases and semi-axes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Table1Report {
    /// e.g. `"LAM cases 1, 2"`.
    pub cases: String,
    pub semi_axes_km: [f64; 3],
    #[serde(flatten)]
    pub state: StateReport,
}

impl Table1Report {
    /// The report of `row` in its solved state.
    pub fn new(row: &Table1State, state: &SpinState) -> Table1Report {
        Table1Report {
            cases: row.cases.clone(),
            semi_axes_km: row.semi_axes_km,
            state: StateReport::new(state),
        }
    }
}

/// A row of the paper's Table 2: a signature and the cases where the paper lists it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Table2Row {
    pub label: Label,
    pub signature: &'static str,
    pub lam_cases: &'static [u8],
    pub sam_cases: &'static [u8],
}

impl Table2Row {
    /// The paper's cases of one mode.
    pub fn cases(&self, mode: Mode) -> &'static [u8] {
        match mode {
            Mode::Lam => self.lam_cases,
            Mode::Sam => self.sam_cases,
        }
    }
}

/// The paper's Table 2.
pub const TABLE2: [Table2Row; 6] = [
    t2(Label::A, "1/P_phi_L = 1/P_phi_S - 1/P_psi", &[2, 3, 4], &[]),
    t2(
        Label::B,
        "2/P_phi_L = 2/P_phi_S - 2/P_psi",
        &[1, 2, 3, 4],
        &[2, 3, 4],
    ),
    t2(Label::C, "2/P_psi", &[], &[1, 2]),
    t2(
        Label::D,
        "1/P_phi_L + 1/P_psi = 1/P_phi_S",
        &[],
        &[1, 2, 3, 4],
    ),
    t2(
        Label::E,
        "2/P_phi_L + 2/P_psi = 2/P_phi_S",
        &[1, 2, 3],
        &[2],
    ),
    t2(
        Label::F,
        "1/P_phi_L + 2/P_psi = 1/P_phi_S + 1/P_psi",
        &[2, 4],
        &[],
    ),
];

const fn t2(
    label: Label,
    signature: &'static str,
    lam_cases: &'static [u8],
    sam_cases: &'static [u8],
) -> Table2Row {
    Table2Row {
        label,
        signature,
        lam_cases,
        sam_cases,
    }
}

/// Spectra go up to this frequency, c/d (every combination up to (2,2) of the Table-1 states).
pub const FMAX_CPD: f64 = 20.0;
/// Peaks of the ideal spectra below this fraction of the strongest one are not tabulated.
pub const MIN_RELATIVE_POWER: f64 = 1e-3;
/// Peaks of the dirty spectrum of the observations below this fraction are not tabulated.
const MIN_RELATIVE_POWER_DIRTY: f64 = 0.05;
/// Peaks of the clean spectrum of the observations below this fraction are not tabulated.
const MIN_RELATIVE_POWER_CLEAN: f64 = 0.02;
/// Ellipsoid tessellation resolution (8 n^2 facets).
pub const RESOLUTION: usize = 32;
/// Cadence of the ideal lightcurves, days (5 minutes).
pub const CADENCE_DAYS: f64 = 5.0 / 1440.0;
/// Shortest `days`: the spectra need a few cycles of the longest Table-1 period (0.692 d).
pub const DAYS_MIN: f64 = 2.0;
/// Longest `days`: the ideal lightcurves hold 288 points a day at the 5-minute cadence, and
/// every case keeps them with their spectra in memory; 1000 days is 288,000 points a case, the
/// paper uses 30.
pub const DAYS_MAX: f64 = 1000.0;
/// Relative tolerance of the fast (NUFFT) sums of the dirty and clean spectra.
const SUM_REL_TOL: f64 = 1e-9;

/// Why the study could not run. Each message is whole (the inner error is in it, not a
/// `source`), as the CLI prints the chain.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PaperError {
    #[error("days must be between {min} and {max}, got {days}")]
    DaysOutOfRange { days: f64, min: f64, max: f64 },
    #[error("{case}: state: {error}")]
    State {
        case: &'static str,
        error: DynamicsError,
    },
    #[error("{case}: {error}")]
    Shape {
        case: &'static str,
        error: ShapeError,
    },
    #[error("{case}: {error}")]
    Geometry {
        case: &'static str,
        error: GeometryError,
    },
    #[error("{case}: {error}")]
    Render {
        case: &'static str,
        error: RenderError,
    },
    #[error("{case}: {error}")]
    TimeSeries {
        case: &'static str,
        error: TimeSeriesError,
    },
    #[error("{case}: {error}")]
    Spectra {
        case: &'static str,
        error: SpectraError,
    },
    #[error("{case}: {error}")]
    Signatures {
        case: &'static str,
        error: SignatureError,
    },
    #[error("{case}: {error}")]
    Observing {
        case: &'static str,
        error: ObservingError,
    },
    #[error("{case}: view: {error}")]
    View {
        case: &'static str,
        error: crate::view::ViewError,
    },
}

/// Check a study length, days.
pub fn check_days(days: f64) -> Result<(), PaperError> {
    if days.is_finite() && (DAYS_MIN..=DAYS_MAX).contains(&days) {
        Ok(())
    } else {
        Err(PaperError::DaysOutOfRange {
            days,
            min: DAYS_MIN,
            max: DAYS_MAX,
        })
    }
}

/// The four kinds of data whose peaks are identified, in this order in [`CaseResult::identified`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum DataKind {
    Ideal,
    IdealLambert,
    SimulatedDirty,
    SimulatedClean,
}

impl DataKind {
    /// The name in tables (`ideal`, `ideal-lambert`, `simulated-dirty`, `simulated-clean`).
    pub fn as_str(self) -> &'static str {
        match self {
            DataKind::Ideal => "ideal",
            DataKind::IdealLambert => "ideal-lambert",
            DataKind::SimulatedDirty => "simulated-dirty",
            DataKind::SimulatedClean => "simulated-clean",
        }
    }
}

/// The identified peaks of one spectrum.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Identified {
    pub data: DataKind,
    pub peaks: Vec<IdentifiedPeak>,
}

/// The simulated observations of a case.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Observations {
    pub time_days: Vec<f64>,
    pub mag: Vec<f64>,
    pub mag_err: Option<Vec<f64>>,
}

/// Everything computed for one case.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CaseResult {
    pub case: Case,
    pub periods: Periods,
    pub k2: f64,
    /// The ideal (Hapke) lightcurve.
    pub ideal_time_days: Vec<f64>,
    pub ideal_mag: Vec<f64>,
    /// The FFT power spectra of the ideal lightcurves up to [`FMAX_CPD`] (one grid), mag^2.
    pub ideal_freq_cpd: Vec<f64>,
    pub ideal_power: Vec<f64>,
    pub lambert_power: Vec<f64>,
    pub observed: Observations,
    /// The dirty and clean spectra of the observations (one grid), mag^2.
    pub clean_freq_cpd: Vec<f64>,
    pub dirty_power: Vec<f64>,
    pub clean_power: Vec<f64>,
    /// Identified peaks of the four spectra, in the order of [`DataKind`].
    pub identified: Vec<Identified>,
    /// The interactive view of the ideal (Hapke) lightcurve (not serialised with the results:
    /// it is the page's data, written as its own file).
    #[serde(skip)]
    pub view: crate::view::ViewData,
}

impl CaseResult {
    /// The identified peaks of one data kind.
    pub fn peaks(&self, data: DataKind) -> &[IdentifiedPeak] {
        self.identified
            .iter()
            .find(|i| i.data == data)
            .map_or(&[], |i| &i.peaks)
    }

    /// The strongest peak of `data` named with `label`, if any.
    pub fn labelled(&self, data: DataKind, label: Label) -> Option<&IdentifiedPeak> {
        self.peaks(data).iter().find(|p| has_label(p, label))
    }
}

fn has_label(p: &IdentifiedPeak, label: Label) -> bool {
    matches!(&p.identification, Identification::Named(c) if c.label == Some(label))
}

/// The whole study.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Study {
    pub days: f64,
    /// Case `k` of [`CASES`] uses seed `seed + k`.
    pub seed: u64,
    pub cases: Vec<CaseResult>,
}

/// A row of the comparison with the paper's Table 2: for one label and data kind, the case
/// numbers (within each mode) in which the label was identified, beside the paper's.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Table2Comparison {
    pub row: Table2Row,
    pub data: DataKind,
    pub lam_cases: Vec<u8>,
    pub sam_cases: Vec<u8>,
}

/// A case found here but not listed by the paper, with the label's relative power there.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ExtraCase {
    pub case: u8,
    pub relative_power: f64,
}

/// Where the ideal spectra and the paper's Table 2 disagree for one label and mode.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Table2Difference {
    pub label: Label,
    pub mode: Mode,
    pub extra: Vec<ExtraCase>,
    pub missing: Vec<u8>,
    /// A reason specific to this label, if there is one beyond the general one (the paper
    /// lists what it judged prominent, here every peak above [`MIN_RELATIVE_POWER`] counts).
    pub reason: Option<&'static str>,
}

impl Study {
    /// For each row of Table 2 and each of ideal, ideal-lambert and simulated-clean data.
    pub fn table2_comparison(&self) -> Vec<Table2Comparison> {
        let mut out = Vec::new();
        for row in TABLE2 {
            for data in [
                DataKind::Ideal,
                DataKind::IdealLambert,
                DataKind::SimulatedClean,
            ] {
                let with = |mode| self.cases_with(mode, data, row.label);
                out.push(Table2Comparison {
                    row,
                    data,
                    lam_cases: with(Mode::Lam),
                    sam_cases: with(Mode::Sam),
                });
            }
        }
        out
    }

    /// The case numbers of `mode` whose `data` has a peak named `label`.
    pub fn cases_with(&self, mode: Mode, data: DataKind, label: Label) -> Vec<u8> {
        self.cases
            .iter()
            .filter(|r| r.case.mode == mode && r.labelled(data, label).is_some())
            .map(|r| r.case.number)
            .collect()
    }

    /// The differences between the ideal spectra and the paper's Table 2 (only labels and modes
    /// that differ).
    pub fn table2_differences(&self) -> Vec<Table2Difference> {
        let mut out = Vec::new();
        for row in TABLE2 {
            for mode in [Mode::Lam, Mode::Sam] {
                let paper = row.cases(mode);
                let ours = self.cases_with(mode, DataKind::Ideal, row.label);
                let extra: Vec<ExtraCase> = self
                    .cases
                    .iter()
                    .filter(|r| r.case.mode == mode && !paper.contains(&r.case.number))
                    .filter_map(|r| {
                        let p = r.labelled(DataKind::Ideal, row.label)?;
                        Some(ExtraCase {
                            case: r.case.number,
                            relative_power: p.relative_power,
                        })
                    })
                    .collect();
                let missing: Vec<u8> = paper
                    .iter()
                    .copied()
                    .filter(|c| !ours.contains(c))
                    .collect();
                if !extra.is_empty() || !missing.is_empty() {
                    out.push(Table2Difference {
                        label: row.label,
                        mode,
                        extra,
                        missing,
                        reason: reason(row.label, mode),
                    });
                }
            }
        }
        out
    }
}

/// A reason for a difference of one label, beyond the general one.
fn reason(label: Label, mode: Mode) -> Option<&'static str> {
    match (label, mode) {
        // (n_l, m_l) = (1, 1) in LAM; (1, 0) and (1, 2), i.e. m_s = -1 and 1, in SAM.
        (Label::D, Mode::Lam) | (Label::A, Mode::Sam) | (Label::F, Mode::Sam) => Some(
            "The ellipsoid's half-turn symmetry about the circulating axis forbids odd m in that convention (L for LAM, S for SAM), so this combination cannot appear for an ellipsoid.",
        ),
        _ => None,
    }
}

/// `1, 2, 3`.
pub fn join(v: &[u8]) -> String {
    v.iter().map(u8::to_string).collect::<Vec<_>>().join(", ")
}

/// Run every case of Table 1 for `days` days (see the module docs); `progress` counts cases.
pub fn run_study(days: f64, seed: u64, progress: &dyn Progress) -> Result<Study, PaperError> {
    check_days(days)?;
    progress.start(CASES.len() as u64);
    let mut cases = Vec::with_capacity(CASES.len());
    for k in 0..CASES.len() {
        cases.push(run_case(k, days, seed)?);
        progress.advance(1);
    }
    Ok(Study { days, seed, cases })
}

/// Peaks of an ideal spectrum worth tabulating, as (frequency, power).
fn ideal_peaks(
    grid: &FreqGrid,
    power: &[f64],
    span_days: f64,
) -> Result<Vec<(f64, f64)>, SpectraError> {
    let peaks = find_peaks(grid, power, None, &peak_options(span_days))?;
    let top = peaks.iter().map(|p| p.power).fold(0.0, f64::max);
    Ok(peaks
        .iter()
        .filter(|p| p.alias_of.is_none() && p.power >= MIN_RELATIVE_POWER * top)
        .map(|p| (p.freq_cpd, p.power))
        .collect())
}

fn peak_options(span_days: f64) -> PeakOptions {
    PeakOptions {
        min_snr: 3.0,
        max_peaks: 40,
        ..PeakOptions::for_span(span_days)
    }
}

/// Case `k` of [`CASES`].
fn run_case(k: usize, days: f64, seed: u64) -> Result<CaseResult, PaperError> {
    let c = CASES[k];
    let id = c.id;
    let state = c.state()?;
    let mesh = Mesh::ellipsoid(c.semi_axes_km, RESOLUTION)
        .map_err(|error| PaperError::Shape { case: id, error })?;
    let g = c.geometry();
    let geometry = Geometry::from_angles(
        g.aspect_deg.to_radians(),
        PHASE_DEG.to_radians(),
        g.sun_position_angle_deg.to_radians(),
    )
    .map_err(|error| PaperError::Geometry { case: id, error })?;
    let sp = |error| PaperError::Spectra { case: id, error };
    let ts = |error| PaperError::TimeSeries { case: id, error };
    let sig = |error| PaperError::Signatures { case: id, error };

    let times = even_times(0.0, days - CADENCE_DAYS, CADENCE_DAYS);
    let hapke = ScatteringLaw::Hapke(HapkeParams::c_type());
    let lambert = ScatteringLaw::Lambert { albedo: 0.1 };
    let lightcurve = |law: &ScatteringLaw| {
        let scene = Scene {
            mesh: &mesh,
            state: &state,
            geometry: &geometry,
            law,
        };
        render(&scene, &times, RenderPath::Fast, &NoProgress)
            .map_err(|error| PaperError::Render { case: id, error })
    };
    let lc = lightcurve(&hapke)?;
    let view = crate::view::ViewData::new(
        &format!("{id} ({})", c.mode),
        &mesh,
        &state,
        &geometry,
        &hapke,
        &lc,
    )
    .map_err(|error| PaperError::View { case: id, error })?;
    let lc_l = lightcurve(&lambert)?;
    let ideal = TimeSeries::new(times.clone(), lc.mag.clone(), None).map_err(ts)?;
    let ideal_l = TimeSeries::new(times.clone(), lc_l.mag.clone(), None).map_err(ts)?;
    let fft_opts = FftOptions {
        zero_pad_factor: 4,
        taper: Taper::Hann,
        ..FftOptions::default()
    };
    let ps = fft_power_spectrum(&ideal, &fft_opts).map_err(sp)?;
    let ps_l = fft_power_spectrum(&ideal_l, &fft_opts).map_err(sp)?;
    let keep = (0..ps.grid.n())
        .filter(|&i| ps.grid.freq_cpd(i) <= FMAX_CPD)
        .count();
    let grid = FreqGrid::new(ps.grid.f0_cpd(), ps.grid.df_cpd(), keep).map_err(sp)?;
    let span = ideal.span_days();
    let base = BaseFrequencies::from_periods(&state.periods());
    let id_opts = IdentifyOptions::for_resolution(1.0 / span);
    let mut identified = Vec::with_capacity(4);
    let mut push = |data, peaks: &[(f64, f64)], opts: &IdentifyOptions| {
        identified.push(Identified {
            data,
            peaks: identify(peaks, &base, opts).map_err(sig)?,
        });
        Ok::<(), PaperError>(())
    };
    let peaks = ideal_peaks(&grid, &ps.power()[..keep], span).map_err(sp)?;
    push(DataKind::Ideal, &peaks, &id_opts)?;
    let peaks = ideal_peaks(&grid, &ps_l.power()[..keep], span).map_err(sp)?;
    push(DataKind::IdealLambert, &peaks, &id_opts)?;

    // Simulated observations and their spectra.
    let observed = ObservingRun::paper_section3(seed + k as u64)
        .apply(&ideal)
        .map_err(|error| PaperError::Observing { case: id, error })?;
    let method = SumMethod::Fast {
        rel_tol: SUM_REL_TOL,
    };
    let copts = CleanOptions {
        fmax_cpd: FMAX_CPD,
        method,
        ..CleanOptions::default()
    };
    let cr = clean(&observed, &copts, &NoProgress).map_err(sp)?;
    let ospan = observed.span_days();
    let ogrid = cr.grid;
    let oid = IdentifyOptions::for_resolution(1.0 / ospan);
    let dirty_peaks = {
        let d = dirty_spectrum(&observed, &ogrid, method).map_err(sp)?;
        let peaks = find_peaks(
            &ogrid,
            &d.power(),
            Some((&cr.window.grid, &cr.window.power())),
            &peak_options(ospan),
        )
        .map_err(sp)?;
        let top = peaks.iter().map(|p| p.power).fold(0.0, f64::max);
        peaks
            .iter()
            .filter(|p| p.alias_of.is_none() && p.power >= MIN_RELATIVE_POWER_DIRTY * top)
            .map(|p| (p.freq_cpd, p.power))
            .collect::<Vec<_>>()
    };
    push(DataKind::SimulatedDirty, &dirty_peaks, &oid)?;
    let clean_peaks = {
        let peaks = find_peaks_with_noise(
            &ogrid,
            &cr.clean_power,
            &cr.noise_floor(),
            None,
            &peak_options(ospan),
        )
        .map_err(sp)?;
        let top = peaks.iter().map(|p| p.power).fold(0.0, f64::max);
        peaks
            .iter()
            .filter(|p| p.power >= MIN_RELATIVE_POWER_CLEAN * top)
            .map(|p| (p.freq_cpd, p.power))
            .collect::<Vec<_>>()
    };
    push(DataKind::SimulatedClean, &clean_peaks, &oid)?;

    Ok(CaseResult {
        case: c,
        periods: state.periods(),
        k2: state.k2(),
        ideal_time_days: times,
        ideal_mag: lc.mag,
        ideal_freq_cpd: grid.freqs_cpd(),
        ideal_power: ps.power()[..keep].to_vec(),
        lambert_power: ps_l.power()[..keep].to_vec(),
        observed: Observations {
            time_days: observed.t_days().to_vec(),
            mag: observed.mag().to_vec(),
            mag_err: observed.mag_err().map(<[f64]>::to_vec),
        },
        clean_freq_cpd: ogrid.freqs_cpd(),
        dirty_power: cr.dirty_power,
        clean_power: cr.clean_power,
        identified,
        view,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn days_bounds_are_typed_errors() {
        for days in [1.9, 1000.5, f64::NAN, f64::INFINITY, -3.0] {
            assert!(
                matches!(
                    run_study(days, 1, &NoProgress),
                    Err(PaperError::DaysOutOfRange { .. })
                ),
                "{days}"
            );
        }
        assert_eq!(
            check_days(-3.0).unwrap_err().to_string(),
            "days must be between 2 and 1000, got -3"
        );
        assert!(check_days(2.0).is_ok() && check_days(1000.0).is_ok());
    }

    /// The states of Table 1 meet their L-convention periods, and eq (10) ties P_phi_S to them
    /// (an independent relation: `1/P_phi_S = 1/P_phi_L + 1/P_psi`).
    #[test]
    fn table1_states_meet_their_periods() {
        const TOL: f64 = 1e-10;
        for c in &CASES {
            let p = c.state().unwrap().periods();
            assert!((p.phi_l_days - c.p_phi_l_days).abs() < TOL, "{}", c.id);
            assert!((p.psi_days - c.p_psi_days).abs() < TOL, "{}", c.id);
            let phi_s = 1.0 / (1.0 / c.p_phi_l_days + 1.0 / c.p_psi_days);
            assert!((p.phi_s_days - phi_s).abs() < TOL, "{}", c.id);
        }
    }

    #[test]
    fn table1_groups_the_cases_in_pairs() {
        let s = table1_states();
        let names: Vec<&str> = s.iter().map(|s| s.cases.as_str()).collect();
        assert_eq!(
            names,
            [
                "LAM cases 1, 2",
                "LAM cases 3, 4",
                "SAM cases 1, 2",
                "SAM cases 3, 4"
            ]
        );
        assert_eq!(s[3].semi_axes_km, [6.0, 3.5, 3.0]);
        assert_eq!((s[3].p_phi_l_days, s[3].p_psi_days), (0.171, 0.613));
    }

    /// The row's labels sit beside the state's own keys (flattened), which carry its values.
    #[test]
    fn a_table1_report_labels_the_state_report() {
        let row = &table1_states()[2];
        let body = Body::from_semi_axes_km(row.semi_axes_km).unwrap();
        let st =
            SpinState::from_periods_l(&body, row.mode, row.p_phi_l_days, row.p_psi_days).unwrap();
        let v = serde_json::to_value(Table1Report::new(row, &st)).unwrap();
        assert_eq!(v["cases"], "SAM cases 1, 2");
        assert_eq!(v["semi_axes_km"], serde_json::json!(row.semi_axes_km));
        assert_eq!(v["mode"], "SAM");
        assert_eq!(v["m2e_km2"].as_f64(), Some(st.m2e_km2()));
        assert_eq!(
            v["periods_days"]["psi_s"].as_f64(),
            Some(st.periods().psi_days)
        );
        assert!(v.get("principal_axis").is_none(), "{v}");
    }

    /// The selection rule (odd m forbidden for an ellipsoid in the circulating convention) is the
    /// reason given for exactly the labels with odd m_L (LAM) or odd m_S = m_L - n_L (SAM).
    #[test]
    fn reasons_follow_the_selection_rule() {
        for (label, n, m) in Label::ALL {
            for mode in [Mode::Lam, Mode::Sam] {
                let odd = match mode {
                    Mode::Lam => m % 2 != 0,
                    Mode::Sam => (m - n) % 2 != 0,
                };
                assert_eq!(reason(label, mode).is_some(), odd, "{label} {mode}");
            }
        }
    }
}

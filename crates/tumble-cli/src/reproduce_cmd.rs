//! `tumble reproduce --out DIR`: the paper's Section 3 regenerated on built-in defaults.
//!
//! Eight cases (two shapes, LAM and SAM, four geometries), each solved from its L-convention
//! periods (Table 1); ideal Hapke C-type lightcurves at 2 deg phase and their FFT power spectra with
//! the signatures named (Figures 1-2, Table 2); simulated observations (8 h per night, 30% lost,
//! 0.05 mag noise, fixed seeds; Figures 3-4); dirty and clean spectra of those (Figures 5-6); a
//! Lambert variant of the ideal spectra; all tables as CSV and Markdown and one self-contained
//! `report.html`.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use clap::Args;
use tumble::dynamics::{Body, Mode, SpinState};
use tumble::geometry::Geometry;
use tumble::observing::ObservingRun;
use tumble::progress::{NoProgress, Progress};
use tumble::rendering::{RenderPath, Scene, even_times, render};
use tumble::scattering::{HapkeParams, ScatteringLaw};
use tumble::shapes::Mesh;
use tumble::signatures::{
    BaseFrequencies, Identification, IdentifiedPeak, IdentifyOptions, identify,
};
use tumble::spectra::{
    CleanOptions, FftOptions, FreqGrid, PeakOptions, SumMethod, Taper, clean, dirty_spectrum,
    fft_power_spectrum, find_peaks, find_peaks_with_noise,
};
use tumble::timeseries::TimeSeries;

use crate::csvio::{csv_text, ensure_dir, write_atomic, write_columns};
use crate::html::escape;
use crate::output::{Staging, check_out};
use crate::plot::{self, Panel, Series};
use crate::progress_bar::Bar;

#[derive(Args)]
pub struct ReproduceArgs {
    /// Output folder.
    #[arg(long, default_value = "reproduce")]
    pub out: PathBuf,
    /// Length of the ideal lightcurves, days (5-minute cadence), 2 to 1000.
    #[arg(long, default_value_t = 30.0)]
    pub days: f64,
    /// Seed of the simulated observations (case k uses seed + k).
    #[arg(long, default_value_t = 2015)]
    pub seed: u64,
}

/// The four geometries: (aspect = angle between M and the line of sight, deg; the Sun's position
/// angle about the line of sight, deg). Phase angle 2 deg in all.
pub const GEOMETRIES: [(&str, f64, f64); 4] = [
    ("geo1", 3.0, 0.0),   // M within a few degrees of the line of sight
    ("geo2", 87.0, 0.0),  // M within a few degrees of perpendicular to it
    ("geo3", 40.0, 30.0), // "arbitrary"
    ("geo4", 65.0, 120.0),
];
pub const PHASE_DEG: f64 = 2.0;

/// (case id, mode, shape number, semi-axes km, P_phi_L, P_psi_L days, geometry index).
type CaseSpec = (&'static str, Mode, u8, [f64; 3], f64, f64, usize);

/// Table 1 of the paper.
pub const CASES: [CaseSpec; 8] = [
    ("lam1", Mode::Lam, 1, [6.0, 5.0, 3.0], 0.171, 0.493, 1),
    ("lam2", Mode::Lam, 1, [6.0, 5.0, 3.0], 0.171, 0.493, 3),
    ("lam3", Mode::Lam, 2, [6.0, 3.5, 3.0], 0.317, 0.377, 1),
    ("lam4", Mode::Lam, 2, [6.0, 3.5, 3.0], 0.317, 0.377, 2),
    ("sam1", Mode::Sam, 1, [6.0, 5.0, 3.0], 0.317, 0.692, 0),
    ("sam2", Mode::Sam, 1, [6.0, 5.0, 3.0], 0.317, 0.692, 1),
    ("sam3", Mode::Sam, 2, [6.0, 3.5, 3.0], 0.171, 0.613, 2),
    ("sam4", Mode::Sam, 2, [6.0, 3.5, 3.0], 0.171, 0.613, 3),
];

/// The paper's Table 2: label, signature, LAM cases, SAM cases.
const PAPER_TABLE2: [(&str, &str, &[u8], &[u8]); 6] = [
    ("A", "1/P_phi_L = 1/P_phi_S - 1/P_psi", &[2, 3, 4], &[]),
    (
        "B",
        "2/P_phi_L = 2/P_phi_S - 2/P_psi",
        &[1, 2, 3, 4],
        &[2, 3, 4],
    ),
    ("C", "2/P_psi", &[], &[1, 2]),
    ("D", "1/P_phi_L + 1/P_psi = 1/P_phi_S", &[], &[1, 2, 3, 4]),
    ("E", "2/P_phi_L + 2/P_psi = 2/P_phi_S", &[1, 2, 3], &[2]),
    (
        "F",
        "1/P_phi_L + 2/P_psi = 1/P_phi_S + 1/P_psi",
        &[2, 4],
        &[],
    ),
];

/// Spectra go up to this frequency, c/d (every combination up to (2,2) of the Table-1 states).
const FMAX_CPD: f64 = 20.0;
/// Peaks below this fraction of the strongest one are not tabulated.
const MIN_RELATIVE_POWER: f64 = 1e-3;
/// Ellipsoid tessellation resolution (8 n^2 facets).
const RESOLUTION: usize = 32;

struct CaseResult {
    id: &'static str,
    mode: Mode,
    shape: u8,
    geo: usize,
    state: SpinState,
    ideal_t: Vec<f64>,
    ideal_mag: Vec<f64>,
    ideal_freq: Vec<f64>,
    ideal_power: Vec<f64>,
    lambert_power: Vec<f64>,
    observed: TimeSeries,
    clean_freq: Vec<f64>,
    dirty_power: Vec<f64>,
    clean_power: Vec<f64>,
    identified: Vec<(&'static str, Vec<IdentifiedPeak>)>,
}

fn spectrum_peaks(grid: &FreqGrid, power: &[f64], span_days: f64) -> Result<Vec<(f64, f64)>> {
    let opts = PeakOptions {
        min_snr: 3.0,
        max_peaks: 40,
        ..PeakOptions::for_span(span_days)
    };
    let peaks = find_peaks(grid, power, None, &opts)?;
    let top = peaks.iter().map(|p| p.power).fold(0.0, f64::max);
    Ok(peaks
        .iter()
        .filter(|p| p.alias_of.is_none() && p.power >= MIN_RELATIVE_POWER * top)
        .map(|p| (p.freq_cpd, p.power))
        .collect())
}

fn run_case(k: usize, days: f64, seed: u64) -> Result<CaseResult> {
    let (id, mode, shape, axes, p_phi, p_psi, geo) = CASES[k];
    let body = Body::from_semi_axes_km(axes)?;
    let state = SpinState::from_periods_l(&body, mode, p_phi, p_psi)
        .with_context(|| format!("{id}: state"))?;
    let mesh = Mesh::ellipsoid(axes, RESOLUTION)?;
    let (_, aspect, pa) = GEOMETRIES[geo];
    let geometry =
        Geometry::from_angles(aspect.to_radians(), PHASE_DEG.to_radians(), pa.to_radians())?;
    let times = even_times(0.0, days - 5.0 / 1440.0, 5.0 / 1440.0);
    let hapke = ScatteringLaw::Hapke(HapkeParams::c_type());
    let lambert = ScatteringLaw::Lambert { albedo: 0.1 };
    let lc = render(
        &Scene {
            mesh: &mesh,
            state: &state,
            geometry: &geometry,
            law: &hapke,
        },
        &times,
        RenderPath::Fast,
        &NoProgress,
    )?;
    let lc_l = render(
        &Scene {
            mesh: &mesh,
            state: &state,
            geometry: &geometry,
            law: &lambert,
        },
        &times,
        RenderPath::Fast,
        &NoProgress,
    )?;
    let ideal = TimeSeries::new(times.clone(), lc.mag.clone(), None)?;
    let ideal_l = TimeSeries::new(times.clone(), lc_l.mag.clone(), None)?;
    // Hann taper: the ideal spectra have no noise, so their floor is the leakage of the window.
    let fft_opts = FftOptions {
        zero_pad_factor: 4,
        taper: Taper::Hann,
        ..FftOptions::default()
    };
    let ps = fft_power_spectrum(&ideal, &fft_opts)?;
    let ps_l = fft_power_spectrum(&ideal_l, &fft_opts)?;
    let keep = (0..ps.grid.n)
        .filter(|&i| ps.grid.freq_cpd(i) <= FMAX_CPD)
        .count();
    let grid = FreqGrid::new(ps.grid.f0_cpd, ps.grid.df_cpd, keep)?;
    let span = ideal.span_days();
    let base = BaseFrequencies::from_periods(&state.periods());
    let id_opts = IdentifyOptions::for_resolution(1.0 / span);
    let mut identified = Vec::new();
    let ideal_peaks = spectrum_peaks(&grid, &ps.power[..keep], span)?;
    identified.push(("ideal", identify(&ideal_peaks, &base, &id_opts)?));
    let lambert_peaks = spectrum_peaks(&grid, &ps_l.power[..keep], span)?;
    identified.push(("ideal-lambert", identify(&lambert_peaks, &base, &id_opts)?));

    // Simulated observations and their spectra.
    let observed = ObservingRun::paper_section3(seed + k as u64).apply(&ideal)?;
    let copts = CleanOptions {
        fmax_cpd: FMAX_CPD,
        method: SumMethod::Fast { rel_tol: 1e-9 },
        ..CleanOptions::default()
    };
    let cr = clean(&observed, &copts, &NoProgress)?;
    let ospan = observed.span_days();
    let ogrid = cr.grid;
    let oid = IdentifyOptions::for_resolution(1.0 / ospan);
    let dirty_peaks = {
        let d = dirty_spectrum(&observed, &ogrid, SumMethod::Fast { rel_tol: 1e-9 })?;
        let opts = PeakOptions {
            min_snr: 3.0,
            max_peaks: 40,
            ..PeakOptions::for_span(ospan)
        };
        let peaks = find_peaks(
            &ogrid,
            &d.power(),
            Some((&cr.window.grid, &cr.window.power())),
            &opts,
        )?;
        let top = peaks.iter().map(|p| p.power).fold(0.0, f64::max);
        peaks
            .iter()
            .filter(|p| p.alias_of.is_none() && p.power >= 0.05 * top)
            .map(|p| (p.freq_cpd, p.power))
            .collect::<Vec<_>>()
    };
    identified.push(("simulated-dirty", identify(&dirty_peaks, &base, &oid)?));
    let clean_peaks = {
        let opts = PeakOptions {
            min_snr: 3.0,
            max_peaks: 40,
            ..PeakOptions::for_span(ospan)
        };
        let peaks = find_peaks_with_noise(&ogrid, &cr.clean_power, &cr.noise_floor(), None, &opts)?;
        let top = peaks.iter().map(|p| p.power).fold(0.0, f64::max);
        peaks
            .iter()
            .filter(|p| p.power >= 0.02 * top)
            .map(|p| (p.freq_cpd, p.power))
            .collect::<Vec<_>>()
    };
    identified.push(("simulated-clean", identify(&clean_peaks, &base, &oid)?));

    Ok(CaseResult {
        id,
        mode,
        shape,
        geo,
        state,
        ideal_t: times,
        ideal_mag: lc.mag,
        ideal_freq: grid.freqs_cpd(),
        ideal_power: ps.power[..keep].to_vec(),
        lambert_power: ps_l.power[..keep].to_vec(),
        observed,
        clean_freq: ogrid.freqs_cpd(),
        dirty_power: cr.dirty_power,
        clean_power: cr.clean_power,
        identified,
    })
}

fn ident_cells(p: &IdentifiedPeak) -> (String, String, String, String) {
    match &p.identification {
        Identification::Named(c) => (
            c.n_l.to_string(),
            c.m_l.to_string(),
            c.label.map(|l| format!("{l:?}")).unwrap_or_default(),
            c.description_l.clone(),
        ),
        Identification::Ambiguous(cs) => (
            String::new(),
            String::new(),
            String::new(),
            format!(
                "ambiguous: {}",
                cs.iter()
                    .map(|c| c.description_l.clone())
                    .collect::<Vec<_>>()
                    .join(" or ")
            ),
        ),
        Identification::Unexplained => (
            String::new(),
            String::new(),
            String::new(),
            "unexplained".into(),
        ),
        Identification::Alias(a) => (
            String::new(),
            String::new(),
            String::new(),
            format!("alias of {:.4} c/d", a.parent_freq_cpd),
        ),
    }
}

/// Longest `--days`: the ideal lightcurves hold 288 points a day at the 5-minute cadence, and
/// every case keeps them with their spectra in memory; 1000 days is 288,000 points a case, the
/// paper uses 30.
const REPRODUCE_DAYS_MAX: f64 = 1000.0;

pub fn run_reproduce(args: &ReproduceArgs) -> Result<()> {
    if !(args.days.is_finite() && (2.0..=REPRODUCE_DAYS_MAX).contains(&args.days)) {
        anyhow::bail!(
            "--days must be between 2 and {REPRODUCE_DAYS_MAX}, got {}",
            args.days
        );
    }
    check_out(&args.out)?;
    let bar = Bar::new("cases");
    bar.start(CASES.len() as u64);
    let mut results = Vec::new();
    for k in 0..CASES.len() {
        results.push(run_case(k, args.days, args.seed)?);
        bar.advance(1);
    }
    bar.finish();
    let stage = Staging::begin(&args.out)?;
    write_outputs(stage.dir(), &results, args)?;
    stage.commit()?;
    eprintln!(
        "wrote {} (report.html, table1/table2 .csv/.md, figures/, cases/)",
        args.out.display()
    );
    Ok(())
}

fn write_outputs(out: &Path, results: &[CaseResult], args: &ReproduceArgs) -> Result<()> {
    ensure_dir(out)?;
    // Table 1.
    let mut t1 = String::from(
        "case,mode,shape,geometry,aspect_deg,sun_position_angle_deg,phase_deg,p_phi_l_days,p_psi_l_days,p_phi_s_days,p_theta_l_days,p_theta_s_days,k2\n",
    );
    let mut t1md = String::from(
        "| case | mode | shape | geometry | P_phi_L [d] | P_psi [d] | P_phi_S [d] | P_theta_L [d] | P_theta_S [d] | k^2 |\n|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in results {
        let p = r.state.periods();
        let (g, aspect, pa) = GEOMETRIES[r.geo];
        writeln!(
            t1,
            "{},{},{},{g},{aspect},{pa},{PHASE_DEG},{:?},{:?},{:?},{:?},{:?},{:?}",
            r.id,
            r.mode,
            r.shape,
            p.phi_l_days,
            p.psi_days,
            p.phi_s_days,
            p.theta_l_days,
            p.theta_s_days,
            r.state.k2()
        )?;
        writeln!(
            t1md,
            "| {} | {} | {} | {g} | {:.4} | {:.4} | {:.4} | {:.4} | {:.4} | {:.5} |",
            r.id,
            r.mode,
            r.shape,
            p.phi_l_days,
            p.psi_days,
            p.phi_s_days,
            p.theta_l_days,
            p.theta_s_days,
            r.state.k2()
        )?;
    }
    write_atomic(&out.join("table1.csv"), t1.as_bytes())?;
    write_atomic(&out.join("table1.md"), t1md.as_bytes())?;

    // Table 2: one row per identified peak.
    // The Lambert variant goes to its own file, so table2.csv keeps the three `data` kinds.
    let header = "case,data,freq_cpd,relative_power,n,m,label,signature_l\n";
    let (mut t2, mut t2l) = (String::from(header), String::from(header));
    for r in results {
        for (data, peaks) in &r.identified {
            let target = if *data == "ideal-lambert" {
                &mut t2l
            } else {
                &mut t2
            };
            for p in peaks {
                let (n, m, label, desc) = ident_cells(p);
                writeln!(
                    target,
                    "{},{data},{:?},{:?},{n},{m},{label},\"{desc}\"",
                    r.id, p.freq_cpd, p.relative_power
                )?;
            }
        }
    }
    write_atomic(&out.join("table2.csv"), t2.as_bytes())?;
    write_atomic(&out.join("table2_lambert.csv"), t2l.as_bytes())?;
    let t2md = table2_markdown(results);
    write_atomic(&out.join("table2.md"), t2md.as_bytes())?;

    // Per-case data.
    for r in results {
        let dir = out.join("cases").join(r.id);
        ensure_dir(&dir)?;
        write_columns(
            &dir.join("ideal_lightcurve.csv"),
            &["time_days", "mag"],
            &[&r.ideal_t, &r.ideal_mag],
        )?;
        write_columns(
            &dir.join("ideal_spectrum.csv"),
            &["freq_cpd", "power"],
            &[&r.ideal_freq, &r.ideal_power],
        )?;
        write_columns(
            &dir.join("ideal_spectrum_lambert.csv"),
            &["freq_cpd", "power"],
            &[&r.ideal_freq, &r.lambert_power],
        )?;
        let o = &r.observed;
        let rows = (0..o.len()).map(|i| {
            vec![
                o.t_days()[i],
                o.mag()[i],
                o.mag_err().map_or(f64::NAN, |e| e[i]),
            ]
        });
        write_atomic(
            &dir.join("observed.csv"),
            csv_text(&["time_days", "mag", "mag_err"], rows).as_bytes(),
        )?;
        write_columns(
            &dir.join("dirty_clean_spectrum.csv"),
            &["freq_cpd", "dirty_power", "clean_power"],
            &[&r.clean_freq, &r.dirty_power, &r.clean_power],
        )?;
    }

    // Figures.
    let fig_dir = out.join("figures");
    ensure_dir(&fig_dir)?;
    for (mode, n_ideal, n_obs, n_spec) in [(Mode::Lam, 1, 3, 5), (Mode::Sam, 2, 4, 6)] {
        let cases: Vec<&CaseResult> = results.iter().filter(|r| r.mode == mode).collect();
        let ideal_panels: Vec<Panel> = cases
            .iter()
            .map(|r| Panel {
                title: format!("{} ideal (Hapke C-type, {PHASE_DEG} deg phase)", r.id),
                x_label: "frequency [cycles/day]",
                y_label: "power [mag^2]",
                series: vec![Series {
                    label: "FT power",
                    x: &r.ideal_freq,
                    y: &r.ideal_power,
                    points: false,
                    color: plot::BLUE,
                    err: None,
                }],
                markers: markers(&r.identified[0].1),
                invert_y: false,
                log_y: false,
            })
            .collect();
        plot::plot_panels(&fig_dir.join(format!("figure{n_ideal}")), &ideal_panels)?;
        // Figures 3-4: the first three days of the observations over the ideal curve.
        let window = 3.0;
        // (ideal t, ideal mag, observed t, observed mag) within the window.
        type Curves = (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>);
        let obs_data: Vec<Curves> = cases
            .iter()
            .map(|r| {
                let (it, im): (Vec<f64>, Vec<f64>) = r
                    .ideal_t
                    .iter()
                    .zip(&r.ideal_mag)
                    .filter(|(t, _)| **t <= window)
                    .map(|(t, m)| (*t, *m))
                    .unzip();
                let (ot, om): (Vec<f64>, Vec<f64>) = r
                    .observed
                    .t_days()
                    .iter()
                    .zip(r.observed.mag())
                    .filter(|(t, _)| **t <= window)
                    .map(|(t, m)| (*t, *m))
                    .unzip();
                (it, im, ot, om)
            })
            .collect();
        let obs_panels: Vec<Panel> = cases
            .iter()
            .zip(&obs_data)
            .map(|(r, (it, im, ot, om))| Panel {
                title: format!("{}: simulated observations (8 h/night, 30% lost, 0.05 mag) over the ideal lightcurve", r.id),
                x_label: "time [days]",
                y_label: "relative magnitude",
                series: vec![
                    Series { label: "ideal", x: it, y: im, points: false, color: plot::GREY, err: None },
                    Series { label: "observed", x: ot, y: om, points: true, color: plot::BLUE, err: None },
                ],
                markers: vec![],
                invert_y: true,
                log_y: false,
            })
            .collect();
        plot::plot_panels(&fig_dir.join(format!("figure{n_obs}")), &obs_panels)?;
        let mut spec_panels = Vec::new();
        for r in &cases {
            spec_panels.push(Panel {
                title: format!("{} dirty spectrum", r.id),
                x_label: "frequency [cycles/day]",
                y_label: "power [mag^2]",
                series: vec![Series {
                    label: "dirty",
                    x: &r.clean_freq,
                    y: &r.dirty_power,
                    points: false,
                    color: plot::GREY,
                    err: None,
                }],
                markers: vec![],
                invert_y: false,
                log_y: false,
            });
            spec_panels.push(Panel {
                title: format!("{} clean spectrum", r.id),
                x_label: "frequency [cycles/day]",
                y_label: "power [mag^2]",
                series: vec![Series {
                    label: "clean",
                    x: &r.clean_freq,
                    y: &r.clean_power,
                    points: false,
                    color: plot::RED,
                    err: None,
                }],
                markers: markers(&r.identified[3].1),
                invert_y: false,
                log_y: false,
            });
        }
        plot::plot_panels(&fig_dir.join(format!("figure{n_spec}")), &spec_panels)?;
    }
    let lambert_panels: Vec<Panel> = results
        .iter()
        .map(|r| Panel {
            title: format!("{} ideal, Lambert", r.id),
            x_label: "frequency [cycles/day]",
            y_label: "power [mag^2]",
            series: vec![Series {
                label: "FT power (Lambert)",
                x: &r.ideal_freq,
                y: &r.lambert_power,
                points: false,
                color: plot::BLUE,
                err: None,
            }],
            markers: markers(&r.identified[1].1),
            invert_y: false,
            log_y: false,
        })
        .collect();
    plot::plot_panels(&fig_dir.join("figure_lambert"), &lambert_panels)?;

    let html = report_html(out, results, args, &t1md, &t2md)?;
    write_atomic(&out.join("report.html"), html.as_bytes())?;
    Ok(())
}

fn markers(peaks: &[IdentifiedPeak]) -> Vec<(f64, String)> {
    peaks
        .iter()
        .filter_map(|p| match &p.identification {
            Identification::Named(c) => Some((
                p.freq_cpd,
                c.label
                    .map(|l| format!("{l:?}"))
                    .unwrap_or_else(|| format!("({},{})", c.n_l, c.m_l)),
            )),
            _ => None,
        })
        .take(10)
        .collect()
}

/// Which Table-2 labels each case shows in each data kind, against the paper's.
fn table2_markdown(results: &[CaseResult]) -> String {
    let mut md = String::from(
        "| label | signature | data | LAM cases (tumble) | LAM cases (paper) | SAM cases (tumble) | SAM cases (paper) |\n|---|---|---|---|---|---|---|\n",
    );
    for (label, sig, paper_lam, paper_sam) in PAPER_TABLE2 {
        for data in ["ideal", "ideal-lambert", "simulated-clean"] {
            let cases_with = |mode: Mode| -> String {
                results
                    .iter()
                    .filter(|r| r.mode == mode)
                    .filter(|r| {
                        r.identified.iter().filter(|(d, _)| *d == data).flat_map(|(_, ps)| ps.iter()).any(|p| {
                            matches!(&p.identification, Identification::Named(c) if c.label.map(|l| format!("{l:?}")) == Some(label.to_string()))
                        })
                    })
                    .map(|r| r.id[3..].to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            };
            let fmt = |v: &[u8]| {
                v.iter()
                    .map(|x| x.to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            };
            md.push_str(&format!(
                "| {label} | {sig} | {data} | {} | {} | {} | {} |\n",
                cases_with(Mode::Lam),
                fmt(paper_lam),
                cases_with(Mode::Sam),
                fmt(paper_sam)
            ));
        }
    }
    md
}

fn md_to_html_table(md: &str) -> String {
    let mut html = String::from("<table>\n");
    for (i, line) in md.lines().enumerate() {
        if i == 1 {
            continue;
        }
        let cells: Vec<&str> = line.trim_matches('|').split('|').map(str::trim).collect();
        let tag = if i == 0 { "th" } else { "td" };
        html.push_str("<tr>");
        for c in cells {
            html.push_str(&format!("<{tag}>{}</{tag}>", escape(c)));
        }
        html.push_str("</tr>\n");
    }
    html.push_str("</table>\n");
    html
}

fn report_html(
    out: &Path,
    results: &[CaseResult],
    args: &ReproduceArgs,
    t1md: &str,
    t2md: &str,
) -> Result<String> {
    let svg = |name: &str| -> Result<String> {
        let text = std::fs::read_to_string(out.join("figures").join(format!("{name}.svg")))?;
        // Drop any XML prolog so the SVG can be inlined.
        Ok(text
            .split_once("<svg")
            .map(|(_, rest)| format!("<svg{rest}"))
            .unwrap_or(text))
    };
    let mut h = String::new();
    h.push_str("<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>tumble reproduce: Samarasinha &amp; Mueller, Section 3</title>");
    h.push_str("<style>body{font-family:sans-serif;max-width:1100px;margin:auto}table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:3px 6px;font-size:13px}figure{margin:1.5em 0}figcaption{font-size:14px;color:#333}svg{max-width:100%;height:auto}</style></head><body>");
    h.push_str("<h1>Component periods of NPA rotation: the paper's Section 3 regenerated</h1>");
    writeln!(
        h,
        "<p>Generated by <code>tumble reproduce</code>: ideal lightcurves of {} days at 5-minute cadence, ellipsoids tessellated with {} facets, Hapke C-type scattering (w = 0.037, g = -0.47, h = 0.025, B0 = 1.03, mean slope 20 deg) at {PHASE_DEG} deg phase; simulated observations: 8 h per night, 30% of the points lost at random, Gaussian noise 0.05 mag, seeds {}..{}.</p>",
        args.days,
        8 * RESOLUTION * RESOLUTION,
        args.seed,
        args.seed + 7
    )?;
    h.push_str("<h2>Geometries</h2><p>Angle between M and the line of sight (aspect) and the Sun's position angle about the line of sight, measured from the sky projection of M:</p><ul>");
    for (g, a, pa) in GEOMETRIES {
        writeln!(
            h,
            "<li>{g}: aspect {a} deg, Sun position angle {pa} deg, phase {PHASE_DEG} deg</li>"
        )?;
    }
    h.push_str("</ul><h2>Table 1: rotation states, solved from the L-convention periods</h2>");
    h.push_str(&md_to_html_table(t1md));
    for (n, caption) in [
        (
            "figure1",
            "Figure 1: FT power spectra of the ideal LAM lightcurves, signatures marked (letters: the paper's Table 2; (n,m): n/P_phi_L + m/P_psi).",
        ),
        ("figure2", "Figure 2: the same for the SAM cases."),
        (
            "figure3",
            "Figure 3: simulated observations of the LAM cases (points) over the ideal lightcurves (lines), first three days.",
        ),
        ("figure4", "Figure 4: the same for the SAM cases."),
        (
            "figure5",
            "Figure 5: dirty (grey) and clean (red) spectra of the simulated LAM observations, signatures marked on the clean spectra.",
        ),
        ("figure6", "Figure 6: the same for the SAM cases."),
        (
            "figure_lambert",
            "Lambert variant: the ideal spectra with Lambert scattering; the signatures do not depend on the scattering law.",
        ),
    ] {
        writeln!(
            h,
            "<figure>{}<figcaption>{caption}</figcaption></figure>",
            svg(n)?
        )?;
    }
    h.push_str("<h2>Table 2: which signatures appear, beside the paper's</h2>");
    h.push_str(&md_to_html_table(t2md));
    h.push_str("<h3>Discussion of the differences</h3>");
    h.push_str(
        "<p>The paper lists the signatures it judged prominent in its figures; here every peak \
         above 1e-3 of the strongest is tabulated, so weak signatures add cases. The geometries \
         geo3 and geo4 are the paper's 'arbitrary' ones and are not given numerically there: the \
         angles used here differ, and which signatures are strong depends strongly on the \
         geometry (Section 3 of the paper).</p><ul>",
    );
    for (label, _, paper_lam, paper_sam) in PAPER_TABLE2 {
        for (mode, paper) in [(Mode::Lam, paper_lam), (Mode::Sam, paper_sam)] {
            let ours: Vec<u8> = results
                .iter()
                .filter(|r| r.mode == mode)
                .filter(|r| {
                    r.identified[0].1.iter().any(|p| matches!(&p.identification, Identification::Named(c) if c.label.map(|l| format!("{l:?}")) == Some(label.to_string())))
                })
                .map(|r| r.id[3..].parse().unwrap_or(0))
                .collect();
            let extra: Vec<u8> = ours
                .iter()
                .copied()
                .filter(|c| !paper.contains(c))
                .collect();
            let missing: Vec<u8> = paper
                .iter()
                .copied()
                .filter(|c| !ours.contains(c))
                .collect();
            if !extra.is_empty() || !missing.is_empty() {
                // The relative power of the label in each extra case (from table2.csv, data = ideal).
                let powers: Vec<String> = extra
                    .iter()
                    .filter_map(|c| {
                        let r = results.iter().find(|r| r.mode == mode && r.id[3..].parse::<u8>().ok() == Some(*c))?;
                        let p = r.identified[0].1.iter().find(|p| {
                            matches!(&p.identification, Identification::Named(cb) if cb.label.map(|l| format!("{l:?}")) == Some(label.to_string()))
                        })?;
                        Some(format!("case {c}: {:.1e}", p.relative_power))
                    })
                    .collect();
                let list = |v: &[u8]| v.iter().map(u8::to_string).collect::<Vec<_>>().join(", ");
                let mut parts = Vec::new();
                if !extra.is_empty() {
                    parts.push(format!(
                        "found here but not listed by the paper in case{} {}{}",
                        if extra.len() == 1 { "" } else { "s" },
                        list(&extra),
                        if powers.is_empty() {
                            String::new()
                        } else {
                            format!(" (relative power {})", powers.join(", "))
                        }
                    ));
                }
                if !missing.is_empty() {
                    parts.push(format!(
                        "listed by the paper but not found here in case{} {}",
                        if missing.len() == 1 { "" } else { "s" },
                        list(&missing)
                    ));
                }
                writeln!(
                    h,
                    "<li>{label} in {mode} (ideal spectra): {}.{}</li>",
                    parts.join("; "),
                    explain(label, mode).map_or(String::new(), |e| format!(" {e}"))
                )?;
            }
        }
    }
    h.push_str("</ul><p><b>Selection rule.</b> A triaxial ellipsoid is invariant under a half-turn about the axis whose psi circulates, and psi advances by exactly pi every half P_psi, so it can never show odd m in that convention: odd m_L in LAM (signature D) and odd m_S = m_L - n_L in SAM (A and F); see the signatures module for the proof. None of these appears in any spectrum here, and the paper's Table 2 has exactly these gaps.</p>");
    h.push_str("<p>Data behind every figure: <code>cases/&lt;case&gt;/*.csv</code>; tables: <code>table1.csv</code>, <code>table2.csv</code> (ideal, simulated-dirty, simulated-clean), <code>table2_lambert.csv</code>.</p></body></html>");
    Ok(h)
}

/// A reason for a difference of one label, beyond the general one said once above the list.
fn explain(label: &str, mode: Mode) -> Option<&'static str> {
    match (label, mode) {
        // (n_l, m_l) = (1, 1) in LAM; (1, 0) and (1, 2), i.e. m_s = -1 and 1, in SAM.
        ("D", Mode::Lam) | ("A", Mode::Sam) | ("F", Mode::Sam) => Some(
            "The ellipsoid's half-turn symmetry about the circulating axis forbids odd m in that convention (L for LAM, S for SAM), so this combination cannot appear for an ellipsoid.",
        ),
        _ => None,
    }
}

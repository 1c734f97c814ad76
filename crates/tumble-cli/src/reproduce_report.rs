//! The files of `tumble reproduce`: Table 1 and Table 2 as CSV and Markdown, the data behind
//! every figure per case, the figures (PNG and SVG) and one self-contained `report.html`. The
//! numbers all come from [`tumble::paper::run_study`]; this module only lays them out.

use std::fmt::Write as _;
use std::path::Path;

use anyhow::Result;
use tumble::dynamics::Mode;
use tumble::paper::{
    CaseResult, DataKind, GEOMETRIES, Identified, PHASE_DEG, PaperGeometry, RESOLUTION, Study, join,
};
use tumble::signatures::{Identification, IdentifiedPeak};

use crate::csvio::{csv_text, ensure_dir, write_atomic, write_columns};
use crate::html::escape;
use crate::plot::{self, Panel, Series};
use crate::view_cmd::write_view;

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

/// Write every table, per-case data file, figure and `report.html` of `study` into `out`.
pub fn write_outputs(out: &Path, study: &Study) -> Result<()> {
    let results = &study.cases;
    ensure_dir(out)?;
    // Table 1.
    let mut t1 = String::from(
        "case,mode,shape,geometry,aspect_deg,sun_position_angle_deg,phase_deg,p_phi_l_days,p_psi_l_days,p_phi_s_days,p_theta_l_days,p_theta_s_days,k2\n",
    );
    let mut t1md = String::from(
        "| case | mode | shape | geometry | P_phi_L [d] | P_psi [d] | P_phi_S [d] | P_theta_L [d] | P_theta_S [d] | k^2 |\n|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in results {
        let p = &r.periods;
        let c = &r.case;
        let PaperGeometry {
            name: g,
            aspect_deg: aspect,
            sun_position_angle_deg: pa,
        } = *c.geometry();
        writeln!(
            t1,
            "{},{},{},{g},{aspect},{pa},{PHASE_DEG},{:?},{:?},{:?},{:?},{:?},{:?}",
            c.id,
            c.mode,
            c.shape,
            p.phi_l_days,
            p.psi_days,
            p.phi_s_days,
            p.theta_l_days,
            p.theta_s_days,
            r.k2
        )?;
        writeln!(
            t1md,
            "| {} | {} | {} | {g} | {:.4} | {:.4} | {:.4} | {:.4} | {:.4} | {:.5} |",
            c.id,
            c.mode,
            c.shape,
            p.phi_l_days,
            p.psi_days,
            p.phi_s_days,
            p.theta_l_days,
            p.theta_s_days,
            r.k2
        )?;
    }
    write_atomic(&out.join("table1.csv"), t1.as_bytes())?;
    write_atomic(&out.join("table1.md"), t1md.as_bytes())?;

    // Table 2: one row per identified peak.
    // The Lambert variant goes to its own file, so table2.csv keeps the three `data` kinds.
    let header = "case,data,freq_cpd,relative_power,n,m,label,signature_l\n";
    let (mut t2, mut t2l) = (String::from(header), String::from(header));
    for r in results {
        for Identified { data, peaks } in &r.identified {
            let target = if *data == DataKind::IdealLambert {
                &mut t2l
            } else {
                &mut t2
            };
            for p in peaks {
                let (n, m, label, desc) = ident_cells(p);
                writeln!(
                    target,
                    "{},{},{:?},{:?},{n},{m},{label},\"{desc}\"",
                    r.case.id,
                    data.as_str(),
                    p.freq_cpd,
                    p.relative_power
                )?;
            }
        }
    }
    write_atomic(&out.join("table2.csv"), t2.as_bytes())?;
    write_atomic(&out.join("table2_lambert.csv"), t2l.as_bytes())?;
    let t2md = table2_markdown(study);
    write_atomic(&out.join("table2.md"), t2md.as_bytes())?;

    // Per-case data.
    for r in results {
        let dir = out.join("cases").join(r.case.id);
        ensure_dir(&dir)?;
        write_columns(
            &dir.join("ideal_lightcurve.csv"),
            &["time_days", "mag"],
            &[&r.ideal_time_days, &r.ideal_mag],
        )?;
        write_columns(
            &dir.join("ideal_spectrum.csv"),
            &["freq_cpd", "power"],
            &[&r.ideal_freq_cpd, &r.ideal_power],
        )?;
        write_columns(
            &dir.join("ideal_spectrum_lambert.csv"),
            &["freq_cpd", "power"],
            &[&r.ideal_freq_cpd, &r.lambert_power],
        )?;
        let o = &r.observed;
        let rows = (0..o.time_days.len()).map(|i| {
            vec![
                o.time_days[i],
                o.mag[i],
                o.mag_err.as_ref().map_or(f64::NAN, |e| e[i]),
            ]
        });
        write_atomic(
            &dir.join("observed.csv"),
            csv_text(&["time_days", "mag", "mag_err"], rows).as_bytes(),
        )?;
        write_columns(
            &dir.join("dirty_clean_spectrum.csv"),
            &["freq_cpd", "dirty_power", "clean_power"],
            &[&r.clean_freq_cpd, &r.dirty_power, &r.clean_power],
        )?;
        write_view(&dir, "", &r.view)?;
    }

    // Figures.
    let fig_dir = out.join("figures");
    ensure_dir(&fig_dir)?;
    for (mode, n_ideal, n_obs, n_spec) in [(Mode::Lam, 1, 3, 5), (Mode::Sam, 2, 4, 6)] {
        let cases: Vec<&CaseResult> = results.iter().filter(|r| r.case.mode == mode).collect();
        let ideal_panels: Vec<Panel> = cases
            .iter()
            .map(|r| Panel {
                title: format!("{} ideal (Hapke C-type, {PHASE_DEG} deg phase)", r.case.id),
                x_label: "frequency [cycles/day]",
                y_label: "power [mag^2]",
                series: vec![Series {
                    label: "FT power",
                    x: &r.ideal_freq_cpd,
                    y: &r.ideal_power,
                    points: false,
                    color: plot::BLUE,
                    err: None,
                }],
                markers: markers(r.peaks(DataKind::Ideal)),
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
                    .ideal_time_days
                    .iter()
                    .zip(&r.ideal_mag)
                    .filter(|(t, _)| **t <= window)
                    .map(|(t, m)| (*t, *m))
                    .unzip();
                let (ot, om): (Vec<f64>, Vec<f64>) = r
                    .observed
                    .time_days
                    .iter()
                    .zip(&r.observed.mag)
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
                title: format!("{}: simulated observations (8 h/night, 30% lost, 0.05 mag) over the ideal lightcurve", r.case.id),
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
                title: format!("{} dirty spectrum", r.case.id),
                x_label: "frequency [cycles/day]",
                y_label: "power [mag^2]",
                series: vec![Series {
                    label: "dirty",
                    x: &r.clean_freq_cpd,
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
                title: format!("{} clean spectrum", r.case.id),
                x_label: "frequency [cycles/day]",
                y_label: "power [mag^2]",
                series: vec![Series {
                    label: "clean",
                    x: &r.clean_freq_cpd,
                    y: &r.clean_power,
                    points: false,
                    color: plot::RED,
                    err: None,
                }],
                markers: markers(r.peaks(DataKind::SimulatedClean)),
                invert_y: false,
                log_y: false,
            });
        }
        plot::plot_panels(&fig_dir.join(format!("figure{n_spec}")), &spec_panels)?;
    }
    let lambert_panels: Vec<Panel> = results
        .iter()
        .map(|r| Panel {
            title: format!("{} ideal, Lambert", r.case.id),
            x_label: "frequency [cycles/day]",
            y_label: "power [mag^2]",
            series: vec![Series {
                label: "FT power (Lambert)",
                x: &r.ideal_freq_cpd,
                y: &r.lambert_power,
                points: false,
                color: plot::BLUE,
                err: None,
            }],
            markers: markers(r.peaks(DataKind::IdealLambert)),
            invert_y: false,
            log_y: false,
        })
        .collect();
    plot::plot_panels(&fig_dir.join("figure_lambert"), &lambert_panels)?;

    let html = report_html(out, study, &t1md, &t2md)?;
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
fn table2_markdown(study: &Study) -> String {
    let mut md = String::from(
        "| label | signature | data | LAM cases (tumble) | LAM cases (paper) | SAM cases (tumble) | SAM cases (paper) |\n|---|---|---|---|---|---|---|\n",
    );
    for c in study.table2_comparison() {
        md.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} | {} |\n",
            c.row.label,
            c.row.signature,
            c.data.as_str(),
            join(&c.lam_cases),
            join(c.row.lam_cases),
            join(&c.sam_cases),
            join(c.row.sam_cases)
        ));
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

fn report_html(out: &Path, study: &Study, t1md: &str, t2md: &str) -> Result<String> {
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
        study.days,
        8 * RESOLUTION * RESOLUTION,
        study.seed,
        study.seed + 7
    )?;
    h.push_str("<h2>Geometries</h2><p>Angle between M and the line of sight (aspect) and the Sun's position angle about the line of sight, measured from the sky projection of M:</p><ul>");
    for PaperGeometry {
        name: g,
        aspect_deg: a,
        sun_position_angle_deg: pa,
    } in GEOMETRIES
    {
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
    for d in study.table2_differences() {
        let extra: Vec<u8> = d.extra.iter().map(|e| e.case).collect();
        let powers: Vec<String> = d
            .extra
            .iter()
            .map(|e| format!("case {}: {:.1e}", e.case, e.relative_power))
            .collect();
        let mut parts = Vec::new();
        if !extra.is_empty() {
            parts.push(format!(
                "found here but not listed by the paper in case{} {} (relative power {})",
                if extra.len() == 1 { "" } else { "s" },
                join(&extra),
                powers.join(", ")
            ));
        }
        if !d.missing.is_empty() {
            parts.push(format!(
                "listed by the paper but not found here in case{} {}",
                if d.missing.len() == 1 { "" } else { "s" },
                join(&d.missing)
            ));
        }
        writeln!(
            h,
            "<li>{} in {} (ideal spectra): {}.{}</li>",
            d.label,
            d.mode,
            parts.join("; "),
            d.reason.map_or(String::new(), |e| format!(" {e}"))
        )?;
    }
    h.push_str("</ul><p><b>Selection rule.</b> A triaxial ellipsoid is invariant under a half-turn about the axis whose psi circulates, and psi advances by exactly pi every half P_psi, so it can never show odd m in that convention: odd m_L in LAM (signature D) and odd m_S = m_L - n_L in SAM (A and F); see the signatures module for the proof. None of these appears in any spectrum here, and the paper's Table 2 has exactly these gaps.</p>");
    h.push_str("<p>Data behind every figure: <code>cases/&lt;case&gt;/*.csv</code>; the tumbling body with its lightcurve, interactive: <code>cases/&lt;case&gt;/view.html</code> (its frames' attitudes in <code>attitudes.csv</code>); tables: <code>table1.csv</code>, <code>table2.csv</code> (ideal, simulated-dirty, simulated-clean), <code>table2_lambert.csv</code>.</p></body></html>");
    Ok(h)
}

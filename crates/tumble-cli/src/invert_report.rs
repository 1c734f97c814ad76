//! The files of `tumble invert` beside `solutions.json` (the library's
//! [`tumble::inversion::InversionReport`]): per plotted solution a `tumble simulate` scenario, the
//! model at the data's times and its plot; the HTML report; the terminal lines.

use std::path::Path;

use anyhow::Result;
use tumble::dynamics::Convention;
use tumble::geometry::PositionTable;
use tumble::inversion::{
    HOURS_PER_DAY, Inversion, InversionData, InversionReport, LawPreset, RotationModel, Solution,
};

use crate::csvio::{csv_text, write_atomic};
use crate::html::escape;
use crate::invert_cmd::InvertArgs;
use crate::plot::{BLUE, GREY, Panel, RED, Series, plot_panels};
use crate::simulate_cmd::{render_scenario, view_data};
use crate::view_cmd::write_view;

/// What the ephemeris scenario needs beside the solution.
pub struct EphemerisScenario {
    pub reference_jd: f64,
    pub light_time: bool,
    pub reduced: bool,
}

/// The `[scattering]` table of a scenario with the law of the fits.
fn scattering_toml(law: LawPreset) -> &'static str {
    match law {
        // The albedo the inversion fitted with (the scenario's default is 1): the flux column
        // then matches the model too, not only the magnitudes.
        LawPreset::LommelSeeliger => "law = \"lommel-seeliger\"\nw = 0.1",
        LawPreset::Lambert => "law = \"lambert\"\nalbedo = 0.1",
        LawPreset::HapkeC => "law = \"hapke\"\npreset = \"C-type\"",
        LawPreset::HapkeS => "law = \"hapke\"\npreset = \"S-type\"",
    }
}

/// A `tumble simulate` scenario that renders the solution at the data's times (`times.csv`, on
/// the inversion's time axis): the state is given by its body angular velocity and S-convention
/// precession angle at the solution's `t0`, which is the scenario's `t = 0`.
pub fn scenario_toml(
    s: &Solution,
    law: LawPreset,
    eph: Option<&EphemerisScenario>,
) -> Result<String> {
    let p = &s.params;
    let state = p.state()?;
    let w = state.omega_body_rad_per_day(p.t0_days);
    let phi_s = state.euler_angles(p.t0_days, Convention::S).phi_rad;
    let geometry = match eph {
        None => format!(
            "[geometry]\naspect_deg = {:?}\nphase_deg = {:?}\nsun_position_angle_deg = {:?}\n",
            p.aspect_deg, p.phase_deg, p.sun_position_angle_deg
        ),
        Some(e) => format!(
            "# The ephemeris files are copies of those the inversion used.{}\n\
             [geometry.ephemeris]\nbody = \"ephemeris_body.txt\"\nobserver = \"ephemeris_observer.txt\"\n\
             sun = \"ephemeris_sun.txt\"\nepoch_jd = {:?}\nm_lambda_deg = {:?}\nm_beta_deg = {:?}\n\
             light_time = {}\n",
            if e.reduced {
                "\n# The data were reduced to unit distances; the render includes them (a slow trend)."
            } else {
                ""
            },
            e.reference_jd,
            p.lambda_deg,
            p.beta_deg,
            e.light_time
        ),
    };
    Ok(format!(
        "# tumble invert: solution {rank} ({mode}, chi2 {chi2:.2}), {law_name} ellipsoid.\n\
         # `tumble simulate` renders it at the data's times (from the data's reference time).\n\
         [shape]\nkind = \"ellipsoid\"\nsemi_axes_km = [1.0, {b:?}, {c:?}]\nresolution = 64\n\n\
         [spin]\nomega_rad_per_day = [{w0:?}, {w1:?}, {w2:?}]\nphi0_s_rad = {phi:?}\n\n\
         {geometry}\n[scattering]\n{law_toml}\n\n[times]\nfile = \"times.csv\"\n",
        rank = s.rank,
        mode = p.model.name(),
        chi2 = s.chi2,
        law_name = law.description(),
        b = p.b_over_a,
        c = p.c_over_a,
        w0 = w[0],
        w1 = w[1],
        w2 = w[2],
        phi = phi_s,
        law_toml = scattering_toml(law),
    ))
}

/// Everything the files are made of.
pub struct Outputs<'a> {
    pub inv: &'a Inversion,
    pub report: &'a InversionReport,
    /// The data the inversion fitted (times, magnitudes).
    pub data: &'a InversionData,
    /// The magnitudes' errors, for the error bars.
    pub mag_err: Option<&'a [f64]>,
    pub tables: Option<&'a [(String, PositionTable); 3]>,
    pub eph: Option<&'a EphemerisScenario>,
    /// The law, its facets and how many solutions are written.
    pub args: &'a InvertArgs,
}

/// Write every file into `stage`; returns their names, in the order written.
pub fn write_outputs(stage: &Path, o: &Outputs<'_>) -> Result<Vec<String>> {
    let mut names = vec!["solutions.json".to_string(), "times.csv".to_string()];
    if let Some(tables) = o.tables {
        for ((text, _), name) in tables.iter().zip([
            "ephemeris_body.txt",
            "ephemeris_observer.txt",
            "ephemeris_sun.txt",
        ]) {
            write_atomic(&stage.join(name), text.as_bytes())?;
            names.push(name.to_string());
        }
    }
    write_atomic(
        &stage.join("solutions.json"),
        serde_json::to_string_pretty(o.report)?.as_bytes(),
    )?;
    write_atomic(
        &stage.join("times.csv"),
        csv_text(&["time_days"], o.data.t_days().iter().map(|&t| vec![t])).as_bytes(),
    )?;
    // The written models are those of the law fitted (on facets for Lambert and Hapke).
    let law = o.args.law.preset();
    let plot_data = if law.is_closed_form() {
        o.data.clone()
    } else {
        o.data.with_facet_law(law.law(), o.args.facet_resolution)?
    };
    for s in o.inv.solutions.iter().take(o.args.plotted) {
        let k = s.rank;
        let toml = scenario_toml(s, law, o.eph)?;
        write_atomic(&stage.join(format!("solution_{k}.toml")), toml.as_bytes())?;
        write_model(stage, o, &plot_data, s)?;
        // The solution's scenario as `tumble view` would show it: rendered from the file just
        // written, with the times and ephemeris tables beside it.
        let scenario = stage.join(format!("solution_{k}.toml"));
        let (resolved, lc) = render_scenario(&scenario)?;
        write_view(
            stage,
            &format!("_{k}"),
            &view_data(&format!("solution {k}"), &resolved, &lc)?,
        )?;
        names.push(format!("solution_{k}.toml"));
        names.push(format!("view_{k}.html"));
        names.push(format!("attitudes_{k}.csv"));
        names.push(format!("model_{k}.csv"));
        names.push(format!("fit_{k}.png"));
        names.push(format!("fit_{k}.svg"));
    }
    write_atomic(
        &stage.join("report.html"),
        report_html(o.inv, o.report, o.args.plotted).as_bytes(),
    )?;
    names.push("report.html".into());
    Ok(names)
}

/// `model_K.csv` and the plot `fit_K` of solution K.
fn write_model(
    stage: &Path,
    o: &Outputs<'_>,
    plot_data: &InversionData,
    s: &Solution,
) -> Result<()> {
    let k = s.rank;
    let model = plot_data.fitted_mag(&s.params)?;
    let t = o.data.t_days();
    let y = o.data.mag();
    let resid: Vec<f64> = y.iter().zip(&model).map(|(a, b)| a - b).collect();
    let rows = (0..t.len()).map(|i| vec![t[i], y[i], model[i], resid[i]]);
    write_atomic(
        &stage.join(format!("model_{k}.csv")),
        csv_text(&["time_days", "mag", "model_mag", "residual_mag"], rows).as_bytes(),
    )?;
    let title = format!(
        "solution {k}: {} P_phi_L {:.4} h{} b/a {:.2} c/a {:.2}, reduced chi2 {:.2}",
        s.params.model.name(),
        s.params.p_phi_l_days * HOURS_PER_DAY,
        if matches!(s.params.model, RotationModel::Tumbler(_)) {
            format!(", P_psi {:.4} h,", s.params.p_psi_days * HOURS_PER_DAY)
        } else {
            ",".into()
        },
        s.params.b_over_a,
        s.params.c_over_a,
        s.reduced_chi2
    );
    let series = |label, y, color| Series {
        label,
        x: t,
        y,
        points: true,
        color,
        err: o.mag_err,
    };
    plot_panels(
        &stage.join(format!("fit_{k}")),
        &[
            Panel {
                title,
                x_label: "time from the reference (days)",
                y_label: "magnitude (zero points fitted)",
                series: vec![
                    series("data", y, GREY),
                    Series {
                        err: None,
                        ..series("model", &model[..], RED)
                    },
                ],
                markers: vec![],
                invert_y: true,
                log_y: false,
            },
            Panel {
                title: "residuals".into(),
                x_label: "time from the reference (days)",
                y_label: "data - model (mag)",
                series: vec![series("residual", &resid[..], BLUE)],
                markers: vec![],
                invert_y: false,
                log_y: false,
            },
        ],
    )
}

/// The terminal lines of a run: the solutions, the model choice, the restart and what was written.
pub fn print_summary(
    inv: &Inversion,
    report: &InversionReport,
    restart_above_reduced_chi2: f64,
    out: &Path,
    names: &[String],
) {
    for s in &inv.solutions {
        let pole = if s.params.lambda_deg.is_finite() {
            format!(
                "lambda {:5.1} beta {:5.1}",
                s.params.lambda_deg, s.params.beta_deg
            )
        } else {
            format!("aspect {:5.1}", s.params.aspect_deg)
        };
        outln!(
            "{:>2} {:<3} P_phi_L {:>10.5} h  P_psi {:>10.5} h  b/a {:.3}  c/a {:.3}  {pole}  chi2r {:.3}  dchi2 {:.1}",
            s.rank,
            s.params.model.name(),
            s.params.p_phi_l_days * HOURS_PER_DAY,
            s.params.p_psi_days * HOURS_PER_DAY,
            s.params.b_over_a,
            s.params.c_over_a,
            s.reduced_chi2,
            s.delta_chi2
        );
    }
    outln!("{}", report.verdict);
    if !inv.restart_seeds.is_empty() {
        outln!(
            "the first pass fitted poorly (reduced chi^2 above {}): searched again from {} \
             readings with the best tumblers' lines",
            restart_above_reduced_chi2,
            inv.restart_seeds.len()
        );
    }
    outln!(
        "{} solutions from {} seeds in {:.1} s; wrote {} ({})",
        inv.solutions.len(),
        report.seeds,
        report.elapsed_s,
        out.display(),
        names.join(", ")
    );
}

fn report_html(inv: &Inversion, report: &InversionReport, plotted: usize) -> String {
    let mut rows = String::new();
    for s in &inv.solutions {
        let p = &s.params;
        rows.push_str(&format!(
            "<tr><td>{}</td><td>{}</td><td>{:.5}</td><td>{}</td><td>{:.3}</td><td>{:.3}</td><td>{:.1}</td><td>{:.1}</td><td>{}</td><td>{:.3}</td><td>{:.1}</td></tr>\n",
            s.rank,
            p.model.name(),
            p.p_phi_l_days * HOURS_PER_DAY,
            if p.p_psi_days.is_finite() {
                format!("{:.5}", p.p_psi_days * HOURS_PER_DAY)
            } else {
                "-".into()
            },
            p.b_over_a,
            p.c_over_a,
            p.aspect_deg,
            p.sun_position_angle_deg,
            if p.lambda_deg.is_finite() {
                format!("{:.1}, {:.1}", p.lambda_deg, p.beta_deg)
            } else {
                "-".into()
            },
            s.reduced_chi2,
            s.delta_chi2
        ));
    }
    let mut figs = String::new();
    for s in inv.solutions.iter().take(plotted) {
        figs.push_str(&format!(
            "<h3>Solution {k}</h3><p><a href=\"view_{k}.html\">See it tumble</a> (the interactive view)</p><img src=\"fit_{k}.png\" alt=\"solution {k}\" width=\"900\">\n",
            k = s.rank
        ));
    }
    format!(
        "<!doctype html><html><head><meta charset=\"utf-8\"><title>tumble invert</title></head><body>\n\
         <h1>Physical-model inversion</h1>\n<p>{}</p>\n<p>{}</p>\n\
         <table border=\"1\" cellpadding=\"4\"><tr><th>rank</th><th>mode</th><th>P_phi_L (h)</th><th>P_psi (h)</th>\
         <th>b/a</th><th>c/a</th><th>aspect (deg)</th><th>Sun PA (deg)</th><th>M lambda, beta (deg)</th><th>reduced chi2</th><th>delta chi2</th></tr>\n{rows}</table>\n\
         <p>A fixed geometry leaves four poles that make the same lightcurve (the solution's, its mirror image in the \
         scattering plane, and both turned about the phase-angle bisector); solutions.json lists them. With an ephemeris \
         the aspect and the Sun's position angle are those of the reference time, and the changing geometry tells the \
         four apart (each is a start of the search). solutions.json also holds the chi2 profiles of the periods.</p>\n{figs}</body></html>\n",
        escape(&report.model),
        escape(&report.verdict),
    )
}

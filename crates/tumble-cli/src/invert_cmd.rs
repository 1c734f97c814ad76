//! `tumble invert`: the physical-model inversion of a lightcurve (`tumble::inversion`), seeded by
//! the blind analysis. Writes every file or none.

use std::fs;

use anyhow::{Context, Result, bail};
use clap::Args;
use serde_json::{Value, json};
use tumble::dynamics::Convention;
use tumble::inversion::{
    Inversion, InversionData, InversionOptions, RotationModel, Solution, invert, seeds_from_report,
};

use crate::analyze_cmd::{AnalyzeArgs, Prepared, prepare};
use crate::csvio::{csv_text, ensure_dir, write_atomic};
use crate::html::escape;
use crate::plot::{BLUE, GREY, Panel, RED, Series, plot_panels};
use crate::progress_bar::Bar;

#[derive(Args)]
pub struct InvertArgs {
    #[command(flatten)]
    pub data: AnalyzeArgs,
    /// The phase angle of the run, degrees (a fixed geometry); fitted when not given.
    #[arg(long)]
    pub phase_deg: Option<f64>,
    /// Ranked readings of the blind analysis that seed the search (best first).
    #[arg(long, default_value_t = 200)]
    pub seeds: usize,
    /// Seed of the search's random starts.
    #[arg(long, default_value_t = 1)]
    pub search_seed: u64,
    /// Keep the solutions within this many noise widths sqrt(2 nu) of the best chi^2.
    #[arg(long, default_value_t = 1.0)]
    pub noise_widths: f64,
    /// Scenario files and plots written for the best solutions (at most).
    #[arg(long, default_value_t = 5)]
    pub plotted: usize,
}

const HOURS: f64 = 24.0;

fn hours(v: Option<f64>) -> Value {
    v.map_or(Value::Null, |d| json!(d * HOURS))
}

fn solution_json(s: &Solution) -> Value {
    let p = &s.params;
    let tumbler = matches!(p.model, RotationModel::Tumbler(_));
    json!({
        "rank": s.rank,
        "mode": p.model.name(),
        "p_phi_l_hours": p.p_phi_l_days * HOURS,
        "sigma_p_phi_l_hours": hours(s.sigma_p_phi_l_days),
        "p_phi_s_hours": hours(s.p_phi_s_days),
        "sigma_p_phi_s_hours": hours(s.sigma_p_phi_s_days),
        "p_psi_hours": if tumbler { json!(p.p_psi_days * HOURS) } else { Value::Null },
        "sigma_p_psi_hours": hours(s.sigma_p_psi_days),
        "b_over_a": p.b_over_a,
        "sigma_b_over_a": s.sigma_b_over_a,
        "c_over_a": p.c_over_a,
        "sigma_c_over_a": s.sigma_c_over_a,
        "aspect_deg": p.aspect_deg,
        "sigma_aspect_deg": s.sigma_aspect_deg,
        "sun_position_angle_deg": p.sun_position_angle_deg,
        "phase_deg": p.phase_deg,
        "equivalent_poles_deg": s.equivalent_poles_deg.iter()
            .map(|(a, q)| json!({"aspect_deg": a, "sun_position_angle_deg": q}))
            .collect::<Vec<_>>(),
        "phi0_l_rad": p.phi0_rad,
        "t0_days": p.t0_days,
        "chi2": s.chi2,
        "reduced_chi2": s.reduced_chi2,
        "delta_chi2": s.delta_chi2,
        "bic": s.bic,
        "n_parameters": s.n_parameters,
    })
}

/// A `tumble simulate` scenario that renders the solution at the data's times (`times.csv`, on
/// the inversion's time axis): the state is given by its body angular velocity and S-convention
/// precession angle at the solution's `t0`, which is the scenario's `t = 0`.
fn scenario_toml(s: &Solution) -> Result<String> {
    let p = &s.params;
    let state = p.state()?;
    let w = state.omega_body_rad_per_day(p.t0_days);
    let phi_s = state.euler_angles(p.t0_days, Convention::S).phi_rad;
    Ok(format!(
        "# tumble invert: solution {rank} ({mode}, chi2 {chi2:.2}), Lommel-Seeliger ellipsoid.\n\
         # `tumble simulate` renders it at the data's times (from the data's reference time).\n\
         [shape]\nkind = \"ellipsoid\"\nsemi_axes_km = [1.0, {b:?}, {c:?}]\nresolution = 64\n\n\
         [spin]\nomega_rad_per_day = [{w0:?}, {w1:?}, {w2:?}]\nphi0_s_rad = {phi:?}\n\n\
         [geometry]\naspect_deg = {asp:?}\nphase_deg = {ph:?}\nsun_position_angle_deg = {pa:?}\n\n\
         [scattering]\nlaw = \"lommel-seeliger\"\n\n[times]\nfile = \"times.csv\"\n",
        rank = s.rank,
        mode = p.model.name(),
        chi2 = s.chi2,
        b = p.b_over_a,
        c = p.c_over_a,
        w0 = w[0],
        w1 = w[1],
        w2 = w[2],
        phi = phi_s,
        asp = p.aspect_deg,
        ph = p.phase_deg,
        pa = p.sun_position_angle_deg,
    ))
}

pub fn run_invert(args: &InvertArgs) -> Result<()> {
    let opts = InversionOptions {
        phase_deg: args.phase_deg,
        noise_widths: args.noise_widths,
        seed: args.search_seed,
        ..InversionOptions::default()
    };
    opts.validate()?;
    if args.seeds == 0 {
        bail!("--seeds must be at least 1");
    }
    let out = &args.data.out;
    if out.exists() && !out.is_dir() {
        bail!("--out {} exists and is not a folder", out.display());
    }
    let Prepared { data, options, .. } = prepare(&args.data)?;
    let inv_data = InversionData::from_fit_data(&data)?;
    let bar = Bar::new("analysis");
    let report = tumble::analysis::analyze(&data, &options, &bar)?;
    bar.finish();
    let seeds = seeds_from_report(&report, args.seeds);
    if seeds.is_empty() {
        bail!("the blind analysis found no period to start the inversion from");
    }
    let bar = Bar::new("inversion");
    let t = std::time::Instant::now();
    let inv = invert(&inv_data, &seeds, &opts, &bar)?;
    let elapsed = t.elapsed().as_secs_f64();
    bar.finish();

    let summary = summary_json(&inv, &report, seeds.len(), elapsed, &inv_data);
    let stage = out.with_file_name(format!(
        ".{}.tumble-invert-{}",
        out.file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| "invert".into()),
        std::process::id()
    ));
    let _ = fs::remove_dir_all(&stage);
    ensure_dir(&stage)?;
    let written = (|| -> Result<Vec<String>> {
        let mut names = vec!["solutions.json".to_string(), "times.csv".to_string()];
        write_atomic(
            &stage.join("solutions.json"),
            serde_json::to_string_pretty(&summary)?.as_bytes(),
        )?;
        write_atomic(
            &stage.join("times.csv"),
            csv_text(&["time_days"], inv_data.t_days().iter().map(|&t| vec![t])).as_bytes(),
        )?;
        for s in inv.solutions.iter().take(args.plotted) {
            let k = s.rank;
            let toml = scenario_toml(s)?;
            write_atomic(&stage.join(format!("solution_{k}.toml")), toml.as_bytes())?;
            let model = inv_data.fitted_mag(&s.params)?;
            let t = inv_data.t_days();
            let y = inv_data.mag();
            let resid: Vec<f64> = y.iter().zip(&model).map(|(a, b)| a - b).collect();
            let rows = (0..t.len()).map(|i| vec![t[i], y[i], model[i], resid[i]]);
            write_atomic(
                &stage.join(format!("model_{k}.csv")),
                csv_text(&["time_days", "mag", "model_mag", "residual_mag"], rows).as_bytes(),
            )?;
            let title = format!(
                "solution {k}: {} P_phi_L {:.4} h{} b/a {:.2} c/a {:.2}, reduced chi2 {:.2}",
                s.params.model.name(),
                s.params.p_phi_l_days * HOURS,
                if matches!(s.params.model, RotationModel::Tumbler(_)) {
                    format!(", P_psi {:.4} h,", s.params.p_psi_days * HOURS)
                } else {
                    ",".into()
                },
                s.params.b_over_a,
                s.params.c_over_a,
                s.reduced_chi2
            );
            plot_panels(
                &stage.join(format!("fit_{k}")),
                &[
                    Panel {
                        title,
                        x_label: "time from the reference (days)",
                        y_label: "magnitude (zero points fitted)",
                        series: vec![
                            Series {
                                label: "data",
                                x: t,
                                y,
                                points: true,
                                color: GREY,
                            },
                            Series {
                                label: "model",
                                x: t,
                                y: &model,
                                points: true,
                                color: RED,
                            },
                        ],
                        markers: vec![],
                        invert_y: true,
                    },
                    Panel {
                        title: "residuals".into(),
                        x_label: "time from the reference (days)",
                        y_label: "data - model (mag)",
                        series: vec![Series {
                            label: "residual",
                            x: t,
                            y: &resid,
                            points: true,
                            color: BLUE,
                        }],
                        markers: vec![],
                        invert_y: false,
                    },
                ],
            )?;
            names.push(format!("solution_{k}.toml"));
            names.push(format!("model_{k}.csv"));
            names.push(format!("fit_{k}.png"));
            names.push(format!("fit_{k}.svg"));
        }
        write_atomic(
            &stage.join("report.html"),
            report_html(&inv, &summary, args.plotted).as_bytes(),
        )?;
        names.push("report.html".into());
        Ok(names)
    })();
    let names = match written {
        Ok(n) => n,
        Err(e) => {
            let _ = fs::remove_dir_all(&stage);
            return Err(e);
        }
    };
    ensure_dir(out)?;
    for name in &names {
        fs::rename(stage.join(name), out.join(name))
            .with_context(|| format!("cannot move {name} into {}", out.display()))?;
    }
    let _ = fs::remove_dir_all(&stage);
    if args.data.json {
        outln!("{}", serde_json::to_string_pretty(&summary)?);
    } else {
        for s in &inv.solutions {
            outln!(
                "{:>2} {:<3} P_phi_L {:>10.5} h  P_psi {:>10.5} h  b/a {:.3}  c/a {:.3}  aspect {:5.1}  chi2r {:.3}  dchi2 {:.1}",
                s.rank,
                s.params.model.name(),
                s.params.p_phi_l_days * HOURS,
                s.params.p_psi_days * HOURS,
                s.params.b_over_a,
                s.params.c_over_a,
                s.params.aspect_deg,
                s.reduced_chi2,
                s.delta_chi2
            );
        }
        outln!("{}", summary["verdict"].as_str().unwrap_or(""));
        outln!(
            "{} solutions from {} seeds in {elapsed:.1} s; wrote {} ({})",
            inv.solutions.len(),
            seeds.len(),
            out.display(),
            names.join(", ")
        );
    }
    Ok(())
}

fn summary_json(
    inv: &Inversion,
    report: &tumble::analysis::Report,
    n_seeds: usize,
    elapsed_s: f64,
    data: &InversionData,
) -> Value {
    let verdict = match (
        inv.tumbler_minus_principal_axis_bic,
        &inv.best_principal_axis,
    ) {
        (Some(d), _) if d < -10.0 => format!(
            "a tumbler is preferred to a principal-axis rotator (BIC lower by {:.1})",
            -d
        ),
        (Some(d), _) if d > 10.0 => format!(
            "a principal-axis rotator is preferred to any tumbler found (BIC lower by {d:.1})"
        ),
        (Some(d), _) => format!(
            "the data do not tell a tumbler from a principal-axis rotator (BIC difference {d:.1})"
        ),
        (None, Some(_)) => "only principal-axis seeds: a principal-axis solution".into(),
        (None, None) => "no principal-axis seed: tumbler solutions only".into(),
    };
    json!({
        "points": data.len(),
        "zero_points": data.n_zero_points(),
        "seeds": n_seeds,
        "analysis_verdict": report.verdict,
        "verdict": verdict,
        "tumbler_minus_principal_axis_bic": inv.tumbler_minus_principal_axis_bic,
        "chi2_threshold": inv.chi2_threshold,
        "solutions": inv.solutions.iter().map(solution_json).collect::<Vec<_>>(),
        "best_principal_axis": inv.best_principal_axis.as_ref().map(solution_json),
        "starts_evaluated": inv.starts_evaluated,
        "local_fits": inv.local_fits,
        "model_evaluations_estimate": inv.model_evaluations_estimate,
        "model_points_per_s": inv.model_evaluations_estimate as f64 * data.len() as f64 / elapsed_s,
        "elapsed_s": elapsed_s,
        "model": "uniform triaxial ellipsoid, Lommel-Seeliger (closed form), fixed geometry",
    })
}

fn report_html(inv: &Inversion, summary: &Value, plotted: usize) -> String {
    let mut rows = String::new();
    for s in &inv.solutions {
        let p = &s.params;
        rows.push_str(&format!(
            "<tr><td>{}</td><td>{}</td><td>{:.5}</td><td>{}</td><td>{:.3}</td><td>{:.3}</td><td>{:.1}</td><td>{:.1}</td><td>{:.3}</td><td>{:.1}</td></tr>\n",
            s.rank,
            p.model.name(),
            p.p_phi_l_days * HOURS,
            if p.p_psi_days.is_finite() {
                format!("{:.5}", p.p_psi_days * HOURS)
            } else {
                "-".into()
            },
            p.b_over_a,
            p.c_over_a,
            p.aspect_deg,
            p.sun_position_angle_deg,
            s.reduced_chi2,
            s.delta_chi2
        ));
    }
    let mut figs = String::new();
    for s in inv.solutions.iter().take(plotted) {
        figs.push_str(&format!(
            "<h3>Solution {k}</h3><img src=\"fit_{k}.png\" alt=\"solution {k}\" width=\"900\">\n",
            k = s.rank
        ));
    }
    format!(
        "<!doctype html><html><head><meta charset=\"utf-8\"><title>tumble invert</title></head><body>\n\
         <h1>Physical-model inversion</h1>\n<p>{}</p>\n<p>{}</p>\n\
         <table border=\"1\" cellpadding=\"4\"><tr><th>rank</th><th>mode</th><th>P_phi_L (h)</th><th>P_psi (h)</th>\
         <th>b/a</th><th>c/a</th><th>aspect (deg)</th><th>Sun PA (deg)</th><th>reduced chi2</th><th>delta chi2</th></tr>\n{rows}</table>\n\
         <p>A fixed geometry leaves four poles that make the same lightcurve (the solution's, its mirror image in the \
         scattering plane, and both turned about the phase-angle bisector); solutions.json lists them.</p>\n{figs}</body></html>\n",
        escape(summary["model"].as_str().unwrap_or("")),
        escape(summary["verdict"].as_str().unwrap_or("")),
    )
}

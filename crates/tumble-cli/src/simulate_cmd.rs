//! `tumble simulate SCENARIO.toml --out DIR`: render a lightcurve.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, anyhow};
use clap::Args;
use tumble::rendering::Lightcurve;
use tumble::scenario::{RenderScenarioError, Resolved, Scenario};
use tumble::view::ViewData;

use crate::csvio::{csv_text, write_atomic};
use crate::output::{Staging, check_out};
use crate::plot::{self, Panel, Series};
use crate::progress_bar::Bar;
use crate::scenario::DiskFiles;
use crate::view_cmd::write_view;

#[derive(Args)]
pub struct SimulateArgs {
    /// Scenario file (TOML): [shape], [spin], [geometry], [scattering], [times], optional [render].
    pub scenario: PathBuf,
    /// Output folder: lightcurve.csv, lightcurve.png/.svg, scenario.resolved.toml, and
    /// view.html with attitudes.csv (the interactive view, as `tumble view` writes it).
    #[arg(long)]
    pub out: PathBuf,
}

/// Read, resolve and render a scenario file (the work of `simulate` and `view`, done by the
/// library's [`tumble::scenario::render_scenario`]); errors name the file.
pub fn render_scenario(path: &Path) -> Result<(Resolved, Lightcurve)> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    // Both messages start with the scenario's file (the parser's names the line).
    let name = path.display();
    let scenario = Scenario::parse(&text).map_err(|e| anyhow!("{name}: {e}"))?;
    let base = path.parent().map(PathBuf::from).unwrap_or_default();
    let bar = Bar::new("rendering");
    let rendered = tumble::scenario::render_scenario(scenario, &base, &DiskFiles, &bar);
    bar.finish();
    match rendered {
        Ok(out) => Ok(out),
        Err(RenderScenarioError::Scenario(e)) => Err(anyhow!("{name}: {e}")),
        // The renderer's message as the cause of "FILE: rendering", as before the move.
        Err(RenderScenarioError::Render(e)) => {
            Err(anyhow::Error::new(e).context(format!("{name}: rendering")))
        }
    }
}

/// The view of a rendered scenario (the page of `tumble view`).
pub fn view_data(title: &str, resolved: &Resolved, lc: &Lightcurve) -> Result<ViewData> {
    Ok(ViewData::new(
        title,
        &resolved.mesh,
        &resolved.state,
        &resolved.geometry,
        &resolved.law,
        lc,
    )?)
}

/// A scenario's file name, the title of its plots and view.
pub fn scenario_title(path: &Path) -> String {
    path.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default()
}

pub fn run_simulate(args: &SimulateArgs) -> Result<()> {
    check_out(&args.out)?;
    let (resolved, lc) = render_scenario(&args.scenario)?;
    let file_name = scenario_title(&args.scenario);
    let view = view_data(&file_name, &resolved, &lc)?;
    let stage = Staging::begin(&args.out)?;
    let rows = (0..lc.time_days.len()).map(|k| vec![lc.time_days[k], lc.flux[k], lc.mag[k]]);
    write_atomic(
        &stage.join("lightcurve.csv"),
        csv_text(&["time_days", "flux", "mag"], rows).as_bytes(),
    )?;
    let resolved_toml = format!(
        "# tumble simulate: the scenario with every default filled in (regenerates the same lightcurve)\n{}",
        resolved.scenario.to_toml()?
    );
    write_atomic(
        &stage.join("scenario.resolved.toml"),
        resolved_toml.as_bytes(),
    )?;
    let p = resolved.state.periods();
    // A long lightcurve is a solid band at this width: the second panel shows the first three
    // of the longest component period (P_phi_L, P_psi) in full.
    let longest = [p.phi_l_days, p.psi_days]
        .into_iter()
        .filter(|v| v.is_finite() && *v > 0.0)
        .fold(0.0, f64::max);
    let t_first = lc.time_days.first().copied().unwrap_or(0.0);
    let n_zoom = lc
        .time_days
        .iter()
        .take_while(|&&t| t <= t_first + 3.0 * longest)
        .count()
        .max(2)
        .min(lc.time_days.len());
    let zoom_title = format!(
        "the first {:.3} d (three times the longest period, {longest:.4} d)",
        lc.time_days
            .get(n_zoom.saturating_sub(1))
            .map_or(0.0, |t| t - t_first)
    );
    let panel = |title: String, n: usize| Panel {
        title,
        x_label: "time [days]",
        y_label: "relative magnitude",
        series: vec![Series {
            label: "lightcurve",
            x: &lc.time_days[..n],
            y: &lc.mag[..n],
            points: false,
            color: plot::BLUE,
            err: None,
        }],
        markers: vec![],
        invert_y: true,
        log_y: false,
    };
    let title = format!(
        "{} {}: P_phi_L = {:.4} d, P_psi = {:.4} d, P_phi_S = {:.4} d",
        resolved.state.mode(),
        file_name,
        p.phi_l_days,
        p.psi_days,
        p.phi_s_days
    );
    write_view(stage.dir(), "", &view)?;
    plot::plot_panels(
        &stage.join("lightcurve"),
        &[panel(title, lc.time_days.len()), panel(zoom_title, n_zoom)],
    )?;
    stage.commit()?;
    let (lo, hi) = lc
        .mag
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &m| {
            (a.min(m), b.max(m))
        });
    eprintln!(
        "{} times, {} facets, amplitude {:.3} mag; wrote {}",
        lc.time_days.len(),
        resolved.mesh.len(),
        hi - lo,
        args.out.display()
    );
    Ok(())
}

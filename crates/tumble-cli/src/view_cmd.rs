//! `tumble view SCENARIO.toml --out DIR`: the interactive view of a tumbling body (view.html) and
//! the attitudes it shows (attitudes.csv).

use std::path::{Path, PathBuf};

use anyhow::Result;
use clap::Args;
use tumble::view::{ViewData, page_html};

use crate::csvio::{csv_text, write_atomic};
use crate::output::{Staging, check_out};
use crate::simulate_cmd::{render_scenario, scenario_title, view_data};

#[derive(Args)]
pub struct ViewArgs {
    /// Scenario file (TOML), as for `tumble simulate`.
    pub scenario: PathBuf,
    /// Output folder: view.html (one self-contained page, nothing fetched when opened) and
    /// attitudes.csv (frame, time, emission time and the body-to-inertial quaternion of each
    /// frame the page shows).
    #[arg(long)]
    pub out: PathBuf,
}

/// Write the view of `data`: `view{suffix}.html` and `attitudes{suffix}.csv` (frame, time,
/// emission time and the body-to-inertial quaternion of each frame the page shows) in `dir`.
/// Returns the page's size in bytes.
pub fn write_view(dir: &Path, suffix: &str, data: &ViewData) -> Result<usize> {
    let page = page_html(data)?;
    let f = &data.frames;
    let rows = (0..f.t_days.len()).map(|k| {
        let q = f.quaternion_wxyz[k];
        vec![
            k as f64,
            f.t_days[k],
            f.emission_days[k],
            q[0],
            q[1],
            q[2],
            q[3],
        ]
    });
    write_atomic(&dir.join(format!("view{suffix}.html")), page.as_bytes())?;
    write_atomic(
        &dir.join(format!("attitudes{suffix}.csv")),
        csv_text(
            &["frame", "t_days", "emission_days", "qw", "qx", "qy", "qz"],
            rows,
        )
        .as_bytes(),
    )?;
    Ok(page.len())
}

pub fn run_view(args: &ViewArgs) -> Result<()> {
    check_out(&args.out)?;
    let (resolved, lc) = render_scenario(&args.scenario)?;
    let data = view_data(&scenario_title(&args.scenario), &resolved, &lc)?;
    let stage = Staging::begin(&args.out)?;
    let bytes = write_view(stage.dir(), "", &data)?;
    stage.commit()?;
    eprintln!(
        "{} frames of {} points, {} facets, {:.1} MB page; wrote {}",
        data.frames.t_days.len(),
        lc.time_days.len(),
        resolved.mesh.len(),
        bytes as f64 / 1e6,
        args.out.display()
    );
    Ok(())
}

//! Plots (PNG and SVG) with an embedded font, so they render on machines without fontconfig.

use std::path::Path;
use std::sync::Once;

use anyhow::{Result, anyhow};
use plotters::prelude::*;
use plotters::style::FontStyle;

use crate::csvio::temp_sibling;

/// DejaVu Sans (Bitstream Vera licence, `assets/DejaVuSans-LICENSE.txt`).
static FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");

fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The font is compiled in and known to parse; a failure here is a build defect.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

/// One series of a panel.
pub struct Series<'a> {
    pub label: &'a str,
    pub x: &'a [f64],
    pub y: &'a [f64],
    /// Points instead of a line.
    pub points: bool,
    pub color: RGBColor,
}

/// One panel: several series and vertical markers (e.g. identified peaks).
pub struct Panel<'a> {
    pub title: String,
    pub x_label: &'a str,
    pub y_label: &'a str,
    pub series: Vec<Series<'a>>,
    /// (x, label) markers drawn as thin vertical lines.
    pub markers: Vec<(f64, String)>,
    /// Plot y increasing downwards (magnitudes).
    pub invert_y: bool,
}

pub const BLUE: RGBColor = RGBColor(31, 90, 180);
pub const RED: RGBColor = RGBColor(200, 40, 40);
pub const GREY: RGBColor = RGBColor(120, 120, 120);

/// Draw stacked panels to `stem.png` and `stem.svg`, each written whole or not at all.
pub fn plot_panels(stem: &Path, panels: &[Panel<'_>]) -> Result<()> {
    register_font();
    let height = 360 * panels.len() as u32;
    let png = stem.with_extension("png");
    let svg = stem.with_extension("svg");
    let tmp_png = temp_sibling(&png);
    let tmp_svg = temp_sibling(&svg);
    let run = || -> Result<()> {
        {
            let root = BitMapBackend::new(&tmp_png, (1000, height)).into_drawing_area();
            draw(&root, panels)?;
            root.present().map_err(|e| anyhow!("{e}"))?;
        }
        {
            let root = SVGBackend::new(&tmp_svg, (1000, height)).into_drawing_area();
            draw(&root, panels)?;
            root.present().map_err(|e| anyhow!("{e}"))?;
        }
        std::fs::rename(&tmp_png, &png)?;
        std::fs::rename(&tmp_svg, &svg)?;
        Ok(())
    };
    let result = run();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp_png);
        let _ = std::fs::remove_file(&tmp_svg);
    }
    result.map_err(|e| anyhow!("cannot write plot {}: {e}", png.display()))
}

fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi > lo {
        (lo, hi)
    } else {
        (lo - 0.5, hi + 0.5)
    }
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    panels: &[Panel<'_>],
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(|e| anyhow!("{e}"))?;
    let areas = root.split_evenly((panels.len(), 1));
    for (area, panel) in areas.iter().zip(panels) {
        let (x0, x1) = range(panel.series.iter().flat_map(|s| s.x.iter().copied()));
        let (y0, y1) = range(panel.series.iter().flat_map(|s| s.y.iter().copied()));
        let pad = 0.05 * (y1 - y0);
        let (ya, yb) = if panel.invert_y {
            (y1 + pad, y0 - pad)
        } else {
            (y0 - pad, y1 + pad)
        };
        let mut chart = ChartBuilder::on(area)
            .caption(&panel.title, ("sans-serif", 18))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, ya..yb)
            .map_err(|e| anyhow!("{e}"))?;
        chart
            .configure_mesh()
            .x_desc(panel.x_label)
            .y_desc(panel.y_label)
            .label_style(("sans-serif", 13))
            .draw()
            .map_err(|e| anyhow!("{e}"))?;
        for (x, label) in &panel.markers {
            chart
                .draw_series(LineSeries::new([(*x, ya), (*x, yb)], GREY.mix(0.5)))
                .map_err(|e| anyhow!("{e}"))?;
            chart
                .draw_series(std::iter::once(Text::new(
                    label.clone(),
                    (*x, yb),
                    ("sans-serif", 12).into_font().color(&GREY),
                )))
                .map_err(|e| anyhow!("{e}"))?;
        }
        for s in &panel.series {
            let pts =
                s.x.iter()
                    .copied()
                    .zip(s.y.iter().copied())
                    .filter(|(x, y)| x.is_finite() && y.is_finite());
            let color = s.color;
            if s.points {
                chart
                    .draw_series(pts.map(|p| Circle::new(p, 2, color.filled())))
                    .map_err(|e| anyhow!("{e}"))?
                    .label(s.label)
                    .legend(move |(x, y)| Circle::new((x + 10, y), 3, color.filled()));
            } else {
                chart
                    .draw_series(LineSeries::new(pts, color.stroke_width(1)))
                    .map_err(|e| anyhow!("{e}"))?
                    .label(s.label)
                    .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], color));
            }
        }
        if panel.series.len() > 1 {
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .label_font(("sans-serif", 13))
                .draw()
                .map_err(|e| anyhow!("{e}"))?;
        }
    }
    Ok(())
}

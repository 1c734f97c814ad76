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
    /// One-sigma error bars of the points (drawn for point series).
    pub err: Option<&'a [f64]>,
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
    /// y on a logarithmic axis (powers: weak lines beside strong ones); values below the floor
    /// ([`LOG_FLOOR`] times the largest, or the lowest percent of the values) are drawn at it.
    pub log_y: bool,
}

/// Lowest value of a log axis, relative to the largest value.
pub const LOG_FLOOR: f64 = 1e-8;

/// A tick label: enough decimals for the axis's span, and never "-0".
pub fn tick_label(v: f64, span: f64) -> String {
    // About ten labelled ticks: one decimal more than the tenth of the span needs.
    let decimals = if span > 0.0 && span.is_finite() {
        (-(span / 10.0).log10().floor()).clamp(0.0, 8.0) as usize
    } else {
        2
    };
    let text = format!("{v:.decimals$}");
    if text
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        return text.trim_start_matches('-').to_string();
    }
    text
}

/// A log-axis tick label (the axis holds log10 of the value).
fn log_tick_label(v: f64) -> String {
    if (v - v.round()).abs() < 1e-9 {
        format!("1e{}", v.round() as i64)
    } else {
        format!("{:.1e}", 10f64.powf(v))
    }
}

/// The corner of the plot that the fewest points fall in (a quarter of each axis), for the
/// legend. `fx`, `fy` are the points' fractions of the axes, `fy` from the top.
pub fn emptiest_corner(points: impl Iterator<Item = (f64, f64)>) -> SeriesLabelPosition {
    let mut counts = [0usize; 4];
    for (fx, fy) in points {
        let col = if fx < 0.3 {
            0
        } else if fx > 0.7 {
            1
        } else {
            continue;
        };
        let row = if fy < 0.3 {
            0
        } else if fy > 0.7 {
            1
        } else {
            continue;
        };
        counts[row * 2 + col] += 1;
    }
    // Ties go to the upper right, then upper left.
    let order = [1, 0, 3, 2];
    let best = order
        .iter()
        .min_by_key(|&&i| counts[i])
        .copied()
        .unwrap_or(1);
    match best {
        0 => SeriesLabelPosition::UpperLeft,
        1 => SeriesLabelPosition::UpperRight,
        2 => SeriesLabelPosition::LowerLeft,
        _ => SeriesLabelPosition::LowerRight,
    }
}

/// Rows (0 at the top) for marker labels at `xs` (sorted by x here), so that labels closer than
/// `min_gap` (in x units) to one in the same row go to the next row; at most `rows` rows, and a
/// label with no free row is dropped (`None`).
pub fn label_rows(xs: &[f64], min_gap: f64, rows: usize) -> Vec<Option<usize>> {
    let mut order: Vec<usize> = (0..xs.len()).collect();
    order.sort_by(|&a, &b| xs[a].total_cmp(&xs[b]));
    let mut last: Vec<f64> = vec![f64::NEG_INFINITY; rows];
    let mut out = vec![None; xs.len()];
    for i in order {
        if let Some(r) = (0..rows).find(|&r| xs[i] - last[r] >= min_gap) {
            last[r] = xs[i];
            out[i] = Some(r);
        }
    }
    out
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
        // A log axis holds log10 of the values, floored at LOG_FLOOR of the largest.
        let y_top = panel
            .series
            .iter()
            .flat_map(|s| s.y.iter().copied())
            .filter(|v| v.is_finite())
            .fold(f64::NEG_INFINITY, f64::max);
        // The floor: LOG_FLOOR of the largest, or the lowest percent of the values if higher
        // (a few near-zero values would otherwise stretch the axis over decades of nothing).
        let mut positive: Vec<f64> = panel
            .series
            .iter()
            .flat_map(|s| s.y.iter().copied())
            .filter(|v| v.is_finite() && *v > 0.0)
            .collect();
        positive.sort_by(f64::total_cmp);
        let percentile = positive.get(positive.len() / 100).copied().unwrap_or(0.0);
        let floor = if y_top > 0.0 {
            (y_top * LOG_FLOOR).max(percentile)
        } else {
            LOG_FLOOR
        };
        let ty = |v: f64| {
            if panel.log_y { v.max(floor).log10() } else { v }
        };
        let (y0, y1) = range(panel.series.iter().flat_map(|s| {
            s.y.iter().enumerate().flat_map(move |(i, &v)| {
                let e = s.err.and_then(|e| e.get(i)).copied().unwrap_or(0.0);
                [ty(v - e), ty(v + e)]
            })
        }));
        let pad = 0.05 * (y1 - y0);
        // Room above the data for the marker labels.
        let top_pad = if panel.markers.is_empty() {
            pad
        } else {
            0.22 * (y1 - y0)
        };
        let (ya, yb) = if panel.invert_y {
            (y1 + pad, y0 - top_pad)
        } else {
            (y0 - pad, y1 + top_pad)
        };
        let mut chart = ChartBuilder::on(area)
            .caption(&panel.title, ("sans-serif", 18))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, ya..yb)
            .map_err(|e| anyhow!("{e}"))?;
        let (x_span, y_span) = (x1 - x0, (yb - ya).abs());
        let x_fmt = move |v: &f64| tick_label(*v, x_span);
        let y_fmt = move |v: &f64| {
            if panel.log_y {
                log_tick_label(*v)
            } else {
                tick_label(*v, y_span)
            }
        };
        chart
            .configure_mesh()
            .x_desc(panel.x_label)
            .y_desc(panel.y_label)
            .x_label_formatter(&x_fmt)
            .y_label_formatter(&y_fmt)
            .label_style(("sans-serif", 13))
            .draw()
            .map_err(|e| anyhow!("{e}"))?;
        let xs: Vec<f64> = panel.markers.iter().map(|m| m.0).collect();
        // A label is about 6% of a 1000-pixel plot wide.
        let rows = label_rows(&xs, 0.06 * x_span, 3);
        for ((x, label), row) in panel.markers.iter().zip(rows) {
            chart
                .draw_series(LineSeries::new([(*x, ya), (*x, yb)], GREY.mix(0.5)))
                .map_err(|e| anyhow!("{e}"))?;
            let Some(row) = row else { continue };
            // yb is the top of the plot either way up; rows go down from it.
            let y = yb + (ya - yb) * (0.01 + 0.06 * row as f64);
            chart
                .draw_series(std::iter::once(Text::new(
                    label.clone(),
                    (*x, y),
                    ("sans-serif", 12).into_font().color(&GREY),
                )))
                .map_err(|e| anyhow!("{e}"))?;
        }
        for s in &panel.series {
            let pts: Vec<(f64, f64)> =
                s.x.iter()
                    .copied()
                    .zip(s.y.iter().copied().map(ty))
                    .filter(|(x, y)| x.is_finite() && y.is_finite())
                    .collect();
            let color = s.color;
            if s.points {
                if let Some(err) = s.err {
                    let bars =
                        s.x.iter()
                            .zip(s.y)
                            .zip(err)
                            .filter(|((x, y), e)| x.is_finite() && y.is_finite() && e.is_finite())
                            .map(|((&x, &y), &e)| {
                                ErrorBar::new_vertical(
                                    x,
                                    ty(y - e),
                                    ty(y),
                                    ty(y + e),
                                    color.mix(0.35),
                                    0,
                                )
                            });
                    chart.draw_series(bars).map_err(|e| anyhow!("{e}"))?;
                }
                chart
                    .draw_series(pts.into_iter().map(|p| Circle::new(p, 2, color.filled())))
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
            let corner = emptiest_corner(panel.series.iter().flat_map(|s| {
                s.x.iter().zip(s.y).map(|(&x, &y)| {
                    (
                        (x - x0) / x_span.max(f64::MIN_POSITIVE),
                        (yb - ty(y)) / (yb - ya),
                    )
                })
            }));
            chart
                .configure_series_labels()
                .position(corner)
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .label_font(("sans-serif", 13))
                .draw()
                .map_err(|e| anyhow!("{e}"))?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_never_read_minus_zero() {
        assert_eq!(tick_label(-0.0, 1.0), "0.0");
        assert_eq!(tick_label(-1e-12, 0.5), "0.00");
        assert_eq!(tick_label(-0.25, 0.5), "-0.25");
        assert_eq!(tick_label(1234.0, 5000.0), "1234");
        assert_eq!(tick_label(0.2, 1.47), "0.2");
        assert_eq!(log_tick_label(-3.0), "1e-3");
    }

    #[test]
    fn close_marker_labels_go_to_other_rows_or_are_dropped() {
        // Three labels within one gap: three rows; a fourth has none left.
        let rows = label_rows(&[1.0, 1.01, 1.02, 1.03, 2.0], 0.1, 3);
        assert_eq!(rows, [Some(0), Some(1), Some(2), None, Some(0)]);
        // Far apart: all in the top row, whatever the input order.
        assert_eq!(label_rows(&[3.0, 1.0, 2.0], 0.5, 3), [Some(0); 3]);
    }

    #[test]
    fn the_legend_goes_where_the_data_are_not() {
        // Points fill the upper half: the legend goes low, to the right on a tie.
        let upper = (0..100).map(|i| (i as f64 / 100.0, 0.1));
        assert!(matches!(
            emptiest_corner(upper),
            SeriesLabelPosition::LowerRight
        ));
        // Empty everywhere: upper right.
        assert!(matches!(
            emptiest_corner(std::iter::empty()),
            SeriesLabelPosition::UpperRight
        ));
        // Only the upper right is crowded: upper left.
        let ur = (0..10).map(|_| (0.9, 0.1));
        assert!(matches!(
            emptiest_corner(ur),
            SeriesLabelPosition::UpperLeft
        ));
    }
}

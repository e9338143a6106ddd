//! Line plots of the figures: one or more panels side by side, written as SVG and PNG with
//! `plotters`. Text is drawn with the bundled DejaVu Sans font, so no system fonts are needed.

use crate::error::{CliError, CliResult};
use plotters::prelude::*;
use plotters::style::FontStyle;
use std::path::Path;
use std::sync::Once;

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    /// A solid line.
    Line,
    /// A dashed line.
    Dashed,
}

/// One curve of a panel.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend label.
    pub label: String,
    /// Abscissae.
    pub x: Vec<f64>,
    /// Ordinates.
    pub y: Vec<f64>,
    /// Drawing style.
    pub style: Style,
    /// Colour index (series with the same index share a colour).
    pub color: usize,
}

/// One set of axes.
#[derive(Debug, Clone)]
pub struct Panel {
    /// Caption above the axes.
    pub title: String,
    /// x-axis label.
    pub xlabel: String,
    /// y-axis label.
    pub ylabel: String,
    /// The curves.
    pub series: Vec<Series>,
}

const PANEL_W: u32 = 760;
const PANEL_H: u32 = 560;

static FONT: Once = Once::new();

fn register_font() {
    FONT.call_once(|| {
        let bytes: &'static [u8] = include_bytes!("../assets/DejaVuSans.ttf");
        // Registration only fails on a corrupt font, which the tests would catch.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, bytes);
    });
}

fn palette(i: usize) -> RGBColor {
    const C: [RGBColor; 8] = [
        RGBColor(0, 0, 0),
        RGBColor(31, 119, 180),
        RGBColor(214, 39, 40),
        RGBColor(44, 160, 44),
        RGBColor(148, 103, 189),
        RGBColor(255, 127, 14),
        RGBColor(140, 86, 75),
        RGBColor(23, 190, 207),
    ];
    C[i % C.len()]
}

fn bounds(panel: &Panel) -> (f64, f64, f64, f64) {
    let mut x0 = f64::INFINITY;
    let mut x1 = f64::NEG_INFINITY;
    let mut y0 = f64::INFINITY;
    let mut y1 = f64::NEG_INFINITY;
    for s in &panel.series {
        for (&x, &y) in s.x.iter().zip(&s.y) {
            if x.is_finite() && y.is_finite() {
                x0 = x0.min(x);
                x1 = x1.max(x);
                y0 = y0.min(y);
                y1 = y1.max(y);
            }
        }
    }
    if !x0.is_finite() {
        return (0.0, 1.0, -1.0, 1.0);
    }
    if x1 <= x0 {
        x1 = x0 + 1.0;
    }
    let span = if y1 > y0 {
        y1 - y0
    } else {
        y0.abs().max(1e-300)
    };
    // Headroom at the top keeps the legend off the curves.
    (x0, x1, y0 - 0.05 * span, y1 + 0.35 * span)
}

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, plotters::coord::Shift>,
    panels: &[Panel],
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let areas = root.split_evenly((1, panels.len().max(1)));
    for (panel, area) in panels.iter().zip(areas) {
        let (x0, x1, y0, y1) = bounds(panel);
        let mut chart = ChartBuilder::on(&area)
            .caption(&panel.title, ("sans-serif", 22))
            .margin(14)
            .x_label_area_size(48)
            .y_label_area_size(92)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .x_desc(&panel.xlabel)
            .y_desc(&panel.ylabel)
            .label_style(("sans-serif", 16))
            .axis_desc_style(("sans-serif", 18))
            .y_label_formatter(&|v| format_tick(*v, y1 - y0))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(|e| e.to_string())?;
        for s in &panel.series {
            let color = palette(s.color);
            let pts: Vec<(f64, f64)> =
                s.x.iter()
                    .zip(&s.y)
                    .filter(|(x, y)| x.is_finite() && y.is_finite())
                    .map(|(&x, &y)| (x, y))
                    .collect();
            let anno = match s.style {
                Style::Line => chart
                    .draw_series(LineSeries::new(pts, color.stroke_width(2)))
                    .map_err(|e| e.to_string())?,
                Style::Dashed => chart
                    .draw_series(DashedLineSeries::new(pts, 8, 5, color.stroke_width(2)))
                    .map_err(|e| e.to_string())?,
            };
            // Legend sample: one line, or two dashes for a dashed series.
            let (a, b) = if s.style == Style::Dashed {
                (8, 12)
            } else {
                (10, 10)
            };
            anno.label(&s.label).legend(move |(x, y)| {
                let w = color.stroke_width(2);
                EmptyElement::at((x, y))
                    + PathElement::new(vec![(0, 0), (a, 0)], w)
                    + PathElement::new(vec![(b, 0), (20, 0)], w)
            });
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 15))
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(|e| e.to_string())?;
    }
    root.present().map_err(|e| e.to_string())?;
    Ok(())
}

fn format_tick(v: f64, span: f64) -> String {
    let a = v.abs();
    if a <= 1e-9 * span {
        "0".into()
    } else if !(9.9e-5..1e5).contains(&a) {
        format!("{v:.1e}")
    } else {
        let s = format!("{v:.6}");
        let s = s.trim_end_matches('0').trim_end_matches('.');
        s.to_string()
    }
}

/// Writes `stem.svg` and `stem.png` in `dir` with the panels side by side.
///
/// # Errors
/// [`CliError::Compute`] when a file cannot be written.
pub fn write(dir: &Path, stem: &str, panels: &[Panel]) -> CliResult<()> {
    register_font();
    let size = (PANEL_W * panels.len().max(1) as u32, PANEL_H);
    let svg = dir.join(format!("{stem}.svg"));
    let png = dir.join(format!("{stem}.png"));
    draw(SVGBackend::new(&svg, size).into_drawing_area(), panels)
        .map_err(|e| CliError::Compute(format!("cannot write {}: {e}", svg.display())))?;
    draw(BitMapBackend::new(&png, size).into_drawing_area(), panels)
        .map_err(|e| CliError::Compute(format!("cannot write {}: {e}", png.display())))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_svg_and_png() {
        let dir = std::env::temp_dir().join(format!("fracosc-plot-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        let x: Vec<f64> = (0..100).map(|i| f64::from(i) / 50.0).collect();
        let y: Vec<f64> = x
            .iter()
            .map(|t| (-t).exp() * (20.0 * t).sin() * 1e-3)
            .collect();
        let panel = Panel {
            title: "test".into(),
            xlabel: "t".into(),
            ylabel: "y".into(),
            series: vec![
                Series {
                    label: "line".into(),
                    x: x.clone(),
                    y: y.clone(),
                    style: Style::Line,
                    color: 0,
                },
                Series {
                    label: "dash".into(),
                    x: x.clone(),
                    y: y.iter().map(|v| v * 0.5).collect(),
                    style: Style::Dashed,
                    color: 1,
                },
                Series {
                    label: "more".into(),
                    x,
                    y,
                    style: Style::Line,
                    color: 1,
                },
            ],
        };
        write(&dir, "t", &[panel.clone(), panel]).expect("plots");
        let svg = std::fs::read_to_string(dir.join("t.svg")).expect("svg");
        assert!(svg.contains("<svg") && svg.contains("dash"));
        let png = std::fs::read(dir.join("t.png")).expect("png");
        assert_eq!(&png[1..4], b"PNG");
        let _ = std::fs::remove_dir_all(&dir);
    }
}

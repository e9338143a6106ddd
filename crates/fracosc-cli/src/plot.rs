//! Line plots: a title, caption lines and one or more panels side by side, drawn once as SVG
//! with `plotters` and converted from that SVG to PNG (`resvg`, anti-aliased) and PDF
//! (`svg2pdf`, vector, text embedded).
//!
//! plotters' backends work in integer coordinates. To give the SVG sub-pixel precision the
//! picture is drawn [`SCALE`] times larger than its size and the SVG's `viewBox` maps it back,
//! so a coordinate has a resolution of 1/[`SCALE`] px: curves stay smooth when zoomed.
//!
//! Text is set in the bundled DejaVu Sans, both for plotters' text measurement and for the
//! PNG and PDF renderers (the font is loaded from memory; no system font is read), so the
//! output is the same on every machine and in every run, byte for byte.

use crate::error::{CliError, CliResult};
use plotters::prelude::*;
use plotters::style::FontStyle;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use resvg::usvg;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Once, OnceLock};

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    /// A solid line.
    Line,
    /// A dashed line.
    Dashed,
}

/// One curve of a panel. Non-finite values (and, on a log axis, values ≤ 0) leave gaps.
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
    /// Logarithmic y axis (base 10).
    pub log_y: bool,
    /// Logarithmic x axis (base 10): only positive abscissae are drawn.
    pub log_x: bool,
    /// The curves.
    pub series: Vec<Series>,
}

/// A whole picture: title, caption lines, panels side by side.
#[derive(Debug, Clone)]
pub struct Plot {
    /// Title above everything (empty: none).
    pub title: String,
    /// Lines of smaller text under the title (wrapped to the picture's width).
    pub caption: Vec<String>,
    /// The panels, left to right.
    pub panels: Vec<Panel>,
}

/// An image file format.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ImageFormat {
    /// Scalable vector graphics.
    Svg,
    /// Anti-aliased raster image at [`PNG_ZOOM`] times the picture's size.
    Png,
    /// Vector PDF with the text embedded.
    Pdf,
}

impl ImageFormat {
    /// The file extension (without the dot).
    pub fn extension(self) -> &'static str {
        match self {
            ImageFormat::Svg => "svg",
            ImageFormat::Png => "png",
            ImageFormat::Pdf => "pdf",
        }
    }

    /// The format named by a file's extension (case-insensitive), if it is one of ours.
    pub fn from_path(path: &Path) -> Option<ImageFormat> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "svg" => Some(ImageFormat::Svg),
            "png" => Some(ImageFormat::Png),
            "pdf" => Some(ImageFormat::Pdf),
            _ => None,
        }
    }
}

/// Drawing units per pixel of the picture (the SVG's coordinate resolution is 1/SCALE px).
pub const SCALE: u32 = 10;
/// Pixels of the PNG per pixel of the picture.
pub const PNG_ZOOM: f32 = 2.0;
/// Resolution assumed for the PDF page (a 760 px panel becomes 380 pt, 13.4 cm, wide).
const PDF_DPI: f32 = 144.0;

const PANEL_W: u32 = 760;
const PANEL_H: u32 = 560;
const TITLE_SIZE: u32 = 22;
const CAPTION_SIZE: u32 = 15;
const CAPTION_LINE: u32 = 20;
const FONT_FAMILY: &str = "DejaVu Sans";
const FONT_BYTES: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");

static PLOTTERS_FONT: Once = Once::new();

fn register_font() {
    PLOTTERS_FONT.call_once(|| {
        // Registration only fails on a corrupt font, which the tests would catch.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT_BYTES);
    });
}

/// The font database of the PNG and PDF renderers: the bundled font only.
fn fontdb() -> Arc<usvg::fontdb::Database> {
    static DB: OnceLock<Arc<usvg::fontdb::Database>> = OnceLock::new();
    DB.get_or_init(|| {
        let mut db = usvg::fontdb::Database::new();
        db.load_font_data(FONT_BYTES.to_vec());
        db.set_sans_serif_family(FONT_FAMILY);
        Arc::new(db)
    })
    .clone()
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

/// A length in pixels of the picture, in drawing units.
fn px(v: u32) -> u32 {
    v * SCALE
}

/// A length in pixels of the picture, in signed drawing units.
fn ipx(v: i32) -> i32 {
    v * SCALE as i32
}

/// The value drawn for `y` on the panel's axis, if it is drawn at all.
fn shown_y(y: f64, log_y: bool) -> Option<f64> {
    if !y.is_finite() {
        None
    } else if log_y {
        (y > 0.0).then(|| y.log10())
    } else {
        Some(y)
    }
}

/// The runs of consecutive drawable points of a series (a gap splits the line), in the
/// panel's drawn coordinates (log10 on a log axis).
fn runs(s: &Series, log_x: bool, log_y: bool) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    let mut cur = Vec::new();
    for (&x, &y) in s.x.iter().zip(&s.y) {
        match (shown_y(x, log_x), shown_y(y, log_y)) {
            (Some(u), Some(v)) => cur.push((u, v)),
            _ => {
                if !cur.is_empty() {
                    out.push(std::mem::take(&mut cur));
                }
            }
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

fn bounds(panel: &Panel) -> (f64, f64, f64, f64) {
    let mut x0 = f64::INFINITY;
    let mut x1 = f64::NEG_INFINITY;
    let mut y0 = f64::INFINITY;
    let mut y1 = f64::NEG_INFINITY;
    for s in &panel.series {
        for x in s.x.iter().filter_map(|&x| shown_y(x, panel.log_x)) {
            x0 = x0.min(x);
            x1 = x1.max(x);
        }
        for run in runs(s, panel.log_x, panel.log_y) {
            for (_, y) in run {
                y0 = y0.min(y);
                y1 = y1.max(y);
            }
        }
    }
    if !x0.is_finite() {
        return (0.0, 1.0, -1.0, 1.0);
    }
    if !y0.is_finite() {
        (y0, y1) = if panel.log_y {
            (-1.0, 0.0)
        } else {
            (-1.0, 1.0)
        };
    }
    if x1 <= x0 {
        x1 = x0 + 1.0;
    }
    if panel.log_y {
        // whole decades, with room for the legend at the top
        let lo = y0.floor();
        let hi = y1.ceil().max(lo + 1.0);
        return (x0, x1, lo, hi + 0.25 * (hi - lo));
    }
    let span = if y1 > y0 {
        y1 - y0
    } else {
        y0.abs().max(1e-300)
    };
    // Headroom at the top keeps the legend off the curves.
    (x0, x1, y0 - 0.05 * span, y1 + 0.35 * span)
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

/// A tick of a log axis: `1e-8` at whole decades, nothing between them.
fn format_log_tick(v: f64) -> String {
    let r = v.round();
    if (v - r).abs() < 1e-9 {
        if r == 0.0 {
            "1".into()
        } else {
            format!("1e{}", r as i64)
        }
    } else {
        String::new()
    }
}

/// Splits `text` into lines no wider than `width` drawing units in `font`.
fn wrap<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    text: &str,
    font: &TextStyle,
    width: u32,
) -> Vec<String> {
    let fits = |s: &str| {
        area.estimate_text_size(s, font)
            .map(|(w, _)| w <= width)
            .unwrap_or(true)
    };
    let mut lines = Vec::new();
    let mut cur = String::new();
    for word in text.split(' ') {
        let candidate = if cur.is_empty() {
            word.to_string()
        } else {
            format!("{cur} {word}")
        };
        if cur.is_empty() || fits(&candidate) {
            cur = candidate;
        } else {
            lines.push(std::mem::replace(&mut cur, word.to_string()));
        }
    }
    if !cur.is_empty() {
        lines.push(cur);
    }
    lines
}

/// The header's lines (title, then the wrapped caption) for a picture `width` px wide.
fn header_lines(plot: &Plot, width: u32) -> Vec<(String, u32)> {
    register_font();
    // a throwaway backend only to measure text
    let mut sink = String::new();
    let area = SVGBackend::with_string(&mut sink, (px(width), px(100))).into_drawing_area();
    let mut out = Vec::new();
    if !plot.title.is_empty() {
        let font = ("sans-serif", px(TITLE_SIZE)).into_text_style(&area);
        for l in wrap(&area, &plot.title, &font, px(width - 40)) {
            out.push((l, TITLE_SIZE));
        }
    }
    let font = ("sans-serif", px(CAPTION_SIZE)).into_text_style(&area);
    for c in &plot.caption {
        for l in wrap(&area, c, &font, px(width - 40)) {
            out.push((l, CAPTION_SIZE));
        }
    }
    out
}

fn header_height(lines: &[(String, u32)]) -> u32 {
    if lines.is_empty() {
        return 0;
    }
    16 + lines
        .iter()
        .map(|(_, size)| {
            if *size == TITLE_SIZE {
                30
            } else {
                CAPTION_LINE
            }
        })
        .sum::<u32>()
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    panel: &Panel,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let (x0, x1, y0, y1) = bounds(panel);
    let mut builder = ChartBuilder::on(area);
    builder
        .margin(px(14))
        .margin_right(px(26))
        .x_label_area_size(px(48))
        .y_label_area_size(px(92));
    if !panel.title.is_empty() {
        builder.caption(&panel.title, ("sans-serif", px(20)));
    }
    let mut chart = builder.build_cartesian_2d(x0..x1, y0..y1).map_err(e)?;
    let span = y1 - y0;
    let log_y = panel.log_y;
    let ticks = move |v: &f64| {
        if log_y {
            format_log_tick(*v)
        } else {
            format_tick(*v, span)
        }
    };
    let log_x = panel.log_x;
    let xspan = x1 - x0;
    let xticks = move |v: &f64| {
        if log_x {
            format_log_tick(*v)
        } else {
            format_tick(*v, xspan)
        }
    };
    let mut mesh = chart.configure_mesh();
    mesh.x_desc(&panel.xlabel)
        .x_label_formatter(&xticks)
        .y_desc(&panel.ylabel)
        .label_style(("sans-serif", px(16)))
        .axis_desc_style(("sans-serif", px(18)))
        .y_label_formatter(&ticks)
        .set_all_tick_mark_size(px(5))
        .axis_style(BLACK.stroke_width(px(1)))
        .bold_line_style(RGBColor(215, 215, 215).stroke_width(px(1)))
        .light_line_style(RGBColor(238, 238, 238).stroke_width(px(1)));
    if log_y {
        // one label per decade where the range allows it
        let decades = (y1 - y0).round().max(1.0) as usize;
        mesh.y_labels(decades + 1);
    }
    if log_x {
        let decades = (x1 - x0).round().max(1.0) as usize;
        mesh.x_labels(decades + 1);
    }
    mesh.draw().map_err(e)?;
    for s in &panel.series {
        let color = palette(s.color);
        let stroke = color.stroke_width(px(2));
        let mut pieces = runs(s, panel.log_x, panel.log_y);
        if pieces.is_empty() {
            // nothing to draw; keep the legend entry
            pieces.push(Vec::new());
        }
        // Legend sample: one line, or two dashes for a dashed series.
        let (a, b) = if s.style == Style::Dashed {
            (ipx(8), ipx(12))
        } else {
            (ipx(10), ipx(10))
        };
        for (i, run) in pieces.into_iter().enumerate() {
            let anno = match s.style {
                Style::Line => chart.draw_series(LineSeries::new(run, stroke)).map_err(e)?,
                Style::Dashed => chart
                    .draw_series(DashedLineSeries::new(run, ipx(8), ipx(5), stroke))
                    .map_err(e)?,
            };
            if i == 0 {
                anno.label(&s.label).legend(move |(x, y)| {
                    EmptyElement::at((x, y))
                        + PathElement::new(vec![(0, 0), (a, 0)], stroke)
                        + PathElement::new(vec![(b, 0), (ipx(20), 0)], stroke)
                });
            }
        }
    }
    chart
        .configure_series_labels()
        // opaque: a translucent fill would make svg2pdf emit several transparency groups,
        // which it lists in hash-map order, so the PDF's bytes would vary from run to run
        .background_style(WHITE)
        .border_style(BLACK.stroke_width(px(1)))
        .margin(px(8))
        .legend_area_size(px(28))
        .label_font(("sans-serif", px(15)))
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(e)?;
    Ok(())
}

/// The picture's size in pixels.
fn size(plot: &Plot) -> (u32, u32, Vec<(String, u32)>) {
    let w = PANEL_W * plot.panels.len().max(1) as u32;
    let lines = header_lines(plot, w);
    let h = PANEL_H + header_height(&lines);
    (w, h, lines)
}

/// The SVG text of the picture: drawn at [`SCALE`] times its size, shown at its size.
///
/// # Errors
/// A message from plotters (not expected for finite data).
pub fn svg(plot: &Plot) -> Result<String, String> {
    register_font();
    let (w, h, lines) = size(plot);
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, (px(w), px(h))).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let head = header_height(&lines);
        let (top, body) = root.split_vertically(px(head));
        let mut y = 12;
        for (line, size) in &lines {
            let (color, step) = if *size == TITLE_SIZE {
                (BLACK, 30)
            } else {
                (RGBColor(60, 60, 60), CAPTION_LINE)
            };
            let style = ("sans-serif", px(*size))
                .into_font()
                .color(&color)
                .pos(Pos::new(HPos::Center, VPos::Top));
            top.draw_text(line, &style, (ipx(w as i32 / 2), ipx(y)))
                .map_err(|e| e.to_string())?;
            y += step as i32;
        }
        let areas = body.split_evenly((1, plot.panels.len().max(1)));
        for (panel, area) in plot.panels.iter().zip(&areas) {
            draw_panel(area, panel)?;
        }
        root.present().map_err(|e| e.to_string())?;
    }
    // show the drawing at its size: the viewBox keeps the SCALE-times finer coordinates
    let big = format!("width=\"{}\" height=\"{}\"", px(w), px(h));
    let small = format!("width=\"{w}\" height=\"{h}\"");
    if !text.contains(&big) {
        return Err("unexpected SVG header from plotters".into());
    }
    Ok(text.replacen(&big, &small, 1))
}

fn tree(svg: &str) -> Result<usvg::Tree, String> {
    let opts = usvg::Options {
        font_family: FONT_FAMILY.into(),
        fontdb: fontdb(),
        ..usvg::Options::default()
    };
    usvg::Tree::from_str(svg, &opts).map_err(|e| e.to_string())
}

/// The PNG bytes of an SVG picture, anti-aliased, at [`PNG_ZOOM`] times its size.
///
/// # Errors
/// A message when the SVG cannot be parsed or rendered.
pub fn png(svg: &str) -> Result<Vec<u8>, String> {
    let tree = tree(svg)?;
    let size = tree
        .size()
        .to_int_size()
        .scale_by(PNG_ZOOM)
        .ok_or("empty picture")?;
    let mut pixmap =
        resvg::tiny_skia::Pixmap::new(size.width(), size.height()).ok_or("picture too large")?;
    pixmap.fill(resvg::tiny_skia::Color::WHITE);
    resvg::render(
        &tree,
        resvg::tiny_skia::Transform::from_scale(PNG_ZOOM, PNG_ZOOM),
        &mut pixmap.as_mut(),
    );
    // opaque (white background): RGB, adaptive filters and strong deflate keep the file
    // small (tiny-skia's own encoder writes RGBA with fast settings, about 5 times larger)
    let rgb: Vec<u8> = pixmap
        .pixels()
        .iter()
        .flat_map(|p| {
            let c = p.demultiply();
            [c.red(), c.green(), c.blue()]
        })
        .collect();
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, pixmap.width(), pixmap.height());
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        enc.set_compression(png::Compression::Best);
        enc.set_adaptive_filter(png::AdaptiveFilterType::Adaptive);
        let mut w = enc.write_header().map_err(|e| e.to_string())?;
        w.write_image_data(&rgb).map_err(|e| e.to_string())?;
    }
    Ok(out)
}

/// The PDF bytes of an SVG picture (vector, the text embedded as a font subset).
///
/// # Errors
/// A message when the SVG cannot be parsed or converted.
pub fn pdf(svg: &str) -> Result<Vec<u8>, String> {
    let tree = tree(svg)?;
    svg2pdf::to_pdf(
        &tree,
        svg2pdf::ConversionOptions::default(),
        svg2pdf::PageOptions { dpi: PDF_DPI },
    )
    .map_err(|e| e.to_string())
}

/// The bytes of the picture in `format`.
///
/// # Errors
/// [`CliError::Compute`] when the picture cannot be drawn or converted.
pub fn render(plot: &Plot, format: ImageFormat) -> CliResult<Vec<u8>> {
    let svg = svg(plot).map_err(|e| CliError::Compute(format!("cannot draw the plot: {e}")))?;
    let bytes = match format {
        ImageFormat::Svg => Ok(svg.into_bytes()),
        ImageFormat::Png => png(&svg),
        ImageFormat::Pdf => pdf(&svg),
    };
    bytes.map_err(|e| {
        CliError::Compute(format!(
            "cannot convert the plot to {}: {e}",
            format.extension()
        ))
    })
}

fn write_file(path: &Path, bytes: &[u8]) -> CliResult<()> {
    std::fs::write(path, bytes)
        .map_err(|e| CliError::Compute(format!("cannot write {}: {e}", path.display())))
}

/// Writes the picture to `path` in `format`.
///
/// # Errors
/// [`CliError::Compute`] when the picture cannot be drawn or the file written.
pub fn write(path: &Path, format: ImageFormat, plot: &Plot) -> CliResult<()> {
    write_file(path, &render(plot, format)?)
}

/// Writes `stem.svg`, `stem.png` and `stem.pdf` in `dir` (the SVG drawn once); returns the
/// paths written.
///
/// # Errors
/// [`CliError::Compute`] when a picture cannot be drawn or a file written.
pub fn write_all(dir: &Path, stem: &str, plot: &Plot) -> CliResult<Vec<PathBuf>> {
    let svg = svg(plot).map_err(|e| CliError::Compute(format!("cannot draw {stem}: {e}")))?;
    let mut out = Vec::new();
    for format in [ImageFormat::Svg, ImageFormat::Png, ImageFormat::Pdf] {
        let bytes = match format {
            ImageFormat::Svg => Ok(svg.clone().into_bytes()),
            ImageFormat::Png => png(&svg),
            ImageFormat::Pdf => pdf(&svg),
        }
        .map_err(|e| CliError::Compute(format!("cannot convert {stem} to {format:?}: {e}")))?;
        let path = dir.join(format!("{stem}.{}", format.extension()));
        write_file(&path, &bytes)?;
        out.push(path);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Plot {
        let x: Vec<f64> = (0..100).map(|i| f64::from(i) / 50.0).collect();
        let y: Vec<f64> = x
            .iter()
            .map(|t| (-t).exp() * (20.0 * t).sin() * 1e-3)
            .collect();
        let panel = Panel {
            title: "test".into(),
            xlabel: "t".into(),
            ylabel: "y".into(),
            log_y: false,
            log_x: false,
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
            ],
        };
        let mut log = panel.clone();
        log.log_y = true;
        log.series[0].y = y.iter().map(|v| v.abs()).collect();
        Plot {
            title: "a title with α = π/4".into(),
            caption: vec!["a caption line".into()],
            panels: vec![panel, log],
        }
    }

    #[test]
    fn svg_has_sub_pixel_coordinates_and_png_pdf_convert() {
        let plot = sample();
        let s = svg(&plot).expect("svg");
        let (w, h, _) = size(&plot);
        assert!(
            s.contains(&format!("width=\"{w}\" height=\"{h}\"")),
            "{s:.300}"
        );
        assert!(s.contains(&format!("viewBox=\"0 0 {} {}\"", w * SCALE, h * SCALE)));
        assert!(s.contains("dash") && s.contains("α = π/4"));
        let p = png(&s).expect("png");
        assert_eq!(&p[1..4], b"PNG");
        // the IHDR width is the picture's width times the zoom
        let pw = u32::from_be_bytes([p[16], p[17], p[18], p[19]]);
        assert_eq!(pw, (w as f32 * PNG_ZOOM) as u32);
        let d = pdf(&s).expect("pdf");
        assert!(d.starts_with(b"%PDF-"));
        // the same picture twice gives the same bytes
        assert_eq!(pdf(&svg(&plot).expect("svg")).expect("pdf"), d);
    }

    #[test]
    fn gaps_split_lines_and_log_axes_skip_nonpositive_values() {
        let s = Series {
            label: "e".into(),
            x: vec![0.0, 1.0, 2.0, 3.0, 4.0],
            y: vec![0.0, 1e-3, f64::NAN, 1e-5, 1e-4],
            style: Style::Line,
            color: 0,
        };
        assert_eq!(runs(&s, false, true).len(), 2);
        assert_eq!(runs(&s, false, true)[0], vec![(1.0, -3.0)]);
        assert_eq!(runs(&s, false, false).len(), 2);
        assert_eq!(runs(&s, false, false)[0].len(), 2);
        assert_eq!(format_log_tick(-8.0), "1e-8");
        assert_eq!(format_log_tick(-8.5), "");
        assert_eq!(format_log_tick(0.0), "1");
    }

    #[test]
    fn formats_follow_the_extension() {
        assert_eq!(
            ImageFormat::from_path(Path::new("a/b.PDF")),
            Some(ImageFormat::Pdf)
        );
        assert_eq!(ImageFormat::from_path(Path::new("b.gif")), None);
        assert_eq!(ImageFormat::from_path(Path::new("b")), None);
    }
}

//! `fracosc figure 1|2|3|4|all|bagley-torvik|frf|transient|random|mdof --out DIR`: recomputes the paper's
//! figures and the others of `fracosc-paper` and writes, per figure, `NAME.svg`, `NAME.png`,
//! `NAME.pdf` and `NAME.csv` (the plotted data) into DIR. `all` is Figures 1–4.

use crate::common::{Format, Table, fmt_f64};
use crate::error::{CliError, CliResult};
use crate::plot::{self, Series, Style};
use clap::Args;
use fracosc_paper::{CurveKind, Figure, Scale};
use serde_json::json;
use std::path::{Path, PathBuf};

/// Flags of `fracosc figure`.
#[derive(Debug, Clone, Args)]
pub struct FigureArgs {
    /// Which figure: 1, 2, 3, 4, all (Figures 1–4), bagley-torvik (y'' + D^{3/2} y + y =
    /// 8·(t ≤ 1)), frf (Bode plot of the paper's oscillator for α = 0.25…1.5), transient
    /// (the harmonic response minus its steady state, decaying like t^(−1−α)) or random
    /// (σ_y(t) under white noise from rest, approaching the stationary value) or mdof (a
    /// 3-storey building with a fractional damper at its base: free vibration and a sampled
    /// ground acceleration).
    #[arg(value_name = "1|2|3|4|all|bagley-torvik|frf|transient|random|mdof")]
    which: String,
    /// Output directory (created if missing); each figure is written as NAME.svg, NAME.png,
    /// NAME.pdf and NAME.csv.
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
}

/// One figure to compute.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Which {
    Paper(u32),
    BagleyTorvik,
    Frf,
    Transient,
    Random,
    Mdof,
}

fn style(kind: CurveKind) -> Style {
    match kind {
        CurveKind::Accurate | CurveKind::Force => Style::Line,
        CurveKind::Wavelet => Style::Dashed,
    }
}

/// The figure as a picture.
fn picture(fig: &Figure) -> plot::Plot {
    plot::Plot {
        title: fig.title.clone(),
        caption: fig.caption.clone(),
        panels: fig
            .panels
            .iter()
            .map(|p| plot::Panel {
                title: p.title.clone(),
                xlabel: if fig.x_label == "omega" {
                    "ω".into()
                } else {
                    fig.x_label.clone()
                },
                ylabel: p.ylabel.clone(),
                log_y: p.scale == Scale::Log10,
                log_x: fig.x_log,
                series: p
                    .curves
                    .iter()
                    .map(|c| Series {
                        label: c.label.clone(),
                        x: fig.t.clone(),
                        y: c.values.clone(),
                        style: style(c.kind),
                        color: c.group,
                    })
                    .collect(),
            })
            .collect(),
    }
}

/// The plotted data: `t` and one column per curve.
fn table(fig: &Figure) -> Table {
    let curves: Vec<&fracosc_paper::Curve> = fig.panels.iter().flat_map(|p| &p.curves).collect();
    let mut table = Table {
        header: std::iter::once(fig.x_label.clone())
            .chain(curves.iter().map(|c| c.column.clone()))
            .collect(),
        rows: Vec::new(),
    };
    for (i, t) in fig.t.iter().enumerate() {
        let mut row = vec![fmt_f64(*t)];
        row.extend(curves.iter().map(|c| fmt_f64(c.values[i])));
        table.rows.push(row);
    }
    table
}

fn write_figure(dir: &Path, fig: &Figure) -> CliResult<Vec<PathBuf>> {
    let table = table(fig);
    table.check(&format!("figure {}", fig.name))?;
    let mut written = plot::write_all(dir, &fig.name, &picture(fig))?;
    let csv = dir.join(format!("{}.csv", fig.name));
    std::fs::write(&csv, table.to_csv()?)
        .map_err(|e| CliError::Compute(format!("cannot write {}: {e}", csv.display())))?;
    written.push(csv);
    Ok(written)
}

fn parse(which: &str) -> CliResult<Vec<Which>> {
    match which {
        "all" => Ok((1..=4).map(Which::Paper).collect()),
        "bagley-torvik" => Ok(vec![Which::BagleyTorvik]),
        "frf" => Ok(vec![Which::Frf]),
        "transient" => Ok(vec![Which::Transient]),
        "random" => Ok(vec![Which::Random]),
        "mdof" => Ok(vec![Which::Mdof]),
        s => match s.parse::<u32>() {
            Ok(n @ 1..=4) => Ok(vec![Which::Paper(n)]),
            _ => Err(CliError::BadInput(format!(
                "invalid figure '{}': allowed values are 1, 2, 3, 4, all, bagley-torvik, frf, transient, random and mdof",
                crate::error::shown(s)
            ))),
        },
    }
}

/// Runs the command; returns the list of files written.
pub fn run(a: &FigureArgs, format: Format) -> CliResult<String> {
    let which = parse(&a.which)?;
    std::fs::create_dir_all(&a.out).map_err(|e| {
        CliError::BadInput(format!(
            "--out {}: cannot create the directory: {e}",
            a.out.display()
        ))
    })?;
    let mut written = Vec::new();
    for w in which {
        let fig = match w {
            Which::Paper(n) => fracosc_paper::figure(n),
            Which::BagleyTorvik => fracosc_paper::bagley_torvik::figure(),
            Which::Frf => fracosc_paper::frequency::frf_figure(),
            Which::Transient => fracosc_paper::frequency::transient_figure(),
            Which::Random => fracosc_paper::frequency::random_figure(),
            Which::Mdof => fracosc_paper::mdof::figure(),
        }
        .map_err(|e| {
            let name = match w {
                Which::Paper(n) => format!("figure {n}"),
                Which::BagleyTorvik => "figure bagley-torvik".into(),
                Which::Frf => "figure frf".into(),
                Which::Transient => "figure transient".into(),
                Which::Random => "figure random".into(),
                Which::Mdof => "figure mdof".into(),
            };
            CliError::Compute(format!("{name} cannot be computed: {e}"))
        })?;
        written.extend(write_figure(&a.out, &fig)?);
    }
    let files: Vec<String> = written.iter().map(|p| p.display().to_string()).collect();
    match format {
        Format::Json => Ok(format!("{}\n", json!({ "files": files }))),
        Format::Csv => {
            let mut s = String::from("file\n");
            for f in &files {
                s.push_str(f);
                s.push('\n');
            }
            Ok(s)
        }
    }
}

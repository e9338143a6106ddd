//! `fracosc figure 1|2|3|4|all --out DIR`: recomputes the paper's figures and writes, per
//! figure, `figN.svg`, `figN.png` and `figN.csv` (the plotted data) into DIR.

use crate::common::{Format, Table, fmt_f64};
use crate::error::{CliError, CliResult};
use crate::plot::{self, Series, Style};
use clap::Args;
use fracosc::paper::{self, CurveKind, Figure};
use serde_json::json;
use std::path::{Path, PathBuf};

/// Flags of `fracosc figure`.
#[derive(Debug, Clone, Args)]
pub struct FigureArgs {
    /// Which figure: 1, 2, 3, 4 or all.
    #[arg(value_name = "1|2|3|4|all")]
    which: String,
    /// Output directory (created if missing).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
}

fn style(kind: CurveKind) -> Style {
    match kind {
        CurveKind::Accurate | CurveKind::Force => Style::Line,
        CurveKind::Wavelet => Style::Dashed,
    }
}

fn write_figure(dir: &Path, fig: &Figure) -> CliResult<Vec<PathBuf>> {
    let stem = format!("fig{}", fig.number);
    let panels: Vec<plot::Panel> = fig
        .panels
        .iter()
        .map(|p| plot::Panel {
            title: p.title.clone(),
            xlabel: "t".into(),
            ylabel: p.ylabel.clone(),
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
        .collect();
    plot::write(dir, &stem, &panels)?;
    let curves: Vec<&paper::Curve> = fig.panels.iter().flat_map(|p| &p.curves).collect();
    let mut table = Table {
        header: std::iter::once("t".to_string())
            .chain(curves.iter().map(|c| c.column.clone()))
            .collect(),
        rows: Vec::new(),
    };
    for (i, t) in fig.t.iter().enumerate() {
        let mut row = vec![fmt_f64(*t)];
        row.extend(curves.iter().map(|c| fmt_f64(c.values[i])));
        table.rows.push(row);
    }
    let csv = dir.join(format!("{stem}.csv"));
    std::fs::write(&csv, table.to_csv()?)
        .map_err(|e| CliError::Compute(format!("cannot write {}: {e}", csv.display())))?;
    Ok(vec![
        dir.join(format!("{stem}.svg")),
        dir.join(format!("{stem}.png")),
        csv,
    ])
}

/// Runs the command; returns the list of files written.
pub fn run(a: &FigureArgs, format: Format) -> CliResult<String> {
    let numbers: Vec<u32> = match a.which.as_str() {
        "all" => vec![1, 2, 3, 4],
        s => match s.parse::<u32>() {
            Ok(n @ 1..=4) => vec![n],
            _ => {
                return Err(CliError::BadInput(format!(
                    "invalid figure '{s}': allowed values are 1, 2, 3, 4 and all"
                )));
            }
        },
    };
    std::fs::create_dir_all(&a.out).map_err(|e| {
        CliError::BadInput(format!(
            "--out {}: cannot create the directory: {e}",
            a.out.display()
        ))
    })?;
    let mut written = Vec::new();
    for n in numbers {
        let fig = paper::figure(n).map_err(|e| CliError::Compute(e.to_string()))?;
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

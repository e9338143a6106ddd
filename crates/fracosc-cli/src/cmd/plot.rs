//! `fracosc plot FILE.csv [--x t] [--y y,ydot] [--log-y] [--title TEXT] --out FILE.svg|png|pdf`:
//! plots columns of any CSV file (a header row, then numbers; lines starting with `#` are
//! comments; `-` reads standard input) in the style of `fracosc figure`.
//!
//! Defaults: `--x t` when the file has a column `t` (else its first column), `--y` every
//! other column. An empty cell leaves a gap in its curve; any other cell that is not a
//! number is refused with its line number.

use crate::common::Format;
use crate::error::{CliError, CliResult, shown};
use crate::plot::{self, ImageFormat, Series, Style};
use clap::Args;
use serde_json::json;
use std::io::Read;
use std::path::PathBuf;

/// Largest CSV input read, in bytes (64 MiB).
pub const MAX_BYTES: u64 = 64 << 20;
/// Most data rows plotted.
pub const MAX_ROWS: usize = 1_000_000;
/// Most curves in one plot.
pub const MAX_CURVES: usize = 32;
/// Most points drawn in one plot (rows × curves), which bounds the size of the image files.
pub const MAX_POINTS: usize = 4_000_000;

/// Flags of `fracosc plot`.
#[derive(Debug, Clone, Args)]
pub struct PlotArgs {
    /// The CSV file (header row, `#` comments); `-` reads standard input.
    #[arg(value_name = "FILE")]
    file: String,
    /// The column for the x axis (default: `t` if present, else the first column).
    #[arg(long, value_name = "COLUMN")]
    x: Option<String>,
    /// Comma-separated columns to plot against x (default: every other column).
    #[arg(long, value_name = "COLUMNS", value_delimiter = ',')]
    y: Vec<String>,
    /// Logarithmic y axis (values ≤ 0 leave gaps).
    #[arg(long = "log-y")]
    log_y: bool,
    /// Logarithmic x axis (values ≤ 0 leave gaps), e.g. for `fracosc frf` output.
    #[arg(long = "log-x")]
    log_x: bool,
    /// Title above the plot (default: the file name).
    #[arg(long, value_name = "TEXT")]
    title: Option<String>,
    /// The image to write; its extension chooses the format: .svg, .png or .pdf.
    #[arg(long, value_name = "FILE")]
    out: PathBuf,
}

/// The columns of a CSV file, by name.
#[derive(Debug, Clone, PartialEq)]
struct Data {
    header: Vec<String>,
    /// `columns[j][i]`: row i of column j (NaN for an empty cell).
    columns: Vec<Vec<f64>>,
}

fn read_input(file: &str) -> CliResult<Vec<u8>> {
    let bad = |why: String| CliError::BadInput(format!("FILE {}: {why}", shown(file)));
    let mut bytes = Vec::new();
    let res = if file == "-" {
        std::io::stdin()
            .lock()
            .take(MAX_BYTES + 1)
            .read_to_end(&mut bytes)
    } else {
        std::fs::File::open(file).and_then(|f| f.take(MAX_BYTES + 1).read_to_end(&mut bytes))
    };
    res.map_err(|e| bad(format!("cannot read it: {e}")))?;
    if bytes.len() as u64 > MAX_BYTES {
        return Err(bad(format!(
            "more than {MAX_BYTES} bytes (64 MiB, the limit of an input)"
        )));
    }
    Ok(bytes)
}

/// Parses CSV text: the first line that is not a comment is the header.
fn parse(file: &str, bytes: &[u8]) -> CliResult<Data> {
    let bad = |why: String| CliError::BadInput(format!("FILE {}: {why}", shown(file)));
    let mut rdr = csv::ReaderBuilder::new()
        .has_headers(true)
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .from_reader(bytes);
    let header: Vec<String> = rdr
        .headers()
        .map_err(|e| bad(format!("cannot read the header: {e}")))?
        .iter()
        .map(str::to_string)
        .collect();
    if header.is_empty() || header.iter().all(String::is_empty) {
        return Err(bad("no header row (column names) found".into()));
    }
    if let Some(h) = header.iter().find(|h| h.parse::<f64>().is_ok()) {
        return Err(bad(format!(
            "the first line must be a header of column names, not numbers ('{}')",
            shown(h)
        )));
    }
    let mut columns = vec![Vec::new(); header.len()];
    for rec in rdr.records() {
        let rec = rec.map_err(|e| match e.position() {
            Some(p) => bad(format!("line {}: {e}", p.line())),
            None => bad(e.to_string()),
        })?;
        let line = rec.position().map_or(0, csv::Position::line);
        if columns[0].len() >= MAX_ROWS {
            return Err(bad(format!(
                "more than {MAX_ROWS} rows (the limit of a plot)"
            )));
        }
        for (j, cell) in rec.iter().enumerate() {
            let v = if cell.is_empty() {
                f64::NAN
            } else {
                match cell.parse::<f64>() {
                    Ok(v) if v.is_finite() => v,
                    _ => {
                        return Err(bad(format!(
                            "line {line}, column '{}': '{}' is not a finite number",
                            header[j],
                            shown(cell)
                        )));
                    }
                }
            };
            columns[j].push(v);
        }
    }
    if columns[0].is_empty() {
        return Err(bad("no data rows after the header".into()));
    }
    Ok(Data { header, columns })
}

fn column(data: &Data, flag: &str, name: &str) -> CliResult<usize> {
    data.header.iter().position(|h| h == name).ok_or_else(|| {
        CliError::BadInput(format!(
            "{flag}: column '{}' is not in the file (its columns: {})",
            shown(name),
            data.header.join(", ")
        ))
    })
}

/// Runs the command; returns the file written.
pub fn run(a: &PlotArgs, format: Format) -> CliResult<String> {
    let image = ImageFormat::from_path(&a.out).ok_or_else(|| {
        CliError::BadInput(format!(
            "--out {}: the extension must be .svg, .png or .pdf (it chooses the format)",
            shown(&a.out.display().to_string())
        ))
    })?;
    let data = parse(&a.file, &read_input(&a.file)?)?;
    let xi = match &a.x {
        Some(name) => column(&data, "--x", name)?,
        None => data.header.iter().position(|h| h == "t").unwrap_or(0),
    };
    let ys: Vec<usize> = if a.y.is_empty() {
        (0..data.header.len()).filter(|&j| j != xi).collect()
    } else {
        a.y.iter()
            .map(|name| column(&data, "--y", name))
            .collect::<CliResult<_>>()?
    };
    if ys.is_empty() {
        return Err(CliError::BadInput(format!(
            "--y: nothing to plot: the file has only the column '{}'",
            data.header[xi]
        )));
    }
    if ys.len() > MAX_CURVES {
        return Err(CliError::BadInput(format!(
            "--y: {} columns given; at most {MAX_CURVES} curves fit in one plot",
            ys.len()
        )));
    }
    let points = ys.len().saturating_mul(data.columns[xi].len());
    if points > MAX_POINTS {
        return Err(CliError::BadInput(format!(
            "--y: {} curves of {} rows are {points} points; at most {MAX_POINTS} are drawn in one plot",
            ys.len(),
            data.columns[xi].len()
        )));
    }
    let series = ys
        .iter()
        .enumerate()
        .map(|(k, &j)| Series {
            label: data.header[j].clone(),
            x: data.columns[xi].clone(),
            y: data.columns[j].clone(),
            style: Style::Line,
            color: k,
        })
        .collect();
    let name = if a.file == "-" {
        "standard input".to_string()
    } else {
        a.file.clone()
    };
    let picture = plot::Plot {
        title: a.title.clone().unwrap_or(name),
        caption: Vec::new(),
        panels: vec![plot::Panel {
            title: String::new(),
            xlabel: data.header[xi].clone(),
            ylabel: if ys.len() == 1 {
                data.header[ys[0]].clone()
            } else {
                String::new()
            },
            log_y: a.log_y,
            log_x: a.log_x,
            series,
        }],
    };
    plot::write(&a.out, image, &picture)?;
    let file = a.out.display().to_string();
    Ok(match format {
        Format::Json => format!("{}\n", json!({ "files": [file] })),
        Format::Csv => format!("file\n{file}\n"),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_comments_gaps_and_refuses_text_with_its_line() {
        let text = "# made by hand\nt,y\n0,1\n# a comment inside\n0.5,\n1,3\n";
        let d = parse("x.csv", text.as_bytes()).expect("parses");
        assert_eq!(d.header, vec!["t", "y"]);
        assert_eq!(d.columns[0], vec![0.0, 0.5, 1.0]);
        assert!(d.columns[1][1].is_nan());
        let e = parse("x.csv", b"t,y\n0,1\n1,abc\n").expect_err("text");
        assert!(
            matches!(&e, CliError::BadInput(m) if m.contains("line 3") && m.contains("'abc'")),
            "{e}"
        );
        let e = parse("x.csv", b"0,1\n1,2\n").expect_err("no header");
        assert!(
            matches!(&e, CliError::BadInput(m) if m.contains("header")),
            "{e}"
        );
    }
}

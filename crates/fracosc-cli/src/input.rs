//! Points read from a file or standard input (`--t-file`, `--z-file`, later `--omega-file`):
//! one value per line (blank lines and lines starting with `#` skipped) or, with
//! `--column NAME`, the named column of a CSV file with a header. A bad line is bad input
//! (exit 2) whose message names the flag, the file and the line number.

use crate::error::{CliError, CliResult, shown};
use std::io::{BufRead, Read};
use std::path::Path;

/// Longest line of a point file, in bytes (a value is at most 10,000 characters).
pub const MAX_LINE: usize = 16_384;

/// Most points read from one file (as many as `--t-range` allows).
pub const MAX_FILE_POINTS: usize = crate::common::MAX_POINTS;

/// A reader that refuses lines longer than [`MAX_LINE`] bytes (so `/dev/zero` or a file
/// without line breaks is refused at its first line instead of exhausting memory).
struct LineLimit<R> {
    inner: R,
    run: usize,
    line: usize,
}

impl<R: Read> Read for LineLimit<R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.inner.read(buf)?;
        for &b in &buf[..n] {
            if b == b'\n' {
                self.run = 0;
                self.line += 1;
            } else {
                self.run += 1;
                if self.run > MAX_LINE {
                    return Err(std::io::Error::new(
                        std::io::ErrorKind::InvalidData,
                        format!(
                            "line {} is longer than {MAX_LINE} bytes (the limit of a line)",
                            self.line + 1
                        ),
                    ));
                }
            }
        }
        Ok(n)
    }
}

/// Opens `path` (`-`: standard input) behind a line-length guard.
fn open(path: &Path) -> std::io::Result<Box<dyn BufRead>> {
    let inner: Box<dyn Read> = if path.as_os_str() == "-" {
        Box::new(std::io::stdin())
    } else {
        Box::new(std::fs::File::open(path)?)
    };
    Ok(Box::new(std::io::BufReader::with_capacity(
        1 << 16,
        LineLimit {
            inner,
            run: 0,
            line: 0,
        },
    )))
}

/// The name a file is called by in messages (`-` is standard input).
pub fn file_name(path: &Path) -> String {
    if path.as_os_str() == "-" {
        "standard input".into()
    } else {
        path.display().to_string()
    }
}

/// Reads the values of `path` for `flag`, calling `each(line, value)` for every value in
/// order (`line` is 1-based). Without `column`: one value per line, trimmed; blank lines and
/// lines whose first non-blank character is `#` skipped. With `column`: the CSV column of
/// that header name (`#` comment lines and blank lines skipped). An error from `each` is
/// reported as `flag FILE: line N: 'value': why` (exit 2). Returns the number of values.
///
/// # Errors
/// Bad input naming `flag` for an unreadable file, a line over [`MAX_LINE`] bytes, an unknown
/// column, a malformed CSV record, more than [`MAX_FILE_POINTS`] values, no value at all, or
/// a value `each` refuses.
pub fn read_values(
    flag: &str,
    path: &Path,
    column: Option<&str>,
    mut each: impl FnMut(usize, &str) -> Result<(), String>,
) -> CliResult<usize> {
    let name = file_name(path);
    let bad = |why: String| CliError::BadInput(format!("{flag} {name}: {why}"));
    let at = |line: usize, value: &str, why: String| {
        CliError::BadInput(format!(
            "{flag} {name}: line {line}: '{}': {why}",
            shown(value)
        ))
    };
    let io = |e: std::io::Error| bad(format!("cannot read: {e}"));
    let reader = open(path).map_err(io)?;
    let mut count = 0usize;
    let mut push = |line: usize, value: &str| -> CliResult<()> {
        count += 1;
        if count > MAX_FILE_POINTS {
            return Err(bad(format!(
                "more than {MAX_FILE_POINTS} values (the limit of one input)"
            )));
        }
        each(line, value).map_err(|why| at(line, value, why))
    };
    match column {
        None => {
            for (i, line) in reader.lines().enumerate() {
                let line = line.map_err(io)?;
                let v = line.trim();
                if v.is_empty() || v.starts_with('#') {
                    continue;
                }
                push(i + 1, v)?;
            }
        }
        Some(col) => {
            let mut rdr = csv::ReaderBuilder::new()
                .has_headers(true)
                .comment(Some(b'#'))
                .trim(csv::Trim::All)
                .from_reader(reader);
            let header = rdr
                .headers()
                .map_err(|e| bad(format!("cannot read the header: {}", csv_why(&e))))?
                .clone();
            let Some(j) = header.iter().position(|h| h == col) else {
                let names: Vec<&str> = header.iter().collect();
                return Err(CliError::BadInput(format!(
                    "--column {}: no such column in the header of {name} (columns: {})",
                    shown(col),
                    shown(&names.join(", "))
                )));
            };
            let mut rec = csv::StringRecord::new();
            loop {
                match rdr.read_record(&mut rec) {
                    Ok(true) => {}
                    Ok(false) => break,
                    Err(e) => {
                        let line = e.position().map_or(0, |p| p.line() as usize);
                        return Err(bad(format!("line {line}: {}", csv_why(&e))));
                    }
                }
                let line = rec.position().map_or(0, |p| p.line() as usize);
                let Some(v) = rec.get(j) else {
                    return Err(bad(format!("line {line}: no column {}", j + 1)));
                };
                push(line, v)?;
            }
        }
    }
    if count == 0 {
        return Err(bad("no values (blank lines and # comments only)".into()));
    }
    Ok(count)
}

/// A csv error in words (an I/O error from the line guard keeps its message).
fn csv_why(e: &csv::Error) -> String {
    match e.kind() {
        csv::ErrorKind::Io(io) => io.to_string(),
        csv::ErrorKind::UnequalLengths {
            expected_len, len, ..
        } => format!("{len} fields where the header has {expected_len}"),
        _ => e.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tmp(name: &str, text: &str) -> std::path::PathBuf {
        let p = std::env::temp_dir().join(format!("fracosc-input-{}-{name}", std::process::id()));
        std::fs::write(&p, text).expect("temp file");
        p
    }

    #[test]
    fn lines_skip_blanks_and_comments_and_keep_line_numbers() {
        let p = tmp("lines", "# t\n1\n\n  2.5 \n# more\n3\n");
        let mut got = Vec::new();
        let n = read_values("--t-file", &p, None, |l, v| {
            got.push((l, v.to_string()));
            Ok(())
        })
        .expect("reads");
        assert_eq!(n, 3);
        assert_eq!(
            got,
            vec![(2, "1".into()), (4, "2.5".into()), (6, "3".into())]
        );
    }

    #[test]
    fn a_csv_column_by_name() {
        let p = tmp("csv", "# comment\nt,f\n0,1\n0.5,2\n");
        let mut got = Vec::new();
        read_values("--t-file", &p, Some("f"), |l, v| {
            got.push((l, v.to_string()));
            Ok(())
        })
        .expect("reads");
        assert_eq!(got, vec![(3, "1".into()), (4, "2".into())]);
        let e = read_values("--t-file", &p, Some("x"), |_, _| Ok(())).expect_err("no x");
        assert!(matches!(e, CliError::BadInput(ref m) if m.contains("--column x")));
    }

    #[test]
    fn a_refused_value_names_flag_and_line() {
        let p = tmp("bad", "1\n2\nbanana\n");
        let e = read_values("--t-file", &p, None, |_, v| {
            v.parse::<f64>().map(|_| ()).map_err(|e| e.to_string())
        })
        .expect_err("banana");
        assert!(
            matches!(e, CliError::BadInput(ref m) if m.contains("--t-file") && m.contains("line 3"))
        );
    }

    #[test]
    fn an_endless_line_is_refused() {
        let p = tmp("long", &"1".repeat(MAX_LINE + 10));
        let e = read_values("--t-file", &p, None, |_, _| Ok(())).expect_err("long");
        assert!(matches!(e, CliError::BadInput(ref m) if m.contains("line 1 is longer")));
    }
}

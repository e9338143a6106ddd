//! Streamed output: rows are computed in chunks, checked (no NaN/inf printed) and written
//! through a buffer, so memory does not grow with the number of points. Output up to
//! [`HOLD_BYTES`] is held until the command succeeds (nothing is printed on failure); a
//! longer output is written as it goes, and a failure after that point ends it early with a
//! message saying the output is incomplete (and the usual non-zero exit code).
//!
//! Also the progress bar (stderr, terminals only) and the chunk size.

use crate::common::Table;
use crate::error::{CliError, CliResult};
use std::io::{IsTerminal, Write};

/// Points computed (in parallel) and written per chunk.
pub const CHUNK: usize = 4096;

/// Inputs with fewer points than this are computed on the calling thread: a few thousand
/// cheap points take milliseconds, and waking the pool's workers costs more CPU than they save
/// (the output is the same either way).
pub const PARALLEL_FROM: usize = 4096;

/// Output held back until success; beyond it the output is streamed.
pub const HOLD_BYTES: usize = 4 << 20;

/// Bytes written to stdout at a time once streaming.
const FLUSH_BYTES: usize = 1 << 16;

/// Standard output behind a buffer that holds the first [`HOLD_BYTES`].
pub struct Out {
    buf: Vec<u8>,
    streaming: bool,
    /// Rows of data written so far (for the "incomplete" message).
    rows: usize,
}

impl Default for Out {
    fn default() -> Self {
        Out::new()
    }
}

impl Out {
    /// An empty output.
    pub fn new() -> Out {
        Out {
            buf: Vec::with_capacity(FLUSH_BYTES),
            streaming: false,
            rows: 0,
        }
    }

    /// Appends bytes, writing to stdout when the buffer is full.
    pub fn put(&mut self, bytes: &[u8]) -> CliResult<()> {
        if self.streaming && bytes.len() >= FLUSH_BYTES {
            // a large piece goes out directly, after what is buffered
            self.drain()?;
            let mut stdout = std::io::stdout().lock();
            return stdout
                .write_all(bytes)
                .and_then(|()| stdout.flush())
                .map_err(|_| CliError::Closed);
        }
        self.buf.extend_from_slice(bytes);
        let limit = if self.streaming {
            FLUSH_BYTES
        } else {
            HOLD_BYTES
        };
        if self.buf.len() >= limit {
            self.streaming = true;
            self.drain()?;
        }
        Ok(())
    }

    fn drain(&mut self) -> CliResult<()> {
        let mut stdout = std::io::stdout().lock();
        let r = stdout.write_all(&self.buf).and_then(|()| stdout.flush());
        self.buf.clear();
        r.map_err(|_| CliError::Closed)
    }

    /// Counts a finished row of data.
    pub fn row_done(&mut self) {
        self.rows += 1;
    }

    /// Counts `n` finished rows of data.
    pub fn rows_done(&mut self, n: usize) {
        self.rows += n;
    }

    /// Writes what is left (success).
    ///
    /// # Errors
    /// [`CliError::Closed`] when stdout is closed (the caller ends quietly).
    pub fn finish(mut self) -> CliResult<()> {
        self.drain()
    }

    /// `e` as the command's error; once part of the output was written, the message says
    /// the output is incomplete.
    pub fn fail(&mut self, e: CliError) -> CliError {
        if !self.streaming {
            return e;
        }
        // the rows already formatted go out too, so the count below is what was printed
        if self.drain().is_err() {
            return CliError::Closed;
        }
        let note = format!(
            " (the output above is incomplete: it stops after {} rows)",
            self.rows
        );
        match e {
            CliError::BadInput(m) => CliError::BadInput(m + &note),
            CliError::Compute(m) => CliError::Compute(m + &note),
            other => other,
        }
    }
}

impl Write for Out {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.put(buf)
            .map_err(|_| std::io::Error::from(std::io::ErrorKind::BrokenPipe))?;
        Ok(buf.len())
    }
    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

/// Text built in place: a buffer kept at its full length with a cursor, so every cell is
/// formatted straight into it (no string per cell, no copy of variable length), and its
/// allocation is reused from chunk to chunk (no page faults after the first chunk).
#[derive(Debug, Default)]
pub struct Text {
    buf: Vec<u8>,
    len: usize,
}

impl Text {
    /// An empty text.
    pub fn new() -> Text {
        Text::default()
    }

    /// Empties the text, keeping its allocation.
    pub fn clear(&mut self) {
        self.len = 0;
    }

    /// The text so far.
    pub fn as_bytes(&self) -> &[u8] {
        &self.buf[..self.len]
    }

    /// Makes room for `n` more bytes.
    #[inline]
    pub fn reserve(&mut self, n: usize) {
        if self.len + n > self.buf.len() {
            self.grow(n);
        }
    }

    #[cold]
    fn grow(&mut self, n: usize) {
        let want = (self.len + n).max(2 * self.buf.len()).max(1 << 12);
        self.buf.resize(want, 0);
    }

    /// Appends one byte (after [`Text::reserve`] made room; else it grows first).
    #[inline]
    pub fn byte(&mut self, b: u8) {
        self.reserve(1);
        self.buf[self.len] = b;
        self.len += 1;
    }

    /// Appends a CSV line: the cells of `row` as [`write_cells`](crate::common::write_cells)
    /// writes them (`R` ≥ `N · (EXP_ROOM + 1)`, its room) and a newline.
    #[inline]
    pub fn csv_line<const N: usize, const R: usize>(&mut self, row: &[Option<f64>; N]) {
        self.reserve(R + 1);
        if let Some(room) = self.buf[self.len..].first_chunk_mut::<R>() {
            self.len += crate::common::write_cells(room, row);
        }
        self.byte(b'\n');
    }
}

/// Writes a CSV row of numeric cells (numbers never need quoting).
pub fn csv_row<S: AsRef<str>>(out: &mut Out, cells: &[S]) -> CliResult<()> {
    for (i, c) in cells.iter().enumerate() {
        if i > 0 {
            out.put(b",")?;
        }
        out.put(c.as_ref().as_bytes())?;
    }
    out.put(b"\n")
}

/// A JSON object written key by key, arrays element by element. Every value goes through
/// serde_json, so numbers and strings are written as `serde_json` writes them.
pub struct Json<'o> {
    out: &'o mut Out,
    first_key: bool,
    first_item: bool,
}

impl<'o> Json<'o> {
    /// Opens the object.
    pub fn begin(out: &'o mut Out) -> CliResult<Json<'o>> {
        out.put(b"{")?;
        Ok(Json {
            out,
            first_key: true,
            first_item: true,
        })
    }

    fn key(&mut self, k: &str) -> CliResult<()> {
        if !self.first_key {
            self.out.put(b",")?;
        }
        self.first_key = false;
        self.value(&serde_json::Value::from(k))?;
        self.out.put(b":")
    }

    fn value<T: serde::Serialize + ?Sized>(&mut self, v: &T) -> CliResult<()> {
        serde_json::to_writer(&mut *self.out, v).map_err(|e| {
            if e.is_io() {
                CliError::Closed
            } else {
                CliError::Compute(format!("cannot write json: {e}"))
            }
        })
    }

    /// A key with a whole value.
    pub fn field<T: serde::Serialize + ?Sized>(&mut self, k: &str, v: &T) -> CliResult<()> {
        self.key(k)?;
        self.value(v)
    }

    /// Opens an array under `k`.
    pub fn open(&mut self, k: &str) -> CliResult<()> {
        self.key(k)?;
        self.first_item = true;
        self.out.put(b"[")
    }

    /// One element of the open array.
    pub fn item<T: serde::Serialize + ?Sized>(&mut self, v: &T) -> CliResult<()> {
        if !self.first_item {
            self.out.put(b",")?;
        }
        self.first_item = false;
        self.value(v)
    }

    /// One element of the open array: the cell [`fmt_f64`](crate::common::fmt_f64) gives for
    /// a finite `x` as a JSON string, or `null` for `None` (the bytes of
    /// `item(&fmt_f64(x))`: the cell's characters need no escapes), without a string per
    /// cell.
    pub fn item_f64(&mut self, x: Option<f64>) -> CliResult<()> {
        use crate::common::{EXP_ROOM, write_exp};
        if !self.first_item {
            self.out.put(b",")?;
        }
        self.first_item = false;
        let Some(x) = x else {
            return self.out.put(b"null");
        };
        let mut b = [b'"'; EXP_ROOM + 2];
        let n = if x == 0.0 {
            b[1..4].copy_from_slice(b"0e0");
            3
        } else if let Some(room) = b[1..].first_chunk_mut::<EXP_ROOM>() {
            write_exp(room, x)
        } else {
            0
        };
        b[n + 1] = b'"';
        self.out.put(&b[..n + 2])
    }

    /// Closes the open array.
    pub fn close(&mut self) -> CliResult<()> {
        self.out.put(b"]")
    }

    /// Closes the object and ends the line.
    pub fn end(self) -> CliResult<()> {
        self.out.put(b"}\n")
    }

    /// The output below (to count rows).
    pub fn out(&mut self) -> &mut Out {
        self.out
    }
}

/// The rows of `range`, formatted by `cells` in parallel and checked (the output contract:
/// finite decimals only; the first bad cell in row order is reported as [`check_rows`]
/// reports it).
pub fn format_rows(
    header: &[&str],
    range: std::ops::Range<usize>,
    hint: &str,
    cells: impl Fn(usize) -> Vec<String> + Sync,
) -> CliResult<Vec<Vec<String>>> {
    use rayon::prelude::*;
    let rows: Vec<Vec<String>> = range
        .into_par_iter()
        .with_min_len(256)
        .map(&cells)
        .collect();
    let fine = rows
        .par_iter()
        .with_min_len(256)
        .all(|r| r.iter().all(|c| crate::common::is_finite_decimal(c)));
    if fine {
        Ok(rows)
    } else {
        check_rows(header, rows, hint)
    }
}

/// Checks a chunk of formatted rows (the output contract: finite decimals only) against
/// `header`, with `hint` saying what a non-finite value means.
pub fn check_rows(
    header: &[&str],
    rows: Vec<Vec<String>>,
    hint: &str,
) -> CliResult<Vec<Vec<String>>> {
    let t = Table {
        header: header.iter().map(|s| (*s).to_string()).collect(),
        rows,
    };
    t.check(hint)?;
    Ok(t.rows)
}

/// Whether work of `points` points at `digits` digits is expected to take more than about
/// a second (worth a progress bar).
pub fn expect_slow(points: usize, digits: u32) -> bool {
    points > 50_000 || (digits > 50 && points > 4) || (digits > 15 && points > 500)
}

/// A progress bar on stderr, drawn only when stderr is a terminal and the work is slow.
pub struct Progress(Option<indicatif::ProgressBar>);

impl Progress {
    /// A bar over `total` points when `slow` and stderr is a terminal; otherwise nothing.
    pub fn new(total: usize, slow: bool) -> Progress {
        if !(slow && std::io::stderr().is_terminal()) {
            return Progress(None);
        }
        let bar = indicatif::ProgressBar::with_draw_target(
            Some(total as u64),
            indicatif::ProgressDrawTarget::stderr(),
        );
        if let Ok(style) = indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/{len} points, {elapsed} elapsed, about {eta} left",
        ) {
            bar.set_style(style);
        }
        Progress(Some(bar))
    }

    /// A spinner for work that is slow but not counted in points.
    pub fn spinner(slow: bool, what: &str) -> Progress {
        if !(slow && std::io::stderr().is_terminal()) {
            return Progress(None);
        }
        let bar =
            indicatif::ProgressBar::with_draw_target(None, indicatif::ProgressDrawTarget::stderr());
        bar.set_message(what.to_string());
        bar.enable_steady_tick(std::time::Duration::from_millis(200));
        Progress(Some(bar))
    }

    /// `n` more points done.
    pub fn inc(&self, n: usize) {
        if let Some(b) = &self.0 {
            b.inc(n as u64);
        }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        if let Some(b) = &self.0 {
            b.finish_and_clear();
        }
    }
}

/// Runs `f` over `0..n` in chunks of [`CHUNK`] with a progress bar, stopping at the first
/// error.
pub fn chunks(
    n: usize,
    progress: &Progress,
    mut f: impl FnMut(std::ops::Range<usize>) -> CliResult<()>,
) -> CliResult<()> {
    let mut start = 0;
    while start < n {
        let end = (start + CHUNK).min(n);
        f(start..end)?;
        progress.inc(end - start);
        start = end;
    }
    Ok(())
}

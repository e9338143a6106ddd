//! `fracosc frf`: the receptance `H(iω) = 1/(k − mω² + c(iω)^α)` and the damper element
//! `k + c(iω)^α` on a list or range of frequencies, or the resonance (`--resonance`), in f64
//! (digits ≤ 15) or to D digits.

use crate::common::{self, Format, Num, OscArgs, check_digits, fmt_f64, fmt_mp, num_f64, num_mp};
use crate::error::{CliError, CliResult};
use crate::stream::{Json, Out, Progress, Text, chunks, csv_row, expect_slow};
use clap::Args;
use fracosc::frequency::{self as freq, Frf, Oscillator, OscillatorMp, Response, mp};
use rug::Float;
use serde_json::{Value, json};

/// Flags of `fracosc frf`.
#[derive(Debug, Clone, Args)]
pub struct FrfArgs {
    #[command(flatten)]
    osc: OscArgs,
    /// Correct significant digits wanted; above 15 the rug path is used.
    #[arg(long, value_name = "D", default_value_t = 15)]
    digits: u32,
    /// Explicit frequencies W1,W2,... (ω ≥ 0, rad per unit time).
    #[arg(
        long = "omega",
        value_name = "W1,W2,...",
        allow_hyphen_values = true,
        conflicts_with_all = ["omega_range", "omega_file"]
    )]
    omega: Option<String>,
    /// N ≥ 2 frequencies from W0 to W1 inclusive, written W0:W1:N (equally spaced, or
    /// log-spaced with --log).
    #[arg(
        long = "omega-range",
        value_name = "W0:W1:N",
        allow_hyphen_values = true,
        conflicts_with = "omega_file"
    )]
    omega_range: Option<String>,
    /// Frequencies from a file (`-`: standard input), one per line (blank lines and `#`
    /// comments skipped), or the CSV column named by `--column`.
    #[arg(long = "omega-file", value_name = "FILE")]
    omega_file: Option<std::path::PathBuf>,
    /// The CSV column (by its header name) that `--omega-file` reads.
    #[arg(long, value_name = "NAME")]
    column: Option<String>,
    /// Log spacing for --omega-range (needs W0 > 0).
    #[arg(long, requires = "omega_range")]
    log: bool,
    /// Print the resonance (omega_peak,abs_peak,half_power_low,half_power_high,zeta_eq)
    /// instead of the frequency response.
    #[arg(long, conflicts_with_all = ["omega", "omega_range", "omega_file"])]
    resonance: bool,
}

/// Maps a frequency-domain error to the CLI's exit-code classes, naming the flag where the
/// error comes from one.
pub fn map_err(e: freq::Error) -> CliError {
    use fracosc::green::Error as G;
    // a joint condition names several parameters ("m, c, k")
    let flags = |name: &str| {
        name.split(", ")
            .map(|n| format!("--{n}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    match &e {
        freq::Error::Green(G::InvalidParameter {
            name,
            value,
            allowed,
        }) => CliError::flag(&flags(name), value, format!("{name} must be {allowed}")),
        _ if e.is_bad_input() => CliError::BadInput(e.to_string()),
        _ => CliError::Compute(e.to_string()),
    }
}

/// The oscillator flags read through the one number grammar and validated for 0 < α < 2.
pub struct FreqOsc {
    /// The flags as read.
    pub num: [Num; 4],
    /// The f64 oscillator.
    pub osc: Oscillator,
}

impl FreqOsc {
    /// Reads `--m --c --k --alpha`.
    pub fn read(a: &OscArgs) -> CliResult<FreqOsc> {
        let num = [
            Num::new("--m", &a.m)?,
            Num::new("--c", &a.c)?,
            Num::new("--k", &a.k)?,
            Num::new("--alpha", &a.alpha)?,
        ];
        let osc = Oscillator::new(num[0].f, num[1].f, num[2].f, num[3].f)
            .map_err(|e| map_err(e.into()))?;
        Ok(FreqOsc { num, osc })
    }

    /// The parameters at `prec` bits, read exactly from the flags.
    pub fn mp(&self, prec: u32) -> CliResult<OscillatorMp> {
        let v: Vec<Float> = self
            .num
            .iter()
            .map(|n| n.mp(prec))
            .collect::<CliResult<_>>()?;
        let [m, c, k, a]: [Float; 4] = v
            .try_into()
            .map_err(|_| CliError::Compute("internal: four parameters expected".into()))?;
        OscillatorMp::new(m, c, k, a).map_err(|e| map_err(e.into()))
    }
}

/// Frequencies as written and in f64.
struct Omegas {
    f: Vec<f64>,
    flag: &'static str,
    exact: Exact,
}

enum Exact {
    List(Vec<String>),
    Range {
        w0: String,
        w1: String,
        n: usize,
        log: bool,
    },
}

fn read_omegas(a: &FrfArgs) -> CliResult<Omegas> {
    if a.column.is_some() && a.omega_file.is_none() {
        return Err(CliError::BadInput(
            "--column needs a frequency file (--omega-file FILE)".into(),
        ));
    }
    if let Some(path) = &a.omega_file {
        let flag = "--omega-file";
        let mut f = Vec::new();
        let mut srcs = Vec::new();
        crate::input::read_values(flag, path, a.column.as_deref(), |_, v| {
            let w = fracosc_expr::number(v).map_err(|e| e.to_string())?;
            if w < 0.0 {
                return Err("frequencies must be >= 0".into());
            }
            f.push(w);
            // the text is kept only where the rug path reads it exactly
            if a.digits > 15 {
                srcs.push(v.to_string());
            }
            Ok(())
        })?;
        return Ok(Omegas {
            f,
            flag,
            exact: Exact::List(srcs),
        });
    }
    if let Some(list) = &a.omega {
        let mut f = Vec::new();
        let mut srcs = Vec::new();
        for item in list.split(',') {
            let item = item.trim();
            let v = num_f64("--omega", item)?;
            if v < 0.0 {
                return Err(CliError::flag("--omega", item, "frequencies must be >= 0"));
            }
            f.push(v);
            srcs.push(item.to_string());
        }
        return Ok(Omegas {
            f,
            flag: "--omega",
            exact: Exact::List(srcs),
        });
    }
    let Some(src) = a.omega_range.as_deref() else {
        return Err(CliError::BadInput(
            "one of --omega, --omega-range, --omega-file or --resonance is required".into(),
        ));
    };
    let flag = "--omega-range";
    let parts: Vec<&str> = src.split(':').collect();
    if parts.len() != 3 {
        return Err(CliError::flag(flag, src, "expected W0:W1:N"));
    }
    let w0 = num_f64(flag, parts[0].trim())?;
    let w1 = num_f64(flag, parts[1].trim())?;
    let n: usize = parts[2]
        .trim()
        .parse()
        .map_err(|_| CliError::flag(flag, src, "N must be an integer >= 2"))?;
    if n < 2 {
        return Err(CliError::flag(flag, src, "N must be an integer >= 2"));
    }
    if n > common::MAX_POINTS {
        return Err(CliError::flag(
            flag,
            src,
            format!("at most {} points are allowed", common::MAX_POINTS),
        ));
    }
    if w0 < 0.0 || w1 < 0.0 {
        return Err(CliError::flag(flag, src, "frequencies must be >= 0"));
    }
    if w1 < w0 {
        return Err(CliError::flag(flag, src, "W1 must not be below W0"));
    }
    if a.log && w0 <= 0.0 {
        return Err(CliError::flag(flag, src, "with --log, W0 must be > 0"));
    }
    let last = (n - 1) as f64;
    let (l0, l1) = (w0.ln(), w1.ln());
    let f = (0..n)
        .map(|i| {
            if i == 0 {
                w0
            } else if i + 1 == n {
                w1
            } else if a.log {
                (l0 + (l1 - l0) * (i as f64) / last).exp()
            } else {
                w0 + (w1 - w0) * (i as f64) / last
            }
        })
        .collect();
    Ok(Omegas {
        f,
        flag,
        exact: Exact::Range {
            w0: parts[0].trim().to_string(),
            w1: parts[1].trim().to_string(),
            n,
            log: a.log,
        },
    })
}

impl Omegas {
    /// The frequency `i` at `prec` bits: as written where the text is kept, else exactly the
    /// f64 read from a file.
    fn mp_at(&self, i: usize, prec: u32) -> CliResult<Float> {
        match &self.exact {
            Exact::List(srcs) if srcs.len() == self.f.len() => num_mp(self.flag, &srcs[i], prec),
            Exact::List(_) => Ok(Float::with_val(prec, self.f[i])),
            Exact::Range { .. } => Ok(self.mp(prec)?.swap_remove(i)),
        }
    }

    /// The frequencies at `prec` bits, read exactly from the flag (a file's values as the
    /// f64 read where their text was not kept, at 15 digits or fewer).
    fn mp(&self, prec: u32) -> CliResult<Vec<Float>> {
        match &self.exact {
            Exact::List(srcs) if srcs.len() == self.f.len() => {
                srcs.iter().map(|s| num_mp(self.flag, s, prec)).collect()
            }
            Exact::List(_) => Ok(self.f.iter().map(|&w| Float::with_val(prec, w)).collect()),
            Exact::Range { w0, w1, n, log } => {
                let a = num_mp(self.flag, w0, prec)?;
                let b = num_mp(self.flag, w1, prec)?;
                let last = (*n - 1) as u32;
                let (la, lb) = (
                    Float::with_val(prec, a.ln_ref()),
                    Float::with_val(prec, b.ln_ref()),
                );
                Ok((0..*n)
                    .map(|i| {
                        let i32_ = i as u32;
                        if i == 0 {
                            a.clone()
                        } else if i + 1 == *n {
                            b.clone()
                        } else if *log {
                            let d = Float::with_val(prec, &lb - &la) * i32_ / last;
                            Float::with_val(prec, &la + &d).exp()
                        } else {
                            let d = Float::with_val(prec, &b - &a) * i32_ / last;
                            Float::with_val(prec, &a + &d)
                        }
                    })
                    .collect())
            }
        }
    }
}

/// Renders rows whose cells may be empty (an unbounded or absent value): every non-empty
/// cell must be a finite decimal; empty cells are `null` in JSON.
pub fn render_cells(
    format: Format,
    header: &[&str],
    rows: &[Vec<Option<String>>],
    json: Value,
) -> CliResult<String> {
    for row in rows {
        for (j, cell) in row.iter().enumerate() {
            if let Some(c) = cell {
                if !common::is_finite_decimal(c) {
                    return Err(CliError::Compute(format!(
                        "{} is not a finite number in f64 ({c}): {}",
                        header.get(j).copied().unwrap_or("value"),
                        common::OVERFLOW_HINT
                    )));
                }
            }
        }
    }
    match format {
        Format::Json => Ok(format!("{json}\n")),
        Format::Csv => {
            let mut out = String::with_capacity(rows.len() * 16 * header.len().max(1));
            out.push_str(&header.join(","));
            out.push('\n');
            for row in rows {
                for (j, cell) in row.iter().enumerate() {
                    if j > 0 {
                        out.push(',');
                    }
                    if let Some(c) = cell {
                        out.push_str(c);
                    }
                }
                out.push('\n');
            }
            Ok(out)
        }
    }
}

/// A column of optional cells as JSON (strings, `null` for empty).
pub fn column(rows: &[Vec<Option<String>>], j: usize) -> Value {
    Value::Array(
        rows.iter()
            .map(|r| {
                r.get(j)
                    .cloned()
                    .flatten()
                    .map_or(Value::Null, Value::String)
            })
            .collect(),
    )
}

const FRF_HEADER: [&str; 8] = [
    "omega",
    "re",
    "im",
    "abs",
    "phase",
    "loss_factor",
    "k_eq",
    "c_eq",
];

const RES_HEADER: [&str; 5] = [
    "omega_peak",
    "abs_peak",
    "half_power_low",
    "half_power_high",
    "zeta_eq",
];

/// Runs the command and returns its output.
pub fn run(a: &FrfArgs, format: Format) -> CliResult<String> {
    let digits = check_digits(a.digits)?;
    let fo = FreqOsc::read(&a.osc)?;
    let base = json!({
        "m": fo.osc.m(), "c": fo.osc.c(), "k": fo.osc.k(), "alpha": fo.osc.alpha(),
        "digits": digits,
    });
    if a.resonance {
        return resonance(&fo, digits, format, base);
    }
    let om = read_omegas(a)?;
    if digits <= 15 {
        return stream_f64(&fo, &om, format, base).map(|()| String::new());
    }
    let rows = rows_mp(&fo, &om, digits)?;
    let mut js = base;
    if let Value::Object(map) = &mut js {
        map.insert("omega".into(), json!(om.f));
        for (j, name) in FRF_HEADER.iter().enumerate().skip(1) {
            map.insert((*name).into(), column(&rows, j));
        }
    }
    render_cells(format, &FRF_HEADER, &rows, js)
}

fn unbounded_at(flag: &str, w: &str, e: freq::Error) -> CliError {
    match e {
        freq::Error::Unbounded { why, .. } => {
            CliError::flag(flag, w, format!("H(i omega) is unbounded there: {why}"))
        }
        e => map_err(e),
    }
}

/// `re, im, abs, phase` at the frequency `i` beyond the f64 range of an intermediate: the
/// verified rug path at 17 digits, rounded to f64.
#[cold]
#[inline(never)]
fn h_mp(fo: &FreqOsc, om: &Omegas, i: usize) -> CliResult<[f64; 4]> {
    let prec = common::flag_precision(17);
    let wm = om.mp_at(i, prec)?;
    let r = mp::receptance(&fo.mp(prec)?, &wm, 17).map_err(map_err)?;
    let abs = r.abs.to_f64();
    if !(abs.is_normal()) {
        return Err(CliError::Compute(format!(
            "|H| at omega = {} is outside the f64 range; --digits 16 or more prints it",
            fmt_f64(om.f[i])
        )));
    }
    Ok([r.re, r.im, r.abs, r.phase].map(|x| x.to_f64()))
}

/// One f64 row: `omega, re, im, abs, phase, loss_factor, k_eq, c_eq` (`None`: an empty
/// cell), every value checked finite.
#[inline]
fn row_f64(frf: &Frf, fo: &FreqOsc, om: &Omegas, i: usize) -> CliResult<[Option<f64>; 8]> {
    let w = om.f[i];
    let (h, e) = frf.eval_and_element(w);
    let h = match h {
        Ok(h) => [h.re, h.im, h.abs, h.phase],
        Err(freq::Error::OutOfRange { .. }) => h_mp(fo, om, i)?,
        Err(e) => return Err(unbounded_at(om.flag, &fmt_f64(w), e)),
    };
    let e = e.map_err(map_err)?;
    let [re, im, abs, phase] = h;
    let row = [
        Some(w),
        Some(re),
        Some(im),
        Some(abs),
        Some(phase),
        e.loss_factor,
        Some(e.k_eq),
        e.c_eq,
    ];
    for (j, x) in row.iter().enumerate() {
        if let Some(x) = x {
            if !x.is_finite() {
                return Err(CliError::Compute(format!(
                    "{} is not a finite number in f64 ({x}) at omega = {}: {}",
                    FRF_HEADER[j],
                    fmt_f64(w),
                    common::OVERFLOW_HINT
                )));
            }
        }
    }
    Ok(row)
}

/// The rows of `range`, computed in parallel (in turn when `serial`) into `rows` (cleared
/// first, its allocation kept from chunk to chunk); the first error in row order.
fn chunk_f64(
    frf: &Frf,
    fo: &FreqOsc,
    om: &Omegas,
    range: std::ops::Range<usize>,
    rows: &mut Vec<[Option<f64>; 8]>,
    serial: bool,
) -> CliResult<()> {
    use rayon::prelude::*;
    rows.clear();
    if serial {
        for i in range {
            rows.push(row_f64(frf, fo, om, i)?);
        }
        return Ok(());
    }
    let start = range.start;
    rows.par_extend(
        range
            .into_par_iter()
            .with_min_len(512)
            .map(|i| row_f64(frf, fo, om, i).unwrap_or([None; 8])),
    );
    // a failed row was left empty: recompute the first one for its error, in row order
    if let Some(i) = rows.iter().position(|r| r[0].is_none()) {
        row_f64(frf, fo, om, start + i)?;
    }
    Ok(())
}

/// Appends the CSV line of `row` (an empty cell for `None`), every cell as [`fmt_f64`]
/// formats it.
#[inline]
fn csv_line(t: &mut Text, row: &[Option<f64>; 8]) {
    t.csv_line::<8, { 8 * (common::EXP_ROOM + 1) }>(row);
}

/// Rows computed before they are formatted, on one thread (the computations of neighbouring
/// rows overlap in the processor, and their formatting too).
const BATCH: usize = 64;

/// Rows formatted per parallel piece of text.
const PIECE: usize = 512;

/// The CSV text of `rows` in parallel pieces of [`PIECE`] rows, into `pieces` (their
/// allocations kept from chunk to chunk); the number of pieces used.
fn csv_text(rows: &[[Option<f64>; 8]], pieces: &mut Vec<Text>) -> usize {
    use rayon::prelude::*;
    let used = rows.len().div_ceil(PIECE);
    if pieces.len() < used {
        pieces.resize_with(used, Text::new);
    }
    rows.par_chunks(PIECE)
        .zip(pieces.par_iter_mut())
        .for_each(|(part, t)| {
            t.clear();
            for row in part {
                csv_line(t, row);
            }
        });
    used
}

/// The f64 frequency response, streamed: CSV chunk by chunk; JSON (column-major) from the
/// rows held as numbers, written column by column.
fn stream_f64(fo: &FreqOsc, om: &Omegas, format: Format, base: Value) -> CliResult<()> {
    let frf = Frf::new(&fo.osc);
    let n = om.f.len();
    let progress = Progress::new(n, expect_slow(n, 15));
    let mut out = Out::new();
    // the same rows and text either way; the pool only pays for itself on several threads
    let serial = rayon::current_num_threads() == 1 || n < crate::stream::PARALLEL_FROM;
    let r = match format {
        Format::Csv if serial => (|| {
            // one thread: each row computed and formatted in turn, a chunk's text written
            // once it is whole (as the parallel path does)
            csv_row(&mut out, &FRF_HEADER)?;
            let mut text = Text::new();
            let mut rows = Vec::with_capacity(BATCH);
            chunks(n, &progress, |range| {
                text.clear();
                let (start, end) = (range.start, range.end);
                for from in (start..end).step_by(BATCH) {
                    rows.clear();
                    for i in from..(from + BATCH).min(end) {
                        rows.push(row_f64(&frf, fo, om, i)?);
                    }
                    for row in &rows {
                        csv_line(&mut text, row);
                    }
                }
                out.put(text.as_bytes())?;
                out.rows_done(end - start);
                Ok(())
            })
        })(),
        Format::Csv => (|| {
            csv_row(&mut out, &FRF_HEADER)?;
            let mut rows = Vec::with_capacity(crate::stream::CHUNK);
            let mut pieces = Vec::new();
            chunks(n, &progress, |range| {
                chunk_f64(&frf, fo, om, range, &mut rows, false)?;
                let used = csv_text(&rows, &mut pieces);
                for piece in &pieces[..used] {
                    out.put(piece.as_bytes())?;
                }
                out.rows_done(rows.len());
                Ok(())
            })
        })(),
        Format::Json => (|| {
            let mut rows = Vec::with_capacity(n);
            let mut chunk = Vec::with_capacity(crate::stream::CHUNK);
            chunks(n, &progress, |range| {
                chunk_f64(&frf, fo, om, range, &mut chunk, serial)?;
                rows.extend_from_slice(&chunk);
                Ok(())
            })?;
            let mut js = Json::begin(&mut out)?;
            if let Value::Object(map) = &base {
                for (k, v) in map {
                    js.field(k, v)?;
                }
            }
            js.open("omega")?;
            for w in &om.f {
                js.item(w)?;
            }
            js.close()?;
            for (j, name) in FRF_HEADER.iter().enumerate().skip(1) {
                js.open(name)?;
                for row in &rows {
                    js.item_f64(row[j])?;
                }
                js.close()?;
            }
            js.end()
        })(),
    };
    drop(progress);
    match r {
        Ok(()) => out.finish(),
        Err(e) => Err(out.fail(e)),
    }
}

fn rows_mp(fo: &FreqOsc, om: &Omegas, digits: u32) -> CliResult<Vec<Vec<Option<String>>>> {
    let prec = common::flag_precision(digits);
    let osc = fo.mp(prec)?;
    let ws = om.mp(prec)?;
    let mut rows = Vec::with_capacity(ws.len());
    for (w, wf) in ws.iter().zip(&om.f) {
        let h =
            mp::receptance(&osc, w, digits).map_err(|e| unbounded_at(om.flag, &fmt_f64(*wf), e))?;
        let e = mp::element(&osc, w, digits).map_err(map_err)?;
        let s = |x: &Float| fmt_mp(x, digits);
        rows.push(vec![
            Some(fmt_f64(*wf)),
            Some(s(&h.re)),
            Some(s(&h.im)),
            Some(s(&h.abs)),
            Some(s(&h.phase)),
            e.loss_factor.as_ref().map(s),
            Some(s(&e.storage)),
            e.c_eq.as_ref().map(s),
        ]);
    }
    Ok(rows)
}

fn resonance(fo: &FreqOsc, digits: u32, format: Format, base: Value) -> CliResult<String> {
    let row: Vec<Option<String>> = if digits <= 15 {
        match freq::resonance(&fo.osc, Response::Displacement).map_err(map_err)? {
            None => vec![None; 5],
            Some(r) => vec![
                Some(fmt_f64(r.omega_peak)),
                Some(fmt_f64(r.abs_peak)),
                r.half_power_low.map(fmt_f64),
                r.half_power_high.map(fmt_f64),
                r.zeta_eq.map(fmt_f64),
            ],
        }
    } else {
        let prec = common::flag_precision(digits);
        let osc = fo.mp(prec)?;
        let s = |x: Float| fmt_mp(&x, digits);
        match freq::resonance_mp(&osc, Response::Displacement, digits).map_err(map_err)? {
            None => vec![None; 5],
            Some(r) => vec![
                Some(s(r.omega_peak)),
                Some(s(r.abs_peak)),
                r.half_power_low.map(s),
                r.half_power_high.map(s),
                r.zeta_eq.map(s),
            ],
        }
    };
    let rows = vec![row];
    let mut js = base;
    if let Value::Object(map) = &mut js {
        for (j, name) in RES_HEADER.iter().enumerate() {
            map.insert(
                (*name).into(),
                rows[0]
                    .get(j)
                    .cloned()
                    .flatten()
                    .map_or(Value::Null, Value::String),
            );
        }
    }
    render_cells(format, &RES_HEADER, &rows, js)
}

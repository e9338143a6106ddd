//! `fracosc response`: y(t) and y'(t) of `m y'' + c D^α y + k y = f(t)` from initial
//! conditions (Riemann–Liouville or Caputo) and a force given by a formula, an exponential,
//! a harmonic or samples from a CSV file.

use crate::cmd::green::number;
use crate::cmd::impulse::{self, Impulse};
use crate::common::{self, Format, Num, OVERFLOW_HINT, OscArgs, TimeArgs, check_digits, fmt_f64};
use crate::error::{CliError, CliResult};
use crate::stream::{Json, Out, Progress, chunks, csv_row, format_rows};
use clap::{Args, ValueEnum};
use fracosc::digits::{ForcingExact, Number, OscillatorExact, Real};
use fracosc::response::{
    self, CoifletFamily, ConvolutionOptions, Derivative, Force, HarmonicKind, Method, Output,
    Parallelism, QuadratureOptions, Samples, WaveletOptions,
};

/// Meaning of D^α for the initial conditions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum DerivativeArg {
    /// Riemann–Liouville (the paper's Eq. 5).
    Rl,
    /// Caputo (adds c y0 s^(α−1)).
    Caputo,
}

/// Solution method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MethodArg {
    /// The most accurate method that applies.
    Auto,
    /// Closed forms for exponential and harmonic forcing.
    ClosedForm,
    /// The paper's Coiflet quadrature.
    Wavelet,
    /// Product-integration convolution (fast, for sampled forcing).
    Convolution,
    /// Adaptive high-accuracy quadrature of the Duhamel integral.
    Quadrature,
}

/// Coiflet family for `--method wavelet`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FamilyArg {
    /// The paper's Table 1 roots (corrected).
    Paper,
    /// Daubechies' Coiflets.
    Standard,
}

/// Flags of `fracosc response`.
#[derive(Debug, Clone, Args)]
pub struct ResponseArgs {
    #[command(flatten)]
    osc: OscArgs,
    /// Initial displacement y(0).
    #[arg(
        long,
        value_name = "Y0",
        default_value = "0",
        allow_hyphen_values = true
    )]
    y0: String,
    /// Initial velocity y'(0).
    #[arg(
        long,
        value_name = "Y1",
        default_value = "0",
        allow_hyphen_values = true
    )]
    y1: String,
    /// Meaning of D^α for the initial conditions.
    #[arg(long, value_enum, default_value = "rl")]
    derivative: DerivativeArg,
    /// Force formula in t, e.g. `exp(-6*t)`.
    #[arg(
        long,
        value_name = "EXPR",
        allow_hyphen_values = true,
        group = "forcing"
    )]
    force: Option<String>,
    /// f = H^(V t + THETA).
    #[arg(
        long = "force-exp",
        value_name = "H,V,THETA",
        allow_hyphen_values = true,
        group = "forcing"
    )]
    force_exp: Option<String>,
    /// f = A sin(ωt) or A cos(ωt).
    #[arg(
        long = "force-harmonic",
        value_name = "sin|cos,OMEGA[,AMPLITUDE]",
        allow_hyphen_values = true,
        group = "forcing"
    )]
    force_harmonic: Option<String>,
    /// An impulse I at time T0 (default 0): adds I G(t − T0) to y and I G'(t − T0) to ydot
    /// (0 before T0; at T0 the limits from the right), the response to the force I δ(t − T0);
    /// combinable with the initial conditions and a force.
    #[arg(long, value_name = "I[,T0]", allow_hyphen_values = true)]
    impulse: Option<String>,
    /// Sampled force: a CSV file with header and columns t,f (times increasing; `--column`
    /// names another value column, `--dt` reads a record without a time column).
    #[arg(long = "force-csv", value_name = "FILE", group = "forcing")]
    force_csv: Option<std::path::PathBuf>,
    /// Base excitation: a CSV record of the ground acceleration a_g (columns t and a_g, or
    /// `a`, or `--column`; or one column with `--dt`); the force is −m a_g(t) and y is the
    /// displacement relative to the base.
    #[arg(long = "ground-acceleration", value_name = "FILE", group = "forcing")]
    ground_acceleration: Option<std::path::PathBuf>,
    /// Sample interval of a `--force-csv` or `--ground-acceleration` record without a time
    /// column: the i-th value (from 0) is at t = i DT.
    #[arg(long, value_name = "DT", allow_hyphen_values = true)]
    dt: Option<String>,
    /// Solution method.
    #[arg(long, value_enum, default_value = "auto")]
    method: MethodArg,
    /// Coiflet order N for `--method wavelet`.
    #[arg(long = "coiflet-n", value_name = "N", default_value_t = 6)]
    coiflet_n: usize,
    /// Coiflet family for `--method wavelet` (default: paper, the paper's Table 1, N = 2, 4,
    /// 6; `fracosc coiflet --family` defaults to standard, which has every even N).
    #[arg(long = "coiflet-family", value_enum, default_value = "paper")]
    coiflet_family: FamilyArg,
    /// Scale j of `--method wavelet` (step 2^-j).
    #[arg(long, value_name = "J", default_value_t = 8)]
    scale: u32,
    /// Uniform steps on which `--method convolution` samples a formula or closed-form force
    /// over [0, max t] (sampled forces use their own grid). The method is second order.
    #[arg(long, value_name = "N", default_value_t = 100_000)]
    steps: usize,
    /// Columns to print, from y,ydot,yddot,damper,spring,energy,steady,transient:
    /// displacement, velocity, acceleration, damper force c D^α y (of the chosen
    /// --derivative), spring force k y, the energy dissipated by the damper ∫_0^t c D^α y ẏ dτ,
    /// and for --force-harmonic the steady state Re[A e^{iωt} H(iω)] and the transient y − y_ss
    /// (decaying like t^(−1−α)); each adds `<name>_error`.
    #[arg(long, value_name = "LIST", default_value = "y,ydot")]
    output: String,
    /// Correct significant digits wanted.
    #[arg(long, value_name = "D", default_value_t = 15)]
    digits: u32,
    #[command(flatten)]
    times: TimeArgs,
}

impl ResponseArgs {
    /// The sampled-load file and its flag, if any (`--force-csv`, `--ground-acceleration`).
    fn record(&self) -> Option<(&'static str, &std::path::Path)> {
        self.force_csv
            .as_deref()
            .map(|p| ("--force-csv", p))
            .or_else(|| {
                self.ground_acceleration
                    .as_deref()
                    .map(|p| ("--ground-acceleration", p))
            })
    }

    /// The time flags, without `--column` when it names the record's value column instead
    /// of a point file's.
    fn time_args(&self) -> CliResult<TimeArgs> {
        let mut t = self.times.clone();
        if t.t_file.is_none() && t.column.column.is_some() {
            if self.record().is_none() {
                return Err(CliError::BadInput(
                    "--column needs a file to read: a point file (--t-file FILE) or a record (--force-csv FILE, --ground-acceleration FILE)".into(),
                ));
            }
            t.column.column = None;
        }
        Ok(t)
    }
}

/// Maps a response error to the CLI's exit-code classes.
fn map_err(e: response::Error) -> CliError {
    map_err_at(e, "--t")
}

/// [`map_err`] with the flag that gave the times (`--t`, `--t-range` or `--t-file`): a
/// message about a parameter or a time names its flag.
fn map_err_at(e: response::Error, tflag: &str) -> CliError {
    use response::Error as E;
    // the Green's function's own errors keep its classes (a zero that cannot be certified is
    // a computation that failed, exit 1, as for `fracosc green`)
    let e = match e {
        E::Green(g) => return crate::cmd::green::map_err_at(g, tflag),
        e => e,
    };
    match &e {
        E::NotConverged { .. } | E::Root { .. } => CliError::Compute(e.to_string()),
        E::Coiflet(_) | E::Overflow { .. } => CliError::Compute(e.to_string()),
        E::Parameter { name, .. } => {
            let flag = match *name {
                "m" => "--m",
                "c" => "--c",
                "k" => "--k",
                "alpha" => "--alpha",
                _ => return CliError::BadInput(e.to_string()),
            };
            CliError::BadInput(format!("{flag}: {e}"))
        }
        E::Time { .. } => CliError::BadInput(format!("{tflag}: {e}")),
        E::OutputNotSupported { .. } => CliError::BadInput(format!(
            "--output: {}",
            e.to_string().replace(
                "for --force-csv",
                "for --force-csv and --ground-acceleration"
            )
        )),
        _ => CliError::BadInput(e.to_string()),
    }
}

/// A part of `--force-exp`/`--force-harmonic` as the facade's exact input.
fn part(flag: &'static str, src: &str, digits: u32) -> CliResult<Real> {
    Num::new(flag, src.trim())?.real(digits)
}

fn read_force(a: &ResponseArgs, digits: u32) -> CliResult<ForcingExact> {
    if a.dt.is_some() && a.record().is_none() {
        return Err(CliError::BadInput(
            "--dt is the sample interval of a --force-csv or --ground-acceleration record without a time column; neither is given".into(),
        ));
    }
    if let Some(text) = &a.force {
        return Force::formula(text).map(ForcingExact::F64).map_err(|e| {
            // A long formula is quoted by its start only.
            let msg = e
                .to_string()
                .replace(text.as_str(), &crate::error::shown(text));
            CliError::BadInput(format!("--force: {msg}"))
        });
    }
    if let Some(src) = &a.force_exp {
        let parts: Vec<&str> = src.split(',').collect();
        if parts.len() != 3 {
            return Err(CliError::flag("--force-exp", src, "expected H,V,THETA"));
        }
        let h = part("--force-exp", parts[0], digits)?;
        let v = part("--force-exp", parts[1], digits)?;
        let theta = part("--force-exp", parts[2], digits)?;
        // validated in f64 here, so that the message names the flag
        Force::exp(h.to_f64(), v.to_f64(), theta.to_f64())
            .map_err(|e| CliError::flag("--force-exp", src, e))?;
        return Ok(ForcingExact::Exp { h, v, theta });
    }
    if let Some(src) = &a.force_harmonic {
        let parts: Vec<&str> = src.split(',').collect();
        if !(2..=3).contains(&parts.len()) {
            return Err(CliError::flag(
                "--force-harmonic",
                src,
                "expected sin|cos,OMEGA[,AMPLITUDE]",
            ));
        }
        let kind = match parts[0].trim() {
            "sin" => HarmonicKind::Sin,
            "cos" => HarmonicKind::Cos,
            other => {
                return Err(CliError::flag(
                    "--force-harmonic",
                    src,
                    format!("'{other}' is neither sin nor cos"),
                ));
            }
        };
        let omega = part("--force-harmonic", parts[1], digits)?;
        let amplitude = match parts.get(2) {
            Some(s) => part("--force-harmonic", s, digits)?,
            None => Real::from_f64(1.0),
        };
        Force::harmonic(kind, omega.to_f64(), amplitude.to_f64())
            .map_err(|e| CliError::flag("--force-harmonic", src, e))?;
        return Ok(ForcingExact::Harmonic {
            kind,
            omega,
            amplitude,
        });
    }
    let dt = match &a.dt {
        Some(src) => {
            let v = Num::new("--dt", src)?.f;
            if v <= 0.0 {
                return Err(CliError::flag(
                    "--dt",
                    src,
                    "the sample interval must be > 0",
                ));
            }
            Some(v)
        }
        None => None,
    };
    // --column names the record's value column unless a point file (--t-file) takes it
    let column = if a.times.t_file.is_none() {
        a.times.column.column.as_deref()
    } else {
        None
    };
    let sampled = |flag: &'static str, path: &std::path::Path, names: &[&str], scale: f64| {
        let spec = RecordSpec {
            flag,
            names,
            column,
            dt,
        };
        let (t, v) = read_record(path, &spec)?;
        let v: Vec<f64> = v.into_iter().map(|x| scale * x).collect();
        let shown = crate::input::file_name(path);
        let s =
            Samples::new(t, v).map_err(|e| CliError::BadInput(format!("{flag} {shown}: {e}")))?;
        Ok::<_, CliError>(ForcingExact::F64(Force::sampled(s)))
    };
    if let Some(path) = &a.force_csv {
        return sampled("--force-csv", path, &["f"], 1.0);
    }
    if let Some(path) = &a.ground_acceleration {
        let m = Num::new("--m", &a.osc.m)?.f;
        return sampled("--ground-acceleration", path, &["a_g", "a"], -m);
    }

    Ok(ForcingExact::F64(Force::none()))
}

/// Largest `--force-csv` file read, in bytes (64 MiB).
pub const MAX_CSV_BYTES: u64 = 64 << 20;
/// Longest line of a `--force-csv` file, in bytes.
pub const MAX_CSV_LINE: usize = 1024;
/// Most data rows of a `--force-csv` file.
pub const MAX_CSV_ROWS: usize = 1_000_000;
/// Most steps of `--method convolution`.
pub const MAX_STEPS: usize = 1_000_000;

/// Reads the file within the size, line-length and row limits, so that `/dev/zero` or a
/// huge file is refused at once instead of exhausting memory.
fn read_limited(path: &std::path::Path, bad: &dyn Fn(String) -> CliError) -> CliResult<Vec<u8>> {
    use std::io::{BufRead, Read};
    let file: Box<dyn Read> = if path.as_os_str() == "-" {
        Box::new(std::io::stdin())
    } else {
        let file =
            std::fs::File::open(path).map_err(|e| bad(format!("cannot read the file: {e}")))?;
        if let Ok(meta) = file.metadata()
            && meta.is_file()
            && meta.len() > MAX_CSV_BYTES
        {
            return Err(bad(format!(
                "the file has {} bytes; at most {MAX_CSV_BYTES} (64 MiB) are read",
                meta.len()
            )));
        }
        Box::new(file)
    };
    let mut reader = std::io::BufReader::new(file);
    let mut out = Vec::new();
    let mut line = Vec::new();
    let mut lines = 0usize;
    loop {
        line.clear();
        let n = (&mut reader)
            .take(MAX_CSV_LINE as u64 + 1)
            .read_until(b'\n', &mut line)
            .map_err(|e| bad(format!("cannot read the file: {e}")))?;
        if n == 0 {
            break;
        }
        lines += 1;
        if line.len() > MAX_CSV_LINE && line.last() != Some(&b'\n') {
            return Err(bad(format!(
                "line {lines} is longer than {MAX_CSV_LINE} bytes (the limit of a line)"
            )));
        }
        if lines > MAX_CSV_ROWS + 1 {
            return Err(bad(format!(
                "more than {MAX_CSV_ROWS} rows (the limit of a sampled force)"
            )));
        }
        out.extend_from_slice(&line);
        if out.len() as u64 > MAX_CSV_BYTES {
            return Err(bad(format!(
                "more than {MAX_CSV_BYTES} bytes (64 MiB, the limit of a file)"
            )));
        }
    }
    Ok(out)
}

/// What a sampled-load file holds and how to read it (`--force-csv`, `--ground-acceleration`).
#[derive(Debug, Clone, Copy)]
pub(crate) struct RecordSpec<'a> {
    /// The flag that names the file (for messages).
    pub flag: &'static str,
    /// Header names of the value column, in order of preference (`f`; `a_g`, `a`).
    pub names: &'a [&'a str],
    /// `--column NAME`: the value column by name, overriding `names`.
    pub column: Option<&'a str>,
    /// `--dt DT`: the samples are `t = i DT` (no time column).
    pub dt: Option<f64>,
}

/// Whether a cell reads as a number (a header cell does not).
fn is_number(s: &str) -> bool {
    s.parse::<f64>().is_ok()
}

/// Reads `--force-csv` with its defaults: the columns `t` and `f` (else the first two).
pub(crate) fn read_csv(path: &std::path::Path) -> CliResult<Force> {
    let spec = RecordSpec {
        flag: "--force-csv",
        names: &["f"],
        column: None,
        dt: None,
    };
    let (t, f) = read_record(path, &spec)?;
    let shown = crate::input::file_name(path);
    let s =
        Samples::new(t, f).map_err(|e| CliError::BadInput(format!("--force-csv {shown}: {e}")))?;
    Ok(Force::sampled(s))
}

/// Reads a sampled record `(t_i, v_i)`: a header of column names, then rows; `#` comment
/// lines and blank lines skipped; `-` is standard input. The value column is `--column`,
/// else the first of `spec.names` in the header, else the first column that is not `t`; the
/// time column is `t`, else the first column. With `--dt` there is no time column
/// (`t_i = i DT`, a `t` column is refused as ambiguous) and a file of one column may have no
/// header.
pub(crate) fn read_record(
    path: &std::path::Path,
    spec: &RecordSpec<'_>,
) -> CliResult<(Vec<f64>, Vec<f64>)> {
    let shown = crate::input::file_name(path);
    let flag = spec.flag;
    let bad = |why: String| CliError::BadInput(format!("{flag} {shown}: {why}"));
    let bytes = read_limited(path, &bad)?;
    let mut rdr = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .from_reader(bytes.as_slice());
    let mut records = rdr.records();
    let line_of = |e: &csv::Error| e.position().map_or(0, csv::Position::line);
    let first = loop {
        match records.next() {
            None => return Err(bad("no header and no data rows".into())),
            Some(Err(e)) => return Err(bad(format!("line {}: {e}", line_of(&e)))),
            Some(Ok(r)) if r.iter().all(str::is_empty) => continue,
            Some(Ok(r)) => break r,
        }
    };
    let headerless = first.iter().any(is_number);
    let header: Vec<String> = if headerless {
        Vec::new()
    } else {
        first.iter().map(str::to_string).collect()
    };
    let cols = header.join(",");
    let by_name = |n: &str| header.iter().position(|h| h == n);
    let (jt, jv) = match spec.dt {
        Some(_) => {
            if headerless {
                if first.len() != 1 {
                    return Err(bad(format!(
                        "with --dt a file without a header must have one column, this one has {} (add a header line and name the column with --column)",
                        first.len()
                    )));
                }
                (None, 0)
            } else {
                if by_name("t").is_some() {
                    return Err(bad(format!(
                        "--dt and a t column (columns: {cols}): the times would be given twice; drop --dt or the t column"
                    )));
                }
                let jv = match spec.column {
                    Some(c) => by_name(c).ok_or_else(|| {
                        bad(format!("--column {c}: no such column (columns: {cols})"))
                    })?,
                    None => match spec.names.iter().find_map(|n| by_name(n)) {
                        Some(j) => j,
                        None if header.len() == 1 => 0,
                        None => {
                            return Err(bad(format!(
                                "which column holds the values? none is named {} (columns: {cols}); name it with --column",
                                spec.names.join(" or ")
                            )));
                        }
                    },
                };
                (None, jv)
            }
        }
        None => {
            if headerless {
                return Err(bad(format!(
                    "the first line must be a header ({}), not numbers (a single column of values needs --dt)",
                    if spec.names.is_empty() {
                        "t,f".to_string()
                    } else {
                        format!("t,{}", spec.names[0])
                    }
                )));
            }
            if header.len() < 2 {
                return Err(bad(format!(
                    "one column ({cols}) and no --dt: expected a time column t and a value column, or --dt DT for samples at t = i DT"
                )));
            }
            let jt = by_name("t").unwrap_or(0);
            let jv = match spec.column {
                Some(c) => by_name(c).ok_or_else(|| {
                    bad(format!("--column {c}: no such column (columns: {cols})"))
                })?,
                None => spec
                    .names
                    .iter()
                    .find_map(|n| by_name(n))
                    .unwrap_or(if jt == 0 { 1 } else { 0 }),
            };
            if jv == jt {
                return Err(bad(format!(
                    "the value column is the time column t (columns: {cols})"
                )));
            }
            (Some(jt), jv)
        }
    };
    let (mut ts, mut vs) = (Vec::new(), Vec::new());
    let mut push = |rec: &csv::StringRecord| -> CliResult<()> {
        let line = rec.position().map_or(0, csv::Position::line);
        if rec.iter().all(str::is_empty) {
            return Ok(());
        }
        let need = jt.unwrap_or(0).max(jv);
        if rec.len() <= need {
            return Err(bad(format!(
                "line {line}: {} cell(s), expected at least {} (the columns: {})",
                rec.len(),
                need + 1,
                if headerless {
                    "one value per line".to_string()
                } else {
                    cols.clone()
                }
            )));
        }
        let num = |s: &str, what: &str| -> CliResult<f64> {
            match s.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(bad(format!(
                    "line {line}: {what} = '{s}' is not a finite number"
                ))),
            }
        };
        let what = if headerless { "value" } else { &header[jv] };
        vs.push(num(&rec[jv], what)?);
        match (jt, spec.dt) {
            (Some(j), _) => ts.push(num(&rec[j], "t")?),
            (None, Some(dt)) => ts.push(dt * (ts.len() as f64)),
            (None, None) => {}
        }
        Ok(())
    };
    if headerless {
        push(&first)?;
    }
    for rec in records {
        let rec = rec.map_err(|e| bad(format!("line {}: {e}", line_of(&e))))?;
        push(&rec)?;
    }
    if let Some(dt) = spec.dt
        && let Some(&last) = ts.last()
        && !last.is_finite()
    {
        return Err(bad(format!("--dt {dt}: the last time i DT is not finite")));
    }
    Ok((ts, vs))
}

fn read_method(a: &ResponseArgs) -> CliResult<Method> {
    Ok(match a.method {
        MethodArg::Auto => Method::Auto,
        MethodArg::ClosedForm => Method::ClosedForm,
        MethodArg::Quadrature => {
            Method::Quadrature(QuadratureOptions::new(1e-15).map_err(map_err)?)
        }
        MethodArg::Convolution => {
            if a.steps > MAX_STEPS {
                return Err(CliError::flag(
                    "--steps",
                    &a.steps.to_string(),
                    format!(
                        "at most {MAX_STEPS} steps are allowed (the convolution costs steps × \
                         modes; 100000 steps, the default, reach its second-order accuracy \
                         for smooth forces)"
                    ),
                ));
            }
            Method::Convolution(
                ConvolutionOptions::new(a.steps)
                    .map_err(|e| CliError::flag("--steps", &a.steps.to_string(), e))?,
            )
        }
        MethodArg::Wavelet => {
            let family = match a.coiflet_family {
                FamilyArg::Paper => CoifletFamily::Paper,
                FamilyArg::Standard => CoifletFamily::Standard,
            };
            let o = WaveletOptions::new(a.coiflet_n, family, a.scale).map_err(|e| match &e {
                response::Error::Option { name, .. } => {
                    CliError::BadInput(format!("--{name}: {e}"))
                }
                _ => CliError::BadInput(e.to_string()),
            })?;
            Method::Wavelet(o)
        }
    })
}

/// Maps a facade error to the CLI's exit-code classes.
fn map_facade(e: fracosc::Error, tflag: &str) -> CliError {
    match e {
        fracosc::Error::Response(r) => map_err_at(r, tflag),
        fracosc::Error::DigitsUnsupported { .. } => CliError::BadInput(format!("--digits: {e}")),
        other => CliError::Compute(other.to_string()),
    }
}

/// Runs the command, streaming its output (returns an empty text).
pub fn run(a: &ResponseArgs, format: Format) -> CliResult<String> {
    let digits = check_digits(a.digits)?;
    let osc_flags = a.osc.read()?;
    let y0 = Num::new("--y0", &a.y0)?;
    let y1 = Num::new("--y1", &a.y1)?;
    check_mp_force(a, digits)?;
    if a.record().is_some_and(|(_, p)| p.as_os_str() == "-")
        && a.times
            .t_file
            .as_deref()
            .is_some_and(|p| p.as_os_str() == "-")
    {
        return Err(CliError::BadInput(format!(
            "{} - and --t-file - cannot both read standard input; give one of them a file",
            a.record().map_or("--force-csv", |r| r.0)
        )));
    }
    let outputs = read_outputs(&a.output, digits)?;
    let impulse = a.impulse.as_deref().map(impulse::read).transpose()?;
    if let Some(imp) = &impulse {
        check_impulse(a, imp, &y0, &y1, &outputs)?;
    }
    let force = read_force(a, digits)?;
    let method = read_method(a)?;
    let times = a.time_args()?.read_for(digits)?;
    if digits > 15 && !matches!(a.method, MethodArg::Auto | MethodArg::ClosedForm) {
        return Err(CliError::BadInput(format!(
            "--digits {digits} needs --method auto or closed-form: the {} method is computed in f64",
            a.method
                .to_possible_value()
                .map(|v| v.get_name().to_string())
                .unwrap_or_default()
        )));
    }
    let osc = OscillatorExact {
        m: osc_flags.m.real(digits)?,
        c: osc_flags.c.real(digits)?,
        k: osc_flags.k.real(digits)?,
        alpha: osc_flags.alpha.real(digits)?,
    };
    let ts = times.reals(0..times.len(), digits)?;
    let sampled_or_formula = a.force.is_some() || a.record().is_some();
    let slow = digits > 40
        || (sampled_or_formula && !matches!(a.method, MethodArg::Convolution) && ts.len() > 20);
    let spinner = Progress::spinner(slow, "computing the response");
    let r = fracosc::digits::solve_exact(
        &osc,
        &y0.real(digits)?,
        &y1.real(digits)?,
        derivative_of(a.derivative),
        &force,
        &method,
        digits,
        &ts,
        Parallelism::Rayon,
    )
    .map_err(|e| map_facade(e, times.flag()))?;
    let extra: Vec<Output> = outputs
        .iter()
        .copied()
        .filter(|o| !matches!(o, Output::Y | Output::Ydot))
        .collect();
    let derived = if extra.is_empty() {
        None
    } else {
        let o = response::Oscillator::new(
            osc.m.to_f64(),
            osc.c.to_f64(),
            osc.k.to_f64(),
            osc.alpha.to_f64(),
        )
        .map_err(|e| map_err_at(response::Error::from(e), times.flag()))?;
        let ic = response::InitialConditions::new(
            y0.real(digits)?.to_f64(),
            y1.real(digits)?.to_f64(),
            derivative_of(a.derivative),
        )
        .map_err(|e| map_err_at(e, times.flag()))?;
        let f = force_f64(&force).map_err(|e| map_err_at(e, times.flag()))?;
        let tf: Vec<f64> = ts.iter().map(Real::to_f64).collect();
        let sampled = match f.kind() {
            fracosc::ForceKind::Sampled(_) if extra.contains(&Output::Energy) => {
                return Err(CliError::BadInput(format!(
                    "--output energy is not computed for a sampled force ({}); y, ydot, yddot, damper and spring are",
                    a.record().map_or("--force-csv", |r| r.0)
                )));
            }
            fracosc::ForceKind::Sampled(s) => Some(s.clone()),
            _ => None,
        };
        Some(match sampled {
            Some(s) => sampled_outputs(&o, &ic, &f, &s, &tf, &r, &extra, times.flag())?,
            // a formula's jumps are the solver's business (their share J G'(t - s) in yddot)
            None => response::solve_outputs(&o, &ic, &f, &method, &tf, Parallelism::Rayon, &extra)
                .map_err(|e| map_err_at(e, times.flag()))?,
        })
    };
    drop(spinner);
    drop(ts);
    let hint = if sampled_or_formula {
        NO_MP_HINT
    } else {
        OVERFLOW_HINT
    };
    let mp = digits > 15;
    // the columns: (name, values, errors)
    let mut cols: Vec<(&'static str, Vec<Number>, Vec<f64>)> = Vec::new();
    let mut r = r;
    for &o in &outputs {
        match o {
            Output::Y => cols.push(("y", std::mem::take(&mut r.y), r.y_error.clone())),
            Output::Ydot => cols.push(("ydot", std::mem::take(&mut r.ydot), r.ydot_error.clone())),
            other => {
                let (v, e) = derived.as_ref().and_then(|d| d.get(other)).ok_or_else(|| {
                    CliError::Compute(format!("output {} was not computed", other.name()))
                })?;
                cols.push((
                    other.name(),
                    v.iter().map(|x| Number::F64(*x)).collect(),
                    e.to_vec(),
                ));
            }
        }
    }
    if let Some(imp) = &impulse {
        let tf: Vec<f64> = times.f.clone();
        let ts = times.reals(0..times.len(), digits)?;
        let p = impulse::part(
            imp,
            &osc,
            digits,
            &ts,
            &tf,
            &extra,
            &|e| map_facade(e, times.flag()),
            &|e| map_err_at(e, times.flag()),
        )?;
        add_impulse(&mut cols, &p, digits, &tf)?;
    }
    // below 15 digits the printed values are rounded and their error columns grow by the
    // rounding
    if digits < 15 {
        for (_, v, e) in &mut cols {
            for i in 0..v.len() {
                let (x, b) = common::round_with_bound(v[i].to_f64(), e[i], digits);
                v[i] = Number::F64(x);
                e[i] = b;
            }
        }
    }
    let error_names: Vec<String> = cols.iter().map(|c| format!("{}_error", c.0)).collect();
    // the same columns at every --digits: above 15 the error columns carry the verified bounds
    let mut header: Vec<&str> = vec!["t"];
    header.extend(cols.iter().map(|c| c.0));
    header.extend(error_names.iter().map(String::as_str));
    let header = &header[..];
    let n = times.len();
    let rows = |range: std::ops::Range<usize>| -> CliResult<Vec<Vec<String>>> {
        format_rows(header, range, hint, |i| {
            let mut row = vec![fmt_f64(times.f[i])];
            for (_, v, _) in &cols {
                row.push(number(&v[i], digits));
            }
            for (_, _, e) in &cols {
                row.push(fmt_f64(e[i]));
            }
            row
        })
    };
    let mut out = Out::new();
    let quiet = Progress::new(0, false);
    let res = match format {
        Format::Csv => (|| {
            csv_row(&mut out, header)?;
            chunks(n, &quiet, |range| {
                for row in rows(range)? {
                    csv_row(&mut out, &row)?;
                    out.row_done();
                }
                Ok(())
            })
        })(),
        Format::Json => (|| {
            // every value is checked before the first is written (JSON holds columns)
            chunks(n, &quiet, |range| rows(range).map(drop))?;
            let mut js = Json::begin(&mut out)?;
            js.field("m", &osc_flags.m.f)?;
            js.field("c", &osc_flags.c.f)?;
            js.field("k", &osc_flags.k.f)?;
            js.field("alpha", &osc_flags.alpha.f)?;
            js.field("y0", &y0.f)?;
            js.field("y1", &y1.f)?;
            js.field("derivative", derivative_name(a.derivative))?;
            if let Some(src) = &a.impulse {
                js.field("impulse", src)?;
            }
            // the inputs as written (the numbers above are the f64 read from them)
            let mut given = serde_json::Map::new();
            for n in [
                &osc_flags.m,
                &osc_flags.c,
                &osc_flags.k,
                &osc_flags.alpha,
                &y0,
                &y1,
            ] {
                given.insert(
                    n.flag.trim_start_matches('-').to_string(),
                    n.src.clone().into(),
                );
            }
            js.field("given", &given)?;
            if let Some(f) = force_given(a) {
                js.field("force", &f)?;
            }
            js.field("method", if mp { "closed-form" } else { r.method.name() })?;
            js.field("digits", &digits)?;
            js.open("t")?;
            for t in &times.f {
                js.item(t)?;
            }
            js.close()?;
            for (key, col, _) in &cols {
                js.open(key)?;
                for v in col {
                    match v {
                        Number::F64(x) => js.item(x)?,
                        // above 15 digits a decimal string (the contract of docs/cli.md):
                        // a JSON number would be rounded to f64 by most parsers
                        Number::Mp(x) => js.item(&common::fmt_mp(x, digits))?,
                    }
                }
                js.close()?;
            }
            for ((_, _, col), key) in cols.iter().zip(&error_names) {
                js.open(key)?;
                for x in col {
                    js.item(x)?;
                }
                js.close()?;
            }
            js.end()
        })(),
    };
    match res {
        Ok(()) => out.finish().map(|()| String::new()),
        Err(e) => Err(out.fail(e)),
    }
}

/// Refuses what `--impulse` does not combine with, naming both flags: `--method` other than
/// auto or closed-form without a force (the method applies to a force; the impulse response
/// is computed exactly), and `--output energy` beside initial conditions or a force (the
/// dissipated energy is quadratic in the motion, so the parts do not add).
fn check_impulse(
    a: &ResponseArgs,
    imp: &Impulse,
    y0: &Num,
    y1: &Num,
    outputs: &[Output],
) -> CliResult<()> {
    let has_force = a.force.is_some()
        || a.force_exp.is_some()
        || a.force_harmonic.is_some()
        || a.record().is_some();
    if !has_force && !matches!(a.method, MethodArg::Auto | MethodArg::ClosedForm) {
        return Err(CliError::BadInput(format!(
            "--method {} with --impulse {}: the method applies to a force, and there is none; the impulse response I G(t - t0) is computed exactly from the Green's function (use --method auto, or give a force)",
            method_name(a.method),
            imp.size.src
        )));
    }
    if let Some(o) = outputs
        .iter()
        .find(|o| matches!(o, Output::Steady | Output::Transient))
    {
        return Err(CliError::BadInput(format!(
            "--output {} with --impulse: the steady state and the transient are split for a harmonic force alone (the impulse response I G(t - t0) is all transient: add it to the transient yourself, or ask for y)",
            o.name()
        )));
    }
    if outputs.contains(&Output::Energy) {
        let other = if has_force {
            Some("the force")
        } else if y0.f != 0.0 {
            Some("--y0")
        } else if y1.f != 0.0 {
            Some("--y1")
        } else {
            None
        };
        if let Some(other) = other {
            return Err(CliError::BadInput(format!(
                "--output energy with --impulse and {other}: the dissipated energy is quadratic in the motion, so the impulse's share and the rest do not add; ask for energy with --impulse alone (from rest, no force) or without --impulse"
            )));
        }
    }
    Ok(())
}

/// The name of a `--method` value.
fn method_name(m: MethodArg) -> String {
    m.to_possible_value()
        .map(|v| v.get_name().to_string())
        .unwrap_or_default()
}

/// Adds the impulse's part to the columns. Above 15 digits the sum must still carry the
/// digits asked for (the two parts may cancel): exit 1 otherwise.
fn add_impulse(
    cols: &mut [(&'static str, Vec<Number>, Vec<f64>)],
    p: &impulse::Part,
    digits: u32,
    tf: &[f64],
) -> CliResult<()> {
    for (name, v, e) in cols.iter_mut() {
        let (pv, pe): (Vec<Number>, &[f64]) = match *name {
            "y" => (p.y.clone(), &p.y_error),
            "ydot" => (p.ydot.clone(), &p.ydot_error),
            other => match p.extra.iter().find(|(o, _, _)| o.name() == other) {
                Some((_, dv, de)) => (dv.iter().map(|x| Number::F64(*x)).collect(), de),
                None => continue,
            },
        };
        for i in 0..v.len() {
            let before = v[i].to_f64() != 0.0 && pv[i].to_f64() != 0.0;
            v[i] = impulse::add(&v[i], &pv[i]);
            e[i] += pe[i];
            if digits > 15 && before {
                let allowed = 0.5 * 10f64.powi(1 - digits as i32) * v[i].to_f64().abs();
                if e[i] > allowed {
                    return Err(CliError::Compute(format!(
                        "{name} at t = {}: the impulse's part and the rest of the response cancel, and the sum keeps fewer than {digits} verified digits (bound {:e}); ask for fewer digits",
                        tf[i], e[i]
                    )));
                }
            }
        }
    }
    Ok(())
}

/// Parses `--output`: names from `y,ydot,yddot,damper,spring,energy,steady,transient`, each
/// once; above 15
/// digits only `y` and `ydot` (the derived outputs are computed in f64).
fn read_outputs(src: &str, digits: u32) -> CliResult<Vec<Output>> {
    let allowed = "a comma-separated list of y, ydot, yddot, damper, spring, energy, steady, transient (each at most once)";
    let mut out = Vec::new();
    for name in src.split(',').map(str::trim) {
        let o = Output::from_name(name).ok_or_else(|| {
            CliError::flag(
                "--output",
                src,
                format!("unknown output '{name}'; expected {allowed}"),
            )
        })?;
        if out.contains(&o) {
            return Err(CliError::flag(
                "--output",
                src,
                format!("'{name}' is listed twice; expected {allowed}"),
            ));
        }
        out.push(o);
    }
    if digits > 15
        && let Some(o) = out.iter().find(|o| !matches!(o, Output::Y | Output::Ydot))
    {
        return Err(CliError::BadInput(format!(
            "--output: {} is computed in f64 only; with --digits {digits} the outputs are y and ydot (use --digits 15 or less for yddot, damper, spring, energy, steady, transient)",
            o.name()
        )));
    }
    Ok(out)
}

/// Most `G` evaluations (time points × samples before each) for the acceleration of a
/// sampled force.
pub const MAX_SAMPLED_ACC_WORK: usize = 20_000_000;

#[allow(clippy::too_many_arguments)]
/// `yddot`, `damper` and `spring` for a sampled force `f` (linear between the samples):
/// `ÿ = (ÿ of the initial conditions alone) + f(0) G'(t) + Σ_i Δs_i G(t − t_i)`, with
/// `Δs_i` the change of slope of the interpolant at `t_i` (its derivative is a sum of steps,
/// and `G' ∗ H(· − t_i) = G(· − t_i)`), exact for the interpolant that `y` integrates; the
/// damper force is `f − m ÿ − k y`. The sum's error: the Green's function's accuracy
/// (`1e-16 max|G|`, `docs/accuracy.md`) times `Σ|Δs_i|`, plus `8 eps Σ|Δs_i G|`.
fn sampled_outputs(
    o: &response::Oscillator,
    ic: &response::InitialConditions,
    f: &Force,
    s: &Samples,
    t: &[f64],
    r: &fracosc::digits::SolutionExact,
    extra: &[Output],
    tflag: &str,
) -> CliResult<response::Outputs> {
    use rayon::prelude::*;
    let (ts, fs) = (s.times(), s.values());
    let work: usize = t
        .iter()
        .map(|&x| ts.partition_point(|&ti| ti < x))
        .fold(0usize, usize::saturating_add);
    if work > MAX_SAMPLED_ACC_WORK {
        return Err(CliError::BadInput(format!(
            "--output: the acceleration of a sampled force sums one Green's function value per sample before each time point: {work} here, at most {MAX_SAMPLED_ACC_WORK} (ask for fewer points or a shorter record)"
        )));
    }
    // the initial conditions' share (the usual refusals apply: RL with y0 != 0, ...)
    let free = response::solve_outputs(
        o,
        ic,
        &Force::none(),
        &Method::Auto,
        t,
        Parallelism::Rayon,
        &[Output::Yddot],
    )
    .map_err(|e| map_err_at(e, tflag))?;
    let (acc0, acc0_err) = free
        .get(Output::Yddot)
        .map(|(v, e)| (v.to_vec(), e.to_vec()))
        .ok_or_else(|| CliError::Compute("the free acceleration was not computed".into()))?;
    let n = ts.len();
    let slope = |i: usize| (fs[i + 1] - fs[i]) / (ts[i + 1] - ts[i]);
    // the change of slope at each sample (0 beyond the last interval)
    let ds: Vec<f64> = (0..n)
        .map(|i| {
            let after = if i + 1 < n { slope(i) } else { 0.0 };
            let before = if i > 0 { slope(i - 1) } else { 0.0 };
            after - before
        })
        .collect();
    let g = fracosc::green::Green::new(*o).map_err(|e| crate::cmd::green::map_err_at(e, tflag))?;
    let forced: Vec<(f64, f64, f64)> = t
        .par_iter()
        .map(|&x| -> CliResult<(f64, f64, f64)> {
            let map = |e: fracosc::green::Error| {
                CliError::Compute(format!(
                    "the acceleration of the sampled force at t = {x}: {e}"
                ))
            };
            let mut sum = fs[0] * g.eval(x, fracosc::Kernel::DG).map_err(map)?;
            let mut abs = sum.abs();
            let mut mass = fs[0].abs();
            let mut gmax = 1.0 / o.m();
            for i in 0..ts.partition_point(|&ti| ti < x) {
                let gi = g.eval(x - ts[i], fracosc::Kernel::G).map_err(map)?;
                sum += ds[i] * gi;
                abs += (ds[i] * gi).abs();
                mass += ds[i].abs();
                gmax = gmax.max(gi.abs());
            }
            Ok((sum, abs, mass * gmax))
        })
        .collect::<CliResult<Vec<_>>>()?;
    let eps = f64::EPSILON;
    let mut acc = Vec::with_capacity(t.len());
    let mut acc_err = Vec::with_capacity(t.len());
    for (i, &(v, abs, scale)) in forced.iter().enumerate() {
        acc.push(acc0[i] + v);
        acc_err
            .push(acc0_err[i] + 8.0 * eps * abs + 2e-16 * scale + 2.0 * eps * (acc0[i] + v).abs());
    }
    let y: Vec<f64> = r.y.iter().map(Number::to_f64).collect();
    let (m, k) = (o.m(), o.k());
    let series = |values: Vec<f64>, error: Vec<f64>| response::Series { values, error };
    let mut out = response::Outputs {
        response: free.response,
        yddot: None,
        damper: None,
        spring: None,
        energy: None,
        steady: None,
        transient: None,
    };
    if extra.contains(&Output::Damper) {
        let mut v = Vec::with_capacity(t.len());
        let mut e = Vec::with_capacity(t.len());
        for i in 0..t.len() {
            let fi = f.eval(t[i]).map_err(|e| map_err_at(e, tflag))?;
            let d = fi - m * acc[i] - k * y[i];
            v.push(d);
            e.push(
                m * acc_err[i]
                    + k * r.y_error[i]
                    + 4.0 * eps * (fi.abs() + m * acc[i].abs() + k * y[i].abs()),
            );
        }
        out.damper = Some(series(v, e));
    }
    if extra.contains(&Output::Spring) {
        out.spring = Some(series(
            y.iter().map(|x| k * x).collect(),
            (0..t.len())
                .map(|i| k * r.y_error[i] + eps * (k * y[i]).abs())
                .collect(),
        ));
    }
    if extra.contains(&Output::Yddot) {
        out.yddot = Some(series(acc, acc_err));
    }
    Ok(out)
}

/// The f64 force of the exact one.
fn force_f64(f: &ForcingExact) -> Result<Force, response::Error> {
    match f {
        ForcingExact::F64(f) => Ok(f.clone()),
        ForcingExact::Exp { h, v, theta } => Force::exp(h.to_f64(), v.to_f64(), theta.to_f64()),
        ForcingExact::Harmonic {
            kind,
            omega,
            amplitude,
        } => Force::harmonic(*kind, omega.to_f64(), amplitude.to_f64()),
        #[allow(unreachable_patterns)]
        _ => Err(response::Error::OutputNotSupported {
            output: "yddot",
            reason: "this kind of force is not supported".to_string(),
        }),
    }
}

/// What a non-finite f64 result means for a formula or sampled force.
const NO_MP_HINT: &str = "the result overflows the f64 range (or is undefined in f64); arbitrary precision (--digits 16 or more) is available for closed-form forces only (--force-exp, --force-harmonic, none)";

fn derivative_of(d: DerivativeArg) -> Derivative {
    match d {
        DerivativeArg::Rl => Derivative::RiemannLiouville,
        DerivativeArg::Caputo => Derivative::Caputo,
    }
}

/// More than 15 digits exist for closed-form forces only: a formula or sampled force with
/// `--digits` > 15 is bad input (exit 2), refused before the force is read.
fn check_mp_force(a: &ResponseArgs, digits: u32) -> CliResult<()> {
    if digits > 15 && (a.force.is_some() || a.record().is_some()) {
        return Err(CliError::BadInput(format!(
            "--digits {digits}: more than 15 digits are available for closed-form forces only \
             (none, --force-exp, --force-harmonic); --force, --force-csv and \
             --ground-acceleration are computed in f64 (use --digits 15 or less)"
        )));
    }
    Ok(())
}

fn derivative_name(d: DerivativeArg) -> &'static str {
    match d {
        DerivativeArg::Rl => "rl",
        DerivativeArg::Caputo => "caputo",
    }
}

/// The force as given: the flag and its text (`{"flag":"--force","value":"sin(2*t)"}`), or
/// `None` without a force.
fn force_given(a: &ResponseArgs) -> Option<serde_json::Value> {
    let (flag, value) = if let Some(v) = &a.force {
        ("--force", v.clone())
    } else if let Some(v) = &a.force_exp {
        ("--force-exp", v.clone())
    } else if let Some(v) = &a.force_harmonic {
        ("--force-harmonic", v.clone())
    } else if let Some(v) = &a.force_csv {
        ("--force-csv", v.display().to_string())
    } else if let Some(v) = &a.ground_acceleration {
        ("--ground-acceleration", v.display().to_string())
    } else {
        return None;
    };
    Some(serde_json::json!({ "flag": flag, "value": value }))
}

//! `fracosc response`: y(t) and y'(t) of `m y'' + c D^α y + k y = f(t)` from initial
//! conditions (Riemann–Liouville or Caputo) and a force given by a formula, an exponential,
//! a harmonic or samples from a CSV file.

use crate::common::{self, Format, Num, OscArgs, Table, TimeArgs, check_digits, fmt_f64};
use crate::error::{CliError, CliResult};
use clap::{Args, ValueEnum};
use fracosc::response::{
    self, CoifletFamily, ConvolutionOptions, Derivative, Force, ForceMp, HarmonicKind,
    InitialConditions, Method, Oscillator, OscillatorMp, Parallelism, QuadratureOptions, Samples,
    WaveletOptions, solve_mp,
};
use serde_json::json;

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
    /// Sampled force: a CSV file with header and columns t,f (times increasing).
    #[arg(long = "force-csv", value_name = "FILE", group = "forcing")]
    force_csv: Option<std::path::PathBuf>,
    /// Solution method.
    #[arg(long, value_enum, default_value = "auto")]
    method: MethodArg,
    /// Coiflet order N for `--method wavelet`.
    #[arg(long = "coiflet-n", value_name = "N", default_value_t = 6)]
    coiflet_n: usize,
    /// Coiflet family for `--method wavelet`.
    #[arg(long = "coiflet-family", value_enum, default_value = "paper")]
    coiflet_family: FamilyArg,
    /// Scale j of `--method wavelet` (step 2^-j).
    #[arg(long, value_name = "J", default_value_t = 8)]
    scale: u32,
    /// Uniform steps on which `--method convolution` samples a formula or closed-form force
    /// over [0, max t] (sampled forces use their own grid). The method is second order.
    #[arg(long, value_name = "N", default_value_t = 100_000)]
    steps: usize,
    /// Correct significant digits wanted.
    #[arg(long, value_name = "D", default_value_t = 15)]
    digits: u32,
    #[command(flatten)]
    times: TimeArgs,
}

/// Maps a response error to the CLI's exit-code classes.
fn map_err(e: response::Error) -> CliError {
    use response::Error as E;
    match e {
        E::NotConverged { .. } | E::Root { .. } => CliError::Compute(e.to_string()),
        E::Coiflet(_) | E::Overflow { .. } => CliError::Compute(e.to_string()),
        E::Green(g) => super::green::map_err(g),
        other => CliError::BadInput(other.to_string()),
    }
}

fn read_force(a: &ResponseArgs) -> CliResult<Force> {
    if let Some(text) = &a.force {
        return Force::formula(text).map_err(|e| {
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
        let h = common::num_f64("--force-exp", parts[0].trim())?;
        let v = common::num_f64("--force-exp", parts[1].trim())?;
        let th = common::num_f64("--force-exp", parts[2].trim())?;
        return Force::exp(h, v, th).map_err(|e| CliError::flag("--force-exp", src, e));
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
        let omega = common::num_f64("--force-harmonic", parts[1].trim())?;
        let amp = match parts.get(2) {
            Some(s) => common::num_f64("--force-harmonic", s.trim())?,
            None => 1.0,
        };
        return Force::harmonic(kind, omega, amp)
            .map_err(|e| CliError::flag("--force-harmonic", src, e));
    }
    if let Some(path) = &a.force_csv {
        return read_csv(path);
    }
    Ok(Force::none())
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
    let file = std::fs::File::open(path).map_err(|e| bad(format!("cannot read the file: {e}")))?;
    if let Ok(meta) = file.metadata()
        && meta.is_file()
        && meta.len() > MAX_CSV_BYTES
    {
        return Err(bad(format!(
            "the file has {} bytes; at most {MAX_CSV_BYTES} (64 MiB) are read",
            meta.len()
        )));
    }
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

fn read_csv(path: &std::path::Path) -> CliResult<Force> {
    let shown = path.display().to_string();
    let bad = |why: String| CliError::BadInput(format!("--force-csv {shown}: {why}"));
    let bytes = read_limited(path, &bad)?;
    let mut rdr = csv::ReaderBuilder::new()
        .has_headers(true)
        .trim(csv::Trim::All)
        .from_reader(bytes.as_slice());
    let header = rdr
        .headers()
        .map_err(|e| bad(format!("cannot read the header: {e}")))?
        .clone();
    if header.len() < 2 {
        return Err(bad("expected a header with two columns t,f".into()));
    }
    if header.iter().take(2).any(|h| h.parse::<f64>().is_ok()) {
        return Err(bad(
            "the first line must be a header (t,f), not numbers".into()
        ));
    }
    let (mut ts, mut fs) = (Vec::new(), Vec::new());
    for (i, rec) in rdr.records().enumerate() {
        let line = i + 2;
        let rec = rec.map_err(|e| bad(format!("line {line}: {e}")))?;
        if rec.len() < 2 {
            return Err(bad(format!("line {line}: expected two columns t,f")));
        }
        let num = |s: &str, what: &str| -> CliResult<f64> {
            match s.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(bad(format!(
                    "line {line}: {what} = '{s}' is not a finite number"
                ))),
            }
        };
        ts.push(num(&rec[0], "t")?);
        fs.push(num(&rec[1], "f")?);
    }
    let s = Samples::new(ts, fs).map_err(|e| bad(e.to_string()))?;
    Ok(Force::sampled(s))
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

/// Runs the command and returns its output.
pub fn run(a: &ResponseArgs, format: Format) -> CliResult<String> {
    let digits = check_digits(a.digits)?;
    let osc_flags = a.osc.read()?;
    let y0 = Num::new("--y0", &a.y0)?;
    let y1 = Num::new("--y1", &a.y1)?;
    check_mp_force(a, digits)?;
    let force = read_force(a)?;
    let method = read_method(a)?;
    let times = a.times.read()?;
    if digits > 15 {
        return run_mp(a, &osc_flags, &y0, &y1, &times, digits, format);
    }
    let osc = Oscillator::new(
        osc_flags.m.f,
        osc_flags.c.f,
        osc_flags.k.f,
        osc_flags.alpha.f,
    )
    .map_err(|e| map_err(e.into()))?;
    let derivative = derivative_of(a.derivative);
    let ic = InitialConditions::new(y0.f, y1.f, derivative).map_err(map_err)?;
    let r = response::solve(&osc, &ic, &force, &method, &times.f, Parallelism::Rayon)
        .map_err(map_err)?;
    let table = Table {
        header: ["t", "y", "ydot", "y_error", "ydot_error"]
            .map(String::from)
            .to_vec(),
        rows: (0..r.t.len())
            .map(|i| {
                vec![
                    fmt_f64(r.t[i]),
                    fmt_f64(r.y[i]),
                    fmt_f64(r.ydot[i]),
                    fmt_f64(r.y_error[i]),
                    fmt_f64(r.ydot_error[i]),
                ]
            })
            .collect(),
    };
    let js = json!({
        "m": osc_flags.m.f, "c": osc_flags.c.f, "k": osc_flags.k.f, "alpha": osc_flags.alpha.f,
        "y0": y0.f, "y1": y1.f, "derivative": derivative_name(a.derivative),
        "method": r.method.name(), "t": r.t, "y": r.y, "ydot": r.ydot,
        "y_error": r.y_error, "ydot_error": r.ydot_error,
    });
    if a.force.is_some() || a.force_csv.is_some() {
        table.check(NO_MP_HINT)?;
    }
    common::render(format, &table, &js)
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
    if digits > 15 && (a.force.is_some() || a.force_csv.is_some()) {
        return Err(CliError::BadInput(format!(
            "--digits {digits}: more than 15 digits are available for closed-form forces only \
             (none, --force-exp, --force-harmonic); --force and --force-csv are computed in f64 \
             (use --digits 15 or less)"
        )));
    }
    Ok(())
}

/// The arbitrary-precision path: closed forms summed at planned precision. Which closed
/// form is read from the flags (the f64 force has already validated them).
#[allow(clippy::too_many_arguments)]
fn run_mp(
    a: &ResponseArgs,
    osc: &common::Osc,
    y0: &Num,
    y1: &Num,
    times: &common::Times,
    digits: u32,
    format: Format,
) -> CliResult<String> {
    if !matches!(a.method, MethodArg::Auto | MethodArg::ClosedForm) {
        return Err(CliError::BadInput(format!(
            "--digits {digits} needs --method auto or closed-form: the {} method is computed in f64",
            a.method
                .to_possible_value()
                .map(|v| v.get_name().to_string())
                .unwrap_or_default()
        )));
    }
    check_mp_force(a, digits)?;
    let prec = common::flag_precision(digits);
    let fm = if let Some(src) = a.force_exp.as_deref() {
        let parts: Vec<&str> = src.split(',').collect();
        let part = |i: usize| parts.get(i).copied().unwrap_or_default().trim();
        ForceMp::exp(
            common::num_mp("--force-exp", part(0), prec)?,
            common::num_mp("--force-exp", part(1), prec)?,
            common::num_mp("--force-exp", part(2), prec)?,
        )
        .map_err(|e| CliError::flag("--force-exp", src, e))?
    } else if let Some(src) = a.force_harmonic.as_deref() {
        let parts: Vec<&str> = src.split(',').collect();
        let part = |i: usize| parts.get(i).copied().unwrap_or_default().trim();
        let kind = if part(0) == "cos" {
            HarmonicKind::Cos
        } else {
            HarmonicKind::Sin
        };
        ForceMp::harmonic(
            kind,
            common::num_mp("--force-harmonic", part(1), prec)?,
            match parts.get(2) {
                Some(s) => common::num_mp("--force-harmonic", s.trim(), prec)?,
                None => rug::Float::with_val(prec, 1),
            },
        )
        .map_err(|e| CliError::flag("--force-harmonic", src, e))?
    } else {
        ForceMp::none()
    };
    let om = OscillatorMp::new(
        osc.m.mp(prec)?,
        osc.c.mp(prec)?,
        osc.k.mp(prec)?,
        osc.alpha.mp(prec)?,
    )
    .map_err(|e| map_err(e.into()))?;
    let ts = times.mp(prec)?;
    let r = solve_mp(
        &om,
        &y0.mp(prec)?,
        &y1.mp(prec)?,
        derivative_of(a.derivative),
        &fm,
        &ts,
        digits,
    )
    .map_err(map_err)?;
    let ys: Vec<String> = r.y.iter().map(|v| common::fmt_mp(v, digits)).collect();
    let yds: Vec<String> = r.ydot.iter().map(|v| common::fmt_mp(v, digits)).collect();
    let table = Table {
        header: ["t", "y", "ydot"].map(String::from).to_vec(),
        rows: (0..ys.len())
            .map(|i| vec![fmt_f64(times.f[i]), ys[i].clone(), yds[i].clone()])
            .collect(),
    };
    let js = json!({
        "m": osc.m.f, "c": osc.c.f, "k": osc.k.f, "alpha": osc.alpha.f,
        "y0": y0.f, "y1": y1.f, "derivative": derivative_name(a.derivative),
        "method": "closed-form", "digits": digits, "t": times.f, "y": ys, "ydot": yds,
    });
    common::render(format, &table, &js)
}

fn derivative_name(d: DerivativeArg) -> &'static str {
    match d {
        DerivativeArg::Rl => "rl",
        DerivativeArg::Caputo => "caputo",
    }
}

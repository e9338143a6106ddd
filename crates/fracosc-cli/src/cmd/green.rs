//! `fracosc green`: G(t), G'(t) or G''(t) of `1/(m s² + c s^α + k)`, in f64 (digits ≤ 15) or
//! to D digits in arbitrary precision.

use crate::common::{Format, OVERFLOW_HINT, OscArgs, TimeArgs, check_digits, fmt_f64, fmt_mp};
use crate::error::{CliError, CliResult};
use crate::stream::{Json, Out, Progress, chunks, csv_row, expect_slow, format_rows};
use clap::Args;
use fracosc::Parallelism;
use fracosc::digits::{GreenTo, Number};
use fracosc::green::{self, Kernel};

/// Flags of `fracosc green`.
#[derive(Debug, Clone, Args)]
pub struct GreenArgs {
    #[command(flatten)]
    osc: OscArgs,
    /// 0 for G, 1 for G', 2 for G''.
    #[arg(long, value_name = "0|1|2", default_value_t = 0)]
    deriv: u32,
    /// Correct significant digits wanted; above 15 the rug path is used.
    #[arg(long, value_name = "D", default_value_t = 15)]
    digits: u32,
    #[command(flatten)]
    times: TimeArgs,
}

/// Maps a Green's-function error to the CLI's exit-code classes.
#[allow(dead_code)] // for commands that evaluate the Green's function on `--t` points
pub fn map_err(e: green::Error) -> CliError {
    map_err_at(e, "--t")
}

/// [`map_err`] with the flag that gave the times: a message about a parameter or a time
/// names its flag.
pub fn map_err_at(e: green::Error, tflag: &str) -> CliError {
    use green::Error as E;
    let flag = match &e {
        E::InvalidParameter { name, .. } => match *name {
            "m" => Some("--m"),
            "c" => Some("--c"),
            "k" => Some("--k"),
            "alpha" => Some("--alpha"),
            "m, c, k" => Some("--m/--c/--k"),
            _ => None,
        },
        E::InvalidTime(_) | E::TimeTooLarge { .. } => Some(tflag),
        _ => None,
    };
    let msg = match flag {
        Some(f) => format!("{f}: {e}"),
        None => e.to_string(),
    };
    if e.is_bad_input() {
        CliError::BadInput(msg)
    } else {
        CliError::Compute(msg)
    }
}

/// Maps a facade error to the CLI's exit-code classes.
fn map_facade(e: fracosc::Error, tflag: &str) -> CliError {
    match e {
        fracosc::Error::Green(g) => map_err_at(g, tflag),
        fracosc::Error::Accuracy(m) => CliError::Compute(format!("{m} (--digits 16 or more)")),
        other => CliError::Compute(other.to_string()),
    }
}

/// Runs the command, streaming its output (returns an empty text).
pub fn run(a: &GreenArgs, format: Format) -> CliResult<String> {
    let digits = check_digits(a.digits)?;
    let osc = a.osc.read()?;
    let kernel = Kernel::from_deriv(a.deriv).ok_or_else(|| {
        CliError::flag(
            "--deriv",
            &a.deriv.to_string(),
            "allowed values are 0, 1, 2",
        )
    })?;
    let times = a.times.read_for(digits)?;
    let g = GreenTo::new(
        &osc.m.real(digits)?,
        &osc.c.real(digits)?,
        &osc.k.real(digits)?,
        &osc.alpha.real(digits)?,
        kernel,
        digits,
    )
    .map_err(|e| map_facade(e, times.flag()))?;
    let progress = Progress::new(times.len(), expect_slow(times.len(), digits));
    let mut out = Out::new();
    let header = ["t", "value"];
    // one chunk: values, formatted and checked before anything of the chunk is written
    let values = |range: std::ops::Range<usize>| -> CliResult<Vec<Vec<String>>> {
        let ts = times.reals(range.clone(), digits)?;
        let vs = g
            .eval(&ts, Parallelism::Rayon)
            .map_err(|e| map_facade(e, times.flag()))?;
        let start = range.start;
        format_rows(&header, range, OVERFLOW_HINT, |i| {
            vec![fmt_f64(times.f[i]), number(&vs[i - start], digits)]
        })
    };
    let r = match format {
        Format::Csv => (|| {
            csv_row(&mut out, &header)?;
            chunks(times.len(), &progress, |range| {
                for row in values(range)? {
                    csv_row(&mut out, &row)?;
                    out.row_done();
                }
                Ok(())
            })
        })(),
        Format::Json => (|| {
            let mut js = Json::begin(&mut out)?;
            js.field("m", &osc.m.f)?;
            js.field("c", &osc.c.f)?;
            js.field("k", &osc.k.f)?;
            js.field("alpha", &osc.alpha.f)?;
            js.field("deriv", &a.deriv)?;
            js.field("digits", &digits)?;
            js.open("t")?;
            for t in &times.f {
                js.item(t)?;
            }
            js.close()?;
            js.open("values")?;
            chunks(times.len(), &progress, |range| {
                for row in values(range)? {
                    js.item(&row[1])?;
                    js.out().row_done();
                }
                Ok(())
            })?;
            js.close()?;
            js.end()
        })(),
    };
    drop(progress);
    match r {
        Ok(()) => out.finish().map(|()| String::new()),
        Err(e) => Err(out.fail(e)),
    }
}

/// A value as printed: `digits` significant digits (the shortest round trip for an f64 at
/// 15 digits, the default).
pub fn number(v: &Number, digits: u32) -> String {
    match v {
        Number::F64(x) => crate::common::fmt_f64_digits(*x, digits),
        Number::Mp(x) => fmt_mp(x, digits),
    }
}

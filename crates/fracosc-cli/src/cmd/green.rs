//! `fracosc green`: G(t), G'(t) or G''(t) of `1/(m s² + c s^α + k)`, in f64 (digits ≤ 15) or
//! to D digits in arbitrary precision.

use crate::common::{self, Format, OscArgs, Table, TimeArgs, check_digits, fmt_f64};
use crate::error::{CliError, CliResult};
use clap::Args;
use fracosc::green::{self, Green, Kernel, Oscillator, Parallelism, mp};
use serde_json::json;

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
pub fn map_err(e: green::Error) -> CliError {
    if e.is_bad_input() {
        CliError::BadInput(e.to_string())
    } else {
        CliError::Compute(e.to_string())
    }
}

/// Runs the command and returns its output.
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
    let times = a.times.read()?;
    let values: Vec<String> = if digits <= 15 {
        let p = Oscillator::new(osc.m.f, osc.c.f, osc.k.f, osc.alpha.f).map_err(map_err)?;
        let g = Green::new(p).map_err(map_err)?;
        let t_max = g.t_max();
        if times.f.iter().all(|&t| t <= t_max) {
            g.eval_batch(&times.f, kernel, Parallelism::Rayon)
                .map_err(map_err)?
                .into_iter()
                .map(fmt_f64)
                .collect()
        } else {
            // Beyond the f64 evaluator's range: the arbitrary-precision path at 16 digits.
            eval_mp(&osc, &times, kernel, 16, 15)?
        }
    } else {
        eval_mp(&osc, &times, kernel, digits, digits)?
    };
    let table = Table {
        header: vec!["t".into(), "value".into()],
        rows: times
            .f
            .iter()
            .zip(&values)
            .map(|(t, v)| vec![fmt_f64(*t), v.clone()])
            .collect(),
    };
    let js = json!({
        "m": osc.m.f, "c": osc.c.f, "k": osc.k.f, "alpha": osc.alpha.f,
        "deriv": a.deriv, "digits": digits, "t": times.f, "values": values,
    });
    common::render(format, &table, &js)
}

fn eval_mp(
    osc: &common::Osc,
    times: &common::Times,
    kernel: Kernel,
    digits: u32,
    shown: u32,
) -> CliResult<Vec<String>> {
    let prec = common::flag_precision(digits);
    let p = mp::OscillatorMp::new(
        osc.m.mp(prec)?,
        osc.c.mp(prec)?,
        osc.k.mp(prec)?,
        osc.alpha.mp(prec)?,
    )
    .map_err(map_err)?;
    let ts = times.mp(prec)?;
    let vals = mp::eval_batch(
        &p,
        &ts,
        kernel,
        digits,
        mp::Method::Auto,
        Parallelism::Rayon,
    )
    .map_err(map_err)?;
    Ok(vals.iter().map(|v| v.to_decimal(shown)).collect())
}

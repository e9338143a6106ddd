//! `fracosc random`: stationary variances of y and ẏ under a stationary load of given PSD, or
//! the variances from rest under white noise (`--t` / `--t-range`).

use super::frf::{FreqOsc, column, map_err, render_cells};
use crate::common::{Format, OscArgs, TimeArgs, check_digits, fmt_f64, num_f64};
use crate::error::{CliError, CliResult};
use clap::Args;
use fracosc::frequency::{self as freq, Psd};
use serde_json::{Value, json};

/// Largest PSD table file read (bytes).
const MAX_FILE: u64 = 64 << 20;

/// Largest number of PSD table rows.
const MAX_ROWS: usize = 1_000_000;

/// Flags of `fracosc random`.
#[derive(Debug, Clone, Args)]
#[command(mut_group("times", |g| g.required(false)))]
pub struct RandomArgs {
    #[command(flatten)]
    osc: OscArgs,
    /// The load's two-sided PSD: white,S0 | kanai-tajimi,S0,OMEGA_G,ZETA_G (ground
    /// acceleration; the force is −m ü_g) | csv,FILE (columns omega,S; linear between rows,
    /// zero outside).
    #[arg(long, value_name = "SPEC", allow_hyphen_values = true)]
    psd: String,
    /// Correct significant digits wanted (at most 15: this command has no arbitrary-precision
    /// path).
    #[arg(long, value_name = "D", default_value_t = 15)]
    digits: u32,
    /// Times for the variances from rest (white noise only): `--t`, `--t-range` or `--t-file`.
    #[command(flatten)]
    times: TimeArgs,
}

fn parse_psd(spec: &str) -> CliResult<Psd> {
    let flag = "--psd";
    let (kind, rest) = spec.split_once(',').unwrap_or((spec, ""));
    let nums = |n: usize| -> CliResult<Vec<f64>> {
        let parts: Vec<&str> = rest.split(',').collect();
        if rest.is_empty() || parts.len() != n {
            return Err(CliError::flag(
                flag,
                spec,
                format!("{kind} takes {n} number(s) after the name"),
            ));
        }
        parts.iter().map(|p| num_f64(flag, p.trim())).collect()
    };
    let bad = |e: freq::Error| CliError::flag(flag, spec, e.to_string());
    match kind.trim() {
        "white" => Psd::white(nums(1)?[0]).map_err(bad),
        "kanai-tajimi" => {
            let v = nums(3)?;
            Psd::kanai_tajimi(v[0], v[1], v[2]).map_err(bad)
        }
        "csv" => read_table(rest),
        _ => Err(CliError::flag(
            flag,
            spec,
            "expected white,S0 or kanai-tajimi,S0,OMEGA_G,ZETA_G or csv,FILE",
        )),
    }
}

/// Reads `omega,S` rows (a header line, blank lines and `#` lines skipped); every number
/// through the one number grammar.
fn read_table(path: &str) -> CliResult<Psd> {
    let flag = "--psd";
    let fail = |why: String| CliError::flag(flag, &format!("csv,{path}"), why);
    let meta = std::fs::metadata(path).map_err(|e| fail(format!("cannot read {path}: {e}")))?;
    if !meta.is_file() {
        return Err(fail(format!("{path} is not a regular file")));
    }
    if meta.len() > MAX_FILE {
        return Err(fail(format!("the file is larger than {MAX_FILE} bytes")));
    }
    let text =
        std::fs::read_to_string(path).map_err(|e| fail(format!("cannot read {path}: {e}")))?;
    let (mut w, mut s) = (Vec::new(), Vec::new());
    for (i, line) in text.lines().enumerate() {
        let l = line.trim();
        if l.is_empty() || l.starts_with('#') {
            continue;
        }
        let cells: Vec<&str> = l.split(',').map(str::trim).collect();
        if cells.len() != 2 {
            return Err(fail(format!(
                "line {}: expected two columns omega,S",
                i + 1
            )));
        }
        let parsed = (
            fracosc_expr::number(cells[0]),
            fracosc_expr::number(cells[1]),
        );
        match parsed {
            (Ok(a), Ok(b)) => {
                w.push(a);
                s.push(b);
            }
            // a header line before the first row
            _ if w.is_empty()
                && !cells[0].starts_with(|c: char| c.is_ascii_digit() || c == '-' || c == '.') => {}
            (Err(e), _) | (_, Err(e)) => return Err(fail(format!("line {}: {e}", i + 1))),
        }
        if w.len() > MAX_ROWS {
            return Err(fail(format!("more than {MAX_ROWS} rows")));
        }
    }
    Psd::table(w, s).map_err(|e| fail(e.to_string()))
}

/// Runs the command and returns its output.
pub fn run(a: &RandomArgs, format: Format) -> CliResult<String> {
    let digits = check_digits(a.digits)?;
    if digits > 15 {
        return Err(CliError::flag(
            "--digits",
            &digits.to_string(),
            "fracosc random computes in f64 only (digits <= 15)",
        ));
    }
    let fo = FreqOsc::read(&a.osc)?;
    let psd = parse_psd(&a.psd)?;
    let mut js = json!({
        "m": fo.osc.m(), "c": fo.osc.c(), "k": fo.osc.k(), "alpha": fo.osc.alpha(),
    });
    if a.times.t.is_some() || a.times.t_range.is_some() || a.times.t_file.is_some() {
        let freq::PsdKind::White { s0 } = psd.kind() else {
            return Err(CliError::flag(
                "--psd",
                &a.psd,
                "the variances from rest (--t, --t-range) are computed for white noise only",
            ));
        };
        let times = a.times.read()?;
        let r = freq::from_rest(&fo.osc, s0, &times.f).map_err(map_err)?;
        let rows: Vec<Vec<Option<String>>> = r
            .iter()
            .map(|p| {
                vec![
                    Some(fmt_f64(p.t)),
                    Some(fmt_f64(p.sigma2_y)),
                    Some(fmt_f64(p.sigma2_ydot)),
                ]
            })
            .collect();
        if let Value::Object(map) = &mut js {
            map.insert("t".into(), json!(times.f));
            map.insert("sigma2_y".into(), column(&rows, 1));
            map.insert("sigma2_ydot".into(), column(&rows, 2));
        }
        return render_cells(format, &["t", "sigma2_y", "sigma2_ydot"], &rows, js);
    }
    let r = freq::stationary(&fo.osc, &psd).map_err(|e| match e {
        freq::Error::Unbounded { .. } => CliError::BadInput(e.to_string()),
        e => map_err(e),
    })?;
    let rows = vec![vec![
        Some(fmt_f64(r.sigma2_y)),
        Some(fmt_f64(r.sigma2_ydot)),
    ]];
    if let Value::Object(map) = &mut js {
        map.insert("sigma2_y".into(), column(&rows, 0)[0].clone());
        map.insert("sigma2_ydot".into(), column(&rows, 1)[0].clone());
    }
    render_cells(format, &["sigma2_y", "sigma2_ydot"], &rows, js)
}

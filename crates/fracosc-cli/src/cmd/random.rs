//! `fracosc random`: stationary variances of y and ẏ under a stationary load of given PSD, or
//! the variances from rest under white noise (`--t` / `--t-range`).

use super::frf::{FreqOsc, column, map_err, render_cells};
use crate::common::{
    Format, OscArgs, TimeArgs, check_digits, flag_precision, fmt_f64, fmt_mp, num_f64, num_mp,
};
use crate::error::{CliError, CliResult};
use clap::Args;
use fracosc::frequency::random_mp::{
    MAX_FROM_REST_DIGITS, MAX_RANDOM_DIGITS, PsdMp, from_rest_mp, stationary_mp,
};
use fracosc::frequency::{self as freq, Psd};
use rug::Float;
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
    /// Correct significant digits wanted; above 15 the variances come from the verified
    /// arbitrary-precision quadratures (at most 200 digits for the stationary variances, 60
    /// for the variances from rest).
    #[arg(long, value_name = "D", default_value_t = 15)]
    digits: u32,
    /// Times for the variances from rest (white noise only): `--t`, `--t-range` or `--t-file`.
    #[command(flatten)]
    times: TimeArgs,
}

/// The PSD as read: its f64 form and the text of its numbers (for the rug path).
struct PsdSpec {
    psd: Psd,
    /// the numbers after the kind (white, kanai-tajimi) or the table's cells, as written
    text: Vec<String>,
    table: Option<Vec<(String, String)>>,
}

fn parse_psd(spec: &str) -> CliResult<PsdSpec> {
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
    let text: Vec<String> = rest.split(',').map(|p| p.trim().to_string()).collect();
    let bad = |e: freq::Error| CliError::flag(flag, spec, e.to_string());
    let plain = |psd: Psd| PsdSpec {
        psd,
        text: text.clone(),
        table: None,
    };
    match kind.trim() {
        "white" => Psd::white(nums(1)?[0]).map_err(bad).map(plain),
        "kanai-tajimi" => {
            let v = nums(3)?;
            Psd::kanai_tajimi(v[0], v[1], v[2]).map_err(bad).map(plain)
        }
        "csv" => read_table(rest).map(|(psd, rows)| PsdSpec {
            psd,
            text: Vec::new(),
            table: Some(rows),
        }),
        _ => Err(CliError::flag(
            flag,
            spec,
            "expected white,S0 or kanai-tajimi,S0,OMEGA_G,ZETA_G or csv,FILE",
        )),
    }
}

/// Reads `omega,S` rows (a header line, blank lines and `#` lines skipped); every number
/// through the one number grammar. Also returns the cells as written.
fn read_table(path: &str) -> CliResult<(Psd, Vec<(String, String)>)> {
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
    let mut cells_text = Vec::new();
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
                cells_text.push((cells[0].to_string(), cells[1].to_string()));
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
    let psd = Psd::table(w, s).map_err(|e| fail(e.to_string()))?;
    Ok((psd, cells_text))
}

/// The PSD with its numbers read exactly at `prec` bits.
fn psd_mp(spec: &PsdSpec, src: &str, prec: u32) -> CliResult<PsdMp> {
    let flag = "--psd";
    let n = |i: usize| -> CliResult<Float> { num_mp(flag, &spec.text[i], prec) };
    Ok(match (spec.psd.kind(), &spec.table) {
        (_, Some(rows)) => {
            let mut omega = Vec::with_capacity(rows.len());
            let mut s = Vec::with_capacity(rows.len());
            for (a, b) in rows {
                omega.push(num_mp(flag, a, prec)?);
                s.push(num_mp(flag, b, prec)?);
            }
            PsdMp::Table { omega, s }
        }
        (freq::PsdKind::White { .. }, None) => PsdMp::White { s0: n(0)? },
        (freq::PsdKind::KanaiTajimi { .. }, None) => PsdMp::KanaiTajimi {
            s0: n(0)?,
            omega_g: n(1)?,
            zeta_g: n(2)?,
        },
        _ => {
            return Err(CliError::flag(
                flag,
                src,
                "this PSD has no arbitrary-precision form",
            ));
        }
    })
}

/// Runs the command and returns its output.
pub fn run(a: &RandomArgs, format: Format) -> CliResult<String> {
    let digits = check_digits(a.digits)?;
    if digits > MAX_RANDOM_DIGITS {
        return Err(CliError::flag(
            "--digits",
            &digits.to_string(),
            format!("fracosc random computes at most {MAX_RANDOM_DIGITS} digits"),
        ));
    }
    let fo = FreqOsc::read(&a.osc)?;
    let spec = parse_psd(&a.psd)?;
    let psd = spec.psd.clone();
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
        if digits > MAX_FROM_REST_DIGITS {
            return Err(CliError::flag(
                "--digits",
                &digits.to_string(),
                format!(
                    "the variances from rest (--t, --t-range, --t-file) are computed to at most {MAX_FROM_REST_DIGITS} digits"
                ),
            ));
        }
        if digits > 15 {
            let times = a.times.read_for(digits)?;
            let prec = flag_precision(digits);
            let tm = times.mp(prec)?;
            let PsdMp::White { s0: s0_mp } = psd_mp(&spec, &a.psd, prec)? else {
                return Err(CliError::flag("--psd", &a.psd, "white noise only"));
            };
            let r = from_rest_mp(&fo.mp(prec)?, &s0_mp, &tm, digits).map_err(map_err)?;
            let rows: Vec<Vec<Option<String>>> = r
                .iter()
                .zip(&times.f)
                .map(|(p, t)| {
                    vec![
                        Some(fmt_f64(*t)),
                        Some(fmt_mp(&p.sigma2_y, digits)),
                        Some(fmt_mp(&p.sigma2_ydot, digits)),
                    ]
                })
                .collect();
            return from_rest_out(format, &times.f, &rows, js);
        }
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
        return from_rest_out(format, &times.f, &rows, js);
    }
    let unbounded = |e: freq::Error| match e {
        freq::Error::Unbounded { .. } => CliError::BadInput(e.to_string()),
        e => map_err(e),
    };
    let rows = if digits > 15 {
        let prec = flag_precision(digits);
        let r = stationary_mp(&fo.mp(prec)?, &psd_mp(&spec, &a.psd, prec)?, digits)
            .map_err(unbounded)?;
        vec![vec![
            Some(fmt_mp(&r.sigma2_y, digits)),
            Some(fmt_mp(&r.sigma2_ydot, digits)),
        ]]
    } else {
        let r = freq::stationary(&fo.osc, &psd).map_err(unbounded)?;
        vec![vec![
            Some(fmt_f64(r.sigma2_y)),
            Some(fmt_f64(r.sigma2_ydot)),
        ]]
    };
    if let Value::Object(map) = &mut js {
        map.insert("sigma2_y".into(), column(&rows, 0)[0].clone());
        map.insert("sigma2_ydot".into(), column(&rows, 1)[0].clone());
    }
    render_cells(format, &["sigma2_y", "sigma2_ydot"], &rows, js)
}

/// The variances from rest as `t, sigma2_y, sigma2_ydot` (CSV rows, or JSON columns added to
/// `js`).
fn from_rest_out(
    format: Format,
    t: &[f64],
    rows: &[Vec<Option<String>>],
    mut js: Value,
) -> CliResult<String> {
    if let Value::Object(map) = &mut js {
        map.insert("t".into(), json!(t));
        map.insert("sigma2_y".into(), column(rows, 1));
        map.insert("sigma2_ydot".into(), column(rows, 2));
    }
    render_cells(format, &["t", "sigma2_y", "sigma2_ydot"], rows, js)
}

//! `fracosc coiflet`: Coiflet filters (Σ a_k = 2, φ(x) = Σ a_k φ(2x − k)) of the standard or
//! the paper's family, and tables of φ or ∫_0^x φ at the dyadic points of the support.

use crate::common::{self, Format, Table, check_digits, fmt_f64, fmt_mp};
use crate::error::{CliError, CliResult};
use clap::{Args, ValueEnum};
use fracosc::coiflet::{
    self, CoifletFilter, Family, Precision, ScalingFunction, ScalingFunctionMp,
};
use serde_json::json;

/// Which root of the Coiflet equations.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FamilyArg {
    /// Daubechies' Coiflets (PyWavelets coif{N/2} × √2), M1 = N.
    Standard,
    /// The roots of the paper's Table 1 (N = 2, 4, 6), corrected.
    Paper,
}

/// What to tabulate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum TabulateArg {
    /// φ(x).
    Phi,
    /// ∫_0^x φ.
    PhiIntegral,
}

/// Flags of `fracosc coiflet`.
#[derive(Debug, Clone, Args)]
pub struct CoifletArgs {
    /// Number of vanishing wavelet moments N (even); the filter has 3N taps.
    #[arg(long, value_name = "N")]
    n: u32,
    /// Filter family (default: standard; `response --method wavelet` defaults to
    /// `--coiflet-family paper`, the paper's Table 1).
    #[arg(long, value_enum, default_value = "standard")]
    family: FamilyArg,
    /// Significant digits of the printed values; above 15 tables are computed in rug.
    #[arg(long, value_name = "D", default_value_t = 15)]
    digits: u32,
    /// Tabulate φ or its integral instead of printing the filter.
    #[arg(long, value_enum, requires = "level")]
    tabulate: Option<TabulateArg>,
    /// Dyadic level J of the table: points x = i/2^J.
    #[arg(long, value_name = "J", requires = "tabulate")]
    level: Option<u32>,
}

fn map_err(e: coiflet::Error) -> CliError {
    use coiflet::Error as E;
    match e {
        E::OddOrder(n) => CliError::flag("--n", &n.to_string(), "N must be even (2, 4, 6, ...)"),
        E::OrderOutOfRange { .. } => CliError::BadInput(format!("--n: {e}")),
        E::LevelOutOfRange { .. } | E::TableTooLarge { .. } => {
            CliError::BadInput(format!("--level: {e}"))
        }
        E::PrecisionOutOfRange { .. } => CliError::BadInput(format!("--digits: {e}")),
        E::BadArgument { .. } => CliError::BadInput(e.to_string()),
        E::TooExpensive { .. } => CliError::BadInput(format!("--n/--digits: {e}")),
        other => CliError::Compute(other.to_string()),
    }
}

/// Most points of a printed f64 table (`--level 14` for N = 6).
pub const MAX_TABLE_POINTS: u64 = 300_000;
/// Most points of a printed table with `--digits` > 15 (`--level 12` for N = 6).
pub const MAX_TABLE_POINTS_MP: u64 = 70_000;

/// Points of the table of φ for 3N taps at level J: the support [0, 3N−1] at step 2^-J.
fn table_points(n: u32, level: u32) -> u64 {
    (3 * u64::from(n) - 1)
        .saturating_mul(1u64.checked_shl(level).unwrap_or(u64::MAX))
        .saturating_add(1)
}

/// Refuses a table larger than the CLI prints, before anything is computed.
fn check_level(n: u32, level: u32, digits: u32) -> CliResult<()> {
    let max = if digits <= 15 {
        MAX_TABLE_POINTS
    } else {
        MAX_TABLE_POINTS_MP
    };
    let points = table_points(n, level);
    if points > max {
        let deepest = (0..level).rev().find(|&j| table_points(n, j) <= max);
        let hint = match deepest {
            Some(j) => format!("--level {j} or less for --n {n}"),
            None => format!("no level fits for --n {n}"),
        };
        let kind = if digits <= 15 {
            ""
        } else {
            " with --digits > 15"
        };
        let points = if points == u64::MAX {
            "more than 10^19".to_string()
        } else {
            points.to_string()
        };
        return Err(CliError::flag(
            "--level",
            &level.to_string(),
            format!(
                "the table would have {points} points; at most {max} are printed{kind} ({hint})"
            ),
        ));
    }
    Ok(())
}

/// Runs the command and returns its output.
pub fn run(a: &CoifletArgs, format: Format) -> CliResult<String> {
    let digits = check_digits(a.digits)?;
    if a.n == 0 {
        return Err(CliError::flag("--n", "0", "N must be an even number >= 2"));
    }
    let family = match a.family {
        FamilyArg::Standard => Family::Standard,
        FamilyArg::Paper => Family::Paper,
    };
    // Filters are always computed with margin beyond the printed digits.
    let prec = Precision::from_digits(digits.max(20) + 10).map_err(map_err)?;
    let filter = CoifletFilter::new(a.n, family, prec).map_err(map_err)?;
    let Some(what) = a.tabulate else {
        let coeffs: Vec<String> = if digits <= 15 {
            filter.coefficients_f64().into_iter().map(fmt_f64).collect()
        } else {
            filter.coefficient_strings(digits as usize)
        };
        let table = Table {
            header: vec!["k".into(), "coefficient".into()],
            rows: coeffs
                .iter()
                .enumerate()
                .map(|(k, c)| vec![k.to_string(), c.clone()])
                .collect(),
        };
        let js = json!({
            "n": a.n, "family": family.name(), "m1": filter.m1(), "coefficients": coeffs,
        });
        return common::render(format, &table, &js);
    };
    let level = a.level.unwrap_or_default();
    check_level(a.n, level, digits)?;
    let (x, values): (Vec<f64>, Vec<serde_json::Value>) = if digits <= 15 {
        let phi = ScalingFunction::new(&filter).map_err(map_err)?;
        let tab = match what {
            TabulateArg::Phi => phi.phi_table(level),
            TabulateArg::PhiIntegral => phi.phi_integral_table(level),
        }
        .map_err(map_err)?;
        (tab.xs(), tab.values().iter().map(|v| json!(v)).collect())
    } else {
        let phi = ScalingFunctionMp::new(&filter).map_err(map_err)?;
        let tab = match what {
            TabulateArg::Phi => phi.phi_table(level),
            TabulateArg::PhiIntegral => phi.phi_integral_table(level),
        }
        .map_err(map_err)?;
        (
            tab.xs(),
            tab.values()
                .iter()
                .map(|v| json!(fmt_mp(v, digits)))
                .collect(),
        )
    };
    let cell = |v: &serde_json::Value| match v {
        serde_json::Value::String(s) => s.clone(),
        serde_json::Value::Number(n) => n.as_f64().map(fmt_f64).unwrap_or_default(),
        other => other.to_string(),
    };
    let table = Table {
        header: vec!["x".into(), "value".into()],
        rows: x
            .iter()
            .zip(&values)
            .map(|(x, v)| vec![fmt_f64(*x), cell(v)])
            .collect(),
    };
    let js = json!({"n": a.n, "level": level, "x": x, "values": values});
    common::render(format, &table, &js)
}

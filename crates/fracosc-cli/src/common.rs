//! Flags shared by several commands (oscillator parameters, time grids, digits) and the
//! CSV/JSON output.

use crate::error::{CliError, CliResult};
use clap::{Args, ValueEnum};
use rug::Float;

/// Output format of every command.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// A header line, then one row per point.
    Csv,
    /// One JSON object.
    Json,
}

/// Largest number of digits the CLI accepts.
pub const MAX_DIGITS: u32 = 1000;

/// Reads `--digits`.
pub fn check_digits(d: u32) -> CliResult<u32> {
    if (1..=MAX_DIGITS).contains(&d) {
        Ok(d)
    } else {
        Err(CliError::flag(
            "--digits",
            &d.to_string(),
            format!("digits must lie in 1..={MAX_DIGITS}"),
        ))
    }
}

/// Working precision in bits used to read numeric flags exactly when `digits > 15`.
pub fn flag_precision(digits: u32) -> u32 {
    ((f64::from(digits) * std::f64::consts::LOG2_10).ceil() as u32) + 128
}

/// Parses a numeric flag value in f64 (the grammar of `fracosc-expr`, see `docs/cli.md`).
pub fn num_f64(flag: &str, src: &str) -> CliResult<f64> {
    fracosc_expr::number(src).map_err(|why| CliError::flag(flag, src, why))
}

/// Parses a numeric flag value at `prec` bits (literals rounded once at that precision).
pub fn num_mp(flag: &str, src: &str, prec: u32) -> CliResult<Float> {
    fracosc_expr::number_mp(src, prec).map_err(|why| CliError::flag(flag, src, why))
}

/// A numeric flag that is read in f64 and, when needed, exactly at working precision.
#[derive(Debug, Clone)]
pub struct Num {
    /// The flag's name (for messages).
    pub flag: &'static str,
    /// The value as written.
    pub src: String,
    /// The value in f64.
    pub f: f64,
}

impl Num {
    /// Reads `src` given to `flag`.
    pub fn new(flag: &'static str, src: &str) -> CliResult<Self> {
        Ok(Num {
            flag,
            src: src.to_string(),
            f: num_f64(flag, src)?,
        })
    }
    /// The value at `prec` bits.
    pub fn mp(&self, prec: u32) -> CliResult<Float> {
        num_mp(self.flag, &self.src, prec)
    }
}

/// The oscillator `m y'' + c D^α y + k y`.
#[derive(Debug, Clone, Args)]
pub struct OscArgs {
    /// Mass m > 0.
    #[arg(long = "m", value_name = "M", allow_hyphen_values = true)]
    pub m: String,
    /// Damping coefficient c ≥ 0.
    #[arg(long = "c", value_name = "C", allow_hyphen_values = true)]
    pub c: String,
    /// Stiffness k ≥ 0.
    #[arg(long = "k", value_name = "K", allow_hyphen_values = true)]
    pub k: String,
    /// Order of the fractional derivative, 0 < α < 1 (e.g. `pi/4`).
    #[arg(long = "alpha", value_name = "A", allow_hyphen_values = true)]
    pub alpha: String,
}

/// Validated oscillator flags.
#[derive(Debug, Clone)]
pub struct Osc {
    /// Mass.
    pub m: Num,
    /// Damping.
    pub c: Num,
    /// Stiffness.
    pub k: Num,
    /// Order.
    pub alpha: Num,
}

impl OscArgs {
    /// Parses and range-checks the four parameters, naming the flag on failure.
    pub fn read(&self) -> CliResult<Osc> {
        let m = Num::new("--m", &self.m)?;
        let c = Num::new("--c", &self.c)?;
        let k = Num::new("--k", &self.k)?;
        let alpha = Num::new("--alpha", &self.alpha)?;
        if m.f <= 0.0 {
            return Err(CliError::flag(
                "--m",
                &self.m,
                "the mass must be positive (m > 0)",
            ));
        }
        if c.f < 0.0 {
            return Err(CliError::flag(
                "--c",
                &self.c,
                "the damping must be non-negative (c >= 0)",
            ));
        }
        if k.f < 0.0 {
            return Err(CliError::flag(
                "--k",
                &self.k,
                "the stiffness must be non-negative (k >= 0)",
            ));
        }
        if !(alpha.f > 0.0 && alpha.f < 2.0) {
            return Err(CliError::flag(
                "--alpha",
                &self.alpha,
                "the order must satisfy 0 < alpha < 2",
            ));
        }
        Ok(Osc { m, c, k, alpha })
    }
}

/// Time points: an explicit list or an equally spaced range.
#[derive(Debug, Clone, Args)]
#[group(required = true, multiple = false)]
pub struct TimeArgs {
    /// Explicit time points T1,T2,... (t ≥ 0).
    #[arg(long = "t", value_name = "T1,T2,...", allow_hyphen_values = true)]
    pub t: Option<String>,
    /// N ≥ 2 equally spaced points from T0 to T1 inclusive, written T0:T1:N.
    #[arg(long = "t-range", value_name = "T0:T1:N", allow_hyphen_values = true)]
    pub t_range: Option<String>,
}

/// Largest number of time points accepted.
pub const MAX_POINTS: usize = 10_000_000;

/// Time points as written (for exact reading) and in f64.
#[derive(Debug, Clone)]
pub struct Times {
    /// f64 values.
    pub f: Vec<f64>,
    /// Each point at `prec` bits is produced by this description.
    exact: TimesExact,
}

#[derive(Debug, Clone)]
enum TimesExact {
    List(Vec<String>),
    Range { t0: String, t1: String, n: usize },
}

impl TimeArgs {
    /// Parses `--t` or `--t-range`; every point must be finite and ≥ 0.
    pub fn read(&self) -> CliResult<Times> {
        if let Some(list) = &self.t {
            let mut f = Vec::new();
            let mut srcs = Vec::new();
            for item in list.split(',') {
                let v = num_f64("--t", item.trim())?;
                if v < 0.0 {
                    return Err(CliError::flag("--t", item.trim(), "times must be >= 0"));
                }
                f.push(v);
                srcs.push(item.trim().to_string());
            }
            return Ok(Times {
                f,
                exact: TimesExact::List(srcs),
            });
        }
        let src = self.t_range.as_deref().unwrap_or_default();
        let parts: Vec<&str> = src.split(':').collect();
        if parts.len() != 3 {
            return Err(CliError::flag("--t-range", src, "expected T0:T1:N"));
        }
        let t0 = num_f64("--t-range", parts[0].trim())?;
        let t1 = num_f64("--t-range", parts[1].trim())?;
        let n: usize = parts[2]
            .trim()
            .parse()
            .map_err(|_| CliError::flag("--t-range", src, "N must be an integer >= 2"))?;
        if n < 2 {
            return Err(CliError::flag(
                "--t-range",
                src,
                "N must be an integer >= 2",
            ));
        }
        if n > MAX_POINTS {
            return Err(CliError::flag(
                "--t-range",
                src,
                format!("at most {MAX_POINTS} points are allowed"),
            ));
        }
        if t0 < 0.0 || t1 < 0.0 {
            return Err(CliError::flag("--t-range", src, "times must be >= 0"));
        }
        if t1 < t0 {
            return Err(CliError::flag("--t-range", src, "T1 must not be below T0"));
        }
        let f = (0..n)
            .map(|i| {
                if i + 1 == n {
                    t1
                } else {
                    t0 + (t1 - t0) * (i as f64) / ((n - 1) as f64)
                }
            })
            .collect();
        Ok(Times {
            f,
            exact: TimesExact::Range {
                t0: parts[0].trim().to_string(),
                t1: parts[1].trim().to_string(),
                n,
            },
        })
    }
}

impl Times {
    /// The points at `prec` bits, read exactly from the flag.
    pub fn mp(&self, prec: u32) -> CliResult<Vec<Float>> {
        match &self.exact {
            TimesExact::List(srcs) => srcs.iter().map(|s| num_mp("--t", s, prec)).collect(),
            TimesExact::Range { t0, t1, n } => {
                let a = num_mp("--t-range", t0, prec)?;
                let b = num_mp("--t-range", t1, prec)?;
                let step = Float::with_val(prec, &b - &a) / ((*n - 1) as u32);
                Ok((0..*n)
                    .map(|i| {
                        if i + 1 == *n {
                            b.clone()
                        } else {
                            Float::with_val(prec, &a + Float::with_val(prec, &step * (i as u32)))
                        }
                    })
                    .collect())
            }
        }
    }
}

/// A decimal string for an f64: shortest round-trip form. A non-finite value prints as
/// `NaN`/`inf`, which [`Table::check`] refuses, so it never reaches the output.
pub fn fmt_f64(x: f64) -> String {
    if x.is_nan() {
        "NaN".into()
    } else if x.is_infinite() {
        if x > 0.0 { "inf".into() } else { "-inf".into() }
    } else if x == 0.0 {
        // no `-0e0`: a signed zero carries no information a reader of a table wants
        "0e0".into()
    } else {
        format!("{x:e}")
    }
}

/// A decimal string for a rug Float with `digits` significant digits (`NaN`/`inf` for a
/// non-finite value, refused by [`Table::check`]).
pub fn fmt_mp(x: &Float, digits: u32) -> String {
    if x.is_zero() {
        return "0".into();
    }
    if !x.is_finite() {
        return if x.is_nan() {
            "NaN".into()
        } else if x.is_sign_positive() {
            "inf".into()
        } else {
            "-inf".into()
        };
    }
    x.to_string_radix(10, Some(digits as usize))
}

/// Whether `cell` is a finite decimal number: `[+-]?digits[.digits][(e|E)[+-]digits]`. This
/// is the one check every printed number passes.
pub fn is_finite_decimal(cell: &str) -> bool {
    let b = cell.as_bytes();
    let mut i = 0;
    if i < b.len() && (b[i] == b'-' || b[i] == b'+') {
        i += 1;
    }
    let start = i;
    while i < b.len() && b[i].is_ascii_digit() {
        i += 1;
    }
    let mut digits = i - start;
    if i < b.len() && b[i] == b'.' {
        i += 1;
        let f = i;
        while i < b.len() && b[i].is_ascii_digit() {
            i += 1;
        }
        digits += i - f;
    }
    if digits == 0 {
        return false;
    }
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        i += 1;
        if i < b.len() && (b[i] == b'-' || b[i] == b'+') {
            i += 1;
        }
        let e = i;
        while i < b.len() && b[i].is_ascii_digit() {
            i += 1;
        }
        if i == e {
            return false;
        }
    }
    i == b.len()
}

/// What a non-finite result means for most commands.
pub const OVERFLOW_HINT: &str = "the result overflows the f64 range (or is undefined in f64); --digits 16 or more computes it in arbitrary precision";

/// A table for CSV output: a header and rows of already formatted cells.
#[derive(Debug, Clone, Default)]
pub struct Table {
    /// Column names.
    pub header: Vec<String>,
    /// Rows of cells.
    pub rows: Vec<Vec<String>>,
}

impl Table {
    /// The output contract: every cell is a finite decimal number. A NaN or infinite value
    /// is a computation that did not meet its target (exit 1), explained by `hint`.
    pub fn check(&self, hint: &str) -> CliResult<()> {
        for row in &self.rows {
            for (j, cell) in row.iter().enumerate() {
                if !is_finite_decimal(cell) {
                    let name = self.header.get(j).map_or("value", String::as_str);
                    let at = match (self.header.first(), row.first()) {
                        (Some(h), Some(c)) if j > 0 => format!(" at {h} = {c}"),
                        _ => String::new(),
                    };
                    return Err(CliError::Compute(format!(
                        "{name} is not a finite number in f64 ({cell}){at}: {hint}"
                    )));
                }
            }
        }
        Ok(())
    }

    /// Renders as CSV text, after [`Table::check`] with [`OVERFLOW_HINT`].
    pub fn to_csv(&self) -> CliResult<String> {
        self.check(OVERFLOW_HINT)?;
        let mut w = csv::Writer::from_writer(Vec::new());
        let err = |e: csv::Error| CliError::Compute(format!("cannot write csv: {e}"));
        w.write_record(&self.header).map_err(err)?;
        for r in &self.rows {
            w.write_record(r).map_err(err)?;
        }
        let bytes = w
            .into_inner()
            .map_err(|e| CliError::Compute(format!("cannot write csv: {e}")))?;
        String::from_utf8(bytes).map_err(|e| CliError::Compute(format!("cannot write csv: {e}")))
    }
}

/// Renders the command's result in the chosen format. Both formats print the numbers of
/// `table` (the JSON holds the same values), so the table's check covers both.
pub fn render(format: Format, table: &Table, json: &serde_json::Value) -> CliResult<String> {
    table.check(OVERFLOW_HINT)?;
    match format {
        Format::Csv => table.to_csv(),
        Format::Json => Ok(format!("{json}\n")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_finite_decimals_pass() {
        for ok in [
            "0",
            "-0e0",
            "1.5e-3",
            "2.718281828459045e0",
            "-7",
            "1e400000",
            "12.",
            ".5",
        ] {
            assert!(is_finite_decimal(ok), "{ok}");
        }
        for bad in [
            "NaN", "inf", "-inf", "", "null", "1e", "e5", "-", "1.2.3", "0x10", "1,5",
        ] {
            assert!(!is_finite_decimal(bad), "{bad}");
        }
    }

    #[test]
    fn the_check_names_the_column_and_the_row() {
        let t = Table {
            header: vec!["t".into(), "y".into()],
            rows: vec![
                vec!["7e2".into(), "4e303".into()],
                vec!["7.1e2".into(), "inf".into()],
            ],
        };
        let e = t.check(OVERFLOW_HINT).expect_err("inf");
        assert!(matches!(e, CliError::Compute(_)));
        assert!(
            e.to_string()
                .starts_with("y is not a finite number in f64 (inf) at t = 7.1e2")
        );
    }
}

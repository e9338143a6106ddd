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

/// Largest number of digits the CLI accepts (the shared request limit).
pub use fracosc_precision::MAX_REQUEST_DIGITS as MAX_DIGITS;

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
    fracosc_precision::digits_to_bits(f64::from(digits), 128)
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

    /// The value as the facade's exact input for `digits` digits: its f64 value and its
    /// value as written at the flags' working precision (at least 17 digits' worth, for the
    /// arbitrary-precision answers that stand in for f64 ones).
    pub fn real(&self, digits: u32) -> CliResult<fracosc::digits::Real> {
        Ok(fracosc::digits::Real::new(
            self.f,
            self.mp(flag_precision(digits.max(17)))?,
        ))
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
    /// Order of the fractional derivative, 0 < α < 2 (e.g. `pi/4`, `3/2`).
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

/// Time points: an explicit list, an equally spaced range or a file.
#[derive(Debug, Clone, Args)]
#[group(skip)]
#[command(group(clap::ArgGroup::new("times").required(true).multiple(false).args(["t", "t_range", "t_file"])))]
pub struct TimeArgs {
    /// Explicit time points T1,T2,... (t ≥ 0).
    #[arg(long = "t", value_name = "T1,T2,...", allow_hyphen_values = true)]
    pub t: Option<String>,
    /// N ≥ 2 equally spaced points from T0 to T1 inclusive, written T0:T1:N.
    #[arg(long = "t-range", value_name = "T0:T1:N", allow_hyphen_values = true)]
    pub t_range: Option<String>,
    /// Time points from a file (`-`: standard input), one per line (blank lines and `#`
    /// comments skipped), or the CSV column named by `--column`.
    #[arg(long = "t-file", value_name = "FILE")]
    pub t_file: Option<std::path::PathBuf>,
    /// The CSV column (by its header name) that `--t-file` reads.
    #[command(flatten)]
    pub column: ColumnArg,
}

/// `--column NAME`: which column of a CSV point file to read.
#[derive(Debug, Clone, Default, Args)]
pub struct ColumnArg {
    /// Read the CSV column with this header name from the point file (without it: one value
    /// per line).
    #[arg(long = "column", value_name = "NAME")]
    pub column: Option<String>,
}

/// Largest number of time points accepted.
pub const MAX_POINTS: usize = 10_000_000;

/// Time points as written (for exact reading) and in f64.
#[derive(Debug, Clone)]
pub struct Times {
    /// f64 values.
    pub f: Vec<f64>,
    /// The flag that gave them (`--t`, `--t-range` or `--t-file`), for messages.
    flag: &'static str,
    /// Each point at `prec` bits is produced by this description.
    exact: TimesExact,
}

#[derive(Debug, Clone)]
enum TimesExact {
    /// The points as written (flag or file).
    List(&'static str, Vec<String>),
    /// An equally spaced range.
    Range { t0: String, t1: String, n: usize },
    /// Read in f64 only (at most 15 digits asked for): the f64 values are exact.
    Binary,
}

/// One time value for `flag`: finite and ≥ 0.
fn time_f64(src: &str) -> Result<f64, String> {
    let v = fracosc_expr::number(src).map_err(|e| e.to_string())?;
    if v < 0.0 {
        return Err("times must be >= 0".into());
    }
    Ok(v)
}

impl TimeArgs {
    /// Parses `--t`, `--t-range` or `--t-file`; every point must be finite and ≥ 0. The
    /// points as written are kept for [`Times::mp`].
    #[allow(dead_code)] // the whole-grid reader for commands without a digits choice
    pub fn read(&self) -> CliResult<Times> {
        self.read_for(u32::MAX)
    }

    /// [`TimeArgs::read`] for `digits` digits: with at most 15, file points are kept in f64
    /// only (no text per point), and [`Times::mp`] gives them exactly as those f64.
    pub fn read_for(&self, digits: u32) -> CliResult<Times> {
        if self.column.column.is_some() && self.t_file.is_none() {
            return Err(CliError::BadInput(
                "--column needs a point file (--t-file FILE)".into(),
            ));
        }
        if let Some(path) = &self.t_file {
            let keep = digits > 15;
            let mut f = Vec::new();
            let mut srcs = Vec::new();
            crate::input::read_values("--t-file", path, self.column.column.as_deref(), |_, v| {
                f.push(time_f64(v)?);
                if keep {
                    srcs.push(v.to_string());
                }
                Ok(())
            })?;
            let exact = if keep {
                TimesExact::List("--t-file", srcs)
            } else {
                TimesExact::Binary
            };
            return Ok(Times {
                f,
                flag: "--t-file",
                exact,
            });
        }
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
                flag: "--t",
                exact: TimesExact::List("--t", srcs),
            });
        }
        let src = self.t_range.as_deref().unwrap_or_default();
        let parts: Vec<&str> = src.split(':').collect();
        if parts.len() != 3 {
            return Err(CliError::flag("--t-range", src, "expected T0:T1:N"));
        }
        let t0 = num_f64("--t-range", parts[0].trim())?;
        let t1 = num_f64("--t-range", parts[1].trim())?;
        let n: usize = parts[2].trim().parse().map_err(|_| {
            CliError::flag(
                "--t-range",
                src,
                "N (the number of points, the last part of T0:T1:N) must be an integer >= 2",
            )
        })?;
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
        warn_step_habit(src, t0, t1, n);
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
            flag: "--t-range",
            exact: TimesExact::Range {
                t0: parts[0].trim().to_string(),
                t1: parts[1].trim().to_string(),
                n,
            },
        })
    }
}

/// `--t-range 0:0.1:100` is read as 100 points on [0, 0.1]; written in the start:step:stop
/// habit it meant steps of 0.1 up to 100. Says so on stderr (the output is unchanged) when
/// T1 looks like a step: T0 < T1 < 1 < N and (N − T0)/T1 is a whole number of at least 10
/// steps.
fn warn_step_habit(src: &str, t0: f64, t1: f64, n: usize) {
    let stop = n as f64;
    if !(t1 > t0 && t1 < 1.0 && t0 < stop && (stop - t0) >= 10.0 * t1) {
        return;
    }
    let steps = (stop - t0) / t1;
    if steps >= 1.0 && (steps - steps.round()).abs() <= 1e-9 * steps {
        let points = steps.round() + 1.0;
        eprintln!(
            "fracosc: note: --t-range {src} is T0:T1:N = {n} points from {} to {}; for steps of \
             {} up to {n} (start:step:stop) write --t-range {}:{n}:{points}",
            fmt_short(t0),
            fmt_short(t1),
            fmt_short(t1),
            fmt_short(t0),
        );
    }
}

/// A number for messages: the shortest decimal that reads back the same.
fn fmt_short(x: f64) -> String {
    format!("{x}")
}

impl Times {
    /// The flag that gave the points (`--t`, `--t-range` or `--t-file`), for messages.
    pub fn flag(&self) -> &'static str {
        self.flag
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.f.len()
    }

    /// Whether there are no points.
    #[allow(dead_code)] // for commands that take an optional grid
    pub fn is_empty(&self) -> bool {
        self.f.is_empty()
    }

    /// The points at `prec` bits, read exactly from the flag.
    #[allow(dead_code)] // the whole-grid form of `mp_range`, for commands that need it
    pub fn mp(&self, prec: u32) -> CliResult<Vec<Float>> {
        self.mp_range(0..self.f.len(), prec)
    }

    /// The points of `range` at `prec` bits, read exactly from the flag.
    pub fn mp_range(&self, range: std::ops::Range<usize>, prec: u32) -> CliResult<Vec<Float>> {
        match &self.exact {
            TimesExact::List(flag, srcs) => {
                srcs[range].iter().map(|s| num_mp(flag, s, prec)).collect()
            }
            TimesExact::Binary => Ok(self.f[range]
                .iter()
                .map(|&x| Float::with_val(prec.max(53), x))
                .collect()),
            TimesExact::Range { t0, t1, n } => {
                let a = num_mp("--t-range", t0, prec)?;
                let b = num_mp("--t-range", t1, prec)?;
                let step = Float::with_val(prec, &b - &a) / ((*n - 1) as u32);
                Ok(range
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

    /// The points of `range` as the facade's exact inputs: f64 only for at most 15 digits,
    /// with their exact values at the flags' working precision above.
    pub fn reals(
        &self,
        range: std::ops::Range<usize>,
        digits: u32,
    ) -> CliResult<Vec<fracosc::digits::Real>> {
        use fracosc::digits::Real;
        if digits <= 15 {
            return Ok(self.f[range].iter().map(|&x| Real::from_f64(x)).collect());
        }
        let mp = self.mp_range(range.clone(), flag_precision(digits))?;
        Ok(self.f[range]
            .iter()
            .zip(mp)
            .map(|(&f, x)| Real::new(f, x))
            .collect())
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
        let mut b = Vec::with_capacity(24);
        push_exp(&mut b, x);
        // push_exp writes ASCII only
        String::from_utf8(b).unwrap_or_default()
    }
}

/// Bytes [`write_exp`] may write from where it starts (the text itself is at most 24).
pub const EXP_ROOM: usize = 40;

/// Appends the finite, non-zero `x` in the form of `format!("{x:e}")` (shortest round-trip
/// digits, one before the point, `e` and the decimal exponent): [`write_exp`] into a stack
/// buffer, appended once.
pub fn push_exp(out: &mut Vec<u8>, x: f64) {
    let mut o = [0u8; EXP_ROOM];
    let n = write_exp(&mut o, x);
    out.extend_from_slice(&o[..n]);
}

/// `e` and the decimal exponent for −324 ≤ e ≤ 308 (every exponent an f64 has), padded to 7
/// bytes, its length in the eighth: written with one 8-byte move.
const EXPS: [[u8; 8]; 633] = {
    let mut t = [[0u8; 8]; 633];
    let mut i = 0;
    while i < t.len() {
        let e = i as i32 - 324;
        let mut r = [0u8; 8];
        r[0] = b'e';
        let mut n = 1;
        if e < 0 {
            r[1] = b'-';
            n = 2;
        }
        let u = e.unsigned_abs();
        if u >= 100 {
            r[n] = b'0' + (u / 100) as u8;
            n += 1;
        }
        if u >= 10 {
            r[n] = b'0' + (u / 10 % 10) as u8;
            n += 1;
        }
        r[n] = b'0' + (u % 10) as u8;
        r[7] = n as u8 + 1;
        t[i] = r;
        i += 1;
    }
    t
};

/// Writes `e` and the exponent `e10` (−324 ≤ e10 ≤ 308) at `d[at..]` (8 bytes written);
/// returns the end of the text.
#[inline(always)]
fn put_exp(d: &mut [u8], at: usize, e10: i32) -> usize {
    let r = &EXPS[(e10 + 324) as usize];
    d[at..at + 8].copy_from_slice(r);
    at + usize::from(r[7])
}

/// `d[at..at + src.len()] = src` (`src.len() ≤ 32`) by fixed-size moves: overlapping pairs
/// of 16, 8, 4 or 2 bytes (a copy of variable length is a call to `memmove`). `d` needs room
/// for 16 bytes from `at`.
#[inline(always)]
fn copy_var(d: &mut [u8], at: usize, src: &[u8]) {
    let n = src.len();
    if n >= 16 {
        d[at..at + 16].copy_from_slice(&src[..16]);
        d[at + n - 16..at + n].copy_from_slice(&src[n - 16..]);
    } else if n >= 8 {
        d[at..at + 8].copy_from_slice(&src[..8]);
        d[at + n - 8..at + n].copy_from_slice(&src[n - 8..]);
    } else if n >= 4 {
        d[at..at + 4].copy_from_slice(&src[..4]);
        d[at + n - 4..at + n].copy_from_slice(&src[n - 4..]);
    } else if n >= 2 {
        d[at..at + 2].copy_from_slice(&src[..2]);
        d[at + n - 2..at + n].copy_from_slice(&src[n - 2..]);
    } else if n == 1 {
        d[at] = src[0];
    }
}

/// The position of the first `.` in the first 8 bytes of `s` (`s.len() ≥ 8`), if any: the
/// lowest byte of `s ^ "........"` that is zero (a borrow marks only bytes above a true
/// match).
#[inline(always)]
fn point_in_8(s: &[u8]) -> Option<usize> {
    let w = u64::from_le_bytes([s[0], s[1], s[2], s[3], s[4], s[5], s[6], s[7]]);
    let z = w ^ 0x2e2e_2e2e_2e2e_2e2e;
    let hit = z.wrapping_sub(0x0101_0101_0101_0101) & !z & 0x8080_8080_8080_8080;
    (hit != 0).then(|| (hit.trailing_zeros() / 8) as usize)
}

/// Writes the `{:e}` form of the value whose `zmij` text (of its magnitude) is `s`, with a
/// `-` first when `neg`, at the start of `o`; returns its length. Reads `s` only and writes
/// `o` only (no byte is read back from where it was just written, except the trailing zeros
/// of an integer).
#[inline(always)]
fn assemble(o: &mut [u8; EXP_ROOM], s: &[u8], neg: bool) -> usize {
    let l = s.len();
    o[0] = b'-';
    let n0 = usize::from(neg);
    let d = &mut o[n0..n0 + EXP_ROOM - 1];
    // zmij writes `d.ddde±x` outside 1e-5 ≤ |x| < 1e16 (the `e` 3 to 5 bytes before the
    // end), `iii.fff` or `0.000fff` inside
    let e_at = if s[l - 3] == b'e' {
        l - 3
    } else if l >= 4 && s[l - 4] == b'e' {
        l - 4
    } else if l >= 5 && s[l - 5] == b'e' {
        l - 5
    } else {
        0
    };
    let end = if e_at != 0 {
        // the form of core::fmt without the `+`
        copy_var(d, 0, s);
        if s[e_at + 1] == b'+' {
            d[e_at + 1] = s[e_at + 2];
            d[e_at + 2] = s[e_at + 3];
            if l - e_at == 5 {
                d[e_at + 3] = s[e_at + 4];
            }
            l - 1
        } else {
            l
        }
    } else if s[0] != b'0' {
        // `iii.fff` (`iii.0` for an integer), the point at `p` (1 ≤ p ≤ 16): the digits are
        // `iiifff` (zmij's fraction has no trailing zeros; an integer's digits may)
        let p = match (l >= 8).then(|| point_in_8(s)).flatten() {
            Some(p) => p,
            None => {
                let mut p = 1;
                while s[p] != b'.' {
                    p += 1;
                }
                p
            }
        };
        d[0] = s[0];
        d[1] = b'.';
        copy_var(d, 2, &s[1..p]);
        let end = if l == p + 2 && s[p + 1] == b'0' {
            let mut end = p + 1;
            while end > 2 && d[end - 1] == b'0' {
                end -= 1;
            }
            // a single digit has no point
            if end == 2 { 1 } else { end }
        } else {
            copy_var(d, p + 1, &s[p + 1..]);
            l
        };
        put_exp(d, end, p as i32 - 1)
    } else {
        // `0.000fff`: the first significant digit at `i` (2 ≤ i ≤ 6)
        let mut i = 2;
        while s[i] == b'0' {
            i += 1;
        }
        d[0] = s[i];
        d[1] = b'.';
        copy_var(d, 2, &s[i + 1..]);
        let end = if l - i > 1 { l - i + 1 } else { 1 };
        put_exp(d, end, 1 - i as i32)
    };
    n0 + end
}

/// Writes the finite, non-zero `x` in the form of `format!("{x:e}")` at the start of `o` and
/// returns its length (at most 24; the rest of `o` is scratch). The digits are `zmij`'s
/// shortest round-trip digits (several times faster than `core::fmt`, the same text: a test
/// compares the two), rearranged from its text by fixed-size moves; core::fmt decides the
/// values whose exact decimal may be a tie (see [`may_tie`]).
#[inline]
pub fn write_exp(o: &mut [u8; EXP_ROOM], x: f64) -> usize {
    if may_tie(x) {
        return write_core(o, x);
    }
    let mut buf = zmij::Buffer::new();
    assemble(
        o,
        buf.format_finite(x.abs()).as_bytes(),
        x.is_sign_negative(),
    )
}

/// Writes the cells of `row` separated by commas (an empty cell for `None`, `0e0` for ±0,
/// else the text of [`write_exp`]) at the start of `out`; returns the length. `R`, the room,
/// must be at least `N · (EXP_ROOM + 1)` (checked when compiled). The `zmij` digits of all
/// cells come first and are rearranged after, when their stores are long done (reading a
/// text just written by narrower stores waits for them).
#[inline]
pub fn write_cells<const N: usize, const R: usize>(
    out: &mut [u8; R],
    row: &[Option<f64>; N],
) -> usize {
    const { assert!(R >= N * (EXP_ROOM + 1)) };
    let mut bufs: [zmij::Buffer; N] = std::array::from_fn(|_| zmij::Buffer::new());
    let mut j = 0;
    let texts: [Option<&[u8]>; N] = bufs.each_mut().map(|b| {
        let x = row[j];
        j += 1;
        match x {
            Some(x) if x != 0.0 && !may_tie(x) => Some(b.format_finite(x.abs()).as_bytes()),
            _ => None,
        }
    });
    let mut n = 0;
    for (j, (x, text)) in row.iter().zip(texts).enumerate() {
        if j > 0 {
            out[n] = b',';
            n += 1;
        }
        let Some(x) = *x else { continue };
        // n ≤ j · (EXP_ROOM + 1) + 1 here, so the room is always there (R, checked above)
        let Some(room) = out[n..].first_chunk_mut::<EXP_ROOM>() else {
            break;
        };
        n += match text {
            Some(s) => assemble(room, s, x.is_sign_negative()),
            None if x == 0.0 => {
                room[..3].copy_from_slice(b"0e0");
                3
            }
            None => write_core(room, x),
        };
    }
    n
}

/// `{x:e}` by core::fmt into `o`; its length.
#[cold]
fn write_core(o: &mut [u8; EXP_ROOM], x: f64) -> usize {
    use std::io::Write;
    let mut w: &mut [u8] = &mut o[..];
    // at most 24 bytes: the write cannot fail
    let _ = write!(w, "{x:e}");
    EXP_ROOM - w.len()
}

/// Whether the exact decimal value of `x` has at most 18 significant digits, or `x` is an
/// integer beyond 2^53 — the only values whose shortest round-trip digits can be a tie
/// between two candidates (an exact value of n + 1 digits ending in 5).
fn may_tie(x: f64) -> bool {
    let bits = x.to_bits();
    let biased = ((bits >> 52) & 0x7ff) as i32;
    let frac = bits & ((1u64 << 52) - 1);
    let (mut m, mut e) = if biased == 0 {
        (frac, -1074)
    } else {
        (frac | (1u64 << 52), biased - 1075)
    };
    if m == 0 {
        return false;
    }
    let tz = m.trailing_zeros();
    m >>= tz;
    e += tz as i32;
    if e >= 0 {
        // below 2^53 the rounding interval of an integer holds no other integer
        return x.abs() >= 9e15;
    }
    // x = m·5^(−e)·10^e: its significant digits are those of m·5^(−e)
    let j = e.unsigned_abs();
    j <= 27 && u128::from(m) * 5u128.pow(j) < 1_000_000_000_000_000_000u128
}

#[cfg(test)]
mod exp_form {
    use super::*;

    fn fast(x: f64) -> String {
        let mut b = Vec::new();
        push_exp(&mut b, x);
        String::from_utf8(b).expect("ASCII")
    }

    #[test]
    fn same_text_as_core_fmt() {
        let fixed = [
            1.0,
            -1.0,
            0.1,
            1e-2,
            1234.5,
            1e16,
            1e15,
            123456789012345680.0,
            5e-324,
            f64::MAX,
            f64::MIN_POSITIVE,
            2.4988863701908494e-3,
            1e21,
            1e22,
            0.000123,
            9.5e-7,
        ];
        for x in fixed {
            assert_eq!(fast(x), format!("{x:e}"), "{x:?}");
        }
        // around the switch to core::fmt, where halfway cases begin
        let mut x = 1e13f64;
        while x < 1e17 {
            for k in 0..2000u64 {
                let y = f64::from_bits(x.to_bits() + k * 7919);
                assert_eq!(fast(y), format!("{y:e}"), "{y:?}");
            }
            x *= 1.37;
        }
        // values of few significant bits (exact decimals of few digits: the halfway cases)
        for odd in (1..4000u64).step_by(2) {
            for k in -90..90 {
                let y = odd as f64 * 2f64.powi(k);
                assert_eq!(fast(y), format!("{y:e}"), "{y:?}");
            }
        }
        // every binade and random mantissas (seeded)
        let mut state = 0x9E37_79B9_7F4A_7C15u64;
        for _ in 0..200_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let x = f64::from_bits(state);
            // and the same with the low mantissa bits cleared
            let y = f64::from_bits(state & !((1u64 << (state % 52)) - 1));
            for v in [x, y] {
                if v.is_finite() && v != 0.0 {
                    assert_eq!(fast(v), format!("{v:e}"), "{v:?}");
                }
            }
        }
    }
}

#[cfg(test)]
mod cells {
    use super::*;

    /// The line `write_cells` writes for `row`, as text.
    fn line(row: &[Option<f64>; 5]) -> String {
        let mut o = [0u8; 5 * (EXP_ROOM + 1)];
        let n = write_cells(&mut o, row);
        String::from_utf8(o[..n].to_vec()).expect("ASCII")
    }

    #[test]
    fn a_row_is_its_cells_by_core_fmt_joined() {
        let cell = |x: &Option<f64>| match x {
            None => String::new(),
            Some(x) if *x == 0.0 => "0e0".into(),
            Some(x) => format!("{x:e}"),
        };
        // random bits, values of few significant bits (the halfway cases), zeros and gaps
        // (seeded), five to a row so that every kind meets every position
        let mut state = 0x2545_F491_4F6C_DD1Du64;
        let mut pool = Vec::new();
        for _ in 0..200_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let v = match state % 8 {
                0 => None,
                1 => Some(if state & 8 == 0 { 0.0 } else { -0.0 }),
                2 => Some(((state >> 20) % 4000) as f64 * 2f64.powi((state % 180) as i32 - 90)),
                _ => Some(f64::from_bits(state)),
            };
            if v.is_none_or(f64::is_finite) {
                pool.push(v);
            }
        }
        for row in pool.chunks_exact(5) {
            let row: [Option<f64>; 5] = [row[0], row[1], row[2], row[3], row[4]];
            let want = row.iter().map(cell).collect::<Vec<_>>().join(",");
            assert_eq!(line(&row), want, "{row:?}");
        }
    }
}

#[cfg(test)]
mod rounding {
    use super::*;

    #[test]
    fn fewer_digits_round_the_printed_value() {
        let x = 1.7282896692976218e-4;
        assert_eq!(fmt_f64_digits(x, 15), "1.7282896692976218e-4");
        assert_eq!(fmt_f64_digits(x, 3), "1.73e-4");
        assert_eq!(fmt_f64_digits(-x, 1), "-2e-4");
        assert_eq!(fmt_f64_digits(0.0, 3), "0e0");
        assert_eq!(fmt_f64_digits(-0.0, 3), "0e0");
        let (r, e) = round_with_bound(x, 1e-19, 3);
        assert_eq!(r, 1.73e-4);
        assert!(e >= (x - r).abs() + 1e-19);
    }

    #[test]
    fn rug_values_print_with_an_exponent_in_every_decade() {
        let f = |x: f64| Float::with_val(80, x);
        assert_eq!(fmt_mp(&f(1.25), 5), "1.2500e0");
        assert_eq!(fmt_mp(&f(-2.0), 3), "-2.00e0");
        assert_eq!(fmt_mp(&f(12.5), 3), "1.25e1");
        assert_eq!(fmt_mp(&f(0.125), 3), "1.25e-1");
        assert_eq!(fmt_mp(&f(0.0), 20), "0e0");
        assert_eq!(fmt_mp(&f(-0.0), 20), "0e0");
    }
}

/// An f64 value as printed for `--digits D`: the shortest round-trip form at the default
/// (15) and above, rounded to `D` significant digits below (correctly rounded from the
/// binary value; `0e0` for zero).
pub fn fmt_f64_digits(x: f64, digits: u32) -> String {
    if digits >= 15 || !x.is_finite() || x == 0.0 {
        return fmt_f64(x);
    }
    format!("{:.*e}", digits.saturating_sub(1) as usize, x)
}

/// `x` rounded to `digits` significant digits as printed by [`fmt_f64_digits`], and the
/// error bound `e` of `x` grown by that rounding (rounded up).
pub fn round_with_bound(x: f64, e: f64, digits: u32) -> (f64, f64) {
    if digits >= 15 || !x.is_finite() {
        return (x, e);
    }
    let r: f64 = fmt_f64_digits(x, digits).parse().unwrap_or(x);
    (r, (e + (x - r).abs()) * (1.0 + 4.0 * f64::EPSILON))
}

/// A decimal string for a rug Float with `digits` significant digits, always with an
/// exponent (`1.25e0`, `0e0`: the style of the f64 columns) (`NaN`/`inf` for a non-finite
/// value, refused by [`Table::check`]).
pub fn fmt_mp(x: &Float, digits: u32) -> String {
    if x.is_zero() {
        return "0e0".into();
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
    // 0.d1d2d3… × 10^exp, printed as d1.d2d3…e(exp − 1)
    let (neg, ds, exp) = x.to_sign_string_exp(10, Some(digits.max(1) as usize));
    let exp = exp.unwrap_or(0) - 1;
    let mut s = String::with_capacity(ds.len() + 8);
    if neg {
        s.push('-');
    }
    let (first, rest) = ds.split_at(1);
    s.push_str(first);
    if !rest.is_empty() {
        s.push('.');
        s.push_str(rest);
    }
    s.push('e');
    s.push_str(&exp.to_string());
    s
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

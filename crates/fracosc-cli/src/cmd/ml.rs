//! `fracosc ml`: the Mittag-Leffler function E_{α,β}(z), its derivatives in z and the
//! three-parameter (Prabhakar) function E^γ_{α,β}(z), in f64 (digits ≤ 15) or arbitrary
//! precision.

use crate::common::{self, Format, Num, Table, check_digits, fmt_f64, fmt_mp};
use crate::error::{CliError, CliResult};
use clap::Args;
use fracosc::special;
use fracosc_expr::{Expr, Syntax};
use num_complex::Complex64;
use rug::{Complex, Float};
use serde_json::json;

/// Flags of `fracosc ml`.
#[derive(Debug, Clone, Args)]
pub struct MlArgs {
    /// α > 0.
    #[arg(long, value_name = "A", allow_hyphen_values = true)]
    alpha: String,
    /// Real β.
    #[arg(long, value_name = "B", allow_hyphen_values = true)]
    beta: String,
    /// γ > 0: the three-parameter (Prabhakar) function.
    #[arg(long, value_name = "G", allow_hyphen_values = true)]
    gamma: Option<String>,
    /// Order J of the derivative in z.
    #[arg(long, value_name = "J", default_value_t = 0)]
    deriv: u32,
    /// Correct significant digits wanted; above 15 the rug path is used.
    #[arg(long, value_name = "D", default_value_t = 15)]
    digits: u32,
    /// Points Z1,Z2,... (complex as `a+bi`, `a-bi`, `bi`).
    #[arg(
        long,
        value_name = "Z1,Z2,...",
        allow_hyphen_values = true,
        required = true
    )]
    z: String,
}

/// Largest derivative order accepted.
pub const MAX_DERIV: u32 = 50;

/// Runs the command and returns its output.
pub fn run(a: &MlArgs, format: Format) -> CliResult<String> {
    let digits = check_digits(a.digits)?;
    let alpha = Num::new("--alpha", &a.alpha)?;
    let beta = Num::new("--beta", &a.beta)?;
    if alpha.f <= 0.0 {
        return Err(CliError::flag("--alpha", &a.alpha, "alpha must be > 0"));
    }
    let gamma = match &a.gamma {
        Some(g) => {
            let v = Num::new("--gamma", g)?;
            if v.f <= 0.0 {
                return Err(CliError::flag("--gamma", g, "gamma must be > 0"));
            }
            Some(v)
        }
        None => None,
    };
    if a.deriv > MAX_DERIV {
        return Err(CliError::flag(
            "--deriv",
            &a.deriv.to_string(),
            format!("the derivative order must lie in 0..={MAX_DERIV}"),
        ));
    }
    let zs: Vec<(String, Expr)> =
        a.z.split(',')
            .map(|s| {
                fracosc_expr::parse(s, Syntax::COMPLEX)
                    .map(|z| (s.trim().to_string(), z))
                    .map_err(|why| CliError::flag("--z", s.trim(), why))
            })
            .collect::<CliResult<_>>()?;

    let mut z_out = Vec::new();
    let mut v_out = Vec::new();
    if digits <= 15 {
        for (src, z) in &zs {
            let zc: Complex64 = z
                .value_complex()
                .map_err(|why| CliError::flag("--z", src, why))?;
            let (re, im) = (zc.re, zc.im);
            let v = match &gamma {
                None => special::ml_deriv(alpha.f, beta.f, a.deriv, zc),
                Some(g) => special::prabhakar_deriv(alpha.f, beta.f, g.f, a.deriv, zc),
            };
            let v = match v {
                // parameters beyond the f64 algorithms' domain: the verified rug path at 17
                // digits, rounded once to f64
                Err(e @ special::Error::OutOfDomain { .. }) => {
                    // the rug path cannot reach it either: the domain error stands
                    mp_as_f64(alpha.f, beta.f, gamma.as_ref().map(|g| g.f), a.deriv, zc)
                        .map_err(|_| map_err(e))??
                }
                other => other.map_err(map_err)?,
            };
            z_out.push((fmt_f64(re), fmt_f64(im)));
            v_out.push((fmt_f64(v.re), fmt_f64(v.im)));
        }
    } else {
        let prec = common::flag_precision(digits);
        let al = alpha.mp(prec)?;
        let be = beta.mp(prec)?;
        let ga = gamma.as_ref().map(|g| g.mp(prec)).transpose()?;
        for (src, z) in &zs {
            let zc: Complex = z
                .value_complex_mp(prec)
                .map_err(|why| CliError::flag("--z", src, why))?;
            let (re, im) = (zc.real().clone(), zc.imag().clone());
            let v =
                special::mp::ml(&al, &be, ga.as_ref(), a.deriv, &zc, digits).map_err(map_err)?;
            z_out.push((fmt_mp(&re, digits), fmt_mp(&im, digits)));
            let (vr, vi): (Float, Float) = v.value.into_real_imag();
            v_out.push((fmt_mp(&vr, digits), fmt_mp(&vi, digits)));
        }
    }

    let table = Table {
        header: ["z_re", "z_im", "re", "im"].map(String::from).to_vec(),
        rows: z_out
            .iter()
            .zip(&v_out)
            .map(|(z, v)| vec![z.0.clone(), z.1.clone(), v.0.clone(), v.1.clone()])
            .collect(),
    };
    let cplx = |v: &[(String, String)]| -> Vec<serde_json::Value> {
        v.iter().map(|(r, i)| json!({"re": r, "im": i})).collect()
    };
    let js = json!({
        "alpha": alpha.f,
        "beta": beta.f,
        "gamma": gamma.as_ref().map(|g| g.f),
        "deriv": a.deriv,
        "digits": digits,
        "z": cplx(&z_out),
        "values": cplx(&v_out),
    });
    common::render(format, &table, &js)
}

/// E^{(j)} (or the Prabhakar function) at f64 inputs, taken as exact binary numbers, through
/// the arbitrary-precision path at 17 verified digits and rounded once to f64. The outer
/// error is the rug path's; the inner one says the verified value is outside the f64 range.
fn mp_as_f64(
    alpha: f64,
    beta: f64,
    gamma: Option<f64>,
    j: u32,
    z: Complex64,
) -> Result<CliResult<Complex64>, special::Error> {
    const DIGITS: u32 = 17;
    let prec = common::flag_precision(DIGITS);
    let f = |x: f64| Float::with_val(prec, x);
    let zc = Complex::with_val(prec, (z.re, z.im));
    let v = special::mp::ml(&f(alpha), &f(beta), gamma.map(f).as_ref(), j, &zc, DIGITS)?;
    let out = Complex64::new(v.value.real().to_f64(), v.value.imag().to_f64());
    if !(out.re.is_finite() && out.im.is_finite()) {
        return Ok(Err(CliError::Compute(format!(
            "the value at z = {}{:+}i is outside the f64 range; --digits 16 or more prints it",
            fmt_f64(z.re),
            z.im
        ))));
    }
    Ok(Ok(out))
}

fn map_err(e: special::Error) -> CliError {
    use special::Error as E;
    match e {
        E::AlphaOutOfRange(_)
        | E::GammaOutOfRange(_)
        | E::NotFinite { .. }
        | E::DigitsOutOfRange { .. }
        | E::PrecisionOutOfRange { .. }
        | E::OutOfDomain { .. } => CliError::BadInput(e.to_string()),
        other => CliError::Compute(other.to_string()),
    }
}

//! `fracosc mdof`: responses, modes, the matrix Green's function and the stationary
//! covariance under white noise of `M ÿ + C D^α y + K y = F(t)` read from a JSON model file.

use crate::common::{
    self, Format, Table, TimeArgs, check_digits, flag_precision, fmt_f64, fmt_mp, num_f64, num_mp,
};
use crate::error::{CliError, CliResult};
use clap::{Args, ValueEnum};
use fracosc::mdof::{self, MatrixGreen, MatrixKernel, MdofMethod, Model, Modes};
use fracosc::response::{ForceKind, Parallelism, Samples};
use serde_json::json;
use std::path::{Path, PathBuf};

/// Route of the solution.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MethodArg {
    /// Modal for proportional damping, matrix otherwise.
    Auto,
    /// Uncoupled modes (proportional damping only).
    Modal,
    /// The matrix Green's function (any damping).
    Matrix,
}

/// Flags of `fracosc mdof` (the time points are optional here: `--modes` takes none).
#[derive(Debug, Clone, Args)]
#[command(mut_group("times", |g| g.required(false)))]
pub struct MdofArgs {
    /// The model file (JSON; see docs/cli.md).
    #[arg(long, value_name = "FILE")]
    model: PathBuf,
    /// Print the undamped modes, modal damping and the modal zeros instead of a response.
    #[arg(long, conflicts_with_all = ["green", "method", "covariance"])]
    modes: bool,
    /// Print the stationary covariance matrices of y and ydot under white noise (`--psd`)
    /// instead of a response (matrix Green's function; no times).
    #[arg(long, conflicts_with_all = ["green", "method"], requires = "psd")]
    covariance: bool,
    /// With --covariance: the force's two-sided PSD, `white,S0` (independent white noises of
    /// PSD S0 on the degrees of freedom of --dof).
    #[arg(long, value_name = "SPEC", requires = "covariance")]
    psd: Option<String>,
    /// With --covariance: the forced degrees of freedom, counting from 1 (default: all).
    #[arg(
        long,
        value_name = "LIST",
        requires = "covariance",
        value_delimiter = ','
    )]
    dof: Option<Vec<String>>,
    /// Print the matrix Green's function G(t) (row-major) instead of a response.
    #[arg(long)]
    green: bool,
    /// Route: auto (modal when the damping is proportional), modal or matrix.
    #[arg(long, value_enum)]
    method: Option<MethodArg>,
    /// Correct significant digits wanted; above 15 the arbitrary-precision matrix route is
    /// used (at most 10 degrees of freedom, 60 digits; responses and --green only).
    #[arg(long, value_name = "D", default_value_t = 15)]
    digits: u32,
    #[command(flatten)]
    times: TimeArgs,
}

/// Largest model file read, in bytes.
const MAX_MODEL_BYTES: u64 = 64 << 20;

/// Maps a library error to the CLI's exit-code classes.
fn map_err(e: mdof::Error) -> CliError {
    if e.is_bad_input() {
        CliError::BadInput(e.to_string())
    } else {
        CliError::Compute(e.to_string())
    }
}

fn read_model(path: &Path) -> CliResult<(Model, String)> {
    use std::io::Read;
    let shown = path.display().to_string();
    let bad = |why: String| CliError::BadInput(format!("--model {shown}: {why}"));
    let file = std::fs::File::open(path).map_err(|e| bad(format!("cannot read the file: {e}")))?;
    let mut bytes = Vec::new();
    file.take(MAX_MODEL_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| bad(format!("cannot read the file: {e}")))?;
    if bytes.len() as u64 > MAX_MODEL_BYTES {
        return Err(bad("the file is larger than 64 MiB".into()));
    }
    let text = String::from_utf8(bytes).map_err(|_| bad("the file is not UTF-8 text".into()))?;
    let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
    let load = |file: &str| -> Result<Samples, String> {
        let p = Path::new(file);
        let p = if p.is_absolute() {
            p.to_path_buf()
        } else {
            dir.join(p)
        };
        let f = super::response::read_csv(&p).map_err(|e| {
            let m = e.to_string();
            let prefix = format!("--force-csv {}: ", p.display());
            m.strip_prefix(&prefix).map(str::to_string).unwrap_or(m)
        })?;
        match f.kind() {
            ForceKind::Sampled(s) => Ok(s.clone()),
            _ => Err("not sampled data".into()),
        }
    };
    let model = Model::from_json(&text, &load).map_err(|e| bad(e.to_string()))?;
    Ok((model, text))
}

/// Runs the command and returns its output.
pub fn run(a: &MdofArgs, format: Format) -> CliResult<String> {
    let digits = check_digits(a.digits)?;
    if digits > 15 {
        let f64_only = |flag: &str, value: &str| {
            Err(CliError::flag(
                flag,
                value,
                format!(
                    "is computed in f64 (at most --digits 15); --digits {digits} takes the response or --green on the matrix route"
                ),
            ))
        };
        if a.modes {
            return f64_only("--modes", "true");
        }
        if a.covariance {
            return f64_only("--covariance", "true");
        }
        if a.method == Some(MethodArg::Modal) {
            return f64_only("--method", "modal");
        }
    }
    let (model, text) = read_model(&a.model)?;
    if a.modes {
        if given(&a.times) {
            return Err(CliError::BadInput(
                "--modes prints the modes; it takes no --t, --t-range or --t-file".into(),
            ));
        }
        return modes(&model, format);
    }
    if a.covariance {
        if given(&a.times) {
            return Err(CliError::BadInput(
                "--covariance prints the stationary covariance; it takes no --t, --t-range or --t-file"
                    .into(),
            ));
        }
        return covariance(
            &model,
            a.psd.as_deref().unwrap_or(""),
            a.dof.as_deref(),
            format,
        );
    }
    if !given(&a.times) {
        return Err(CliError::BadInput(
            "one of --t, --t-range or --t-file is required (or --modes for the modes, --covariance for the covariance)".into(),
        ));
    }
    let times = a.times.read_for(digits)?;
    if digits > 15 {
        return mp_run(&model, &text, a.green, digits, &times, format);
    }
    if a.green {
        if a.method.is_some_and(|m| m != MethodArg::Matrix) {
            return Err(CliError::BadInput(
                "--green computes the matrix Green's function; --method must be matrix or absent"
                    .into(),
            ));
        }
        return green(&model, &times.f, format);
    }
    let method = match a.method.unwrap_or(MethodArg::Auto) {
        MethodArg::Auto => MdofMethod::Auto,
        MethodArg::Modal => MdofMethod::Modal,
        MethodArg::Matrix => MdofMethod::Matrix,
    };
    let r = mdof::solve(&model, method, &times.f, Parallelism::Rayon).map_err(map_err)?;
    let n = model.system().n();
    let mut header = vec!["t".to_string()];
    header.extend((1..=n).map(|i| format!("y{i}")));
    header.extend((1..=n).map(|i| format!("ydot{i}")));
    let rows = (0..times.f.len())
        .map(|k| {
            let mut row = vec![fmt_f64(times.f[k])];
            row.extend((0..n).map(|i| fmt_f64(r.y[i][k])));
            row.extend((0..n).map(|i| fmt_f64(r.ydot[i][k])));
            row
        })
        .collect();
    let table = Table { header, rows };
    let js = json!({
        "t": times.f,
        "y": r.y,
        "ydot": r.ydot,
        "y_error": r.y_error,
        "ydot_error": r.ydot_error,
        "method": r.method.name(),
    });
    common::render(format, &table, &js)
}

fn modes(model: &Model, format: Format) -> CliResult<String> {
    let sys = model.system();
    let m = Modes::new(sys).map_err(map_err)?;
    let zeros = m.zeros(sys.alpha()).map_err(map_err)?;
    let n = sys.n();
    let shapes: Vec<Vec<f64>> = (0..n).map(|i| m.shape(i)).collect();
    let mut header = vec![
        "mode".to_string(),
        "omega".into(),
        "modal_c".into(),
        "zero_re".into(),
        "zero_im".into(),
    ];
    header.extend((1..=n).map(|i| format!("phi{i}")));
    let c = m.modal_c();
    let mut rows = Vec::new();
    for i in 0..n {
        let z = zeros[i].first().copied();
        let mut row = vec![
            (i + 1).to_string(),
            fmt_f64(m.omega()[i]),
            fmt_f64(c[i]),
            z.map_or_else(|| "0".into(), |z| fmt_f64(z.re)),
            z.map_or_else(|| "0".into(), |z| fmt_f64(z.im)),
        ];
        row.extend(shapes[i].iter().map(|v| fmt_f64(*v)));
        rows.push(row);
    }
    let table = Table { header, rows };
    let js = json!({
        "omega": m.omega(),
        "shapes": shapes,
        "modal_c": c,
        "proportional": m.proportional(),
        "coupling": m.coupling(),
        "zeros": zeros
            .iter()
            .map(|zs| zs.iter().map(|z| json!({"re": z.re, "im": z.im})).collect::<Vec<_>>())
            .collect::<Vec<_>>(),
    });
    common::render(format, &table, &js)
}

fn green(model: &Model, t: &[f64], format: Format) -> CliResult<String> {
    let sys = model.system();
    let n = sys.n();
    let g = MatrixGreen::new(sys, t).map_err(map_err)?;
    let values: Vec<Vec<f64>> = t
        .iter()
        .map(|&ti| {
            g.eval(ti, MatrixKernel::G)
                .map(|m| m.into_iter().flatten().collect())
        })
        .collect::<Result<_, _>>()
        .map_err(map_err)?;
    let header = green_header(n);
    let rows = t
        .iter()
        .zip(&values)
        .map(|(ti, v)| {
            let mut row = vec![fmt_f64(*ti)];
            row.extend(v.iter().map(|x| fmt_f64(*x)));
            row
        })
        .collect();
    let table = Table { header, rows };
    let js = json!({
        "t": t,
        "g": values,
        "zeros": g.zeros().iter().map(|z| json!({"re": z.re, "im": z.im})).collect::<Vec<_>>(),
        "zero_count": g.zero_count(),
    });
    common::render(format, &table, &js)
}

/// `--psd white,S0` and `--dof LIST` as the PSD matrix `S0` on the diagonal entries of the
/// listed degrees of freedom.
fn psd_matrix(spec: &str, dof: Option<&[String]>, n: usize) -> CliResult<Vec<Vec<f64>>> {
    let (kind, rest) = spec.split_once(',').unwrap_or((spec, ""));
    if kind.trim() != "white" || rest.is_empty() || rest.contains(',') {
        return Err(CliError::flag(
            "--psd",
            spec,
            "mdof --covariance takes white,S0 (white noise of two-sided PSD S0)",
        ));
    }
    let s0 = num_f64("--psd", rest.trim())?;
    if !(s0.is_finite() && s0 > 0.0) {
        return Err(CliError::flag("--psd", spec, "S0 must be finite and > 0"));
    }
    let list: Vec<usize> = match dof {
        None => (0..n).collect(),
        Some(items) => {
            let mut out = Vec::new();
            for it in items {
                let shown = items.join(",");
                let i: usize = it.trim().parse().map_err(|_| {
                    CliError::flag(
                        "--dof",
                        &shown,
                        format!("'{it}' is not a degree of freedom number"),
                    )
                })?;
                if i == 0 || i > n {
                    return Err(CliError::flag(
                        "--dof",
                        &shown,
                        format!("degree of freedom {i} does not exist: the model has 1..{n}"),
                    ));
                }
                if out.contains(&(i - 1)) {
                    return Err(CliError::flag(
                        "--dof",
                        &shown,
                        format!("degree of freedom {i} is listed twice"),
                    ));
                }
                out.push(i - 1);
            }
            out
        }
    };
    let mut s = vec![vec![0.0; n]; n];
    for i in list {
        s[i][i] = s0;
    }
    Ok(s)
}

fn covariance(
    model: &Model,
    spec: &str,
    dof: Option<&[String]>,
    format: Format,
) -> CliResult<String> {
    let sys = model.system();
    let n = sys.n();
    let s = psd_matrix(spec, dof, n)?;
    let r = mdof::stationary_covariance(sys, &s).map_err(map_err)?;
    let header = [
        "i",
        "j",
        "cov_y",
        "cov_ydot",
        "cov_y_error",
        "cov_ydot_error",
    ]
    .map(String::from)
    .to_vec();
    let mut rows = Vec::new();
    for i in 0..n {
        for j in 0..n {
            rows.push(vec![
                (i + 1).to_string(),
                (j + 1).to_string(),
                fmt_f64(r.y[i][j]),
                fmt_f64(r.ydot[i][j]),
                fmt_f64(r.y_error[i][j]),
                fmt_f64(r.ydot_error[i][j]),
            ]);
        }
    }
    let table = Table { header, rows };
    let js = json!({
        "cov_y": r.y,
        "cov_ydot": r.ydot,
        "cov_y_error": r.y_error,
        "cov_ydot_error": r.ydot_error,
        "psd": s,
    });
    common::render(format, &table, &js)
}

/// Whether any time flag was given.
fn given(t: &TimeArgs) -> bool {
    t.t.is_some() || t.t_range.is_some() || t.t_file.is_some()
}

/// Maps an error of the arbitrary-precision route (a refusal names `--digits`).
fn map_mp(e: mdof::Error) -> CliError {
    use mdof::Error as E;
    match e {
        E::TooManyDofMp { .. }
        | E::Digits { .. }
        | E::TooExpensive { .. }
        | E::NotSupportedMp { .. } => CliError::BadInput(format!("--digits: {e}")),
        other => map_err(other),
    }
}

/// A number of the model file at `prec` bits: a JSON number as its shortest decimal, a
/// string in the number grammar.
fn exact(what: &str, v: &serde_json::Value, prec: u32) -> CliResult<rug::Float> {
    let src = match v {
        serde_json::Value::String(s) => s.clone(),
        serde_json::Value::Number(x) => x.to_string(),
        other => {
            return Err(CliError::BadInput(format!(
                "--model: {what} = {other} is not a number"
            )));
        }
    };
    num_mp(&format!("--model ({what})"), &src, prec)
}

/// The model's numbers read exactly (as written) at `prec` bits.
struct ExactModel {
    sys: mdof::mp::SystemMp,
    y0: Vec<rug::Float>,
    y1: Vec<rug::Float>,
    forces: Vec<mdof::mp::ForceMp>,
}

fn exact_model(model: &Model, text: &str, prec: u32, digits: u32) -> CliResult<ExactModel> {
    use fracosc::response::HarmonicKind;
    let v: serde_json::Value =
        serde_json::from_str(text).map_err(|e| CliError::BadInput(format!("--model: {e}")))?;
    let n = model.system().n();
    let mat = |key: &str| -> CliResult<Vec<Vec<rug::Float>>> {
        (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| exact(&format!("{key}[{}][{}]", i + 1, j + 1), &v[key][i][j], prec))
                    .collect()
            })
            .collect()
    };
    let vector = |key: &str| -> CliResult<Vec<rug::Float>> {
        (0..n)
            .map(|i| match v.get(key) {
                None | Some(serde_json::Value::Null) => Ok(rug::Float::new(53)),
                Some(x) => exact(&format!("{key}[{}]", i + 1), &x[i], prec),
            })
            .collect()
    };
    let alpha = exact("alpha", &v["alpha"], prec)?;
    let sys =
        mdof::mp::SystemMp::new(&alpha, &mat("M")?, &mat("C")?, &mat("K")?).map_err(map_err)?;
    let mut forces = Vec::new();
    for (dof, f) in model.forces().iter().enumerate() {
        let entry = &v["force"][dof];
        match f.kind() {
            ForceKind::None => {}
            ForceKind::Harmonic { kind, .. } => {
                let h = &entry["harmonic"];
                forces.push(mdof::mp::ForceMp::Harmonic {
                    dof,
                    sin: kind == HarmonicKind::Sin,
                    omega: exact("harmonic omega", &h[1], prec)?,
                    amplitude: exact("harmonic amplitude", &h[2], prec)?,
                });
            }
            ForceKind::Exp { .. } => {
                let e = &entry["exp"];
                forces.push(mdof::mp::ForceMp::Exp {
                    dof,
                    h: exact("exp H", &e[0], prec)?,
                    v: exact("exp V", &e[1], prec)?,
                    theta: exact("exp THETA", &e[2], prec)?,
                });
            }
            _ => {
                return Err(CliError::flag(
                    "--digits",
                    &digits.to_string(),
                    format!(
                        "the force of degree of freedom {} is a formula or sampled data; above 15 digits mdof takes harmonic and exp forces only (or --digits 15)",
                        dof + 1
                    ),
                ));
            }
        }
    }
    Ok(ExactModel {
        sys,
        y0: vector("y0")?,
        y1: vector("y1")?,
        forces,
    })
}

/// `--digits` above 15: the arbitrary-precision matrix route (`fracosc_mdof::mp`).
fn mp_run(
    model: &Model,
    text: &str,
    green: bool,
    digits: u32,
    times: &common::Times,
    format: Format,
) -> CliResult<String> {
    let n = model.system().n();
    if n > mdof::mp::MAX_MP_DOF {
        return Err(map_mp(mdof::Error::TooManyDofMp {
            n,
            max: mdof::mp::MAX_MP_DOF,
        }));
    }
    if digits > mdof::mp::MAX_MP_DIGITS {
        return Err(map_mp(mdof::Error::Digits {
            digits,
            max: mdof::mp::MAX_MP_DIGITS,
        }));
    }
    let prec = flag_precision(digits);
    let em = exact_model(model, text, prec, digits)?;
    let t = times.mp_range(0..times.len(), prec)?;
    if green {
        let g = mdof::mp::kernels(&em.sys, &t, &[MatrixKernel::G], digits).map_err(map_mp)?;
        let values: Vec<Vec<String>> = g.values[0]
            .iter()
            .map(|m| m.iter().map(|x| fmt_mp(x, digits)).collect())
            .collect();
        let header = green_header(n);
        let rows = times
            .f
            .iter()
            .zip(&values)
            .map(|(ti, v)| {
                let mut row = vec![fmt_f64(*ti)];
                row.extend(v.iter().cloned());
                row
            })
            .collect();
        let table = Table { header, rows };
        let js = json!({
            "t": times.f,
            "g": values,
            "zeros": g.zeros.iter().map(|z| json!({"re": z.real().to_f64(), "im": z.imag().to_f64()})).collect::<Vec<_>>(),
            "zero_count": g.zero_count,
        });
        return common::render(format, &table, &js);
    }
    let r = mdof::mp::response(
        &em.sys,
        &em.y0,
        &em.y1,
        model.derivative(),
        &em.forces,
        &t,
        digits,
    )
    .map_err(map_mp)?;
    let m = times.len();
    let fmt = |v: &[Vec<rug::Float>]| -> Vec<Vec<String>> {
        v.iter()
            .map(|row| row.iter().map(|x| fmt_mp(x, digits)).collect())
            .collect()
    };
    let (y, yd) = (fmt(&r.y), fmt(&r.ydot));
    // the contract: 10^-D of the largest entry at each time
    let bound = |v: &[Vec<rug::Float>]| -> Vec<Vec<f64>> {
        let scale: Vec<f64> = (0..m)
            .map(|k| v.iter().fold(0.0f64, |s, row| s.max(row[k].to_f64().abs())))
            .collect();
        let e = 10f64.powf(-f64::from(digits));
        v.iter()
            .map(|_| scale.iter().map(|s| e * s).collect())
            .collect()
    };
    let mut header = vec!["t".to_string()];
    header.extend((1..=n).map(|i| format!("y{i}")));
    header.extend((1..=n).map(|i| format!("ydot{i}")));
    let rows = (0..m)
        .map(|k| {
            let mut row = vec![fmt_f64(times.f[k])];
            row.extend((0..n).map(|i| y[i][k].clone()));
            row.extend((0..n).map(|i| yd[i][k].clone()));
            row
        })
        .collect();
    let table = Table { header, rows };
    let js = json!({
        "t": times.f,
        "y": y,
        "ydot": yd,
        "y_error": bound(&r.y),
        "ydot_error": bound(&r.ydot),
        "method": "matrix",
    });
    common::render(format, &table, &js)
}

/// The columns of `G(t)`: `t, g11..gNN`; from 10 degrees of freedom on the indices are
/// separated (`g1_10`).
fn green_header(n: usize) -> Vec<String> {
    let mut header = vec!["t".to_string()];
    for i in 1..=n {
        for j in 1..=n {
            header.push(if n < 10 {
                format!("g{i}{j}")
            } else {
                format!("g{i}_{j}")
            });
        }
    }
    header
}

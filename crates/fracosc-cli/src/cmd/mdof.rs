//! `fracosc mdof`: responses, modes, the matrix Green's function and the stationary
//! covariance under white noise of `M ÿ + C D^α y + K y = F(t)` read from a JSON model file.

use crate::common::{self, Format, Table, TimeArgs, check_digits, fmt_f64, num_f64};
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
    /// Correct significant digits wanted (at most 15: this command computes in f64).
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

fn read_model(path: &Path) -> CliResult<Model> {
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
    Model::from_json(&text, &load).map_err(|e| bad(e.to_string()))
}

/// Runs the command and returns its output.
pub fn run(a: &MdofArgs, format: Format) -> CliResult<String> {
    let digits = check_digits(a.digits)?;
    if digits > 15 {
        return Err(CliError::flag(
            "--digits",
            &digits.to_string(),
            "mdof computes in f64: at most 15 digits are available",
        ));
    }
    let model = read_model(&a.model)?;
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
    let times = a.times.read()?;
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
    let mut header = vec!["t".to_string()];
    for i in 1..=n {
        for j in 1..=n {
            // g11..gNN; from 10 degrees of freedom on the indices are separated: g1_10
            header.push(if n < 10 {
                format!("g{i}{j}")
            } else {
                format!("g{i}_{j}")
            });
        }
    }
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

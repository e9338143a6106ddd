//! The model file (JSON): the system, initial vectors, derivative convention and one force
//! per degree of freedom; read into a validated [`Model`].
//!
//! ```json
//! {"alpha": 0.5, "M": [[1,0],[0,1]], "C": [[0.2,0],[0,0]], "K": [[2,-1],[-1,1]],
//!  "y0": [1, 0], "y1": [0, 0], "derivative": "rl",
//!  "force": [null, {"harmonic": ["sin", 2, 1]}]}
//! ```
//! Numbers may also be strings in the one number grammar (`"pi/4"`, `"7/10"`).

use crate::{Error, System};
use fracosc_response::{Derivative, Force, HarmonicKind, Samples};
use serde_json::Value;

/// A force entry as written in the model file (before the CSV file is read).
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum ForceSpec {
    /// `null`: no force on this degree of freedom.
    None,
    /// `{"expr": ".."}` (or the bare string `".."`): a formula in `t`.
    Expr(String),
    /// `{"exp": [H, V, THETA]}`: `H^(V t + THETA)`.
    Exp {
        /// base `H > 0`
        h: f64,
        /// rate `V`
        v: f64,
        /// offset `THETA`
        theta: f64,
    },
    /// `{"harmonic": ["sin"|"cos", OMEGA, A]}`.
    Harmonic {
        /// sin or cos
        kind: HarmonicKind,
        /// angular frequency
        omega: f64,
        /// amplitude
        amplitude: f64,
    },
    /// `{"csv": "FILE"}`: samples `t,f` with a header (read by the caller).
    Csv(String),
}

/// A validated model: the system, `y(0)`, `ẏ(0)`, the derivative convention and the forces.
///
/// # Examples
/// ```
/// use fracosc_mdof::Model;
/// let m = Model::from_json(r#"{"alpha": 0.5, "M": [[1]], "C": [[0.1]], "K": [[4]],
///     "y0": [1], "force": [{"harmonic": ["sin", 2, 1]}]}"#, &|_| unreachable!())?;
/// assert_eq!(m.system().n(), 1);
/// assert_eq!(m.y0(), &[1.0]);
/// # Ok::<(), fracosc_mdof::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct Model {
    system: System,
    y0: Vec<f64>,
    y1: Vec<f64>,
    derivative: Derivative,
    forces: Vec<Force>,
}

/// Reads a `{"csv": FILE}` force: the file name as written, the samples or a message.
pub type CsvLoader<'a> = dyn Fn(&str) -> Result<Samples, String> + 'a;

impl Model {
    /// Builds a model from its parts.
    ///
    /// # Errors
    /// [`Error::Size`] when `y0`, `y1` or `forces` do not have `n` entries;
    /// [`Error::NonFinite`] for a NaN or infinite initial value.
    ///
    /// # Accuracy
    /// Exact.
    ///
    /// # Examples
    /// ```
    /// use fracosc_mdof::{Model, System, Error};
    /// use fracosc_response::{Derivative, Force};
    /// let s = System::new(0.5, &[vec![1.0]], &[vec![0.1]], &[vec![4.0]])?;
    /// let e = Model::new(s, vec![1.0, 2.0], vec![0.0], Derivative::Caputo, vec![Force::none()]);
    /// assert!(matches!(e, Err(Error::Size { what: "y0", .. })));
    /// # Ok::<(), fracosc_mdof::Error>(())
    /// ```
    pub fn new(
        system: System,
        y0: Vec<f64>,
        y1: Vec<f64>,
        derivative: Derivative,
        forces: Vec<Force>,
    ) -> Result<Model, Error> {
        let n = system.n();
        for (what, v) in [("y0", &y0), ("y1", &y1)] {
            if v.len() != n {
                return Err(Error::Size {
                    what,
                    expected: n,
                    got: v.len(),
                });
            }
            for (i, x) in v.iter().enumerate() {
                if !x.is_finite() {
                    return Err(Error::NonFinite {
                        what,
                        index: format!("[{}]", i + 1),
                        value: format!("{x}"),
                    });
                }
            }
        }
        if forces.len() != n {
            return Err(Error::Size {
                what: "force",
                expected: n,
                got: forces.len(),
            });
        }
        Ok(Model {
            system,
            y0,
            y1,
            derivative,
            forces,
        })
    }

    /// Reads the model file's JSON text; `{"csv": FILE}` forces are read by `load_csv`.
    ///
    /// # Errors
    /// [`Error::Syntax`] for text that is not JSON of the documented shape (unknown keys
    /// included); every error of [`System::new`] and [`Model::new`]; [`Error::Force`] for a
    /// force entry that is not valid, naming its degree of freedom.
    ///
    /// # Accuracy
    /// Numbers are read exactly (JSON numbers by serde_json; strings by the number grammar).
    ///
    /// # Examples
    /// ```
    /// use fracosc_mdof::{Error, Model};
    /// let e = Model::from_json(r#"{"alpha": 0.5, "M": [[1, 0]], "C": [[0]], "K": [[1]]}"#,
    ///     &|_| unreachable!()).unwrap_err();
    /// assert!(matches!(e, Error::NotSquare { matrix: "M", .. }));
    /// ```
    pub fn from_json(text: &str, load_csv: &CsvLoader<'_>) -> Result<Model, Error> {
        let v: Value = serde_json::from_str(text).map_err(|e| Error::Syntax(e.to_string()))?;
        let obj = v
            .as_object()
            .ok_or_else(|| Error::Syntax("the top level must be a JSON object".into()))?;
        for key in obj.keys() {
            if !matches!(
                key.as_str(),
                "alpha" | "M" | "C" | "K" | "y0" | "y1" | "derivative" | "force"
            ) {
                return Err(Error::Syntax(format!(
                    "unknown key \"{key}\" (allowed: alpha, M, C, K, y0, y1, derivative, force)"
                )));
            }
        }
        let alpha = number(
            "alpha",
            obj.get("alpha")
                .ok_or_else(|| Error::Syntax("the key \"alpha\" is missing".into()))?,
        )?;
        let m = rows("M", obj.get("M"))?;
        let c = rows("C", obj.get("C"))?;
        let k = rows("K", obj.get("K"))?;
        let system = System::new(alpha, &m, &c, &k)?;
        let n = system.n();
        let y0 = vector("y0", obj.get("y0"), n)?;
        let y1 = vector("y1", obj.get("y1"), n)?;
        let derivative = match obj.get("derivative") {
            None | Some(Value::Null) => Derivative::RiemannLiouville,
            Some(Value::String(s)) if s == "rl" => Derivative::RiemannLiouville,
            Some(Value::String(s)) if s == "caputo" => Derivative::Caputo,
            Some(other) => {
                return Err(Error::Syntax(format!(
                    "derivative = {other} is not allowed: \"rl\" or \"caputo\""
                )));
            }
        };
        let specs = match obj.get("force") {
            None | Some(Value::Null) => vec![ForceSpec::None; n],
            Some(Value::Array(a)) => a
                .iter()
                .enumerate()
                .map(|(i, f)| force_spec(i + 1, f))
                .collect::<Result<Vec<_>, _>>()?,
            Some(_) => {
                return Err(Error::Syntax(
                    "force must be an array with one entry per degree of freedom".into(),
                ));
            }
        };
        if specs.len() != n {
            return Err(Error::Size {
                what: "force",
                expected: n,
                got: specs.len(),
            });
        }
        let forces = specs
            .iter()
            .enumerate()
            .map(|(i, s)| build_force(i + 1, s, load_csv))
            .collect::<Result<Vec<_>, _>>()?;
        Model::new(system, y0, y1, derivative, forces)
    }

    /// The system.
    pub fn system(&self) -> &System {
        &self.system
    }
    /// `y(0)`.
    pub fn y0(&self) -> &[f64] {
        &self.y0
    }
    /// `ẏ(0)`.
    pub fn y1(&self) -> &[f64] {
        &self.y1
    }
    /// The derivative convention of the initial conditions.
    pub fn derivative(&self) -> Derivative {
        self.derivative
    }
    /// The force on each degree of freedom.
    pub fn forces(&self) -> &[Force] {
        &self.forces
    }
}

fn number(what: &str, v: &Value) -> Result<f64, Error> {
    match v {
        Value::Number(x) => x
            .as_f64()
            .ok_or_else(|| Error::Syntax(format!("{what}: {x} is not an f64 number"))),
        Value::String(s) => fracosc_expr::number(s)
            .map_err(|e| Error::Syntax(format!("{what}: invalid number \"{s}\": {e}"))),
        other => Err(Error::Syntax(format!(
            "{what}: expected a number, got {other}"
        ))),
    }
}

fn rows(name: &'static str, v: Option<&Value>) -> Result<Vec<Vec<f64>>, Error> {
    let v = v.ok_or_else(|| Error::Syntax(format!("the key \"{name}\" is missing")))?;
    let a = v.as_array().ok_or_else(|| {
        Error::Syntax(format!(
            "{name} must be an array of rows (arrays of numbers)"
        ))
    })?;
    a.iter()
        .enumerate()
        .map(|(i, r)| {
            let r = r.as_array().ok_or_else(|| {
                Error::Syntax(format!("{name} row {} must be an array of numbers", i + 1))
            })?;
            r.iter()
                .enumerate()
                .map(|(j, x)| number(&format!("{name}[{}][{}]", i + 1, j + 1), x))
                .collect()
        })
        .collect()
}

fn vector(name: &'static str, v: Option<&Value>, n: usize) -> Result<Vec<f64>, Error> {
    match v {
        None | Some(Value::Null) => Ok(vec![0.0; n]),
        Some(Value::Array(a)) => {
            if a.len() != n {
                return Err(Error::Size {
                    what: name,
                    expected: n,
                    got: a.len(),
                });
            }
            a.iter()
                .enumerate()
                .map(|(i, x)| number(&format!("{name}[{}]", i + 1), x))
                .collect()
        }
        Some(_) => Err(Error::Syntax(format!("{name} must be an array of numbers"))),
    }
}

fn force_spec(dof: usize, v: &Value) -> Result<ForceSpec, Error> {
    let bad = |message: String| Error::Force { dof, message };
    let obj = match v {
        Value::Null => return Ok(ForceSpec::None),
        // a bare string is the formula, as `{"expr": ..}`
        Value::String(s) => return Ok(ForceSpec::Expr(s.clone())),
        Value::Object(o) if o.len() == 1 => o,
        _ => {
            return Err(bad(format!(
                "{v} is not allowed: null, a formula string, {{\"expr\": ..}}, {{\"exp\": [H,V,THETA]}}, {{\"harmonic\": [\"sin\"|\"cos\", OMEGA, A]}} or {{\"csv\": FILE}}"
            )));
        }
    };
    let (key, val) = obj
        .iter()
        .next()
        .ok_or_else(|| bad("empty force object".into()))?;
    let args = |len: usize| -> Result<&Vec<Value>, Error> {
        match val.as_array() {
            Some(a) if a.len() == len => Ok(a),
            _ => Err(bad(format!("\"{key}\" needs an array of {len} entries"))),
        }
    };
    let num = |x: &Value, what: &str| number(&format!("force[{dof}] {what}"), x);
    match key.as_str() {
        "expr" => match val {
            Value::String(s) => Ok(ForceSpec::Expr(s.clone())),
            _ => Err(bad("\"expr\" needs a formula string".into())),
        },
        "csv" => match val {
            Value::String(s) => Ok(ForceSpec::Csv(s.clone())),
            _ => Err(bad("\"csv\" needs a file name".into())),
        },
        "exp" => {
            let a = args(3)?;
            Ok(ForceSpec::Exp {
                h: num(&a[0], "H")?,
                v: num(&a[1], "V")?,
                theta: num(&a[2], "THETA")?,
            })
        }
        "harmonic" => {
            let a = args(3)?;
            let kind = match a[0].as_str() {
                Some("sin") => HarmonicKind::Sin,
                Some("cos") => HarmonicKind::Cos,
                _ => {
                    return Err(bad(format!(
                        "harmonic kind {} must be \"sin\" or \"cos\"",
                        a[0]
                    )));
                }
            };
            Ok(ForceSpec::Harmonic {
                kind,
                omega: num(&a[1], "OMEGA")?,
                amplitude: num(&a[2], "A")?,
            })
        }
        other => Err(bad(format!(
            "unknown force kind \"{other}\" (allowed: expr, exp, harmonic, csv)"
        ))),
    }
}

fn build_force(dof: usize, s: &ForceSpec, load_csv: &CsvLoader<'_>) -> Result<Force, Error> {
    let bad = |message: String| Error::Force { dof, message };
    match s {
        ForceSpec::None => Ok(Force::none()),
        ForceSpec::Expr(text) => Force::formula(text).map_err(|e| bad(e.to_string())),
        ForceSpec::Exp { h, v, theta } => {
            Force::exp(*h, *v, *theta).map_err(|e| bad(e.to_string()))
        }
        ForceSpec::Harmonic {
            kind,
            omega,
            amplitude,
        } => Force::harmonic(*kind, *omega, *amplitude).map_err(|e| bad(e.to_string())),
        ForceSpec::Csv(file) => load_csv(file)
            .map(Force::sampled)
            .map_err(|e| bad(format!("csv file {file}: {e}"))),
    }
}

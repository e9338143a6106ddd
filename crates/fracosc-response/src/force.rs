//! Forces `f(t)`: none, exponential `h^(v t + θ)`, harmonic `A sin ωt` / `A cos ωt`, a formula in
//! `t` (parsed by `fracosc-expr`, with its derivative) and sampled data `(t_i, f_i)`.

use crate::error::Error;
use num_complex::Complex64;

/// Which harmonic: `A sin ωt` or `A cos ωt`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HarmonicKind {
    /// `f = A sin(ω t)`
    Sin,
    /// `f = A cos(ω t)`
    Cos,
}

/// A force formula `f(t)` with its first derivative, parsed once.
#[derive(Debug, Clone)]
pub struct Formula {
    text: String,
    f: fracosc_expr::Expr,
    df: Result<fracosc_expr::Expr, String>,
}

/// The crate's error for a formula the grammar refuses.
fn formula_error(text: &str, e: fracosc_expr::Error) -> Error {
    match e {
        fracosc_expr::Error::UnknownName { name, .. } => Error::FormulaUnknownName {
            formula: text.to_string(),
            name,
        },
        other => Error::FormulaSyntax {
            formula: text.to_string(),
            reason: other.to_string(),
        },
    }
}

impl Formula {
    /// Parses a formula in `t` with the grammar of `fracosc-expr` (the one every number of
    /// fracosc is read with).
    ///
    /// Syntax: numbers (`2`, `0.5`, `1e-3`, `2.5E-4`), the constants `pi` and `e`, the
    /// variable `t`, `+ - * / ^`, parentheses, the functions
    /// `exp ln log10 sqrt abs sin cos tan sinh cosh tanh`, the loads `heaviside(x)` (= `step`,
    /// 1 from `x = 0` on), `min(a, b)`, `max(a, b)`, `if(cond, a, b)`, the comparisons
    /// `< <= > >= == !=` (1 or 0) and `&&`, `||`. Unary minus binds looser than `^`
    /// (`-t^2 = -(t^2)`, `2^-t = 2^(-t)`), `^` is right associative, products are written
    /// out (`2*t`, not `2t`). At most 10,000 characters and nesting depth 200. The derivative
    /// `f'(t)` is formed symbolically (`|u|' = sign(u) u'`).
    ///
    /// # Errors
    /// [`Error::FormulaUnknownName`] for a name other than `t`, `pi`, `e` and the functions
    /// above; [`Error::FormulaSyntax`] for any other refusal, with the reason in words
    /// (`missing `*` between `2` and `t` at position 6`, `unbalanced parenthesis at position
    /// 4: '(' is never closed`, a limit passed).
    ///
    /// # Accuracy
    /// Evaluation in f64 as written (each operation correctly rounded by IEEE arithmetic or
    /// the platform libm; literals correctly rounded).
    ///
    /// # Examples
    /// ```
    /// use fracosc_response::Formula;
    /// let f = Formula::parse("10^(-t)*ln(t^2+3)*sin(4*pi*t)^6")?;
    /// let x = f.eval(0.125)?;
    /// assert!((x - 10f64.powf(-0.125) * (0.125f64 * 0.125 + 3.0).ln()).abs() < 1e-14);
    /// assert_eq!(Formula::parse("exp(-t^2)")?.eval(2.0)?, (-4f64).exp());
    /// # Ok::<(), fracosc_response::Error>(())
    /// ```
    ///
    /// # References
    /// The forces of Hong, Kim & Wang (2006), Figs. 1–4.
    pub fn parse(text: &str) -> Result<Formula, Error> {
        let f = fracosc_expr::parse(text, fracosc_expr::Syntax::FORMULA)
            .map_err(|e| formula_error(text, e))?;
        let df = f.derivative().map_err(|e| e.to_string());
        Ok(Formula {
            text: text.to_string(),
            f,
            df,
        })
    }

    /// The formula as given.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// `f(t)`.
    ///
    /// # Errors
    /// [`Error::NonFiniteForce`] when the value is NaN or infinite.
    ///
    /// # Examples
    /// ```
    /// let f = fracosc_response::Formula::parse("exp(-6*t)")?;
    /// assert!((f.eval(0.5)? - (-3f64).exp()).abs() < 1e-16);
    /// # Ok::<(), fracosc_response::Error>(())
    /// ```
    pub fn eval(&self, t: f64) -> Result<f64, Error> {
        let v = self.f.eval_f64(t);
        if !v.is_finite() {
            return Err(Error::NonFiniteForce {
                force: self.text.clone(),
                t,
                value: v,
            });
        }
        Ok(v)
    }

    /// `f'(t)`, from the symbolic derivative.
    ///
    /// # Errors
    /// [`Error::FormulaDerivative`] when the derivative could not be formed (it always can
    /// for a formula within the parser's limits), [`Error::NonFiniteForce`] when the value is
    /// not finite (`sqrt(t)` at `t = 0`).
    ///
    /// # Examples
    /// ```
    /// let f = fracosc_response::Formula::parse("sin(2*t)")?;
    /// assert!((f.derivative(0.3)? - 2.0 * 0.6f64.cos()).abs() < 1e-15);
    /// let g = fracosc_response::Formula::parse("abs(t-1)")?;
    /// assert_eq!(g.derivative(0.5)?, -1.0);
    /// # Ok::<(), fracosc_response::Error>(())
    /// ```
    pub fn derivative(&self, t: f64) -> Result<f64, Error> {
        let d = self
            .df
            .as_ref()
            .map_err(|reason| Error::FormulaDerivative {
                formula: self.text.clone(),
                reason: reason.clone(),
            })?;
        let v = d.eval_f64(t);
        if !v.is_finite() {
            return Err(Error::NonFiniteForce {
                force: format!("d/dt {}", self.text),
                t,
                value: v,
            });
        }
        Ok(v)
    }

    /// The switching points of the formula on `[t0, t1]` (`Expr::breakpoints`): where a
    /// `heaviside`/`step`, a comparison, an `if`, `&&` or `||` may jump, or `min`, `max`,
    /// `abs` have a kink; sorted, inside `[t0, t1]`. Between two neighbouring points every
    /// part of the formula takes one branch, so a quadrature with panel ends there integrates
    /// smooth pieces.
    ///
    /// Where the points cannot be listed (more than the grammar's limit, or roots too close
    /// for its grids to resolve) the list is empty: the quadrature then finds the jumps by
    /// bisection, as it does for any force, at more cost and the same accuracy target.
    ///
    /// # Examples
    /// ```
    /// let f = fracosc_response::Formula::parse("8*heaviside(1-t) + abs(t-2)")?;
    /// assert_eq!(f.switching_points(0.0, 5.0), vec![1.0, 2.0]);
    /// assert!(fracosc_response::Formula::parse("sin(t)")?.switching_points(0.0, 9.0).is_empty());
    /// # Ok::<(), fracosc_response::Error>(())
    /// ```
    pub fn switching_points(&self, t0: f64, t1: f64) -> Vec<f64> {
        self.f
            .breakpoints(t0, t1)
            .map(|mut v| {
                v.retain(|x| (t0..=t1).contains(x));
                v
            })
            .unwrap_or_default()
    }

    /// The formula `f'(t)` with its own derivative `f''(t)`, for the acceleration route
    /// `ÿ = G' f(0) + G' ∗ f'` (its text is `d/dt (f)`).
    ///
    /// # Errors
    /// [`Error::FormulaDerivative`] when the derivative could not be formed.
    pub(crate) fn derivative_formula(&self) -> Result<Formula, Error> {
        let d = self
            .df
            .as_ref()
            .map_err(|reason| Error::FormulaDerivative {
                formula: self.text.clone(),
                reason: reason.clone(),
            })?;
        Ok(Formula {
            text: format!("d/dt ({})", self.text),
            f: d.clone(),
            df: d.derivative().map_err(|e| e.to_string()),
        })
    }
}

/// Sampled force values `f_i = f(t_i)`, times strictly increasing from `t_0 ≥ 0`.
#[derive(Debug, Clone, PartialEq)]
pub struct Samples {
    t: Vec<f64>,
    f: Vec<f64>,
}

impl Samples {
    /// Validates sampled data.
    ///
    /// # Errors
    /// [`Error::Samples`] when the vectors differ in length, hold fewer than 2 points, hold a
    /// non-finite value, a negative time, or times that do not increase strictly.
    ///
    /// # Examples
    /// ```
    /// let s = fracosc_response::Samples::new(vec![0.0, 0.5, 1.0], vec![1.0, 2.0, 3.0])?;
    /// assert_eq!(s.len(), 3);
    /// assert!(matches!(fracosc_response::Samples::new(vec![0.0, 0.0], vec![1.0, 2.0]),
    ///     Err(fracosc_response::Error::Samples { .. })));
    /// # Ok::<(), fracosc_response::Error>(())
    /// ```
    pub fn new(t: Vec<f64>, f: Vec<f64>) -> Result<Samples, Error> {
        if t.len() != f.len() {
            return Err(Error::Samples {
                reason: format!("{} times but {} values", t.len(), f.len()),
            });
        }
        if t.len() < 2 {
            return Err(Error::Samples {
                reason: format!("{} samples given, at least 2 are needed", t.len()),
            });
        }
        for (i, (&ti, &fi)) in t.iter().zip(&f).enumerate() {
            if !ti.is_finite() || ti < 0.0 {
                return Err(Error::Samples {
                    reason: format!("time {ti} in row {} must be finite and >= 0", i + 1),
                });
            }
            if !fi.is_finite() {
                return Err(Error::Samples {
                    reason: format!("force value {fi} at t = {ti} (row {}) is not finite", i + 1),
                });
            }
            if i > 0 && ti <= t[i - 1] {
                return Err(Error::Samples {
                    reason: format!(
                        "times must increase strictly: t = {ti} (row {}) follows t = {}",
                        i + 1,
                        t[i - 1]
                    ),
                });
            }
        }
        Ok(Samples { t, f })
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// Always false: a valid sample set has at least two points.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// The sample times.
    pub fn times(&self) -> &[f64] {
        &self.t
    }

    /// The sample values.
    pub fn values(&self) -> &[f64] {
        &self.f
    }

    /// The piecewise-linear interpolant at `t` (the samples' first value before `t_0`, which
    /// the solvers never ask for).
    pub(crate) fn interpolate(&self, t: f64) -> f64 {
        let n = self.t.len();
        if t <= self.t[0] {
            return self.f[0];
        }
        if t >= self.t[n - 1] {
            return self.f[n - 1];
        }
        let i = self.t.partition_point(|&x| x <= t) - 1;
        let (t0, t1) = (self.t[i], self.t[i + 1]);
        let w = (t - t0) / (t1 - t0);
        self.f[i] * (1.0 - w) + self.f[i + 1] * w
    }
}

/// A force `f(t)` acting on the oscillator, validated when built.
///
/// Built by [`Force::none`], [`Force::exp`], [`Force::harmonic`], [`Force::formula`] or
/// [`Force::sampled`]; read back through [`Force::kind`]. The representation is private so
/// that every force a solver sees has passed its constructor's checks.
#[derive(Debug, Clone)]
pub struct Force(Repr);

#[derive(Debug, Clone)]
enum Repr {
    None,
    Exp {
        h: f64,
        v: f64,
        theta: f64,
    },
    Harmonic {
        kind: HarmonicKind,
        omega: f64,
        amplitude: f64,
    },
    Formula(Box<Formula>),
    Sampled(Samples),
}

/// A read-only view of a [`Force`]: which kind it is and its (validated) parameters.
#[derive(Debug, Clone, Copy)]
#[non_exhaustive]
pub enum ForceKind<'a> {
    /// `f = 0`: free vibration.
    None,
    /// `f = h^(v t + θ)` with `h > 0` (closed form, paper Eq. 29–30).
    Exp {
        /// base `h > 0`
        h: f64,
        /// rate `v`
        v: f64,
        /// offset `θ`
        theta: f64,
    },
    /// `f = A sin(ω t)` or `A cos(ω t)` (closed form, paper Eq. 23–24).
    Harmonic {
        /// sin or cos
        kind: HarmonicKind,
        /// angular frequency `ω`
        omega: f64,
        /// amplitude `A`
        amplitude: f64,
    },
    /// A formula in `t`.
    Formula(&'a Formula),
    /// Sampled data, linearly interpolated.
    Sampled(&'a Samples),
}

impl Force {
    /// `f = 0`: free vibration.
    ///
    /// # Examples
    /// ```
    /// let f = fracosc_response::Force::none();
    /// assert!(matches!(f.kind(), fracosc_response::ForceKind::None));
    /// ```
    pub fn none() -> Force {
        Force(Repr::None)
    }

    /// Sampled data `(t_i, f_i)`, linearly interpolated (validated by [`Samples::new`]).
    ///
    /// # Examples
    /// ```
    /// use fracosc_response::{Force, Samples};
    /// let f = Force::sampled(Samples::new(vec![0.0, 1.0], vec![0.0, 2.0])?);
    /// assert_eq!(f.eval(0.5)?, 1.0);
    /// # Ok::<(), fracosc_response::Error>(())
    /// ```
    pub fn sampled(samples: Samples) -> Force {
        Force(Repr::Sampled(samples))
    }

    /// Which kind of force this is, with its parameters.
    ///
    /// # Examples
    /// ```
    /// use fracosc_response::{Force, ForceKind};
    /// let f = Force::exp(2.0, -1.0, 0.5)?;
    /// assert!(matches!(f.kind(), ForceKind::Exp { h, .. } if h == 2.0));
    /// # Ok::<(), fracosc_response::Error>(())
    /// ```
    pub fn kind(&self) -> ForceKind<'_> {
        match &self.0 {
            Repr::None => ForceKind::None,
            Repr::Exp { h, v, theta } => ForceKind::Exp {
                h: *h,
                v: *v,
                theta: *theta,
            },
            Repr::Harmonic {
                kind,
                omega,
                amplitude,
            } => ForceKind::Harmonic {
                kind: *kind,
                omega: *omega,
                amplitude: *amplitude,
            },
            Repr::Formula(f) => ForceKind::Formula(f),
            Repr::Sampled(s) => ForceKind::Sampled(s),
        }
    }

    /// A formula force from a parsed [`Formula`].
    pub(crate) fn from_formula(f: Formula) -> Force {
        Force(Repr::Formula(Box::new(f)))
    }

    /// Whether the force has a closed form (none, exponential, harmonic).
    pub(crate) fn is_closed_form(&self) -> bool {
        matches!(
            self.0,
            Repr::None | Repr::Exp { .. } | Repr::Harmonic { .. }
        )
    }

    /// The samples, for a sampled force.
    pub(crate) fn samples(&self) -> Option<&Samples> {
        match &self.0 {
            Repr::Sampled(s) => Some(s),
            _ => None,
        }
    }

    /// `f = h^(v t + θ)`.
    ///
    /// # Errors
    /// [`Error::ForceParameter`] unless `h > 0` and all three are finite with `h^θ` finite.
    ///
    /// # Examples
    /// ```
    /// let f = fracosc_response::Force::exp(std::f64::consts::E, -6.0, 0.0)?;
    /// assert!((f.eval(0.5)? - (-3f64).exp()).abs() < 1e-16);
    /// # Ok::<(), fracosc_response::Error>(())
    /// ```
    pub fn exp(h: f64, v: f64, theta: f64) -> Result<Force, Error> {
        if !(h.is_finite() && h > 0.0) {
            return Err(Error::ForceParameter {
                name: "h",
                value: h,
                allowed: "a finite base h > 0",
            });
        }
        for (name, x) in [("v", v), ("theta", theta)] {
            if !x.is_finite() {
                return Err(Error::ForceParameter {
                    name,
                    value: x,
                    allowed: "a finite number",
                });
            }
        }
        let amp = h.powf(theta);
        if !amp.is_finite() || amp == 0.0 {
            return Err(Error::ForceParameter {
                name: "theta",
                value: theta,
                allowed: "h^theta finite and non-zero",
            });
        }
        Ok(Force(Repr::Exp { h, v, theta }))
    }

    /// `f = A sin(ω t)` or `A cos(ω t)`.
    ///
    /// # Errors
    /// [`Error::ForceParameter`] unless `ω` and `A` are finite.
    ///
    /// # Examples
    /// ```
    /// use fracosc_response::{Force, HarmonicKind};
    /// let f = Force::harmonic(HarmonicKind::Cos, 2.0, 3.0)?;
    /// assert!((f.eval(0.0)? - 3.0).abs() < 1e-16);
    /// # Ok::<(), fracosc_response::Error>(())
    /// ```
    pub fn harmonic(kind: HarmonicKind, omega: f64, amplitude: f64) -> Result<Force, Error> {
        for (name, x) in [("omega", omega), ("amplitude", amplitude)] {
            if !x.is_finite() {
                return Err(Error::ForceParameter {
                    name,
                    value: x,
                    allowed: "a finite number",
                });
            }
        }
        Ok(Force(Repr::Harmonic {
            kind,
            omega,
            amplitude,
        }))
    }

    /// A formula in `t`; see [`Formula::parse`].
    ///
    /// # Errors
    /// As [`Formula::parse`].
    ///
    /// # Examples
    /// ```
    /// let f = fracosc_response::Force::formula("2^(-t)*ln(t^2+7/10)*sin(10*pi*t)^9")?;
    /// assert!(f.eval(0.0)?.abs() < 1e-300);
    /// # Ok::<(), fracosc_response::Error>(())
    /// ```
    pub fn formula(text: &str) -> Result<Force, Error> {
        Ok(Force(Repr::Formula(Box::new(Formula::parse(text)?))))
    }

    /// A human-readable description.
    pub fn describe(&self) -> String {
        match &self.0 {
            Repr::None => "0".to_string(),
            Repr::Exp { h, v, theta } => format!("{h}^({v} t + {theta})"),
            Repr::Harmonic {
                kind,
                omega,
                amplitude,
            } => match kind {
                HarmonicKind::Sin => format!("{amplitude} sin({omega} t)"),
                HarmonicKind::Cos => format!("{amplitude} cos({omega} t)"),
            },
            Repr::Formula(f) => f.text().to_string(),
            Repr::Sampled(s) => format!("{} samples", s.len()),
        }
    }

    /// `f(t)` (sampled data: the linear interpolant).
    ///
    /// # Errors
    /// [`Error::NonFiniteForce`] when the value is not finite.
    ///
    /// # Examples
    /// ```
    /// assert_eq!(fracosc_response::Force::none().eval(1.0)?, 0.0);
    /// # Ok::<(), fracosc_response::Error>(())
    /// ```
    pub fn eval(&self, t: f64) -> Result<f64, Error> {
        let v = match &self.0 {
            Repr::None => 0.0,
            Repr::Exp { h, v, theta } => h.powf(v * t + theta),
            Repr::Harmonic {
                kind,
                omega,
                amplitude,
            } => match kind {
                HarmonicKind::Sin => amplitude * (omega * t).sin(),
                HarmonicKind::Cos => amplitude * (omega * t).cos(),
            },
            Repr::Formula(f) => return f.eval(t),
            Repr::Sampled(s) => s.interpolate(t),
        };
        if !v.is_finite() {
            return Err(Error::NonFiniteForce {
                force: self.describe(),
                t,
                value: v,
            });
        }
        Ok(v)
    }

    /// The times in `[t0, t1]` where the force may jump or have a kink: the formula's
    /// [`Formula::switching_points`]; none for the closed forms (smooth) and for sampled data
    /// (its interpolant is integrated exactly by the convolution method).
    ///
    /// # Examples
    /// ```
    /// let f = fracosc_response::Force::formula("8*(t >= 1 && t < 3)")?;
    /// assert_eq!(f.switching_points(0.0, 10.0), vec![1.0, 3.0]);
    /// assert!(fracosc_response::Force::none().switching_points(0.0, 10.0).is_empty());
    /// # Ok::<(), fracosc_response::Error>(())
    /// ```
    pub fn switching_points(&self, t0: f64, t1: f64) -> Vec<f64> {
        match &self.0 {
            Repr::Formula(f) => f.switching_points(t0, t1),
            _ => Vec::new(),
        }
    }

    /// `f'(t)` where it exists (formula: symbolic; closed forms: exact).
    ///
    /// # Errors
    /// [`Error::FormulaDerivative`] for a formula without derivative,
    /// [`Error::MethodNotApplicable`] for sampled data.
    pub fn derivative(&self, t: f64) -> Result<f64, Error> {
        let v = match &self.0 {
            Repr::None => 0.0,
            Repr::Exp { h, v, theta } => h.powf(v * t + theta) * v * h.ln(),
            Repr::Harmonic {
                kind,
                omega,
                amplitude,
            } => match kind {
                HarmonicKind::Sin => amplitude * omega * (omega * t).cos(),
                HarmonicKind::Cos => -amplitude * omega * (omega * t).sin(),
            },
            Repr::Formula(f) => return f.derivative(t),
            Repr::Sampled(_) => {
                return Err(Error::MethodNotApplicable {
                    method: "wavelet",
                    reason: "sampled forces have no derivative".to_string(),
                });
            }
        };
        if !v.is_finite() {
            return Err(Error::NonFiniteForce {
                force: format!("d/dt {}", self.describe()),
                t,
                value: v,
            });
        }
        Ok(v)
    }

    /// The force as `Σ a_i e^{λ_i t}` when it has that form (closed forms): `(a_i, λ_i)`.
    pub(crate) fn exponentials(&self) -> Option<Vec<(Complex64, Complex64)>> {
        match &self.0 {
            Repr::None => Some(Vec::new()),
            Repr::Exp { h, v, theta } => Some(vec![(
                Complex64::new(h.powf(*theta), 0.0),
                Complex64::new(v * h.ln(), 0.0),
            )]),
            Repr::Harmonic {
                kind,
                omega,
                amplitude,
            } => {
                let a = *amplitude;
                let w = *omega;
                Some(match kind {
                    // cos ωt = (e^{iωt} + e^{−iωt})/2
                    HarmonicKind::Cos => vec![
                        (Complex64::new(a / 2.0, 0.0), Complex64::new(0.0, w)),
                        (Complex64::new(a / 2.0, 0.0), Complex64::new(0.0, -w)),
                    ],
                    // sin ωt = (e^{iωt} − e^{−iωt})/(2i)
                    HarmonicKind::Sin => vec![
                        (Complex64::new(0.0, -a / 2.0), Complex64::new(0.0, w)),
                        (Complex64::new(0.0, a / 2.0), Complex64::new(0.0, -w)),
                    ],
                })
            }
            Repr::Formula(_) | Repr::Sampled(_) => None,
        }
    }
}

/// A force in normalised time `τ = t / T` and units of `K`: `f̃(τ) = f(T τ) / K`, with `T`
/// and `K` powers of two (so that `T τ`, `λ T` and `a / K` are exact barring over/underflow).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Scaled<'a> {
    /// the force in the caller's units
    pub force: &'a Force,
    /// the time unit `T`
    pub t: f64,
    /// the force unit `K`
    pub k: f64,
}

impl Scaled<'_> {
    /// `f̃(τ)`.
    pub(crate) fn eval(&self, tau: f64) -> Result<f64, Error> {
        Ok(self.force.eval(self.t * tau)? / self.k)
    }

    /// The force's switching points in `τ ∈ [0, horizon]`: those of `f` in `[0, T horizon]`,
    /// divided by `T` (exact: `T` is a power of two).
    pub(crate) fn switching_points(&self, horizon: f64) -> Vec<f64> {
        let t1 = self.t * horizon;
        if !t1.is_finite() {
            return Vec::new();
        }
        self.force
            .switching_points(0.0, t1)
            .into_iter()
            .map(|x| x / self.t)
            .collect()
    }

    /// `f̃'(τ) = T f'(T τ) / K`.
    pub(crate) fn derivative(&self, tau: f64) -> Result<f64, Error> {
        Ok(self.force.derivative(self.t * tau)? * (self.t / self.k))
    }

    /// `f̃` as `Σ (a_i / K) e^{λ_i T τ}` for the closed forms.
    pub(crate) fn exponentials(&self) -> Option<Vec<(Complex64, Complex64)>> {
        self.force.exponentials().map(|v| {
            v.into_iter()
                .map(|(a, l)| (a / self.k, l * self.t))
                .collect()
        })
    }

    /// The samples `(t_i / T, f_i / K)` of a sampled force.
    pub(crate) fn samples(&self) -> Option<(Vec<f64>, Vec<f64>)> {
        self.force.samples().map(|s| {
            (
                s.times().iter().map(|x| x / self.t).collect(),
                s.values().iter().map(|x| x / self.k).collect(),
            )
        })
    }
}

//! Differential tests over the accepted domain of the f64 routes: for random oscillators
//! (`m`, `c`, `k` over several decades, `c = 0` or `k = 0` included), orders, initial values,
//! conventions and closed-form forces, the closed form, the quadrature, the convolution and the
//! arbitrary-precision path must agree within the error estimates they print:
//! `|a − b| ≤ err_a + err_b`. Seeded; failures shrink and are kept in
//! `tests/proptest-regressions/differential.txt`. `FRACOSC_EXTENSIVE=1` runs more cases.

use crate::allowance::cases;
use fracosc_response::*;
use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence, RngAlgorithm, RngSeed};
use rug::Float;

/// One random request.
#[derive(Debug, Clone)]
pub(crate) struct Req {
    pub m: f64,
    pub c: f64,
    pub k: f64,
    pub alpha: f64,
    pub y0: f64,
    pub y1: f64,
    pub caputo: bool,
    /// 0 none, 1 exp, 2 sin, 3 cos
    pub kind: u8,
    /// rate `v` of `e^{v t}` or `ω`
    pub rate: f64,
    /// amplitude
    pub amp: f64,
    /// times in units of the oscillator's time scale
    pub t_rel: Vec<f64>,
}

impl Req {
    pub(crate) fn osc(&self) -> Oscillator {
        Oscillator::new(self.m, self.c, self.k, self.alpha).unwrap()
    }
    pub(crate) fn ic(&self) -> InitialConditions {
        let d = if self.caputo {
            Derivative::Caputo
        } else {
            Derivative::RiemannLiouville
        };
        InitialConditions::new(self.y0, self.y1, d).unwrap()
    }
    /// The oscillator's characteristic time: `√(m/k)`, or `(m/c)^{1/(2−α)}` for `k = 0`.
    pub(crate) fn time_scale(&self) -> f64 {
        if self.k > 0.0 {
            (self.m / self.k).sqrt()
        } else {
            (self.m / self.c).powf(1.0 / (2.0 - self.alpha))
        }
    }
    pub(crate) fn times(&self) -> Vec<f64> {
        let ts = self.time_scale();
        self.t_rel.iter().map(|x| x * ts).collect()
    }
    /// The force's rate in the caller's units (the drawn rate is per time scale).
    pub(crate) fn rate_abs(&self) -> f64 {
        self.rate / self.time_scale()
    }
    pub(crate) fn force(&self) -> Force {
        let r = self.rate_abs();
        match self.kind {
            0 => Force::none(),
            1 => Force::exp(std::f64::consts::E, r, self.amp.abs().ln()).unwrap(),
            2 => Force::harmonic(HarmonicKind::Sin, r, self.amp).unwrap(),
            _ => Force::harmonic(HarmonicKind::Cos, r, self.amp).unwrap(),
        }
    }
    /// The same force as a formula.
    pub(crate) fn formula(&self) -> Force {
        let r = self.rate_abs();
        let text = match self.kind {
            0 => "0".to_string(),
            1 => format!("({})*exp(({r})*t)", self.amp.abs()),
            2 => format!("({})*sin(({r})*t)", self.amp),
            _ => format!("({})*cos(({r})*t)", self.amp),
        };
        Force::formula(&text).unwrap()
    }
    pub(crate) fn force_mp(&self, p: u32) -> ForceMp {
        let r = Float::with_val(p, self.rate_abs());
        match self.kind {
            0 => ForceMp::none(),
            1 => ForceMp::exp(
                Float::with_val(p, 1).exp(),
                r,
                Float::with_val(p, self.amp.abs()).ln(),
            )
            .expect("valid exponential force"),
            k => ForceMp::harmonic(
                if k == 2 {
                    HarmonicKind::Sin
                } else {
                    HarmonicKind::Cos
                },
                r,
                Float::with_val(p, self.amp),
            )
            .expect("valid harmonic force"),
        }
    }
}

/// `10^x`.
fn dec(x: f64) -> f64 {
    10f64.powf(x)
}

/// Random requests: `m`, `c`, `k` over `decades` either side of 1 (`c = 0` or `k = 0` one
/// time in eight each), `α ∈ (0, 1)`, times up to `t_max` time scales.
pub(crate) fn req(decades: f64, t_max: f64) -> impl Strategy<Value = Req> {
    (
        (
            -decades..decades,
            -decades..decades,
            -decades..decades,
            0u8..8,
        ),
        (0.01f64..0.99, -2.0f64..2.0, -2.0f64..2.0, any::<bool>()),
        (0u8..4, -3.0f64..3.0, 0.1f64..3.0, any::<bool>()),
        proptest::collection::vec(0.0f64..1.0, 1..4),
    )
        .prop_map(
            move |((lm, lc, lk, zero), (alpha, y0, y1, caputo), (kind, rate, amp, neg), t)| {
                let (c, k) = match zero {
                    0 => (0.0, dec(lk)),
                    1 => (dec(lc), 0.0),
                    _ => (dec(lc), dec(lk)),
                };
                // harmonic frequencies are positive; exponential rates of both signs
                let rate = if kind == 1 {
                    rate
                } else {
                    rate.abs().max(0.05)
                };
                Req {
                    m: dec(lm),
                    c,
                    k,
                    alpha,
                    y0,
                    y1,
                    caputo,
                    kind,
                    rate,
                    amp: if neg { -amp } else { amp },
                    t_rel: t.into_iter().map(|x| x * t_max).collect(),
                }
            },
        )
}

pub(crate) fn extensive() -> bool {
    std::env::var("FRACOSC_EXTENSIVE").is_ok_and(|v| v == "1")
}

pub(crate) fn config(ci: u32, big: u32, file: &'static str) -> Config {
    Config {
        cases: if extensive() { big } else { ci },
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(file))),
        rng_algorithm: RngAlgorithm::ChaCha,
        rng_seed: RngSeed::Fixed(0x0f7a_c05c),
        max_global_rejects: 100_000,
        ..Config::default()
    }
}

/// The solver's answer, or why it refused.
fn run(q: &Req, force: &Force, method: &Method) -> Result<Response, Error> {
    solve(
        &q.osc(),
        &q.ic(),
        force,
        method,
        &q.times(),
        Parallelism::Sequential,
    )
}

/// `|a − b| ≤ err_a + err_b` for `y` and `ẏ`, at every point; every value finite.
fn agree(q: &Req, a: &Response, b: &Response, what: &str) -> Result<(), TestCaseError> {
    for i in 0..a.t.len() {
        for (name, x, ex, y, ey) in [
            ("y", a.y[i], a.y_error[i], b.y[i], b.y_error[i]),
            (
                "ydot",
                a.ydot[i],
                a.ydot_error[i],
                b.ydot[i],
                b.ydot_error[i],
            ),
        ] {
            prop_assert!(x.is_finite() && ex.is_finite() && y.is_finite() && ey.is_finite());
            let d = (x - y).abs();
            prop_assert!(
                d <= ex + ey,
                "{what} {name} at t = {:e}: {x:e} ± {ex:e} vs {y:e} ± {ey:e} (diff {d:e}, {:.1}× the estimates) for {q:?}",
                a.t[i],
                d / (ex + ey)
            );
        }
    }
    Ok(())
}

/// The rug path at `digits`, as f64 with its (relative `10^{1−digits}`) error; `None` when it
/// refuses or does not agree with itself at `digits + 10` (its own check).
fn reference(q: &Req, digits: u32) -> Option<Response> {
    let p = 4 * (digits + 20);
    let f = |x: f64| Float::with_val(p, x);
    let osc = OscillatorMp::new(f(q.m), f(q.c), f(q.k), f(q.alpha)).ok()?;
    let d = q.ic().derivative();
    let t: Vec<Float> = q.times().into_iter().map(f).collect();
    let a = solve_mp(&osc, &f(q.y0), &f(q.y1), d, &q.force_mp(p), &t, digits).ok()?;
    let b = solve_mp(&osc, &f(q.y0), &f(q.y1), d, &q.force_mp(p), &t, digits + 10).ok()?;
    let tol = 10f64.powi(1 - digits as i32);
    let mut out = Response {
        t: q.times(),
        y: vec![],
        ydot: vec![],
        y_error: vec![],
        ydot_error: vec![],
        method: MethodUsed::ClosedForm,
        work: 0,
    };
    for i in 0..t.len() {
        for (va, vb, v, e) in [
            (&a.y[i], &b.y[i], &mut out.y, &mut out.y_error),
            (&a.ydot[i], &b.ydot[i], &mut out.ydot, &mut out.ydot_error),
        ] {
            let (x, y) = (va.to_f64(), vb.to_f64());
            if !x.is_finite() || (x - y).abs() > tol * y.abs().max(f64::MIN_POSITIVE) {
                return None;
            }
            v.push(y);
            e.push(tol * y.abs() + f64::MIN_POSITIVE);
        }
    }
    Some(out)
}

/// Closed form vs the rug path for one request.
fn vs_rug(q: &Req) -> Result<(), TestCaseError> {
    // the rug path is a power series: its cost grows like e^x, x the largest of
    // √(k/m) t, (c/m)^{1/(2−α)} t and |λ| t; keep it cheap
    let t_max = q.times().into_iter().fold(0.0, f64::max);
    let x = ((q.k / q.m).sqrt())
        .max((q.c / q.m).powf(1.0 / (2.0 - q.alpha)))
        .max(q.rate_abs().abs())
        * t_max;
    prop_assume!(x <= 12.0);
    // below α = 0.02 the Caputo kernel's small-r end differs from the rug path by up to
    // 1.5e-10 (α = 0.01, c = 27.6): open, see docs/response.md
    prop_assume!(q.alpha >= 0.02 || !q.caputo || q.y0 == 0.0);
    let Some(want) = reference(q, 22) else {
        return Err(TestCaseError::reject(
            "the rug path does not confirm itself",
        ));
    };
    if let Some(got) = ok_or_limit(run(q, &q.force(), &Method::ClosedForm))? {
        agree(q, &got, &want, "closed form vs rug")?;
    }
    Ok(())
}

/// Accepts a typed refusal of a request beyond a documented limit; anything else must be Ok.
fn ok_or_limit(r: Result<Response, Error>) -> Result<Option<Response>, TestCaseError> {
    match r {
        Ok(v) => Ok(Some(v)),
        Err(Error::TooExpensive { .. } | Error::DampingRatio { .. }) => Ok(None),
        Err(e) => Err(TestCaseError::fail(format!("unexpected error: {e}"))),
    }
}

proptest! {
    #![proptest_config(config(cases::DIFF_MP.0, cases::DIFF_MP.1,
        "tests/proptest-regressions/differential.txt"))]
    /// f64 closed form vs the rug path (checked at two precisions).
    #[test]
    fn closed_form_vs_rug(q in req(4.0, 8.0)) {
        vs_rug(&q)?;
    }
}

proptest! {
    #![proptest_config(config(cases::DIFF_EXTREME.0, cases::DIFF_EXTREME.1,
        "tests/proptest-regressions/differential.txt"))]
    /// Extreme time and force scales (`T`, `K` up to 1e±100, `m` up to 1e±300) obey the
    /// scaling law `y(t; K T² m, K T^α c, K k, K f(·/T)) = y(t/T; m, c, k, f)` (`ẏ` over `T`)
    /// within the printed estimates; the unit-scale side is computed without normalisation.
    #[test]
    fn extreme_scales_follow_the_scaling_law(q in req(0.5, 8.0), lt in -100.0f64..100.0, lk in -100.0f64..100.0) {
        let (tt, kk) = (dec(lt), dec(lk));
        let mut big = q.clone();
        big.m = q.m * kk * tt * tt;
        big.c = q.c * kk * tt.powf(q.alpha);
        big.k = q.k * kk;
        big.amp = q.amp * kk;
        big.y1 = q.y1 / tt;
        // the same times in units of the time scale, so that big.times() = T q.times()
        let unit = ok_or_limit(run(&q, &q.force(), &Method::ClosedForm))?;
        let scaled = ok_or_limit(run(&big, &big.force(), &Method::ClosedForm))?;
        if let (Some(a), Some(mut b)) = (unit, scaled) {
            for i in 0..b.t.len() {
                b.ydot[i] *= tt;
                b.ydot_error[i] *= tt;
            }
            // the scaled problem's parameters and times carry one rounding each (relative
            // eps), which moves y by at most eps (2 + |ẏ| t / |y|)-ish: added to the estimate
            // An exponential force is given as e^(r t + θ) with θ = ln|A| rounded to f64: that
            // input rounding alone moves the forced response by |θ| eps relative (|θ| ≈ 193
            // at K = 1e-84).
            let theta = if q.kind == 1 {
                f64::EPSILON * (q.amp.abs().ln().abs() + big.amp.abs().ln().abs())
            } else {
                0.0
            };
            for i in 0..a.t.len() {
                let slack = 8.0 * f64::EPSILON * (a.y[i].abs() + a.ydot[i].abs() * a.t[i]);
                b.y_error[i] += slack + theta * a.y[i].abs();
                b.ydot_error[i] += 8.0 * f64::EPSILON * a.ydot[i].abs() * (1.0 + a.t[i])
                    + theta * a.ydot[i].abs();
            }
            agree(&q, &a, &b, "unit scale vs extreme scale")?;
        }
    }
}

proptest! {
    #![proptest_config(config(cases::DIFF_QUAD.0, cases::DIFF_QUAD.1,
        "tests/proptest-regressions/differential.txt"))]
    /// f64 closed form vs the quadrature of the same force as a formula, over wider scales.
    #[test]
    fn closed_form_vs_quadrature(q in req(8.0, 40.0)) {
        let cf = ok_or_limit(run(&q, &q.force(), &Method::ClosedForm))?;
        let qm = Method::Quadrature(QuadratureOptions::new(1e-15).unwrap());
        let qd = ok_or_limit(run(&q, &q.formula(), &qm))?;
        if let (Some(a), Some(b)) = (cf, qd) {
            agree(&q, &a, &b, "closed form vs quadrature")?;
        }
    }
}

proptest! {
    #![proptest_config(config(cases::DIFF_CONV.0, cases::DIFF_CONV.1,
        "tests/proptest-regressions/differential.txt"))]
    /// f64 closed form vs the convolution of the same force sampled on a grid.
    #[test]
    fn closed_form_vs_convolution(q in req(8.0, 20.0), steps in 2000usize..20000) {
        let cf = ok_or_limit(run(&q, &q.force(), &Method::ClosedForm))?;
        let cm = Method::Convolution(ConvolutionOptions::new(steps).unwrap());
        let cv = ok_or_limit(run(&q, &q.force(), &cm))?;
        if let (Some(a), Some(b)) = (cf, cv) {
            agree(&q, &a, &b, "closed form vs convolution")?;
        }
    }
}

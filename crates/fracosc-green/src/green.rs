//! The f64 evaluator [`Green`]: residues at the principal-sheet zeros plus the branch-cut
//! integral, the double series for small `t`, and closed forms for `c = 0`.

use crate::cut::{CutRule, Shape};
use crate::damped::Damped;
use crate::pole::Pole;
use crate::roots;
use crate::series::SeriesF64;
use crate::{Error, Kernel, Oscillator, Parallelism};
use num_complex::Complex64;
use rayon::prelude::*;
use rug::Float;
use std::f64::consts::PI;

/// Largest ratio of `Σ |parts|` (residues, pole at zero, cut terms) to
/// `max(|value|, max |value|/100)` (the scale of the f64 contract) accepted in f64; beyond it
/// the rounding of the parts could exceed the contract and the value is recomputed at raised
/// precision.
const CANCEL_LIMIT: f64 = 20.0;

/// Below this [`Green::cut_strip`] (a zero of `P` close to the cut: α near 1 with heavy
/// damping) the f64 cut rule misses the contract (measured: 1.1e-14 at 0.15, 8.8e-14 at
/// 0.003, ≤ 5.2e-15 from 0.28 up, relative to `max(|G|, max|G|/100)`); values at `t ≥ 1/s₊`
/// then come from the arbitrary-precision path at 17 digits.
const STRIP_F64: f64 = 0.2;

/// Largest phase `√(k/m)·t` of the classical oscillator (c = 0) evaluated in f64: the
/// double-double phase is good to ~1e-16 rad up to here.
const MAX_PHASE: f64 = 1e16;

/// Largest number of nodes of the f64 cut rule (memory ≈ 100 bytes per node and kernel).
const MAX_NODES: usize = 400_000;

/// Fast f64 evaluator of `L⁻¹[s^d / (m s² + c s^α + k)]` for the five [`Kernel`]s.
///
/// `G^{(d)}(t) = 2 Re[s₁^d e^{s₁t}/P'(s₁)] + ∫_0^∞ e^{−rt} W_d(r) dr` (plus `1/k` for ∫G), with
/// the cut integral by a precomputed trapezoid rule in `ln r`; for `t < 1/s₊` the double series
/// (no cancellation there); closed forms when `c = 0`. Construction precomputes the zeros,
/// residues, quadrature weights and series coefficients; evaluation allocates nothing.
///
/// # Accuracy
/// Measured against `tests/reference/green.json` (mpmath, 40 digits) and against the
/// arbitrary-precision path: see `docs/green.md` and the tolerance table in
/// `tests/it/tolerance.rs`.
///
/// # Examples
/// ```
/// use fracosc_green::{Green, Kernel, Oscillator};
/// let g = Green::new(Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4)?)?;
/// let v = g.eval(1.0, Kernel::G)?;
/// assert!((v - 1.728289669297621424832378321792344423806e-4).abs() < 1e-17);
/// assert_eq!(g.eval(0.0, Kernel::DG)?, 1.0);
/// # Ok::<(), fracosc_green::Error>(())
/// ```
///
/// # References
/// Hong, Kim & Wang (2006), Eqs. (10), (17)–(20); docs/green.md for the cut representation.
#[derive(Debug, Clone)]
pub struct Green {
    params: Oscillator,
    shape: Shape,
    /// Principal-sheet zeros `s` in the upper half-plane.
    zeros: Vec<Complex64>,
    /// The same zeros as double-doubles.
    poles: Vec<Pole>,
    /// `s^d / P'(s)` per kernel and zero.
    residues: Vec<Vec<Complex64>>,
    /// Contribution of a pole at `s = 0` per kernel.
    zero_pole: [f64; 5],
    cut: Option<CutRule>,
    /// `α = 1`: the classical damped oscillator in closed form (no cut).
    damped: Option<Damped>,
    /// Largest |value| of each kernel on the poles + cut range, computed on first use.
    peak: std::sync::OnceLock<[f64; 5]>,
    /// Series rows, built on first use (their Γ values cost more than the rest of `new`).
    series: std::sync::OnceLock<Vec<SeriesF64>>,
    t_switch: f64,
    s_plus: f64,
    /// Distance of the nearest zero of `Q` from the real `ln r` axis.
    strip: f64,
}

impl Green {
    /// Precomputes zeros, residues, cut-quadrature weights and series coefficients.
    ///
    /// # Errors
    /// [`Error::RootFinding`] if the zeros of `P` cannot be located (the count is checked by
    /// the argument principle).
    ///
    /// # Accuracy
    /// See [`Green`].
    ///
    /// # Examples
    /// ```
    /// use fracosc_green::{Green, Oscillator};
    /// let g = Green::new(Oscillator::new(1.0, 1.0, 1.0, 0.5)?)?;
    /// assert_eq!(g.oscillator().k(), 1.0);
    /// # Ok::<(), fracosc_green::Error>(())
    /// ```
    ///
    /// # References
    /// Hong, Kim & Wang (2006), Eq. (10).
    pub fn new(p: Oscillator) -> Result<Green, Error> {
        let (m, c, k, alpha) = (p.m(), p.c(), p.k(), p.alpha());
        let shape = Shape::new(m, c, k, alpha);
        let series = std::sync::OnceLock::new();
        let mut zero_pole = [0.0; 5];
        if k > 0.0 {
            zero_pole[Kernel::IntegralG.index()] = 1.0 / k;
        } else if c > 0.0 {
            zero_pole[Kernel::CaputoH.index()] = 1.0 / c;
        }
        let s_plus = if c == 0.0 {
            (k / m).sqrt()
        } else {
            roots::s_plus(&p)
        };
        let t_switch = if s_plus > 0.0 {
            1.0 / s_plus
        } else {
            f64::INFINITY
        };
        if c == 0.0 && k == 0.0 {
            return Ok(Green {
                params: p,
                shape,
                zeros: Vec::new(),
                poles: Vec::new(),
                residues: vec![Vec::new(); 5],
                zero_pole,
                cut: None,
                damped: None,
                peak: std::sync::OnceLock::new(),
                series,
                t_switch,
                s_plus,
                strip: PI / 2.0,
            });
        }
        if alpha == 1.0 && c > 0.0 {
            // the classical damped oscillator: closed form, no cut
            let d = Damped::new(m, c, k);
            let zeros = d.zeros();
            return Ok(Green {
                params: p,
                shape,
                zeros,
                poles: Vec::new(),
                residues: vec![Vec::new(); 5],
                zero_pole,
                cut: None,
                damped: Some(d),
                peak: std::sync::OnceLock::new(),
                series,
                t_switch,
                s_plus,
                strip: PI / 2.0,
            });
        }
        let z = roots::cut_zeros(&p)?;
        let strip = crate::cut::strip(&z);
        // zeros and residues from the zero refined at 128 bits: the zero as a double-double
        // (the phase Im(s)·t is reduced in double-double), the residues correctly rounded
        let pm = crate::mp::OscillatorMp::from_f64(&p);
        let mut poles = Vec::with_capacity(z.principal.len());
        let mut residues: Vec<Vec<Complex64>> = (0..5).map(|_| Vec::new()).collect();
        for zz in &z.principal {
            let (pole, res) = crate::mp::pole_f64(&pm, *zz)?;
            poles.push(pole);
            for (r, a) in residues.iter_mut().zip(res) {
                r.push(a);
            }
        }
        let zeros: Vec<Complex64> = poles.iter().map(Pole::value).collect();
        let kernels: Vec<Kernel> = if c == 0.0 {
            vec![Kernel::CaputoH]
        } else {
            Kernel::ALL.to_vec()
        };
        let scale = if zeros.is_empty() {
            // k = 0, α > 1: the modulus of the zero off the sheet, (c/m)^{1/(2−α)}
            (c / m).powf(1.0 / (2.0 - alpha))
        } else {
            zeros.iter().map(|s| s.norm()).fold(0.0, f64::max)
        };
        if CutRule::node_count(&shape, t_switch, scale, strip) > MAX_NODES {
            return Err(Error::NotConverged {
                what: "branch-cut quadrature",
                detail: format!(
                    "the f64 rule would need more than {MAX_NODES} nodes (nearest zero {strip:.1e} from the cut in arg s, alpha = {alpha}); use the arbitrary-precision path"
                ),
            });
        }
        let cut = CutRule::new(&shape, t_switch, scale, strip, &kernels, &gamma_f64);
        Ok(Green {
            params: p,
            shape,
            zeros,
            poles,
            residues,
            zero_pole,
            cut: Some(cut),
            damped: None,
            peak: std::sync::OnceLock::new(),
            series,
            t_switch,
            s_plus,
            strip,
        })
    }

    /// The zero `s₁` in the upper half of the principal sheet with the residues of `1/P` and
    /// of `s^{α−1}/P` there (`None` without a poles + cut form: `α = 1`, `c = k = 0`, or `k = 0`
    /// with `α > 1`).
    pub(crate) fn principal_pole(&self) -> Option<(Complex64, Complex64, Complex64)> {
        let s1 = *self.zeros.first()?;
        let res = *self.residues[Kernel::G.index()].first()?;
        let res_h = *self.residues[Kernel::CaputoH.index()].first()?;
        Some((s1, res, res_h))
    }

    /// The parameters.
    pub fn oscillator(&self) -> &Oscillator {
        &self.params
    }

    /// The principal-sheet zeros of `P` in the upper half-plane (one for `c > 0` or `k > 0`).
    ///
    /// # Accuracy
    /// Newton-polished f64 (within 4 ulps of the reference zero in the tests).
    ///
    /// # Examples
    /// ```
    /// use fracosc_green::{Green, Oscillator};
    /// let g = Green::new(Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4)?)?;
    /// assert!((g.zeros()[0].im - 21.4769412321771).abs() < 1e-12);
    /// assert!(g.t_max() > 1e10 && g.series_threshold() < 0.04 && g.cut_strip() > 1.3);
    /// # Ok::<(), fracosc_green::Error>(())
    /// ```
    ///
    /// # References
    /// docs/green.md, "Zeros".
    pub fn zeros(&self) -> &[Complex64] {
        &self.zeros
    }

    /// `s₊`, the positive root of `m s² = c s^α + k`: the series loses about `0.4343 s₊ t` digits.
    pub fn s_plus(&self) -> f64 {
        self.s_plus
    }

    /// Below this `t` the f64 evaluator sums the double series; above it, poles + cut.
    pub fn series_threshold(&self) -> f64 {
        self.t_switch
    }

    /// Distance of the nearest singularity of the cut integrand from the real `ln r` axis
    /// (`π − arg s₁` or less); small values mean a zero close to the cut and a finer rule.
    pub fn cut_strip(&self) -> f64 {
        self.strip
    }

    /// Largest `t` the f64 evaluator covers (about 10¹² / |s₁|).
    pub fn t_max(&self) -> f64 {
        self.cut.as_ref().map_or(f64::INFINITY, |c| c.t_max)
    }

    /// Evaluates `kernel` at `t`.
    ///
    /// `G(0) = 0`, `G'(0) = 1/m`, `G''(0) = 0`, `∫G(0) = 0`, `H(0) = 0`.
    ///
    /// # Errors
    /// [`Error::InvalidTime`] for `t < 0` or non-finite `t`; [`Error::TimeTooLarge`] beyond
    /// [`Green::t_max`] (and, for c = 0, beyond a phase `√(k/m)·t` of 10¹⁶); errors of
    /// [`crate::mp::eval`] where it is used.
    ///
    /// # Accuracy
    /// `|error| ≤ 1e-14 · max(|G(t)|, max|G|/100)` for every accepted parameter set and
    /// `t ≤ 50` (checked to t = 1000; differential tests against [`crate::mp::eval`]). Where
    /// f64 cannot hold that (a zero close to the cut, [`Green::cut_strip`] < 0.2, or heavy
    /// cancellation between the residues and the cut) the value is computed by
    /// [`crate::mp::eval`] at 17 digits (slower). Paper case (m=1, c=20, k=400, α=π/4),
    /// t ∈ [0, 50]: ≤ 6e-16·max|G| while G oscillates, ≤ 2e-15 relative in the tail.
    ///
    /// # Examples
    /// ```
    /// use fracosc_green::{Green, Kernel, Oscillator};
    /// let g = Green::new(Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4)?)?;
    /// let tail = g.eval(50.0, Kernel::G)?;
    /// assert!((tail / 2.145439264048592103295226846752260234421e-8 - 1.0).abs() < 1e-14);
    /// assert!(matches!(g.eval(-1.0, Kernel::G), Err(fracosc_green::Error::InvalidTime(_))));
    /// # Ok::<(), fracosc_green::Error>(())
    /// ```
    ///
    /// # References
    /// Hong, Kim & Wang (2006), Eqs. (17)–(20).
    pub fn eval(&self, t: f64, kernel: Kernel) -> Result<f64, Error> {
        let v = self.eval_f64(t, kernel)?;
        if v.is_finite() {
            return Ok(v);
        }
        // G and its kernels are bounded for t ≥ 0: a non-finite f64 value is a breakdown of
        // the f64 rule (extreme cancellation), never the answer; the verified rug path decides
        let pm = crate::mp::OscillatorMp::from_f64(&self.params);
        let tt = Float::with_val(53, t);
        let w = crate::mp::eval(&pm, &tt, kernel, 17, crate::mp::Method::PolesCut)?
            .value
            .to_f64();
        if w.is_finite() {
            Ok(w)
        } else {
            Err(Error::NotConverged {
                what: "f64 evaluation",
                detail: format!("a non-finite value at t = {t:?}"),
            })
        }
    }

    /// [`Green::eval`] before the final finiteness check.
    fn eval_f64(&self, t: f64, kernel: Kernel) -> Result<f64, Error> {
        if !(t.is_finite() && t >= 0.0) {
            return Err(Error::InvalidTime(format!("{t}")));
        }
        let (m, c, k, alpha) = (self.shape.m, self.shape.c, self.shape.k, self.shape.alpha);
        if t == 0.0 {
            return Ok(if kernel == Kernel::DG { 1.0 / m } else { 0.0 });
        }
        if c == 0.0 && kernel != Kernel::CaputoH {
            // the double-double phase √(k/m)·t is exact to ~1e-16 rad up to 1e16 rad
            if let Some(p) = self.poles.first()
                && p.im.hi * t > MAX_PHASE
            {
                return Err(Error::TimeTooLarge {
                    t,
                    max: MAX_PHASE / p.im.hi,
                });
            }
            return Ok(classical(m, k, t, kernel, self.poles.first()));
        }
        if c == 0.0 && k == 0.0 {
            return Ok(t.powf(2.0 - alpha) / (m * gamma_f64(3.0 - alpha)));
        }
        if t < self.t_switch {
            let v =
                self.series.get_or_init(|| SeriesF64::all(&self.params))[kernel.index()].eval(t);
            return match v {
                // rows that decay slowly (α near 2): the verified path decides
                Err(Error::NotConverged { .. }) => self.raised(t, kernel),
                other => other,
            };
        }
        if let Some(d) = &self.damped
            && d.phase(t) > MAX_PHASE
        {
            return Err(Error::TimeTooLarge {
                t,
                max: MAX_PHASE / d.phase(1.0),
            });
        }
        if let Some(cut) = &self.cut
            && t > cut.t_max
        {
            return Err(Error::TimeTooLarge { t, max: cut.t_max });
        }
        let (v, abs) = self.parts(t, kernel)?;
        let peak = self.peak.get_or_init(|| self.peaks());
        if self.strip < STRIP_F64
            || (k == 0.0 && alpha > 1.0 && matches!(kernel, Kernel::G | Kernel::IntegralG))
            || abs.is_nan()
            || abs > CANCEL_LIMIT * v.abs().max(peak[kernel.index()] / 100.0)
        {
            // a zero close to the cut (the f64 rule is then off by up to 1e-13 relative), the
            // residues and the cut cancel (∫G with a small k), or the cut density's leading
            // power r^{d−α} is not integrable (k = 0, α > 1: the subtraction cancels, 1e-13
            // measured): f64 cannot hold the contract; redo at raised precision
            return self.raised(t, kernel);
        }
        Ok(v)
    }

    /// The value through the verified arbitrary-precision path at 17 digits.
    fn raised(&self, t: f64, kernel: Kernel) -> Result<f64, Error> {
        let pm = crate::mp::OscillatorMp::from_f64(&self.params);
        let tt = Float::with_val(53, t);
        Ok(
            crate::mp::eval(&pm, &tt, kernel, 17, crate::mp::Method::PolesCut)?
                .value
                .to_f64(),
        )
    }

    /// Poles + cut (or the closed form at α = 1) at `t ≥ t_switch` and the sum of the absolute
    /// values of the parts.
    fn parts(&self, t: f64, kernel: Kernel) -> Result<(f64, f64), Error> {
        if let Some(d) = &self.damped {
            return Ok(d.eval(t, kernel));
        }
        let cut = self
            .cut
            .as_ref()
            .ok_or_else(|| Error::RootFinding("no cut rule".into()))?;
        Ok(self.poles_cut(t, kernel, cut))
    }

    /// Residues + pole at zero + cut at `t ≥ t_switch`, and the sum of the absolute values of
    /// the parts.
    fn poles_cut(&self, t: f64, kernel: Kernel, cut: &CutRule) -> (f64, f64) {
        let zp = self.zero_pole[kernel.index()];
        let mut v = zp;
        let mut abs = zp.abs();
        for (s, a) in self.poles.iter().zip(&self.residues[kernel.index()]) {
            let x = s.term(*a, t);
            v += x;
            abs += 2.0 * a.norm() * (s.re.hi * t).exp();
        }
        let (cv, ca) = cut.eval(kernel, t);
        (v + cv, abs + ca)
    }

    /// `max |value|` per kernel over a log grid of `t ∈ [t_switch, 10⁴ t_switch]` (poles + cut
    /// without the cancellation check), the scale the cancellation check compares with.
    fn peaks(&self) -> [f64; 5] {
        let mut out = [0.0; 5];
        let t_max = match (&self.cut, &self.damped) {
            (Some(cut), _) => cut.t_max,
            (None, Some(_)) => f64::INFINITY,
            _ => return out,
        };
        let t0 = self.t_switch.min(t_max);
        for kern in Kernel::ALL {
            let mut best = 0.0f64;
            for i in 0..=64 {
                let t = t0 * 10f64.powf(f64::from(i) / 16.0);
                if t > t_max {
                    break;
                }
                let Ok((v, _)) = self.parts(t, kern) else {
                    break;
                };
                if v.is_finite() {
                    best = best.max(v.abs());
                }
            }
            out[kern.index()] = best;
        }
        out
    }

    /// Evaluates `kernel` at every `t` of `ts`.
    ///
    /// # Errors
    /// As [`Green::eval`], for the first failing `t`.
    ///
    /// # Accuracy
    /// Identical, bit for bit, to calling [`Green::eval`] on each `t`, whatever the thread count.
    ///
    /// # Examples
    /// ```
    /// use fracosc_green::{Green, Kernel, Parallelism, Oscillator};
    /// let g = Green::new(Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4)?)?;
    /// let ts = [0.0, 0.5, 1.0, 2.0];
    /// let a = g.eval_batch(&ts, Kernel::G, Parallelism::Sequential)?;
    /// let b = g.eval_batch(&ts, Kernel::G, Parallelism::Rayon)?;
    /// assert_eq!(a, b);
    /// # Ok::<(), fracosc_green::Error>(())
    /// ```
    ///
    /// # References
    /// See [`Green::eval`].
    pub fn eval_batch(
        &self,
        ts: &[f64],
        kernel: Kernel,
        par: Parallelism,
    ) -> Result<Vec<f64>, Error> {
        match par {
            Parallelism::Sequential => ts.iter().map(|&t| self.eval(t, kernel)).collect(),
            Parallelism::Rayon => ts
                .par_iter()
                .with_min_len(64)
                .map(|&t| self.eval(t, kernel))
                .collect(),
        }
    }
}

/// Classical oscillator (`c = 0`) in closed form; `pole` is the zero `i√(k/m)` as a
/// double-double, whose phase `√(k/m)·t` is reduced modulo 2π in double-double.
fn classical(m: f64, k: f64, t: f64, kernel: Kernel, pole: Option<&Pole>) -> f64 {
    let Some(pole) = pole.filter(|_| k > 0.0) else {
        return match kernel {
            Kernel::IntegralG => t * t / (2.0 * m),
            Kernel::G => t / m,
            Kernel::DG => 1.0 / m,
            _ => 0.0,
        };
    };
    let w = pole.im.hi;
    let ((sn, cs), (sh, _)) = pole.sin_cos_phase(t);
    match kernel {
        Kernel::IntegralG => 2.0 * sh * sh / k,
        Kernel::G => sn / (m * w),
        Kernel::DG => cs / m,
        _ => -w * sn / m,
    }
}

/// Γ(x) for x > 0 to full f64 accuracy (through MPFR).
pub(crate) fn gamma_f64(x: f64) -> f64 {
    Float::with_val(64, x).gamma().to_f64()
}

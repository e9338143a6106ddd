//! Residues at the principal-sheet zero refined at raised precision plus the branch-cut
//! integral by a self-checking trapezoid rule in `ln r` (error from the rule of twice the step).

use super::*;

/// Residues + branch cut at arbitrary precision.
pub(super) fn poles_cut_mp(
    p: &OscillatorMp,
    ap: &Oscillator,
    t: &Float,
    kernel: Kernel,
    digits: u32,
) -> Result<MpValue, Error> {
    let zeros = roots::cut_zeros(ap)?;
    let strip = cut::strip(&zeros);
    let shape = Shape::new(ap.m(), ap.c(), ap.k(), ap.alpha());
    let tf = t.to_f64();
    let tol = 10f64.powf(-f64::from(digits) - 1.0);
    let largest = zeros
        .principal
        .iter()
        .map(|z| z.re.exp())
        .fold(0.0, f64::max);
    let mut extra_digits = if largest > 0.0 {
        2.0 + (1.0 / (tf * largest)).log10().max(0.0)
    } else {
        2.0
    };
    let mut h_div = 1.0;
    let mut previous: Option<Float> = None;
    let mut spent = 0.0;
    let mut cost = 0.0;
    let work = |dd: f64, h_div: f64| {
        let bits = bits_for(dd) as f64 + 32.0;
        cut_plan(&shape, kernel, tf, dd, strip, h_div).nf * cut_work_per_node(bits)
    };
    for attempt in 1..=8 {
        let dd = f64::from(digits) + extra_digits;
        let prec64 = u64::from(bits_for(dd)) + 32;
        if prec64 > MAX_BITS {
            return Err(Error::PrecisionCap {
                needed: prec64,
                cap: MAX_BITS,
            });
        }
        let this = work(dd, h_div);
        if spent + this > WORK_BUDGET {
            // the largest digit count whose first attempt fits half the budget
            let extra = dd - f64::from(digits);
            let (mut lo, mut hi) = (0u32, digits);
            while hi - lo > 1 {
                let mid = (lo + hi) / 2;
                if work(f64::from(mid) + extra, 1.0) <= 0.5 * WORK_BUDGET {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            return Err(Error::TooExpensive {
                what: "the poles + branch-cut quadrature",
                t: t.to_f64().to_string(),
                digits,
                estimate: spent + this,
                budget: WORK_BUDGET,
                max_digits: lo,
            });
        }
        spent += this;
        let prec = prec64 as u32;
        // residues
        let mut res = fl(prec, 0u32);
        let mut res_abs = 0.0f64;
        for z0 in &zeros.principal {
            let z = refine_zero(p, *z0, prec)?;
            let (a, s) = residue_coef(p, &z, kernel, prec);
            let st = Complex::with_val(prec, &s * t);
            let e = Complex::with_val(prec, st.exp_ref());
            let term = Complex::with_val(prec, &a * &e);
            let re = fl(prec, term.real()) * 2u32;
            res_abs += re.to_f64().abs().max(2.0 * fl(64, term.abs_ref()).to_f64());
            res += re;
        }
        // pole at zero
        let zp = if !p.k.is_zero() && kernel == Kernel::IntegralG {
            fl(prec, 1u32) / fl(prec, &p.k)
        } else if p.k.is_zero() && kernel == Kernel::CaputoH {
            fl(prec, 1u32) / fl(prec, &p.c)
        } else {
            fl(prec, 0u32)
        };
        let cutv = cut_mp(p, &shape, t, kernel, prec, dd, strip, h_div)?;
        cost += ATTEMPT_COST + cutv.cost;
        let total = fl(prec, &res + &zp) + &cutv.value;
        let scale = res_abs + zp.to_f64().abs() + cutv.abs_scale;
        let tot = total.to_f64().abs();
        let lost = if tot > 0.0 {
            (scale / tot).log10().max(0.0)
        } else {
            f64::INFINITY
        };
        let round_rel = scale / tot * 2f64.powf(-f64::from(prec) + 12.0);
        let rel = cutv.err / tot + round_rel;
        if rel <= tol && lost.is_finite() && lost > 6.0 {
            // heavy cancellation: confirm with a second evaluation at more digits
            if let Some(prev) = &previous {
                let diff = fl(64, fl(prec, prev - &total).abs_ref()).to_f64() / tot;
                if diff <= tol {
                    return Ok(MpValue {
                        value: total,
                        method_used: Method::PolesCut,
                        diagnostics: Diagnostics {
                            terms: cutv.nodes,
                            working_bits: prec,
                            error_estimate: rel.max(diff),
                            digits_lost: lost,
                            attempts: attempt,
                            cost,
                        },
                    });
                }
            }
            previous = Some(total);
            extra_digits += lost + 10.0;
            continue;
        }
        if rel <= tol && lost.is_finite() {
            return Ok(MpValue {
                value: total,
                method_used: Method::PolesCut,
                diagnostics: Diagnostics {
                    terms: cutv.nodes,
                    working_bits: prec,
                    error_estimate: rel,
                    digits_lost: lost,
                    attempts: attempt,
                    cost,
                },
            });
        }
        if !cutv.converged {
            h_div *= 2.0;
        }
        if lost.is_finite() {
            extra_digits = extra_digits.max(lost + 3.0);
        } else {
            extra_digits += 20.0;
        }
        if cutv.converged && cutv.err / tot > tol {
            extra_digits += ((cutv.err / tot) / tol).log10() + 2.0;
        }
    }
    Err(Error::NotConverged {
        what: "poles + branch cut",
        detail: format!("target 1e{} not met", -(i64::from(digits)) - 1),
    })
}

/// A principal-sheet zero for the f64 evaluator: `s = e^z` refined at 128 bits and split into
/// double-doubles, and the residue factors `s^d / P'(s)` of the five kernels, correctly rounded.
pub(crate) fn pole_f64(
    p: &OscillatorMp,
    z0: num_complex::Complex64,
) -> Result<(crate::pole::Pole, [num_complex::Complex64; 5]), Error> {
    let prec = 128;
    let z = refine_zero(p, z0, prec)?;
    let split = |x: &Float| {
        let hi = x.to_f64();
        let lo = Float::with_val(prec, x - hi).to_f64();
        crate::pole::Dd { hi, lo }
    };
    let s = Complex::with_val(prec, z.exp_ref());
    let pole = crate::pole::Pole {
        re: split(s.real()),
        im: split(s.imag()),
    };
    let mut res = [num_complex::Complex64::new(0.0, 0.0); 5];
    for (r, kern) in res.iter_mut().zip(Kernel::ALL) {
        let (a, _) = residue_coef(p, &z, kern, prec);
        *r = num_complex::Complex64::new(a.real().to_f64(), a.imag().to_f64());
    }
    if !(pole.re.hi.is_finite()
        && pole.im.hi.is_finite()
        && res.iter().all(|a| a.norm().is_finite()))
    {
        return Err(Error::RootFinding(format!(
            "the zero {z0} or its residue is outside the f64 range"
        )));
    }
    Ok((pole, res))
}

/// Newton's method for `f(z) = m e^{2z} + c e^{αz} + k` at precision `prec` from an f64 zero.
pub(super) fn refine_zero(
    p: &OscillatorMp,
    z0: num_complex::Complex64,
    prec: u32,
) -> Result<Complex, Error> {
    let m = fl(prec, &p.m);
    let c = fl(prec, &p.c);
    let k = fl(prec, &p.k);
    let a = fl(prec, &p.alpha);
    let mut z = Complex::with_val(prec, (z0.re, z0.im));
    if p.k.is_zero() {
        // closed form (ln(c/m) + iπ)/(2−α)
        let re = fl(prec, fl(prec, &c / &m).ln_ref());
        let im = fl(prec, Constant::Pi);
        return Ok(Complex::with_val(prec, (re, im)) / fl(prec, 2u32 - &a));
    }
    if p.c.is_zero() {
        let re = fl(prec, fl(prec, &k / &m).ln_ref()) / 2u32;
        let im = fl(prec, Constant::Pi) / 2u32;
        return Ok(Complex::with_val(prec, (re, im)));
    }
    for _ in 0..200 {
        let e2 = Complex::with_val(prec, Complex::with_val(prec, &z * 2u32).exp_ref());
        let ea = Complex::with_val(prec, Complex::with_val(prec, &z * &a).exp_ref());
        let f = Complex::with_val(prec, &e2 * &m) + Complex::with_val(prec, &ea * &c) + &k;
        let df = Complex::with_val(prec, &e2 * &m) * 2u32 + Complex::with_val(prec, &ea * &c) * &a;
        let dz = Complex::with_val(prec, &f / &df);
        z -= &dz;
        let dzn = fl(64, dz.abs_ref()).to_f64();
        let zn = fl(64, z.abs_ref()).to_f64();
        if dzn <= 2f64.powf(-f64::from(prec) / 2.0 - 4.0) * (1.0 + zn) {
            // quadratic convergence: the next step is below 2^{-prec}
            let e2 = Complex::with_val(prec, Complex::with_val(prec, &z * 2u32).exp_ref());
            let ea = Complex::with_val(prec, Complex::with_val(prec, &z * &a).exp_ref());
            let f = Complex::with_val(prec, &e2 * &m) + Complex::with_val(prec, &ea * &c) + &k;
            let df =
                Complex::with_val(prec, &e2 * &m) * 2u32 + Complex::with_val(prec, &ea * &c) * &a;
            z -= Complex::with_val(prec, &f / &df);
            return Ok(z);
        }
    }
    Err(Error::RootFinding(
        "Newton's method did not converge at high precision".into(),
    ))
}

/// `(s^d / P'(s), s)` for `z = ln s`.
pub(super) fn residue_coef(
    p: &OscillatorMp,
    z: &Complex,
    kernel: Kernel,
    prec: u32,
) -> (Complex, Complex) {
    let a = fl(prec, &p.alpha);
    let d = crate::series::kernel_exponent_mp(kernel, &a);
    let s = Complex::with_val(prec, z.exp_ref());
    let sam1 = Complex::with_val(
        prec,
        Complex::with_val(prec, z * fl(prec, &a - 1u32)).exp_ref(),
    );
    let dp =
        Complex::with_val(prec, &s * fl(prec, &p.m)) * 2u32 + sam1 * fl(prec, fl(prec, &p.c) * &a);
    let sd = Complex::with_val(prec, Complex::with_val(prec, z * &d).exp_ref());
    (sd / dp, s)
}

pub(super) struct CutValue {
    pub(super) value: Float,
    pub(super) abs_scale: f64,
    pub(super) err: f64,
    pub(super) nodes: u64,
    pub(super) converged: bool,
    /// Modelled time (see [`Diagnostics::cost`]).
    pub(super) cost: f64,
}

/// The cut integral `∫_0^∞ e^{−rt} W_d(r) dr` at precision `prec`, aiming at `dd` digits:
/// trapezoid in `u = ln r` with subtraction of the slow small-`r` terms; the error is estimated
/// from the rule with twice the step (the error of a geometrically convergent trapezoid rule
/// squares when the step halves).
#[allow(clippy::too_many_arguments)]
pub(super) fn cut_mp(
    p: &OscillatorMp,
    shape: &Shape,
    t: &Float,
    kernel: Kernel,
    prec: u32,
    dd: f64,
    strip: f64,
    h_div: f64,
) -> Result<CutValue, Error> {
    let tf = t.to_f64();
    let af = shape.alpha;
    let d_f = kernel.exponent(af);
    let plan = cut_plan(shape, kernel, tf, dd, strip, h_div);
    let CutPlan {
        all_terms,
        sub_count,
        h,
        u_lo,
        nf,
    } = plan;
    let sigma = cut::subtraction_sigma(shape);
    let _ = d_f;
    if nf.is_nan() || nf > MAX_CUT_NODES {
        return Err(Error::NotConverged {
            what: "branch-cut quadrature",
            detail: format!(
                "a zero lies within {strip:.1e} of the cut: more than {MAX_CUT_NODES:e} nodes needed"
            ),
        });
    }
    let n = nf as u64;
    // a leading term r^a with a + 1 < 0 (k = 0, d = −1) is subtracted from a larger W at
    // small r: carry the bits that this cancellation costs
    let cancel_bits = match all_terms.first() {
        Some(&(_, a0, _)) if a0 + 1.0 < 0.0 => {
            // log2 of 1/(r_lo · min(max(t, 1/σ), 1/r_lo)), at least 0
            let x = u_lo + tf.max(1.0 / sigma).ln().min(-u_lo);
            (-(a0 + 1.0) * (-x).max(0.0) / LN_2)
                .ceil()
                .min(MAX_BITS as f64) as u32
                + 8
        }
        _ => 0,
    };
    let gp64 = u64::from(prec) + 16 + u64::from(64 - n.leading_zeros()) + u64::from(cancel_bits);
    if gp64 > MAX_BITS {
        return Err(Error::PrecisionCap {
            needed: gp64,
            cap: MAX_BITS,
        });
    }
    let gp = gp64 as u32;
    let m = fl(gp, &p.m);
    let c = fl(gp, &p.c);
    let k = fl(gp, &p.k);
    let alpha = fl(gp, &p.alpha);
    let pi = fl(gp, Constant::Pi);
    let ap = fl(gp, &alpha * &pi);
    let (sin_ap, cos_ap) = ap.sin_cos(fl(gp, 0u32));
    let tt = fl(gp, t);
    let hh = fl(gp, h);
    let ul = fl(gp, u_lo);
    let mut r = fl(gp, ul.exp_ref());
    let qr = fl(gp, hh.exp_ref());
    let mut ra = fl(gp, fl(gp, &ul * &alpha).exp_ref());
    let qa = fl(gp, fl(gp, &hh * &alpha).exp_ref());
    // subtracted terms at high precision: b and r^a recurrences
    let dmp = crate::series::kernel_exponent_mp(kernel, &alpha);
    let terms_mp = expansion_terms_mp(p, &dmp, gp, sub_count, shape);
    let mut pw: Vec<Float> = terms_mp
        .iter()
        .map(|(_, a, _)| fl(gp, fl(gp, &ul * a).exp_ref()))
        .collect();
    let qw: Vec<Float> = terms_mp
        .iter()
        .map(|(_, a, _)| fl(gp, fl(gp, &hh * a).exp_ref()))
        .collect();
    let sig = fl(gp, sigma);
    let mut even = fl(gp, 0u32);
    let mut odd = fl(gp, 0u32);
    let mut abs_sum = 0.0f64;
    let mut tmp = fl(gp, 0u32);
    let mut w = fl(gp, 0u32);
    use rug::Assign;
    for i in 0..n {
        // W_d(r)
        let mr2k = fl(gp, r.square_ref()) * &m + &k;
        let cra = fl(gp, &c * &ra);
        let re = fl(gp, &cra * &cos_ap) + &mr2k;
        let im = fl(gp, &cra * &sin_ap);
        let den = fl(gp, re.square_ref()) + fl(gp, im.square_ref());
        match kernel.int_exponent() {
            Some(dint) => {
                w.assign(&im / &den);
                match dint {
                    -1 => {
                        w /= &r;
                        w = -w;
                    }
                    0 => {}
                    1 => {
                        w *= &r;
                        w = -w;
                    }
                    _ => {
                        w *= &r;
                        w *= &r;
                    }
                }
                w *= &sin_ap;
                w /= &sin_ap;
            }
            None => {
                w.assign(&mr2k * &sin_ap);
                w /= &den;
                w *= &ra;
                w /= &r;
            }
        }
        w /= &pi;
        if !terms_mp.is_empty() {
            let mut s = fl(gp, 0u32);
            for ((b, _, _), pwi) in terms_mp.iter().zip(&pw) {
                tmp.assign(b * pwi);
                s += &tmp;
            }
            // damping e^{−σr} Σ_{l ≤ L} (σr)^l/l!
            let x = fl(gp, &sig * &r);
            let mut poly = fl(gp, 1u32);
            let mut pl = fl(gp, 1u32);
            for l in 1..=cut::SUB_ORDER as u32 {
                pl *= &x;
                pl /= l;
                poly += &pl;
            }
            tmp.assign(-&x);
            tmp.exp_mut();
            s *= &tmp;
            s *= &poly;
            w -= &s;
        }
        tmp.assign(&r * &tt);
        tmp = -tmp;
        tmp.exp_mut();
        w *= &tmp;
        w *= &r;
        abs_sum += w.to_f64().abs();
        if i % 2 == 0 {
            even += &w;
        } else {
            odd += &w;
        }
        r *= &qr;
        ra *= &qa;
        for (pwi, qwi) in pw.iter_mut().zip(&qw) {
            *pwi *= qwi;
        }
    }
    let t_h = fl(gp, &even + &odd) * &hh;
    let t_2h = fl(gp, &even * 2u32) * &hh;
    // add back the subtracted terms: Σ b Γ(a+1) (t+σ)^{−a−1}
    let mut closed = fl(gp, 0u32);
    let ts = fl(gp, &tt + &sig);
    for (_, a, bhat) in &terms_mp {
        // b Γ(a1) = (−1)^{l+1} π b̂ / Γ(1 − a1), a1 = a + l + 1 (entire in a: a term with an
        // integer exponent gives the residue of a pole at s = 0)
        let mut coef = -fl(gp, bhat * &pi);
        for l in 0..=cut::SUB_ORDER as u32 {
            if l > 0 {
                coef *= &sig;
                coef /= l;
                coef = -coef;
            }
            let a1 = fl(gp, a + (l + 1));
            let one_minus = fl(gp, 1u32 - &a1);
            let rg = if one_minus <= 0 && one_minus.is_integer() {
                fl(gp, 0u32)
            } else {
                fl(gp, 1u32) / fl(gp, one_minus.gamma_ref())
            };
            let pwr = fl(gp, (&ts).pow(&fl(gp, -&a1)));
            closed += fl(gp, &coef * &rg) * pwr;
        }
    }
    let diff = fl(gp, &t_h - &t_2h).to_f64().abs();
    let scale = abs_sum * h + closed.to_f64().abs();
    let converged = diff <= 1e-3 * scale;
    let err = if converged {
        10.0 * diff * diff / scale.max(f64::MIN_POSITIVE)
    } else {
        f64::INFINITY
    };
    let mut value = t_h + closed;
    value.set_prec(prec);
    Ok(CutValue {
        value,
        abs_scale: scale,
        err,
        nodes: n,
        converged,
        cost: n as f64
            * (CUT_NODE_COST + CUT_SUB_TERM_COST * sub_count as f64)
            * limbs_sq(f64::from(gp)),
    })
}

/// The first `count` terms `(b, a)` of the small-`r` expansion of `W_d`, in the order of
/// [`cut::expansion_terms`], at precision `prec`: `(b, a, b̂)` with `b = b̂ sin(πa)`.
pub(super) fn expansion_terms_mp(
    p: &OscillatorMp,
    d: &Float,
    prec: u32,
    count: usize,
    shape: &Shape,
) -> Vec<(Float, Float, Float)> {
    let mut out = Vec::new();
    if count == 0 {
        return out;
    }
    let m = fl(prec, &p.m);
    let c = fl(prec, &p.c);
    let k = fl(prec, &p.k);
    let alpha = fl(prec, &p.alpha);
    let pi = fl(prec, Constant::Pi);
    let df = d.to_f64();
    if !p.k.is_zero() {
        'outer: for j in 0..400u32 {
            let a0f = df + shape.alpha * f64::from(j);
            if a0f + 1.0 >= SUBTRACT_BELOW {
                break;
            }
            if (df.fract() == 0.0 && j == 0) || (p.c.is_zero() && j > 0) {
                continue;
            }
            let arg = fl(prec, &alpha * j) + d;
            let sn = fl(prec, arg.sin_pi_ref());
            let mut n = 0u32;
            while a0f + 2.0 * f64::from(n) + 1.0 < SUBTRACT_BELOW {
                let mut binom = Float::with_val(prec, 1u32);
                for i in 0..j {
                    binom *= j + n - i;
                    binom /= i + 1;
                }
                let mut bhat = binom * fl(prec, (&c).pow(j)) * fl(prec, (&m).pow(n))
                    / fl(prec, (&k).pow(j + n + 1))
                    / &pi;
                if (j + n) % 2 == 0 {
                    bhat = -bhat;
                }
                let b = fl(prec, &bhat * &sn);
                let a = fl(prec, &arg + 2 * n);
                out.push((b, a, bhat));
                if out.len() == count {
                    break 'outer;
                }
                n += 1;
            }
        }
    } else {
        for n in 0..400u32 {
            let a = fl(prec, d - &alpha) + fl(prec, fl(prec, 2u32 - &alpha) * n);
            if a.to_f64() + 1.0 >= SUBTRACT_BELOW {
                break;
            }
            let arg = fl(prec, &alpha * (n + 1)) - d;
            let sn = fl(prec, arg.sin_pi_ref());
            if n == 0 && df.fract() != 0.0 {
                continue;
            }
            let ratio = fl(prec, &m / &c);
            let mut bhat = fl(prec, (&ratio).pow(n)) / (fl(prec, &pi * &c));
            if n % 2 == 1 {
                bhat = -bhat;
            }
            let b = fl(prec, &bhat * &sn);
            // sin(π(α(n+1) − d)) = −sin(πa)
            out.push((b, a, -bhat));
            if out.len() == count {
                break;
            }
        }
    }
    out
}

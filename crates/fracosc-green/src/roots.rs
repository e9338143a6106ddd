//! Zeros of `P(s) = m s² + c s^α + k` in the logarithmic variable `z = ln s`, located by the
//! argument principle and polished by Newton's method (f64).
//!
//! With `z = ln s`, `f(z) = m e^{2z} + c e^{αz} + k` is entire. The principal sheet of `s^α`
//! is the strip `|Im z| < π`; the branch cut (negative real `s`) is `Im z = ±π`. Zeros of `P`
//! on the principal sheet satisfy `ρ_min ≤ |s| ≤ s₊` with `m ρ_min² + c ρ_min^α = k` and
//! `m s₊² = c s₊^α + k`, so every zero lies in a bounded rectangle of the z-plane.

use crate::{Error, Oscillator};
use num_complex::Complex64;
use std::f64::consts::PI;

/// `f(z)` and `f'(z)`.
pub(crate) fn fz(p: &Oscillator, z: Complex64) -> (Complex64, Complex64) {
    let e2 = (2.0 * z).exp();
    let ea = (p.alpha() * z).exp();
    let f = p.m() * e2 + p.c() * ea + p.k();
    let df = 2.0 * p.m() * e2 + p.c() * p.alpha() * ea;
    (f, df)
}

/// The positive root `s₊` of `m s² = c s^α + k`: the growth rate `e^{s₊t}` of the double
/// series' absolute sum (about `0.4343 s₊ t` digits cancel), the one used by every precision
/// plan.
///
/// # Accuracy
/// Bisection in `ln s` to `1e-15` relative.
///
/// # Examples
/// ```
/// use fracosc_green::{Oscillator, s_plus};
/// let p = Oscillator::new(1.0, 0.0, 4.0, 0.5)?;
/// assert!((s_plus(&p) - 2.0).abs() < 1e-14);
/// # Ok::<(), fracosc_green::Error>(())
/// ```
pub fn s_plus(p: &Oscillator) -> f64 {
    // g(x) = m e^{2x} − c e^{αx} − k is increasing where it crosses zero; bisection in x = ln s.
    let g = |x: f64| p.m() * (2.0 * x).exp() - p.c() * (p.alpha() * x).exp() - p.k();
    bisect_log(g)
}

/// `ln ρ_min` of the root `ρ_min` of `m ρ² + c ρ^α = k` (−∞ when k = 0), finite even where `ρ_min` itself underflows (small α, small
/// k/c: `ρ_min ≈ (k/c)^{1/α}`).
pub(crate) fn ln_rho_min(p: &Oscillator) -> f64 {
    if p.k() == 0.0 {
        return f64::NEG_INFINITY;
    }
    let g = |x: f64| p.m() * (2.0 * x).exp() + p.c() * (p.alpha() * x).exp() - p.k();
    bisect_x(g)
}

/// `ln s₊`, finite even where `s₊` itself overflows (α near 2: `s₊ ≈ (c/m)^{1/(2−α)}`).
pub(crate) fn ln_s_plus(p: &Oscillator) -> f64 {
    let g = |x: f64| p.m() * (2.0 * x).exp() - p.c() * (p.alpha() * x).exp() - p.k();
    bisect_x(g)
}

/// Bisection for the sign change of an increasing-at-root function of `x = ln s`.
fn bisect_log(g: impl Fn(f64) -> f64) -> f64 {
    bisect_x(g).exp()
}

/// The same, returning `x = ln s`.
fn bisect_x(g: impl Fn(f64) -> f64) -> f64 {
    let (mut lo, mut hi) = (-1.0f64, 1.0f64);
    while g(lo) > 0.0 && lo > -700.0 {
        lo *= 2.0;
    }
    while g(hi) < 0.0 && hi < 700.0 {
        hi *= 2.0;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if g(mid) > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
        if hi - lo <= 1e-15 * (1.0 + hi.abs()) {
            break;
        }
    }
    0.5 * (lo + hi)
}

/// A rectangle `[x1, x2] × [y1, y2]` of the z-plane.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Rect {
    pub x1: f64,
    pub x2: f64,
    pub y1: f64,
    pub y2: f64,
}

/// `f(z)` times the positive factor `e^{−2 max(Re z, 0)}`: the same argument, and no overflow
/// where `|s| = e^{Re z}` is far beyond `1` (e.g. `s₊ ≈ c^{1/(2−α)}` for α near 2).
fn f_scaled(p: &Oscillator, z: Complex64) -> Complex64 {
    let sh = z.re.max(0.0);
    let e2 = (2.0 * z - 2.0 * sh).exp();
    let ea = (p.alpha() * z - 2.0 * sh).exp();
    p.m() * e2 + p.c() * ea + p.k() * (-2.0 * sh).exp()
}

/// Change of `arg f` from `za` to `zb`, refined until each step turns by less than 0.25 rad.
fn arg_change(
    p: &Oscillator,
    za: Complex64,
    zb: Complex64,
    fa: Complex64,
    fb: Complex64,
    depth: u32,
) -> Result<f64, Error> {
    let d = (fb / fa).arg();
    let zm = 0.5 * (za + zb);
    let fm = f_scaled(p, zm);
    let d1 = (fm / fa).arg();
    let d2 = (fb / fm).arg();
    if d.abs() < 0.25 && (d1 + d2 - d).abs() < 1e-9 {
        return Ok(d);
    }
    if depth > 48 || fm.norm().is_nan() || fm.norm() == 0.0 {
        return Err(Error::RootFinding(format!(
            "argument principle: a zero lies on or too near the contour at z = {zm}"
        )));
    }
    Ok(arg_change(p, za, zm, fa, fm, depth + 1)? + arg_change(p, zm, zb, fm, fb, depth + 1)?)
}

/// Number of zeros of `f` inside `r` (argument principle along the boundary).
pub(crate) fn count_zeros(p: &Oscillator, r: Rect) -> Result<usize, Error> {
    let corners = [
        Complex64::new(r.x1, r.y1),
        Complex64::new(r.x2, r.y1),
        Complex64::new(r.x2, r.y2),
        Complex64::new(r.x1, r.y2),
    ];
    let mut total = 0.0;
    for side in 0..4 {
        let a = corners[side];
        let b = corners[(side + 1) % 4];
        let n = 32;
        let mut za = a;
        let mut fa = f_scaled(p, za);
        for i in 1..=n {
            let zb = a + (b - a) * (i as f64 / n as f64);
            let fb = f_scaled(p, zb);
            total += arg_change(p, za, zb, fa, fb, 0)?;
            za = zb;
            fa = fb;
        }
    }
    let w = total / (2.0 * PI);
    let n = w.round();
    if (w - n).abs() > 1e-6 || n < 0.0 {
        return Err(Error::RootFinding(format!(
            "argument principle gave a non-integer winding number {w}"
        )));
    }
    Ok(n as usize)
}

/// Newton's method on `f` from `z0`; `None` if it does not converge.
pub(crate) fn newton(p: &Oscillator, z0: Complex64) -> Option<Complex64> {
    let mut z = z0;
    for _ in 0..100 {
        let (f, df) = fz(p, z);
        if df.norm().is_nan() || df.norm() == 0.0 {
            return None;
        }
        let dz = f / df;
        let dz = if dz.norm() > 1.0 { dz / dz.norm() } else { dz };
        z -= dz;
        if !z.re.is_finite() || !z.im.is_finite() {
            return None;
        }
        if dz.norm() <= 4.0 * f64::EPSILON * (1.0 + z.norm()) {
            // one more step to settle the last bit
            let (f, df) = fz(p, z);
            return Some(z - f / df);
        }
    }
    None
}

fn inside(r: &Rect, z: Complex64) -> bool {
    z.re >= r.x1 && z.re <= r.x2 && z.im >= r.y1 && z.im <= r.y2
}

/// All zeros of `f` in `r` (each simple zero once), by recursive subdivision with the argument
/// principle and Newton polishing.
pub(crate) fn zeros_in_rect(p: &Oscillator, r: Rect) -> Result<Vec<Complex64>, Error> {
    let n = count_zeros(p, r)?;
    let mut out = Vec::new();
    zeros_rec(p, r, n, 0, &mut out)?;
    Ok(out)
}

fn zeros_rec(
    p: &Oscillator,
    r: Rect,
    n: usize,
    depth: u32,
    out: &mut Vec<Complex64>,
) -> Result<(), Error> {
    if n == 0 {
        return Ok(());
    }
    if n == 1 {
        let c = Complex64::new(0.5 * (r.x1 + r.x2), 0.5 * (r.y1 + r.y2));
        if let Some(z) = newton(p, c)
            && inside(&r, z)
        {
            out.push(z);
            return Ok(());
        }
    }
    if depth > 60 {
        return Err(Error::RootFinding(format!(
            "{n} zeros could not be separated near z = {}+{}i (multiple zero?)",
            r.x1, r.y1
        )));
    }
    // split the longer side, nudged off-centre so the new edge is unlikely to hit a zero
    let (a, b) = if r.x2 - r.x1 >= r.y2 - r.y1 {
        let xm = r.x1 + 0.4937 * (r.x2 - r.x1);
        (Rect { x2: xm, ..r }, Rect { x1: xm, ..r })
    } else {
        let ym = r.y1 + 0.4937 * (r.y2 - r.y1);
        (Rect { y2: ym, ..r }, Rect { y1: ym, ..r })
    };
    let na = count_zeros(p, a)?;
    let nb = n
        .checked_sub(na)
        .ok_or_else(|| Error::RootFinding("inconsistent zero counts".into()))?;
    zeros_rec(p, a, na, depth + 1, out)?;
    zeros_rec(p, b, nb, depth + 1, out)
}

/// The zeros that matter: those in the upper half of the principal sheet (`0 < Im z < π`) and
/// those just across the cut on the next sheet (`π < Im z < 3π/2`), which shape the cut
/// integrand.
#[derive(Debug, Clone)]
pub(crate) struct Zeros {
    /// `z = ln s` of the zeros with `0 < Im z < π`.
    pub principal: Vec<Complex64>,
    /// `z` of the zeros with `π < Im z < 3π/2`.
    pub next_sheet: Vec<Complex64>,
}

/// Locate the zeros of `P` for `c > 0` (`c = 0` is the classical oscillator, handled apart).
pub(crate) fn find_zeros(p: &Oscillator) -> Result<Zeros, Error> {
    let (m, c, alpha) = (p.m(), p.c(), p.alpha());
    if p.k() == 0.0 {
        // f(z) = e^{αz}(m e^{(2−α)z} + c): closed form, z = (ln(c/m) + iπ(2n+1))/(2−α).
        // for α ≥ 1 the first of them, Im z = π/(2−α) ≥ π, is off the principal sheet
        let x = (c / m).ln() / (2.0 - alpha);
        let mut principal = Vec::new();
        let mut next_sheet = Vec::new();
        for n in 0..4 {
            let y = f64::from(2 * n + 1) * PI / (2.0 - alpha);
            if y < PI {
                principal.push(Complex64::new(x, y));
            } else if y < 1.5 * PI {
                next_sheet.push(Complex64::new(x, y));
            }
        }
        return Ok(Zeros {
            principal,
            next_sheet,
        });
    }
    let x1 = ln_rho_min(p) - 0.37;
    let x2 = ln_s_plus(p) + 0.41;
    let principal = zeros_in_rect(
        p,
        Rect {
            x1,
            x2,
            y1: 0.0,
            y2: PI,
        },
    )?;
    let next_sheet = zeros_in_rect(
        p,
        Rect {
            x1,
            x2,
            y1: PI,
            y2: 1.5 * PI - 0.013,
        },
    )?;
    Ok(Zeros {
        principal,
        next_sheet,
    })
}

/// The zeros the poles + cut representation needs (`α ≠ 1`), with their count checked: one in
/// the upper half of the principal sheet, none for `k = 0` with `α > 1` (its zero
/// `(ln(c/m) + iπ)/(2 − α)` has left the sheet); `c = 0` gives the classical `i√(k/m)`.
pub(crate) fn cut_zeros(p: &Oscillator) -> Result<Zeros, Error> {
    let z = if p.c() == 0.0 {
        Zeros {
            principal: vec![Complex64::new(0.5 * (p.k() / p.m()).ln(), PI / 2.0)],
            next_sheet: Vec::new(),
        }
    } else {
        find_zeros(p)?
    };
    let expected = usize::from(p.k() > 0.0 || p.alpha() < 1.0);
    if z.principal.len() != expected {
        return Err(Error::RootFinding(format!(
            "expected {expected} zero(s) in the upper half of the principal sheet, found {}",
            z.principal.len()
        )));
    }
    Ok(z)
}

/// Number of zeros of `P(s) = m s² + c s^α + k` in the upper half of the principal sheet
/// (`0 < arg s < π`), counted by the argument principle.
///
/// For `c > 0`, `k > 0` and `α ≠ 1` this is always 1: the zeros cannot cross the cut (there
/// `Im P = c r^α sin(απ) ≠ 0`) nor leave the annulus `ρ_min ≤ |s| ≤ s₊`, and at `c → 0` there is
/// exactly one (`i√(k/m)`); for `1 < α < 2` it lies in the left half-plane. For `k = 0` it is 1
/// when `α < 1` and 0 when `α > 1` (the zero `(c/m)^{1/(2−α)} e^{iπ/(2−α)}` is then off the
/// sheet). At `α = 1` (no cut) it is 1 when underdamped and 0 otherwise (both zeros real and
/// negative). The count is checked by the argument principle, not assumed.
///
/// # Errors
/// [`Error::RootFinding`] if the winding number cannot be computed reliably.
///
/// # Accuracy
/// Exact when it returns (the winding number is checked to be an integer within 1e-6).
///
/// # Examples
/// ```
/// use fracosc_green::{Oscillator, principal_zero_count};
/// let p = Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4)?;
/// assert_eq!(principal_zero_count(&p)?, 1);
/// # Ok::<(), fracosc_green::Error>(())
/// ```
///
/// # References
/// Argument principle; the zero for the paper's case is −5.2379 + 21.4769i.
pub fn principal_zero_count(p: &Oscillator) -> Result<usize, Error> {
    if p.c() == 0.0 {
        return Ok(usize::from(p.k() > 0.0));
    }
    if p.alpha() == 1.0 {
        return Ok(usize::from(p.c() * p.c() < 4.0 * p.m() * p.k()));
    }
    let x1 = if p.k() == 0.0 {
        (p.c() / p.m()).ln() / (2.0 - p.alpha()) - 2.0
    } else {
        ln_rho_min(p) - 0.37
    };
    let x2 = if p.k() == 0.0 {
        (p.c() / p.m()).ln() / (2.0 - p.alpha()) + 2.0
    } else {
        ln_s_plus(p) + 0.41
    };
    count_zeros(
        p,
        Rect {
            x1,
            x2,
            y1: 1e-300,
            y2: PI,
        },
    )
}

/// The principal-sheet zeros `s` of `P` in the upper half-plane (`0 < arg s < π`), f64.
///
/// # Errors
/// [`Error::RootFinding`] if they cannot be located, [`Error::InvalidParameter`] never (the
/// parameters are already valid).
///
/// # Accuracy
/// Newton-polished to a few ulps (checked against the reference pole in the tests).
///
/// # Examples
/// ```
/// use fracosc_green::{Oscillator, principal_zeros};
/// let p = Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4)?;
/// let z = principal_zeros(&p)?;
/// assert!((z[0].re + 5.23789959024583).abs() < 1e-12 && (z[0].im - 21.4769412321771).abs() < 1e-12);
/// # Ok::<(), fracosc_green::Error>(())
/// ```
///
/// # References
/// Paper Eq. (10); poles + branch-cut representation.
pub fn principal_zeros(p: &Oscillator) -> Result<Vec<Complex64>, Error> {
    if p.c() == 0.0 {
        return Ok(if p.k() > 0.0 {
            vec![Complex64::new(0.0, (p.k() / p.m()).sqrt())]
        } else {
            Vec::new()
        });
    }
    if p.alpha() == 1.0 {
        return Ok(crate::damped::Damped::new(p.m(), p.c(), p.k()).zeros());
    }
    let principal = if p.k() == 0.0 {
        find_zeros(p)?.principal
    } else {
        // the principal strip only (the next sheet's zeros matter to the cut rule, not here)
        zeros_in_rect(
            p,
            Rect {
                x1: ln_rho_min(p) - 0.37,
                x2: ln_s_plus(p) + 0.41,
                y1: 0.0,
                y2: PI,
            },
        )?
    };
    Ok(principal.iter().map(|z| z.exp()).collect())
}

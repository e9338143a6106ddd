//! Zeros of `det P(s)`, `P(s) = M s² + C s^α + K`, on the principal sheet: counted by the
//! argument principle in `z = ln s` and found by Newton's method on `ln det P` started from
//! the proportional approximation; `α = 1` (a matrix polynomial) by the companion matrix.

use crate::linalg::{Lu, dp_of, p_of};
use crate::{Error, Modes, System, sdof};
use faer::{Mat, c64};
use num_complex::Complex64;
use std::f64::consts::PI;

/// A rectangle `[x1, x2] × [y1, y2]` of the `z = ln s` plane.
#[derive(Debug, Clone, Copy)]
struct Rect {
    x1: f64,
    x2: f64,
    y1: f64,
    y2: f64,
}

impl Rect {
    fn contains(&self, z: Complex64) -> bool {
        z.re > self.x1 && z.re < self.x2 && z.im > self.y1 && z.im < self.y2
    }
}

/// The zeros `s` of `det P` with `0 < arg s < π` (`α = 1`: with `0 ≤ arg s ≤ π`), each
/// simple, and the argument-principle count they were certified against.
#[derive(Debug, Clone)]
pub struct Zeros {
    /// `ln s` of each zero (principal branch).
    pub z: Vec<Complex64>,
    /// Zeros of `det P` in the region, counted with multiplicity (argument principle; for
    /// `α = 1` the degree `2n`, counting each real zero once and each pair once per member).
    pub count: usize,
}

/// Evaluates `ln det P(e^z)` (imaginary part modulo 2π).
fn logdet(sys: &System, z: Complex64) -> Complex64 {
    Lu::new(&p_of(sys.m(), sys.c(), sys.k(), sys.alpha(), z)).logdet
}

/// Principal argument of `e^{i d}`.
fn wrap(d: f64) -> f64 {
    let mut d = d % (2.0 * PI);
    if d > PI {
        d -= 2.0 * PI;
    } else if d <= -PI {
        d += 2.0 * PI;
    }
    d
}

fn arg_change(
    sys: &System,
    za: Complex64,
    zb: Complex64,
    la: Complex64,
    lb: Complex64,
    depth: u32,
) -> Result<f64, Error> {
    let d = wrap(lb.im - la.im);
    let zm = 0.5 * (za + zb);
    let lm = logdet(sys, zm);
    let d1 = wrap(lm.im - la.im);
    let d2 = wrap(lb.im - lm.im);
    if d.abs() < 0.25 && (d1 + d2 - d).abs() < 1e-9 {
        return Ok(d);
    }
    if depth > 44 || !lm.re.is_finite() {
        return Err(Error::NotCertified {
            detail: format!(
                "the argument principle cannot be evaluated: a zero lies on or too near the contour at ln s = {zm}"
            ),
        });
    }
    Ok(arg_change(sys, za, zm, la, lm, depth + 1)? + arg_change(sys, zm, zb, lm, lb, depth + 1)?)
}

/// Zeros of `det P` inside `r` (argument principle, with multiplicity).
fn count(sys: &System, r: Rect) -> Result<usize, Error> {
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
        let pieces = 48;
        let mut za = a;
        let mut la = logdet(sys, za);
        for i in 1..=pieces {
            let zb = a + (b - a) * (i as f64 / pieces as f64);
            let lb = logdet(sys, zb);
            total += arg_change(sys, za, zb, la, lb, 0)?;
            za = zb;
            la = lb;
        }
    }
    let w = total / (2.0 * PI);
    let k = w.round();
    if (w - k).abs() > 1e-6 || k < 0.0 {
        return Err(Error::NotCertified {
            detail: format!("the argument principle gave a non-integer winding number {w}"),
        });
    }
    Ok(k as usize)
}

/// Newton's method on `ln det P(e^z)`: `z ← z − 1/(s tr(P⁻¹ P'))`.
pub(crate) fn newton(sys: &System, z0: Complex64) -> Option<Complex64> {
    let mut z = z0;
    let n = sys.n();
    for it in 0..120 {
        let p = p_of(sys.m(), sys.c(), sys.k(), sys.alpha(), z);
        let lu = Lu::new(&p);
        let dp = dp_of(sys.m(), sys.c(), sys.alpha(), z);
        let x = lu.solve(&dp);
        let mut tr = c64::new(0.0, 0.0);
        for i in 0..n {
            tr += x[(i, i)];
        }
        let d = tr * z.exp();
        if !(d.re.is_finite() && d.im.is_finite()) || d.norm() == 0.0 {
            // exactly singular: z is a zero to working precision
            return (lu.pivot_ratio == 0.0).then_some(z);
        }
        let mut dz = d.inv();
        if dz.norm() > 0.5 {
            dz *= 0.5 / dz.norm();
        }
        z -= dz;
        if !(z.re.is_finite() && z.im.is_finite()) {
            return None;
        }
        if dz.norm() <= 4.0 * f64::EPSILON * (1.0 + z.norm()) || (it > 100 && dz.norm() < 1e-12) {
            return Some(z);
        }
    }
    None
}

/// Bounds `ρ_min ≤ |s| ≤ s₊` of every zero, from the Rayleigh quotients of M, C, K.
fn annulus(sys: &System) -> Result<(f64, f64), Error> {
    let ev = |a: &Mat<f64>| -> Result<(f64, f64), Error> {
        let v = a
            .self_adjoint_eigenvalues(faer::Side::Lower)
            .map_err(|_| Error::NotConverged {
                what: "the symmetric eigensolver",
                detail: "bounds of the zeros".into(),
            })?;
        let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        Ok((lo.max(0.0), hi.max(0.0)))
    };
    let (m_lo, m_hi) = ev(sys.m())?;
    let (_, c_hi) = ev(sys.c())?;
    let (k_lo, k_hi) = ev(sys.k())?;
    if k_lo <= 1e-14 * k_hi || k_lo == 0.0 {
        return Err(Error::MethodNotApplicable {
            method: "matrix",
            reason:
                "K is singular (a rigid-body mode): the matrix method needs K positive definite; \
                     use the modal method for proportional damping"
                    .into(),
        });
    }
    let a = sys.alpha();
    let s_plus = sdof::bisect_log(|x| m_lo * (2.0 * x).exp() - c_hi * (a * x).exp() - k_hi);
    let rho = sdof::bisect_log(|x| m_hi * (2.0 * x).exp() + c_hi * (a * x).exp() - k_lo);
    Ok((rho, s_plus))
}

/// All principal-sheet zeros of `det P` in the upper half (`0 < arg s < π`), certified: the
/// argument-principle count must equal the number of distinct zeros found.
pub(crate) fn find(sys: &System, modes: &Modes) -> Result<Zeros, Error> {
    if sys.alpha() == 1.0 {
        return classical(sys);
    }
    let (rho, s_plus) = annulus(sys)?;
    let rect = Rect {
        x1: rho.ln() - 0.31,
        x2: s_plus.ln() + 0.37,
        y1: 0.0,
        y2: PI,
    };
    let total = count(sys, rect)?;
    let mut found: Vec<Complex64> = Vec::new();
    // starts: the per-mode zeros of the proportional approximation
    // (where the single-oscillator zero finder does not cover α, the undamped i ω_i)
    let starts = modes.zeros(sys.alpha()).unwrap_or_else(|_| {
        modes
            .omega()
            .iter()
            .map(|w| vec![Complex64::new(-1e-3 * w, *w)])
            .collect()
    });
    for zs in starts {
        for s in zs {
            if s.norm() == 0.0 {
                continue;
            }
            if let Some(z) = newton(sys, s.ln()) {
                push_new(&mut found, z, &rect);
            }
        }
    }
    if found.len() != total {
        subdivide(sys, rect, total, 0, &mut found)?;
    }
    if found.len() != total {
        return Err(Error::NotCertified {
            detail: format!(
                "the argument principle counts {total} zeros in 0 < arg s < pi, {} distinct zeros were found",
                found.len()
            ),
        });
    }
    found.sort_by(|a, b| a.im.total_cmp(&b.im).then(a.re.total_cmp(&b.re)));
    Ok(Zeros {
        z: found,
        count: total,
    })
}

fn push_new(found: &mut Vec<Complex64>, z: Complex64, r: &Rect) -> bool {
    if !r.contains(z) {
        return false;
    }
    if found
        .iter()
        .any(|w| (w - z).norm() <= 1e-9 * (1.0 + z.norm()))
    {
        return false;
    }
    found.push(z);
    true
}

fn subdivide(
    sys: &System,
    r: Rect,
    n: usize,
    depth: u32,
    found: &mut Vec<Complex64>,
) -> Result<(), Error> {
    let known = found.iter().filter(|z| r.contains(**z)).count();
    if n == 0 || known == n {
        return Ok(());
    }
    if known > n {
        return Err(Error::NotCertified {
            detail: format!("{known} zeros found where the argument principle counts {n}"),
        });
    }
    let centre = Complex64::new(0.5 * (r.x1 + r.x2), 0.5 * (r.y1 + r.y2));
    if let Some(z) = newton(sys, centre)
        && push_new(found, z, &r)
        && known + 1 == n
    {
        return Ok(());
    }
    if depth > 24 {
        return Err(Error::NotCertified {
            detail: format!(
                "{n} zeros could not be separated near ln s = {centre} (a multiple zero?)"
            ),
        });
    }
    let (a, b) = if r.x2 - r.x1 >= r.y2 - r.y1 {
        let xm = r.x1 + 0.4937 * (r.x2 - r.x1);
        (Rect { x2: xm, ..r }, Rect { x1: xm, ..r })
    } else {
        let ym = r.y1 + 0.4937 * (r.y2 - r.y1);
        (Rect { y2: ym, ..r }, Rect { y1: ym, ..r })
    };
    let na = count(sys, a)?;
    let nb = n.checked_sub(na).ok_or_else(|| Error::NotCertified {
        detail: "inconsistent argument-principle counts".into(),
    })?;
    subdivide(sys, a, na, depth + 1, found)?;
    subdivide(sys, b, nb, depth + 1, found)
}

/// `α = 1`: `det(M s² + C s + K)` has degree `2n`; its zeros are the eigenvalues of the
/// companion matrix `[[0, I], [−M⁻¹K, −M⁻¹C]]`, polished by Newton on `ln det P`. Zeros
/// with `Im s ≥ 0` are returned (real ones once).
fn classical(sys: &System) -> Result<Zeros, Error> {
    let n = sys.n();
    let minv = crate::linalg::inverse_real(sys.m());
    let mk = &minv * sys.k();
    let mc = &minv * sys.c();
    let a = Mat::from_fn(2 * n, 2 * n, |i, j| {
        if i < n {
            if j == i + n { 1.0 } else { 0.0 }
        } else if j < n {
            -mk[(i - n, j)]
        } else {
            -mc[(i - n, j - n)]
        }
    });
    let ev = a.eigenvalues().map_err(|_| Error::NotConverged {
        what: "the companion eigensolver",
        detail: "zeros of det(M s^2 + C s + K)".into(),
    })?;
    let mut out: Vec<Complex64> = Vec::new();
    let mut real_count = 0;
    let mut pair_count = 0;
    for lam in ev {
        let lam = Complex64::new(lam.re, lam.im);
        let scale = lam.norm().max(f64::MIN_POSITIVE);
        if lam.im < -1e-9 * scale {
            continue;
        }
        let is_real = lam.im.abs() <= 1e-9 * scale;
        if lam.norm() == 0.0 {
            return Err(Error::MethodNotApplicable {
                method: "matrix",
                reason: "K is singular (a zero at s = 0)".into(),
            });
        }
        let s0 = if is_real {
            Complex64::new(lam.re, 0.0)
        } else {
            lam
        };
        // Newton in z = ln s; a real negative zero has Im z = π
        let z0 = if is_real && s0.re < 0.0 {
            Complex64::new((-s0.re).ln(), PI)
        } else {
            s0.ln()
        };
        let z = newton_classical(sys, z0, is_real).unwrap_or(z0);
        if out
            .iter()
            .any(|w| (w - z).norm() <= 1e-9 * (1.0 + z.norm()))
        {
            return Err(Error::NotCertified {
                detail: format!("a multiple zero of det(M s^2 + C s + K) at s = {}", z.exp()),
            });
        }
        if is_real {
            real_count += 1;
        } else {
            pair_count += 2;
        }
        out.push(z);
    }
    if real_count + pair_count != 2 * n {
        return Err(Error::NotCertified {
            detail: format!(
                "det(M s^2 + C s + K) has degree {} but {} zeros were separated",
                2 * n,
                real_count + pair_count
            ),
        });
    }
    Ok(Zeros {
        z: out,
        count: 2 * n,
    })
}

/// Newton for `α = 1`, keeping a real zero real (`Im z = π` or 0 fixed).
fn newton_classical(sys: &System, z0: Complex64, real: bool) -> Option<Complex64> {
    let z = newton(sys, z0)?;
    if real {
        let im = if z0.im > 1.0 { PI } else { 0.0 };
        Some(Complex64::new(z.re, im))
    } else {
        Some(z)
    }
}

/// Number of zeros of `det P` with `0 < arg s < π`, by the argument principle alone (for
/// tests and diagnostics).
///
/// # Errors
/// [`Error::NotCertified`] when the winding number cannot be evaluated;
/// [`Error::MethodNotApplicable`] for a singular K.
///
/// # Accuracy
/// Exact when it returns (the winding number is an integer within 1e-6).
///
/// # Examples
/// ```
/// use fracosc_mdof::{System, principal_zero_count};
/// let s = System::new(0.5, &[vec![1.0, 0.0], vec![0.0, 1.0]],
///     &[vec![0.3, 0.0], vec![0.0, 0.0]], &[vec![2.0, -1.0], vec![-1.0, 1.0]])?;
/// assert_eq!(principal_zero_count(&s)?, 2);
/// # Ok::<(), fracosc_mdof::Error>(())
/// ```
pub fn principal_zero_count(sys: &System) -> Result<usize, Error> {
    let (rho, s_plus) = annulus(sys)?;
    count(
        sys,
        Rect {
            x1: rho.ln() - 0.31,
            x2: s_plus.ln() + 0.37,
            y1: 0.0,
            y2: PI,
        },
    )
}

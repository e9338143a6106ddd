//! The validated system `M ÿ + C D^α y + K y = F`: M symmetric positive definite, C and K
//! symmetric positive semidefinite, one order `0 < α < 2`.

use crate::Error;
use faer::{Mat, Side};

/// Two entries `a_ij`, `a_ji` count as equal when `|a_ij − a_ji| ≤ SYMMETRY_RTOL · max|a|`
/// (the matrix is then symmetrised by averaging).
pub const SYMMETRY_RTOL: f64 = 1e-12;

/// An eigenvalue of C or K counts as nonnegative when it is `≥ −SEMIDEFINITE_RTOL · max|λ|`
/// (rounding of the symmetric eigensolver).
pub const SEMIDEFINITE_RTOL: f64 = 1e-12;

/// Largest number of degrees of freedom accepted (dense `n × n` work per evaluation).
pub const MAX_DOF: usize = 2000;

/// A validated multi-degree-of-freedom system: `n × n` matrices `M` (SPD), `C`, `K`
/// (symmetric PSD) and the order `α`.
///
/// # Examples
/// ```
/// use fracosc_mdof::System;
/// let s = System::new(0.5, &[vec![1.0, 0.0], vec![0.0, 2.0]],
///     &[vec![0.1, 0.0], vec![0.0, 0.0]], &[vec![2.0, -1.0], vec![-1.0, 1.0]])?;
/// assert_eq!(s.n(), 2);
/// assert!(matches!(
///     System::new(0.5, &[vec![1.0, 0.0], vec![0.0, -2.0]], &[vec![0.0; 2], vec![0.0; 2]],
///         &[vec![0.0; 2], vec![0.0; 2]]),
///     Err(fracosc_mdof::Error::NotPositiveDefinite)
/// ));
/// # Ok::<(), fracosc_mdof::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct System {
    alpha: f64,
    m: Mat<f64>,
    c: Mat<f64>,
    k: Mat<f64>,
}

impl System {
    /// Checks and stores the system (rows of each matrix as given).
    ///
    /// # Errors
    /// [`Error::Alpha`] for `α ∉ (0, 2)`; [`Error::NotSquare`], [`Error::Size`],
    /// [`Error::NonFinite`], [`Error::NotSymmetric`] (beyond [`SYMMETRY_RTOL`]) naming the
    /// matrix and entry; [`Error::NotPositiveDefinite`] when faer's Cholesky factorisation
    /// of M fails; [`Error::NotSemidefinite`] when C or K has an eigenvalue below
    /// `−SEMIDEFINITE_RTOL · max|λ|`.
    ///
    /// # Accuracy
    /// Exact (entries stored as given; `a_ij`, `a_ji` replaced by their mean).
    ///
    /// # Examples
    /// ```
    /// use fracosc_mdof::{Error, System};
    /// let e = System::new(0.5, &[vec![1.0, 2.0], vec![0.0, 1.0]], &[vec![0.0; 2], vec![0.0; 2]],
    ///     &[vec![0.0; 2], vec![0.0; 2]]).unwrap_err();
    /// assert!(matches!(e, Error::NotSymmetric { matrix: "M", row: 1, col: 2, .. }));
    /// ```
    ///
    /// # References
    /// The system is the matrix form of Hong, Kim & Wang (2006), Eq. (1).
    pub fn new(
        alpha: f64,
        m: &[Vec<f64>],
        c: &[Vec<f64>],
        k: &[Vec<f64>],
    ) -> Result<System, Error> {
        if !(alpha.is_finite() && alpha > 0.0 && alpha < 2.0) {
            return Err(Error::Alpha(alpha));
        }
        let m = matrix("M", m, None)?;
        let n = m.nrows();
        let c = matrix("C", c, Some(n))?;
        let k = matrix("K", k, Some(n))?;
        if m.llt(Side::Lower).is_err() {
            return Err(Error::NotPositiveDefinite);
        }
        semidefinite("C", &c)?;
        semidefinite("K", &k)?;
        Ok(System { alpha, m, c, k })
    }

    /// Number of degrees of freedom.
    pub fn n(&self) -> usize {
        self.m.nrows()
    }
    /// The order `α`.
    pub fn alpha(&self) -> f64 {
        self.alpha
    }
    /// The mass matrix.
    pub fn m(&self) -> &Mat<f64> {
        &self.m
    }
    /// The damping matrix of the fractional term.
    pub fn c(&self) -> &Mat<f64> {
        &self.c
    }
    /// The stiffness matrix.
    pub fn k(&self) -> &Mat<f64> {
        &self.k
    }
}

fn matrix(name: &'static str, rows: &[Vec<f64>], size: Option<usize>) -> Result<Mat<f64>, Error> {
    let n = rows.len();
    if let Some(want) = size
        && n != want
    {
        return Err(Error::Size {
            what: name,
            expected: want,
            got: n,
        });
    }
    if n == 0 {
        return Err(Error::NotSquare {
            matrix: name,
            rows: 0,
            row: 0,
            len: 0,
        });
    }
    if n > MAX_DOF {
        return Err(Error::Size {
            what: name,
            expected: MAX_DOF,
            got: n,
        });
    }
    let mut amax = 0.0f64;
    for (i, r) in rows.iter().enumerate() {
        if r.len() != n {
            return Err(Error::NotSquare {
                matrix: name,
                rows: n,
                row: i + 1,
                len: r.len(),
            });
        }
        for (j, &v) in r.iter().enumerate() {
            if !v.is_finite() {
                return Err(Error::NonFinite {
                    what: name,
                    index: format!("[{}][{}]", i + 1, j + 1),
                    value: format!("{v}"),
                });
            }
            amax = amax.max(v.abs());
        }
    }
    let tol = SYMMETRY_RTOL * amax;
    for i in 0..n {
        for j in i + 1..n {
            let (a, b) = (rows[i][j], rows[j][i]);
            if (a - b).abs() > tol {
                return Err(Error::NotSymmetric {
                    matrix: name,
                    row: i + 1,
                    col: j + 1,
                    a,
                    b,
                    tol,
                });
            }
        }
    }
    Ok(Mat::from_fn(n, n, |i, j| {
        if i == j {
            rows[i][i]
        } else {
            0.5 * rows[i][j] + 0.5 * rows[j][i]
        }
    }))
}

fn semidefinite(name: &'static str, a: &Mat<f64>) -> Result<(), Error> {
    let ev = a
        .self_adjoint_eigenvalues(Side::Lower)
        .map_err(|_| Error::NotConverged {
            what: "the symmetric eigensolver",
            detail: format!("eigenvalues of {name}"),
        })?;
    let max = ev.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let min = ev.iter().copied().fold(f64::INFINITY, f64::min);
    let tol = SEMIDEFINITE_RTOL * max;
    if min < -tol {
        return Err(Error::NotSemidefinite {
            matrix: name,
            eigenvalue: min,
            tol,
        });
    }
    Ok(())
}

//! Undamped modes `K φ = ω² M φ` (Cholesky of M, symmetric eigensolver of `L⁻¹ K L⁻ᵀ`),
//! modal damping `Φᵀ C Φ` and the proportionality test.

use crate::{Error, System, sdof};
use faer::{Mat, Side};
use num_complex::Complex64;

/// The off-diagonal entries of `Φᵀ C Φ` count as zero (the damping as proportional) when
/// `max_{i≠j} |(ΦᵀCΦ)_ij| ≤ PROPORTIONAL_RTOL · max_i |(ΦᵀCΦ)_ii|`.
pub const PROPORTIONAL_RTOL: f64 = 1e-12;

/// Undamped modes of a [`System`], M-orthonormal (`ΦᵀMΦ = I`, `ΦᵀKΦ = diag ω²`).
///
/// Sign convention: in each shape the entry of largest magnitude (the first one on a tie) is
/// positive. Modes are sorted by increasing `ω`.
///
/// # Examples
/// ```
/// use fracosc_mdof::{Modes, System};
/// let s = System::new(0.5, &[vec![1.0, 0.0], vec![0.0, 1.0]],
///     &[vec![0.2, -0.1], vec![-0.1, 0.1]], &[vec![2.0, -1.0], vec![-1.0, 1.0]])?;
/// let m = Modes::new(&s)?;
/// assert!((m.omega()[0] - (1.5 - 1.25f64.sqrt()).sqrt()).abs() < 1e-15);
/// assert!(m.proportional()); // C = 0.1 K
/// # Ok::<(), fracosc_mdof::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct Modes {
    omega2: Vec<f64>,
    omega: Vec<f64>,
    shapes: Mat<f64>,
    modal_c: Mat<f64>,
    coupling: f64,
}

impl Modes {
    /// Solves `K φ = ω² M φ`: `M = L Lᵀ`, `L⁻¹ K L⁻ᵀ = Q Λ Qᵀ`, `Φ = L⁻ᵀ Q`.
    ///
    /// # Errors
    /// [`Error::NotConverged`] if faer's eigensolver fails (it does not on finite input).
    ///
    /// # Accuracy
    /// Backward stable: `ω²` to about `n·eps·‖L⁻¹KL⁻ᵀ‖`, shapes to that over the gap to the
    /// next frequency (checked in the tests by the residual `Kφ − ω²Mφ` and `ΦᵀMΦ = I`).
    ///
    /// # Examples
    /// ```
    /// use fracosc_mdof::{Modes, System};
    /// let s = System::new(0.5, &[vec![4.0]], &[vec![1.0]], &[vec![16.0]])?;
    /// let m = Modes::new(&s)?;
    /// assert_eq!(m.omega(), &[2.0]);
    /// assert_eq!(m.shape(0), vec![0.5]);
    /// # Ok::<(), fracosc_mdof::Error>(())
    /// ```
    ///
    /// # References
    /// Golub & Van Loan, Matrix Computations, §8.7 (the symmetric-definite problem).
    pub fn new(system: &System) -> Result<Modes, Error> {
        let n = system.n();
        let llt = system
            .m()
            .llt(Side::Lower)
            .map_err(|_| Error::NotPositiveDefinite)?;
        let l = llt.L();
        // X = L⁻¹ K, then A = L⁻¹ Xᵀ = L⁻¹ K L⁻ᵀ (K symmetric)
        let mut x = system.k().clone();
        l.solve_lower_triangular_in_place(x.as_mut());
        let mut a = x.transpose().to_owned();
        l.solve_lower_triangular_in_place(a.as_mut());
        let a = Mat::from_fn(n, n, |i, j| 0.5 * (a[(i, j)] + a[(j, i)]));
        let evd = a
            .self_adjoint_eigen(Side::Lower)
            .map_err(|_| Error::NotConverged {
                what: "the symmetric eigensolver",
                detail: "L^-1 K L^-T".into(),
            })?;
        let q = evd.U();
        let s = evd.S().column_vector();
        // Φ = L⁻ᵀ Q: solve Lᵀ Φ = Q
        let mut phi = q.to_owned();
        l.transpose().solve_upper_triangular_in_place(phi.as_mut());
        let mut omega2 = Vec::with_capacity(n);
        for j in 0..n {
            omega2.push(s[j].max(0.0));
            // sign: the largest entry positive
            let mut best = 0;
            for i in 0..n {
                if phi[(i, j)].abs() > phi[(best, j)].abs() {
                    best = i;
                }
            }
            if phi[(best, j)] < 0.0 {
                for i in 0..n {
                    phi[(i, j)] = -phi[(i, j)];
                }
            }
        }
        let omega = omega2.iter().map(|w| w.sqrt()).collect();
        let modal_c = congruence(&phi, system.c());
        let dmax = (0..n).fold(0.0f64, |m, i| m.max(modal_c[(i, i)].abs()));
        let mut off = 0.0f64;
        for i in 0..n {
            for j in 0..n {
                if i != j {
                    off = off.max(modal_c[(i, j)].abs());
                }
            }
        }
        let coupling = if dmax > 0.0 { off / dmax } else { 0.0 };
        Ok(Modes {
            omega2,
            omega,
            shapes: phi,
            modal_c,
            coupling,
        })
    }

    /// Number of modes.
    pub fn len(&self) -> usize {
        self.omega.len()
    }
    /// Never true (a system has at least one degree of freedom).
    pub fn is_empty(&self) -> bool {
        self.omega.is_empty()
    }
    /// Undamped angular frequencies `ω_i`, increasing.
    pub fn omega(&self) -> &[f64] {
        &self.omega
    }
    /// `ω_i²` (eigenvalues of `L⁻¹KL⁻ᵀ`, negative rounding clamped to 0).
    pub fn omega2(&self) -> &[f64] {
        &self.omega2
    }
    /// Mode shape `i` (M-normalised), one entry per degree of freedom.
    pub fn shape(&self, i: usize) -> Vec<f64> {
        (0..self.shapes.nrows())
            .map(|r| self.shapes[(r, i)])
            .collect()
    }
    /// The matrix Φ, one mode per column.
    pub fn shapes(&self) -> &Mat<f64> {
        &self.shapes
    }
    /// Modal damping coefficients `c_i = φᵢᵀ C φᵢ` (negative rounding clamped to 0).
    pub fn modal_c(&self) -> Vec<f64> {
        (0..self.len())
            .map(|i| self.modal_c[(i, i)].max(0.0))
            .collect()
    }
    /// The full `Φᵀ C Φ`.
    pub fn modal_c_matrix(&self) -> &Mat<f64> {
        &self.modal_c
    }
    /// `max_{i≠j} |(ΦᵀCΦ)_ij| / max_i |(ΦᵀCΦ)_ii|` (0 when C = 0).
    pub fn coupling(&self) -> f64 {
        self.coupling
    }
    /// Whether the damping is proportional: [`Modes::coupling`] ≤ [`PROPORTIONAL_RTOL`].
    pub fn proportional(&self) -> bool {
        self.coupling <= PROPORTIONAL_RTOL
    }

    /// Per mode, the zeros `s` with `0 < arg s < π` of the modal characteristic function
    /// `s² + c_i s^α + ω_i²` (fracosc-green's zero finder).
    ///
    /// # Errors
    /// Errors of the single-oscillator zero finder.
    ///
    /// # Accuracy
    /// A few ulps (Newton-polished, counted by the argument principle).
    ///
    /// # Examples
    /// ```
    /// use fracosc_mdof::{Modes, System};
    /// let s = System::new(0.5, &[vec![1.0]], &[vec![0.0]], &[vec![4.0]])?;
    /// let z = Modes::new(&s)?.zeros(0.5)?;
    /// assert_eq!(z[0][0].im, 2.0);
    /// # Ok::<(), fracosc_mdof::Error>(())
    /// ```
    pub fn zeros(&self, alpha: f64) -> Result<Vec<Vec<Complex64>>, Error> {
        let c = self.modal_c();
        (0..self.len())
            .map(|i| sdof::zeros(1.0, c[i], self.omega2[i], alpha))
            .collect()
    }
}

/// `Φᵀ A Φ`, symmetrised.
pub(crate) fn congruence(phi: &Mat<f64>, a: &Mat<f64>) -> Mat<f64> {
    let ap = a * phi;
    let r = phi.transpose() * &ap;
    let n = r.nrows();
    Mat::from_fn(n, n, |i, j| 0.5 * (r[(i, j)] + r[(j, i)]))
}

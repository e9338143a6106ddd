//! Two-sided power spectral densities of the load: white noise, Kanai–Tajimi ground
//! acceleration, and a table read from data with linear interpolation.

use crate::Error;

/// A two-sided power spectral density `S(ω)`, even in ω (`∫_{−∞}^{∞} S dω` is the variance).
///
/// # Examples
/// ```
/// use fracosc_frequency::Psd;
/// let s = Psd::table(vec![0.0, 1.0, 2.0], vec![1.0, 3.0, 0.0])?;
/// assert_eq!(s.eval(0.5), 2.0);
/// assert_eq!(s.eval(5.0), 0.0); // zero outside the table
/// assert!(Psd::white(-1.0).is_err());
/// # Ok::<(), fracosc_frequency::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Psd(Repr);

#[derive(Debug, Clone, PartialEq)]
enum Repr {
    White { s0: f64 },
    KanaiTajimi { s0: f64, omega_g: f64, zeta_g: f64 },
    Table { omega: Vec<f64>, s: Vec<f64> },
}

/// What a [`Psd`] is, for callers that need to branch on it.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum PsdKind {
    /// `S(ω) = S0`, the force.
    White {
        /// Intensity.
        s0: f64,
    },
    /// Kanai–Tajimi ground acceleration (the force is `−m ü_g`).
    KanaiTajimi {
        /// Bedrock intensity.
        s0: f64,
        /// Ground frequency.
        omega_g: f64,
        /// Ground damping ratio.
        zeta_g: f64,
    },
    /// A table of the force's PSD.
    Table,
}

fn bad(what: &str, v: f64, allowed: &str) -> Error {
    Error::InvalidPsd(format!("{what} = {v} is not allowed: {allowed}"))
}

impl Psd {
    /// White noise of two-sided intensity `S0` (the force).
    ///
    /// # Errors
    /// [`Error::InvalidPsd`] unless `S0` is finite and ≥ 0.
    ///
    /// # Examples
    /// ```
    /// assert_eq!(fracosc_frequency::Psd::white(2.0)?.eval(1e9), 2.0);
    /// # Ok::<(), fracosc_frequency::Error>(())
    /// ```
    pub fn white(s0: f64) -> Result<Psd, Error> {
        if !(s0.is_finite() && s0 >= 0.0) {
            return Err(bad("S0", s0, "S0 must be finite and >= 0"));
        }
        Ok(Psd(Repr::White { s0 }))
    }

    /// Kanai–Tajimi ground acceleration:
    /// `S_a(ω) = S0 (ω_g⁴ + 4ζ_g²ω_g²ω²) / ((ω_g² − ω²)² + 4ζ_g²ω_g²ω²)`; the force on the
    /// oscillator is `−m ü_g`, of PSD `m² S_a`.
    ///
    /// # Errors
    /// [`Error::InvalidPsd`] unless `S0 ≥ 0`, `ω_g > 0`, `ζ_g > 0`, all finite.
    ///
    /// # Examples
    /// ```
    /// let s = fracosc_frequency::Psd::kanai_tajimi(1.0, 15.6, 0.6)?;
    /// assert_eq!(s.eval(0.0), 1.0);
    /// # Ok::<(), fracosc_frequency::Error>(())
    /// ```
    ///
    /// # References
    /// Kanai (1957); Tajimi (1960).
    pub fn kanai_tajimi(s0: f64, omega_g: f64, zeta_g: f64) -> Result<Psd, Error> {
        if !(s0.is_finite() && s0 >= 0.0) {
            return Err(bad("S0", s0, "S0 must be finite and >= 0"));
        }
        if !(omega_g.is_finite() && omega_g > 0.0) {
            return Err(bad("OMEGA_G", omega_g, "omega_g must be finite and > 0"));
        }
        if !(zeta_g.is_finite() && zeta_g > 0.0) {
            return Err(bad("ZETA_G", zeta_g, "zeta_g must be finite and > 0"));
        }
        Ok(Psd(Repr::KanaiTajimi {
            s0,
            omega_g,
            zeta_g,
        }))
    }

    /// A tabulated force PSD: `S` at increasing `ω ≥ 0`, linear between the points and zero
    /// outside `[ω_first, ω_last]`.
    ///
    /// # Errors
    /// [`Error::InvalidPsd`] for fewer than 2 points, lengths that differ, a negative or
    /// non-finite ω or S, or ω not strictly increasing (the message names the row, from 1).
    ///
    /// # Examples
    /// ```
    /// use fracosc_frequency::{Error, Psd};
    /// assert!(matches!(Psd::table(vec![1.0, 1.0], vec![1.0, 1.0]), Err(Error::InvalidPsd(_))));
    /// ```
    pub fn table(omega: Vec<f64>, s: Vec<f64>) -> Result<Psd, Error> {
        if omega.len() != s.len() {
            return Err(Error::InvalidPsd(format!(
                "{} frequencies but {} values",
                omega.len(),
                s.len()
            )));
        }
        if omega.len() < 2 {
            return Err(Error::InvalidPsd(format!(
                "a table needs at least 2 points, got {}",
                omega.len()
            )));
        }
        for (i, (&w, &v)) in omega.iter().zip(&s).enumerate() {
            if !(w.is_finite() && w >= 0.0) {
                return Err(Error::InvalidPsd(format!(
                    "row {}: omega = {w} is not allowed: omega must be finite and >= 0",
                    i + 1
                )));
            }
            if !(v.is_finite() && v >= 0.0) {
                return Err(Error::InvalidPsd(format!(
                    "row {}: S = {v} is not allowed: S must be finite and >= 0",
                    i + 1
                )));
            }
            if i > 0 && w <= omega[i - 1] {
                return Err(Error::InvalidPsd(format!(
                    "row {}: omega = {w} does not increase (previous {})",
                    i + 1,
                    omega[i - 1]
                )));
            }
        }
        Ok(Psd(Repr::Table { omega, s }))
    }

    /// Which PSD this is.
    pub fn kind(&self) -> PsdKind {
        match &self.0 {
            Repr::White { s0 } => PsdKind::White { s0: *s0 },
            Repr::KanaiTajimi {
                s0,
                omega_g,
                zeta_g,
            } => PsdKind::KanaiTajimi {
                s0: *s0,
                omega_g: *omega_g,
                zeta_g: *zeta_g,
            },
            Repr::Table { .. } => PsdKind::Table,
        }
    }

    /// `S(|ω|)` (for Kanai–Tajimi the ground acceleration's PSD).
    pub fn eval(&self, omega: f64) -> f64 {
        let w = omega.abs();
        match &self.0 {
            Repr::White { s0 } => *s0,
            Repr::KanaiTajimi {
                s0,
                omega_g,
                zeta_g,
            } => {
                let g2 = omega_g * omega_g;
                let x = 4.0 * zeta_g * zeta_g * g2 * w * w;
                let d = g2 - w * w;
                s0 * (g2 * g2 + x) / (d * d + x)
            }
            Repr::Table { omega, s } => {
                if w < omega[0] || w > omega[omega.len() - 1] {
                    return 0.0;
                }
                let i = omega.partition_point(|&x| x <= w).clamp(1, omega.len() - 1);
                let (w0, w1) = (omega[i - 1], omega[i]);
                let t = (w - w0) / (w1 - w0);
                s[i - 1] + t * (s[i] - s[i - 1])
            }
        }
    }

    /// The table's nodes (empty for the closed forms).
    pub(crate) fn nodes(&self) -> &[f64] {
        match &self.0 {
            Repr::Table { omega, .. } => omega,
            _ => &[],
        }
    }

    /// Behaviour at ω → ∞: the power `S ~ ω^p` (`None`: zero beyond the table).
    pub(crate) fn tail_power(&self) -> Option<i32> {
        match &self.0 {
            Repr::White { .. } => Some(0),
            Repr::KanaiTajimi { .. } => Some(-2),
            Repr::Table { .. } => None,
        }
    }

    /// Behaviour at ω → 0: the power `S ~ ω^p` (`None`: zero near 0).
    pub(crate) fn low_power(&self) -> Option<i32> {
        match &self.0 {
            Repr::White { s0 } | Repr::KanaiTajimi { s0, .. } => (*s0 > 0.0).then_some(0),
            Repr::Table { omega, s } => {
                if omega[0] > 0.0 {
                    None
                } else if s[0] > 0.0 {
                    Some(0)
                } else {
                    Some(1)
                }
            }
        }
    }
}

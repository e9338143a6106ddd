//! The Coiflet sampling quadrature for `∫_0^t g(τ) dτ` (corrected Eq. a6).

use crate::error::{Error, Result};
use crate::filter::CoifletFilter;
use crate::scaling::ScalingFunction;

/// Largest scale `j` of a quadrature rule (step `2^−j`).
pub const MAX_SCALE: u32 = 40;
/// Largest number of nodes [`SamplingQuadrature::rule`] returns.
pub const MAX_RULE_NODES: u64 = 1 << 26;

/// Nodes and weights of the rule for one upper limit `t`: `∫_0^t g ≈ Σ w_i g(τ_i)`.
#[derive(Debug, Clone, PartialEq)]
pub struct QuadratureRule {
    /// Index `i` of the first node (`τ = (i + M1)/2^j`).
    pub first_index: i64,
    /// Nodes `τ_i = (i + M1)/2^j`, `i = first_index, first_index + 1, …` (some negative).
    pub nodes: Vec<f64>,
    /// Weights `2^−j [φ^f(2^j t − i) − φ^f(−i)]`.
    pub weights: Vec<f64>,
}

/// The sampling quadrature of Hong, Kim & Wang (2006), Eq. a6 corrected:
///
/// `∫_0^t g(τ) dτ ≈ 2^−j Σ_{i=1−3N}^{⌈2^j t⌉−1} g((i + M1)/2^j) [φ^f(2^j t − i) − φ^f(−i)]`,
///
/// from the sampling approximation `g(τ) ≈ Σ_i g((i+M1)/2^j) φ(2^j τ − i)` integrated
/// exactly. The nodes left of `τ = 0` (down to `(2 − 3N + M1)/2^j`) need `g` continued
/// smoothly to negative arguments: the sampler must supply that extension (for the Duhamel
/// integrand `G(τ) f(t − τ)` the extension of Eq. a5, `f(t) τ/m − f'(t) τ²/m`). The node
/// `i = 1 − 3N` has weight 0 and is left out.
#[derive(Debug, Clone)]
pub struct SamplingQuadrature {
    phi: ScalingFunction,
    scale: u32,
    m1: i64,
    h: f64,
}

impl SamplingQuadrature {
    /// The rule of `filter` at scale `j` (step `h = 2^−j`).
    ///
    /// # Errors
    /// [`Error::LevelOutOfRange`] for `scale > MAX_SCALE`; errors of [`ScalingFunction::new`].
    ///
    /// # Accuracy
    /// Exact (to rounding) for polynomials of degree `< N`. Measured on `∫_0^t e^τ cos 3τ dτ`
    /// (max over five `t` in `[0.3, 2]`, `docs/coiflet.md`): error ∝ `h^p` with fitted
    /// `p` ≈ 2.8, 4.7, 6.8, 8.9 for N = 2, 4, 6, 8 (both families alike), down to ~1e-15.
    /// An integrand with a `τ^{3−α}` term at 0 (the Duhamel kernel) limits it to `4 − α`.
    ///
    /// # Examples
    /// ```
    /// use fracosc_coiflet::{CoifletFilter, Family, Precision, SamplingQuadrature};
    /// let f = CoifletFilter::new(6, Family::Paper, Precision::from_bits(64)?)?;
    /// let q = SamplingQuadrature::new(&f, 6)?;
    /// // ∫_0^1 e^τ dτ = e − 1; the sampler also serves τ < 0
    /// let v = q.integrate(1.0, |tau| tau.exp())?;
    /// assert!((v - (1f64.exp() - 1.0)).abs() < 1e-12);
    /// # Ok::<(), fracosc_coiflet::Error>(())
    /// ```
    ///
    /// # References
    /// Hong, Kim & Wang (2006), Eqs. 35, 41–44 and a6 (with the errata: the `2^−j` factor,
    /// lower limit `1 − 3N`, the minus sign).
    pub fn new(filter: &CoifletFilter, scale: u32) -> Result<Self> {
        Self::from_scaling(ScalingFunction::new(filter)?, i64::from(filter.m1()), scale)
    }

    /// The rule from an already built [`ScalingFunction`] with shift `m1`.
    ///
    /// # Errors
    /// [`Error::LevelOutOfRange`] for `scale > MAX_SCALE`.
    pub fn from_scaling(phi: ScalingFunction, m1: i64, scale: u32) -> Result<Self> {
        if scale > MAX_SCALE {
            return Err(Error::LevelOutOfRange {
                level: scale,
                max: MAX_SCALE,
            });
        }
        let h = 1.0 / (1u64 << scale) as f64;
        Ok(Self { phi, scale, m1, h })
    }

    /// The scale `j`.
    pub fn scale(&self) -> u32 {
        self.scale
    }

    /// The step `h = 2^−j`.
    pub fn step(&self) -> f64 {
        self.h
    }

    /// The shift `M1` used for the nodes.
    pub fn m1(&self) -> i64 {
        self.m1
    }

    /// The node `τ_i = (i + M1)/2^j` (independent of `t`, so samples can be reused across
    /// upper limits).
    pub fn node(&self, i: i64) -> f64 {
        (i + self.m1) as f64 * self.h
    }

    /// Nodes and weights for the upper limit `t ≥ 0` (any f64: `2^j t` is dyadic and φ^f is
    /// evaluated exactly at it).
    ///
    /// # Errors
    /// [`Error::BadArgument`] if `t` is negative, NaN, infinite, or `2^j t > 2^40`;
    /// [`Error::TableTooLarge`] if the rule would have more than `MAX_RULE_NODES` nodes.
    ///
    /// # Accuracy
    /// The weights are exact up to f64 rounding of φ^f (about 1e-15).
    ///
    /// # Examples
    /// ```
    /// use fracosc_coiflet::{CoifletFilter, Family, Precision, SamplingQuadrature};
    /// let f = CoifletFilter::new(2, Family::Standard, Precision::from_bits(64)?)?;
    /// let q = SamplingQuadrature::new(&f, 4)?;
    /// let r = q.rule(0.5)?;
    /// let total: f64 = r.weights.iter().sum();
    /// assert!((total - 0.5).abs() < 1e-14); // integrates 1 exactly
    /// # Ok::<(), fracosc_coiflet::Error>(())
    /// ```
    ///
    /// # References
    /// Hong, Kim & Wang (2006), Eq. a6 (corrected).
    pub fn rule(&self, t: f64) -> Result<QuadratureRule> {
        let (first, last) = self.index_range(t)?;
        let count = (last - first + 1).max(0) as u64;
        if count > MAX_RULE_NODES {
            return Err(Error::TableTooLarge {
                points: count,
                max: MAX_RULE_NODES,
            });
        }
        let mut nodes = Vec::with_capacity(count as usize);
        let mut weights = Vec::with_capacity(count as usize);
        self.for_each_weight(t, first, last, |x, w| {
            nodes.push(x);
            weights.push(w);
        });
        Ok(QuadratureRule {
            first_index: first,
            nodes,
            weights,
        })
    }

    /// The index range `i = 2 − 3N … ⌈2^j t⌉ − 1` of the nodes with (possibly) nonzero weight.
    fn index_range(&self, t: f64) -> Result<(i64, i64)> {
        if !(t.is_finite() && t >= 0.0) || t / self.h > (1u64 << 40) as f64 {
            return Err(Error::BadArgument {
                name: "t",
                value: t,
                allowed: "finite, non-negative and at most 2^40 steps",
            });
        }
        let len = self.phi.filter_len() as i64;
        let s = t / self.h;
        let n0 = s.floor();
        let last = if s > n0 { n0 as i64 } else { n0 as i64 - 1 };
        Ok((2 - len, last))
    }

    /// Calls `visit(τ_i, w_i)` for `i = first ..= last`.
    fn for_each_weight(&self, t: f64, first: i64, last: i64, mut visit: impl FnMut(f64, f64)) {
        let len = self.phi.filter_len() as i64;
        let s = t / self.h;
        let n0 = s.floor();
        let w = self.phi.integral_vector(s - n0);
        let n0 = n0 as i64;
        let ints = self.phi.phi_integral_integers();
        let upper = |p: i64| -> f64 {
            if p < 0 {
                0.0
            } else if p > len - 2 {
                1.0
            } else {
                w[p as usize]
            }
        };
        let lower = |i: i64| -> f64 {
            if i >= 0 {
                0.0
            } else if -i >= len - 1 {
                1.0
            } else {
                ints[(-i) as usize]
            }
        };
        for i in first..=last {
            visit(self.node(i), self.h * (upper(n0 - i) - lower(i)));
        }
    }

    /// `∫_0^t g(τ) dτ` by the rule, calling `g` at every node (some negative).
    ///
    /// # Errors
    /// [`Error::BadArgument`] if `t` is negative, NaN, infinite, or `2^j t > 2^40` (no node
    /// limit: the weights are streamed).
    ///
    /// # Accuracy
    /// See [`Self::new`] and `docs/coiflet.md` (measured order on smooth integrands).
    ///
    /// # Examples
    /// ```
    /// use fracosc_coiflet::{CoifletFilter, Family, Precision, SamplingQuadrature};
    /// let f = CoifletFilter::new(4, Family::Standard, Precision::from_bits(64)?)?;
    /// let q = SamplingQuadrature::new(&f, 5)?;
    /// let v = q.integrate(2.0, |tau| tau * tau)?;
    /// assert!((v - 8.0 / 3.0).abs() < 1e-13); // polynomials of degree < N are exact
    /// # Ok::<(), fracosc_coiflet::Error>(())
    /// ```
    ///
    /// # References
    /// Hong, Kim & Wang (2006), Eq. a6 (corrected).
    pub fn integrate<G: FnMut(f64) -> f64>(&self, t: f64, mut g: G) -> Result<f64> {
        let (first, last) = self.index_range(t)?;
        let mut sum = 0.0;
        self.for_each_weight(t, first, last, |x, w| {
            if w != 0.0 {
                sum += w * g(x);
            }
        });
        Ok(sum)
    }
}

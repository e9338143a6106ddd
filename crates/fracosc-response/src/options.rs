//! Initial conditions, method choices and their options.

use crate::error::Error;

/// The meaning of `D^α` for the initial conditions.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Derivative {
    /// Riemann–Liouville as in the paper's Eq. 5–6: `(m s² + c s^α + k) Y = F + m s y0 + m y1`.
    RiemannLiouville,
    /// Caputo: the right side gains `c y0 s^{α−1}`.
    Caputo,
}

impl Derivative {
    /// `"rl"` or `"caputo"`, as on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Derivative::RiemannLiouville => "rl",
            Derivative::Caputo => "caputo",
        }
    }
}

/// Initial displacement `y0`, velocity `y1` and the derivative convention.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InitialConditions {
    y0: f64,
    y1: f64,
    derivative: Derivative,
}

impl InitialConditions {
    /// `y(0) = y0`, `ẏ(0) = y1`.
    ///
    /// # Errors
    /// [`Error::Parameter`] when `y0` or `y1` is not finite.
    ///
    /// # Examples
    /// ```
    /// use fracosc_response::{Derivative, InitialConditions};
    /// let ic = InitialConditions::new(1.0, 0.0, Derivative::Caputo)?;
    /// assert_eq!(ic.y0(), 1.0);
    /// # Ok::<(), fracosc_response::Error>(())
    /// ```
    pub fn new(y0: f64, y1: f64, derivative: Derivative) -> Result<InitialConditions, Error> {
        for (name, v) in [("y0", y0), ("y1", y1)] {
            if !v.is_finite() {
                return Err(Error::Parameter {
                    name,
                    value: v,
                    allowed: "a finite initial value",
                });
            }
        }
        Ok(InitialConditions { y0, y1, derivative })
    }
    /// At rest: `y0 = y1 = 0` (both conventions agree).
    pub fn rest() -> InitialConditions {
        InitialConditions {
            y0: 0.0,
            y1: 0.0,
            derivative: Derivative::RiemannLiouville,
        }
    }
    /// `y(0)`.
    pub fn y0(&self) -> f64 {
        self.y0
    }
    /// `ẏ(0)`.
    pub fn y1(&self) -> f64 {
        self.y1
    }
    /// The convention.
    pub fn derivative(&self) -> Derivative {
        self.derivative
    }
}

/// Options of the Duhamel quadrature.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuadratureOptions {
    rtol: f64,
    grid: QuadratureGrid,
}

/// How the quadrature covers many output times.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum QuadratureGrid {
    /// Stepping from four distinct output times on (the kernel permitting), one adaptive
    /// quadrature per point otherwise.
    #[default]
    Auto,
    /// One adaptive quadrature per output time (the cost grows with `t` at every point).
    PerPoint,
    /// Exact stepping of the kernel's modes from one output time to the next, with the force
    /// interpolated on adaptively bisected pieces: all points for about the cost of the last.
    Stepping,
}

impl QuadratureOptions {
    /// Relative tolerance `rtol` per point, relative to `∫_0^t |G(τ) f(t−τ)| dτ`
    /// (and likewise for `ẏ`); `1e-15` is the accurate choice.
    ///
    /// # Errors
    /// [`Error::Option`] unless `1e-16 ≤ rtol ≤ 1e-2`.
    ///
    /// # Examples
    /// ```
    /// assert!(fracosc_response::QuadratureOptions::new(1e-15).is_ok());
    /// assert!(matches!(fracosc_response::QuadratureOptions::new(0.0),
    ///     Err(fracosc_response::Error::Option { name: "rtol", .. })));
    /// ```
    pub fn new(rtol: f64) -> Result<QuadratureOptions, Error> {
        if !(1e-16..=1e-2).contains(&rtol) {
            return Err(Error::Option {
                name: "rtol",
                value: rtol,
                allowed: "1e-16 <= rtol <= 1e-2",
            });
        }
        Ok(QuadratureOptions {
            rtol,
            grid: QuadratureGrid::Auto,
        })
    }
    /// The tolerance.
    pub fn rtol(&self) -> f64 {
        self.rtol
    }
    /// The same options with another way of covering the output times.
    ///
    /// # Examples
    /// ```
    /// use fracosc_response::{QuadratureGrid, QuadratureOptions};
    /// let o = QuadratureOptions::new(1e-15)?.with_grid(QuadratureGrid::PerPoint);
    /// assert_eq!(o.grid(), QuadratureGrid::PerPoint);
    /// # Ok::<(), fracosc_response::Error>(())
    /// ```
    pub fn with_grid(self, grid: QuadratureGrid) -> QuadratureOptions {
        QuadratureOptions { grid, ..self }
    }
    /// How the output times are covered.
    pub fn grid(&self) -> QuadratureGrid {
        self.grid
    }
}

/// Fewest steps on which the convolution samples a force: coarser grids cannot resolve it,
/// and the interpolation-error estimate needs interior samples to see the force at all.
pub const MIN_CONVOLUTION_STEPS: usize = 16;

/// Most steps the convolution takes (each step advances every mode of the kernel, a few
/// hundred; 10⁷ steps take seconds).
pub const MAX_CONVOLUTION_STEPS: usize = 10_000_000;

/// Options of the convolution method.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConvolutionOptions {
    steps: usize,
}

impl ConvolutionOptions {
    /// `steps` uniform steps on `[0, max t]` where a formula or closed-form force is sampled
    /// (sampled forces use their own grid and ignore this).
    ///
    /// # Errors
    /// [`Error::Option`] unless `16 ≤ steps ≤ 10⁷` ([`MIN_CONVOLUTION_STEPS`],
    /// [`MAX_CONVOLUTION_STEPS`]).
    ///
    /// # Examples
    /// ```
    /// assert!(fracosc_response::ConvolutionOptions::new(4096).is_ok());
    /// assert!(matches!(fracosc_response::ConvolutionOptions::new(2),
    ///     Err(fracosc_response::Error::Option { name: "steps", .. })));
    /// ```
    pub fn new(steps: usize) -> Result<ConvolutionOptions, Error> {
        if !(MIN_CONVOLUTION_STEPS..=MAX_CONVOLUTION_STEPS).contains(&steps) {
            return Err(Error::Option {
                name: "steps",
                value: steps as f64,
                allowed: "16 <= steps <= 1e7 (fewer steps cannot resolve the force; more take minutes)",
            });
        }
        Ok(ConvolutionOptions { steps })
    }
    /// The number of steps.
    pub fn steps(&self) -> usize {
        self.steps
    }
}

/// Which Coiflet filter family the wavelet method uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CoifletFamily {
    /// the roots printed in the paper's Table 1 (corrected), `N = 2, 4, 6`
    Paper,
    /// Daubechies' Coiflets (PyWavelets `coif{N/2}` × √2), `M1 = N`
    Standard,
}

/// Options of the paper's wavelet (Coiflet) method.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaveletOptions {
    n: usize,
    family: CoifletFamily,
    scale: u32,
}

impl WaveletOptions {
    /// Coiflet order `n` (vanishing moments; `3n` taps), family and scale `j` (step `2^{-j}`).
    /// The command line's defaults are `n = 6`, `Paper`, `j = 8`.
    ///
    /// # Errors
    /// [`Error::Option`] unless `n` is even and `2 ≤ n ≤ 10` (`Paper`: 2, 4, 6) and
    /// `0 ≤ j ≤ 20`.
    ///
    /// # Examples
    /// ```
    /// use fracosc_response::{CoifletFamily, WaveletOptions};
    /// assert!(WaveletOptions::new(6, CoifletFamily::Paper, 8).is_ok());
    /// assert!(matches!(WaveletOptions::new(8, CoifletFamily::Paper, 8),
    ///     Err(fracosc_response::Error::Option { name: "coiflet-n", .. })));
    /// ```
    pub fn new(n: usize, family: CoifletFamily, scale: u32) -> Result<WaveletOptions, Error> {
        let ok_n = match family {
            CoifletFamily::Paper => matches!(n, 2 | 4 | 6),
            CoifletFamily::Standard => n % 2 == 0 && (2..=10).contains(&n),
        };
        if !ok_n {
            return Err(Error::Option {
                name: "coiflet-n",
                value: n as f64,
                allowed: "an even order: 2, 4 or 6 for the paper family, 2..=10 for the standard one",
            });
        }
        if scale > 20 {
            return Err(Error::Option {
                name: "scale",
                value: f64::from(scale),
                allowed: "0 <= scale <= 20",
            });
        }
        Ok(WaveletOptions { n, family, scale })
    }
    /// The order `N`.
    pub fn n(&self) -> usize {
        self.n
    }
    /// The family.
    pub fn family(&self) -> CoifletFamily {
        self.family
    }
    /// The scale `j`.
    pub fn scale(&self) -> u32 {
        self.scale
    }
}

/// How to compute the forced part `∫_0^t G(t−τ) f(τ) dτ`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Method {
    /// The most accurate method that applies: closed form for no/exponential/harmonic force,
    /// quadrature (`rtol = 1e-15`) for formulas, convolution for sampled forces.
    Auto,
    /// Exact integration against exponential / harmonic forces.
    ClosedForm,
    /// The paper's Coiflet quadrature.
    Wavelet(WaveletOptions),
    /// Product integration against the piecewise-linear interpolant of `f`.
    Convolution(ConvolutionOptions),
    /// Adaptive graded Gauss–Legendre quadrature of the Duhamel integral.
    Quadrature(QuadratureOptions),
}

/// The method actually used (reported back).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MethodUsed {
    /// closed form
    ClosedForm,
    /// wavelet
    Wavelet,
    /// convolution
    Convolution,
    /// quadrature
    Quadrature,
}

impl MethodUsed {
    /// The name as on the command line: `closed-form`, `wavelet`, `convolution`, `quadrature`.
    pub fn name(self) -> &'static str {
        match self {
            MethodUsed::ClosedForm => "closed-form",
            MethodUsed::Wavelet => "wavelet",
            MethodUsed::Convolution => "convolution",
            MethodUsed::Quadrature => "quadrature",
        }
    }
}

pub use fracosc_green::Parallelism;

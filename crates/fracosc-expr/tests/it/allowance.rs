//! The one table of allowed errors of this crate's tests, each set to what the code achieves.

/// Unit roundoff of f64 relative to 1 (2^-52): one ulp of a number in [1, 2).
pub const EPS: f64 = f64::EPSILON;

/// Hand-computed table entries: values within this many ulps (relative, `EPS`) of the hand
/// value. Every entry is exact or one correctly rounded libm call away from it.
pub const TABLE_ULPS: f64 = 1.0;

/// Error of one libm call (`exp`, `ln`, `powf`) in f64, relative (below 1 ulp in glibc), used
/// in the first-order error bound of the f64-versus-MPFR property test.
pub const LIBM_CALL: f64 = EPS;

/// Error of `tanh` in f64, relative: glibc documents up to 2 ulps. With 1 ulp the bound was
/// exceeded by 3 % in 40,000 random expressions; with 2 ulps the worst measured error is 0.84
/// of the bound in 100,000 (worst error 23 eps, in expressions of up to 40 parts).
pub const LIBM_TANH: f64 = 2.0 * EPS;

/// Error of one IEEE operation or of reading a decimal literal (half an ulp), relative.
pub const IEEE_OP: f64 = EPS / 2.0;

/// Symbolic derivative at 256 bits against a central difference with step 2^-90 at 256
/// bits: the difference is dominated by h² f''' (~1e-54 relative to the scale of f), so the
/// two agree far below this relative allowance.
pub const DERIVATIVE_VS_DIFFERENCE: f64 = 1e-40;

/// Working precision of the arbitrary-precision side of the property tests.
pub const MP_BITS: u32 = 256;

/// Piecewise formulas, f64 against MPFR away from the switching points: the f64 error of
/// the result is at most this many times the largest f64 error of its smooth pieces (a sum
/// of two pieces adds two errors), plus [`PIECEWISE_ROUNDING`] of the scale (min, max, if
/// and the indicators add no error of their own; `heaviside(..)*c` and `(..)*c + d` add one
/// product and one sum). Worst measured: 0.60 of this bound in 30,000 cases.
pub const PIECEWISE_PIECE_FACTOR: f64 = 2.0;

/// The rounding a piecewise template adds on top of its pieces, relative to the sum of the
/// pieces' magnitudes (one product and one sum: 2 half-ulps, rounded up to 2 ulps).
pub const PIECEWISE_ROUNDING: f64 = 2.0 * EPS;

/// A switching quantity counts as away from its switching point in the f64 test when its
/// magnitude exceeds this many times the sum of its two sides' measured f64 errors.
pub const PIECEWISE_MARGIN: f64 = 4.0;

/// Piecewise formulas at 256 bits against 512 bits, relative to the sum of the pieces'
/// magnitudes plus 1 (256-bit rounding is 1e-77; the pieces' conditioning costs at most
/// a few digits). Worst measured: 1.5e-71 in 30,000 cases.
pub const PIECEWISE_MP_256_VS_512: f64 = 1e-70;

/// A switching point of a non-affine argument found by bisection: relative distance to the
/// exact root (the argument `t^3 - c` is evaluated in f64 with condition about 1/3, so its
/// sign is right to within an ulp or two of the root). Worst measured: 1.0 eps in 30,000.
pub const BISECTED_ROOT_REL: f64 = 2.0 * EPS;

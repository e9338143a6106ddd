//! The working precision of the arbitrary-precision path, in bits.

use crate::error::{Error, Result};

/// Precision of rug `Float` results in bits, checked against the supported range.
///
/// The range is `MIN_BITS..=MAX_BITS`: rug itself panics outside its own (much wider) range,
/// and beyond `MAX_BITS` the Newton solve of a large filter would take minutes.
///
/// # Examples
/// ```
/// use fracosc_coiflet::{Error, Precision};
/// let p = Precision::from_digits(40)?;
/// assert!(p.bits() >= 133);
/// assert!(matches!(Precision::from_bits(1 << 30), Err(Error::PrecisionOutOfRange { .. })));
/// # Ok::<(), fracosc_coiflet::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Precision(u32);

impl Precision {
    /// Smallest supported precision in bits.
    pub const MIN_BITS: u32 = 24;
    /// Largest supported precision in bits (about 4900 decimal digits).
    pub const MAX_BITS: u32 = 16_384;

    /// A precision of `bits` bits.
    ///
    /// # Errors
    /// [`Error::PrecisionOutOfRange`] outside `MIN_BITS..=MAX_BITS`.
    pub fn from_bits(bits: u32) -> Result<Self> {
        if (Self::MIN_BITS..=Self::MAX_BITS).contains(&bits) {
            Ok(Self(bits))
        } else {
            Err(Error::PrecisionOutOfRange {
                bits: u64::from(bits),
                min: Self::MIN_BITS,
                max: Self::MAX_BITS,
            })
        }
    }

    /// The precision that holds `digits` significant decimal digits:
    /// `ceil(digits · log2 10) + 4` bits.
    ///
    /// # Errors
    /// [`Error::PrecisionOutOfRange`] when that many bits is outside the supported range.
    pub fn from_digits(digits: u32) -> Result<Self> {
        let bits = f64::from(fracosc_precision::digits_to_bits(f64::from(digits), 4));
        if bits > f64::from(Self::MAX_BITS) {
            return Err(Error::PrecisionOutOfRange {
                bits: bits as u64,
                min: Self::MIN_BITS,
                max: Self::MAX_BITS,
            });
        }
        Self::from_bits((bits as u32).max(Self::MIN_BITS))
    }

    /// The number of bits.
    pub fn bits(self) -> u32 {
        self.0
    }

    /// Decimal digits this precision holds, `floor((bits − 4) · log10 2)`.
    pub fn digits(self) -> u32 {
        (f64::from(self.0.saturating_sub(4)) * std::f64::consts::LOG10_2).floor() as u32
    }
}

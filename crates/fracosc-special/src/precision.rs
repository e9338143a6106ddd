//! `Precision`: a working precision in bits, checked against MPFR's range.

use crate::Error;

/// The digit limits of the arbitrary-precision path (the shared ones).
pub use fracosc_precision::{MAX_DIGITS, MIN_DIGITS};

/// A binary working precision in bits, always inside the range rug/MPFR supports
/// (rug panics outside it).
///
/// # Examples
/// ```
/// use fracosc_special::Precision;
/// let p = Precision::from_digits(30).expect("30 digits is in range");
/// assert!(p.bits() >= 100);
/// assert!(Precision::new(0).is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Precision(u32);

impl Precision {
    /// A precision of `bits` bits.
    ///
    /// # Errors
    /// [`Error::PrecisionOutOfRange`] unless `rug::float::prec_min() <= bits <= rug::float::prec_max()`.
    pub fn new(bits: u64) -> Result<Self, Error> {
        let min = u64::from(rug::float::prec_min());
        let max = u64::from(rug::float::prec_max());
        if bits < min || bits > max {
            return Err(Error::PrecisionOutOfRange {
                got: bits,
                min,
                max,
            });
        }
        let b = u32::try_from(bits).map_err(|_| Error::PrecisionOutOfRange {
            got: bits,
            min,
            max,
        })?;
        Ok(Self(b))
    }

    /// The precision that holds `digits` significant decimal digits: `ceil(digits · log2 10) + 1` bits.
    ///
    /// # Errors
    /// [`Error::DigitsOutOfRange`] unless `MIN_DIGITS <= digits <= MAX_DIGITS`.
    pub fn from_digits(digits: u32) -> Result<Self, Error> {
        check_digits(digits)?;
        Self::new(u64::from(fracosc_precision::digits_to_bits(
            f64::from(digits),
            1,
        )))
    }

    /// Number of bits.
    pub fn bits(self) -> u32 {
        self.0
    }
}

/// Checks a requested number of digits.
pub(crate) fn check_digits(digits: u32) -> Result<(), Error> {
    if (MIN_DIGITS..=MAX_DIGITS).contains(&digits) {
        Ok(())
    } else {
        Err(Error::DigitsOutOfRange {
            got: digits,
            min: MIN_DIGITS,
            max: MAX_DIGITS,
        })
    }
}

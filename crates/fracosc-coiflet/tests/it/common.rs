//! Shared helpers: cached filters, reference files, and the one tolerance table.

use std::sync::OnceLock;

use fracosc_coiflet::{CoifletFilter, Family, Precision};
use rug::Float;

/// Allowed errors, in one place.
pub mod tol {
    /// Filters (rug, 40 digits) against the 40-digit reference: absolute.
    pub const FILTER_MP: f64 = 1e-38;
    /// φ and φ^f (rug path) against the 25-digit reference: absolute.
    pub const TABLE_MP: f64 = 1e-23;
    /// φ and φ^f (f64 path) against the reference: absolute.
    pub const TABLE_F64: f64 = 1e-14;
    /// f64 path against the rug path at levels 0..=10: absolute.
    pub const F64_VS_MP: f64 = 1e-14;
    /// Defining conditions of a 40-digit filter.
    pub const CONDITIONS_MP: f64 = 1e-36;
    /// Partition of unity and other identities evaluated in f64.
    pub const IDENTITY_F64: f64 = 4e-14;
}

/// Bits used for the cached filters (40 digits).
pub const DIGITS: u32 = 40;

/// Every filter the tests use, built once per process: standard N = 2..=16, paper N = 2, 4, 6.
pub fn filters() -> &'static [CoifletFilter] {
    static CACHE: OnceLock<Vec<CoifletFilter>> = OnceLock::new();
    CACHE.get_or_init(|| {
        let p = Precision::from_digits(DIGITS).expect("40 digits is in range");
        let mut v: Vec<CoifletFilter> = (1..=8)
            .map(|k| CoifletFilter::new(2 * k, Family::Standard, p).expect("standard filter"))
            .collect();
        for n in [2, 4, 6] {
            v.push(CoifletFilter::new(n, Family::Paper, p).expect("paper filter"));
        }
        v
    })
}

/// The cached filter of order `n` and `family`.
pub fn filter(n: u32, family: Family) -> &'static CoifletFilter {
    filters()
        .iter()
        .find(|f| f.n() == n && f.family() == family)
        .expect("filter is cached")
}

/// A reference JSON file from `tests/reference/`.
pub fn reference(name: &str) -> serde_json::Value {
    let path = format!(
        "{}/../../tests/reference/{name}",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).expect("reference file is vendored");
    serde_json::from_str(&text).expect("reference file is valid JSON")
}

/// A decimal string at 256 bits.
pub fn mp(s: &str) -> Float {
    Float::with_val(256, Float::parse(s).expect("decimal string"))
}

/// `|x − y|` as f64.
pub fn absdiff(x: &Float, y: &Float) -> f64 {
    Float::with_val(256, x - y).abs().to_f64()
}

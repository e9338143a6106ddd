//! Shared test functions: reading reference files and measuring errors.

use num_complex::Complex64;
use rug::{Complex, Float};

/// Working precision for parsing references.
pub const P: u32 = 256;

/// Reads a JSON file from the repository's `tests/reference/`.
pub fn reference(name: &str) -> serde_json::Value {
    let path = format!(
        "{}/../../tests/reference/{name}",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).expect("reference file present");
    serde_json::from_str(&text).expect("reference is JSON")
}

/// Parses a parameter written as a number or an expression `pi/4`, `2-pi/4`.
pub fn param(s: &str) -> Float {
    let pi = Float::with_val(P, rug::float::Constant::Pi);
    match s {
        "pi/4" => pi / 4,
        "2-pi/4" => 2 - pi / 4,
        _ => Float::with_val(P, Float::parse(s).expect("decimal")),
    }
}

/// Parses a complex value written as a string (real) or {"re","im"}.
pub fn cval(v: &serde_json::Value) -> Complex {
    match v {
        serde_json::Value::String(s) => Complex::with_val(P, (param(s), 0)),
        serde_json::Value::Object(o) => Complex::with_val(
            P,
            (
                param(o["re"].as_str().expect("re")),
                param(o["im"].as_str().expect("im")),
            ),
        ),
        serde_json::Value::Number(n) => Complex::with_val(P, (n.as_f64().expect("num"), 0)),
        _ => panic!("unexpected value {v}"),
    }
}

/// Parses {"re","im"} decimal strings as the exact binary64 numbers they denote.
pub fn cval_f64(v: &serde_json::Value) -> Complex {
    let f = |k: &str| -> f64 { v[k].as_str().expect("component").parse().expect("f64") };
    Complex::with_val(P, (f("re"), f("im")))
}

/// To f64 complex.
pub fn c64(c: &Complex) -> Complex64 {
    Complex64::new(c.real().to_f64(), c.imag().to_f64())
}

/// |a − b| / |b| in high precision (b the reference).
pub fn rel(a: &Complex, b: &Complex) -> f64 {
    let d = Complex::with_val(P, a - b);
    let nd = Float::with_val(P, d.abs_ref());
    let nb = Float::with_val(P, b.abs_ref());
    if nd.is_zero() {
        0.0
    } else {
        (nd / nb).to_f64()
    }
}

/// |a − b| with a in f64.
pub fn abs_err64(a: Complex64, b: &Complex) -> f64 {
    let a = Complex::with_val(P, (a.re, a.im));
    let d = Complex::with_val(P, &a - b);
    Float::with_val(P, d.abs_ref()).to_f64()
}

/// The conditioning κ = max(1, |z E'/E|) from high-precision E and E'.
pub fn kappa(z: &Complex, e: &Complex, de: &Complex) -> f64 {
    let k = Complex::with_val(P, z * de) / e;
    Float::with_val(P, k.abs_ref()).to_f64().max(1.0)
}

/// 99th percentile of a list.
pub fn p99(v: &mut [f64]) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    if v.is_empty() {
        return 0.0;
    }
    let i = ((v.len() as f64) * 0.99).ceil() as usize;
    v[i.saturating_sub(1).min(v.len() - 1)]
}

/// The f64 value, or `None` when it was refused as outside the f64 range; any other error
/// fails the test.
pub fn repr(r: Result<Complex64, fracosc_special::Error>) -> Option<Complex64> {
    match r {
        Ok(v) => Some(v),
        Err(fracosc_special::Error::NotRepresentable { .. }) => None,
        Err(e) => panic!("unexpected error {e}"),
    }
}

/// Whether |e| lies outside the normal f64 range.
pub fn out_of_range(e: &Complex) -> bool {
    let n = Float::with_val(P, e.abs_ref());
    !(f64::MIN_POSITIVE..=f64::MAX).contains(&n)
}

//! Helpers: building models from JSON text, the largest absolute value of a response.

use fracosc_mdof::Model;

/// A model from JSON text with no CSV forces.
pub fn model(text: &str) -> Model {
    Model::from_json(text, &|f| Err(format!("no csv in these tests ({f})"))).expect("valid model")
}

/// `max |x|` over all degrees of freedom and times.
pub fn max_abs(a: &[Vec<f64>]) -> f64 {
    a.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()))
}

/// `max |a − b|`.
pub fn max_diff(a: &[Vec<f64>], b: &[Vec<f64>]) -> f64 {
    a.iter()
        .flatten()
        .zip(b.iter().flatten())
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
}

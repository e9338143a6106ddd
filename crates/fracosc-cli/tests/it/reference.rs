//! Loading the reference values computed outside this project (`tests/reference/`).

/// Reads `tests/reference/NAME` as JSON.
pub fn load(name: &str) -> serde_json::Value {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/reference/");
    let text = std::fs::read_to_string(format!("{path}{name}")).expect("reference file");
    serde_json::from_str(&text).expect("reference JSON")
}

/// A decimal string (or number) as f64.
pub fn f(v: &serde_json::Value) -> f64 {
    match v {
        serde_json::Value::String(s) => s.parse().expect("decimal string"),
        other => other.as_f64().expect("number"),
    }
}

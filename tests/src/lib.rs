//! Shared helpers for fracosc's cross-crate tests: locating and loading the reference values
//! computed outside this project (`tests/reference/`, see its README).

use std::path::PathBuf;

/// The directory holding the vendored reference files.
pub fn reference_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("reference")
}

/// Loads one reference file (e.g. `"green.json"`) as JSON.
///
/// # Errors
/// A message naming the file when it is missing or not valid JSON.
pub fn load(name: &str) -> Result<serde_json::Value, String> {
    let path = reference_dir().join(name);
    let text = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    serde_json::from_str(&text).map_err(|e| format!("{} is not valid JSON: {e}", path.display()))
}

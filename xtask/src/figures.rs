//! `cargo xtask figures`: regenerates `docs/figures/` (SVG, PNG, PDF and CSV of the paper's
//! Figures 1–4, drawn from `fracosc-paper`'s data) by running `fracosc figure all`.

use std::process::Command;

/// Runs `fracosc figure all --out docs/figures` through cargo.
pub fn run() -> Result<(), String> {
    let root = crate::project_root();
    let out = root.join("docs").join("figures");
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
    let status = Command::new(cargo)
        .current_dir(&root)
        .args([
            "run",
            "--quiet",
            "--package",
            "fracosc-cli",
            "--",
            "figure",
            "all",
            "--out",
        ])
        .arg(&out)
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("`fracosc figure all` failed ({status})"))
    }
}

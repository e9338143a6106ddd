//! `cargo xtask figures`: regenerates `docs/figures/` (SVG, PNG, PDF and CSV of the paper's
//! Figures 1–4, of the Bagley–Torvik figure, of the frequency and random figures and of the
//! several-degrees-of-freedom figure, drawn from `fracosc-paper`'s data) by running
//! `fracosc figure all`, `bagley-torvik`, `frf`, `transient`, `random` and `mdof`.

use std::process::Command;

/// Runs `fracosc figure all --out docs/figures`, then `bagley-torvik`, `frf`, `transient`,
/// `random` and `mdof`, through cargo.
pub fn run() -> Result<(), String> {
    let root = crate::project_root();
    let out = root.join("docs").join("figures");
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
    for which in ["all", "bagley-torvik", "frf", "transient", "random", "mdof"] {
        let status = Command::new(&cargo)
            .current_dir(&root)
            .args([
                "run",
                "--quiet",
                "--package",
                "fracosc-cli",
                "--",
                "figure",
                which,
                "--out",
            ])
            .arg(&out)
            .status()
            .map_err(|e| format!("cannot run cargo: {e}"))?;
        if !status.success() {
            return Err(format!("`fracosc figure {which}` failed ({status})"));
        }
    }
    Ok(())
}

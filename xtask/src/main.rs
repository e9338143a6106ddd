//! `cargo xtask`: project automation. One module per task.
//!
//! ```text
//! cargo xtask tables [--check]   regenerate (or verify) the committed reference tables
//! cargo xtask figures            regenerate docs/figures/ (the paper's Figures 1–4)
//! cargo xtask extensive [PKG…]   run the FRACOSC_EXTENSIVE=1 tests of every package that has
//!                                them (found by searching the sources) and print a summary
//! ```

mod extensive;
mod figures;
mod tables;

use std::path::PathBuf;
use std::process::ExitCode;

/// The workspace root, found from this crate's manifest directory.
pub fn project_root() -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    dir.parent().map(PathBuf::from).unwrap_or(dir)
}

fn usage() -> ExitCode {
    eprintln!(
        "usage: cargo xtask tables [--check] | cargo xtask figures | cargo xtask extensive [PACKAGE...]"
    );
    ExitCode::from(2)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("tables") => {
            let check = match args.get(1).map(String::as_str) {
                None => false,
                Some("--check") => true,
                Some(_) => return usage(),
            };
            match tables::run(check) {
                Ok(()) => ExitCode::SUCCESS,
                Err(msg) => {
                    eprintln!("xtask tables: {msg}");
                    ExitCode::FAILURE
                }
            }
        }
        Some("extensive") => match extensive::run(&args[1..]) {
            Ok(()) => ExitCode::SUCCESS,
            Err(msg) => {
                eprintln!("xtask extensive: {msg}");
                ExitCode::FAILURE
            }
        },
        Some("figures") if args.len() == 1 => match figures::run() {
            Ok(()) => ExitCode::SUCCESS,
            Err(msg) => {
                eprintln!("xtask figures: {msg}");
                ExitCode::FAILURE
            }
        },
        _ => usage(),
    }
}

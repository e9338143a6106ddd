//! `cargo xtask extensive [PACKAGE…]`: the extensive test runs (`FRACOSC_EXTENSIVE=1`).
//!
//! Tests that read `FRACOSC_EXTENSIVE` run a reduced case count in CI and the full sweep
//! when it is `1`. This task finds every package with a source file that reads the variable
//! (a plain text search under `crates/` and `tests/`, so a new extensive test is picked up
//! without registering it), runs that package's test targets with `FRACOSC_EXTENSIVE=1`
//! (every test of the package, so each one that reads the variable runs in its extensive
//! form), and prints a summary: per package the files that read the variable, passed / failed
//! counts, wall time and the names of the failing tests. It exits non-zero if any test fails.
//! Naming packages on the command line restricts the run to them.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

/// The environment variable the extensive tests read.
const VAR: &str = "FRACOSC_EXTENSIVE";

/// The `name = "…"` of the `[package]` section of a manifest.
fn package_name(manifest: &Path) -> Option<String> {
    let text = std::fs::read_to_string(manifest).ok()?;
    let mut in_package = false;
    for line in text.lines() {
        let l = line.trim();
        if l.starts_with('[') {
            in_package = l == "[package]";
        } else if in_package && let Some(rest) = l.strip_prefix("name") {
            let v = rest.trim_start().strip_prefix('=')?.trim();
            return Some(v.trim_matches('"').to_string());
        }
    }
    None
}

/// The nearest directory above `file` (inclusive of its parents up to `root`) with a
/// `Cargo.toml`.
fn owning_manifest(file: &Path, root: &Path) -> Option<PathBuf> {
    let mut dir = file.parent()?;
    while dir.starts_with(root) {
        let m = dir.join("Cargo.toml");
        if m.is_file() && m != root.join("Cargo.toml") {
            return Some(m);
        }
        dir = dir.parent()?;
    }
    None
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let p = e.path();
        if p.is_dir() {
            if p.file_name().is_some_and(|n| n == "target") {
                continue;
            }
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// Packages (by name) with the files in them that read [`VAR`].
fn find(root: &Path) -> BTreeMap<String, Vec<PathBuf>> {
    let mut files = Vec::new();
    for sub in ["crates", "tests"] {
        rust_files(&root.join(sub), &mut files);
    }
    let mut out: BTreeMap<String, Vec<PathBuf>> = BTreeMap::new();
    for f in files {
        let Ok(text) = std::fs::read_to_string(&f) else {
            continue;
        };
        if !text.contains(VAR) {
            continue;
        }
        if let Some(name) = owning_manifest(&f, root).and_then(|m| package_name(&m)) {
            let rel = f.strip_prefix(root).map(Path::to_path_buf).unwrap_or(f);
            out.entry(name).or_default().push(rel);
        }
    }
    out
}

/// Counts from the `test result:` lines of libtest output, and the failing test names.
#[derive(Debug, Default)]
struct Tally {
    passed: u64,
    failed: u64,
    ignored: u64,
    failures: Vec<String>,
}

fn tally(output: &str) -> Tally {
    let mut t = Tally::default();
    let num = |s: &str, key: &str| -> u64 {
        s.split(';')
            .find_map(|part| {
                let part = part.trim();
                let (n, k) = part.rsplit_once(' ')?;
                let n = n.rsplit(' ').next()?;
                (k == key).then(|| n.parse().ok()).flatten()
            })
            .unwrap_or(0)
    };
    for line in output.lines() {
        if let Some(rest) = line.strip_prefix("test result: ") {
            t.passed += num(rest, "passed");
            t.failed += num(rest, "failed");
            t.ignored += num(rest, "ignored");
        } else if let Some(name) = line
            .strip_prefix("test ")
            .and_then(|l| l.strip_suffix(" ... FAILED"))
        {
            t.failures.push(name.to_string());
        }
    }
    t
}

/// Runs the extensive tests of every package that has them (or of `only`).
///
/// # Errors
/// A message when a package's tests fail or cargo cannot be run.
pub fn run(only: &[String]) -> Result<(), String> {
    let root = crate::project_root();
    let found = find(&root);
    if found.is_empty() {
        return Err(format!(
            "no source file under crates/ or tests/ reads {VAR}"
        ));
    }
    for name in only {
        if !found.contains_key(name) {
            return Err(format!(
                "package {name} has no test that reads {VAR} (packages that do: {})",
                found.keys().cloned().collect::<Vec<_>>().join(", ")
            ));
        }
    }
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut rows = Vec::new();
    let mut any_failed = false;
    for (name, files) in &found {
        if !only.is_empty() && !only.contains(name) {
            continue;
        }
        eprintln!("== {name}: {VAR}=1 cargo test -p {name} --tests");
        let start = Instant::now();
        let out = Command::new(&cargo)
            .current_dir(&root)
            .env(VAR, "1")
            .args(["test", "-p", name, "--tests", "--", "--color", "never"])
            .output()
            .map_err(|e| format!("cannot run {cargo}: {e}"))?;
        let secs = start.elapsed().as_secs_f64();
        let stdout = String::from_utf8_lossy(&out.stdout);
        let stderr = String::from_utf8_lossy(&out.stderr);
        let t = tally(&stdout);
        let ok = out.status.success();
        if !ok {
            any_failed = true;
            // the failures' own messages, for the log
            eprintln!("{stdout}");
            if t.passed + t.failed == 0 {
                eprintln!("{stderr}");
            }
        }
        rows.push((name.clone(), files.clone(), t, secs, ok));
    }
    println!("\nextensive runs ({VAR}=1)");
    println!(
        "{:<18} {:>7} {:>7} {:>8} {:>9}  files reading {VAR}",
        "package", "passed", "failed", "ignored", "seconds"
    );
    for (name, files, t, secs, ok) in &rows {
        let list: Vec<String> = files.iter().map(|f| f.display().to_string()).collect();
        println!(
            "{:<18} {:>7} {:>7} {:>8} {:>9.1}  {}{}",
            name,
            t.passed,
            t.failed,
            t.ignored,
            secs,
            list.join(", "),
            if *ok { "" } else { "  [FAILED]" }
        );
        for f in &t.failures {
            println!("    failed: {f}");
        }
    }
    if any_failed {
        Err("some extensive tests failed (details above)".into())
    } else {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tally_reads_libtest_summaries() {
        let out = "test a::b ... ok\ntest a::c ... FAILED\n\
                   test result: FAILED. 3 passed; 1 failed; 2 ignored; 0 measured; 0 filtered out; finished in 1.00s\n\
                   test result: ok. 4 passed; 0 failed; 0 ignored; 0 measured; 0 filtered out; finished in 0.10s\n";
        let t = tally(out);
        assert_eq!((t.passed, t.failed, t.ignored), (7, 1, 2));
        assert_eq!(t.failures, vec!["a::c".to_string()]);
    }

    #[test]
    fn finds_the_packages_that_read_the_variable() {
        let found = find(&crate::project_root());
        // fracosc-green's differential suite reads it
        let green = found.get("fracosc-green").expect("fracosc-green is found");
        assert!(
            green
                .iter()
                .any(|f| f.ends_with("tests/it/differential.rs")),
            "{green:?}"
        );
        assert!(!found.contains_key("xtask"));
    }
}

//! A small helper to run the `fracosc` binary and inspect its output.

use std::process::Command;

/// What one run of the binary produced.
pub struct Run {
    pub code: i32,
    pub stdout: String,
    pub stderr: String,
}

/// Runs `fracosc` with `args`.
pub fn fracosc(args: &[&str]) -> Run {
    let out = Command::new(env!("CARGO_BIN_EXE_fracosc"))
        .args(args)
        .output()
        .expect("the fracosc binary runs");
    Run {
        code: out.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

/// Runs and requires success; returns stdout.
pub fn ok(args: &[&str]) -> String {
    let r = fracosc(args);
    assert_eq!(r.code, 0, "fracosc {args:?} failed: {}", r.stderr);
    r.stdout
}

/// Runs and parses stdout as JSON (adds `--format json`).
pub fn json(args: &[&str]) -> serde_json::Value {
    let mut a = args.to_vec();
    a.extend(["--format", "json"]);
    let out = ok(&a);
    serde_json::from_str(&out).expect("valid JSON on stdout")
}

/// Requires the bad-input contract: exit 2, nothing on stdout, one line on stderr that
/// contains every one of `needles`.
pub fn bad(args: &[&str], needles: &[&str]) {
    let r = fracosc(args);
    assert_eq!(
        r.code, 2,
        "fracosc {args:?}: expected exit 2, got {} ({})",
        r.code, r.stderr
    );
    assert!(
        r.stdout.is_empty(),
        "fracosc {args:?} printed on stdout: {}",
        r.stdout
    );
    assert_eq!(
        r.stderr.trim_end().lines().count(),
        1,
        "not one line: {}",
        r.stderr
    );
    assert!(!r.stderr.contains("panicked"), "panic: {}", r.stderr);
    for n in needles {
        assert!(
            r.stderr.contains(n),
            "fracosc {args:?}: '{}' does not mention '{n}'",
            r.stderr.trim()
        );
    }
}

/// Runs `fracosc` with `args` and `input` on standard input.
pub fn fracosc_stdin(args: &[&str], input: &str) -> Run {
    use std::io::Write;
    use std::process::Stdio;
    let mut child = Command::new(env!("CARGO_BIN_EXE_fracosc"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the fracosc binary runs");
    let mut stdin = child.stdin.take().expect("stdin");
    let text = input.to_string();
    // written from a thread so that a large input cannot block against a full stdout pipe
    let writer = std::thread::spawn(move || {
        let _ = stdin.write_all(text.as_bytes());
    });
    let out = child.wait_with_output().expect("fracosc finishes");
    writer.join().expect("stdin writer");
    Run {
        code: out.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

/// A file under the target directory's temporary folder holding `text`; the name is made
/// unique by `tag` and the process id.
pub fn temp_file(tag: &str, text: &str) -> std::path::PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"));
    let p = dir.join(format!("fracosc-cli-{}-{tag}", std::process::id()));
    std::fs::write(&p, text).expect("temporary file");
    p
}

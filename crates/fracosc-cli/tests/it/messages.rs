//! insta snapshot of the one-line message of every bad-input path of the CLI, so that a change
//! to any message is reviewed.

use crate::support::fracosc;

const OSC: &str = "--m 1 --c 20 --k 400 --alpha pi/4";

#[test]
fn every_bad_input_message() {
    let cases: Vec<String> = [
        "frobnicate",
        "ml --alpha 0 --beta 1 --z 1",
        "ml --alpha 1 --beta nan --z 1",
        "ml --alpha 1 --beta 1 --z 1+",
        "ml --alpha 1 --beta 1 --gamma -1 --z 1",
        "ml --alpha 1 --beta 1 --deriv 99 --z 1",
        "ml --alpha 1 --beta 1 --digits 0 --z 1",
        "ml --alpha 1 --beta 1",
        "green --m 0 --c 20 --k 400 --alpha pi/4 --t 1",
        "green --m 1 --c -1 --k 400 --alpha pi/4 --t 1",
        "green --m 1 --c 20 --k -4 --alpha pi/4 --t 1",
        "green --m 1 --c 20 --k 400 --alpha 2 --t 1",
        "green {OSC} --t=-1",
        "green {OSC} --t-range 0:1:1",
        "green {OSC} --t-range 2:1:5",
        "green {OSC} --deriv 3 --t 1",
        "green {OSC}",
        "response {OSC} --force exp(-6*t --t 1",
        "response {OSC} --force foo(t) --t 1",
        "response {OSC} --force exp(-6*t) --method magic --t 1",
        "response {OSC} --force exp(-6*t) --method closed-form --t 1",
        "response {OSC} --force-exp e,-6 --t 1",
        "response {OSC} --force-harmonic tan,3 --t 1",
        "response {OSC} --force exp(-6*t) --method wavelet --coiflet-n 5 --t 1",
        "response {OSC} --force exp(-6*t) --method convolution --steps 2 --t 1",
        "response {OSC} --derivative grunwald --t 1",
        "response {OSC} --y0 x --t 1",
        "response {OSC} --force sin(2t) --t 1",
        "response {OSC} --force exp(-6*x) --t 1",
        "response {OSC} --force 1e3t --t 1",
        "response {OSC} --force t**2 --t 1",
        "response {OSC} --force (t+1))*2 --t 1",
        "response {OSC} --force {SINS} --t 1",
        "response {OSC} --force exp(-6*t) --digits 16 --t 1",
        "response {OSC} --force-csv /dev/null --digits 20 --t 1",
        "response {OSC} --force-csv /dev/zero --t 1",
        "response {OSC} --output y,bogus --t 1",
        "response {OSC} --output y,ydot,y --t 1",
        "response {OSC} --y0 1 --output yddot --t 1",
        "response {OSC} --y0 1 --output damper --t 1",
        "response {OSC} --output y,energy --digits 20 --t 1",
        "response --m 1 --c 1 --k 1 --alpha 1.5 --y1 1 --output yddot --t 0,1",
        "response {OSC} --force 8*heaviside(1-t) --output energy --t 2",
        "response {OSC} --impulse 3 --method wavelet --t 1",
        "response {OSC} --impulse 3 --y0 1 --output energy --t 1",
        "response {OSC} --impulse 3 --y1 1 --output energy --t 1",
        "response {OSC} --impulse 3 --force 1 --output energy --t 1",
        "response {OSC} --impulse 3,-1 --t 1",
        "response {OSC} --impulse 3,1,2 --t 1",
        "response {OSC} --impulse x --t 1",
        "response --m 1 --c 1 --k 1 --alpha 1.5 --impulse 3,1 --output yddot --t 1",
        "response {OSC} --force 1 --dt 0.5 --t 1",
        "response {OSC} --force 1 --column f --t 1",
        "response {OSC} --ground-acceleration /dev/null --t 1",
        "response {OSC} --ground-acceleration /dev/null --force 1 --t 1",
        "response {OSC} --ground-acceleration /dev/null --dt 0 --t 1",
        "response {OSC} --ground-acceleration /dev/null --dt x --t 1",
        "response {OSC} --ground-acceleration /dev/null --digits 20 --t 1",
        "response {OSC} --ground-acceleration - --dt 1 --t-file -",
        "response {OSC} --force exp(-6*t) --method convolution --steps 100000000 --t 1",
        "response {OSC} --force-exp=2,{DASHES},0 --t 1",
        "response {OSC} --force-harmonic=sin,{DEEP} --t 1",
        "response {OSC} --y0 1/0 --t 1",
        "green --m 1 --c 20 --k 400 --alpha (pi/4 --t 1",
        "green {OSC} --t 1,2t",
        "green {OSC} --t 1e999999",
        "ml --alpha 2^(1/0) --beta 1 --z 1",
        "ml --alpha 1 --beta 1 --digits 1001 --z 1",
        "ml --alpha 1 --beta 1 --z pi/4+pi/4i",
        "ml --alpha 1 --beta 1 --z 3+4j",
        "ml --alpha 1 --beta 1 --z 2i --gamma 2i",
        "coiflet --n 3",
        "coiflet --n 8 --family paper",
        "coiflet --n 4 --tabulate phi --level 99",
        "coiflet --n 6 --tabulate phi --level 20",
        "coiflet --n 6 --tabulate phi-integral --level 13 --digits 20",
        "figure 5 --out /tmp/fracosc-never",
        "figure all",
    ]
    .iter()
    .map(|c| {
        c.replace("{OSC}", OSC)
            .replace("{DASHES}", &format!("{}1", "-".repeat(100_000)))
            .replace("{DEEP}", &format!("{}1", "-".repeat(300)))
            .replace(
                "{SINS}",
                &format!("{}t{}", "sin(".repeat(250), ")".repeat(250)),
            )
    })
    .collect();
    let mut out = String::new();
    for c in &cases {
        let args: Vec<&str> = c.split_whitespace().collect();
        let r = fracosc(&args);
        assert_eq!(r.code, 2, "{c}: exit {}", r.code);
        assert!(r.stdout.is_empty(), "{c}: stdout {}", r.stdout);
        assert_eq!(r.stderr.lines().count(), 1, "{c}: {}", r.stderr);
        let shown = if c.len() > 120 {
            format!("{}… ({} characters)", &c[..100], c.len())
        } else {
            c.clone()
        };
        out.push_str(&format!("$ fracosc {shown}\n{}", r.stderr));
    }
    insta::assert_snapshot!(out);
}

/// The messages about sampled-load files (`--force-csv`, `--ground-acceleration`, `--dt`,
/// `--column`) and the outputs refused for them; the files' folder is shown as `{DIR}`.
#[test]
fn every_record_message() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("fracosc-messages");
    std::fs::create_dir_all(&dir).expect("a folder for the records");
    let files = [
        ("tf.csv", "t,f\n0,1\n1,1\n2,1\n"),
        ("ag3.csv", "time,acc,other\n0,0,9\n1,1,9\n"),
        ("col0.csv", "0\n1\n2\n"),
        ("two.csv", "0,1\n1,2\n"),
        ("one.csv", "a_g\n0\n1\n"),
        ("bad.csv", "t,a_g\n0,1\n1,x\n"),
        ("back.csv", "t,a_g\n0,1\n1,2\n0.5,3\n"),
        ("short.csv", "t,a_g,f\n0,1,1\n1\n"),
    ];
    for (name, text) in files {
        std::fs::write(dir.join(name), text).expect("a record");
    }
    let cases = [
        "--ground-acceleration {DIR}/ag3.csv --dt 1",
        "--ground-acceleration {DIR}/ag3.csv --column nope",
        "--force-csv {DIR}/tf.csv --dt 0.5",
        "--ground-acceleration {DIR}/col0.csv",
        "--ground-acceleration {DIR}/two.csv --dt 1",
        "--force-csv {DIR}/one.csv",
        "--ground-acceleration {DIR}/bad.csv",
        "--ground-acceleration {DIR}/back.csv",
        "--force-csv {DIR}/short.csv --column f",
        "--force-csv {DIR}/tf.csv --output y,energy",
        "--ground-acceleration {DIR}/one.csv --dt 1 --output energy",
        "--force-csv {DIR}/tf.csv --y0 1 --output yddot",
    ];
    let shown_dir = dir.display().to_string();
    let mut out = String::new();
    for c in cases {
        let line = format!("response {OSC} {c} --t 1");
        let with_dir = line.replace("{DIR}", &shown_dir);
        let args: Vec<&str> = with_dir.split_whitespace().collect();
        let r = fracosc(&args);
        assert_eq!(r.code, 2, "{line}: exit {} ({})", r.code, r.stderr);
        assert!(r.stdout.is_empty(), "{line}: stdout {}", r.stdout);
        assert_eq!(r.stderr.lines().count(), 1, "{line}: {}", r.stderr);
        out.push_str(&format!(
            "$ fracosc {line}\n{}",
            r.stderr.replace(&shown_dir, "{DIR}")
        ));
    }
    insta::assert_snapshot!(out);
}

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

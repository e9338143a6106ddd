//! Hostile input: deep nesting, long runs of signs, long inputs, node counts. Each is a typed
//! error (never a panic, a stack overflow or a long computation), and the deepest accepted
//! inputs parse, evaluate and differentiate on a small stack.

use fracosc_expr::{
    Error, Limits, MAX_DEPTH, MAX_LEN, Syntax, complex, number, number_mp, parse, parse_with,
};

fn nested(prefix: &str, n: usize, inner: &str, suffix: &str) -> String {
    let mut s = prefix.repeat(n);
    s.push_str(inner);
    s.push_str(&suffix.repeat(n));
    s
}

#[test]
fn huge_inputs_are_refused_by_length() {
    let dashes = nested("-", 100_000, "1", "");
    assert!(matches!(
        number(&dashes),
        Err(Error::TooLong { max: MAX_LEN, .. })
    ));
    assert!(matches!(
        number_mp(&dashes, 100),
        Err(Error::TooLong { .. })
    ));
    assert!(matches!(complex(&dashes), Err(Error::TooLong { .. })));
    let parens = nested("(", 100_000, "1", ")");
    assert!(matches!(
        parse(&parens, Syntax::FORMULA),
        Err(Error::TooLong { .. })
    ));
    let sum = "t+".repeat(100_000) + "t";
    assert!(matches!(
        parse(&sum, Syntax::FORMULA),
        Err(Error::TooLong { .. })
    ));
    let sins = nested("sin(", 25_000, "t", ")");
    assert!(matches!(
        parse(&sins, Syntax::FORMULA),
        Err(Error::TooLong { .. })
    ));
    // The message gives the length, not the text.
    let msg = number(&dashes).expect_err("too long").to_string();
    assert_eq!(
        msg,
        "the expression is 100001 characters long; at most 10000 are allowed"
    );
}

#[test]
fn deep_inputs_within_the_length_are_refused_by_depth() {
    let over = MAX_DEPTH + 1;
    let cases = [
        nested("-", over, "1", ""),
        nested("+", over, "1", ""),
        nested("-", 4_000, "1", ""),
        nested("(", over, "1", ")"),
        nested("(", 4_000, "1", ")"),
        nested("sin(", over, "t", ")"),
        nested("2^", over, "2", ""),
        nested("-(", 101, "1", ")"),
        nested("2^-", 101, "2", ""),
    ];
    for src in &cases {
        let e = parse(src, Syntax::FORMULA).expect_err("too deep");
        assert!(
            matches!(e, Error::TooDeep { max: MAX_DEPTH, .. }),
            "{}…: {e}",
            &src[..20]
        );
    }
}

/// The deepest accepted inputs of each kind.
fn deepest() -> Vec<String> {
    vec![
        nested("-", MAX_DEPTH, "t", ""),
        nested("(", MAX_DEPTH, "t", ")"),
        nested("sin(", MAX_DEPTH, "t", ")"),
        nested("exp(-", MAX_DEPTH / 2, "t", ")"),
        nested("t^(", MAX_DEPTH / 2, "0.5", ")"),
        nested("(1+t*", MAX_DEPTH, "t", ")"),
    ]
}

#[test]
fn the_deepest_inputs_work_on_a_small_stack() {
    // 1 MiB, half of a test thread's default: the depth limit leaves a wide margin.
    let worker = std::thread::Builder::new()
        .stack_size(1 << 20)
        .spawn(|| {
            for src in deepest() {
                let f = parse(&src, Syntax::FORMULA).unwrap_or_else(|e| panic!("{e}"));
                let _ = f.eval_f64(0.5);
                let d = f.derivative().expect("differentiates");
                let _ = d.eval_f64(0.5);
                let t = rug::Float::with_val(64, 0.5);
                let _ = f.eval_mp(&t, 64);
                let _ = d.eval_mp(&t, 64);
            }
        })
        .expect("spawns");
    worker.join().expect("no stack overflow, no panic");
}

#[test]
fn deepest_values_are_right() {
    // 200 minus signs: an even count.
    assert_eq!(number(&nested("-", MAX_DEPTH, "1", "")).ok(), Some(1.0));
    assert_eq!(
        number(&nested("-", MAX_DEPTH - 1, "1", "")).ok(),
        Some(-1.0)
    );
    assert_eq!(number(&nested("(", MAX_DEPTH, "2.5", ")")).ok(), Some(2.5));
    // 200 nested sin at t = 0 stays 0; its derivative is 1.
    let f = parse(&nested("sin(", MAX_DEPTH, "t", ")"), Syntax::FORMULA).expect("parses");
    assert_eq!(f.eval(0.0).ok(), Some(0.0));
    assert_eq!(f.derivative().and_then(|d| d.eval(0.0)).ok(), Some(1.0));
}

#[test]
fn node_limit() {
    let tight = Limits::at_most(1_000, 50, 20);
    let ok = ["t"; 10].join("+"); // 19 parts
    assert!(parse_with(&ok, Syntax::FORMULA, &tight).is_ok());
    let over = ["t"; 11].join("+"); // 21 parts
    assert!(matches!(
        parse_with(&over, Syntax::FORMULA, &tight),
        Err(Error::TooManyNodes { max: 20 })
    ));
    // Limits can only be tightened.
    let loose = Limits::at_most(usize::MAX, usize::MAX, usize::MAX);
    assert_eq!(loose, Limits::DEFAULT);
    // The longest sums allowed by the length evaluate.
    let sum = "t+".repeat(4999) + "t";
    let f = parse(&sum, Syntax::FORMULA).expect("within the limits");
    assert_eq!(f.eval(1.0).ok(), Some(5000.0));
}

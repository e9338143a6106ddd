//! Every refusal in words: the variant and the exact message for each kind of mistake.

use fracosc_expr::{Error, Syntax, complex, number, parse};

fn formula_err(src: &str) -> Error {
    match parse(src, Syntax::FORMULA) {
        Ok(_) => panic!("{src} parsed"),
        Err(e) => e,
    }
}

#[test]
fn messages_say_what_is_wrong() {
    let cases: &[(&str, &str)] = &[
        ("sin(2t)", "missing `*` between `2` and `t` at position 6"),
        ("2(t+1)", "missing `*` between `2` and `(` at position 2"),
        ("(t)(t)", "missing `*` between `)` and `(` at position 4"),
        ("2 3", "missing `*` between `2` and `3` at position 3"),
        (
            "t sin(t)",
            "missing `*` between `t` and `sin` at position 3",
        ),
        ("2e", "missing `*` between `2` and `e` at position 2"),
        (
            "exp(-6*x)",
            "unknown name 'x' at position 8; allowed: the variable t, the constants pi and e and the functions exp ln log10 sqrt abs sin cos tan sinh cosh tanh heaviside step min max if",
        ),
        (
            "e3*t",
            "unknown name 'e3' at position 1; allowed: the variable t, the constants pi and e and the functions exp ln log10 sqrt abs sin cos tan sinh cosh tanh heaviside step min max if",
        ),
        (
            "(t+1",
            "unbalanced parenthesis at position 1: '(' is never closed",
        ),
        (
            "exp(-6*t",
            "unbalanced parenthesis at position 4: '(' is never closed",
        ),
        (
            "t+1)",
            "unbalanced parenthesis at position 4: ')' has no matching '('",
        ),
        (
            ")(",
            "unbalanced parenthesis at position 1: ')' has no matching '('",
        ),
        (
            "1+",
            "expected a number, name or '(' after '+' at position 2, found the end",
        ),
        (
            "2*/3",
            "expected a number, name or '(' after '*' at position 2, found '/'",
        ),
        (
            "2^",
            "expected a number, name or '(' after '^' at position 2, found the end",
        ),
        (
            "*2",
            "unexpected '*' at position 1: a number, name or '(' is expected here",
        ),
        (
            "(*2)",
            "unexpected '*' at position 2: a number, name or '(' is expected here",
        ),
        (
            "t**2",
            "'**' at position 3 is not an operator: write ^ for powers (t^2)",
        ),
        ("()", "empty parentheses at position 1"),
        ("sin()", "empty parentheses at position 4"),
        (
            "sin t",
            "function 'sin' at position 1 needs its argument in parentheses, as in sin(t)",
        ),
        (
            "sin^2(t)",
            "function 'sin' at position 1 needs its argument in parentheses, as in sin(t)",
        ),
        ("2πt", "unexpected character 'π' at position 2; write pi"),
        (
            "2×t",
            "unexpected character '×' at position 2; write * for multiplication",
        ),
        (
            "1,2",
            "unexpected character ',' at position 2; one value is expected here (lists are separated by the flag, not inside a value)",
        ),
        ("t # comment", "unexpected character '#' at position 3"),
        (
            ".",
            "unexpected character '.' at position 1; a number needs a digit (0.5, .5 or 5.)",
        ),
        ("", "empty expression"),
        ("   ", "empty expression"),
        ("nan", "'nan' is not a finite number"),
        ("Inf*t", "'Inf' is not a finite number"),
        (
            "2i*t",
            "imaginary number '2i' at position 1 is not allowed here: the value must be real",
        ),
        (
            "i*t",
            "imaginary number 'i' at position 1 is not allowed here: the value must be real",
        ),
        ("1e999999", "the exponent of '1e999999' is beyond ±100000"),
    ];
    for &(src, want) in cases {
        assert_eq!(formula_err(src).to_string(), want, "{src}");
    }
}

#[test]
fn variants_match() {
    assert!(
        matches!(formula_err("sin(2t)"), Error::MissingOperator { ref left, ref right, pos: 6 } if left == "2" && right == "t")
    );
    assert!(
        matches!(formula_err("foo(t)"), Error::UnknownName { ref name, pos: 1, .. } if name == "foo")
    );
    assert!(matches!(
        formula_err("exp(-6*t"),
        Error::Unbalanced { pos: 4, .. }
    ));
    assert!(matches!(number("t"), Err(Error::UnknownName { ref name, .. }) if name == "t"));
    assert!(matches!(number("x"), Err(Error::UnknownName { ref name, .. }) if name == "x"));
    assert!(matches!(number("1/0"), Err(Error::NotFinite { .. })));
    assert!(matches!(number("1e400"), Err(Error::NotFinite { .. })));
    assert!(matches!(number("ln(-1)"), Err(Error::NotFinite { .. })));
    assert!(matches!(number("0*(1/0)"), Err(Error::NotFinite { .. })));
    assert!(matches!(number("1/(1/0)"), Err(Error::NotFinite { .. })));
    assert!(matches!(number("(-8)^(1/3)"), Err(Error::NotFinite { .. })));
    assert!(matches!(
        number("2i"),
        Err(Error::ImaginaryNotAllowed { .. })
    ));
    assert!(matches!(
        complex("sin(i)"),
        Err(Error::ComplexUnsupported { .. })
    ));
    assert!(matches!(
        complex("2^i"),
        Err(Error::ComplexUnsupported { .. })
    ));
    assert!(matches!(complex("t"), Err(Error::UnknownName { .. })));
    let f = parse("1/t", Syntax::FORMULA).expect("parses");
    assert!(matches!(f.eval(0.0), Err(Error::NotFinite { .. })));
    assert!(matches!(f.value(), Err(Error::UsesVariable)));
    let z = parse("1+i", Syntax::COMPLEX).expect("parses");
    assert!(matches!(z.value(), Err(Error::NotReal)));
    assert!(matches!(z.eval(0.0), Err(Error::NotReal)));
}

#[test]
fn messages_quote_long_tokens_briefly() {
    let long = "7".repeat(5000);
    let e = formula_err(&format!("{long}t"));
    let msg = e.to_string();
    assert!(matches!(e, Error::MissingOperator { .. }));
    assert!(msg.len() < 200, "{msg}");
    assert!(msg.contains('…'), "{msg}");
}

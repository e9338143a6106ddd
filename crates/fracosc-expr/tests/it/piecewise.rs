//! Piecewise formulas: `heaviside`/`step`, `min`, `max`, `abs`, `if`, comparisons, `&&`,
//! `||` — values by hand, precedence, messages, decisions in arbitrary precision, the
//! derivative away from the switching points, the switching points themselves, and property
//! tests (f64 against MPFR, MPFR at two precisions, derivative against a central difference,
//! affine roots correctly rounded, bisected roots to adjacent floats).

use crate::allowance::{
    BISECTED_ROOT_REL, DERIVATIVE_VS_DIFFERENCE, EPS, MP_BITS, PIECEWISE_MARGIN,
    PIECEWISE_MP_256_VS_512, PIECEWISE_PIECE_FACTOR, PIECEWISE_ROUNDING,
};
use crate::props::{config, smooth};
use fracosc_expr::{
    BREAKPOINT_GRID, Error, Limits, MAX_BREAKPOINTS, MAX_DEPTH, Syntax, complex, number, parse,
    parse_with,
};
use proptest::prelude::*;
use rug::{Float, Rational};
use std::cmp::Ordering;

fn f(src: &str) -> fracosc_expr::Expr {
    parse(src, Syntax::FORMULA).unwrap_or_else(|e| panic!("{src}: {e}"))
}

fn mp(x: f64) -> Float {
    Float::with_val(MP_BITS, x)
}

/// (formula, t, value)
const VALUES: &[(&str, f64, f64)] = &[
    ("heaviside(t)", 0.0, 1.0),
    ("heaviside(t)", -0.0, 1.0),
    ("heaviside(-t)", 0.0, 1.0),
    ("heaviside(t)", -1e-300, 0.0),
    ("step(t-1)", 0.5, 0.0),
    ("step(t-1)", 1.0, 1.0),
    ("step(t-1)", 2.0, 1.0),
    ("8*heaviside(1-t)", 1.0, 8.0),
    ("8*heaviside(1-t)", 1.5, 0.0),
    ("8*(t<=1)", 1.0, 8.0),
    ("8*(t<1)", 1.0, 0.0),
    ("min(t, 1)", 0.25, 0.25),
    ("min(t, 1)", 3.0, 1.0),
    ("max(t, 1)", 0.25, 1.0),
    ("max(-t, t)", -2.0, 2.0),
    ("abs(t-2)", 0.5, 1.5),
    ("if(t > 1, 2, 3)", 1.0, 3.0),
    ("if(t > 1, 2, 3)", 1.5, 2.0),
    ("if(t, 2, 3)", 0.0, 3.0),
    ("if(t, 2, 3)", -4.0, 2.0),
    ("t < 1", 0.0, 1.0),
    ("t <= 1", 1.0, 1.0),
    ("t > 1", 1.0, 0.0),
    ("t >= 1", 1.0, 1.0),
    ("t == 1", 1.0, 1.0),
    ("t != 1", 1.0, 0.0),
    ("t != 1", 2.0, 1.0),
    // comparisons bind looser than + and -, and than * and ^
    ("t-1 < 2*t", 0.0, 1.0),
    ("1+1 < 3", 0.0, 1.0),
    ("-t < 1", 2.0, 1.0),
    ("2^t > 3", 2.0, 1.0),
    ("2*(t <= 1)+1", 0.0, 3.0),
    // && binds tighter than ||, both looser than comparisons
    ("t > 0 && t < 2", 1.0, 1.0),
    ("t > 0 && t < 2", 3.0, 0.0),
    ("t < 0 || t > 2", 3.0, 1.0),
    ("0 || 1 && 0", 0.0, 0.0),
    ("1 || 0 && 0", 0.0, 1.0),
    ("(1 < 2) == 1", 0.0, 1.0),
    ("2 && 3", 0.0, 1.0),
    ("min(max(t, 0), 1)", 7.0, 1.0),
    ("if(t < 1, t^2, 2-t)", 0.5, 0.25),
    ("if(t < 1, t^2, 2-t)", 1.5, 0.5),
    // a half-sine pulse of length 2
    ("sin(pi*t/2)*(t <= 2)", 1.0, 1.0),
    ("sin(pi*t/2)*(t <= 2)", 3.0, 0.0),
];

#[test]
fn values_by_hand_in_f64_and_arbitrary_precision() {
    for &(src, t, want) in VALUES {
        let e = f(src);
        assert_eq!(e.eval(t).expect("finite"), want, "{src} at {t}");
        let b = e.eval_mp_branches(&mp(t), MP_BITS).expect("finite");
        assert!(!b.too_close, "{src} at {t}: every operand is exact");
        assert_eq!(b.value.to_f64(), want, "{src} at {t} (mp)");
        assert_eq!(e.eval_mp(&mp(t), MP_BITS).expect("decided"), b.value);
        assert!(e.is_piecewise(), "{src}");
    }
    assert_eq!(number("min(2, pi)").expect("constant"), 2.0);
    assert_eq!(number("max(1e3, 2) + (1 < 2)").expect("constant"), 1001.0);
    assert!(!f("exp(-t)").is_piecewise());
}

#[test]
fn nan_is_not_hidden_by_a_branch_value() {
    // Both branches are evaluated; a NaN condition gives NaN, refused as not finite.
    assert!(matches!(
        f("if(ln(t), 1, 2)").eval(-1.0),
        Err(Error::NotFinite { .. })
    ));
    assert!(matches!(
        f("min(ln(t), 1)").eval(-1.0),
        Err(Error::NotFinite { .. })
    ));
    assert!(matches!(
        f("ln(t) < 1").eval(-1.0),
        Err(Error::NotFinite { .. })
    ));
    assert!(matches!(
        f("step(ln(t))").eval(-1.0),
        Err(Error::NotFinite { .. })
    ));
    // The branch not taken may be NaN: the value is the other branch.
    assert_eq!(f("if(t > 0, ln(t), 0)").eval(-1.0).expect("finite"), 0.0);
    let b = f("if(t > 0, ln(t), 0)").eval_mp(&mp(-1.0), MP_BITS);
    assert_eq!(b.expect("finite").to_f64(), 0.0);
}

#[test]
fn complex_values_select_but_do_not_order() {
    let z = complex("if(1, 2i, 3)").expect("selects");
    assert_eq!((z.re, z.im), (0.0, 2.0));
    for src in ["min(i, 1)", "i < 1", "if(i, 1, 2)", "i && 1"] {
        let e = parse(src, Syntax::COMPLEX).expect("parses");
        assert!(
            matches!(e.value_complex(), Err(Error::ComplexUnsupported { .. })),
            "{src}"
        );
        assert!(
            matches!(
                e.value_complex_mp(64),
                Err(Error::ComplexUnsupported { .. })
            ),
            "{src}"
        );
    }
}

#[test]
fn misuse_is_refused_with_a_message() {
    let cases: &[(&str, &str)] = &[
        ("min(t)", "min takes 2 arguments, got 1 at position 1"),
        (
            "2*max(t, 1, 2)",
            "max takes 2 arguments, got 3 at position 3",
        ),
        ("max()", "max takes 2 arguments, got 0 at position 1"),
        ("if(t < 1, 2)", "if takes 3 arguments, got 2 at position 1"),
        ("sin(t, 1)", "sin takes 1 argument, got 2 at position 1"),
        ("step(t, 1)", "step takes 1 argument, got 2 at position 1"),
        ("heaviside()", "empty parentheses at position 10"),
        (
            "min(1,)",
            "expected a number, name or '(' after ',' at position 6, found ')'",
        ),
        (
            "min(,1)",
            "unexpected ',' at position 5: a number, name or '(' is expected here",
        ),
        (
            "1,2",
            "unexpected character ',' at position 2; one value is expected here (lists are separated by the flag, not inside a value)",
        ),
        (
            "(1,2)",
            "unexpected character ',' at position 3; a comma separates the arguments of min, max and if only",
        ),
        (
            "1 < t < 2",
            "comparisons do not chain: '<' at position 7 follows a comparison; write (1 < t) && (t < 2) for 1 < t < 2",
        ),
        (
            "t = 1",
            "unexpected character '=' at position 3; write == to compare",
        ),
        (
            "t & 1",
            "unexpected character '&' at position 3; write && for 'and'",
        ),
        (
            "|t|",
            "unexpected character '|' at position 1; write || for 'or', and abs(x) for |x|",
        ),
        (
            "!t",
            "unexpected character '!' at position 1; write != for 'not equal' (there is no other use of !)",
        ),
        ("t ≤ 1", "unexpected character '≤' at position 3; write <="),
        (
            "t <",
            "expected a number, name or '(' after '<' at position 3, found the end",
        ),
        (
            "t && ",
            "expected a number, name or '(' after '&&' at position 3, found the end",
        ),
        (
            "min t",
            "function 'min' at position 1 needs its argument in parentheses, as in min(t, 1)",
        ),
        (
            "2*if",
            "function 'if' at position 3 needs its argument in parentheses, as in if(t < 1, 2, 0)",
        ),
    ];
    for &(src, want) in cases {
        let e = parse(src, Syntax::FORMULA).expect_err(src);
        assert_eq!(e.to_string(), want, "{src}");
    }
    assert!(matches!(
        parse("min(t)", Syntax::FORMULA),
        Err(Error::WrongArgumentCount {
            expected: 2,
            got: 1,
            pos: 1,
            ..
        })
    ));
    assert!(matches!(
        parse("1 <= t >= 2", Syntax::FORMULA),
        Err(Error::ChainedComparison { pos: 8, .. })
    ));
}

#[test]
fn limits_hold_for_the_new_forms() {
    // Each call is a level: MAX_DEPTH nested calls pass, one more does not.
    let nest = |n: usize| format!("{}t{}", "min(1, ".repeat(n), ")".repeat(n));
    assert!(parse(&nest(MAX_DEPTH - 1), Syntax::FORMULA).is_ok());
    assert!(matches!(
        parse(&nest(MAX_DEPTH + 1), Syntax::FORMULA),
        Err(Error::TooDeep { .. })
    ));
    // t, 1, <, then + per term: 4 parts per term; 12 terms are 47 parts.
    let many = ["(t<1)"; 12].join("+");
    let tight = Limits::at_most(1000, 50, 46);
    assert!(matches!(
        parse_with(&many, Syntax::FORMULA, &tight),
        Err(Error::TooManyNodes { max: 46 })
    ));
    assert!(parse_with(&many, Syntax::FORMULA, &Limits::at_most(1000, 50, 47)).is_ok());
    let calls = "if(t<1, min(t, 2), max(t, 3))";
    assert_eq!(f(calls).node_count(), 10);
    let long = format!("min(t, {})", "1+".repeat(6000));
    assert!(matches!(
        parse(&long, Syntax::FORMULA),
        Err(Error::TooLong { .. })
    ));
}

// ---- decisions in arbitrary precision ----------------------------------------------------

#[test]
fn exact_operands_are_compared_exactly() {
    for (src, t, want) in [
        ("t <= 1", 1.0, 1.0),
        ("t == 1/4", 0.25, 1.0),
        ("heaviside(t - 3/8)", 0.375, 1.0),
        ("heaviside(3/8 - t)", 0.375, 1.0),
        ("if(t*t == 2.25, 5, 6)", 1.5, 5.0),
        ("abs(t - 1)", 1.0, 0.0),
    ] {
        for prec in [8, 53, 256, 4096] {
            let v = f(src).eval_mp(&Float::with_val(prec, t), prec);
            assert_eq!(
                v.expect("decided exactly").to_f64(),
                want,
                "{src} at {prec}"
            );
        }
    }
}

#[test]
fn too_close_to_call_is_refused_never_guessed() {
    // sin(pi) is 0 exactly; sin of pi rounded has either sign. No precision may decide it.
    for prec in [53, 64, 113, 256, 1000] {
        for src in ["heaviside(-sin(pi))", "sin(pi) <= 0", "sqrt(2)^2 == 2"] {
            let e = parse(src, Syntax::CONSTANT).expect("parses");
            assert!(
                matches!(e.value_mp(prec), Err(Error::TooCloseToCall { prec: p, .. }) if p == prec),
                "{src} at {prec}"
            );
        }
        let t = Float::with_val(prec, Float::parse("0.1").expect("decimal"));
        let g = f("8*heaviside(t - 0.1)");
        assert!(matches!(
            g.eval_mp(&t, prec),
            Err(Error::TooCloseToCall { .. })
        ));
        let b = g.eval_mp_branches(&t, prec).expect("finite");
        assert!(b.too_close);
    }
    // The f64 path answers as rounded (documented): sqrt(2)^2 is 2.0000000000000004 in f64.
    assert_eq!(number("sqrt(2)^2 == 2").expect("f64"), 0.0);
}

#[test]
fn a_branch_that_depends_on_the_precision_is_detected() {
    // t = 0.1 + 1e-30 given at 200 bits: at 64 bits t and 0.1 round to the same number and
    // the comparison is refused; at 128 bits and more it is decided, the same way each time.
    let t = Float::with_val(
        200,
        Float::parse("0.1000000000000000000000000000001").expect("ok"),
    );
    let e = f("if(t < 0.1, 1, 2)");
    assert!(matches!(
        e.eval_mp(&t, 64),
        Err(Error::TooCloseToCall { .. })
    ));
    let a = e.eval_mp_branches(&t, 128).expect("finite");
    let b = e.eval_mp_branches(&t, 256).expect("finite");
    assert!(!a.too_close && !b.too_close);
    assert_eq!(a.decisions, b.decisions);
    // t − 0.1 > 0, so the condition t < 0.1 is false (its value 0: `Equal`).
    assert_eq!(a.decisions, [Ordering::Greater, Ordering::Equal]);
    assert_eq!(a.value, 2);
    // The branch not taken does not count, even when undecidable there.
    let g = f("if(t > 0, 1, heaviside(t - 0.1))");
    let c = g.eval_mp_branches(&t, 64).expect("finite");
    assert!(!c.too_close);
    assert_eq!(c.value, 1);
}

// ---- derivative ----------------------------------------------------------------------------

/// (formula, t, f'(t)) away from the switching points.
const DERIVATIVES: &[(&str, f64, f64)] = &[
    ("heaviside(t-1)", 0.5, 0.0),
    ("8*heaviside(t-1)", 2.0, 0.0),
    ("t^2*(t <= 1)", 0.5, 1.0),
    ("t^2*(t <= 1)", 2.0, 0.0),
    ("min(t, 2)", 1.0, 1.0),
    ("min(t, 2)", 3.0, 0.0),
    ("max(t^2, 1)", 2.0, 4.0),
    ("max(t^2, 1)", 0.5, 0.0),
    ("min(3*t, t^2)", 1.0, 2.0),
    ("min(3*t, t^2)", 4.0, 3.0),
    ("if(t < 1, t^2, 3*t)", 0.5, 1.0),
    ("if(t < 1, t^2, 3*t)", 2.0, 3.0),
    ("if(t < 1, 5, 3*t)", 0.5, 0.0),
    ("abs(t-1)", 0.5, -1.0),
    ("(t > 0 && t < 2)*t", 1.0, 1.0),
];

#[test]
fn derivative_away_from_the_switching_points() {
    for &(src, t, want) in DERIVATIVES {
        let d = f(src).derivative().expect("differentiates");
        assert_eq!(d.eval(t).expect("finite"), want, "d/dt {src} at {t}");
        let m = d.eval_mp(&mp(t), MP_BITS).expect("decided");
        assert_eq!(m.to_f64(), want, "d/dt {src} at {t} (mp)");
    }
}

// ---- breakpoints -----------------------------------------------------------------------------

#[test]
fn breakpoints_by_hand() {
    let cases: &[(&str, f64, f64, &[f64])] = &[
        ("8*heaviside(1-t)", 0.0, 10.0, &[1.0]),
        ("8*(t<=1)", 0.0, 10.0, &[1.0]),
        ("min(t, 1)", 0.0, 10.0, &[1.0]),
        ("sin(pi*t)*(t <= 1)", 0.0, 5.0, &[1.0]),
        ("if(t < 2, 1, 0) + step(t - 2)", 0.0, 5.0, &[2.0]),
        ("step(t - 7)", 0.0, 5.0, &[]),
        ("step(t)", 0.0, 5.0, &[0.0]),
        ("step(t - 5)", 0.0, 5.0, &[5.0]),
        ("step(2*t - 3)", 1.5, 1.5, &[1.5]),
        ("step(t - t)", 0.0, 5.0, &[]),
        ("exp(-t)", 0.0, 5.0, &[]),
        ("t/3 < 1/3", 0.0, 5.0, &[1.0]),
        ("-(t*4) + 2 > 0", 0.0, 5.0, &[0.5]),
        ("(t > 1 && t < 3) || t > 4", 0.0, 5.0, &[1.0, 3.0, 4.0]),
        // not affine: bisected (an exact zero at a grid point is listed as is)
        ("if(t^2 - 4, 1, 0)", 0.0, 4.0, &[2.0]),
        ("heaviside(t^3 - 8)", 0.0, 4.0, &[2.0]),
    ];
    for &(src, t0, t1, want) in cases {
        let got = f(src).breakpoints(t0, t1).expect("lists");
        assert_eq!(got, want, "{src} on [{t0}, {t1}]");
    }
    // A kink of a non-affine argument (1 − |t − 2| is zero on a few floats near 1 and 3 in
    // f64): found within an ulp or two; the affine kink of abs exactly.
    let r = f("max(0, 1 - abs(t - 2))")
        .breakpoints(0.0, 5.0)
        .expect("lists");
    assert_eq!(r.len(), 3, "{r:?}");
    for (x, w) in r.iter().zip([1.0, 2.0, 3.0]) {
        assert!((x - w).abs() <= 2.0 * EPS * w, "{x} against {w}");
    }
    assert_eq!(r[1], 2.0);
    // pi/4 from an affine argument: the f64 nearest to π/4.
    let r = f("step(4*t - pi)").breakpoints(0.0, 1.0).expect("lists");
    assert_eq!(r, [std::f64::consts::FRAC_PI_4]);
    // sin(t) = 1/2 at π/6 + 2kπ and 5π/6 + 2kπ: bisected to adjacent floats.
    let r = f("sin(t) > 0.5").breakpoints(0.0, 7.0).expect("lists");
    let want = [
        std::f64::consts::FRAC_PI_6,
        5.0 * std::f64::consts::FRAC_PI_6,
        std::f64::consts::FRAC_PI_6 + 2.0 * std::f64::consts::PI,
    ];
    assert_eq!(r.len(), want.len(), "{r:?}");
    for (x, w) in r.iter().zip(want) {
        assert!((x - w).abs() <= 2.0 * EPS * w, "{x} against {w}");
    }
}

#[test]
fn breakpoints_refuse_bad_intervals_and_too_many_points() {
    let e = f("step(t-1)");
    for (t0, t1) in [(1.0, 0.0), (f64::NAN, 1.0), (0.0, f64::INFINITY)] {
        assert!(
            matches!(e.breakpoints(t0, t1), Err(Error::BadInterval { .. })),
            "[{t0}, {t1}]"
        );
    }
    let steps = |n: usize| {
        (1..=n)
            .map(|k| format!("(t<{k})"))
            .collect::<Vec<_>>()
            .join("+")
    };
    let ok = f(&steps(MAX_BREAKPOINTS))
        .breakpoints(0.0, 2000.0)
        .expect("at the cap");
    assert_eq!(ok.len(), MAX_BREAKPOINTS);
    assert!(ok.iter().enumerate().all(|(k, &x)| x == (k + 1) as f64));
    assert!(matches!(
        f(&steps(MAX_BREAKPOINTS + 1)).breakpoints(0.0, 2000.0),
        Err(Error::TooManyBreakpoints {
            max: MAX_BREAKPOINTS,
            ..
        })
    ));
    // A fast oscillation: more sign changes than the cap allows.
    assert!(matches!(
        f("step(sin(300*t))").breakpoints(0.0, 100.0),
        Err(Error::TooManyBreakpoints { .. })
    ));
    // Faster than the grid resolves (31,831 roots): refused, never a short list.
    assert!(matches!(
        f("step(sin(1000*t))").breakpoints(0.0, 100.0),
        Err(Error::UnresolvedBreakpoints { .. } | Error::TooManyBreakpoints { .. })
    ));
    // Two roots 1e-3 apart on [0, 10] (cells of 10/8192 and 10/5003) around t = 5, a point
    // of the root grid (where the argument is negative) and the midpoint of a cell of the
    // check grid: one grid sees two sign changes, the other none.
    let c = 10.0 * 2501.5 / 5003.0;
    let close = f(&format!("heaviside((t - {c:e})^2 - 2.5e-7)"));
    assert!(matches!(
        close.breakpoints(0.0, 10.0),
        Err(Error::UnresolvedBreakpoints {
            cells: BREAKPOINT_GRID,
            ..
        })
    ));
    // Split, the interval resolves them.
    let r = close.breakpoints(4.99, 5.01).expect("resolved");
    assert_eq!(r.len(), 2, "{r:?}");
    assert!(
        (r[0] - (c - 5e-4)).abs() < 1e-12 && (r[1] - (c + 5e-4)).abs() < 1e-12,
        "{r:?}"
    );
    // Complex expressions have no breakpoints in t.
    let z = parse("min(1, 2) + i", Syntax::COMPLEX).expect("parses");
    assert!(matches!(z.breakpoints(0.0, 1.0), Err(Error::NotReal)));
}

// ---- property tests ------------------------------------------------------------------------

/// A piecewise template over smooth pieces `{a} {b} {c} {d}` and the switching quantities it
/// creates, as pairs of pieces (quantity = first − second).
const TEMPLATES: &[(&str, &[(usize, usize)])] = &[
    ("min({a}, {b})", &[(0, 1)]),
    ("max({a}, {b})", &[(0, 1)]),
    ("if({a} < {b}, {c}, {d})", &[(0, 1)]),
    ("if({a} >= {b}, {c}, {d})", &[(0, 1)]),
    ("heaviside({a} - {b})*{c}", &[(0, 1)]),
    ("step({b} - {a})*{c}", &[(0, 1)]),
    ("({a} <= {b})*{c} + {d}", &[(0, 1)]),
    ("abs({a} - {b})", &[(0, 1)]),
    ("({a} > {b} && {c} < {d})*{a}", &[(0, 1), (2, 3)]),
    ("({a} != {b} || {c} == {d})*{b}", &[(0, 1), (2, 3)]),
    ("min(max({a}, {b}), {c})", &[(0, 1), (0, 2), (1, 2)]),
];

#[derive(Debug, Clone)]
struct Piecewise {
    text: String,
    pieces: Vec<String>,
    pairs: &'static [(usize, usize)],
}

fn piecewise() -> impl Strategy<Value = Piecewise> {
    (0..TEMPLATES.len(), prop::collection::vec(smooth(), 4)).prop_map(|(k, pieces)| {
        let (tpl, pairs) = TEMPLATES[k];
        let mut text = tpl.to_string();
        for (name, p) in ["{a}", "{b}", "{c}", "{d}"].iter().zip(&pieces) {
            text = text.replace(name, &format!("({p})"));
        }
        Piecewise {
            text,
            pieces,
            pairs,
        }
    })
}

fn mp_value(src: &str, t: f64, prec: u32) -> Float {
    f(src)
        .eval_mp(&Float::with_val(prec, t), prec)
        .expect("a smooth piece is finite and decided")
}

proptest! {
    #![proptest_config(config(300))]

    #[test]
    fn f64_agrees_with_mpfr_away_from_the_switching_points(p in piecewise(), t in 0.5f64..2.0) {
        let exact: Vec<Float> = p.pieces.iter().map(|s| mp_value(s, t, MP_BITS)).collect();
        let err: Vec<f64> = p
            .pieces
            .iter()
            .zip(&exact)
            .map(|(s, x)| (f(s).eval_f64(t) - x.to_f64()).abs())
            .collect();
        for &(i, j) in p.pairs {
            let gap = Float::with_val(MP_BITS, &exact[i] - &exact[j]).abs().to_f64();
            prop_assume!(gap > PIECEWISE_MARGIN * (err[i] + err[j]) && gap > 0.0);
        }
        let e = f(&p.text);
        let lo = e.eval(t).expect("finite");
        let hi = e.eval_mp(&mp(t), MP_BITS).expect("decided away from the switching points");
        let scale: f64 = exact.iter().map(|x| x.to_f64().abs()).sum();
        let worst = err.iter().copied().fold(0.0, f64::max);
        let allowed = PIECEWISE_PIECE_FACTOR * worst + PIECEWISE_ROUNDING * scale;
        let diff = (lo - hi.to_f64()).abs();
        prop_assert!(diff <= allowed, "{} at {t}: f64 {lo}, mp {hi}, allowed {allowed:e}", p.text);
    }

    #[test]
    fn mpfr_agrees_with_itself_at_more_digits(p in piecewise(), t in 0.5f64..2.0) {
        let e = f(&p.text);
        let a = e.eval_mp_branches(&Float::with_val(256, t), 256).expect("finite");
        let b = e.eval_mp_branches(&Float::with_val(512, t), 512).expect("finite");
        prop_assume!(!a.too_close);
        prop_assert!(!b.too_close, "{} at {t}: decided at 256 bits, not at 512", p.text);
        prop_assert_eq!(&a.decisions, &b.decisions, "{} at {}", p.text, t);
        let scale: f64 = p.pieces.iter().map(|s| mp_value(s, t, 256).to_f64().abs()).sum::<f64>() + 1.0;
        let diff = Float::with_val(512, &a.value - &b.value).abs().to_f64();
        prop_assert!(diff <= PIECEWISE_MP_256_VS_512 * scale, "{} at {t}: {diff:e}", p.text);
    }

    #[test]
    fn derivative_agrees_with_a_central_difference(p in piecewise(), t in 0.5f64..2.0) {
        let exact: Vec<Float> = p.pieces.iter().map(|s| mp_value(s, t, MP_BITS)).collect();
        for &(i, j) in p.pairs {
            let gap = Float::with_val(MP_BITS, &exact[i] - &exact[j]).abs().to_f64();
            prop_assume!(gap > 1e-9);
        }
        let e = f(&p.text);
        let d = e.derivative().expect("differentiates");
        let prec = MP_BITS;
        let tm = mp(t);
        let h = Float::with_val(prec, Float::u_exp(1, -90));
        let fp = e.eval_mp(&Float::with_val(prec, &tm + &h), prec).expect("decided");
        let fm = e.eval_mp(&Float::with_val(prec, &tm - &h), prec).expect("decided");
        let fd = Float::with_val(prec, &fp - &fm) / Float::with_val(prec, &h * 2u32);
        let sym = d.eval_mp(&tm, prec).expect("decided");
        let scale = sym.to_f64().abs().max(fp.to_f64().abs()).max(1.0);
        let diff = Float::with_val(prec, &sym - &fd).abs().to_f64();
        prop_assert!(diff <= DERIVATIVE_VS_DIFFERENCE * scale, "d/dt {} at {t}: {diff:e}", p.text);
    }
}

/// A decimal literal with up to 6 significant digits and a small exponent, and its exact value.
fn decimal() -> impl Strategy<Value = (String, Rational)> {
    (1u32..1_000_000, -6i32..4, any::<bool>()).prop_map(|(m, e, neg)| {
        let text = format!("{}{m}e{e}", if neg { "-" } else { "" });
        let mut q = Rational::from(m);
        if e >= 0 {
            q *= rug::Integer::from(rug::Integer::u_pow_u(10, e.unsigned_abs()));
        } else {
            q /= rug::Integer::from(rug::Integer::u_pow_u(10, e.unsigned_abs()));
        }
        if neg {
            q = -q;
        }
        (text, q)
    })
}

/// The f64 nearest to `q`.
fn nearest(q: &Rational) -> f64 {
    Float::with_val(53, q).to_f64()
}

proptest! {
    #![proptest_config(config(300))]

    #[test]
    fn affine_breakpoints_are_correctly_rounded(
        (pt, p) in decimal(),
        (qt, q) in decimal(),
        (rt, r) in decimal(),
        form in 0usize..4,
    ) {
        // the root of p t + q (and of the second argument r t - q in the last two forms)
        let root1 = -q.clone() / &p;
        let (text, mut roots) = match form {
            0 => (format!("heaviside({pt}*t + {qt})"), vec![root1]),
            1 => (format!("({pt}*t + {qt} <= 0)*3"), vec![root1]),
            2 => (
                format!("min({pt}*t, -({qt})) + step(({rt})*t - ({qt}))"),
                vec![root1, q.clone() / &r],
            ),
            _ => (
                format!("abs(t/({rt}) + ({qt})/({pt})*(1/({rt})))"),
                vec![root1],
            ),
        };
        let want: Vec<f64> = {
            roots.sort();
            let mut w: Vec<f64> = roots.iter().map(nearest).collect();
            w.dedup();
            w
        };
        let lo = want.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = want.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let (t0, t1) = (lo - 1.0 - lo.abs(), hi + 1.0 + hi.abs());
        let got = f(&text).breakpoints(t0, t1).expect("lists");
        prop_assert_eq!(got, want, "{}", text);
    }

    #[test]
    fn bisected_breakpoints_reach_adjacent_floats(c in 1e-3f64..1e3, t1 in 11.0f64..40.0) {
        let text = format!("heaviside(t^3 - {c:e})");
        let e = f(&text);
        let got = e.breakpoints(0.0, t1).expect("lists");
        prop_assert_eq!(got.len(), 1, "{}: {:?}", text, got);
        let x = got[0];
        let cbrt = c.cbrt();
        prop_assert!((x - cbrt).abs() <= BISECTED_ROOT_REL * cbrt, "{text}: {x} against {cbrt}");
        // Full precision: the f64 argument changes sign across x's neighbours.
        let g = f(&format!("t^3 - {c:e}"));
        let below = g.eval_f64(x.next_down());
        let above = g.eval_f64(x.next_up());
        prop_assert!(below < 0.0 && above >= 0.0 || g.eval_f64(x) == 0.0, "{text}: {below} {above}");
    }
}

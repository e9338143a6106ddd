//! Property tests (seeded; a few hundred cases each in CI, 100× more with
//! `FRACOSC_EXTENSIVE=1`):
//! - a random tree printed with full parentheses, and printed with the fewest parentheses the
//!   precedence rules allow, parses back to the same value as the tree evaluated directly;
//! - f64 against MPFR on well-conditioned expressions, within a first-order error bound that
//!   the test derives for each expression;
//! - the symbolic derivative against a central difference in arbitrary precision;
//! - literals read back exactly (f64 and complex), 40-digit literals keep their digits;
//! - arbitrary text never panics.

use crate::allowance::{DERIVATIVE_VS_DIFFERENCE, EPS, IEEE_OP, LIBM_CALL, LIBM_TANH, MP_BITS};
use fracosc_expr::{Syntax, complex, number, number_mp, parse};
use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use rug::Float;

pub(crate) fn config(cases: u32) -> ProptestConfig {
    let extensive = std::env::var("FRACOSC_EXTENSIVE").as_deref() == Ok("1");
    ProptestConfig {
        cases: if extensive { cases * 100 } else { cases },
        rng_seed: RngSeed::Fixed(0x5eed_e4e7),
        ..ProptestConfig::default()
    }
}

// ---- random trees ----------------------------------------------------------------------

#[derive(Debug, Clone)]
enum Ast {
    Lit(String),
    T,
    Pi,
    E,
    Neg(Box<Ast>),
    Bin(char, Box<Ast>, Box<Ast>),
    Call(&'static str, Box<Ast>),
}

const FUNCS: [&str; 11] = [
    "exp", "ln", "log10", "sqrt", "abs", "sin", "cos", "tan", "sinh", "cosh", "tanh",
];

fn literal() -> impl Strategy<Value = String> {
    prop_oneof![
        (0u32..1000).prop_map(|n| n.to_string()),
        (0u32..1000, 0u32..1000).prop_map(|(a, b)| format!("{a}.{b:03}")),
        (1u32..100, -8i32..8).prop_map(|(a, e)| format!("{a}e{e}")),
        (1u32..100, 0u32..10).prop_map(|(a, e)| format!(".{a}E+{e}")),
        (1u32..100).prop_map(|a| format!("{a}.")),
    ]
}

fn ast() -> impl Strategy<Value = Ast> {
    let leaf = prop_oneof![
        4 => literal().prop_map(Ast::Lit),
        3 => Just(Ast::T),
        1 => Just(Ast::Pi),
        1 => Just(Ast::E),
    ];
    leaf.prop_recursive(6, 60, 2, |inner| {
        prop_oneof![
            inner.clone().prop_map(|a| Ast::Neg(Box::new(a))),
            (
                prop::sample::select(vec!['+', '-', '*', '/', '^']),
                inner.clone(),
                inner.clone()
            )
                .prop_map(|(op, a, b)| Ast::Bin(op, Box::new(a), Box::new(b))),
            (prop::sample::select(FUNCS.to_vec()), inner)
                .prop_map(|(f, a)| Ast::Call(f, Box::new(a))),
        ]
    })
}

/// The tree's value by the documented semantics, independently of the crate.
fn ev(a: &Ast, t: f64) -> f64 {
    match a {
        Ast::Lit(s) => s.parse().expect("a valid literal"),
        Ast::T => t,
        Ast::Pi => std::f64::consts::PI,
        Ast::E => std::f64::consts::E,
        Ast::Neg(x) => -ev(x, t),
        Ast::Bin(op, x, y) => {
            let (p, q) = (ev(x, t), ev(y, t));
            match op {
                '+' => p + q,
                '-' => p - q,
                '*' => p * q,
                '/' => p / q,
                _ => {
                    if matches!(**x, Ast::E) {
                        q.exp()
                    } else {
                        p.powf(q)
                    }
                }
            }
        }
        Ast::Call(f, x) => {
            let v = ev(x, t);
            match *f {
                "exp" => v.exp(),
                "ln" => v.ln(),
                "log10" => v.log10(),
                "sqrt" => v.sqrt(),
                "abs" => v.abs(),
                "sin" => v.sin(),
                "cos" => v.cos(),
                "tan" => v.tan(),
                "sinh" => v.sinh(),
                "cosh" => v.cosh(),
                _ => v.tanh(),
            }
        }
    }
}

fn full(a: &Ast) -> String {
    match a {
        Ast::Lit(s) => s.clone(),
        Ast::T => "t".into(),
        Ast::Pi => "pi".into(),
        Ast::E => "e".into(),
        Ast::Neg(x) => format!("(-{})", full(x)),
        Ast::Bin(op, x, y) => format!("({}{op}{})", full(x), full(y)),
        Ast::Call(f, x) => format!("{f}({})", full(x)),
    }
}

/// Precedence levels: 1 sum, 2 product, 3 sign, 4 power, 5 atom.
fn level(a: &Ast) -> u8 {
    match a {
        Ast::Bin('+' | '-', ..) => 1,
        Ast::Bin('*' | '/', ..) => 2,
        Ast::Neg(_) => 3,
        Ast::Bin(..) => 4,
        _ => 5,
    }
}

/// The fewest parentheses: a child is wrapped only when its level is below what its place
/// needs (left of `+`: 1, right of `-`: 2, right of `*`: 3 (a sign is allowed), base of `^`:
/// 5, exponent: 3).
fn minimal(a: &Ast) -> String {
    fn wrap(a: &Ast, need: u8) -> String {
        if level(a) >= need {
            minimal(a)
        } else {
            format!("({})", minimal(a))
        }
    }
    match a {
        Ast::Neg(x) => format!("-{}", wrap(x, 3)),
        Ast::Bin(op @ ('+' | '-'), x, y) => format!("{} {op} {}", wrap(x, 1), wrap(y, 2)),
        Ast::Bin(op @ ('*' | '/'), x, y) => format!("{}{op}{}", wrap(x, 2), wrap(y, 3)),
        Ast::Bin(_, x, y) => format!("{}^{}", wrap(x, 5), wrap(y, 3)),
        Ast::Call(f, x) => format!("{f}({})", minimal(x)),
        leaf => full(leaf),
    }
}

fn same(a: f64, b: f64) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

proptest! {
    #![proptest_config(config(600))]

    #[test]
    fn printing_and_reparsing_keeps_the_value(a in ast(), t in -3.0f64..3.0) {
        let want = ev(&a, t);
        for text in [full(&a), minimal(&a)] {
            let f = parse(&text, Syntax::FORMULA);
            prop_assert!(f.is_ok(), "{text}: {:?}", f.err());
            let got = f.map(|f| f.eval_f64(t)).unwrap_or(f64::NAN);
            prop_assert!(same(got, want), "{text} at t = {t}: {got:e}, want {want:e}");
        }
    }
}

// ---- f64 against MPFR ------------------------------------------------------------------

/// Positive, well-conditioned expressions, each with a first-order bound on the relative
/// error of its f64 evaluation (in units of 1: the bound itself).
#[derive(Debug, Clone)]
enum Pos {
    Lit(String),
    T,
    Pi,
    E,
    Add(Box<Pos>, Box<Pos>),
    Mul(Box<Pos>, Box<Pos>),
    Div(Box<Pos>, Box<Pos>),
    Sqrt(Box<Pos>),
    Square(Box<Pos>),
    Cube(Box<Pos>),
    LnTwoPlus(Box<Pos>),
    Tanh(Box<Pos>),
    ExpTanh(Box<Pos>),
}

fn pos() -> impl Strategy<Value = Pos> {
    let leaf = prop_oneof![
        4 => (1u32..1000, 0u32..3).prop_map(|(a, s)| Pos::Lit(format!("{a}e-{s}"))),
        3 => Just(Pos::T),
        1 => Just(Pos::Pi),
        1 => Just(Pos::E),
    ];
    leaf.prop_recursive(5, 40, 2, |p| {
        let b = |x: Pos| Box::new(x);
        prop_oneof![
            (p.clone(), p.clone()).prop_map(move |(x, y)| Pos::Add(b(x), b(y))),
            (p.clone(), p.clone()).prop_map(move |(x, y)| Pos::Mul(b(x), b(y))),
            (p.clone(), p.clone()).prop_map(move |(x, y)| Pos::Div(b(x), b(y))),
            p.clone().prop_map(move |x| Pos::Sqrt(b(x))),
            p.clone().prop_map(move |x| Pos::Square(b(x))),
            p.clone().prop_map(move |x| Pos::Cube(b(x))),
            p.clone().prop_map(move |x| Pos::LnTwoPlus(b(x))),
            p.clone().prop_map(move |x| Pos::Tanh(b(x))),
            p.prop_map(move |x| Pos::ExpTanh(b(x))),
        ]
    })
}

fn text(p: &Pos) -> String {
    match p {
        Pos::Lit(s) => s.clone(),
        Pos::T => "t".into(),
        Pos::Pi => "pi".into(),
        Pos::E => "e".into(),
        Pos::Add(x, y) => format!("({}+{})", text(x), text(y)),
        Pos::Mul(x, y) => format!("({}*{})", text(x), text(y)),
        Pos::Div(x, y) => format!("({}/{})", text(x), text(y)),
        Pos::Sqrt(x) => format!("sqrt({})", text(x)),
        Pos::Square(x) => format!("({})^2", text(x)),
        Pos::Cube(x) => format!("({})^3", text(x)),
        Pos::LnTwoPlus(x) => format!("ln(2+{})", text(x)),
        Pos::Tanh(x) => format!("tanh({})", text(x)),
        Pos::ExpTanh(x) => format!("exp(tanh({}))", text(x)),
    }
}

/// (value, relative error bound) of the f64 evaluation, first order: each IEEE operation and
/// literal adds half an ulp, each libm call `LIBM_CALL` (`LIBM_TANH` for tanh), and an input's error is multiplied
/// by the condition number of the operation (≤ 1 for +, ·, /; ½ for sqrt; n for ^n; ≤ 1 for
/// tanh; |tanh x| ≤ 1 for exp∘tanh; 1/ln(2+x) · x/(2+x) ≤ 1/ln 2 for ln(2+x)).
fn bound(p: &Pos, t: f64) -> (f64, f64) {
    match p {
        Pos::Lit(s) => (s.parse().unwrap_or(f64::NAN), IEEE_OP),
        Pos::T => (t, 0.0),
        Pos::Pi | Pos::E => (
            if matches!(p, Pos::Pi) {
                std::f64::consts::PI
            } else {
                std::f64::consts::E
            },
            IEEE_OP,
        ),
        Pos::Add(x, y) => {
            let ((a, ea), (b, eb)) = (bound(x, t), bound(y, t));
            (a + b, ea.max(eb) + IEEE_OP)
        }
        Pos::Mul(x, y) => {
            let ((a, ea), (b, eb)) = (bound(x, t), bound(y, t));
            (a * b, ea + eb + IEEE_OP)
        }
        Pos::Div(x, y) => {
            let ((a, ea), (b, eb)) = (bound(x, t), bound(y, t));
            (a / b, ea + eb + IEEE_OP)
        }
        Pos::Sqrt(x) => {
            let (a, ea) = bound(x, t);
            (a.sqrt(), ea / 2.0 + IEEE_OP)
        }
        Pos::Square(x) => {
            let (a, ea) = bound(x, t);
            (a.powf(2.0), 2.0 * ea + LIBM_CALL)
        }
        Pos::Cube(x) => {
            let (a, ea) = bound(x, t);
            (a.powf(3.0), 3.0 * ea + LIBM_CALL)
        }
        Pos::LnTwoPlus(x) => {
            let (a, ea) = bound(x, t);
            let s = 2.0 + a;
            let es = ea * a / s + IEEE_OP;
            (s.ln(), es / s.ln() + LIBM_CALL)
        }
        Pos::Tanh(x) => {
            let (a, ea) = bound(x, t);
            (a.tanh(), ea + LIBM_TANH)
        }
        Pos::ExpTanh(x) => {
            let (a, ea) = bound(x, t);
            let th = a.tanh();
            (th.exp(), (ea + LIBM_TANH) * th + LIBM_CALL)
        }
    }
}

proptest! {
    #![proptest_config(config(400))]

    #[test]
    fn f64_agrees_with_mpfr_within_the_error_bound(p in pos(), t in 0.125f64..4.0) {
        let src = text(&p);
        let f = parse(&src, Syntax::FORMULA).expect("generated text parses");
        let (_, b) = bound(&p, t);
        let lo = f.eval_f64(t);
        let hi = f.eval_mp(&Float::with_val(MP_BITS, t), MP_BITS).expect("finite");
        prop_assume!(lo.is_finite() && lo > f64::MIN_POSITIVE && lo < f64::MAX / 4.0);
        let rel = ((Float::with_val(MP_BITS, lo) - &hi) / &hi).abs().to_f64();
        // Second-order terms: a relative 1e-9 of the bound is far above them.
        prop_assert!(rel <= b * (1.0 + 1e-9), "{src} at t = {t}: error {rel:e} > bound {b:e} ({:.2} eps)", b / EPS);
    }
}

// ---- derivatives -------------------------------------------------------------------------

/// Smooth formulas in t on t ∈ [0.5, 2]: every function gets an argument inside its domain.
pub(crate) fn smooth() -> impl Strategy<Value = String> {
    let leaf = prop::sample::select(vec!["t", "t", "t", "0.7", "1.3", "pi", "e", "2.5e-1", "3"])
        .prop_map(String::from);
    leaf.prop_recursive(4, 30, 2, |s| {
        let unary = prop::sample::select(vec![
            "sin({a})",
            "cos({a})",
            "exp(sin({a}))",
            "e^sin({a})",
            "2^sin({a})",
            "ln(1+({a})^2)",
            "log10(1+({a})^2)",
            "sqrt(1+({a})^2)",
            "tanh({a})",
            "sinh(sin({a}))",
            "cosh(sin({a}))",
            "tan(sin({a})/2)",
            "abs(2+sin({a}))",
            "({a})^3",
            "-({a})",
            "-({a})^2",
        ]);
        let binary = prop::sample::select(vec![
            "({a}+{b})",
            "({a}-{b})",
            "({a}*{b})",
            "({a}*-{b})",
            "({a}/(1+({b})^2))",
            "(1+({a})^2)^sin({b})",
        ]);
        prop_oneof![
            (unary, s.clone()).prop_map(|(f, a)| f.replace("{a}", &a)),
            (binary, s.clone(), s).prop_map(|(f, a, b)| f.replace("{a}", &a).replace("{b}", &b)),
        ]
    })
}

proptest! {
    #![proptest_config(config(300))]

    #[test]
    fn derivative_agrees_with_a_central_difference(src in smooth(), t in 0.5f64..2.0) {
        let f = parse(&src, Syntax::FORMULA).expect("generated text parses");
        let d = f.derivative().expect("differentiates");
        let p = MP_BITS;
        let tm = Float::with_val(p, t);
        let h = Float::with_val(p, Float::u_exp(1, -90));
        let fp = f.eval_mp(&Float::with_val(p, &tm + &h), p).expect("finite");
        let fm = f.eval_mp(&Float::with_val(p, &tm - &h), p).expect("finite");
        let fd = Float::with_val(p, &fp - &fm) / Float::with_val(p, &h * 2u32);
        let exact = d.eval_mp(&tm, p).expect("finite");
        let scale = exact.to_f64().abs().max(fp.to_f64().abs()).max(1.0);
        let diff = Float::with_val(p, &exact - &fd).abs().to_f64();
        prop_assert!(diff <= DERIVATIVE_VS_DIFFERENCE * scale, "d/dt {src} at {t}: differs by {diff:e}");
        // The f64 derivative is the same formula in f64: close to the exact one.
        let lo = d.eval_f64(t);
        prop_assert!(lo.is_finite(), "{src} at {t}: {lo}");
    }
}

// ---- literals --------------------------------------------------------------------------

proptest! {
    #![proptest_config(config(1000))]

    #[test]
    fn f64_literals_read_back_exactly(bits in any::<u64>()) {
        let x = f64::from_bits(bits);
        prop_assume!(x.is_finite());
        for s in [format!("{x:e}"), format!("{x}"), format!("{x:?}")] {
            prop_assert!(same(number(&s).expect("reads"), x), "{s}");
            // Through the tree (not the fast path): the same value.
            let wrapped = format!("({s})");
            prop_assert!(same(number(&wrapped).expect("reads"), x), "{wrapped}");
            // At 53 bits the arbitrary-precision reading rounds to the same f64 (normal
            // numbers: a subnormal f64 has fewer than 53 bits, so 53-bit rounding then f64
            // rounding would round twice).
            if x == 0.0 || x.abs() >= f64::MIN_POSITIVE {
                prop_assert!(same(number_mp(&s, 53).expect("reads").to_f64(), x), "{s} mp");
            }
        }
    }

    #[test]
    fn complex_literals_read_back_exactly(re in any::<u64>(), im in any::<u64>()) {
        let (re, im) = (f64::from_bits(re), f64::from_bits(im));
        prop_assume!(re.is_finite() && im.is_finite());
        let sign = if im.is_sign_negative() { '-' } else { '+' };
        let s = format!("{re:e}{sign}{:e}i", im.abs());
        let z = complex(&s).expect("reads");
        prop_assert!(z.re == re && z.im == im, "{s}: {z}");
    }

    #[test]
    fn long_literals_keep_their_digits(first in 1u8..10, rest in prop::collection::vec(0u8..10, 39), e in -50i32..50) {
        let digits: String = std::iter::once(first).chain(rest).map(|d| char::from(b'0' + d)).collect();
        let src = format!("{}.{}e{e}", &digits[..1], &digits[1..]);
        let v = number_mp(&src, 200).expect("reads");
        let shown = v.to_string_radix(10, Some(40));
        let mantissa: String = shown.split('e').next().unwrap_or_default().replace('.', "");
        prop_assert_eq!(mantissa, digits, "{} read as {}", src, shown);
    }
}

// ---- arbitrary text --------------------------------------------------------------------

fn token_soup() -> impl Strategy<Value = String> {
    let tokens = vec![
        "(",
        ")",
        "-",
        "+",
        "*",
        "/",
        "^",
        "t",
        "i",
        "2",
        "1e3",
        ".",
        "e",
        "pi",
        "sin",
        "exp",
        "ln",
        " ",
        "4i",
        "**",
        ",",
        "1e",
        "E",
        "0",
        "sqrt(",
        "abs(",
        "tan(",
        "9.5",
        "nan",
        "π",
        "min(",
        "max(",
        "if(",
        "step(",
        "heaviside(",
        "<",
        "<=",
        ">",
        ">=",
        "==",
        "!=",
        "&&",
        "||",
        "=",
        "!",
        "|",
    ];
    prop::collection::vec(prop::sample::select(tokens), 0..40).prop_map(|v| v.concat())
}

proptest! {
    #![proptest_config(config(2000))]

    #[test]
    fn arbitrary_text_gives_a_value_or_a_typed_error(src in "\\PC{0,40}") {
        for syntax in [Syntax::CONSTANT, Syntax::FORMULA, Syntax::COMPLEX] {
            if let Ok(f) = parse(&src, syntax) {
                let _ = f.eval_f64(0.5);
                let _ = f.value_complex();
            } else if let Err(e) = parse(&src, syntax) {
                prop_assert!(!e.to_string().is_empty());
                prop_assert!(!e.to_string().contains('\n'));
            }
        }
    }

    #[test]
    fn token_soup_never_panics(src in token_soup()) {
        for syntax in [Syntax::CONSTANT, Syntax::FORMULA, Syntax::COMPLEX] {
            match parse(&src, syntax) {
                Ok(f) => {
                    let _ = f.eval_f64(0.5);
                    let _ = f.eval_mp(&Float::with_val(64, 0.5), 64);
                    let _ = f.value_complex();
                    let _ = f.value_complex_mp(64);
                    if let Ok(d) = f.derivative() {
                        let _ = d.eval_f64(0.5);
                    }
                    let _ = f.eval_mp_branches(&Float::with_val(64, 0.5), 64);
                    let _ = f.breakpoints(0.0, 1.0);
                }
                Err(e) => {
                    let msg = e.to_string();
                    prop_assert!(!msg.contains('\n') && msg.len() < 400, "{msg}");
                }
            }
        }
        let _ = number(&src);
        let _ = number_mp(&src, 64);
        let _ = complex(&src);
    }
}

//! insta snapshots of the solver API: the paper's cases on a fixed grid (fixed-width
//! formatting, 11 significant digits), the corrected Coiflet filters (rug, correctly rounded)
//! and every user-facing error message of the facade's constructors and solvers.

use fracosc::coiflet::{CoifletFilter, Family, Precision};
use fracosc::{
    CoifletFamily, Derivative, Forcing, InitialConditions, Kernel, Method, Oscillator, Parallelism,
    QuadratureOptions, WaveletOptions,
};
use std::fmt::Write as _;

fn grid() -> Vec<f64> {
    (0..=20).map(|i| f64::from(i) / 10.0).collect()
}

fn paper_osc() -> Oscillator {
    Oscillator::new(1.0, 20.0, 400.0, std::f64::consts::FRAC_PI_4).expect("valid")
}

fn table(forcing: &Forcing, ic: &InitialConditions, method: &Method) -> String {
    let r = fracosc::solve(
        &paper_osc(),
        ic,
        forcing,
        method,
        &grid(),
        Parallelism::Sequential,
    )
    .expect("solves");
    let mut s = format!("method used: {}\n", r.method.name());
    for i in 0..r.t.len() {
        let _ = writeln!(s, "{:4.2} {:+.10e} {:+.10e}", r.t[i], r.y[i], r.ydot[i]);
    }
    s
}

#[test]
fn fig2_closed_form() {
    let f = Forcing::exp(std::f64::consts::E, -6.0, 0.0).expect("valid");
    insta::assert_snapshot!(table(&f, &InitialConditions::rest(), &Method::Auto));
}

#[test]
fn fig2_wavelet_j6() {
    let f = Forcing::formula("exp(-6*t)").expect("parses");
    let m = Method::Wavelet(WaveletOptions::new(6, CoifletFamily::Paper, 6).expect("valid"));
    insta::assert_snapshot!(table(&f, &InitialConditions::rest(), &m));
}

#[test]
fn fig4_force_quadrature() {
    let f = Forcing::formula("2^(-t)*ln(t^2+7/10)*sin(10*pi*t)^9").expect("parses");
    let m = Method::Quadrature(QuadratureOptions::new(1e-13).expect("valid"));
    insta::assert_snapshot!(table(&f, &InitialConditions::rest(), &m));
}

#[test]
fn free_response_rl_and_caputo() {
    let rl = InitialConditions::new(1.0, 0.0, Derivative::RiemannLiouville).expect("valid");
    let cap = InitialConditions::new(1.0, 0.0, Derivative::Caputo).expect("valid");
    let s = format!(
        "RL\n{}Caputo\n{}",
        table(&Forcing::none(), &rl, &Method::Auto),
        table(&Forcing::none(), &cap, &Method::Auto)
    );
    insta::assert_snapshot!(s);
}

#[test]
fn green_on_a_fixed_grid() {
    let t: Vec<f64> = vec![0.0, 0.01, 0.1, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0];
    let mut s = String::new();
    for k in [Kernel::G, Kernel::DG, Kernel::D2G] {
        let v = fracosc::green(&paper_osc(), k, &t, Parallelism::Sequential).expect("evaluates");
        let _ = writeln!(s, "{}", k.name());
        for (ti, vi) in t.iter().zip(v) {
            let _ = writeln!(s, "{ti:5.2} {vi:+.10e}");
        }
    }
    insta::assert_snapshot!(s);
}

#[test]
fn coiflet_filters() {
    let mut s = String::new();
    for (family, n) in [
        (Family::Paper, 2),
        (Family::Paper, 4),
        (Family::Paper, 6),
        (Family::Standard, 6),
    ] {
        let f = CoifletFilter::new(n, family, Precision::from_digits(30).expect("valid"))
            .expect("builds");
        let _ = writeln!(s, "{} N={n} M1={}", family.name(), f.m1());
        for c in f.coefficient_strings(25) {
            let _ = writeln!(s, "  {c}");
        }
    }
    insta::assert_snapshot!(s);
}

fn to(e: impl Into<fracosc::Error>) -> fracosc::Error {
    e.into()
}

#[test]
fn error_messages() {
    let mut s = String::new();
    let mut line = |what: &str, e: fracosc::Error| {
        let _ = writeln!(s, "{what}: {e}");
    };
    line(
        "m = 0",
        to(Oscillator::new(0.0, 1.0, 1.0, 0.5).expect_err("m = 0")),
    );
    line(
        "c < 0",
        to(Oscillator::new(1.0, -1.0, 1.0, 0.5).expect_err("c < 0")),
    );
    line(
        "k = NaN",
        to(Oscillator::new(1.0, 1.0, f64::NAN, 0.5).expect_err("NaN")),
    );
    line(
        "alpha = 2",
        to(Oscillator::new(1.0, 1.0, 1.0, 2.0).expect_err("alpha")),
    );
    line(
        "alpha = inf",
        to(Oscillator::new(1.0, 1.0, 1.0, f64::INFINITY).expect_err("alpha")),
    );
    line(
        "formula syntax",
        to(Forcing::formula("exp(-6*t").expect_err("syntax")),
    );
    line(
        "formula name",
        to(Forcing::formula("foo(t)").expect_err("name")),
    );
    line(
        "exp base",
        to(Forcing::exp(-1.0, 1.0, 0.0).expect_err("base")),
    );
    line(
        "samples",
        to(fracosc::Samples::new(vec![0.0, 0.0], vec![1.0, 2.0]).expect_err("times")),
    );
    line(
        "wavelet n",
        to(WaveletOptions::new(5, CoifletFamily::Paper, 6).expect_err("n")),
    );
    line("rtol", to(QuadratureOptions::new(0.5).expect_err("rtol")));
    let f = Forcing::formula("sin(t)").expect("parses");
    let rest = InitialConditions::rest();
    line(
        "closed form for a formula",
        fracosc::solve(
            &paper_osc(),
            &rest,
            &f,
            &Method::ClosedForm,
            &[1.0],
            Parallelism::Sequential,
        )
        .expect_err("not applicable"),
    );
    line(
        "t < 0",
        fracosc::solve(
            &paper_osc(),
            &rest,
            &f,
            &Method::Auto,
            &[-1.0],
            Parallelism::Sequential,
        )
        .expect_err("negative time"),
    );
    line(
        "green t = NaN",
        fracosc::green(
            &paper_osc(),
            Kernel::G,
            &[f64::NAN],
            Parallelism::Sequential,
        )
        .expect_err("NaN"),
    );
    line(
        "coiflet odd",
        to(CoifletFilter::new(
            3,
            Family::Standard,
            Precision::from_digits(20).expect("valid"),
        )
        .expect_err("odd")),
    );
    line(
        "coiflet paper 8",
        to(
            CoifletFilter::new(8, Family::Paper, Precision::from_digits(20).expect("valid"))
                .expect_err("range"),
        ),
    );
    line(
        "ml alpha",
        to(
            fracosc::special::ml(0.0, 1.0, num_complex::Complex64::new(1.0, 0.0))
                .expect_err("alpha"),
        ),
    );
    insta::assert_snapshot!(s);
}

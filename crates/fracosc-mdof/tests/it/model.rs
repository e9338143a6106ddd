//! Bad model files are refused with a typed error naming the matrix and entry.

use fracosc_mdof::{Error, Model};

fn read(text: &str) -> Result<Model, Error> {
    Model::from_json(text, &|f| Err(format!("cannot read {f}")))
}

const GOOD_C: &str = r#""C": [[0.1, 0], [0, 0]], "K": [[2, -1], [-1, 1]]"#;

#[test]
fn a_good_model_is_read_with_its_defaults() {
    let m = read(&format!(
        r#"{{"alpha": "pi/6", "M": [[1, 0], [0, 1]], {GOOD_C}}}"#
    ))
    .expect("valid");
    assert_eq!(m.system().alpha(), std::f64::consts::PI / 6.0);
    assert_eq!(m.y0(), &[0.0, 0.0]);
    assert_eq!(
        m.derivative(),
        fracosc_response::Derivative::RiemannLiouville
    );
}

#[test]
fn a_non_square_matrix_names_the_row() {
    let e = read(r#"{"alpha": 0.5, "M": [[1, 0], [0]], "C": [[0,0],[0,0]], "K": [[1,0],[0,1]]}"#)
        .expect_err("refused");
    assert!(
        matches!(
            e,
            Error::NotSquare {
                matrix: "M",
                row: 2,
                len: 1,
                ..
            }
        ),
        "{e}"
    );
}

#[test]
fn sizes_must_match_m() {
    let e = read(r#"{"alpha": 0.5, "M": [[1, 0], [0, 1]], "C": [[0]], "K": [[1,0],[0,1]]}"#)
        .expect_err("refused");
    assert!(
        matches!(
            e,
            Error::Size {
                what: "C",
                expected: 2,
                got: 1
            }
        ),
        "{e}"
    );
    let e = read(&format!(
        r#"{{"alpha": 0.5, "M": [[1, 0], [0, 1]], {GOOD_C}, "y0": [1]}}"#
    ))
    .expect_err("refused");
    assert!(matches!(e, Error::Size { what: "y0", .. }), "{e}");
}

#[test]
fn an_asymmetric_entry_is_named() {
    let e = read(
        r#"{"alpha": 0.5, "M": [[1, 0], [0, 1]], "C": [[0,0],[0,0]], "K": [[2,-1],[-1.001,1]]}"#,
    )
    .expect_err("refused");
    assert!(
        matches!(
            e,
            Error::NotSymmetric {
                matrix: "K",
                row: 1,
                col: 2,
                ..
            }
        ),
        "{e}"
    );
    assert!(
        e.to_string().contains("[1][2] = -1 but [2][1] = -1.001"),
        "{e}"
    );
    // within the tolerance: accepted and symmetrised
    read(r#"{"alpha": 0.5, "M": [[1, 0], [0, 1]], "C": [[0,0],[0,0]], "K": [[2,-1],[-1.0000000000000004,1]]}"#)
        .expect("within rounding");
}

#[test]
fn m_must_be_positive_definite_and_c_k_semidefinite() {
    let e =
        read(r#"{"alpha": 0.5, "M": [[1, 2], [2, 1]], "C": [[0,0],[0,0]], "K": [[1,0],[0,1]]}"#)
            .expect_err("refused");
    assert!(matches!(e, Error::NotPositiveDefinite), "{e}");
    let e =
        read(r#"{"alpha": 0.5, "M": [[1, 0], [0, 1]], "C": [[1,0],[0,-1]], "K": [[1,0],[0,1]]}"#)
            .expect_err("refused");
    assert!(
        matches!(e, Error::NotSemidefinite { matrix: "C", .. }),
        "{e}"
    );
    let e =
        read(r#"{"alpha": 0.5, "M": [[1, 0], [0, 1]], "C": [[0,0],[0,0]], "K": [[1,2],[2,1]]}"#)
            .expect_err("refused");
    assert!(
        matches!(e, Error::NotSemidefinite { matrix: "K", .. }),
        "{e}"
    );
}

#[test]
fn non_finite_entries_are_named() {
    let e = read(
        r#"{"alpha": 0.5, "M": [[1, 0], [0, "1e999"]], "C": [[0,0],[0,0]], "K": [[1,0],[0,1]]}"#,
    )
    .expect_err("refused");
    assert!(matches!(e, Error::Syntax(_)), "{e}");
    assert!(e.to_string().contains("M[2][2]"), "{e}");
    let e = fracosc_mdof::System::new(0.5, &[vec![1.0]], &[vec![f64::NAN]], &[vec![1.0]])
        .expect_err("refused");
    assert!(
        matches!(&e, Error::NonFinite { what: "C", index, .. } if index == "[1][1]"),
        "{e}"
    );
    let e =
        read(r#"{"alpha": 0.5, "M": [[1, 0], [0, NaN]], "C": [[0,0],[0,0]], "K": [[1,0],[0,1]]}"#)
            .expect_err("refused");
    assert!(matches!(e, Error::Syntax(_)), "{e}");
    let e = read(
        r#"{"alpha": 0.5, "M": [[1, 0], [0, "nan"]], "C": [[0,0],[0,0]], "K": [[1,0],[0,1]]}"#,
    )
    .expect_err("refused");
    assert!(e.to_string().contains("M[2][2]"), "{e}");
}

#[test]
fn alpha_and_forces_are_checked() {
    for a in ["0", "2", "-1", "\"1e999\""] {
        let e = read(&format!(
            r#"{{"alpha": {a}, "M": [[1, 0], [0, 1]], {GOOD_C}}}"#
        ))
        .expect_err("refused");
        assert!(matches!(e, Error::Alpha(_) | Error::Syntax(_)), "{a}: {e}");
    }
    let e = read(&format!(
        r#"{{"alpha": 0.5, "M": [[1, 0], [0, 1]], {GOOD_C}, "force": [null]}}"#
    ))
    .expect_err("refused");
    assert!(
        matches!(
            e,
            Error::Size {
                what: "force",
                expected: 2,
                got: 1
            }
        ),
        "{e}"
    );
    let e = read(&format!(
        r#"{{"alpha": 0.5, "M": [[1, 0], [0, 1]], {GOOD_C}, "force": [null, {{"exp": [-2, 1, 0]}}]}}"#
    ))
    .expect_err("refused");
    assert!(matches!(e, Error::Force { dof: 2, .. }), "{e}");
    let e = read(&format!(
        r#"{{"alpha": 0.5, "M": [[1, 0], [0, 1]], {GOOD_C}, "force": [{{"wave": 1}}, null]}}"#
    ))
    .expect_err("refused");
    assert!(matches!(e, Error::Force { dof: 1, .. }), "{e}");
    let e = read(&format!(
        r#"{{"alpha": 0.5, "M": [[1, 0], [0, 1]], {GOOD_C}, "force": [{{"csv": "f.csv"}}, null]}}"#
    ))
    .expect_err("refused");
    assert!(e.to_string().contains("cannot read f.csv"), "{e}");
    let e = read(&format!(
        r#"{{"alpha": 0.5, "M": [[1, 0], [0, 1]], {GOOD_C}, "mass": 1}}"#
    ))
    .expect_err("refused");
    assert!(matches!(e, Error::Syntax(_)), "{e}");
}

#[test]
fn json_numbers_are_read_correctly_rounded() {
    // 17 significant digits: without correctly rounded parsing some land 1 ulp off
    let mut state = 0x0123_4567_89AB_CDEFu64;
    for _ in 0..200 {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        let k = 1.0 + (state >> 11) as f64 / (1u64 << 53) as f64;
        let text = format!(r#"{{"alpha": 0.5, "M": [[1]], "C": [[0.25]], "K": [[{k:.16e}]]}}"#);
        let m = read(&text).expect("valid");
        assert_eq!(m.system().k()[(0, 0)].to_bits(), k.to_bits(), "{text}");
    }
}

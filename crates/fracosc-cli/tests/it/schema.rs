//! One schema per command: the same JSON keys, in the same order, at the default digits, at
//! fewer and at more than 15 (`response`, `green`, `ml`), the same CSV columns, and the value
//! types docs/cli.md states (response: numbers up to 15 digits, decimal strings above).

use crate::support::ok;
use serde_json::Value;

/// The JSON type of a value, and of every item of an array (`"number[]"`, `"string[]"`,
/// `"{re:string,im:string}[]"`).
fn kind(v: &Value) -> String {
    match v {
        Value::Null => "null".into(),
        Value::Bool(_) => "bool".into(),
        Value::Number(_) => "number".into(),
        Value::String(_) => "string".into(),
        Value::Object(m) => format!(
            "{{{}}}",
            m.iter()
                .map(|(k, v)| format!("{k}:{}", kind(v)))
                .collect::<Vec<_>>()
                .join(",")
        ),
        Value::Array(a) => {
            let kinds: std::collections::BTreeSet<String> = a.iter().map(kind).collect();
            assert!(kinds.len() <= 1, "an array mixes types: {kinds:?}");
            format!("{}[]", kinds.into_iter().next().unwrap_or_default())
        }
    }
}

/// `(key, type)` of every top-level key, in order.
fn schema(args: &[&str], digits: &str) -> (Vec<(String, String)>, String) {
    let mut a = args.to_vec();
    a.extend(["--digits", digits, "--format", "json"]);
    let text = ok(&a);
    let v: Value = serde_json::from_str(&text).expect("valid JSON");
    let keys = v
        .as_object()
        .expect("an object")
        .iter()
        .map(|(k, v)| (k.clone(), kind(v)))
        .collect();
    let mut c = args.to_vec();
    c.extend(["--digits", digits]);
    let csv = ok(&c);
    (keys, csv.lines().next().unwrap_or_default().to_string())
}

fn same_at_every_digits(args: &[&str]) -> Vec<(String, String)> {
    let (base, head) = schema(args, "15");
    for d in ["4", "30"] {
        let (other, h) = schema(args, d);
        assert_eq!(
            base, other,
            "fracosc {args:?}: JSON keys/types at --digits {d}"
        );
        assert_eq!(head, h, "fracosc {args:?}: CSV columns at --digits {d}");
    }
    base
}

/// `(key, JSON type)` of every top-level key, in order.
type Keys = Vec<(String, String)>;

/// The same keys, in the same order, at 4, 15 and 30 digits; the types at 4 and 15 digits
/// (and those at 30, returned).
fn same_keys_at_every_digits(args: &[&str]) -> (Keys, Keys) {
    let (base, head) = schema(args, "15");
    let (four, h4) = schema(args, "4");
    assert_eq!(
        base, four,
        "fracosc {args:?}: JSON keys/types at --digits 4"
    );
    assert_eq!(head, h4, "fracosc {args:?}: CSV columns at --digits 4");
    let (thirty, h30) = schema(args, "30");
    let names = |v: &[(String, String)]| v.iter().map(|(k, _)| k.clone()).collect::<Vec<_>>();
    assert_eq!(
        names(&base),
        names(&thirty),
        "fracosc {args:?}: JSON keys at --digits 30"
    );
    assert_eq!(head, h30, "fracosc {args:?}: CSV columns at --digits 30");
    (base, thirty)
}

#[test]
fn response_has_one_layout_and_strings_above_15_digits() {
    let osc = ["--m", "1", "--c", "20", "--k", "400", "--alpha", "pi/4"];
    for extra in [
        &["--y0", "1", "--t", "0,0.5,1"][..],
        &["--force-exp", "e,-6,0", "--t", "0.5,1"][..],
        &[
            "--force-harmonic",
            "sin,3",
            "--impulse",
            "2,0.25",
            "--t",
            "0.5,1",
        ][..],
    ] {
        let mut a = vec!["response"];
        a.extend(osc);
        a.extend(extra);
        let (s, mp) = same_keys_at_every_digits(&a);
        let get = |v: &[(String, String)], k: &str| {
            v.iter()
                .find(|(n, _)| n == k)
                .map(|(_, t)| t.clone())
                .unwrap_or_default()
        };
        for key in ["y", "ydot", "y_error", "ydot_error", "t"] {
            assert_eq!(get(&s, key), "number[]", "{key} in {s:?}");
        }
        // above 15 digits the values are decimal strings (kept whole by any JSON parser),
        // the error bounds and times numbers
        for key in ["y", "ydot"] {
            assert_eq!(get(&mp, key), "string[]", "{key} in {mp:?}");
        }
        for key in ["y_error", "ydot_error", "t"] {
            assert_eq!(get(&mp, key), "number[]", "{key} in {mp:?}");
        }
        assert_eq!(get(&s, "digits"), "number");
        assert_eq!(get(&mp, "m"), "number");
    }
}

#[test]
fn green_and_ml_have_one_schema_with_json_strings() {
    let g = same_at_every_digits(&[
        "green", "--m", "1", "--c", "20", "--k", "400", "--alpha", "pi/4", "--t", "0,0.5,1",
    ]);
    assert!(
        g.contains(&("values".to_string(), "string[]".to_string())),
        "{g:?}"
    );
    let m = same_at_every_digits(&["ml", "--alpha", "0.5", "--beta", "1", "--z", "1,-1+2i"]);
    assert!(
        m.contains(&("values".to_string(), "{re:string,im:string}[]".to_string())),
        "{m:?}"
    );
}

#[test]
fn response_echoes_its_inputs_and_force_as_given() {
    // formula forces are f64 only; above 15 digits a closed-form force
    for (digits, flag, value) in [
        ("15", "--force", "sin(2*t)"),
        ("30", "--force-harmonic", "sin,2"),
    ] {
        let text = ok(&[
            "response", "--m", "1", "--c", "2e1", "--k", "400", "--alpha", "pi/4", "--y0", "1/3",
            flag, value, "--t", "0.5", "--digits", digits, "--format", "json",
        ]);
        let v: Value = serde_json::from_str(&text).expect("valid JSON");
        assert_eq!(v["given"]["alpha"], "pi/4", "{text}");
        assert_eq!(v["given"]["c"], "2e1");
        assert_eq!(v["given"]["y0"], "1/3");
        assert_eq!(v["given"]["y1"], "0");
        assert_eq!(v["force"]["flag"], flag);
        assert_eq!(v["force"]["value"], value);
        // the numbers read from them stay beside
        let alpha = v["alpha"].as_f64().expect("number");
        assert!((alpha - std::f64::consts::FRAC_PI_4).abs() < 1e-16);
    }
}

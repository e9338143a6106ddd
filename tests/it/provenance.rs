//! The vendored reference files are the ones computed outside this project: when the
//! original folder (`../shared/reference` beside the repository) is present, they must be
//! byte-identical to it.

use std::path::PathBuf;

const FILES: [&str; 7] = [
    "README.md",
    "coiflet_filters.json",
    "coiflet_tables.json",
    "green.json",
    "mittag_leffler.json",
    "mittag_leffler_family.json",
    "response.json",
];

#[test]
fn vendored_references_parse() {
    for f in FILES.iter().filter(|f| f.ends_with(".json")) {
        let v = fracosc_tests::load(f).unwrap_or_else(|e| panic!("{e}"));
        assert!(v.is_object() || v.is_array(), "{f} holds no data");
    }
}

#[test]
fn vendored_references_match_the_originals_when_present() {
    let original = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../shared/reference");
    if !original.is_dir() {
        return; // Only the vendored copy is available; nothing to compare against.
    }
    for f in FILES {
        let a = std::fs::read(fracosc_tests::reference_dir().join(f)).expect("vendored file");
        let b = std::fs::read(original.join(f)).expect("original file");
        assert!(
            a == b,
            "tests/reference/{f} differs from ../shared/reference/{f}"
        );
    }
}

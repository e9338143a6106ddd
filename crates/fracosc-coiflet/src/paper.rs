//! Table 1 of Hong, Kim and Wang (2006) exactly as printed, and the header's shifts.

/// The coefficients of Table 1 of Hong, Kim and Wang (2006) as printed (16 significant digits,
/// printed order `k = 0..3N−1`), for `n` = 2, 4 or 6; `None` for any other `n`.
///
/// These are the published numbers, misprint included (`N = 4`, `a_1`), and serve as the
/// starting guess that identifies the paper's roots; [`crate::CoifletFilter::new`] refines
/// them by Newton's method.
///
/// # Examples
/// ```
/// let t = fracosc_coiflet::paper_table1_printed(4).expect("printed");
/// assert_eq!(t.len(), 12);
/// assert_eq!(t[1], "-1.816639282073453e-002");
/// assert!(fracosc_coiflet::paper_table1_printed(8).is_none());
/// ```
///
/// # References
/// Hong, Kim & Wang (2006), Table 1.
pub fn paper_table1_printed(n: u32) -> Option<&'static [&'static str]> {
    match n {
        2 => Some(&N2),
        4 => Some(&N4),
        6 => Some(&N6),
        _ => None,
    }
}

/// The shift `M1` printed in the header of Table 1 for `n` = 2, 4, 6 (4, 4, 7); `None` otherwise.
///
/// For the printed order of the coefficients the shift is 4, 7, 7: the header's 4 for `N = 4`
/// belongs to the reversed column.
///
/// # Examples
/// ```
/// assert_eq!(fracosc_coiflet::paper_table1_header_m1(4), Some(4));
/// ```
///
/// # References
/// Hong, Kim & Wang (2006), Table 1 header.
pub fn paper_table1_header_m1(n: u32) -> Option<u32> {
    match n {
        2 | 4 => Some(4),
        6 => Some(7),
        _ => None,
    }
}

const N2: [&str; 6] = [
    "5.456145913796356e-002",
    "-1.795614591379636e-001",
    "-1.091229182759271e-001",
    "8.591229182759271e-001",
    "1.054561459137964e+000",
    "3.204385408620364e-001",
];

const N4: [&str; 12] = [
    "1.689380907695821e-003",
    "-1.816639282073453e-002",
    "3.507862062605389e-002",
    "7.074394036809258e-002",
    "-2.197082915811749e-001",
    "-1.013118304071172e-001",
    "8.067593419102440e-001",
    "1.061135780078056e+000",
    "3.968448038803485e-001",
    "-1.047986487449172e-002",
    "-2.066385574316280e-002",
    "-1.921632058008399e-003",
];

const N6: [&str; 18] = [
    "-2.392638657280051e-003",
    "-4.932601854180402e-003",
    "2.714039971139949e-002",
    "3.064755594619984e-002",
    "-1.393102370707997e-001",
    "-8.060653071779983e-002",
    "6.459945432939942e-001",
    "1.116266213257999e+000",
    "5.381890557079980e-001",
    "-9.961543386239989e-002",
    "-7.992313943479994e-002",
    "5.149146293240031e-002",
    "1.238869565706006e-002",
    "-1.583178039255944e-002",
    "-2.717178600539990e-003",
    "2.886948664020020e-003",
    "6.304993947079994e-004",
    "-3.058339735960013e-004",
];

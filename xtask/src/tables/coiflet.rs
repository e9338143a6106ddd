//! Tables rendered from `fracosc-coiflet`: `docs/tables/table1.md`, the paper's printed
//! Table 1 beside the corrected roots, and the standard Coiflet family.

use std::fmt::Write as _;
use std::path::PathBuf;

use fracosc::coiflet::{
    CoifletFilter, Family, Precision, check_filter, paper_table1_header_m1, paper_table1_printed,
};
use rug::Float;

use super::GeneratedFile;

/// Digits the filters are computed to, and digits printed.
const WORK_DIGITS: u32 = 50;
const PRINT_DIGITS: usize = 40;
/// Standard-family orders listed.
const STANDARD_MAX_N: u32 = 16;

/// Splits a decimal in scientific notation into (negative, significant digits, exponent of the
/// first digit).
fn split_decimal(s: &str) -> Option<(bool, String, i32)> {
    let s = s.trim();
    let (neg, body) = match s.strip_prefix('-') {
        Some(rest) => (true, rest),
        None => (false, s),
    };
    let (mant, exp) = match body.find(['e', 'E']) {
        Some(i) => (&body[..i], body[i + 1..].parse::<i32>().ok()?),
        None => (body, 0),
    };
    let (int, frac) = mant.split_once('.').unwrap_or((mant, ""));
    let digits: String = format!("{int}{frac}");
    let lead = digits.find(|c: char| c != '0')?;
    let exp10 = exp + int.len() as i32 - 1 - lead as i32;
    Some((neg, digits[lead..].to_string(), exp10))
}

/// The 1-based position of the first significant digit of `printed` that differs from the
/// correct value rounded to the same number of digits; `None` if all agree.
fn first_wrong_digit(printed: &str, correct: &Float) -> Option<usize> {
    let (pneg, pdig, pexp) = split_decimal(printed)?;
    let n = pdig.len();
    let c = correct.to_string_radix(10, Some(n));
    let (cneg, cdig, cexp) = split_decimal(&c)?;
    if pneg != cneg || pexp != cexp {
        return Some(1);
    }
    pdig.chars()
        .zip(cdig.chars())
        .position(|(a, b)| a != b)
        .map(|p| p + 1)
}

/// `printed` with the digits from position `wrong` on in bold.
fn mark(printed: &str, wrong: Option<usize>) -> String {
    let Some(w) = wrong else {
        return format!("`{printed}`");
    };
    let mut out = String::new();
    let mut seen = 0;
    let mut open = false;
    let mut leading = true;
    let mantissa_end = printed.find(['e', 'E']).unwrap_or(printed.len());
    for (i, ch) in printed.char_indices() {
        if i == mantissa_end && open {
            out.push_str("**");
            open = false;
        }
        if i < mantissa_end && ch.is_ascii_digit() {
            if leading && ch == '0' {
                out.push(ch);
                continue;
            }
            leading = false;
            seen += 1;
            if seen == w {
                out.push_str("**");
                open = true;
            }
        }
        out.push(ch);
    }
    if open {
        out.push_str("**");
    }
    out
}

fn paper_section(out: &mut String, prec: Precision) -> Result<(), String> {
    for n in [2u32, 4, 6] {
        let f = CoifletFilter::new(n, Family::Paper, prec).map_err(|e| e.to_string())?;
        let printed = paper_table1_printed(n).ok_or("printed column")?;
        let header_m1 = paper_table1_header_m1(n).ok_or("header")?;
        let mut psum = Float::with_val(256, -2);
        let mut pm1 = Float::with_val(256, 0);
        for (k, s) in printed.iter().enumerate() {
            let v = Float::with_val(256, Float::parse(s).map_err(|e| e.to_string())?);
            pm1 += Float::with_val(256, &v * k as u32);
            psum += v;
        }
        pm1 /= 2u32;
        let checks = check_filter(&f);
        writeln!(out, "\n### N = {n} ({} taps)\n", 3 * n).map_err(|e| e.to_string())?;
        writeln!(
            out,
            "Header of Table 1: M1 = {header_m1}. Shift of the printed order, ½ Σ k a_k: printed \
             column {:.10}, corrected root {} (reversing the column gives {}). \
             Σ a_k − 2: printed column {:.2e}, corrected root {:.1e}.\n",
            pm1.to_f64(),
            f.m1(),
            3 * n - 1 - f.m1(),
            psum.to_f64(),
            checks.sum_defect,
        )
        .map_err(|e| e.to_string())?;
        writeln!(
            out,
            "| k | printed (first wrong digit on in bold) | first wrong digit | corrected ({PRINT_DIGITS} digits) | printed − corrected |"
        )
        .map_err(|e| e.to_string())?;
        writeln!(out, "|---|---|---|---|---|").map_err(|e| e.to_string())?;
        for (k, (s, a)) in printed.iter().zip(f.coefficients()).enumerate() {
            let wrong = first_wrong_digit(s, a);
            let p = Float::with_val(256, Float::parse(s).map_err(|e| e.to_string())?);
            let err = Float::with_val(256, &p - a).to_f64();
            writeln!(
                out,
                "| {k} | {} | {} | `{}` | {err:+.2e} |",
                mark(s, wrong),
                wrong.map_or_else(|| "none (all 16 correct)".to_string(), |w| w.to_string()),
                a.to_string_radix(10, Some(PRINT_DIGITS)),
            )
            .map_err(|e| e.to_string())?;
        }
    }
    Ok(())
}

fn standard_section(out: &mut String, prec: Precision) -> Result<(), String> {
    for n in (2..=STANDARD_MAX_N).step_by(2) {
        let f = CoifletFilter::new(n, Family::Standard, prec).map_err(|e| e.to_string())?;
        writeln!(
            out,
            "\n### N = {n} (PyWavelets `coif{}` × √2, M1 = {})\n",
            n / 2,
            f.m1()
        )
        .map_err(|e| e.to_string())?;
        writeln!(out, "| k | a_k ({PRINT_DIGITS} digits) |").map_err(|e| e.to_string())?;
        writeln!(out, "|---|---|").map_err(|e| e.to_string())?;
        for (k, a) in f.coefficients().iter().enumerate() {
            writeln!(
                out,
                "| {k} | `{}` |",
                a.to_string_radix(10, Some(PRINT_DIGITS))
            )
            .map_err(|e| e.to_string())?;
        }
    }
    Ok(())
}

/// The files this crate's tables produce.
pub fn generate() -> Result<Vec<GeneratedFile>, String> {
    let prec = Precision::from_digits(WORK_DIGITS).map_err(|e| e.to_string())?;
    let mut out = String::new();
    out.push_str(
        "<!-- generated by `cargo xtask tables` from fracosc-coiflet, do not edit -->\n\
         # Table 1 of Hong, Kim & Wang (2006), corrected, and the standard Coiflets\n\n",
    );
    writeln!(
        out,
        "Filters normalised to Σ a_k = 2, φ(x) = Σ a_k φ(2x − k), support [0, 3N − 1]. Each root \
         is solved by Newton's method at {WORK_DIGITS} digits from its defining equations \
         (`fracosc_coiflet::CoifletFilter`) and printed to {PRINT_DIGITS} significant digits. \
         The paper's roots are identified by the printed column (the starting guess) and are \
         not the standard family. A printed digit is wrong when it differs from the corrected \
         value rounded to the printed 16 digits.\n\n## The paper's Table 1, printed order"
    )
    .map_err(|e| e.to_string())?;
    paper_section(&mut out, prec)?;
    out.push_str(
        "\n## The standard family (Daubechies' Coiflets)\n\nIdentified as the root Newton's \
         method reaches from the Deslauriers–Dubuc interpolating filter of order N centred at \
         M1 = N; equal to PyWavelets `coif{N/2}` × √2 in `rec_lo` order.\n",
    );
    standard_section(&mut out, prec)?;
    Ok(vec![GeneratedFile {
        path: PathBuf::from("docs/tables/table1.md"),
        contents: out,
    }])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn committed_table1_is_current() {
        let files = generate().expect("tables generate");
        for f in files {
            let path = crate::project_root().join(&f.path);
            let current = std::fs::read_to_string(&path).unwrap_or_default();
            assert!(
                current == f.contents,
                "{} is stale: run `cargo xtask tables`",
                f.path.display()
            );
        }
    }

    #[test]
    fn first_wrong_digit_finds_the_misprint() {
        let correct = Float::with_val(200, Float::parse("-0.01816639310652516131548").expect("ok"));
        assert_eq!(
            first_wrong_digit("-1.816639282073453e-002", &correct),
            Some(8)
        );
        assert_eq!(first_wrong_digit("-1.816639310652516e-002", &correct), None);
        assert_eq!(
            mark("-1.816639282073453e-002", Some(8)),
            "-1.816639**282073453**e-002"
        );
    }
}

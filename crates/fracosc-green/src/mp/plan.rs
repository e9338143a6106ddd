//! Work estimates of the arbitrary-precision paths ([`WORK_BUDGET`]) and the grid of one
//! arbitrary-precision cut rule, planned in f64.

use super::*;

/// Work budget of one arbitrary-precision evaluation, in units of `series terms × limbs²` (a
/// limb is 64 bits; a cut-rule node counts 26 terms): about 15 s on one core of the reference
/// machine (the series at t = 50, 30 digits, for the paper's case is 2.5·10⁹). Requests estimated beyond it are
/// refused with [`Error::TooExpensive`] before the quadrature runs.
pub const WORK_BUDGET: f64 = 3e9;

/// Estimated work of the double series at `s₊t = x` and `bits` working bits: about
/// `1.5 x² + 300` terms (measured: 3.7·10³ terms at x = 25.6, 2·10⁶ at x = 1280), each a few
/// multiplications.
pub(super) fn series_work(x: f64, bits: f64) -> f64 {
    let limbs = bits / 64.0 + 1.0;
    (1.5 * x * x + 300.0) * limbs * limbs
}

/// Work of one cut-rule node at `bits` working bits, in the units of [`series_work`] (measured:
/// a node costs about 26 series terms; both grow like the square of the limb count here).
pub(super) fn cut_work_per_node(bits: f64) -> f64 {
    let limbs = bits / 64.0 + 1.0;
    26.0 * limbs * limbs
}

/// Modelled time of one series term at one limb, in seconds (see [`Diagnostics::cost`]).
pub(super) const SERIES_TERM_COST: f64 = 3.5e-8;

/// Modelled time of one cut-rule node at one limb, in seconds, without subtracted terms.
pub(super) const CUT_NODE_COST: f64 = 5.2e-7;

/// Modelled time of one subtracted small-`r` term at one cut-rule node and one limb, in
/// seconds.
pub(super) const CUT_SUB_TERM_COST: f64 = 2.1e-8;

/// Modelled fixed time of one attempt of either method (constants, zeros, set-up), in seconds.
pub(super) const ATTEMPT_COST: f64 = 1.5e-4;

/// `(bits/64 + 1)²`.
pub(super) fn limbs_sq(bits: f64) -> f64 {
    let l = bits / 64.0 + 1.0;
    l * l
}

/// Largest number of nodes of one arbitrary-precision cut rule.
pub(super) const MAX_CUT_NODES: f64 = 2e7;

/// The grid of one arbitrary-precision cut rule, planned in f64.
pub(super) struct CutPlan {
    pub(super) all_terms: Vec<(f64, f64, f64)>,
    pub(super) sub_count: usize,
    pub(super) h: f64,
    /// `ln r_lo`, the lowest node.
    pub(super) u_lo: f64,
    /// Number of nodes.
    pub(super) nf: f64,
}

pub(super) fn cut_plan(
    shape: &Shape,
    kernel: Kernel,
    tf: f64,
    dd: f64,
    strip: f64,
    h_div: f64,
) -> CutPlan {
    let d_f = kernel.exponent(shape.alpha);
    // expansion terms (f64 planning) and the subtracted set
    let all_terms = cut::expansion_terms(shape, d_f, SUBTRACT_BELOW + 2.5);
    let sub_count = all_terms
        .iter()
        .filter(|(_, a, _)| a + 1.0 < SUBTRACT_BELOW)
        .count();
    let q = {
        let first_unsub = all_terms
            .iter()
            .filter(|(_, a, _)| a + 1.0 >= SUBTRACT_BELOW)
            .map(|(_, a, _)| a + 1.0)
            .fold(SUBTRACT_BELOW + 2.5, f64::min);
        let first_sub = all_terms
            .first()
            .filter(|(_, a, _)| a + 1.0 < SUBTRACT_BELOW)
            .map_or(f64::INFINITY, |(_, a, _)| {
                a + f64::from(cut::SUB_ORDER) + 2.0
            });
        first_unsub.min(first_sub).max(0.5)
    };
    let sigma = cut::subtraction_sigma(shape);
    let y = (0.9 * strip).min(1.3);
    let h =
        2.0 * std::f64::consts::PI * y / ((dd + 1.0) * LN_10 - 4.0 * y.cos().ln() + 3.0) / h_div;
    // ln r_lo (in logarithms: r_lo underflows f64 beyond a few hundred digits)
    let u_lo =
        (-(dd + 1.0) / q * LN_10 + (1.0 / tf).min(1.0 / sigma).ln()).min((1e-6 / sigma).ln());
    let r_hi = ((dd + 1.0) * LN_10 + 40.0) / tf;
    let nf = ((r_hi.ln() - u_lo) / h).ceil() + 2.0;
    CutPlan {
        all_terms,
        sub_count,
        h,
        u_lo,
        nf,
    }
}

//! fracosc-paper's figures and errata evidence against independent references
//! (`tests/reference/`, mpmath) and against the solvers' own accurate paths.

mod allowance;
mod bagley_torvik;
mod errata;
mod figures;
mod frequency;
mod mdof;

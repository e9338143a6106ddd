//! Integration tests of fracosc-expr: hand-computed values, messages, hostile input, and
//! property tests (printing and re-parsing, f64 against arbitrary precision, derivatives
//! against finite differences).

mod allowance;
mod complex;
mod derivative;
mod hostile;
mod messages;
mod piecewise;
mod precision;
mod props;
mod table;

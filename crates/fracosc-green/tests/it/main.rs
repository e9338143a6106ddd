//! Integration tests of `fracosc-green`: the vendored references, properties at 0 and for
//! small t, the α → 1 limit, identities between kernels, the two representations against each
//! other, f64 against arbitrary precision, batch determinism and typed errors.
#![allow(clippy::unwrap_used)]

mod agreement;
mod differential;
mod errors;
mod expsum;
mod properties;
mod reference;
mod regressions;
mod tolerance;
mod wide;

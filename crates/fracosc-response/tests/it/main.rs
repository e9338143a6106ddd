//! Integration tests of `fracosc-response`: reference values, identities, errors.
#![allow(clippy::unwrap_used)]
#![allow(clippy::needless_range_loop)]

mod allowance;
mod classical;
mod differential;
mod errors;
mod green;
mod identities;
mod mp;
mod mp_diff;
mod outputs;
mod reference;
mod regressions;
mod split;
mod step_duhamel;
mod stepping;
mod wide;

//! Integration tests of `fracosc-special`: references computed outside the project, the
//! crate's own high-precision table, identities and error handling.
#![allow(clippy::unwrap_used)]

mod allowance;
mod common;
mod differential;
mod extensive;
mod identities;
mod reference;
mod regressions;
mod special_fns;
mod table;

//! Integration tests of `fracosc-coiflet`: reference values, identities, errors, quadrature.

mod common;
mod errors;
mod identities;
mod quadrature;
mod reference;

//! Integration tests of fracosc-frequency: f64 against the arbitrary-precision path over the
//! whole accepted range, both against mpmath (tests/data/frequency.json), the classical
//! α = 1 results, Parseval, and every error variant.

mod differential;
mod errors;
mod from_rest_mp;
mod random;
mod random_mp;
mod reference;
mod resonance;
mod tolerance;

//! Cross-crate integration tests of fracosc against the reference values.

mod green;
mod green_k0;
mod provenance;
mod response;
mod snapshots;
mod tolerance;

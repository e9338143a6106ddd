//! Tests of fracosc-mdof's public API: the model checks, the modes, both solution routes
//! against each other, against the single-oscillator solver and against mpmath.

// index loops over matrix entries read as the formulas they implement
#![allow(clippy::needless_range_loop)]

mod agreement;
mod allowance;
mod frf;
mod model;
mod modes;
mod mp;
mod random;
mod reference;
mod stepped;
mod support;
mod zeros;

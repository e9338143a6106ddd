//! One module per command.

pub mod coiflet;
pub mod figure;
pub mod frf;
pub mod green;
pub mod impulse;
pub mod mdof;
pub mod ml;
pub mod plot;
pub mod random;
pub mod response;

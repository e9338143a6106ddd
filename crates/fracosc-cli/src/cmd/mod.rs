//! One module per command.

pub mod coiflet;
pub mod figure;
pub mod green;
pub mod ml;
pub mod plot;
pub mod response;

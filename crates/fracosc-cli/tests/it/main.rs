//! End-to-end tests of the `fracosc` binary: outputs against the references and every
//! bad-input path (exit code 2, one line on stderr, nothing on stdout).

mod bad_input;
mod coiflet;
mod frf;
mod green;
mod inputs;
mod loads;
mod mdof;
mod mdof_formula;
mod mdof_mp;
mod messages;
mod ml;
mod outputs;
mod plot;
mod random;
mod reference;
mod regressions;
mod response;
mod response_outputs;
mod schema;
mod support;

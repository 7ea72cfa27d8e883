//! End-to-end tests of the `shiproute` binary.

mod util;

mod corpus;
mod envelope;
mod evaluate;
mod identify;
mod maneuver;
mod optimize;
mod recording;
mod route;

//! End-to-end tests of the `shiproute` binary.

mod util;

mod corpus;
mod envelope;
mod evaluate;
mod hardening;
mod identify;
mod maneuver;
mod optimize;
mod recording;
mod resume;
mod route;

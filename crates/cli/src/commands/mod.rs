//! One module per subcommand.
pub mod envelope;
pub mod evaluate;
pub mod identify;
pub mod maneuver;
pub mod optimize;
pub mod route;
pub mod trials;
pub mod weather;
pub mod wop;

//! One module per subcommand.
pub mod envelope;
pub mod evaluate;
pub mod maneuver;
pub mod optimize;
pub mod wop;

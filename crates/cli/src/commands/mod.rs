//! One module per subcommand.
pub mod envelope;
pub mod evaluate;
pub mod identify;
pub mod maneuver;
pub mod optimize;
pub mod trials;
pub mod wop;

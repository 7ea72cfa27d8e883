//! MCAP recordings of shiproute trajectories for Foxglove, shared by the CLI
//! (`shiproute maneuver ... --mcap`, `shiproute optimize`) and the Python bindings
//! (`shiproute.write_mcap`, `shiproute.optimize(..., mcap_dir=...)`), so that both write the
//! same bytes.
//!
//! - [`mcap`]: the writer ([`mcap::Recording`], [`mcap::write`]) and its topics;
//! - [`maneuver`]: the recording of a turning circle or zigzag test;
//! - [`case`]: the recording of one row of a scenario matrix and its file name;
//! - [`route`]: the recording of a route's simulated course alterations;
//! - [`tracks`]: a measured track next to simulated ones (identification);
//! - [`ocean`]: the recording of an ocean voyage (`shiproute route`) with the weather met;
//! - [`time`]: RFC 3339 time stamps; [`atomic`]: write-then-rename files.

pub mod atomic;
pub mod case;
pub mod maneuver;
pub mod mcap;
pub mod ocean;
pub mod route;
pub mod tracks;
pub use front::time;

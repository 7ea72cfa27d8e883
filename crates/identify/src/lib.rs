//! # identify — ship system identification from sea trials
//!
//! * [`synth`]: synthetic trials (a known ship, a programme of turns and zigzags, sensor noise
//!   of stated σ from a stated seed);
//! * [`trial`]: the trial CSV format, read with located errors (file, line, column);
//! * [`sim`]: a recorded manoeuvre re-simulated with its recorded inputs (output-error model);
//! * [`model`]: the MMG coefficients that may be freed;
//! * [`fit`]: output-error identification (global stage, Levenberg–Marquardt, covariance);
//! * [`indices`]: indices-only targets (advance, transfer, tactical diameter, overshoots);
//! * [`validate`]: held-out prediction errors (RMS position, turning indices, overshoots);
//! * [`plot`]: charts (PNG and SVG, the `plot` crate) of measured vs simulated track and
//!   heading per trial;
//! * [`scenario`]: TOML scenarios, `report.json`, the identified ship file with provenance.
#![deny(missing_docs)]
// Index loops over parallel arrays (samples, matrix rows) read closer to the formulas.
#![allow(clippy::needless_range_loop)]

pub mod error;
pub mod fit;
pub mod indices;
mod linalg;
pub mod model;
pub mod plot;
pub mod scenario;
pub mod sim;
pub mod synth;
pub mod trial;
pub mod validate;

pub use error::{Error, Result};

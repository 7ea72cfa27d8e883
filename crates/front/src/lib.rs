//! # front — the boundary of shiproute
//!
//! Everything the command-line tool, the Python module and the fuzz targets share at the edge
//! between a user and the libraries, so that the same input gets the same answer through every
//! door:
//!
//! - [`source`]: reading files (size limit, folders, UTF-8) and one-line located errors,
//!   `FILE:LINE:COL: FIELD = VALUE: expected ...; did you mean `x`?`, with the suggestions
//!   taken from serde's own field and variant lists or from the file's own keys;
//! - [`error`]: the one error type, [`Error`], classified as input (exit 2, Python
//!   `InputError`) or run failure (exit 1, `SimulationError`), and [`FieldError`], what an
//!   application's validation returns before it is placed in its file;
//! - [`ship`]: the ship rule, "a built-in name, else a path to a ship TOML", in one place;
//! - [`time`]: RFC 3339 start times (within what the recordings can carry);
//! - [`report`]: manoeuvre requests and reports in user units (the IMO check on request);
//! - [`columns`]: the trajectory column schema of the CSV and the Python dict;
//! - [`scenario`]: the scenario kit of the applications (file header, ship section, the serde
//!   enums of lane, method and start, one validation error type, located loading).
//!
//! The applications (`passage`, `wop`) load their scenario files with the [`scenario`] kit;
//! `shipdyn` opens no file and formats no report.

pub mod batch;
pub mod columns;
pub mod conditions;
pub mod error;
pub mod output;
pub mod report;
pub mod scenario;
pub mod ship;
pub mod source;
pub mod time;

pub use error::{in_range, safe_name, Error, FieldError, Kind};
pub use source::Source;

/// Most worker threads per core a front end starts (`--threads`, Python `threads=`): more
/// only slow the run down.
pub const MAX_THREADS_PER_CORE: usize = 4;

/// Worker threads for a run: `requested` (`--threads`, Python `threads=`, named `name` in the
/// message) from 1 to [`MAX_THREADS_PER_CORE`] × the cores, default all cores.
pub fn threads(name: &str, requested: Option<i64>) -> Result<usize, Error> {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let max = MAX_THREADS_PER_CORE * cores;
    match requested {
        Some(n) if n < 1 || n as u64 > max as u64 => Err(Error::input(format!(
            "invalid {name} = {n}: expected 1 <= threads <= {max} ({MAX_THREADS_PER_CORE} x the {cores} cores)"
        ))),
        Some(n) => Ok(n as usize),
        None => Ok(cores),
    }
}

//! `shiproute._core`: the Python extension module. Declaration only; each area lives in its own
//! file and registers itself. Keep bindings thin (STYLE.md §6.7): a binding that needs more than
//! ~20 lines of logic means a function is missing in the library.

mod conv;
mod envelope_sweep;
mod errors;
mod identify;
mod maneuver;
mod optim;
mod passage;
mod recording;
mod route;
mod ship;
mod simulation;
mod wop;

use pyo3::prelude::*;

/// Ship manoeuvring simulation (`shipdyn`), scenario trajectory search (`optim`) and
/// wheel-over point formulas (`wop`).
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    errors::register(m)?;
    ship::register(m)?;
    maneuver::register(m)?;
    simulation::register(m)?;
    wop::register(m)?;
    optim::register(m)?;
    passage::register(m)?;
    identify::register(m)?;
    envelope_sweep::register(m)?;
    recording::register(m)?;
    route::register(m)?;
    Ok(())
}

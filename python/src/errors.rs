//! The exception hierarchy and the mapping from library errors to it.
//!
//! ```text
//! ShipRouteError(Exception)
//! ├── InputError(ShipRouteError, ValueError)          bad input: CLI exit code 2
//! └── SimulationError(ShipRouteError, RuntimeError)   the run failed: CLI exit code 1
//! ```
//!
//! Messages are the library errors' `Display` text: exactly what the CLI prints after `error: `.

use pyo3::exceptions::{PyException, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyDict, PyTuple, PyType};

pyo3::create_exception!(
    shiproute,
    ShipRouteError,
    PyException,
    "Base class of every error raised by shiproute."
);

static INPUT_ERROR: PyOnceLock<Py<PyType>> = PyOnceLock::new();
static SIMULATION_ERROR: PyOnceLock<Py<PyType>> = PyOnceLock::new();

/// A class deriving from `ShipRouteError` and `builtin` (pyo3's `create_exception!` takes one
/// base only, so the class is made with `type(name, bases, dict)`).
fn subclass<'py>(
    py: Python<'py>,
    cell: &'static PyOnceLock<Py<PyType>>,
    name: &str,
    builtin: Bound<'py, PyType>,
    doc: &str,
) -> PyResult<Bound<'py, PyType>> {
    cell.get_or_try_init(py, || {
        let bases = PyTuple::new(py, [py.get_type::<ShipRouteError>(), builtin])?;
        let dict = PyDict::new(py);
        dict.set_item("__module__", "shiproute")?;
        dict.set_item("__doc__", doc)?;
        let ty = py.get_type::<PyType>().call1((name, bases, dict))?;
        Ok::<_, PyErr>(ty.cast_into::<PyType>()?.unbind())
    })
    .map(|t| t.bind(py).clone())
}

/// `InputError(ShipRouteError, ValueError)`.
pub fn input_error_type(py: Python<'_>) -> PyResult<Bound<'_, PyType>> {
    subclass(
        py,
        &INPUT_ERROR,
        "InputError",
        py.get_type::<PyValueError>(),
        "Invalid input (unknown ship, value out of range, bad array): also a ValueError.",
    )
}

/// `SimulationError(ShipRouteError, RuntimeError)`.
pub fn simulation_error_type(py: Python<'_>) -> PyResult<Bound<'_, PyType>> {
    subclass(
        py,
        &SIMULATION_ERROR,
        "SimulationError",
        py.get_type::<PyRuntimeError>(),
        "The run failed (diverged, or a manoeuvre did not complete): also a RuntimeError.",
    )
}

fn raise(ty: PyResult<Bound<'_, PyType>>, message: String) -> PyErr {
    match ty {
        Ok(ty) => PyErr::from_type(ty, message),
        Err(e) => e,
    }
}

/// An `InputError` with this message.
pub fn input_error(message: impl Into<String>) -> PyErr {
    // One line, as every boundary message (`front::Error`): a library's multi-line text (a
    // serde error ends with a newline) is folded.
    let message = front::Error::input(message).message;
    Python::attach(|py| raise(input_error_type(py), message))
}

/// Raises a boundary error as its kind says: run failures `SimulationError`, the rest
/// `InputError` (the classification is `front`'s, the same that sets the CLI's exit code).
pub fn front_err(e: front::Error) -> PyErr {
    Python::attach(|py| {
        if e.is_run_failure() {
            raise(simulation_error_type(py), e.message)
        } else {
            raise(input_error_type(py), e.message)
        }
    })
}

/// Maps a `shipdyn` error through [`front_err`].
pub fn shipdyn_err(e: shipdyn::Error) -> PyErr {
    front_err(e.into())
}

/// A `SimulationError` with this message.
pub fn simulation_error(message: impl Into<String>) -> PyErr {
    Python::attach(|py| raise(simulation_error_type(py), message.into()))
}

/// A scenario error (the boundary's one type), classified as the CLI's exit code is.
pub fn scenario_err(e: passage::ScenarioError) -> PyErr {
    front_err(e)
}

/// Every `wop` error is about the input.
pub fn wop_err(e: ::wop::Error) -> PyErr {
    input_error(e.to_string())
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    let base = py.get_type::<ShipRouteError>();
    base.setattr("__module__", "shiproute")?;
    m.add("ShipRouteError", base)?;
    m.add("InputError", input_error_type(py)?)?;
    m.add("SimulationError", simulation_error_type(py)?)?;
    Ok(())
}

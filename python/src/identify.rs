//! `identify(scenario, threads=None, output=None, base_dir=None)`: system identification from
//! trials (the `identify` crate), what `shiproute identify` runs, returning its report.json as
//! a dict. Loading, the fit, the validation and the writes run without the GIL, the fit on a
//! rayon pool of `threads` workers (bit-identical for any number).

use std::path::PathBuf;

use ::identify::scenario::{write_outputs, Scenario};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyMapping;

use crate::conv::{to_py, toml_value};
use crate::errors::{front_err, input_error, simulation_error};

const DICT_FILE: &str = "<dict>";

/// Identifies a ship's coefficients from its trials (`shiproute identify`).
///
/// scenario: a path (str or os.PathLike) to an identification scenario TOML (e.g.
/// scenarios/kvlcc2_identify.toml), its trial files relative to its folder, or a dict with the
/// same schema (e.g. from tomllib), its files relative to base_dir (default: the current
/// directory). threads: worker threads (default: all cores); the result does not depend on it.
/// output: a folder to write what the CLI writes (report.json, <ship>-identified.toml,
/// plots/<trial>_{track,heading}.{png,svg}, mcap/<trial>.mcap and, for a synthetic scenario,
/// trials/<trial>.csv); without it nothing is
/// written (synthetic trials pass through their CSV text in memory).
///
/// Returns report.json as a dict: scenario, start_ship, coefficients [{name, truth, start,
/// estimate, std_error, identifiable, reason}], correlation, cost_start, cost_global, cost,
/// observations, variance_factor, evaluations, lm_iterations, warnings, trials [{name, role,
/// measured, start, identified}: indices advance_m, transfer_m, tactical_diameter_m [m],
/// overshoots_deg [deg]; rms_position_m [m], rms_heading_deg [deg]], files.
/// A bad scenario or trial file raises InputError with the CLI's message (file, line or row,
/// column, value, allowed range).
#[pyfunction]
#[pyo3(name = "identify")]
#[pyo3(signature = (scenario, threads = None, output = None, base_dir = None))]
fn identify_py<'py>(
    py: Python<'py>,
    scenario: &Bound<'py, PyAny>,
    threads: Option<i64>,
    output: Option<PathBuf>,
    base_dir: Option<PathBuf>,
) -> PyResult<Bound<'py, PyAny>> {
    let threads = front::threads("threads", threads).map_err(front_err)?;
    let (src, base) = if scenario.cast::<PyMapping>().is_ok() {
        let Some(value) = toml_value(scenario, DICT_FILE, "")? else {
            return Err(input_error(format!("{DICT_FILE}: empty scenario")));
        };
        let text = toml::to_string(&value)
            .map_err(|e| input_error(format!("{DICT_FILE}: cannot be written as TOML: {e}")))?;
        let src = front::Source {
            file: DICT_FILE.into(),
            text,
            positions: false,
        };
        (src, base_dir.unwrap_or_else(|| PathBuf::from(".")))
    } else {
        let path: PathBuf = scenario.extract().map_err(|_| {
            PyTypeError::new_err(
                "scenario: expected a path to a scenario TOML (str or os.PathLike) or a dict",
            )
        })?;
        if base_dir.is_some() {
            return Err(input_error(
                "base_dir is for a scenario dict: the paths in a scenario TOML are relative to its folder",
            ));
        }
        let src = py
            .detach(|| front::Source::read(&path))
            .map_err(front_err)?;
        (src, front::source::base_of(&path))
    };
    let report = py.detach(|| {
        if let Some(out) = &output {
            front::output::prepare_dir("output", out).map_err(front_err)?;
        }
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .map_err(|e| simulation_error(format!("cannot start the worker threads: {e}")))?;
        pool.install(|| {
            let sc = Scenario::from_source(&src, &base, output.as_deref())?;
            let (fit, report) = sc.run()?;
            match &output {
                Some(out) => write_outputs(&sc, &fit, report, out),
                None => Ok(report),
            }
        })
        .map_err(|e| front_err(e.to_front()))
    })?;
    to_py(py, &report)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(identify_py, m)?)?;
    Ok(())
}

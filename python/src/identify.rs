//! `identify(scenario, threads=None, output=None, base_dir=None)`: system identification from
//! trials (the `identify` crate), what `shiproute identify` runs, returning its report.json as
//! a dict. Loading, the fit, the validation and the writes run without the GIL, the fit on a
//! rayon pool of `threads` workers (bit-identical for any number).

use std::path::PathBuf;

use ::identify::scenario::{write_outputs, Scenario};
use pyo3::prelude::*;

use crate::conv::{scenario_arg, to_py};
use crate::errors::{front_err, simulation_error};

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
    threads: Option<crate::conv::Count>,
    output: Option<PathBuf>,
    base_dir: Option<PathBuf>,
) -> PyResult<Bound<'py, PyAny>> {
    let threads = crate::conv::threads(threads)?;
    let arg = scenario_arg(scenario, base_dir, "a scenario")?;
    let (src, base) = py.detach(|| arg.source()).map_err(front_err)?;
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

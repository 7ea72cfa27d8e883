//! Standard manoeuvres: `turning_circle` and `zigzag` (`front::report`, what
//! `shiproute maneuver turning|zigzag` runs), with the same wind, current and wave arguments as
//! the CLI and the IMO check only on request.

use std::sync::Arc;

use pyo3::prelude::*;
use pyo3::types::PyDict;
use shipdyn::environment::{Conditions, Uniform};
use shipdyn::trajectory::Trajectory;

use front::conditions::UserConditions;
use front::report::{parse_side, turning, zigzag_test, TurningRequest, ZigzagRequest};

use numpy::IntoPyArray;

use crate::conv::{f64_vec, ship_arg, to_py, trajectory_dict};
use crate::errors::{input_error, shipdyn_err};
use crate::recording::Record;

/// The conditions of the keyword arguments (ranges of `front::conditions`).
fn conditions(c: UserConditions) -> PyResult<Conditions> {
    c.check("").map_err(|f| input_error(f.to_string()))
}

/// The report (as the CLI's `--json` prints it) with the time history under `trajectory`,
/// which also carries the exact recording for `write_mcap`.
fn report_dict<'py, R: serde::Serialize>(
    py: Python<'py>,
    report: &R,
    record: Record,
) -> PyResult<Bound<'py, PyDict>> {
    let d = to_py(py, report)?.cast_into::<PyDict>()?;
    let t = trajectory_dict(py, record.traj.clone())?;
    let t = crate::recording::attach(py, t, record)?;
    d.set_item("trajectory", t)?;
    Ok(d)
}

/// Runs one manoeuvre report (`run`, without the GIL) in the uniform conditions `c` and returns
/// its dict with the recording `write_mcap` writes (`about` names it). The IMO check is for
/// calm water only, as on the command line.
fn manoeuvre<'py, R: serde::Serialize + Send>(
    py: Python<'py>,
    ship: Arc<shipdyn::Ship>,
    imo: bool,
    c: UserConditions,
    run: impl FnOnce(&shipdyn::Ship, &Uniform) -> shipdyn::Result<(R, Trajectory)> + Send,
    about: fn(&R) -> recording::maneuver::About,
) -> PyResult<Bound<'py, PyDict>> {
    let c = conditions(c)?;
    front::report::check_imo_calm(imo, &c).map_err(shipdyn_err)?;
    let (report, traj) = py.detach(|| run(&ship, &Uniform(c))).map_err(shipdyn_err)?;
    let record = Record {
        about: about(&report),
        ship,
        traj,
        conditions: c,
    };
    report_dict(py, &report, record)
}

/// Turning circle.
///
/// ship: a Ship, or a built-in name / TOML path loaded at `scale` (default "full").
/// rudder_deg: rudder angle (0, rudder limit] [deg]; side: "stbd" or "port";
/// dt_s: time step [s] (default: the ship's manoeuvre step); speed_kn: approach speed (0, 40]
/// [kn] (default: the ship's), the propeller at its self-propulsion rpm; imo: also run the IMO
/// MSC.137(76) check (seven more calm-water manoeuvres); wind_kn [0, 100] from wind_from_deg,
/// current_kn [0, 10] toward current_to_deg, wave_hs_m [0, 20] from wave_from_deg: uniform
/// conditions (default calm), as the CLI's flags.
///
/// Returns the dict of `shiproute maneuver turning --json` (advance_L, transfer_L,
/// tactical_diameter_L, steady_diameter_L [Lpp]; time_to_90_s, time_to_180_s [s];
/// approach_speed_kn [kn]; propeller_rpm [rpm]; speed_loss_ratio [-]; imo when asked for) plus
/// `trajectory`, a dict of float64 arrays (t_s [s], x_m, y_m [m], psi_deg [deg], u_mps, v_mps
/// [m/s], r_deg_s [deg/s], rudder_deg, rudder_order_deg [deg], n_rpm [rpm]).
#[pyfunction]
#[pyo3(signature = (
    ship, rudder_deg = 35.0, side = "stbd", scale = None, dt_s = None, speed_kn = None,
    imo = false, wind_kn = 0.0, wind_from_deg = 0.0, current_kn = 0.0, current_to_deg = 0.0,
    wave_hs_m = 0.0, wave_from_deg = 0.0
))]
#[allow(clippy::too_many_arguments)]
fn turning_circle<'py>(
    py: Python<'py>,
    ship: &Bound<'py, PyAny>,
    rudder_deg: f64,
    side: &str,
    scale: Option<&str>,
    dt_s: Option<f64>,
    speed_kn: Option<f64>,
    imo: bool,
    wind_kn: f64,
    wind_from_deg: f64,
    current_kn: f64,
    current_to_deg: f64,
    wave_hs_m: f64,
    wave_from_deg: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let ship = ship_arg(ship, scale)?;
    let req = TurningRequest {
        rudder_deg,
        side: parse_side("side", side).map_err(shipdyn_err)?,
        dt_s,
        speed_kn,
        imo,
    };
    let c = UserConditions {
        wind_kn,
        wind_from_deg,
        current_kn,
        current_to_deg,
        wave_hs_m,
        wave_from_deg,
    };
    let run = move |ship: &shipdyn::Ship, env: &Uniform| turning(ship, env, &req);
    manoeuvre(py, ship, imo, c, run, recording::maneuver::About::turning)
}

/// Zigzag test.
///
/// ship: a Ship, or a built-in name / TOML path loaded at `scale` (default "full").
/// rudder_deg: rudder angle [deg]; heading_deg: check heading (0, 180) [deg]; first: side of
/// the first rudder order, "stbd" or "port"; dt_s, speed_kn, imo and the conditions as for
/// turning_circle.
///
/// Returns the dict of `shiproute maneuver zigzag --json` (first/second/third_overshoot_deg
/// [deg], None if not reached; overshoot_times_s, reversal_times_s [s]; imo when asked for)
/// plus `trajectory` (see turning_circle).
#[pyfunction]
#[pyo3(signature = (
    ship, rudder_deg = 20.0, heading_deg = 20.0, first = "stbd", scale = None, dt_s = None,
    speed_kn = None, imo = false, wind_kn = 0.0, wind_from_deg = 0.0, current_kn = 0.0,
    current_to_deg = 0.0, wave_hs_m = 0.0, wave_from_deg = 0.0
))]
#[allow(clippy::too_many_arguments)]
fn zigzag<'py>(
    py: Python<'py>,
    ship: &Bound<'py, PyAny>,
    rudder_deg: f64,
    heading_deg: f64,
    first: &str,
    scale: Option<&str>,
    dt_s: Option<f64>,
    speed_kn: Option<f64>,
    imo: bool,
    wind_kn: f64,
    wind_from_deg: f64,
    current_kn: f64,
    current_to_deg: f64,
    wave_hs_m: f64,
    wave_from_deg: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let ship = ship_arg(ship, scale)?;
    let req = ZigzagRequest {
        rudder_deg,
        heading_deg,
        first: parse_side("first", first).map_err(shipdyn_err)?,
        dt_s,
        speed_kn,
        imo,
    };
    let c = UserConditions {
        wind_kn,
        wind_from_deg,
        current_kn,
        current_to_deg,
        wave_hs_m,
        wave_from_deg,
    };
    let run = move |ship: &shipdyn::Ship, env: &Uniform| zigzag_test(ship, env, &req);
    manoeuvre(py, ship, imo, c, run, recording::maneuver::About::zigzag)
}

/// Many turning circles at once, in parallel without the GIL (`front::batch`).
///
/// ship: a Ship, or a built-in name / TOML path loaded at `scale` (default "full").
/// rudder_deg: rudder angles [deg], positive = starboard turn, negative = port,
/// 0 < |rudder_deg| <= the rudder limit; speed_kn: approach speeds (0, 40] [kn] (default: the
/// ship's), the propeller at its self-propulsion rpm. Either may be a scalar; the two are
/// broadcast to one 1-D shape. dt_s: time step [s] (default: the ship's manoeuvre step);
/// threads: workers (default: all cores); the values do not depend on it. Conditions as for
/// turning_circle.
///
/// Returns a dict of float64 arrays, one entry per turn: advance_L, transfer_L,
/// tactical_diameter_L, steady_diameter_L [Lpp], time_to_90_s, time_to_180_s [s],
/// speed_loss_ratio [-], propeller_rpm [rpm] (no trajectories, fuel or IMO check).
#[pyfunction]
#[pyo3(signature = (
    ship, rudder_deg, speed_kn = None, scale = None, dt_s = None, threads = None,
    wind_kn = 0.0, wind_from_deg = 0.0, current_kn = 0.0, current_to_deg = 0.0,
    wave_hs_m = 0.0, wave_from_deg = 0.0
))]
#[allow(clippy::too_many_arguments)]
fn turning_circles<'py>(
    py: Python<'py>,
    ship: &Bound<'py, PyAny>,
    rudder_deg: &Bound<'py, PyAny>,
    speed_kn: Option<&Bound<'py, PyAny>>,
    scale: Option<&str>,
    dt_s: Option<f64>,
    threads: Option<crate::conv::Count>,
    wind_kn: f64,
    wind_from_deg: f64,
    current_kn: f64,
    current_to_deg: f64,
    wave_hs_m: f64,
    wave_from_deg: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let ship = ship_arg(ship, scale)?;
    let threads = crate::conv::threads(threads)?;
    let np = py.import("numpy")?;
    let speed: Bound<'py, PyAny> = match speed_kn {
        Some(s) => s.clone(),
        None => front::report::approach_speed_kn(&ship)
            .into_pyobject(py)?
            .into_any(),
    };
    // Broadcast first (a clear InputError if the shapes do not match), then read both.
    let (r, v) = match np.call_method1("broadcast_arrays", (rudder_deg, &speed)) {
        Ok(b) => (b.get_item(0)?, b.get_item(1)?),
        Err(e) => {
            return Err(input_error(format!(
                "rudder_deg and speed_kn: shapes do not broadcast ({e})"
            )))
        }
    };
    let r = f64_vec(
        &np.call_method1("atleast_1d", (r,))?,
        "rudder_deg [deg]",
        false,
    )?;
    let v = f64_vec(
        &np.call_method1("atleast_1d", (v,))?,
        "speed_kn [kn]",
        false,
    )?;
    let c = conditions(UserConditions {
        wind_kn,
        wind_from_deg,
        current_kn,
        current_to_deg,
        wave_hs_m,
        wave_from_deg,
    })?;
    let out = py.detach(|| {
        let run = || front::batch::turning_circles(&ship, &Uniform(c), &r, &v, dt_s);
        if r.len() <= front::batch::SMALL_BATCH {
            // Runs on this thread anyway: no pool, no hand-off.
            run()
        } else {
            // One pool per thread count for the process (no thread start-up per call).
            front::pool(threads)?.install(run)
        }
    });
    let out = out.map_err(shipdyn_err)?;
    let d = PyDict::new(py);
    d.set_item("advance_L", out.advance_L.into_pyarray(py))?;
    d.set_item("transfer_L", out.transfer_L.into_pyarray(py))?;
    d.set_item(
        "tactical_diameter_L",
        out.tactical_diameter_L.into_pyarray(py),
    )?;
    d.set_item("steady_diameter_L", out.steady_diameter_L.into_pyarray(py))?;
    d.set_item("time_to_90_s", out.time_to_90_s.into_pyarray(py))?;
    d.set_item("time_to_180_s", out.time_to_180_s.into_pyarray(py))?;
    d.set_item("speed_loss_ratio", out.speed_loss_ratio.into_pyarray(py))?;
    d.set_item("propeller_rpm", out.propeller_rpm.into_pyarray(py))?;
    Ok(d)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(turning_circle, m)?)?;
    m.add_function(wrap_pyfunction!(turning_circles, m)?)?;
    m.add_function(wrap_pyfunction!(zigzag, m)?)?;
    Ok(())
}

"""Type stubs of the ``shiproute._core`` extension module (written by hand;
``python/tests/test_stubs.py`` checks them against the module)."""

import os
from typing import Any, Dict, List, Mapping, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str

ArrayLike = Union[float, Sequence[float], npt.ArrayLike]
ShipLike = Union["Ship", str, "os.PathLike[str]"]
Trajectory = Dict[str, npt.NDArray[np.float64]]
"""Keys: t_s [s], x_m (north) [m], y_m (east) [m], psi_deg (continuous heading,
clockwise from north) [deg], u_mps (surge through water) [m/s], v_mps (sway of
midship) [m/s], r_deg_s (yaw rate) [deg/s], rudder_deg (actual) [deg],
rudder_order_deg [deg], n_rpm (propeller) [rpm]; one float64 value per step."""

class ShipRouteError(Exception):
    """Base class of every error raised by shiproute."""

class InputError(ShipRouteError, ValueError):
    """Invalid input (unknown ship, value out of range, bad array): also a ValueError.
    The message is the one the CLI prints after ``error: ``."""

class SimulationError(ShipRouteError, RuntimeError):
    """The run failed (diverged, or a manoeuvre did not complete): also a RuntimeError."""

class Ship:
    """A ship model at one scale: a built-in ship ("kvlcc2") or a ship TOML file."""

    def __init__(self, name_or_path: Union[str, "os.PathLike[str]"], scale: str = "full") -> None: ...
    @property
    def name(self) -> str:
        """Ship name from the file."""
    @property
    def scale(self) -> str:
        """Scale (particular set) this model was built at, e.g. "full" or "model"."""
    @property
    def lpp_m(self) -> float:
        """Length between perpendiculars [m]."""
    @property
    def beam_m(self) -> float:
        """Beam [m]."""
    @property
    def draft_m(self) -> float:
        """Draught [m]."""
    @property
    def displacement_m3(self) -> float:
        """Displacement volume [m^3]."""
    @property
    def prop_diameter_m(self) -> float:
        """Propeller diameter [m]."""
    @property
    def approach_speed_kn(self) -> float:
        """Approach (service) speed [kn]."""
    @property
    def rudder_max_deg(self) -> float:
        """Rudder limit [deg]."""
    @property
    def rudder_rate_deg_s(self) -> float:
        """Maximum rudder rate [deg/s]."""
    @property
    def l_over_v_s(self) -> float:
        """Lpp over approach speed, L/V [s]."""
    @property
    def default_dt_s(self) -> float:
        """Default manoeuvre time step, L/V / 4 to two significant digits [s]."""
    def self_propulsion_rpm(self, speed_kn: Optional[float] = None) -> float:
        """Self-propulsion propeller speed [rpm] at ``speed_kn`` [kn] (default: the
        approach speed)."""

class Passage:
    """The passage objective of one case of a scenario (a TOML path, or a dict with the
    same schema, its paths relative to ``base_dir``): ``cost(x)`` [m s] of the rudder orders
    ``x`` [deg], one per hold, bit-identical to what ``optimize`` reports."""

    def __init__(
        self,
        scenario: Union[str, "os.PathLike[str]", Mapping[str, Any]],
        case: str,
        base_dir: Optional[Union[str, "os.PathLike[str]"]] = None,
    ) -> None: ...
    @property
    def orders(self) -> int:
        """Number of rudder orders (one per hold)."""
    @property
    def rudder_max_deg(self) -> float:
        """The case's rudder bound [deg]."""
    @property
    def lattice_deg(self) -> float:
        """The rudder-order grid [deg]."""
    @property
    def hold_s(self) -> float:
        """Each order is held this long [s]."""
    def cost(self, x: ArrayLike) -> float:
        """Cost [m s] of the rudder orders ``x`` [deg], one per hold, each finite and within
        ``rudder_max_deg``; else InputError in the words of ``shiproute evaluate --schedule``
        (``invalid x[4] = 20.5: expected a finite order within ±20 deg, the rudder bound of
        case N-ideal-20``; a NaN or infinite order is named the same way). Clip a search to
        the bound, e.g. scipy's ``bounds=[(-m, m)] * orders``."""
    def cost_batch(self, x: ArrayLike, threads: Optional[int] = None) -> npt.NDArray[np.float64]:
        """Costs [m s] of the schedules along the last axis of ``x`` [deg], shape
        (..., orders), any real dtype (converted to float64), every order within
        ``rudder_max_deg`` (checked as ``cost`` checks, the order named ``X[i, j, k]``);
        the result has the leading shape (0-d for one schedule). In parallel without the
        GIL; the values do not depend on ``threads``."""
    def simulate(self, x: ArrayLike) -> Dict[str, Any]:
        """The ``shiproute evaluate --json`` row of ``x`` [deg] (checked as ``cost``
        checks) plus "trajectory"."""
    def pilot_start(self) -> npt.NDArray[np.float64]:
        """The look-ahead helmsman's schedule [deg]."""

class EnvelopeSweep:
    """A loaded envelope (a TOML path, or a dict with the same schema, its paths relative
    to ``base_dir``), run task by task: one task per line in bisection mode (per
    ship, passage and current where the wind directions share a calm-air point, optimised
    once), one per grid point in grid mode (a shared calm-air point once). ``run_task(k)`` runs one without the GIL; ``gather(outputs)``
    assembles every task's output, in any order, into what ``envelope()`` returns, bit for
    bit (``shiproute.distributed`` sends the tasks to Dask workers)."""

    def __init__(
        self,
        scenario: Union[str, "os.PathLike[str]", Mapping[str, Any]],
        base_dir: Optional[Union[str, "os.PathLike[str]"]] = None,
        quick: bool = False,
    ) -> None: ...
    @property
    def tasks(self) -> int:
        """Number of tasks."""
    @property
    def name(self) -> str:
        """The envelope's name."""
    @property
    def grid_points(self) -> int:
        """Points a dense grid needs (lines x grid winds)."""
    def run_task(self, k: int, threads: Optional[int] = None) -> Dict[str, Any]:
        """Task ``k`` (0 <= k < tasks) on ``threads`` workers (default 1) without the GIL:
        ``{"task", "lines", "points"}``."""
    def gather(
        self,
        outputs: List[Dict[str, Any]],
        output: Optional[Union[str, "os.PathLike[str]"]] = None,
        mcap: bool = True,
    ) -> Dict[str, Any]:
        """The sweep (the dict of ``envelope.json``) from the outputs of every task; with
        ``output``, the files ``shiproute envelope`` writes."""

def envelope(
    scenario: Union[str, "os.PathLike[str]", Mapping[str, Any]],
    threads: Optional[int] = None,
    output: Optional[Union[str, "os.PathLike[str]"]] = None,
    base_dir: Optional[Union[str, "os.PathLike[str]"]] = None,
    quick: bool = False,
    mcap: bool = True,
) -> Dict[str, Any]:
    """Safe-transit envelope (``shiproute envelope``): for every (ship, passage, current,
    wind direction) the largest wind that keeps the hull in the lane, every point one
    optimisation, the boundary by bisection (or the dense grid).

    ``scenario``: an envelope TOML path (e.g. ``scenarios/bosporus_envelope.toml``) or a
    dict with the same schema (paths relative to ``base_dir``). ``threads``: workers
    (default: all cores); the result does not depend on it. ``quick``: the quick budget.
    ``output``: a folder for envelope.json, envelope.csv, the polar plots and (with
    ``mcap``) the boundary MCAPs. Runs without the GIL. Returns the dict of envelope.json
    (the CLI's ``--json``): name, mode, method, max_evals, rudder_max_deg [deg],
    tolerance_kn [kn], wave_rule, lines (limit_wind_kn, first_out_wind_kn, monotone,
    points), points (wind_kn, wave_hs_m [m], cost [m s], within_lane,
    min_lane_margin_m [m], max_rudder_deg [deg], ..., rudder_schedule_deg), grid_points,
    evaluated_points, shared_points (calm-air points optimised once and reported on every
    wind direction), optimised_points, objective_evaluations (each shared search once). A bad envelope raises InputError naming the
    file, line, field and value."""

def built_in_ships() -> List[str]:
    """Names of the built-in ships."""

def turning_circle(
    ship: ShipLike,
    rudder_deg: float = 35.0,
    side: str = "stbd",
    scale: Optional[str] = None,
    dt_s: Optional[float] = None,
    speed_kn: Optional[float] = None,
    imo: bool = False,
    wind_kn: float = 0.0,
    wind_from_deg: float = 0.0,
    current_kn: float = 0.0,
    current_to_deg: float = 0.0,
    wave_hs_m: float = 0.0,
    wave_from_deg: float = 0.0,
) -> Dict[str, Any]:
    """Turning circle (``shiproute maneuver turning``).

    ``ship``: a Ship, or a built-in name / TOML path loaded at ``scale``
    (default "full"). ``rudder_deg`` (0, rudder limit] [deg]; ``side`` "stbd"
    or "port"; ``dt_s`` time step [s] (default: the ship's manoeuvre step);
    ``speed_kn`` approach speed (0, 40] [kn] (default: the ship's), the
    propeller at its self-propulsion rpm; ``imo``: also run the IMO
    MSC.137(76) check (seven more calm-water manoeuvres); ``wind_kn`` [0, 100]
    from ``wind_from_deg``, ``current_kn`` [0, 10] toward ``current_to_deg``,
    ``wave_hs_m`` [0, 20] from ``wave_from_deg``: uniform conditions (default
    calm), as the CLI's flags.

    Returns the dict of ``shiproute maneuver turning --json`` (ship, scale,
    rudder_deg, side, approach_speed_kn, propeller_rpm, dt_s, advance_L,
    transfer_L, tactical_diameter_L [Lpp], time_to_90_s, time_to_180_s [s],
    steady_diameter_L [Lpp], speed_loss_ratio [-], and with ``imo=True`` imo
    {criterion: {criterion, result, value, limit, unit}}) plus ``trajectory``
    (see ``Trajectory``).
    """

def turning_circles(
    ship: ShipLike,
    rudder_deg: ArrayLike,
    speed_kn: Optional[ArrayLike] = None,
    scale: Optional[str] = None,
    dt_s: Optional[float] = None,
    threads: Optional[int] = None,
    wind_kn: float = 0.0,
    wind_from_deg: float = 0.0,
    current_kn: float = 0.0,
    current_to_deg: float = 0.0,
    wave_hs_m: float = 0.0,
    wave_from_deg: float = 0.0,
) -> Dict[str, npt.NDArray[np.float64]]:
    """Many turning circles at once, in parallel without the GIL.

    ``rudder_deg`` [deg] (positive = starboard turn, negative = port,
    0 < |rudder_deg| <= the rudder limit) and ``speed_kn`` (0, 40] [kn]
    (default: the ship's approach speed) are broadcast to one 1-D shape; the
    propeller runs at its self-propulsion rpm for each speed. ``dt_s``, the
    conditions and ``scale`` as for ``turning_circle``; ``threads`` workers
    (default: all cores; the values do not depend on it).

    Returns float64 arrays, one entry per turn: advance_L, transfer_L,
    tactical_diameter_L, steady_diameter_L [Lpp], time_to_90_s, time_to_180_s
    [s], speed_loss_ratio [-], propeller_rpm [rpm].
    """

def zigzag(
    ship: ShipLike,
    rudder_deg: float = 20.0,
    heading_deg: float = 20.0,
    first: str = "stbd",
    scale: Optional[str] = None,
    dt_s: Optional[float] = None,
    speed_kn: Optional[float] = None,
    imo: bool = False,
    wind_kn: float = 0.0,
    wind_from_deg: float = 0.0,
    current_kn: float = 0.0,
    current_to_deg: float = 0.0,
    wave_hs_m: float = 0.0,
    wave_from_deg: float = 0.0,
) -> Dict[str, Any]:
    """Zigzag test ``rudder_deg``/``heading_deg`` [deg], first rudder to
    ``first`` ("stbd" or "port"); the other arguments as for
    ``turning_circle``.

    Returns the dict of ``shiproute maneuver zigzag --json`` (…,
    first/second/third_overshoot_deg [deg] (None if not reached),
    overshoot_times_s, reversal_times_s [s], imo with ``imo=True``) plus
    ``trajectory``.
    """

def simulate(
    ship: ShipLike,
    duration_s: float,
    dt_s: float = 1.0,
    rudder_deg: Optional[ArrayLike] = None,
    hold_s: Optional[float] = None,
    times_s: Optional[ArrayLike] = None,
    rpm: Optional[float] = None,
    speed_kn: Optional[float] = None,
    heading_deg: float = 0.0,
    current_kn: float = 0.0,
    current_to_deg: float = 0.0,
    scale: Optional[str] = None,
) -> Trajectory:
    """Simulate ``duration_s`` [s] with fixed step ``dt_s`` [s] from a
    straight-ahead start at ``speed_kn`` [kn] (default: approach speed) and
    heading ``heading_deg`` [deg, clockwise from north].

    ``rudder_deg`` [deg, + = starboard]: a scalar (held throughout, default 0)
    or a 1-D array of orders, each held ``hold_s`` [s] from t = 0 or starting
    at ``times_s`` [s] (strictly increasing, same length). Orders beyond the
    rudder limit saturate. ``rpm`` [rpm]: constant propeller order (default:
    self-propulsion at the initial speed). Uniform current of ``current_kn``
    [kn] flowing toward ``current_to_deg`` [deg]. Any real array-like is
    accepted (lists, int or float arrays); 2-D or non-finite input raises
    ValueError. Ranges (``InputError``): 0 < ``dt_s`` <= L/V, ``|speed_kn|``
    <= 40, ``|rpm|`` <= 6000, ``|heading_deg|`` and ``|current_to_deg|`` <= 360,
    0 <= ``current_kn`` <= 10.

    Returns the trajectory dict (see ``Trajectory``), ``round(duration_s /
    dt_s) + 1`` samples.
    """

def identify(
    scenario: Union[str, "os.PathLike[str]", Mapping[str, Any]],
    threads: Optional[int] = None,
    output: Optional[Union[str, "os.PathLike[str]"]] = None,
    base_dir: Optional[Union[str, "os.PathLike[str]"]] = None,
) -> Dict[str, Any]:
    """Identify a ship's coefficients from its trials (``shiproute identify``).

    ``scenario``: a path to an identification scenario TOML (e.g.
    ``scenarios/kvlcc2_identify.toml``; its trial files relative to its
    folder) or a dict with the same schema (its files relative to
    ``base_dir``, default the current directory). ``threads``: worker threads
    (default: all cores); the result does not depend on it. ``output``: a
    folder to write what the CLI writes (report.json,
    ``<ship>-identified.toml``, ``plots/<trial>_track.png`` and ``_heading.png``
    (and ``.svg``), ``mcap/<trial>.mcap``, ``trials/<trial>.csv``
    for a synthetic scenario); without it nothing is written. Runs without
    the GIL.

    Returns report.json as a dict: scenario, start_ship, coefficients
    [{name, truth, start, estimate, std_error, identifiable, reason}],
    correlation, cost_start, cost_global, cost, observations,
    variance_factor, evaluations, lm_iterations, warnings, trials [{name,
    role, measured, start, identified}] with indices advance_m, transfer_m,
    tactical_diameter_m [m], overshoots_deg [deg] and rms_position_m [m],
    rms_heading_deg [deg], and files. A bad scenario or trial file raises
    InputError with the CLI's message (file, line or row, column, value).
    """

def optimize(
    scenario: Union[str, "os.PathLike[str]", Mapping[str, Any]],
    threads: Optional[int] = None,
    base_dir: Optional[Union[str, "os.PathLike[str]"]] = None,
    mcap_dir: Optional[Union[str, "os.PathLike[str]"]] = None,
    start_time: Optional[str] = None,
) -> Dict[str, Any]:
    """Run a scenario matrix: every case with every optimiser, in parallel
    (``shiproute optimize``).

    ``scenario``: a path to a scenario TOML (its file paths relative to its
    folder) or a dict with the same schema, e.g. from ``tomllib`` (its file
    paths relative to ``base_dir``, default the current directory; ``None``
    values count as absent). ``threads``: worker threads (default: all cores).
    Runs without the GIL; the results do not depend on ``threads``.

    Returns ``{"scenario": name, "cases": [...]}``, one case per (case x
    optimizer) in matrix order, each exactly a case of ``shiproute optimize
    --json`` (name, passage, condition, rudder_max_deg [deg], optimizer, cost
    [m s], mean_abs_xte_m, max_abs_xte_m [m], time_outside_lane_s [s],
    max_hull_outside_lane_m [m], within_lane, cg_within_lane,
    min_land_clearance_m [m], evaluations, best_start, wall_s [s], hold_s
    [s], rudder_schedule_deg [deg], propeller_rpm [rpm]) plus ``trajectory``:
    the best schedule's passage, a ``Trajectory`` plus lat_deg, lon_deg
    [deg], xte_m (signed, + starboard), cg_outside_lane_m,
    hull_outside_lane_m, land_clearance_m [m] (float64) and hull_inside_lane
    (bool). A bad scenario raises InputError naming the file, field and value.

    ``mcap_dir``: when given, one MCAP recording (Foxglove) per row is written
    into that folder (created if missing), exactly the files ``shiproute
    optimize`` writes (``CASE-OPTIMIZER.mcap``). ``start_time``: RFC 3339 time
    of t = 0 of the recordings (default: the scenario's start_time_utc, else
    "2026-01-01T00:00:00Z").
    """

def write_mcap(
    result: Mapping[str, Any],
    path: Union[str, "os.PathLike[str]"],
    start_time: Optional[str] = None,
) -> Dict[str, int]:
    """Write the MCAP recording (Foxglove) of a ``turning_circle`` or
    ``zigzag`` result to ``path``, the file ``shiproute maneuver
    turning|zigzag --mcap`` writes: the run the result came from (its
    trajectory, ship and conditions, carried by ``result["trajectory"]``);
    nothing is simulated again. The folder of ``path`` is created if missing.
    ``start_time``: RFC 3339 time of t = 0 (default "2026-01-01T00:00:00Z").
    Runs without the GIL.

    Returns the message counts by topic (``/ship/location``, ``/ship/state``,
    ``/tf`` one per step [-]; ``/scene``, ``/map/geojson``, ``/log``).
    """

def wop(
    advance_nm: float,
    transfer_nm: float,
    dcg_nm: float,
    course_change_deg: float,
    speed_kn: Optional[float] = None,
    rot_deg_min: Optional[float] = None,
    length_nm: Optional[float] = None,
) -> Dict[str, Any]:
    """Wheel-over point before the waypoint [nm] by ATT (eq 2) and ATMM
    (eq 11) from the hard-over advance/transfer [nm], CG-to-bridge distance
    ``dcg_nm`` [nm] and course change (0, 180) [deg]; CRT (eq i) and CROT
    (eq ii) too when speed [kn], rate of turn [deg/min] and ship length [nm]
    are all given.

    Returns {att_nm, att_is_negative, atmm_nm, atmm_is_negative, [crt_nm,
    crot_nm,] warnings}.
    """

def wop_plan(
    scenario: Union[str, "os.PathLike[str]", Mapping[str, Any]],
    base_dir: Optional[Union[str, "os.PathLike[str]"]] = None,
) -> Dict[str, Any]:
    """Simulation-based wheel-over point planner (seed 002) on a planner
    scenario (e.g. scenarios/kemaman_wop.toml) or a dict of its schema:
    the dict of ``shiproute wop SCENARIO --json``. Bad input raises
    InputError with the CLI's message."""

def mann_whitney_u(
    x: ArrayLike, y: ArrayLike, continuity: bool = True
) -> Dict[str, Any]:
    """Two-sided Mann-Whitney U test (normal approximation, mid-ranks, tie
    correction). Returns {n_x, n_y, rank_sum_x, rank_sum_y, u1, u2, u,
    mean_u, sd_u, tie_term, continuity, z, p_value}; with continuity=True
    u1 and p_value equal scipy.stats.mannwhitneyu(x, y,
    method="asymptotic")."""

def route(
    scenario: Union[str, "os.PathLike[str]", Mapping[str, Any]],
    threads: Optional[int] = None,
    mcap_dir: Optional[Union[str, "os.PathLike[str]"]] = None,
    quick: bool = False,
    base_dir: Optional[Union[str, "os.PathLike[str]"]] = None,
) -> Dict[str, Any]:
    """Run a weather-routing scenario (seed 001; ``shiproute route``): per
    case (direction x departure) the great circle, the seed's Powell from it
    and the optimised route (time-dependent DP lattice, Bezier fit, Powell).

    ``scenario``: a path to a routing TOML (e.g. scenarios/transpacific.toml)
    or a dict with the same schema (paths relative to ``base_dir``, default the
    current directory). ``threads``: worker threads (default: all cores; the
    result is bit-identical for any number). ``mcap_dir``: write one MCAP per
    case there (CASE.mcap: the optimised voyage with the weather met, land and
    routes). ``quick``: the scenario's quick budget (``--quick``). Runs without
    the GIL.

    Returns the keys of ``shiproute route --json``: ``{"scenario", "cases":
    [{"name", "direction", "departure_utc", "great_circle", "seed_powell",
    "optimized", "dp_fuel_t", "dp_offsets_nm", "dp_waypoints", "saving_t",
    "saving_pct", "evaluations"}]}``, each route ``{"fuel_t" [t],
    "distance_nm" [nm], "time_h" [h], "mean_bhp_kw" [kW], "max_hs_m" [m],
    "max_xte_m" [m], "rpm", "feasible", "infeasible", "offsets_nm" [nm],
    "waypoints" [[lat, lon] deg], "fixed_leg"}`` (``fixed_leg``: ``None``, or the
    scenario's fixed leg's part of the figures, ``{"name", "fuel_t", "distance_nm",
    "time_h", "departure_utc"}``). Bad input raises InputError with the CLI's message.
    """

def read_weather(path: Union[str, "os.PathLike[str]"]) -> Dict[str, Any]:
    """The variables of a GRIB2 or CF NetCDF file as the shiproute readers see
    them (for cross-checks with xarray or eccodes).

    Returns ``{"lat", "lon", "time", "variables"}``: ``lat`` (nlat,) [deg,
    south to north], ``lon`` (nlon,) [deg, as the grid declares them], ``time``
    (ntime,) [s since 1970-01-01 UTC] of the first variable, and
    ``variables`` ``{name: {"lat", "lon", "time", "values"}}`` with ``values``
    float64 of shape (ntime, nlat, nlon), NaN where missing. A file that cannot
    be read raises InputError naming it.
    """

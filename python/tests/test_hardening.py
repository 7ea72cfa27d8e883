"""Inputs that used to crash the interpreter or pass unchecked: each is an InputError naming
the field (issue 13)."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

import shiproute

from test_optimize import DATA, small_dict


def test_self_referencing_dict_is_an_input_error():
    d = small_dict()
    d["ship"]["me"] = d["ship"]
    with pytest.raises(shiproute.InputError, match="nested deeper than") as info:
        shiproute.optimize(d, base_dir=DATA)
    assert "ship.me.me" in str(info.value)


def test_deep_nesting_is_an_input_error():
    deep: list = []
    for _ in range(15_000):
        deep = [deep]
    d = small_dict()
    d["case"] = deep
    with pytest.raises(shiproute.InputError, match="nested deeper than"):
        shiproute.optimize(d, base_dir=DATA)
    nested: dict = {}
    for _ in range(15_000):
        nested = {"x": nested}
    d = small_dict()
    d["objective"] = nested
    with pytest.raises(shiproute.InputError, match="nested deeper than"):
        shiproute.optimize(d, base_dir=DATA)


def test_huge_integer_names_the_field():
    d = small_dict()
    d["ship"]["speed_kn"] = 10**30
    with pytest.raises(shiproute.InputError, match=r"ship\.speed_kn = 1e30"):
        shiproute.optimize(d, base_dir=DATA)


@pytest.mark.parametrize(
    "key, value",
    [("wind_kn", 1e308), ("current_kn", 1e6), ("wave_hs_m", 1000.0), ("current_to_deg", float("inf"))],
)
def test_condition_ranges(key, value):
    d = small_dict()
    name = next(iter(d["condition"]))
    d["condition"][name][key] = value
    with pytest.raises(shiproute.InputError, match=rf"condition\.{name}\.{key}"):
        shiproute.optimize(d, base_dir=DATA)


def test_manoeuvre_conditions_and_speed_are_checked():
    with pytest.raises(shiproute.InputError, match="wind_kn"):
        shiproute.turning_circle("kvlcc2", scale="model", wind_kn=1e308)
    with pytest.raises(shiproute.InputError, match="speed_kn"):
        shiproute.zigzag("kvlcc2", scale="model", speed_kn=1e6)


def test_thread_count_has_a_maximum():
    cores = os.cpu_count() or 1
    with pytest.raises(shiproute.InputError, match="threads"):
        shiproute.optimize(small_dict(), base_dir=DATA, threads=10_000 * cores)
    with pytest.raises(shiproute.InputError, match="threads"):
        shiproute.optimize(small_dict(), base_dir=DATA, threads=99999999999)


def test_start_time_the_recording_cannot_carry(tmp_path):
    d = small_dict()
    d["start_time_utc"] = "2200-01-01T00:00:00Z"
    with pytest.raises(shiproute.InputError, match="start_time_utc"):
        shiproute.optimize(d, base_dir=DATA)
    r = shiproute.turning_circle("kvlcc2", scale="model")
    with pytest.raises(shiproute.InputError, match="start_time"):
        shiproute.write_mcap(r, tmp_path / "x.mcap", start_time="2200-01-01T00:00:00Z")


def test_none_in_a_list_is_an_input_error():
    # found by test_fuzz.py: TOML has no null, so None inside a list is a bad scenario value
    d = small_dict()
    d["optimizer"]["starts"] = [None, "pilot"]
    with pytest.raises(shiproute.InputError, match=r"^<dict>: invalid optimizer\.starts\[0\] = None"):
        shiproute.optimize(d, base_dir=DATA)


# --- bad-input sweep (session 22): arguments that raised OverflowError, returned inf or ran --

REPO = Path(__file__).resolve().parents[2]


def test_negative_counts_are_input_errors():
    # usize arguments used to raise OverflowError ("can't convert negative int to unsigned")
    p = shiproute.Passage(DATA / "bosporus_small.toml", case="N-ideal-20")
    x = np.zeros((2, p.orders))
    for bad in (-1, 0, 10**6):
        with pytest.raises(shiproute.InputError, match=rf"^invalid threads = {bad}: expected 1 <= threads <= "):
            p.cost_batch(x, threads=bad)
    sweep = shiproute.EnvelopeSweep(REPO / "tests" / "data" / "envelope_tiny.toml")
    for bad in (-1, sweep.tasks):
        with pytest.raises(shiproute.InputError, match=rf"invalid task = {bad}: expected 0 <= task < {sweep.tasks}"):
            sweep.run_task(bad)
    with pytest.raises(shiproute.InputError, match="invalid threads = -1"):
        sweep.run_task(0, threads=-1)


def test_self_propulsion_speed_range():
    ship = shiproute.Ship("kvlcc2")
    for bad in (1e308, 41.0, 0.0, -1.0):
        with pytest.raises(shiproute.InputError, match=r"self-propulsion needs 0 < speed_kn <= 40 kn"):
            ship.self_propulsion_rpm(bad)
    assert 0 < ship.self_propulsion_rpm(40.0) < 1e4


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"speed_kn": 1e308}, r"^invalid speed_kn = 1e308: expected -40 <= speed_kn <= 40 kn"),
        ({"rpm": 1e308}, r"^invalid rpm = 1e308: expected -6000 <= rpm <= 6000 rpm"),
        ({"current_kn": 1e308}, r"^invalid current_kn = 1e308: expected a value >= 0 and <= 10 kn"),
        ({"current_kn": -1.0}, r"^invalid current_kn = -1: expected a value >= 0"),
        ({"current_to_deg": 1e308}, r"^invalid current_to_deg = 1e308: expected a direction within"),
        ({"heading_deg": 1e308}, r"^invalid heading_deg = 1e308: expected a direction within ±360 deg"),
        ({"dt_s": 300.0}, r"^invalid dt_s = 300: expected 0 < dt_s <= 40.13 s \(L/V"),
        ({"dt_s": 1e308}, r"^invalid dt_s = 1e308: expected 0 < dt_s <= 40.13 s"),
    ],
)
def test_simulate_ranges(kwargs, match):
    # each used to run: a diverged run (1e308 kn, rpm, current), or a trajectory
    with pytest.raises(shiproute.InputError, match=match):
        shiproute.simulate("kvlcc2", 100.0, **kwargs)


def test_integers_beyond_64_bits_are_input_errors_naming_the_range():
    # Every `threads=` and the task index take any Python int: one beyond 64 bits is refused
    # with the range, as `--threads 1e30` is (pyo3 used to raise OverflowError: "Python int
    # too large to convert to C long").
    huge = 10**30
    # (the 31 digits are written short, as every number of a boundary message)
    want = r"^invalid threads = -?1e30: expected a whole number, 1 <= threads <= "
    p = shiproute.Passage(DATA / "bosporus_small.toml", case="N-ideal-20")
    with pytest.raises(shiproute.InputError, match=want):
        p.cost_batch(np.zeros((1, p.orders)), threads=huge)
    with pytest.raises(shiproute.InputError, match=want):
        shiproute.turning_circles("kvlcc2", [35.0], threads=huge)
    with pytest.raises(shiproute.InputError, match=want):
        shiproute.optimize(DATA / "bosporus_small.toml", threads=-huge)
    sweep = shiproute.EnvelopeSweep(REPO / "tests" / "data" / "envelope_tiny.toml")
    with pytest.raises(shiproute.InputError, match=want):
        sweep.run_task(0, threads=huge)
    with pytest.raises(shiproute.InputError, match=rf"invalid task = 1e30: expected 0 <= task < {sweep.tasks}$"):
        sweep.run_task(huge)
    # A float or a string is still a TypeError (Python's convention for a wrong type).
    with pytest.raises(TypeError):
        shiproute.turning_circles("kvlcc2", [35.0], threads=1.5)


def test_an_mcap_folder_that_cannot_be_written_is_refused_before_the_run(tmp_path):
    # optimize(mcap_dir=...) checks the folder after loading the scenario and before the run,
    # an InputError as `shiproute optimize --output` exits 2 (it used to be a SimulationError
    # once the whole matrix had run).
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    with pytest.raises(shiproute.InputError, match=r"^invalid mcap_dir = .*a_file/x: cannot create the folder"):
        shiproute.optimize(DATA / "bosporus_small.toml", mcap_dir=blocker / "x")
    # A bad scenario is named first, and no folder is made for it.
    with pytest.raises(shiproute.InputError, match="missing field"):
        shiproute.optimize({"name": "x"}, mcap_dir=tmp_path / "made")
    assert not (tmp_path / "made").exists()


def test_input_errors_are_one_line():
    # A library's multi-line message (serde's ends with a newline) is folded to one line.
    sweep = shiproute.EnvelopeSweep(REPO / "tests" / "data" / "envelope_tiny.toml")
    with pytest.raises(shiproute.InputError) as e:
        sweep.gather([1])
    assert str(e.value) == "gather: outputs[0]: not a task output: invalid type: integer `1`, expected struct TaskOutput"


def test_a_route_ship_without_an_engine_is_located():
    try:
        import tomllib
    except ModuleNotFoundError:  # Python < 3.11
        import tomli as tomllib

    d = tomllib.loads((REPO / "tests" / "data" / "route_small.toml").read_text())
    d["ship"] = "kvlcc2"
    with pytest.raises(
        shiproute.InputError,
        match=r'^<dict>: invalid ship = "kvlcc2": needs an \[engine\] and a propeller with K_Q for fuel; this ship at scale full has neither$',
    ):
        shiproute.route(d, base_dir=REPO / "tests" / "data", quick=True)


def test_an_unknown_case_gets_the_cli_message_and_its_hint(cli):
    # One lookup for both doors (passage::Scenario::case_index): the CLI's `--case` message
    # with the argument named `case`. Python's message used to lack the "did you mean".
    path = str(DATA / "bosporus_small.toml")
    p = shiproute.Passage(path, case="N-ideal-20")
    zeros = ",".join(["0"] * p.orders)
    code, message = cli.fail("evaluate", path, "--case", "N-ideal-2", "--schedule", zeros)
    assert code == 2, message
    assert 'invalid --case = "N-ideal-2" (did you mean "N-ideal-20"?): expected one of ' in message
    with pytest.raises(shiproute.InputError) as info:
        shiproute.Passage(path, case="N-ideal-2")
    assert str(info.value) == message.replace("invalid --case = ", "invalid case = ")

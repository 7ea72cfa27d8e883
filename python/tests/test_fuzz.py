"""Property-based fuzzing of the Python boundary (issue 13): scenario dicts, ship files and the
array arguments of ``simulate``, mutated by hypothesis. Whatever the input, the call either
returns or raises ``InputError`` / ``SimulationError`` (the interpreter survives: a panic
would surface as ``PanicException``, a crash would end the run); a returned trajectory holds
only finite numbers.

Non-numeric array elements (strings, objects) raise ``TypeError`` by Python convention
(``test_simulate.py::test_non_real_arrays_raise_type_error``): the array strategies here are
numeric, of any dtype, shape and value.

Fixed seed (``derandomize=True``) and a bounded number of examples, so a CI run is
reproducible and takes well under a minute; ``SHIPROUTE_FUZZ_EXAMPLES=N`` runs more.
"""

from __future__ import annotations

import copy
import json
import math
import os
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import shiproute

if sys.version_info >= (3, 11):
    import tomllib
else:  # a test dependency for Python < 3.11 (pyproject [test] extra, python/ci.sh)
    import tomli as tomllib

HERE = Path(__file__).resolve().parent
DATA = HERE / "data"
ROOT = HERE.parents[1]
EXAMPLES = int(os.environ.get("SHIPROUTE_FUZZ_EXAMPLES", "60"))
ALLOWED = (shiproute.InputError, shiproute.SimulationError)

FUZZ = settings(
    max_examples=EXAMPLES,
    derandomize=True,
    deadline=None,
    database=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
)

# --- values and mutations ---------------------------------------------------------------------

finite = st.floats(allow_nan=False, allow_infinity=False)
any_float = st.floats(allow_nan=True, allow_infinity=True)
odd_float = st.sampled_from(
    [0.0, -0.0, -1.0, 1e-300, 1e300, -1e300, math.inf, -math.inf, math.nan, 1e9, 2.0**63]
)
scalar = st.one_of(
    any_float,
    odd_float,
    st.integers(min_value=-(2**70), max_value=2**70),
    st.booleans(),
    st.text(max_size=8),
)
value = st.recursive(
    scalar,
    lambda inner: st.one_of(
        st.lists(inner, max_size=4), st.dictionaries(st.text(max_size=6), inner, max_size=3)
    ),
    max_leaves=6,
)


def leaves(d, path=()):
    """Paths of every replaceable place: dict values and list elements."""
    out = []
    if isinstance(d, dict):
        for k, v in d.items():
            out.append(path + (k,))
            out.extend(leaves(v, path + (k,)))
    elif isinstance(d, list):
        for i, v in enumerate(d):
            out.append(path + (i,))
            out.extend(leaves(v, path + (i,)))
    return out


def parent_of(d, path):
    for k in path[:-1]:
        d = d[k]
    return d


@st.composite
def mutated(draw, base: dict, allow_none: bool = True):
    """`base` with one to three mutations: a value replaced, a key removed or an unknown key
    added, anywhere in the tree."""
    d = copy.deepcopy(base)
    for _ in range(draw(st.integers(1, 3))):
        paths = leaves(d)
        if not paths:
            break
        path = paths[draw(st.integers(0, len(paths) - 1))]
        parent = parent_of(d, path)
        op = draw(st.sampled_from(["replace", "replace", "replace", "delete", "add"]))
        if op == "replace":
            v = draw(value)
            if allow_none and draw(st.integers(0, 9)) == 0:
                v = None
            parent[path[-1]] = v
        elif op == "delete":
            del parent[path[-1]]
        elif isinstance(parent, dict):
            parent[draw(st.text(min_size=1, max_size=6))] = draw(value)
    return d


# --- scenario dicts ---------------------------------------------------------------------------


def fast_scenario() -> dict:
    """tests/data/bosporus_small.toml cut to a few evaluations of short passages."""
    with open(DATA / "bosporus_small.toml", "rb") as f:
        d = tomllib.load(f)
    d["optimizer"]["max_evals"] = 2
    d["optimizer"]["methods"] = ["powell"]
    for p in d["passage"].values():
        p["duration_s"] = 90.0
    return d


def cheap(d) -> bool:
    """Keeps a mutated scenario fast: small budgets and passages (the ranges themselves are
    checked by the corpus; here the point is what else a dict can hold)."""
    try:
        o = d["optimizer"]
        for k in ("max_evals", "quick_max_evals", "cma_runs", "ils_chains"):
            v = o.get(k, 0)
            if isinstance(v, (int, float)) and not isinstance(v, bool) and v > 4:
                return False
        for p in d["passage"].values():
            v = p.get("duration_s", 0)
            if isinstance(v, (int, float)) and not isinstance(v, bool) and v > 600:
                return False
        c = d.get("control", {})
        dt = c.get("dt_s", 2.0)
        if isinstance(dt, (int, float)) and not isinstance(dt, bool) and 0 < dt < 0.5:
            return False
    except (AttributeError, KeyError, TypeError):
        pass
    return True


BASE_SCENARIO = fast_scenario()


def test_the_fast_scenario_runs():
    r = shiproute.optimize(BASE_SCENARIO, base_dir=DATA, threads=1)
    assert len(r["cases"]) == 2
    assert all(math.isfinite(c["cost"]) for c in r["cases"])


@FUZZ
@given(mutated(BASE_SCENARIO))
def test_scenario_dicts(d):
    assume(cheap(d))
    try:
        r = shiproute.optimize(d, base_dir=DATA, threads=1)
    except ALLOWED:
        return
    for c in r["cases"]:
        assert math.isfinite(c["cost"]), c["name"]
        for k, a in c["trajectory"].items():
            if a.dtype.kind == "f":
                assert np.isfinite(a).all(), (c["name"], k)


# --- ship files -------------------------------------------------------------------------------


def toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False)
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{toml_key(k)} = {toml_value(x)}" for k, x in v.items()) + "}"
    raise TypeError(type(v))


def toml_key(k: str) -> str:
    return json.dumps(k, ensure_ascii=False)


def to_toml(d: dict, prefix: str = "") -> str:
    """A small TOML writer for the ship files' shapes (tables of scalars, arrays, tables)."""
    lines, tables = [], []
    for k, v in d.items():
        if isinstance(v, dict):
            tables.append((k, v))
        else:
            lines.append(f"{toml_key(k)} = {toml_value(v)}")
    out = "\n".join(lines) + "\n"
    for k, v in tables:
        name = f"{prefix}.{toml_key(k)}" if prefix else toml_key(k)
        out += f"\n[{name}]\n" + to_toml(v, name)
    return out


with open(ROOT / "ships" / "kvlcc2.toml", "rb") as f:
    BASE_SHIP = tomllib.load(f)


def test_the_toml_writer_round_trips_the_ship():
    assert tomllib.loads(to_toml(BASE_SHIP)) == BASE_SHIP


@FUZZ
@given(mutated(BASE_SHIP, allow_none=False), st.sampled_from(["full", "model"]))
def test_ship_files(tmp_path_factory, d, scale):
    path = tmp_path_factory.mktemp("ship") / "fuzz.toml"
    path.write_text(to_toml(d), encoding="utf-8")
    try:
        ship = shiproute.Ship(path, scale=scale)
        t = shiproute.simulate(ship, 60.0, dt_s=1.0, rudder_deg=20.0)
    except ALLOWED:
        return
    for k, a in t.items():
        assert np.isfinite(a).all(), k


# --- simulate's arrays ------------------------------------------------------------------------

dtypes = st.sampled_from([np.float64, np.float32, np.int64, np.int32, np.uint8, np.bool_])


@st.composite
def arrays(draw):
    dt = draw(dtypes)
    shape = draw(hnp.array_shapes(min_dims=0, max_dims=2, min_side=0, max_side=6))
    if np.issubdtype(dt, np.floating):
        elements = st.floats(allow_nan=True, allow_infinity=True, width=32 if dt == np.float32 else 64)
    else:
        elements = None
    a = draw(hnp.arrays(dt, shape, elements=elements))
    return draw(st.sampled_from([a, a.tolist()])) if shape else a


maybe = lambda s: st.one_of(st.none(), s)  # noqa: E731
num = st.one_of(finite, odd_float, st.floats(0.1, 50.0))


@FUZZ
@given(
    duration=st.one_of(any_float, st.floats(0.0, 300.0)),
    dt=st.one_of(any_float, st.floats(0.05, 5.0)),
    rudder=maybe(st.one_of(arrays(), num)),
    hold=maybe(num),
    times=maybe(arrays()),
    rpm=maybe(num),
    speed=maybe(num),
    heading=num,
    current=st.one_of(num, st.just(0.0)),
    current_to=num,
)
def test_simulate_arrays(duration, dt, rudder, hold, times, rpm, speed, heading, current, current_to):
    if all(math.isfinite(x) for x in (duration, dt)) and dt > 0:
        # Long but valid runs are slow, not wrong; beyond the step limit they are refused.
        assume(not (3000 < duration / dt <= 2e7))
    try:
        t = shiproute.simulate(
            "kvlcc2",
            duration,
            dt_s=dt,
            rudder_deg=rudder,
            hold_s=hold,
            times_s=times,
            rpm=rpm,
            speed_kn=speed,
            heading_deg=heading,
            current_kn=current,
            current_to_deg=current_to,
        )
    except ALLOWED:
        return
    for k, a in t.items():
        assert np.isfinite(a).all(), k


@pytest.mark.parametrize("bad", [np.array([np.nan]), np.zeros((0,)), np.zeros((2, 0))])
def test_simulate_bad_arrays_are_input_errors(bad):
    with pytest.raises(shiproute.InputError):
        shiproute.simulate("kvlcc2", 10.0, rudder_deg=bad, hold_s=1.0)


def test_orders_beyond_the_limit_saturate_even_when_huge():
    t = shiproute.simulate("kvlcc2", 10.0, rudder_deg=[1e308, -1e308], hold_s=5.0)
    # The order column records what was asked; the rudder itself stops at its limit.
    assert np.abs(t["rudder_deg"]).max() <= 35.0
    assert t["rudder_order_deg"][0] == 1e308

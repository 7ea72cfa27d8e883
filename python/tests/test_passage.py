"""`shiproute.Passage`: the passage objective of one case as a Python callable.

Its costs equal the ones `optimize` reports bit for bit (cost, cost_batch for 1 and 2
threads and any leading shape, simulate), and scipy can drive it: Powell from the helmsman's
schedule improves on it and its answer re-evaluates to the same cost.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import minimize

import shiproute

SMALL = Path(__file__).resolve().parent / "data" / "bosporus_small.toml"


@pytest.fixture(scope="module")
def rows():
    return shiproute.optimize(SMALL, threads=2)["cases"]


def test_costs_equal_the_optimize_rows(rows):
    for row in rows:
        p = shiproute.Passage(SMALL, row["name"])
        assert p.orders == len(row["rudder_schedule_deg"]) == 18
        assert p.rudder_max_deg == row["rudder_max_deg"]
        x = np.array(row["rudder_schedule_deg"])
        assert p.cost(x) == row["cost"]
        X = np.vstack([x, np.zeros(18), p.pilot_start()])
        c1 = p.cost_batch(X, threads=1)
        c2 = p.cost_batch(X, threads=2)
        assert c1.dtype == np.float64 and c1.shape == (3,)
        assert (c1 == c2).all()
        assert c1[0] == row["cost"]
        assert c1[1] == p.cost(np.zeros(18))
        s = p.simulate(x)
        assert s["cost"] == row["cost"]
        assert s["mean_abs_xte_m"] == row["mean_abs_xte_m"]
        assert s["trajectory"]["xte_m"].shape == s["trajectory"]["t_s"].shape


def test_cost_batch_takes_any_leading_shape():
    p = shiproute.Passage(SMALL, "N-ideal-20")
    rng = np.random.default_rng(5)
    X = rng.integers(-4, 5, size=(2, 3, 18)).astype(np.float64) * 5.0
    c = p.cost_batch(X, threads=2)
    assert c.shape == (2, 3) and c.dtype == np.float64
    flat = p.cost_batch(X.reshape(6, 18), threads=1)
    assert (c.reshape(6) == flat).all()
    assert c[1, 2] == p.cost(X[1, 2])
    # One schedule: a 0-d array; an empty batch keeps its leading shape.
    one = p.cost_batch(X[0, 0])
    assert one.shape == () and float(one) == p.cost(X[0, 0])
    assert p.cost_batch(np.zeros((0, 4, 18))).shape == (0, 4)
    # Non-contiguous views are read in their logical order.
    T = np.ascontiguousarray(X.transpose(1, 0, 2)).transpose(1, 0, 2)
    assert (p.cost_batch(T) == c).all()


def test_scipy_powell_drives_the_objective():
    p = shiproute.Passage(SMALL, "N-ideal-20")
    x0 = p.pilot_start()
    m = p.rudder_max_deg
    res = minimize(
        p.cost,
        x0,
        method="Powell",
        bounds=[(-m, m)] * p.orders,
        options={"maxfev": 400, "xtol": 1e-2, "ftol": 1e-6},
    )
    assert res.fun <= p.cost(x0)
    assert res.fun == p.cost(res.x)
    assert p.simulate(np.clip(res.x, -m, m))["cost"] == p.cost(np.clip(res.x, -m, m))


def test_bad_input_raises_input_error():
    with pytest.raises(shiproute.InputError, match="N-ideal-20"):
        shiproute.Passage(SMALL, "N-ideal-3")
    p = shiproute.Passage(SMALL, "N-ideal-20")
    with pytest.raises(shiproute.InputError, match=r"^invalid x = 2 orders: case N-ideal-20 needs 18 orders "):
        p.cost([0.0, 5.0])
    with pytest.raises(shiproute.InputError, match=r"^invalid x = 2 orders: case N-ideal-20 needs 18 orders "):
        p.simulate([0.0, 5.0])
    with pytest.raises(shiproute.InputError, match=r"^invalid x\[0\] = NaN: expected a finite order"):
        p.cost([float("nan")] * 18)
    with pytest.raises(shiproute.InputError, match=r"shape \(\.\.\., 18\)"):
        p.cost_batch(np.zeros((2, 3)))
    with pytest.raises(shiproute.InputError, match=r"shape \(\.\.\., 18\)"):
        p.cost_batch(np.zeros(()))
    bad = np.zeros((2, 3, 18))
    bad[1, 2, 5] = np.inf
    with pytest.raises(shiproute.InputError, match=r"^invalid X\[1, 2, 5\] = inf: expected a finite order"):
        p.cost_batch(bad)
    with pytest.raises(shiproute.InputError, match=r"^invalid x\[0\] = 90: expected a finite order"):
        p.simulate([90.0] + [0.0] * 17)


def test_orders_beyond_the_case_bound_are_input_errors():
    # An order beyond rudder_max_deg is not a schedule of the case: cost, cost_batch and
    # simulate refuse it as `shiproute evaluate --schedule` does, in the same words, and a NaN
    # or infinite order gets the same message (cost used to evaluate an order beyond the bound
    # as given, and the doors had two wordings). The bound itself is a valid order.
    p = shiproute.Passage(SMALL, "N-ideal-20")
    m = p.rudder_max_deg
    assert m == 20.0
    x = np.zeros(18)
    x[4], x[5] = m, -m
    assert np.isfinite(p.cost(x))
    assert p.simulate(x)["cost"] == p.cost(x)
    tail = "expected a finite order within ±20 deg, the rudder bound of case N-ideal-20"
    for v, shown in [(m + 0.5, "20.5"), (-21.0, "-21"), (np.nan, "NaN"), (np.inf, "inf"), (-np.inf, "-inf"), (1e300, "1e300")]:
        x[4] = v
        want = f"invalid x[4] = {shown}: {tail}"
        for door in (p.cost, p.simulate):
            with pytest.raises(shiproute.InputError) as e:
                door(x)
            assert str(e.value) == want, door
        X = np.zeros((2, 3, 18))
        X[1, 2, 7] = v
        with pytest.raises(shiproute.InputError) as e:
            p.cost_batch(X)
        assert str(e.value) == f"invalid X[1, 2, 7] = {shown}: {tail}"


def test_cost_batch_converts_integer_and_float32_arrays():
    # Integer and float32 schedules are converted to float64, as simulate converts them (they
    # used to be pyo3's two-line "type mismatch" TypeError).
    p = shiproute.Passage(SMALL, "N-ideal-20")
    X = np.random.default_rng(3).integers(-4, 5, size=(3, 18)) * 5
    want = p.cost_batch(X.astype(np.float64), threads=1)
    for dtype in (np.int64, np.int32, np.float32):
        got = p.cost_batch(X.astype(dtype), threads=1)
        assert got.dtype == np.float64 and (got == want).all(), dtype
    assert (p.cost_batch(X.tolist(), threads=1) == want).all()
    assert float(p.cost_batch(np.zeros(18, dtype=bool))) == p.cost(np.zeros(18))
    # A float32 that is not an integer is its float64 value.
    x32 = np.full(18, 2.1, dtype=np.float32)
    assert float(p.cost_batch(x32)) == p.cost(x32.astype(np.float64))
    with pytest.raises(TypeError, match=r"X \[deg\]: expected real numbers, got an array of dtype <U1"):
        p.cost_batch(np.array([["a"] * 18]))

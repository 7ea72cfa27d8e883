"""shiproute.turning_circles: the batch equals the single turns element by element, in input
order, for any number of threads, and names a bad element."""

from __future__ import annotations

import numpy as np
import pytest

import shiproute

KEYS = [
    "advance_L",
    "transfer_L",
    "tactical_diameter_L",
    "steady_diameter_L",
    "time_to_90_s",
    "time_to_180_s",
    "speed_loss_ratio",
    "propeller_rpm",
]


def test_batch_matches_single_turns_and_threads():
    ship = shiproute.Ship("kvlcc2", scale="model")
    rudder = np.array([35.0, -20.0, 15.0, -35.0])
    speed = np.array([2.5, 2.0, 3.0, 1.5])
    out = shiproute.turning_circles(ship, rudder_deg=rudder, speed_kn=speed, dt_s=0.3)
    assert sorted(out) == sorted(KEYS)
    for k in KEYS:
        assert isinstance(out[k], np.ndarray) and out[k].dtype == np.float64
        assert out[k].shape == (4,)
    for i, (d, v) in enumerate(zip(rudder, speed)):
        one = shiproute.turning_circle(
            ship, rudder_deg=abs(d), side="stbd" if d > 0 else "port", speed_kn=v, dt_s=0.3
        )
        for k in KEYS:
            assert out[k][i] == one[k], (k, i)
    for threads in (1, 2):
        again = shiproute.turning_circles(
            ship, rudder_deg=rudder, speed_kn=speed, dt_s=0.3, threads=threads
        )
        for k in KEYS:
            assert np.array_equal(again[k], out[k]), (k, threads)
    # A smaller rudder angle turns wider.
    assert out["tactical_diameter_L"][2] > out["tactical_diameter_L"][0]


def test_scalar_broadcast_and_default_speed():
    out = shiproute.turning_circles("kvlcc2", rudder_deg=[35.0, 25.0], scale="model", dt_s=0.3)
    ref = shiproute.turning_circle("kvlcc2", rudder_deg=25.0, scale="model", dt_s=0.3)
    assert out["advance_L"][1] == ref["advance_L"]
    out = shiproute.turning_circles("kvlcc2", rudder_deg=35.0, speed_kn=[2.0, 2.5], scale="model")
    assert out["advance_L"].shape == (2,)


@pytest.mark.parametrize(
    "kwargs, needle",
    [
        ({"rudder_deg": [35.0, 0.0]}, "rudder_deg[1]"),
        ({"rudder_deg": [35.0, 50.0]}, "rudder_deg[1]"),
        ({"rudder_deg": [35.0], "speed_kn": [-1.0]}, "speed_kn[0]"),
        ({"rudder_deg": [35.0, 20.0], "speed_kn": [2.0, 2.0, 2.0]}, "broadcast"),
        ({"rudder_deg": [np.nan]}, "not finite"),
        ({"rudder_deg": [35.0], "threads": 0}, "threads"),
    ],
)
def test_bad_input_is_an_input_error(kwargs, needle):
    with pytest.raises(shiproute.InputError, match=None) as e:
        shiproute.turning_circles("kvlcc2", scale="model", **kwargs)
    assert needle in str(e.value)

"""`shiproute.identify`: the report of `shiproute identify --json` for the same scenario (file or
dict), bit-identical for 1 and 2 threads, the same InputError messages as the CLI, the GIL
released during the fit."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

import shiproute
from test_gil import GIL_BUILD, Probe

if sys.version_info >= (3, 11):
    import tomllib
else:  # a test dependency for Python < 3.11 (pyproject [test] extra, python/ci.sh)
    import tomli as tomllib

SCENARIO = Path(__file__).resolve().parents[2] / "scenarios" / "kvlcc2_identify.toml"


def without_files(report: dict, also=()) -> dict:
    return {k: v for k, v in report.items() if k != "files" and k not in also}


@pytest.fixture(scope="module")
def report() -> dict:
    return shiproute.identify(SCENARIO, threads=1)


def test_matches_the_cli_and_the_truth(cli, report, tmp_path):
    out = cli.json("identify", str(SCENARIO), "--output", str(tmp_path / "cli"), "--threads", "2")
    assert without_files(out) == without_files(report)
    assert report["files"] == [], "nothing written without output"
    for c in report["coefficients"]:
        assert c["identifiable"], c
        assert abs(c["estimate"] - c["truth"]) <= 2.0 * c["std_error"], c
    held = [t for t in report["trials"] if t["role"] == "predict"]
    assert [t["name"] for t in held] == ["turn35_port", "zigzag10"]
    zz = held[1]
    for m, i in zip(zz["measured"]["overshoots_deg"][:2], zz["identified"]["indices"]["overshoots_deg"][:2]):
        assert abs(m - i) < 0.5


def test_dict_threads_and_output(report, tmp_path):
    raw = tomllib.loads(SCENARIO.read_text())
    two = shiproute.identify(raw, threads=2, output=tmp_path / "py")
    assert two["scenario"] == "<dict>"
    assert without_files(two, ["scenario"]) == without_files(report, ["scenario"])
    written = json.loads((tmp_path / "py" / "report.json").read_text())
    assert written == two
    assert (tmp_path / "py" / "kvlcc2-identified.toml").is_file()
    ship = shiproute.Ship(str(tmp_path / "py" / "kvlcc2-identified.toml"))
    assert ship.name == "kvlcc2-identified"


def test_input_errors_carry_the_cli_message(cli, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(SCENARIO.read_text().replace("position_sigma_m = 2.0", "position_sigma_m = -2.0"))
    code, message = cli.fail("identify", str(bad), "--output", str(tmp_path / "o"))
    assert code == 2
    with pytest.raises(shiproute.InputError) as e:
        shiproute.identify(bad)
    assert str(e.value) == message
    assert "sensors.position_sigma_m = -2" in message
    raw = tomllib.loads(SCENARIO.read_text())
    raw["free"][0]["name"] = "hull.nr"
    with pytest.raises(shiproute.InputError, match=r"<dict>: invalid free\[0\]\.name .*did you mean `hull.n_r`"):
        shiproute.identify(raw)
    with pytest.raises(shiproute.InputError, match="invalid threads = 0"):
        shiproute.identify(SCENARIO, threads=0)
    with pytest.raises(TypeError):
        shiproute.identify(3.5)


@pytest.mark.skipif(not GIL_BUILD, reason="free-threaded build: there is no GIL to hold")
def test_releases_the_gil():
    p = Probe()
    p.run(lambda: shiproute.identify(SCENARIO, threads=1))
    assert p.max_inside_seen == 1 and p.main_ticks >= 1

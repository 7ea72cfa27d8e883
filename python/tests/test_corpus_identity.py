"""One boundary, two doors: for every malformed file of tests/corpus/ the CLI's stderr line
(after `error: `) and the Python InputError message are the same string, line:column and
"did you mean" included, and the CLI exits with 2.

Scenario files run as `shiproute optimize FILE`, `shiproute.optimize(FILE)` and
`shiproute.Passage(FILE, case)` (the same located loader, `passage::load`), ship files as
`shiproute maneuver turning --ship FILE` and `shiproute.Ship(FILE)`, wheel-over planner files
as `shiproute wop FILE` and `shiproute.wop_plan(FILE)`, envelopes as `shiproute envelope FILE`,
`shiproute.envelope(FILE)` and `shiproute.EnvelopeSweep(FILE)`, routing scenarios as
`shiproute route FILE --quick` and `shiproute.route(FILE, quick=True)`.
"""

from __future__ import annotations

import pytest

import shiproute

from conftest import REPO_ROOT

CORPUS = REPO_ROOT / "tests" / "corpus"
SCENARIOS = sorted((CORPUS / "scenario").glob("*.toml"))
SHIPS = sorted((CORPUS / "ship").glob("*.toml"))
WOPS = sorted((CORPUS / "wop").glob("*.toml"))
ENVELOPES = sorted((CORPUS / "envelope").glob("*.toml"))
ROUTES = sorted((CORPUS / "route").glob("*.toml"))


def test_corpus_is_there():
    assert len(SCENARIOS) + len(SHIPS) >= 25
    assert len(WOPS) >= 5
    assert len(ENVELOPES) >= 7
    assert len(ROUTES) >= 3


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.name)
def test_scenario_message_is_the_cli_message(cli, tmp_path, path):
    code, message = cli.fail(
        "optimize", str(path), "--quiet", "--no-mcap", "--output", str(tmp_path)
    )
    assert code == 2, message
    with pytest.raises(shiproute.InputError) as info:
        shiproute.optimize(str(path))
    assert str(info.value) == message
    # The objective of one case loads the file through the same door: the scenario is
    # rejected before the case is looked up.
    with pytest.raises(shiproute.InputError) as info:
        shiproute.Passage(str(path), "N-ideal-35")
    assert str(info.value) == message


@pytest.mark.parametrize("path", SHIPS, ids=lambda p: p.name)
def test_ship_message_is_the_cli_message(cli, path):
    code, message = cli.fail("maneuver", "turning", "--ship", str(path))
    assert code == 2, message
    with pytest.raises(shiproute.InputError) as info:
        shiproute.Ship(str(path))
    assert str(info.value) == message


@pytest.mark.parametrize("path", WOPS, ids=lambda p: p.name)
def test_wop_message_is_the_cli_message(cli, path):
    code, message = cli.fail("wop", str(path))
    assert code == 2, message
    with pytest.raises(shiproute.InputError) as info:
        shiproute.wop_plan(str(path))
    assert str(info.value) == message


@pytest.mark.parametrize("path", ENVELOPES, ids=lambda p: p.name)
def test_envelope_message_is_the_cli_message(cli, tmp_path, path):
    code, message = cli.fail(
        "envelope", str(path), "--quiet", "--no-mcap", "--output", str(tmp_path)
    )
    assert code == 2, message
    with pytest.raises(shiproute.InputError) as info:
        shiproute.envelope(str(path), output=str(tmp_path), mcap=False)
    assert str(info.value) == message
    # The distributed door loads the envelope through the same loader.
    with pytest.raises(shiproute.InputError) as info:
        shiproute.EnvelopeSweep(str(path))
    assert str(info.value) == message
    assert not any(tmp_path.iterdir())


@pytest.mark.parametrize("path", ROUTES, ids=lambda p: p.name)
def test_route_message_is_the_cli_message(cli, tmp_path, path):
    code, message = cli.fail(
        "route", str(path), "--quick", "--quiet", "--no-mcap", "--output", str(tmp_path)
    )
    assert code == 2, message
    with pytest.raises(shiproute.InputError) as info:
        shiproute.route(str(path), quick=True)
    assert str(info.value) == message

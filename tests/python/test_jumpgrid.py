# footlab.jumpgrid against `footlab reduce 3sat-jumpgrid` and `footlab jumpgrid solve --json`.
import json

import footlab
import pytest
from conftest import EXAMPLES, cli_error, cli_json, without

J = footlab.jumpgrid
FORMULA = EXAMPLES / "formula.cnf"
TIMING = ("raster_seconds", "search_seconds", "cells_per_second")


@pytest.fixture(scope="module")
def instance(tmp_path_factory):
    path = tmp_path_factory.mktemp("jumpgrid") / "instance.json"
    summary = cli_json("reduce", "3sat-jumpgrid", FORMULA, "-o", path, "--json")
    return path, summary


def test_from_3sat_matches_the_reduction(instance):
    path, summary = instance
    got = J.from_3sat(FORMULA)
    assert got["instance"] == json.loads(path.read_text())
    assert without(got, "instance") == without(summary, "instance", "formula")
    # the DIMACS text itself gives the same instance
    assert J.from_3sat(FORMULA.read_text())["instance"] == got["instance"]


def test_solve_matches_the_cli(instance):
    path, _ = instance
    cli = cli_json("jumpgrid", "solve", path, "--json")
    for source in (path, json.loads(path.read_text())):
        got = J.solve(source)
        assert without(got, *TIMING) == without(cli, "instance", *TIMING)
    assert got["path_checked"] and got["jumps"] == got["ref"]  # the formula is satisfiable: jumps = ref
    queue = J.solve(path, solver="queue")
    assert queue["jumps"] == got["jumps"]


def test_errors_have_the_clis_messages(instance, tmp_path):
    path, _ = instance
    expected = cli_error("jumpgrid", "solve", path, "--solver", "dfs")
    with pytest.raises(ValueError) as e:
        J.solve(path, solver="dfs")
    assert str(e.value) == expected
    bad = tmp_path / "bad.cnf"
    bad.write_text("p cnf 2 1\n1 2 0\n")
    expected = cli_error("reduce", "3sat-jumpgrid", bad, "-o", tmp_path / "x.json")
    with pytest.raises(ValueError) as e:
        J.from_3sat(bad)
    assert str(e.value) == expected

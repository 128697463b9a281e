# footlab.claims against `footlab reproduce --list` and the claims.json of `footlab reproduce`.
import json

import footlab
import pytest
from conftest import cli_error, run_cli, without

CLAIM = "thm-2.2.1"  # a claim of Chapter 2 that runs in seconds at quick scale


def test_list_matches_the_cli():
    listed = [line.split("\t") for line in run_cli("reproduce", "--list").stdout.splitlines()]
    got = footlab.claims.list()
    assert [(c["id"], c["reference"], c["title"]) for c in got] == [tuple(row) for row in listed]
    assert all(c["thesis"] for c in got)


def test_reproduce_one_claim_matches_claims_json(tmp_path):
    ids = [c["id"] for c in footlab.claims.list()]
    claim = CLAIM if CLAIM in ids else ids[0]
    got = footlab.claims.reproduce(only=[claim], scale="quick", jobs=1, out=tmp_path / "py")
    run_cli("reproduce", "--only", claim, "--scale", "quick", "--jobs", 1, "--quiet", "--out", tmp_path / "cli")
    cli = json.loads((tmp_path / "cli" / "claims.json").read_text())
    assert got == json.loads((tmp_path / "py" / "claims.json").read_text())
    timing = ("seconds", "time_s", "generated", "out")
    assert [c["id"] for c in got["claims"]] == [claim]
    assert without(got, *timing)["claims"][0]["verdict"] == without(cli, *timing)["claims"][0]["verdict"]


def test_unknown_claim_has_the_clis_message():
    expected = cli_error("reproduce", "--only", "no-such-claim", "--list")
    with pytest.raises(ValueError) as e:
        footlab.claims.reproduce(only=["no-such-claim"])
    assert str(e.value) == expected

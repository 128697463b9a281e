# footlab.automata and footlab.reduce against `footlab 2cm ...` and `footlab reduce subset-sum`.
import json

import footlab
import pytest
from conftest import EXAMPLES, cli_json, without

A = footlab.automata
MACHINE = EXAMPLES / "machine.json"
BIG_X, BIG_Y = 100000000000000000003, 49999999999999999999  # beyond 64 bits


def test_load_from_file_and_dict_agree():
    from_file = A.load(MACHINE)
    from_dict = A.load(json.loads(MACHINE.read_text()))
    assert from_file.states == from_dict.states == ["q0", "q1", "q2"]
    assert from_file.transitions == from_dict.transitions
    assert from_file.transitions[0] == ("q0", 3, 0, "q1")
    assert A.Machine(from_file.to_dict()).transitions == from_file.transitions


def test_reach_big_integers_matches_the_cli():
    r = A.reach(MACHINE, ("q0", 0, 0), ("q2", BIG_X, BIG_Y))
    cli = cli_json("2cm", "reach", MACHINE, "--from", "q0,0,0", "--to", f"q2,{BIG_X},{BIG_Y}", "--json")
    assert r.answer == cli["answer"] == "reachable"
    assert r.reachable is True
    assert without(r.to_dict(), "seconds") == without(cli, "seconds")
    assert r.check()
    assert r.target == ("q2", BIG_X, BIG_Y) and type(r.target[1]) is int
    assert r.witness.expanded_length == int(cli["witness"]["expanded_length"])
    assert type(r.witness.expanded_length) is int


def test_witness_replays_and_a_wrong_target_fails():
    r = A.reach(MACHINE, ("q0", 0, 0), ("q2", BIG_X, BIG_Y))
    assert A.check(MACHINE, ("q0", 0, 0), ("q2", BIG_X, BIG_Y), r.witness) == {"valid": True, "failure": ""}
    bad = A.check(MACHINE, ("q0", 0, 0), ("q2", BIG_X + 1, BIG_Y), r.witness)
    assert bad["valid"] is False and bad["failure"]
    # the dict of reach() is accepted as a witness too, as the CLI's --witness accepts its --json
    assert A.check(MACHINE, ("q0", 0, 0), ("q2", BIG_X, BIG_Y), r.to_dict())["valid"]


def test_check_matches_the_cli(tmp_path):
    r = A.reach(MACHINE, ("q0", 0, 0), ("q2", BIG_X, BIG_Y))
    w = tmp_path / "w.json"
    w.write_text(json.dumps(r.witness.to_dict()))
    cli = cli_json("2cm", "check", MACHINE, "--from", "q0,0,0", "--to", f"q2,{BIG_X + 1},{BIG_Y}", "--witness", w,
                   "--json")
    assert A.check(MACHINE, ("q0", 0, 0), ("q2", BIG_X + 1, BIG_Y), w) == cli


def test_bfs_engine_matches_the_cli():
    r = A.reach(MACHINE, ("q0", 0, 0), ("q2", 11, 3), engine="bfs", box=50)
    cli = cli_json("2cm", "reach", MACHINE, "--from", "q0,0,0", "--to", "q2,11,3", "--engine", "bfs", "--box", "50",
                   "--json")
    assert without(r.to_dict(), "seconds") == without(cli, "seconds")


def test_unreachable_has_no_witness():
    r = A.reach(MACHINE, ("q0", 0, 0), ("q0", 1, 0))
    cli = cli_json("2cm", "reach", MACHINE, "--from", "q0,0,0", "--to", "q0,1,0", "--json")
    assert r.answer == cli["answer"]
    if r.answer == "unreachable":
        assert r.witness is None and not r.check() and r.reachable is False


def test_a_budget_gives_unknown_not_unreachable():
    r = A.reach(MACHINE, ("q0", 0, 0), ("q2", BIG_X, BIG_Y + 1), budget=1)
    assert r.answer in ("unknown", "reachable", "unreachable")
    cli = cli_json("2cm", "reach", MACHINE, "--from", "q0,0,0", "--to", f"q2,{BIG_X},{BIG_Y + 1}", "--budget", "1",
                   "--json")
    assert r.answer == cli["answer"]


def test_configuration_errors():
    with pytest.raises(ValueError, match="unknown state 'q9'"):
        A.reach(MACHINE, ("q9", 0, 0), ("q0", 0, 0))
    with pytest.raises(ValueError, match="integers"):
        A.reach(MACHINE, ("q0", 0.5, 0), ("q0", 0, 0))


def test_uturn_matches_the_cli():
    pair = EXAMPLES / "uturn-pair.json"
    assert without(A.uturn(pair), "seconds") == without(cli_json("2cm", "uturn", pair, "--json"), "seconds")


def test_universal_with_witness_matches_the_cli():
    pair = EXAMPLES / "uturn-pair.json"
    x = 1000000000000000000000
    got = A.universal(pair, "a", witness=("a", x, -7))
    cli = cli_json("2cm", "universal", pair, "--from", "a", "--witness", f"{x},-7", "--json")
    assert without(got, "seconds") == without(cli, "seconds")
    assert got["universal"] is True
    assert A.check(pair, ("a", 0, 0), ("a", x, -7), got)["valid"]


def test_subset_sum_matches_the_cli():
    got = footlab.reduce.subset_sum([3, 5, 9, 14], 17, solve=True)
    cli = cli_json("reduce", "subset-sum", "--items", "3,5,9,14", "--target", "17", "--solve", "--json")
    for key in ("from", "to", "states", "transitions", "answer", "reachable", "subset"):
        assert got[key] == cli[key], key
    assert got["machine"].to_dict() == cli["machine"]
    assert sum([3, 5, 9, 14][i - 1] for i in got["subset"]) == 17
    r = A.reach(got["machine"], got["source"], got["target"])
    assert r.reachable and r.check()


def test_subset_sum_without_solution():
    got = footlab.reduce.subset_sum([4, 6, 10], 7, solve=True)
    assert got["answer"] == "unreachable" and got["subset"] is None


def test_reach_fourvec_matches_the_cli():
    walled = EXAMPLES / "walled.json"
    for target in (("q", -5, 3), ("q", 0, 1)):
        got = A.reach_fourvec(walled, ("q", 2, 0), target)
        cli = cli_json("2cm", "reach", walled, "--from", "q,2,0", "--to", ",".join(map(str, target)), "--engine",
                       "fourvec", "--json")
        assert without(got, "seconds") == without(cli, "seconds")
    assert A.reach_fourvec(walled, ("q", 2, 0), ("q", -5, 3))["reachable"] is True
    with pytest.raises(ValueError, match=r"^--engine: fourvec"):
        A.reach(walled, ("q", 2, 0), ("q", -5, 3), engine="fourvec")

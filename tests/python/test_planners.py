# footlab.planners against `footlab plan discrete|continuous` and `footlab replan`, with the GIL
# released (two threads plan at once) and Ctrl-C reaching the planners' termination condition.
import _thread
import json
import threading
import time

import numpy as np
import footlab
import pytest
from conftest import EXAMPLES, cli_error, cli_json, run_cli, without

P = footlab.planners
SETUP2 = EXAMPLES / "setup2-local-minimum.json"
ROOM = EXAMPLES / "room.json"
PLAN_TIMING = ("time_s", "time_first_s")


def test_plan_discrete_matches_the_cli():
    got = P.plan_discrete(SETUP2, planner="rrt", seed=11, time_limit=20, jobs=1)
    cli = cli_json("plan", "discrete", SETUP2, "--planner", "rrt", "--seed", 11, "--time-limit", 20, "--jobs", 1,
                   "--json")
    assert got["found"] and cli["found"]
    assert without(got, *PLAN_TIMING) == without(cli, *PLAN_TIMING)


def test_astar_with_lowered_swings_matches_the_cli():
    args = dict(planner="astar", iterations=20000, time_limit=60, heuristic="euclidean", lower_swings=True, jobs=1)
    got = P.plan_discrete(SETUP2, **args)
    cli = cli_json("plan", "discrete", SETUP2, "--planner", "astar", "--iterations", 20000, "--time-limit", 60,
                   "--heuristic", "euclidean", "--lower-swings", "--jobs", 1, "--json")
    assert without(got, *PLAN_TIMING) == without(cli, *PLAN_TIMING)


def test_plan_discrete_from_a_dict_and_errors():
    env = json.loads(SETUP2.read_text())
    got = P.plan_discrete(env, planner="rrt", seed=11, time_limit=20, jobs=1)
    again = P.plan_discrete(SETUP2, planner="rrt", seed=11, time_limit=20, jobs=1)
    assert without(got, *PLAN_TIMING) == without(again, *PLAN_TIMING)
    for flags, kwargs in ((("--planner", "dijkstra"), dict(planner="dijkstra")),
                          (("--heuristic", "manhattan"), dict(heuristic="manhattan")),
                          (("--time-limit", 0), dict(time_limit=0)),
                          (("--collision", "mesh"), dict(collision="mesh"))):
        expected = cli_error("plan", "discrete", SETUP2, *flags)
        with pytest.raises(ValueError) as e:
            P.plan_discrete(SETUP2, **kwargs)
        assert str(e.value) == expected
    with pytest.raises(ValueError, match=r"^env: "):
        P.plan_discrete({**env, "goal": {"x": 40, "y": 0, "radius": 0.2}})


def compare_motion(got, traj):
    """The motion dict of plan_motion against the CLI's TRAJ.csv and its TRAJ.json."""
    doc = json.loads(traj.with_suffix(".json").read_text())
    for key, value in without(doc, "csv").items():
        assert got[key] == value, key
    header = traj.read_text().splitlines()[0].split(",")
    table = np.loadtxt(traj, delimiter=",", skiprows=1)
    for i, name in enumerate(header):
        np.testing.assert_allclose(got[name], table[:, i], rtol=1e-12, atol=1e-15, err_msg=name)


@pytest.mark.parametrize("generator", ["halfstep", "preview"])
def test_plan_motion_matches_the_clis_traj(tmp_path, generator):
    plan = tmp_path / "plan.json"
    traj = tmp_path / "motion.csv"  # TRAJ.json beside it: motion.json
    out = run_cli("plan", "discrete", SETUP2, "--seed", 11, "--time-limit", 20, "--jobs", 1, "--lower-swings", "-o",
                  plan, "--traj", traj, "--generator", generator).stdout
    got = P.plan_motion(SETUP2, plan, generator=generator)
    assert got["summary"] == out.strip().splitlines()[-1]
    if got.get("scene_clear", True) is False:
        assert not traj.exists() and "not written" in got["summary"]
        return
    assert got["frame"] == "scene"
    compare_motion(got, traj)


def test_plan_motion_errors():
    with pytest.raises(ValueError) as e:
        P.plan_motion(SETUP2, {"found": False}, generator="spline")
    assert str(e.value) == cli_error("plan", "discrete", SETUP2, "--generator", "spline")


def test_two_threads_plan_at_once():
    # Each plan takes the GIL back only to return: two threads overlap, and their plans are those of
    # one thread at a time (the same seed gives the same plan).
    alone = P.plan_discrete(SETUP2, planner="rrt", seed=3, time_limit=20, jobs=1)
    results, spans = {}, {}

    def plan(name):
        t0 = time.monotonic()
        results[name] = P.plan_discrete(SETUP2, planner="rrt", seed=3, time_limit=20, jobs=1)
        spans[name] = (t0, time.monotonic())

    threads = [threading.Thread(target=plan, args=(n,)) for n in ("a", "b")]
    ticks = 0
    for t in threads:
        t.start()
    while any(t.is_alive() for t in threads):
        ticks += 1  # the main thread runs Python while both plan
        time.sleep(0.001)
    for t in threads:
        t.join()
    assert without(results["a"], *PLAN_TIMING) == without(results["b"], *PLAN_TIMING) == without(alone, *PLAN_TIMING)
    (a0, a1), (b0, b1) = spans["a"], spans["b"]
    assert a0 < b1 and b0 < a1  # the two calls overlapped in time
    assert ticks > 10


def test_ctrl_c_interrupts_a_long_plan():
    # A* with a tiny lattice cell has far more states than it can expand in 600 s; a simulated
    # Ctrl-C once the search runs must end the call long before its time limit.
    timer = threading.Timer(0.5, _thread.interrupt_main)
    t0 = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        P.plan_discrete(SETUP2, planner="astar", time_limit=600, cell_xy=0.001, cell_theta=0.5, jobs=1)
    assert time.monotonic() - t0 < 300


def test_plan_continuous_matches_the_cli():
    timing = ("time_s", "phase_times_s")
    got = P.plan_continuous(ROOM, planner="rrtconnect", seed=5, time_limit=5)
    cli = cli_json("plan", "continuous", ROOM, "--planner", "rrtconnect", "--seed", 5, "--time-limit", 5, "--json")
    assert got["found"] and without(got, *timing) == without(cli, *timing)
    expected = cli_error("plan", "continuous", ROOM, "--resolution", 2)
    with pytest.raises(ValueError) as e:
        P.plan_continuous(ROOM, resolution=2)
    assert str(e.value) == expected


def test_plan_continuous_motion_matches_the_clis_traj(tmp_path):
    traj = tmp_path / "traj.csv"
    cli = cli_json("plan", "continuous", ROOM, "--seed", 5, "--traj", traj, "--json")
    got = P.plan_continuous(ROOM, seed=5, motion=True)
    assert got["motion"]["samples"] == cli["traj"]["samples"]
    table = np.loadtxt(traj, delimiter=",", skiprows=1)
    header = traj.read_text().splitlines()[0].split(",")
    for i, name in enumerate(header):
        np.testing.assert_allclose(got["motion"][name], table[:, i], rtol=1e-12, atol=1e-15, err_msg=name)


def test_replan_matches_the_cli(tmp_path):
    scenario = EXAMPLES / "replan-bar.json"
    got = P.replan(scenario, seed=2, jobs=1)
    out = tmp_path / "run.csv"
    run_cli("replan", scenario, "--seed", 2, "--jobs", 1, "-o", out)
    cli = json.loads(out.with_suffix(".json").read_text())
    assert got["clock"] == "simulated" and got["reached_goal"] == cli["reached_goal"]
    assert without(got, "wall_s") == without(cli, "wall_s")

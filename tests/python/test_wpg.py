# footlab.wpg against `footlab wpg sequence|step`.
import csv
import json

import numpy as np
import footlab
import pytest
from conftest import EXAMPLES, cli_error, cli_json, run_cli, without

WALK = EXAMPLES / "walk.json"


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return {name: np.array([float(r[i]) for r in rows[1:]]) for i, name in enumerate(rows[0])}


@pytest.mark.parametrize("generator,smooth", [("halfstep", False), ("halfstep", True), ("preview", False)])
def test_sequence_matches_traj_csv_and_json(tmp_path, generator, smooth):
    steps = json.loads(WALK.read_text())
    got = footlab.wpg.sequence(np.array(steps["steps"]), steps["first_support"], generator=generator, smooth=smooth)
    out = tmp_path / "walk.csv"
    run_cli("wpg", "sequence", WALK, "-o", out, "--generator", generator, *(["--smooth"] if smooth else []))
    columns = read_csv(out)
    for name, values in columns.items():
        assert isinstance(got[name], np.ndarray) and got[name].dtype == np.float64
        np.testing.assert_allclose(got[name], values, rtol=1e-12, atol=1e-15, err_msg=name)
    traj = json.loads(out.with_suffix(".json").read_text())
    fields = {k: v for k, v in got.items() if k not in columns}
    assert fields == without(traj, "csv")
    assert got["generator"] == generator and got["checks"] == traj["checks"]
    if generator == "halfstep":
        assert got["z_c"] == traj["z_c"] and got["smoothed"] is smooth


def test_preview_timing_and_its_errors():
    slow = footlab.wpg.sequence(WALK, generator="preview", single_support=1.5)
    fast = footlab.wpg.sequence(WALK, generator="preview")
    assert slow["duration_s"] > fast["duration_s"]
    for flags, kwargs in ((("--generator", "preview", "--smooth"), dict(generator="preview", smooth=True)),
                          (("--generator", "spline"), dict(generator="spline")),
                          (("--double-support", 0), dict(double_support=0))):
        expected = cli_error("wpg", "sequence", WALK, "-o", "unused.csv", *flags)
        with pytest.raises(ValueError) as e:
            footlab.wpg.sequence(WALK, **kwargs)
        assert str(e.value) == expected


def test_sequence_from_a_steps_file_equals_the_array_form():
    a = footlab.wpg.sequence(WALK)
    b = footlab.wpg.sequence(json.loads(WALK.read_text())["steps"], "left")
    np.testing.assert_array_equal(a["zmp_x"], b["zmp_x"])


def test_sequence_rejects_a_bad_angle_like_the_cli(tmp_path):
    bad = tmp_path / "steps.json"
    bad.write_text('{"first_support": "left", "steps": [[0.2, -0.19, 200]]}')
    expected = cli_error("wpg", "sequence", bad, "-o", tmp_path / "x.csv")
    with pytest.raises(ValueError) as e:
        footlab.wpg.sequence(bad)
    assert str(e.value) == expected
    with pytest.raises(ValueError, match=r"^steps: steps\[0\]\[2\]: theta_deg"):
        footlab.wpg.sequence([[0.2, -0.19, 200]], "left")


def test_step_matches_the_cli():
    got = footlab.wpg.step(0.2, -0.19, 10)
    cli = cli_json("wpg", "step", "--step", "0.2,-0.19,10", "--json")
    assert got == cli
    assert got["f_sigma"] == min(t["term"] for t in got["terms"].values())


def test_step_support_side_error():
    expected = cli_error("wpg", "step", "--step", "0.2,-0.19,10", "--support", "middle")
    with pytest.raises(ValueError) as e:
        footlab.wpg.step(0.2, -0.19, 10, support="middle")
    assert str(e.value) == expected

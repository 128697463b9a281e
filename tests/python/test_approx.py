# footlab.approx against `footlab approx eval` and `footlab swept query`.
import numpy as np
import footlab
import pytest
from conftest import cli_error, cli_json, run_cli

DISC = "0.5 - sqrt(x1^2 + x2^2)"


@pytest.fixture(scope="module")
def disc(tmp_path_factory):
    path = tmp_path_factory.mktemp("approx") / "disc.bin"
    run_cli("approx", "build", "--function", DISC, "--box", "-1,1,-1,1", "--samples", "2000", "--seed", "3", "-o", path)
    return path


def test_evaluate_matches_approx_eval(disc, tmp_path):
    rng = np.random.default_rng(5)
    points = rng.uniform(-1, 1, size=(500, 2))
    file = tmp_path / "points.txt"
    np.savetxt(file, points, fmt="%.17g")
    cli = np.array([float(v) for v in run_cli("approx", "eval", disc, "--points", file).stdout.split()])
    a = footlab.approx.load(disc)
    assert a.dimension == 2
    got = a.evaluate(points)
    assert got.shape == (500,) and got.dtype == np.float64
    np.testing.assert_allclose(got, cli, rtol=1e-12, atol=1e-14)
    # one point gives a float; a non-contiguous or integer array is converted, not refused
    assert a.evaluate(points[3]) == got[3]
    np.testing.assert_array_equal(a(np.asfortranarray(points)), got)
    # the approximation has learnt the disc's sign away from its boundary
    far = np.abs(0.5 - np.hypot(points[:, 0], points[:, 1])) > 0.2
    assert np.all(np.sign(got[far]) == np.sign(0.5 - np.hypot(points[far, 0], points[far, 1])))


def test_wrong_width_is_an_input_error(disc):
    with pytest.raises(ValueError, match=r"^points: expected an \(N, 2\) array"):
        footlab.approx.load(disc).evaluate(np.zeros((4, 3)))


def test_a_foreign_file_has_the_clis_message(tmp_path):
    bad = tmp_path / "bad.bin"
    bad.write_bytes(b"not an approximation")
    points = tmp_path / "p.txt"
    points.write_text("0 0\n")
    expected = cli_error("approx", "eval", bad, "--points", points)
    with pytest.raises(ValueError) as e:
        footlab.approx.load(bad)
    assert str(e.value) == expected


def test_swept_volume_value_matches_swept_query(tmp_path):
    swept = tmp_path / "swept.bin"
    run_cli("swept", "build", "--coarse", "--no-mesh", "-o", swept)
    v = footlab.approx.SweptVolumes(swept)
    points = np.array([[0.1, -0.1, 0.05], [0.3, 0.2, 0.3], [0.0, 0.0, 0.5], [0.1, -0.19, 0.1]])
    file = tmp_path / "points.txt"
    np.savetxt(file, points, fmt="%.17g")
    for support in ("left", "right"):
        cli = cli_json("swept", "query", swept, "--transition", 5, "--points", file, "--support", support, "--json")
        got = v.value(5, points, support=support)
        np.testing.assert_allclose(got, [p["value"] for p in cli["points"]], rtol=1e-12, atol=1e-14)
        assert list(v.transition(5, support)) == pytest.approx(cli["step"])
    assert len(v) > 5

# footlab.bounds against `footlab bounds leg|hausdorff --json`: Theorems 4.3.1 and 4.3.2,
# one answer as the CLI's document, and vectorised over arrays.
import numpy as np
import footlab
import pytest
from conftest import cli_error, cli_json

B = footlab.bounds


def test_leg_report_matches_the_cli():
    got = B.leg_report(0.01, 0.02)
    assert got == cli_json("bounds", "leg", "--dL", 0.01, "--dtheta", 0.02, "--json")
    printed = B.leg_report(0.01, 0.02, variant="printed", params={"r_T": 0.3})
    cli = cli_json("bounds", "leg", "--dL", 0.01, "--dtheta", 0.02, "--variant", "printed", "--param", "r_T=0.3", "--json")
    assert printed == cli and printed["parameters"]["r_T"] == 0.3


def test_leg_is_vectorised_and_equals_the_clis_bounds():
    dL = np.array([0.0, 0.01, 0.05, 0.2])
    dtheta = np.array([[0.0], [0.02], [0.3]])  # broadcast to (3, 4)
    got = B.leg(dL, dtheta)
    assert got.shape == (3, 4) and got.dtype == np.float64
    for i in (0, 2):
        for j in (1, 3):
            cli = cli_json("bounds", "leg", "--dL", dL[j], "--dtheta", dtheta[i, 0], "--json")
            if cli["valid"]:
                assert got[i, j] == cli["bound"]
            else:
                assert np.isnan(got[i, j])
    assert B.leg(0.01, 0.02) == B.leg_report(0.01, 0.02)["bound"]
    # B grows with ||dL|| where the proof's assumptions hold (Theorem 4.3.1 bounds a displacement)
    valid = got[1][~np.isnan(got[1])]
    assert len(valid) >= 3 and np.all(np.diff(valid) > 0)


def test_hausdorff_matches_the_cli():
    got = B.hausdorff_report(0.01, 0.0, 0.05)
    assert got == cli_json("bounds", "hausdorff", "--dx", 0.01, "--dy", 0, "--dtheta", 0.05, "--json")
    values = B.hausdorff(np.array([0.01, 0.02]), 0.0, np.array([0.05, 0.05]))
    assert values[0] == got["bound"]
    assert values[1] == cli_json("bounds", "hausdorff", "--dx", 0.02, "--dy", 0, "--dtheta", 0.05, "--json")["bound"]


def test_bad_arguments_have_the_clis_messages():
    expected = cli_error("bounds", "leg", "--dL", -1, "--dtheta", 0)
    with pytest.raises(ValueError) as e:
        B.leg(np.array([0.1, -1.0]), 0.0)
    assert str(e.value) == expected
    with pytest.raises(ValueError) as e:
        B.leg_report(-1, 0)
    assert str(e.value) == expected
    expected = cli_error("bounds", "leg", "--dL", 0.1, "--dtheta", 0, "--variant", "loose")
    with pytest.raises(ValueError) as e:
        B.leg(0.1, 0.0, variant="loose")
    assert str(e.value) == expected
    expected = cli_error("bounds", "leg", "--dL", 0.1, "--dtheta", 0, "--param", "r_Z=1")
    with pytest.raises(ValueError) as e:
        B.leg(0.1, 0.0, params={"r_Z": 1})
    assert str(e.value) == expected
    with pytest.raises(ValueError, match=r"^--dtheta: must be a finite number"):
        B.hausdorff(0.0, 0.0, np.inf)

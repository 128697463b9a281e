# Bad input raises footlab.InputError, a ValueError with the CLI's one-line message.
import footlab
import pytest
from conftest import EXAMPLES, cli_error


def test_missing_file_has_the_clis_message(tmp_path):
    missing = tmp_path / "absent.json"
    expected = cli_error("2cm", "reach", missing, "--from", "q0,0,0", "--to", "q0,0,0")
    with pytest.raises(ValueError) as e:
        footlab.automata.load(missing)
    assert str(e.value) == expected
    assert isinstance(e.value, footlab.InputError)


def test_malformed_machine_names_the_field(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"states": ["q0"], "transitions": [["q0", "1.5", "0", "q0"]]}')
    expected = cli_error("2cm", "reach", bad, "--from", "q0,0,0", "--to", "q0,1,0")
    with pytest.raises(ValueError) as e:
        footlab.automata.reach(bad, ("q0", 0, 0), ("q0", 1, 0))
    assert str(e.value) == expected
    assert "transitions[0]" in str(e.value)


def test_unknown_engine_is_the_clis_flag_error():
    expected = cli_error("2cm", "reach", EXAMPLES / "machine.json", "--from", "q0,0,0", "--to", "q2,11,3",
                         "--engine", "dfs")
    with pytest.raises(ValueError) as e:
        footlab.automata.reach(EXAMPLES / "machine.json", ("q0", 0, 0), ("q2", 11, 3), engine="dfs")
    assert str(e.value) == expected


def test_a_dict_names_itself_in_errors():
    with pytest.raises(ValueError, match=r"^machine: "):
        footlab.automata.load({"states": ["a"], "transitions": [["a", "1", "0", "b"]]})

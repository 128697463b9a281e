# The pytest suite of the footlab Python module (python/), run by CTest as `python_bindings`
# with PYTHONPATH=<build>/python, FOOTLAB_CLI=<build>/footlab, FOOTLAB_SOURCE_DIR=<checkout>.
# Each binding is compared with the CLI's answer on the same input.
import json
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("FOOTLAB_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
CLI = os.environ.get("FOOTLAB_CLI", str(SOURCE / "build" / "footlab"))
EXAMPLES = SOURCE / "examples"


def run_cli(*args, expect=0):
    """The CLI's (returncode, stdout, stderr) on `args`; asserts the exit code."""
    p = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    assert p.returncode == expect, (args, p.returncode, p.stderr)
    return p


def cli_json(*args):
    return json.loads(run_cli(*args).stdout)


def cli_error(*args):
    """The message of the CLI's one error line, after "footlab: error: "."""
    p = run_cli(*args, expect=2)
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("footlab: error: "), p.stderr
    return lines[0][len("footlab: error: "):]


def without(d, *keys):
    """`d` without the timing fields `keys` (at any depth)."""
    if isinstance(d, dict):
        return {k: without(v, *keys) for k, v in d.items() if k not in keys}
    if isinstance(d, list):
        return [without(v, *keys) for v in d]
    return d


@pytest.fixture
def examples():
    return EXAMPLES

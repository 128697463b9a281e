# The worked example of docs/python.md, run as written (headless, matplotlib's Agg backend), so
# that it cannot rot: it plans Setup 2, smooths the plan and writes the PNG.
import os
import re

from conftest import SOURCE


def test_the_worked_example_runs(tmp_path, monkeypatch):
    text = (SOURCE / "docs" / "python.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert len(blocks) == 1
    monkeypatch.chdir(SOURCE)
    code = blocks[0].replace('"setup2-python.png"', repr(str(tmp_path / "setup2-python.png")))
    exec(compile(code, "docs/python.md", "exec"), {"__name__": "docs_example"})
    png = tmp_path / "setup2-python.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10000

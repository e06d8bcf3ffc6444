"""The README's Python runs as written, and its claims about the body it uses hold."""

import re
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

README = Path(__file__).resolve().parents[1] / "README.md"


def _python_blocks() -> list[str]:
    return re.findall(r"```python\n(.*?)```", README.read_text(encoding="utf-8"), flags=re.S)


def test_the_bode_plot_in_three_lines_runs_on_the_calibrated_body(tmp_path, monkeypatch):
    blocks = _python_blocks()
    assert blocks, "the README has no Python block"
    monkeypatch.chdir(tmp_path)
    namespace: dict = {}
    exec(compile(blocks[0], "README.md", "exec"), namespace)  # the README's own code
    assert (tmp_path / "head.png").stat().st_size > 10_000
    body = namespace["body"]
    assert body.metadata.get("calibration"), "the quick start should teach on a calibrated body"
    assert abs(body.total_mass - 68.44) < 0.005  # the comment's 68.44 kg

"""The notebooks in ``notebooks/`` are committed clean and render in the documentation.

Their execution is not tested here: pytest runs every notebook top to bottom through nbmake
(``--nbmake`` in pyproject's ``addopts``, ``notebooks`` in ``testpaths``). This module checks
what nbmake does not: no stored outputs or execution counts, the ``python3`` kernel, a title
cell, a headless-safe matplotlib backend, no machine-specific paths, and Markdown links that
resolve where Sphinx reads the notebooks (``docs/notebooks`` is a link to ``notebooks``).
"""

from __future__ import annotations

import json
import os
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
EXPECTED = (
    "01_quick_start",
    "02_thesis_reproduced",
    "03_interactive_explorer",
    "04_exposure_evaluation",
    "05_your_own_subject",
    "06_isolating_a_standing_worker",
    "07_fitting_a_model",
    "08_seated_body_on_a_suspension_seat",
)
# [text](target) in Markdown, target without spaces
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")


def _load(path: Path) -> dict:
    return json.loads(path.read_text(encoding="utf-8"))


def _source(cell: dict) -> str:
    source = cell.get("source", "")
    return "".join(source) if isinstance(source, list) else source


def test_the_eight_notebooks_are_there():
    assert tuple(path.stem for path in NOTEBOOKS) == EXPECTED


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_notebook_is_clean(path):
    nb = _load(path)
    assert nb["nbformat"] == 4
    assert nb["metadata"]["kernelspec"]["name"] == "python3"
    assert nb["metadata"]["kernelspec"].get("language") == "python"
    code_cells = [cell for cell in nb["cells"] if cell["cell_type"] == "code"]
    assert code_cells, "a notebook without code"
    for number, cell in enumerate(code_cells, 1):
        assert cell.get("outputs") == [], f"code cell {number} has stored outputs"
        assert cell.get("execution_count") is None, f"code cell {number} has an execution count"
    for cell in nb["cells"]:
        assert "attachments" not in cell, "an embedded attachment"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_notebook_structure(path):
    nb = _load(path)
    first = nb["cells"][0]
    assert first["cell_type"] == "markdown" and _source(first).startswith("# "), "no title cell first"
    titles = [
        cell for cell in nb["cells"] if cell["cell_type"] == "markdown" and re.search(r"^# ", _source(cell), flags=re.M)
    ]
    assert len(titles) == 1, "exactly one top-level title (the page title in the docs)"
    first_code = next(cell for cell in nb["cells"] if cell["cell_type"] == "code")
    assert _source(first_code).startswith("%matplotlib inline"), "set the backend first (headless runs)"
    text = "\n".join(_source(cell) for cell in nb["cells"])
    for forbidden in ("/work/", "/home/", "/tmp/", "C:\\"):
        assert forbidden not in text, f"a machine-specific path {forbidden!r}"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_local_links_resolve_in_the_docs(path):
    """A relative link must name a file as Sphinx sees it, from docs/notebooks/."""
    base = ROOT / "docs" / "notebooks"
    for cell in _load(path)["cells"]:
        if cell["cell_type"] != "markdown":
            continue
        for target in LINK.findall(_source(cell)):
            if re.match(r"^[a-z][a-z0-9+.-]*:", target) or target.startswith("#"):
                continue  # https:, mailto:, an anchor on the same page
            # Sphinx joins the path to the document's lexically (docs/notebooks/../x = docs/x);
            # Path.resolve() would follow the symbolic link first
            file = Path(os.path.normpath(base / target.split("#", 1)[0]))
            assert file.is_file(), f"link {target!r} does not resolve from docs/notebooks/"


def test_link_pattern_finds_targets():
    text = "see [the report](../reproduction.md) and [site](https://example.org/a)"
    assert LINK.findall(text) == ["../reproduction.md", "https://example.org/a"]

"""The documentation site: it builds with warnings as errors, and its examples are true.

* :func:`test_docs_build` runs ``sphinx-build -W --keep-going -b html docs <tmp>`` through
  :func:`sphinx.cmd.build.build_main` and checks the key pages (theory with every
  equation number, user guide, CLI reference rendered from the parser, API pages, the
  reproduction report).
* :func:`test_user_guide_examples` runs every ``>>>`` example of ``docs/user_guide.md``
  in one session, in order, in an empty directory, and compares the printed output.
* The two small local Sphinx extensions (``docs/_ext``) are checked against the parser
  and against Sphinx's glob matching; the notebook toctree also builds a two-page site on
  the installed Sphinx (``make test-oldest``: the lower bound).
"""

from __future__ import annotations

import doctest
import html
import re
import sys
from pathlib import Path

import pytest

# one documentation build per session: its tests share one worker under pytest-xdist
pytestmark = pytest.mark.xdist_group("docs")

DOCS = Path(__file__).resolve().parents[1] / "docs"
sys.path.insert(0, str(DOCS / "_ext"))

THESIS_EQUATIONS = (
    "4.1",
    "4.2",
    "4.3",
    "4.4",
    "4.5",
    "4.6",
    "4.7",
    "5.1",
    "5.2",
    "6.1",
    "6.2",
    "6.3",
    "6.4",
    "7.1",
    "7.2",
)


def _api_excluded() -> set[str]:
    """The modules docs/conf.py temporarily leaves out of the API reference."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("_biodyn_docs_conf", DOCS / "conf.py")
    conf = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(conf)
    return set(conf.API_EXCLUDED)


def _text(path: Path) -> str:
    """The visible text of an HTML page (tags stripped, entities decoded)."""
    return html.unescape(re.sub(r"<[^>]+>", " ", path.read_text(encoding="utf-8")))


@pytest.mark.slow
def test_docs_build(built_site):
    status, out, warnings_log = built_site
    assert status == 0, "sphinx-build -W failed:\n" + warnings_log
    assert warnings_log.strip() == ""
    for page in (
        "index",
        "installation",
        "theory",
        "user_guide",
        "cli",
        "notebooks",
        "reproduction",
        "api/index",
        "api/generated/biodyn_ctrl",
        "api/generated/biodyn_ctrl.dynamics.systems",
        "api/generated/biodyn_ctrl.body.standing",
    ):
        assert (out / f"{page}.html").is_file(), page

    theory = (out / "theory.html").read_text(encoding="utf-8")
    for number in THESIS_EQUATIONS:  # every equation is typeset with its thesis number
        assert f"\\tag{{{number}}}" in theory, number
    assert "1.0833" in theory and "reproduction.html#" in theory

    # the reproduction report is the lead's page, included as is
    assert "68.44 kg" in _text(out / "reproduction.html")

    # every notebook of ../notebooks is a page, listed on the notebooks page
    listing = (out / "notebooks.html").read_text(encoding="utf-8")
    for notebook in sorted((DOCS.parent / "notebooks").glob("*.ipynb")):
        assert (out / "notebooks" / f"{notebook.stem}.html").is_file(), notebook.name
        assert f'href="notebooks/{notebook.stem}.html"' in listing, notebook.name


@pytest.mark.slow
def test_cli_reference_matches_parser(built_site):
    """Every sub-command's --help, as the parser formats it, is on the CLI page."""
    import cli_help

    status, out, _ = built_site
    assert status == 0
    page = _text(out / "cli.html")
    main_help, commands = cli_help.help_texts()
    assert commands, "the parser has no sub-commands"
    for name, (_, text) in commands.items():
        assert f"biodyn-ctrl {name}" in page
        # each option line of the help text appears on the page
        for option in re.findall(r"^\s+(--[a-z][a-z-]*)", text, flags=re.M):
            assert option in page, (name, option)
    assert "usage: biodyn-ctrl" in page


@pytest.mark.slow
def test_api_pages_document_the_modules(built_site):
    """Each public module listed by pkgutil has a page documenting its __all__ functions."""
    import importlib
    import inspect
    import pkgutil

    import biodyn_ctrl

    status, out, _ = built_site
    assert status == 0
    excluded = _api_excluded()
    for info in pkgutil.walk_packages(biodyn_ctrl.__path__, "biodyn_ctrl."):
        if any(part.startswith("_") for part in info.name.split(".")) or info.name in excluded:
            continue
        page = out / "api" / "generated" / f"{info.name}.html"
        assert page.is_file(), info.name
        module = importlib.import_module(info.name)
        text = page.read_text(encoding="utf-8")
        for name in getattr(module, "__all__", ()):
            obj = getattr(module, name)
            if inspect.isfunction(obj) and obj.__module__ == info.name:
                assert f'id="{info.name}.{name}"' in text, f"{info.name}.{name}"


def test_api_pages_list_reexports_and_modules():
    """A re-exported name links to its home; every module (tf_files too) gets its own page."""
    import api_stubs

    members = api_stubs.module_members("biodyn_ctrl")
    homes = dict(members["functions"] + members["classes"] + members["exceptions"])
    assert homes["standing_model"] == "biodyn_ctrl.body.standing.standing_model"  # a re-export
    assert homes["LumpedModel"] == "biodyn_ctrl.body.network.LumpedModel"
    page = api_stubs.module_page("biodyn_ctrl", ["biodyn_ctrl.dynamics.files.tf_files"])
    assert "~body.standing.standing_model" in page and ".. autofunction:: standing_model" not in page
    assert ":mod:`biodyn_ctrl.dynamics.files.tf_files`" in page

    export_page = api_stubs.module_page("biodyn_ctrl.dynamics.files.tf_files", [])
    assert ".. automodule:: biodyn_ctrl.dynamics.files.tf_files" in export_page
    assert ".. autofunction:: export_json" in export_page
    assert "biodyn_ctrl.dynamics.files.tf_files" in api_stubs.public_modules("biodyn_ctrl")


def test_sources_hold_no_control_characters():
    """LaTeX written through a non-raw string loses its backslashes: ``\\nu`` becomes a newline and ``u``,
    ``\\tilde`` a tab and ``ilde``, ``\\rho`` a carriage return. No text file of the docs or the package
    holds such a character (the docs build renders them without a warning)."""
    root = DOCS.parent
    files = [*DOCS.rglob("*.md"), root / "README.md", *(root / "biodyn_ctrl").rglob("*.py")]
    bad = re.compile(r"[\x00-\x09\x0b-\x1f]")  # a tab or a carriage return too
    hits = [
        f"{path.relative_to(root)}:{text[: m.start()].count(chr(10)) + 1}"
        for path in files
        for text in [path.open(encoding="utf-8", newline="").read()]
        for m in bad.finditer(text)
    ]
    assert not hits, hits
    broken = re.compile(r"\$[^$\n]*[(j]\nu[^$]*\$")  # a \\nu split into a newline inside inline math
    assert not [str(path) for path in files if path.suffix == ".md" and broken.search(path.read_text("utf-8"))]


def _pycon_blocks(markdown: str) -> list[tuple[int, str]]:
    """The ```pycon fenced blocks of a Markdown text, with their first line numbers."""
    blocks = []
    for match in re.finditer(r"^```pycon\n(.*?)^```", markdown, flags=re.S | re.M):
        blocks.append((markdown[: match.start()].count("\n") + 2, match.group(1)))
    return blocks


def test_user_guide_examples(tmp_path, monkeypatch):
    """Every example of the user guide runs and prints what the page shows."""
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("MPLBACKEND", "Agg")
    path = DOCS / "user_guide.md"
    blocks = _pycon_blocks(path.read_text(encoding="utf-8"))
    assert len(blocks) >= 15
    parser = doctest.DocTestParser()
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    globs: dict = {}
    for line, block in blocks:
        test = parser.get_doctest(block, globs, f"user_guide.md:{line}", str(path), line - 1)
        runner.run(test, clear_globs=False)
        globs = test.globs  # DocTest copies its globals: carry the session on
    result = runner.summarize(verbose=False)
    assert result.attempted > 40
    assert result.failed == 0, f"{result.failed} user-guide example(s) failed (see the output above)"


def test_pycon_blocks_found_with_their_lines():
    text = "intro\n```pycon\n>>> 1 + 1\n2\n```\ntext\n```python\nx = 1\n```\n```pycon\n>>> 3\n3\n```\n"
    blocks = _pycon_blocks(text)
    assert [line for line, _ in blocks] == [3, 11]
    assert blocks[0][1] == ">>> 1 + 1\n2\n"


def test_cli_help_lists_every_subcommand():
    """The directive's source of truth is the real parser, at a fixed width."""
    import cli_help

    from biodyn_ctrl.cli import build_parser

    main_help, commands = cli_help.help_texts(width=70)
    parser_commands = cli_help.subcommands(build_parser())
    assert list(commands) == list(parser_commands)
    assert "tables" in commands and "modes" in commands
    assert main_help.startswith("usage: biodyn-ctrl")
    for name, (summary, text) in commands.items():
        assert text.startswith(f"usage: biodyn-ctrl {name}")
        assert summary and summary in " ".join(text.split())
        usage = text.split("\n\n")[0].splitlines()  # argparse wraps the usage to the width
        assert max(len(row) for row in usage) <= 70, (name, usage)
    # the width is the directive's, not the terminal's
    _, wide = cli_help.help_texts(width=200)
    frf_usage = [text.split("\n\n")[0] for _, text in (commands["frf"], wide["frf"])] if "frf" in commands else []
    if frf_usage:
        assert frf_usage[0].count("\n") > frf_usage[1].count("\n")


def test_notebook_toctree_patterns():
    """The notebook directive matches documents like Sphinx's glob toctree."""
    from sphinx.util import docname_join
    from sphinx.util.matching import patfilter

    found = {"index", "notebooks", "notebooks/quick_start", "notebooks/explorer", "theory"}
    pattern = docname_join("notebooks", "notebooks/*")
    assert sorted(patfilter(found - {"notebooks"}, pattern)) == ["notebooks/explorer", "notebooks/quick_start"]
    assert patfilter({"index", "theory"}, pattern) == []


def _tiny_site(tmp_path: Path, with_notebooks: bool) -> tuple[int, Path, str]:
    """A two-page site using docs/_ext/notebook_toc.py, its notebooks folder a symbolic link."""
    from sphinx.cmd.build import build_main

    src = tmp_path / "src"
    src.mkdir()
    (src / "conf.py").write_text(
        f"import sys\nsys.path.insert(0, {str(DOCS / '_ext')!r})\n"
        "extensions = ['myst_parser', 'notebook_toc']\nsource_suffix = ['.md']\n"
    )
    (src / "index.md").write_text(
        "# Site\n\n```{toctree}\nother\n```\n\n```{notebook-toctree}\n:empty: No notebooks yet.\n\nnb/*\n```\n"
    )
    (src / "other.md").write_text("# Other\n")
    real = tmp_path / "notebooks"
    real.mkdir()
    if with_notebooks:  # a link meant in the site's layout: nb/../other.md
        (real / "first.md").write_text("# First\n\nSee [the other page](../other.md).\n")
    (src / "nb").symlink_to(real, target_is_directory=True)
    out, log = tmp_path / "html", tmp_path / "warnings.log"
    status = build_main(
        ["-W", "--keep-going", "-q", "-b", "html", "-w", str(log), "-d", str(tmp_path / "doctrees"), str(src), str(out)]
    )
    return status, out, log.read_text(encoding="utf-8") if log.exists() else ""


@pytest.mark.parametrize("with_notebooks", [False, True])
def test_notebook_toctree_builds_on_the_installed_sphinx(tmp_path, with_notebooks):
    """The extension on this Sphinx (make test-oldest: the lower bound): empty text or the toctree, relinked links."""
    status, out, warnings_log = _tiny_site(tmp_path, with_notebooks)
    assert status == 0 and warnings_log.strip() == "", warnings_log
    index = (out / "index.html").read_text(encoding="utf-8")
    if not with_notebooks:
        assert "No notebooks yet." in index and "nb/" not in index
        return
    assert "No notebooks yet." not in index and 'href="nb/first.html"' in index
    first = (out / "nb" / "first.html").read_text(encoding="utf-8")
    assert 'href="../other.html"' in first  # the site's ../other.md, not the repository's

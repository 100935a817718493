"""book/_ext/search_text.py: the search index holds the pages' words, not the TeX of their math.

Tested on a small MyST project built here with and without the extension: without it, Sphinx
indexes "frac" and "lambda" from the math (the control, so the test can fail); with it, not, while
the prose around the math is still found. The summaries' script (book/_static/search_text.js)
runs in the browser; its wiring is checked here (the built page loads it).
"""

import importlib.util
import json
import re
import subprocess
import sys
from pathlib import Path

import pytest
from docutils import nodes

ROOT = Path(__file__).resolve().parents[1]
EXT = ROOT / "book" / "_ext"

PAGE = """\
# A page with math

The shape functions obey $\\lambda_i^4 = \\frac{m}{EI}\\,\\omega_i^2 L^4$ on a cantilever.

$$
\\tfrac12\\int_0^1 \\hat\\phi_i\\,d\\xi = \\mathrm{const}
$$
"""


TEX_WORDS = {"frac", "lambda_i", "tfrac12", "mathrm", "hat", "xi", "int_0"}
"""Words Sphinx's splitter makes of the page's TeX."""


def _build(tmp_path, extensions):
    pytest.importorskip("myst_parser")
    source = tmp_path / "src"
    source.mkdir()
    (source / "conf.py").write_text(
        f"import sys\nsys.path.insert(0, {str(EXT)!r})\n"
        f"extensions = ['myst_parser', {', '.join(map(repr, extensions))}]\n"
        "myst_enable_extensions = ['dollarmath']\n"
        f"html_static_path = [{str(ROOT / 'book' / '_static')!r}]\n", encoding="utf-8")
    (source / "index.md").write_text(PAGE, encoding="utf-8")
    out = tmp_path / "html"
    # in a fresh interpreter: the extension patches Sphinx's word collector for the process
    subprocess.run([sys.executable, "-m", "sphinx", "-q", "-W", "-b", "html", str(source),
                    str(out)], check=True)
    index = (out / "searchindex.js").read_text(encoding="utf-8")
    terms = json.loads(index[index.index("(") + 1:index.rindex(")")])["terms"]
    return set(terms), (out / "index.html").read_text(encoding="utf-8")


def test_control_without_the_extension_indexes_tex(tmp_path):
    terms, _ = _build(tmp_path, [])
    assert terms >= TEX_WORDS


def test_the_index_has_the_prose_and_not_the_tex(tmp_path):
    terms, html = _build(tmp_path, ["search_text"])
    assert not TEX_WORDS & terms
    assert terms >= {"shape", "cantilev"}          # stemmed: "cantilever"
    assert re.search(r'<script src="_static/search_text\.js', html)


def test_hidden_code_cells_are_left_out_and_shown_ones_kept():
    """myst-nb's structure: a cell container tagged hide-input wraps its input in a node of its
    own; a show-input cell holds it directly."""
    spec = importlib.util.spec_from_file_location("search_text", EXT / "search_text.py")
    ext = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(ext)

    def cell(tag, wrapped):
        code = nodes.container(classes=["cell_input"])
        inner = nodes.Element()
        inner += code
        outer = nodes.container(classes=["cell", tag])
        outer += inner if wrapped else code
        return code

    assert ext._is_hidden_code(cell("tag_hide-input", wrapped=True))
    assert ext._is_hidden_code(cell("tag_hide-cell", wrapped=False))
    assert not ext._is_hidden_code(cell("tag_show-input", wrapped=False))
    assert not ext._is_hidden_code(nodes.container(classes=["cell_output"]))

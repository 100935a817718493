"""book/_ext/latex_equations.py: a tagged display equation that amsmath accepts in the PDF.

The reference is LaTeX itself: the control (Sphinx's own wrapping, `\\tag` inside `split`) must
fail to compile and the rewritten block must compile, when xelatex is installed (make pdf's TeX
Live); the string checks run everywhere.
"""

import importlib.util
import shutil
import subprocess
from pathlib import Path

import pytest

EXT = Path(__file__).resolve().parents[1] / "book" / "_ext" / "latex_equations.py"

TAGGED = "u(y,t) = \\sum_{i=1}^n f_i(t)\\,\\phi_i, \\qquad\nf_i = L D_i \\tag{5a, 6a}"


def _extension():
    spec = importlib.util.spec_from_file_location("latex_equations", EXT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_tag_follows_the_split():
    tex = _extension().equation_with_tag_outside(TAGGED)
    body = tex[tex.index("\\begin{split}"):tex.index("\\end{split}")]
    assert "\\tag" not in body
    assert tex.rstrip().endswith("\\end{split}\\tag{5a, 6a}\\end{equation*}")
    assert "f_i = L D_i" in body


def test_untagged_math_is_left_to_sphinx():
    assert _extension().equation_with_tag_outside("a = b") is None


def test_two_tags_in_one_block_are_refused():
    with pytest.raises(ValueError, match="tex"):
        _extension().equation_with_tag_outside("a = b \\tag{1}\n\nc = d \\tag{2}")


def _compiles(tmp_path, equation):
    document = tmp_path / "eq.tex"
    document.write_text("\\documentclass{article}\\usepackage{amsmath}\\begin{document}\n"
                        f"{equation}\n\\end{{document}}\n", encoding="utf-8")
    run = subprocess.run(["xelatex", "-interaction=nonstopmode", "-halt-on-error", document.name],
                         cwd=tmp_path, capture_output=True, text=True, timeout=120)
    return run.returncode == 0


@pytest.mark.skipif(shutil.which("xelatex") is None, reason="no xelatex (make pdf's TeX Live)")
def test_latex_accepts_the_rewritten_block_and_refuses_sphinxs(tmp_path):
    sphinx_wrapping = ("\\begin{equation*}\\begin{split}" + TAGGED
                       + "\\end{split}\\end{equation*}")
    assert not _compiles(tmp_path, sphinx_wrapping)           # the control: why the fix exists
    assert _compiles(tmp_path, _extension().equation_with_tag_outside(TAGGED))

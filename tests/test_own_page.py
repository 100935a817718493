"""The recipe of "Your own appendage" (book/own.ipynb) runs in a fresh Python exactly as the page
prints it: its visible code cells, in order, in one new interpreter, print what the page's
committed outputs show (strict nbval checks those against the page's own run)."""

import json
import os
import subprocess
import sys
from pathlib import Path

import appendage

PAGE = Path(__file__).resolve().parents[1] / "book" / "own.ipynb"
HIDDEN = {"hide-input", "remove-input", "remove-cell"}


def _recipe():
    """(code, printed): the visible cells' sources and their committed stream outputs."""
    cells = [c for c in json.loads(PAGE.read_text(encoding="utf-8"))["cells"]
             if c["cell_type"] == "code" and not set(c["metadata"].get("tags", [])) & HIDDEN]
    code = "\n\n".join("".join(c["source"]) for c in cells)
    printed = "".join("".join(o["text"]) for c in cells for o in c["outputs"]
                      if o["output_type"] == "stream" and o["name"] == "stdout")
    return code, printed


def test_the_recipe_runs_in_a_fresh_python(tmp_path):
    code, printed = _recipe()
    assert "import appendage as ap" in code and "ap.summary(report)" in code
    source = str(Path(appendage.__file__).resolve().parents[1])
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([source, os.environ.get("PYTHONPATH", "")])}
    run = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True,
                         text=True, check=False, timeout=600)
    assert run.returncode == 0, run.stderr
    assert run.stdout == printed

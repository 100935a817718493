"""The API reference (book/api.md) covers the public interface, without building the book.

Every name of ``appendage.__all__`` (but ``__version__``) is the target of an autodoc directive
of book/api.md, every directive's target imports, the package docstring (``help(appendage)``)
names every public name, and every public callable, and every public method and property of the
public classes, has a docstring that says what it returns: the word "return(s)", a unit, or
"dimensionless" (or "True if" for a predicate).

And what the book shows a reader works as shown: every ``ap.NAME`` in the pages' visible code
cells and in this page's examples is exported and documented here, no visible cell uses a name
that only a hidden cell imported from the package (the gap that once left the own page's recipe
calling ``summary`` from a hidden import), and this page's examples run.
"""

import ast
import importlib
import inspect
import json
import os
import re
from pathlib import Path

import pytest

import appendage

ROOT = Path(__file__).resolve().parents[1]
PAGE = ROOT / "book" / "api.md"
DIRECTIVE = re.compile(r"^\s*\.\.\s+auto(function|class|data|exception|method|attribute|property)"
                       r"::\s*([\w.]+)\s*$", re.MULTILINE)
PUBLIC = [name for name in appendage.__all__ if name != "__version__"]
PAGES = sorted((ROOT / "book").glob("*.ipynb"))
HIDDEN = {"hide-input", "remove-input", "remove-cell"}
EXAMPLE = re.compile(r"^```python\n(.*?)^```", re.MULTILINE | re.DOTALL)

# What a docstring must contain to say what it returns: the word, or a unit of the result.
RETURNS = re.compile(
    r"\breturns?\b|\bdimensionless\b|\bTrue if\b|\bthe number of\b"
    r"|m\^\(3/2\)|rad/s|\brad\b|\bm/s|\b1/s|m²/s|m⁴/s²|\bN m²|\bkg\b"
    r"|\((?:m|s|N)[),;]|\bin (?:m|s|N|metres|seconds)\b|, (?:m|s)\.|\b(?:m|s), ",
    re.IGNORECASE)


def _resolve(target):
    """The object a dotted path names: the longest importable module prefix, then attributes."""
    parts = target.split(".")
    for cut in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:cut]))
        except ImportError:
            continue
        for attribute in parts[cut:]:
            obj = getattr(obj, attribute)
        return obj
    raise ImportError(target)


@pytest.fixture(scope="module")
def targets():
    found = [m.group(2) for m in DIRECTIVE.finditer(PAGE.read_text(encoding="utf-8"))]
    assert found, f"{PAGE} has no autodoc directive"
    return found


def test_every_target_imports(targets):
    broken = []
    for target in targets:
        try:
            _resolve(target)
        except (ImportError, AttributeError) as error:
            broken.append(f"{target}: {error!r}")
    assert not broken, "book/api.md documents names that do not exist:\n" + "\n".join(broken)


def test_every_public_name_is_documented(targets):
    documented = [_resolve(t) for t in targets]
    missing = [name for name in PUBLIC
               if not any(getattr(appendage, name) is obj for obj in documented)]
    assert not missing, (f"names of appendage.__all__ without an autofunction/autoclass/autodata "
                         f"line in book/api.md: {missing}")


def test_help_lists_every_public_name():
    doc = appendage.__doc__ or ""
    missing = [name for name in PUBLIC if not re.search(rf"(?<![\w.]){re.escape(name)}\b", doc)]
    assert not missing, f"the package docstring (help(appendage)) does not list {missing}"


def _public_callables():
    """(qualified name, object) of every public callable, and of the public methods and
    properties the public classes define in the package."""
    for name in PUBLIC:
        obj = getattr(appendage, name)
        if not callable(obj):
            continue
        yield name, obj
        if not inspect.isclass(obj) or issubclass(obj, BaseException):
            continue
        seen = set()
        for klass in obj.__mro__:   # the subclass's own definition first, as getattr finds it
            if not klass.__module__.startswith("appendage"):
                continue
            for member, value in vars(klass).items():
                if member.startswith("_") or member in seen:
                    continue
                seen.add(member)
                if isinstance(value, (staticmethod, classmethod)):
                    value = value.__func__
                if inspect.isfunction(value) or isinstance(value, property):
                    yield f"{name}.{member}", getattr(obj, member) \
                        if not isinstance(value, property) else value


def test_public_callables_say_what_they_return():
    silent = []
    for name, obj in _public_callables():
        doc = inspect.getdoc(obj) or ""
        if not doc.strip():
            silent.append(f"{name}: no docstring")
        elif not inspect.isclass(obj) and not RETURNS.search(doc):
            silent.append(f"{name}: {doc.splitlines()[0][:80]!r}")
    assert not silent, ("docstrings that do not say what they return (with units):\n"
                        + "\n".join(silent))


def test_the_check_is_not_vacuous():
    assert RETURNS.search("Returns (f0, fdot0).")
    assert RETURNS.search("u(ξL, t) (m) = Σ f_i φ_i")
    assert not RETURNS.search("Integrate the coupled Eq. 7 (beam) or Eq. 35 (tether).")
    assert not RETURNS.search("The paper's case ``name``: one of its four cases.")
    assert not RETURNS.search("Apply ``STYLE`` to matplotlib, for a notebook's own figures.")
    names = [name for name, _ in _public_callables()]
    assert "integrate" in names and "Solution.of" in names and "Uniform.length" in names


def _cells(page):
    """(visible, hidden): the sources of the page's code cells, by whether a reader sees them."""
    cells = json.loads(page.read_text(encoding="utf-8"))["cells"]
    visible, hidden = [], []
    for cell in cells:
        if cell["cell_type"] == "code":
            tags = set(cell["metadata"].get("tags", []))
            (hidden if tags & HIDDEN else visible).append("".join(cell["source"]))
    return visible, hidden


def _examples():
    return EXAMPLE.findall(PAGE.read_text(encoding="utf-8"))


def _shown_names():
    """{NAME: where} for every ``ap.NAME`` in the pages' visible cells and this page's examples."""
    sources = [(page.name, code) for page in PAGES for code in _cells(page)[0]]
    sources += [(PAGE.name, code) for code in _examples()]
    return {name: where for where, code in sources for name in re.findall(r"\bap\.(\w+)", code)}


def test_names_the_book_shows_are_exported_and_documented(targets):
    documented = [_resolve(t) for t in targets]
    shown = _shown_names()
    assert {"simulate", "summary", "integrate", "closed_form"} <= set(shown), shown
    gaps = [f"ap.{name} ({where}): "
            + ("not in appendage.__all__" if name not in appendage.__all__ else
               "no autodoc directive in book/api.md")
            for name, where in sorted(shown.items())
            if name not in appendage.__all__
            or not any(getattr(appendage, name) is obj for obj in documented)]
    assert not gaps, "names the book shows a reader that the API does not give:\n" + \
        "\n".join(gaps)


def _package_imports(code):
    """The names that ``code``'s imports from the package bind."""
    names = set()
    for node in ast.walk(ast.parse(code)):
        if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("appendage"):
            names |= {alias.asname or alias.name for alias in node.names}
        elif isinstance(node, ast.Import):
            names |= {alias.asname or alias.name.split(".")[0] for alias in node.names
                      if alias.name.startswith("appendage.") and alias.asname}
    return names


def _loaded(code):
    return {node.id for node in ast.walk(ast.parse(code))
            if isinstance(node, ast.Name) and isinstance(node.ctx, ast.Load)}


@pytest.mark.parametrize("page", PAGES, ids=[page.stem for page in PAGES])
def test_visible_cells_use_no_name_a_hidden_cell_imported(page):
    visible, hidden = _cells(page)
    imported = set().union(*(_package_imports(code) for code in hidden)) - \
        set().union(*(_package_imports(code) for code in visible))
    used = set().union(*(_loaded(code) for code in visible)) & imported
    assert not used, (f"{page.name}: visible cells use {sorted(used)}, imported from the package "
                      f"in a hidden cell: a reader copying the code cannot run it (use ap.NAME)")


def test_the_check_of_hidden_imports_is_not_vacuous():
    hidden = "from appendage.report import summary\nimport appendage.figures as fig\n"
    assert _package_imports(hidden) == {"summary", "fig"}
    assert _loaded("print(summary(report))") & _package_imports(hidden) == {"summary"}


def test_the_examples_run(tmp_path, monkeypatch):
    """This page's examples, in order, in one namespace (the files they write go to tmp_path)."""
    examples = _examples()
    assert len(examples) >= 3
    monkeypatch.chdir(tmp_path)
    namespace = {}
    for code in examples:
        exec(compile(code, str(PAGE), "exec"), namespace)
    assert namespace["solution"].status == 0 and namespace["form"].exact == "21"
    assert sorted(os.listdir(tmp_path)) == ["uniform-summary.txt", "uniform.csv", "uniform.pdf",
                                            "uniform.png", "uniform.svg"]

"""The whole-book PDF (`make pdf`): every page, every figure, every numbered equation typeset.

Read with poppler's command-line tools (Debian's poppler-utils: `pdftotext`, `pdfimages`), and
checked against the sources, not against another build:

- every page of the table of contents is in the PDF, by its title;
- the PDF holds exactly one image for each figure the pages show (each `{glue:figure}`, each
  image a code cell displays without removing its output), so no figure is lost or doubled;
- the equations are typeset: each of the paper's equation numbers that a page writes as
  `\\tag{..}` is printed as "(..)", the math is set in a math font (unicode-math's italic
  letters), and no TeX source reaches the text (no `\\frac`, `\\dot`, `\\lambda`, ...; no
  `$...$` around a formula).

The PDF is `_build/latex/appendage.pdf` (or `APPENDAGE_BOOK_PDF`). Without it, or without
poppler, the tests skip and say what to run; with `APPENDAGE_REQUIRE_PDF=1` (as `make pdf` runs
them, right after building) a skip is a failure. `make test` does not run them (marker `pdf`):
building the PDF needs TeX Live (.ci/run installs it and runs `make pdf`).
"""

import json
import os
import re
import shutil
import subprocess
import unicodedata
from pathlib import Path

import pytest

pytestmark = pytest.mark.pdf

ROOT = Path(__file__).resolve().parents[1]
BOOK = ROOT / "book"

RAW_TEX = re.compile(r"\\(frac|tfrac|dot|ddot|lambda|phi|hat|tilde|underline|partial|mathrm|"
                     r"begin|end|sum|int|sqrt|left|right|qquad|tag)\b")
"""TeX commands that the book's math uses and that typeset math never shows as text."""

MATH_ITALIC = re.compile("[\U0001D434-\U0001D6A5\U0001D6E2-\U0001D71B]")
"""Mathematical italic Latin and Greek letters (U+1D434...), which unicode-math sets math in."""


def _unusable(reason):
    if os.environ.get("APPENDAGE_REQUIRE_PDF") == "1":
        pytest.fail(f"{reason} (APPENDAGE_REQUIRE_PDF=1: a skipped PDF check is a failure)")
    pytest.skip(reason)


@pytest.fixture(scope="module")
def pdf():
    where = Path(os.environ.get("APPENDAGE_BOOK_PDF", ROOT / "_build" / "latex" / "appendage.pdf"))
    if not where.is_file():
        _unusable(f"no PDF at {where}: run `make pdf`")
    for tool in ("pdftotext", "pdfimages"):
        if shutil.which(tool) is None:
            _unusable(f"{tool} is missing: apt-get install poppler-utils")
    return where


@pytest.fixture(scope="module")
def text(pdf):
    """The PDF's text, NFKC-normalised (ligatures split), whitespace collapsed to one space."""
    raw = subprocess.run(["pdftotext", "-enc", "UTF-8", str(pdf), "-"], check=True,
                         capture_output=True, text=True).stdout
    return re.sub(r"\s+", " ", unicodedata.normalize("NFKC", raw))


@pytest.fixture(scope="module")
def raw_text(pdf):
    """The PDF's text as poppler gives it (math letters keep their math-alphabet code points)."""
    return subprocess.run(["pdftotext", "-enc", "UTF-8", str(pdf), "-"], check=True,
                          capture_output=True, text=True).stdout


def _toc_pages():
    """The sources of the book's pages, in the order of _toc.yml."""
    names = re.findall(r"^\s*(?:root|- file):\s*(\S+)", (ROOT / "_toc.yml").read_text(),
                       flags=re.M)
    pages = []
    for name in names:
        matches = [p for p in (ROOT / f"{name}.md", ROOT / f"{name}.ipynb") if p.exists()]
        assert len(matches) == 1, f"_toc.yml names {name}: found {matches}"
        pages.append(matches[0])
    return pages


def _markdown_and_cells(page):
    """(the page's Markdown text, its code cells); a .md page has no code cells."""
    if page.suffix == ".md":
        return page.read_text(encoding="utf-8"), []
    notebook = json.loads(page.read_text(encoding="utf-8"))
    markdown = "\n\n".join("".join(c["source"]) for c in notebook["cells"]
                           if c["cell_type"] == "markdown")
    return markdown, [c for c in notebook["cells"] if c["cell_type"] == "code"]


def _title(page):
    markdown, _ = _markdown_and_cells(page)
    return re.search(r"^# (.+)$", markdown, flags=re.M).group(1).strip()


def _plain(title):
    """A title as the PDF prints it: Markdown and inline math marks dropped."""
    return re.sub(r"\s+", " ", unicodedata.normalize("NFKC", re.sub(r"[`*_]", "", title)))


SHOWN_OUTPUT_HIDDEN = {"remove-output", "remove-cell", "hide-output", "hide-cell"}
"""Cell tags under which an output is not in the PDF (sphinx-jupyterbook-latex drops the hidden
ones, myst-nb the removed ones)."""


def expected_figures():
    """{page: number of images it shows}: its `{glue:figure}` directives, plus the images its
    code cells display (not the glue records, which the directives show)."""
    counts = {}
    for page in _toc_pages():
        markdown, cells = _markdown_and_cells(page)
        shown = len(re.findall(r"^[`:]{3,}\{glue:figure\}", markdown, flags=re.M))
        for cell in cells:
            if SHOWN_OUTPUT_HIDDEN & set(cell.get("metadata", {}).get("tags", [])):
                continue
            shown += sum("image/png" in output.get("data", {}) for output in cell["outputs"])
        counts[page.name] = shown
    return counts


def test_every_page_is_in_the_pdf(text):
    root = _toc_pages()[0]
    missing = [f"{p.name}: {_title(p)!r}" for p in _toc_pages()[1:]
               if _plain(_title(p)) not in text]
    assert not missing, "pages whose title is not in the PDF:\n" + "\n".join(missing)
    book_title = re.search(r'^title:\s*"(.+)"', (ROOT / "_config.yml").read_text(),
                           flags=re.M).group(1)
    assert _plain(book_title) in text, f"the book's title ({root.name}'s cover) is missing"


def test_no_character_is_missing(pdf):
    """xelatex drops a character its font lacks, saying so only in its log."""
    log = pdf.with_suffix(".log")
    if not log.is_file():
        _unusable(f"no LaTeX log beside the PDF ({log}): run `make pdf`")
    missing = sorted(set(re.findall(r"^Missing character: (.*)$",
                                    log.read_text(encoding="utf-8", errors="replace"),
                                    flags=re.M)))
    assert not missing, "characters the PDF's fonts lack:\n" + "\n".join(missing)


def test_one_image_for_each_figure(pdf):
    listing = subprocess.run(["pdfimages", "-list", str(pdf)], check=True, capture_output=True,
                             text=True).stdout.splitlines()[2:]
    images = [row for row in listing if row.split()[2] == "image"]   # not their alpha masks
    expected = expected_figures()
    assert len(images) == sum(expected.values()), (
        f"{len(images)} images in the PDF, {sum(expected.values())} figures in the pages: "
        f"{expected}")


def test_the_papers_equation_numbers_are_typeset(text):
    tags = set()
    for page in _toc_pages():
        markdown, _ = _markdown_and_cells(page)
        tags.update(re.findall(r"\\tag\{([^{}]+)\}", markdown))
    assert tags, "no page tags an equation: the check would check nothing"
    missing = sorted(tag for tag in tags if f"({_plain(tag)})" not in text)
    assert not missing, f"equation numbers not in the PDF: {missing}"


def test_math_is_typeset_not_printed_as_tex(text, raw_text):
    raw = sorted({match.group(0) for match in RAW_TEX.finditer(text)})
    assert not raw, f"TeX source in the PDF's text: {raw}"
    dollars = re.findall(r".{0,30}\$[^$\s][^$]{0,40}?[\\_^{=][^$]{0,40}\$.{0,30}", text)
    assert not dollars, "formulas between dollar signs in the PDF's text:\n" + "\n".join(dollars)
    letters = len(MATH_ITALIC.findall(raw_text))
    assert letters > 1000, f"only {letters} math-italic letters: is the math typeset?"

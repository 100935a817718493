"""The notation page and book/_ext/glossary_links.py, which links each glossary term's first use.

The extension is tested on a small Sphinx project built here (MyST pages, a glossary, a page that
uses the terms in every kind of place), so the test needs no book build; the notation page is
checked against the sources: every term of its glossary, every page in the table of contents.
"""

import importlib.util
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
EXT = ROOT / "book" / "_ext"
NOTATION = ROOT / "book" / "notation.md"


def _load_extension():
    spec = importlib.util.spec_from_file_location("glossary_links", EXT / "glossary_links.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


GLOSSARY = """\
# Glossary

```{glossary}
WKB
  An approximation.

large-argument form
  A limit of a Bessel function.

adiabatic
  Slow.

Magnus integrator
  A method.
```
"""

PAGE = """\
# The WKB page

| WKB in a table head | x |
| --- | --- |
| 1 | 2 |

The WKB solution holds where the motion is adiabatic. A second WKB is plain text, and so is a
second adiabatic.

## WKB in a heading

Math: $\\mathrm{WKB}$, code: `WKB`, a link: [large-argument form](glossary.md).

```{figure} pixel.png
:alt: a pixel

The large-argument forms in a caption.
```

The large-argument forms of Eq. 16, and a wkb in lower case (an acronym keeps its case). The
Magnus integrator, and a word that contains a term: preadiabaticity.
"""

PAGE_WITH_ROLE = """\
# A page that links a term itself

The {term}`Magnus integrator` is linked by the author; a later Magnus integrator is not linked
again. WKB is linked.
"""

# A 1x1 PNG, so that the figure directive has an image to copy.
PIXEL = bytes.fromhex(
    "89504e470d0a1a0a0000000d4948445200000001000000010806000000"
    "1f15c4890000000d49444154789c6360000002000100e221bc330000000049454e44ae426082")


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """A small MyST project built to HTML with the extension: {page name: its html}."""
    sphinx_build = pytest.importorskip("sphinx.cmd.build")
    pytest.importorskip("myst_parser")
    source = tmp_path_factory.mktemp("project")
    (source / "conf.py").write_text(
        f"import sys\nsys.path.insert(0, {str(EXT)!r})\n"
        "extensions = ['myst_parser', 'glossary_links']\n"
        "myst_enable_extensions = ['dollarmath']\n"
        "root_doc = 'index'\n", encoding="utf-8")
    (source / "index.md").write_text(
        "# Index\n\n```{toctree}\nglossary\npage\nrole\n```\n", encoding="utf-8")
    (source / "glossary.md").write_text(GLOSSARY, encoding="utf-8")
    (source / "page.md").write_text(PAGE, encoding="utf-8")
    (source / "role.md").write_text(PAGE_WITH_ROLE, encoding="utf-8")
    (source / "pixel.png").write_bytes(PIXEL)
    out = source / "_build"
    status = sphinx_build.build_main(["-q", "-W", "-b", "html", str(source), str(out)])
    assert status == 0, "the small project did not build without warnings"
    return {name: (out / f"{name}.html").read_text(encoding="utf-8")
            for name in ("glossary", "page", "role")}


def _body(html):
    """The page's article: from its title to the sidebar (the theme is Sphinx's default)."""
    return html[html.index("<h1"):html.index('class="sphinxsidebar"')]


def _glossary_links(html):
    """(link text, href) of each link the extension made."""
    return re.findall(r'<a class="[^"]*glossary-link[^"]*" href="([^"]+)"[^>]*>(.*?)</a>',
                      _body(html), flags=re.S)


def test_first_use_in_ordinary_text_is_linked_once(built):
    links = _glossary_links(built["page"])
    texts = [text for _, text in links]
    assert texts == ["WKB", "adiabatic", "large-argument forms", "Magnus integrator"], links
    assert all(href.startswith("glossary.html#term-") for href, _ in links), links


def test_headings_math_code_links_and_captions_are_left_alone(built):
    body = _body(built["page"])
    heading = re.search(r"<h2>(.*?)</h2>", body, flags=re.S).group(1)
    assert "glossary-link" not in heading
    caption = re.search(r'<figcaption>(.*?)</figcaption>', body, flags=re.S).group(1)
    assert "glossary-link" not in caption
    assert "glossary-link" not in re.search(r"<code.*?</code>", body, flags=re.S).group(0)
    # the first "WKB" of the body is the title's, which stays text
    title = re.search(r"<h1>(.*?)</h1>", body, flags=re.S).group(1)
    assert "glossary-link" not in title
    assert "glossary-link" not in re.search(r"<thead>(.*?)</thead>", body, flags=re.S).group(1)


def test_lowercase_acronym_and_part_of_a_word_are_not_terms(built):
    body = _body(built["page"])
    assert "a wkb in lower case" in body
    assert "preadiabaticity" in body


def test_a_term_linked_by_the_author_is_not_linked_again(built):
    texts = [text for _, text in _glossary_links(built["role"])]
    assert texts == ["WKB"]


def test_the_glossary_page_links_nothing(built):
    assert _glossary_links(built["glossary"]) == []


def test_term_pattern_takes_plurals_and_case():
    ext = _load_extension()
    assert ext.term_pattern("Filon").search("the filon rule").group(0) == "filon"
    assert ext.term_pattern("large-argument form").search(
        "the large-argument\nforms hold").group(0) == "large-argument\nforms"
    assert ext.term_pattern("WKB").search("wkb") is None
    assert ext.term_pattern("Galerkin").search("Galerkin's method") is not None
    assert ext.term_pattern("ANCF").search("ANCF-based") is None


def _glossary_terms_in(text):
    block = re.search(r"```\{glossary\}\n(.*?)\n```", text, flags=re.S).group(1)
    return [line for line in block.splitlines() if line and not line.startswith(" ")]


def test_the_notation_page_is_in_the_book_and_defines_the_issue_terms():
    toc = (ROOT / "_toc.yml").read_text(encoding="utf-8")
    assert "file: book/notation" in toc
    terms = {term.lower() for term in _glossary_terms_in(NOTATION.read_text(encoding="utf-8"))}
    for term in ("adiabatic", "slowness", "wkb", "filon", "interaction picture",
                 "osculating constants", "ancf", "richardson extrapolation"):
        assert term in terms, f"the glossary has no entry {term!r}"

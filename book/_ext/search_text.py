"""Sphinx extension: the search finds and shows the book's words, not the TeX of its math.

Sphinx indexes the text of every node, math included, so `searchindex.js` held "frac",
"lambda", "mathrm", "tfrac" and the like as words of the pages (a search for "frac" found every
page with a fraction), and the search page's summaries, cut from each result page's HTML before
MathJax has typeset it, showed raw TeX ("\\(\\lambda_i\\)"). This leaves math out of the index
(its words are in the prose around it), and the code of the cells a page hides (tagged
hide-input or hide-cell: plumbing, whose figure labels are TeX; the teaching cells it shows stay
searchable), and adds `book/_static/search_text.js`, which gives the summaries the math as
plain text (Greek letters as Unicode, commands and braces dropped).
"""

from docutils import nodes
from sphinx.search import IndexBuilder


def _is_math(node):
    return isinstance(node, (nodes.math, nodes.math_block))


def _is_hidden_code(node):
    """The input of a code cell tagged hide-input or hide-cell (its plumbing, collapsed)."""
    if not (isinstance(node, nodes.container) and "cell_input" in node.get("classes", [])):
        return False
    cell = node.parent   # myst-nb wraps a hidden input in a node of its own inside the cell
    while cell is not None and "cell" not in cell.get("classes", []):
        cell = cell.parent
    return cell is not None and bool({"tag_hide-input", "tag_hide-cell"} & set(cell["classes"]))


def _fed_without_math(feed):
    """IndexBuilder.feed, given a copy of the page's doctree without its math and hidden code."""
    def feed_without_math(self, docname, filename, title, doctree):
        doctree = doctree.deepcopy()
        for node in [*doctree.findall(_is_math), *doctree.findall(_is_hidden_code)]:
            if node.parent is not None:
                node.parent.remove(node)
        return feed(self, docname, filename, title, doctree)
    feed_without_math.without_math = True
    return feed_without_math


def setup(app):
    # Sphinx 7.4 has no event between a page and its index entry: wrap the indexer's entry point
    if not getattr(IndexBuilder.feed, "without_math", False):
        IndexBuilder.feed = _fed_without_math(IndexBuilder.feed)
    app.add_js_file("search_text.js")
    return {"parallel_read_safe": True, "parallel_write_safe": True}

"""Sphinx extension: each page links the first use of every glossary term to its definition.

The glossary (a ``{glossary}`` directive, book/notation.md) defines the words the book uses in a
sense of its own (WKB, adiabatic, Filon, ...). Rather than every page marking its first use of
each with a ``{term}`` role, this finds, on each page of an HTML build, the first occurrence of
each term in the page's ordinary text and turns it into a link to the glossary entry. The match is
on whole words, ignores case except for a term written in capitals (WKB, ANCF), and accepts a
plural ("large-argument forms" links "large-argument form").

Not ordinary text, and never linked: headings (and rubrics, table heads), math, code and literal
text, existing links and cross-references, figure captions and legends (what glue figures
carry), code-cell outputs, API signatures, and the page that defines the terms. Each term is
linked at most once per page; a page that already uses a term in a ``{term}`` role keeps that
link and the term is not linked a second time.

The LaTeX build is left alone: the PDF is one document, whose notation chapter the reader has.
"""

import re

from docutils import nodes
from sphinx import addnodes
from sphinx.util.nodes import make_refnode

SKIPPED = (
    nodes.title, nodes.subtitle, nodes.rubric, nodes.caption, nodes.legend, nodes.term, nodes.thead,
    nodes.math, nodes.math_block, nodes.literal, nodes.literal_block, nodes.FixedTextElement,
    nodes.reference, nodes.target, nodes.raw, nodes.comment, nodes.image, nodes.citation,
    nodes.footnote, nodes.citation_reference, nodes.footnote_reference,
    addnodes.pending_xref, addnodes.desc_signature, addnodes.toctree,
)
"""Nodes whose text is not ordinary prose: nothing inside them is linked."""

CELL_OUTPUT = "cell_output"
"""myst-nb's class of the container that holds a code cell's outputs."""


def _skipped(node):
    """Whether a text node lies inside a node whose text is not ordinary prose."""
    parent = node.parent
    while parent is not None:
        if isinstance(parent, SKIPPED):
            return True
        if isinstance(parent, nodes.container) and CELL_OUTPUT in parent.get("classes", []):
            return True
        parent = parent.parent
    return False


def term_pattern(term):
    """A regex matching ``term`` as whole words, optionally plural.

    Case is ignored unless the term is written in capitals (an acronym: "WKB" is not "wkb").
    """
    words = r"\s+".join(re.escape(word) for word in term.split())
    flags = 0 if term.isupper() else re.IGNORECASE
    return re.compile(rf"(?<![\w-])({words})(?:e?s)?(?![\w-])", flags)


def glossary_terms(env):
    """{term: (docname, labelid)} of every glossary term, longest first.

    Longest first, so that "Magnus integrator" is matched before a shorter term it contains.
    """
    objects = env.get_domain("std").objects
    terms = {name: place for (kind, name), place in objects.items() if kind == "term"}
    return dict(sorted(terms.items(), key=lambda item: -len(item[0])))


def _already_linked(doctree, terms):
    """The terms that the page already links to their entry (with a ``{term}`` role)."""
    linked = set()
    for reference in doctree.findall(nodes.reference):
        ids = {reference.get("refid", ""), reference.get("refuri", "").rpartition("#")[2]}
        linked.update(term for term, (_, labelid) in terms.items() if labelid in ids)
    return linked


def link_first_uses(app, doctree, docname):
    """The ``doctree-resolved`` handler: link each term's first ordinary use on the page."""
    if app.builder.format != "html":
        return
    terms = glossary_terms(app.env)
    if not terms or docname in {place[0] for place in terms.values()}:
        return
    pending = {term: term_pattern(term) for term in terms if term not in
               _already_linked(doctree, terms)}
    for text in list(doctree.findall(nodes.Text)):
        if not pending:
            break
        if _skipped(text):
            continue
        _link_in(app, docname, text, pending, terms)


def _link_in(app, docname, text, pending, terms):
    """Split one text node at the first uses of pending terms, linking each; drop them from
    ``pending``. A term found in a link made here (a shorter one inside a longer) is not linked."""
    source = str(text)
    found = []
    for term, pattern in pending.items():
        match = pattern.search(source)
        if match and not any(s < match.end() and match.start() < e for s, e, _ in found):
            found.append((match.start(), match.end(), term))
    if not found:
        return
    found.sort()
    pieces, position = [], 0
    for start, end, term in found:
        pieces.append(nodes.Text(source[position:start]))
        target_doc, labelid = terms[term]
        link = make_refnode(app.builder, docname, target_doc, labelid,
                            nodes.Text(source[start:end]), title=term)
        link["classes"].append("glossary-link")
        pieces.append(link)
        position = end
        del pending[term]
    pieces.append(nodes.Text(source[position:]))
    text.parent.replace(text, [piece for piece in pieces if not (
        isinstance(piece, nodes.Text) and not str(piece))])


def setup(app):
    app.connect("doctree-resolved", link_first_uses)
    return {"parallel_read_safe": True, "parallel_write_safe": True}

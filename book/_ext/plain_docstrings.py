"""Sphinx extension: the package's docstrings are plain text, written for `help()`.

They write an absolute value or a norm as |x| and a difference as |a - b|, which reStructuredText
reads as a substitution reference (an error under -W). This escapes every '|' of a docstring
before autodoc parses it, so the API page shows the docstring as written.
"""


def _escape_bars(app, what, name, obj, options, lines):
    lines[:] = [line.replace("|", "\\|") for line in lines]


def setup(app):
    app.connect("autodoc-process-docstring", _escape_bars)
    return {"parallel_read_safe": True, "parallel_write_safe": True}

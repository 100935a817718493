"""Sphinx extension: emit each inline script and script file once per page.

sphinx-thebe 0.3.1 registers its inline configuration script in an event that Jupyter Book 1.x
fires twice (once with filename None, once with ''), so every page declared `const THEBE_JS_URL`
twice and the browser reported "Identifier 'THEBE_JS_URL' has already been declared". Dropping
duplicates (same file, same attributes) removes the cause.
"""


def _unique_scripts(app, pagename, templatename, context, doctree):
    seen, unique = set(), []
    for script in context.get("script_files", []):
        attributes = getattr(script, "attributes", {})
        key = (str(getattr(script, "filename", script) or ""), tuple(sorted(attributes.items())))
        if key not in seen:
            seen.add(key)
            unique.append(script)
    context["script_files"] = unique


def setup(app):
    app.connect("html-page-context", _unique_scripts, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}

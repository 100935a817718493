"""Sphinx extension: the PDF (LaTeX build) typesets the equations that carry the paper's numbers.

The pages number an equation only with the paper's number, as `\\tag{16b}` in its TeX
(book/_ext/paper_numbers.py). Sphinx's LaTeX writer puts a `$$ ... $$` block inside
`\\begin{equation*}\\begin{split} ... \\end{split}\\end{equation*}`, where amsmath refuses a
`\\tag` ("\\tag not allowed here") and the build stops. For the LaTeX builder only, this moves
the tag out of the `split`, to the end of the `equation*`, and writes the block as it is
(`nowrap`). MathJax in the HTML build reads the tag where it stands, so that build is untouched.
"""

import re

from docutils import nodes
from sphinx.transforms.post_transforms import SphinxPostTransform

TAG = re.compile(r"\\tag\*?\{[^{}]*\}")


def equation_with_tag_outside(tex):
    """The display math `tex` as an `equation*` whose `\\tag` follows its `split`.

    None when `tex` has no tag. A block of several equations (Sphinx's blank-line separated
    parts) with a tag cannot carry one number, so it is refused.
    """
    tags = TAG.findall(tex)
    if not tags:
        return None
    parts = [part for part in tex.split("\n\n") if part.strip()]
    if len(tags) > 1 or len(parts) > 1:
        raise ValueError(f"tex: one \\tag in one equation expected, got {len(tags)} tags in "
                         f"{len(parts)} parts: {tex[:80]!r}")
    body = TAG.sub("", tex).strip()
    return f"\\begin{{equation*}}\\begin{{split}}{body}\\end{{split}}{tags[0]}\\end{{equation*}}\n"


class TagsOutsideSplit(SphinxPostTransform):
    """Rewrite each tagged `$$ ... $$` block for the LaTeX writer (see the module docstring)."""

    default_priority = 500
    builders = ("latex",)

    def run(self, **kwargs):
        for block in list(self.document.findall(nodes.math_block)):
            if block.get("nowrap"):
                continue   # written as it is already (amsmath environments)
            tex = equation_with_tag_outside(block.astext())
            if tex is not None:
                block.replace(block[0], nodes.Text(tex))
                block["nowrap"] = True


def setup(app):
    app.add_post_transform(TagsOutsideSplit)
    return {"parallel_read_safe": True, "parallel_write_safe": True}

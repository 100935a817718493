title: "appendage: vibrations of deploying appendages, rederived"
author: the appendage team
# the footer reads "© Copyright <this>": the licences of LICENSE-text.md and LICENSE
copyright: "2026 the appendage team. Text and figures: CC BY 4.0; code: MIT"
only_build_toc_files: true
exclude_patterns: [".venv", "_build", ".pytest_cache", "src", "tests", "benchmarks", "validation", ".ci",
                   "README.md", "**/.ipynb_checkpoints", ".git", "book/_ext"]

execute:
  # The cache keys on code cells only: `make book` clears it (_build/.jupyter_cache) whenever the
  # package or environment.txt changes; `make test` builds from the outputs nbval has verified
  # (it rewrites this line to "off"). A bare `jupyter-book build .` after a change to src/ needs
  # `rm -rf _build/.jupyter_cache` first.
  execute_notebooks: cache
  timeout: 300
  allow_errors: false
  raise_on_error: true
  stderr_output: warn

parse:
  myst_enable_extensions: [dollarmath, amsmath, colon_fence, deflist]

bibtex_bibfiles:
  - book/references.bib

html:
  # No public repository is known (CITATION.cff and pyproject.toml name none): with one, add
  # `repository: {url: ..., branch: main}` and turn the repository button on.
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  # Jupyter Book 1.0.4 does not pass this to the theme, whose default shows the button anyway;
  # it works offline (the page's source from _sources/, print to PDF): tests/test_browser.py
  use_download_button: true

latex:
  latex_documents:
    targetname: appendage.tex

launch_buttons:
  thebe: false
  binderhub_url: ""
  colab_url: ""

sphinx:
  extra_extensions:
    - sphinx-mathjax-offline
    - sphinx.ext.autodoc         # book/api.md: the API reference, from the package's docstrings
  local_extensions:
    unique_scripts: book/_ext
    paper_numbers: book/_ext     # no Sphinx figure numbers: the book's numbers are the paper's
    build_record: book/_ext      # sources digest, commit, date and versions (book/reproduce.md)
    plain_docstrings: book/_ext  # a docstring's |x| is an absolute value, not a substitution
    glossary_links: book/_ext    # each page links its first use of a glossary term (notation)
    latex_equations: book/_ext   # the PDF: an equation's \tag (the paper's number) typesets
    search_text: book/_ext       # the search's index and summaries without the TeX of the math
  config:
    # The PDF (`make pdf`): Sphinx's LaTeX builder with xelatex (sphinx-jupyterbook-latex
    # imposes it) and Debian's TeX Live. Text in GNU FreeFont (Sphinx's default for xelatex),
    # code in DejaVu Sans Mono, which has the docstrings' ᵀ that FreeMono lacks; math in
    # Latin Modern Math (unicode-math). No index, as in the HTML, so no xindy. bbm.sty: see the
    # file. tests/test_pdf.py checks the result.
    latex_use_xindy: false
    latex_additional_files: ["book/_ext/latex/bbm.sty"]
    latex_elements:
      printindex: ""
      fontpkg: |
        \setmainfont{FreeSerif}[Extension=.otf, UprightFont=*, ItalicFont=*Italic,
          BoldFont=*Bold, BoldItalicFont=*BoldItalic]
        \setsansfont{FreeSans}[Extension=.otf, UprightFont=*, ItalicFont=*Oblique,
          BoldFont=*Bold, BoldItalicFont=*BoldOblique]
        \setmonofont{DejaVu Sans Mono}[Scale=0.85]
    # Markdown that cells display (tables built with IPython's Markdown) is parsed as MyST, with
    # its tables and math; myst-nb's default, CommonMark, prints a table's pipes as text.
    nb_render_markdown_format: myst
    html_context:
      # pydata-sphinx-theme reads the colour mode from local storage, falling back to this
      # template variable; left empty, a fresh browser profile logs "Got invalid theme mode: .".
      default_mode: auto
    bibtex_reference_style: author_year
    # Sphinx would number every figure through the book ("Fig. 5" for the paper's Fig. 3); off,
    # and kept off by book/_ext/paper_numbers.py (sphinx-jupyterbook-latex forces it on).
    # Refer to figures with {ref} or a link, not {numref}.
    numfig: false
    # book/_static/appendage.css: glued numbers in the text's weight, not myst-nb's bold
    html_static_path: ["book/_static"]
    html_css_files: ["appendage.css"]
    suppress_warnings: ["mystnb.unknown_mime_type"]
    # book/api.md: members in the order of the source; no type hints (the signatures have none,
    # and a dataclass's field annotations such as `np.ndarray` would be unresolvable references
    # under -n). No autodoc_default_options: autodoc's defaults are already no members and no
    # undocumented members, and a `false` there would override each directive's `:members:`
    # (and turn `undoc-members` on: Sphinx 7.4 reads any value of a flag option as set).
    autodoc_member_order: bysource
    autodoc_typehints: none
    # The API page is the package's index: no general index and no module index pages, which
    # autodoc would fill (their tables sit bare in the article, which the browser check's overflow
    # rule measures, and the module index's toggles are 11 px images).
    html_use_index: false
    html_domain_indices: false

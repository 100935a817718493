title: "appendage: vibrations of deploying appendages, rederived"
author: the appendage team
copyright: "2026"
only_build_toc_files: true
exclude_patterns: [".venv", "_build", ".pytest_cache", "src", "tests", "benchmarks", ".ci",
                   "README.md", "**/.ipynb_checkpoints", ".git", "book/_ext"]

execute:
  execute_notebooks: force
  timeout: 300
  allow_errors: false
  raise_on_error: true
  stderr_output: warn

parse:
  myst_enable_extensions: [dollarmath, amsmath, colon_fence, deflist]

bibtex_bibfiles:
  - book/references.bib

html:
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  use_download_button: false

launch_buttons:
  thebe: false
  binderhub_url: ""
  colab_url: ""

sphinx:
  extra_extensions:
    - sphinx-mathjax-offline
  local_extensions:
    unique_scripts: book/_ext
  config:
    html_context:
      # pydata-sphinx-theme reads the colour mode from local storage, falling back to this
      # template variable; left empty, a fresh browser profile logs "Got invalid theme mode: .".
      default_mode: auto
    bibtex_reference_style: author_year
    numfig: true
    suppress_warnings: ["mystnb.unknown_mime_type"]

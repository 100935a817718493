"""The built book in a real headless browser, offline, 1400 px wide.

Every page typesets its math, shows its images, logs no console error, links only to pages and
anchors that exist and loads no remote script; and it reads as text, equations, tables and
figures (design.md, notebook conventions). The rules the pages must follow:

1. **No horizontal overflow** at 1400 px: no display equation (`div.math`) and no table is wider
   than the article column, i.e. none needs a horizontal scroll bar (its scroll width exceeds its
   box) or sticks out past the column's content edge. Break long equations (`aligned`, `split`)
   and split or narrow wide tables.
2. **No visible code.** A code cell's input is not visible when the page loads: every code cell is
   tagged `hide-input` (collapsed behind "Show code cell source", e.g. the Checks cells),
   `hide-cell`, `remove-input` or `remove-cell`. The one exception is a cell tagged `show-input`:
   code put there on purpose for the reader to read (an example of the package's use).
3. **Images** carry alt text (not empty, and not the image's file name, which is what Sphinx puts
   there when none is given: in `glue:figure` write `:alt: ...`) and have at least 200 image
   pixels per inch *as displayed*: naturalWidth >= displayed CSS width x 200/96 (a CSS pixel is
   1/96 inch). Chosen over the PNG's pHYs chunk because browsers ignore that label: a PNG tagged
   300 dpi but shown pixel for pixel is 96 dpi on screen and in print. A figure shown across the
   780 px column needs about 1630 px of width (e.g. 8 in at 200 dpi); one shown at natural size
   never passes, so save it at a higher dpi and let the column scale it down. At 400 px wide
   every image also scales down to the column.
4. **Figure and equation numbers are the paper's, or there are none.** The reader holds the
   article, so a number in the book names the paper's figure or equation of that number:
   - an equation shows at most one number, and only a number written in its TeX as
     `\\tag{..}` (the paper's, e.g. `\\tag{16b}`); Sphinx's automatic numbers (from
     `$$ ... $$ (label)`, counted through the book) and MathJax's automatic numbers collide with
     the paper's. Give the equation a target instead, `(label)=` on the line above, and refer to
     it as `[Eq. 16b](#label)`. No tag appears twice on a page.
   - a figure (table) caption numbered "Fig. N" ("Table N") by Sphinx must be the paper's Fig. N
     (its caption says "Fig. N of the paper" or "the paper's Fig. N"); a number in the paper's
     range (Figs. 1-5, Tables 1-2) on anything else collides, and so does a caption that names
     the paper's Fig. M under another number. No number is given twice in the book.
     Sphinx numbers every figure while `numfig` is on, counting through the book, so the
     regenerated figures say "Fig. 3 of the paper" in their caption text and no figure carries
     a Sphinx number (`numfig: false`; refer to figures with `{ref}` or a link, not `{numref}`).
5. **Figures show at least as wide as the figure check assumes.** ``appendage.figures``
   checks every figure's text at ``DISPLAY_WIDTH`` (672) CSS px, the article column in a
   1280-px window: there every image is shown that wide, or at its own pixel width if that is
   narrower (never scaled below it, e.g. by a ``:width:`` option).
6. **No raw TeX in the rendered text**: after MathJax has typeset a page, its text holds no
   literal `$`, `\\(`, `\\)`, `\\[`, `\\]` or `\\'` (TeX that reached the HTML unrendered, e.g. a
   `$` inside glued text or a table cell made by code), and no equation shows TeX as text (a
   `\\` or `$` in the text MathJax sets, e.g. `\\'` inside `\\text{}`) or a TeX error. Code is
   left out, where a `$` or a backslash is legitimate: code cells' inputs, code blocks and
   inline code (`pre`, `code`), and the API page's signatures (`dt.sig`); printed outputs are
   read. The search results' summaries too (search.html?q=... for a few terms, served on the
   loopback interface, as the page fetches the summaries).

Which build is checked: `_build/html`, only if it is current, i.e. the sources digest that
`book/_ext/build_record.py` recorded in it equals the working tree's (`book/`, `src/`,
`_config.yml`, `_toc.yml`). Otherwise, or without a build or Chromium, the tests skip and say what
to run; with `APPENDAGE_REQUIRE_BUILD=1` (as `make test` runs them, right after building) a skip
is a failure. `APPENDAGE_BOOK_HTML=DIR` checks the build in DIR as it is, whatever its sources
(e.g. an old commit's build in a git worktree). Needs Debian's Chromium at /usr/bin/chromium, or
wherever `APPENDAGE_CHROMIUM` points (`make test CHROMIUM=...` sets it).
"""

import importlib.util
import json
import os
import re
import struct
import threading
from collections import defaultdict
from functools import partial
from html import unescape
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from urllib.parse import unquote, urlparse

import pytest

from appendage.figures import DISPLAY_WIDTH

pytestmark = pytest.mark.browser

ROOT = Path(__file__).resolve().parents[1]
CHROMIUM = Path(os.environ.get("APPENDAGE_CHROMIUM", "/usr/bin/chromium"))   # make CHROMIUM=...
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking",
        "--disable-component-update", "--no-first-run", "--disable-sync", "--disable-quic"]
WIDE, NARROW = 1400, 400
COLUMN_WINDOW = 1280   # the window at which appendage.figures.DISPLAY_WIDTH is the column
SEARCHED = ["Bessel", "amplitude", "tension", "deflection", "frequency"]
MIN_DPI = 200
PAPER_NUMBERS = {"Fig.": set(range(1, 6)), "Table": {1, 2}}   # the paper's Figs. 1-5, Tables 1-2

# A page's math is typeset when MathJax has replaced every \( \) and \[ \] of Sphinx's math
# elements by an mjx-container.
STATUS = """() => {
  const article = document.querySelector('article') || document.body;
  const box = article.getBoundingClientRect();
  const right = box.right - parseFloat(getComputedStyle(article).paddingRight);
  const text = (e, n = 70) => e.textContent.replace(/\\s+/g, ' ').trim().slice(0, n);
  const shown = e => { const r = e.getBoundingClientRect(); return r.width > 0 && r.height > 0; };
  const math = [...document.querySelectorAll('.math')];
  const items = window.MathJax && MathJax.startup && MathJax.startup.document
                ? [...MathJax.startup.document.math] : [];
  const tex = new Map(items.filter(i => i.typesetRoot).map(i => [i.typesetRoot, i]));
  const overflows = (e, clip) => e.scrollWidth > e.clientWidth + 1
                                 || e.getBoundingClientRect().right > right + 1
                                 || (clip && clip.getBoundingClientRect().right > right + 1);
  const equations = [...article.querySelectorAll('div.math')].map(d => {
    const c = d.querySelector('mjx-container');
    const item = c && tex.get(c);
    const mml = item ? MathJax.startup.toMML(item.root) : '';
    const row = /<mlabeledtr[^>]*>\\s*<mtd[^>]*>\\s*<mtext[^>]*>([^<]*)<\\/mtext>/g;
    const labels = [...mml.matchAll(row)].map(m => m[1].trim());
    const eqno = d.querySelector('.eqno');
    return {tex: item ? item.math.trim().slice(0, 70) : text(d),
            source: item ? item.math : '',
            sphinx: eqno ? eqno.textContent.replace(/[#¶\\s]/g, '') : null,
            labels,
            overflow: !!c && overflows(d) || (!!c && overflows(c, c.querySelector('mjx-math')))};
  });
  const tables = [...article.querySelectorAll('table')].filter(shown).map(t => {
    const wrap = t.closest('.pst-scrollable-table-container') || t.parentElement;
    return {head: text(t, 50), overflow: overflows(wrap) || overflows(t)};
  });
  const cells = [...article.querySelectorAll('div.cell')].map(c => {
    const input = c.querySelector('.cell_input');
    return {visible: !!input && shown(input) && !input.closest('details:not([open])'),
            tags: [...c.classList].filter(k => k.startsWith('tag_')).map(k => k.slice(4)),
            code: input ? text(input.querySelector('pre') || input, 60) : ''};
  });
  const images = [...article.querySelectorAll('img')].map(i => ({
    src: i.getAttribute('src'), alt: (i.getAttribute('alt') || '').trim(),
    natural: i.naturalWidth, width: i.getBoundingClientRect().width}));
  const captions = [...article.querySelectorAll('figcaption, table > caption')].map(c => {
    const n = c.querySelector('.caption-number');
    const owner = c.closest('figure, table');
    return {id: owner && owner.id || '', number: n ? n.textContent.trim() : null,
            text: text(c, 400)};
  });
  return {
    mathjax: typeof window.MathJax === 'object' && !!window.MathJax.startup,
    math: math.length,
    untypeset: math.filter(e => !e.querySelector('mjx-container'))
                   .map(e => e.textContent.slice(0, 60)),
    brokenImages: [...document.images].filter(i => !(i.complete && i.naturalWidth > 0))
                                      .map(i => i.getAttribute('src')),
    ids: [...document.querySelectorAll('[id]')].map(e => e.id),
    links: [...document.querySelectorAll('a[href]')].map(a => a.getAttribute('href')),
    equations, tables, cells, images, captions,
  };
}"""

# The download button: its source link, and whether its PDF item prints (window.print stubbed).
DOWNLOAD = """() => {
  const source = document.querySelector('.btn-download-source-button');
  const pdf = document.querySelector('.btn-download-pdf-button');
  let printed = false;
  if (pdf) { window.print = () => { printed = true; }; pdf.click(); }
  return {source: source && source.getAttribute('href'), pdf: !!pdf, printed};
}"""

# Text a reader sees that holds raw TeX: [context, match] of each hit in the article, code left
# out (see rule 6).
RAW_TEX = """() => {
  const article = document.querySelector('article') || document.body;
  const code = 'pre:not(.cell_output pre), code, kbd, samp, script, style, mjx-container, '
               + '.cell_input, dt.sig, textarea';
  const tex = /\\$|\\\\[()\\[\\]']/g;
  const hits = [];
  const walker = document.createTreeWalker(article, NodeFilter.SHOW_TEXT);
  for (let node = walker.nextNode(); node; node = walker.nextNode()) {
    if (!node.parentElement || node.parentElement.closest(code)) continue;
    const text = node.textContent;
    for (const m of text.matchAll(tex)) {
      const context = text.slice(Math.max(0, m.index - 40), m.index + 40);
      hits.push([context.replace(/\\s+/g, ' ').trim(), m[0]]);
    }
  }
  // inside an equation: text that MathJax shows as typed (\\text{...} holding TeX) or an error
  const items = window.MathJax && MathJax.startup && MathJax.startup.document
                ? [...MathJax.startup.document.math] : [];
  for (const item of items) {
    const mml = MathJax.startup.toMML(item.root);
    for (const m of mml.matchAll(/<mtext[^>]*>([^<]*)<\\/mtext>/g)) {
      const t = m[1].match(/\\$|\\\\./);
      if (t) hits.push([`equation ${item.math.trim().slice(0, 60)}: text "${m[1].trim()}"`, t[0]]);
    }
    if (/<merror/.test(mml)) hits.push([`equation ${item.math.trim().slice(0, 60)}`, 'error']);
  }
  return hits;
}"""

# The displayed and natural widths of the article's images.
IMAGE_WIDTHS = """() => [...(document.querySelector('article') || document.body)
  .querySelectorAll('img')].map(i => ({src: i.getAttribute('src'), natural: i.naturalWidth,
                                        width: i.getBoundingClientRect().width}))"""

# The search page's results: done when the search has finished and every result's summary has
# loaded.
SEARCH_DONE = """() => {
  const status = document.querySelector('#search-results > p, .search-summary');
  const items = [...document.querySelectorAll('ul.search > li')];
  // a page's result gets a summary (p.context); an API object's, its kind (a span) instead
  return !!status && /found|did not match/i.test(status.textContent)
         && items.every(i => i.querySelector(':scope > p.context, :scope > span'));
}"""

# At 400 px: images that do not shrink to the column.
NARROW_STATUS = """() => {
  const article = document.querySelector('article') || document.body;
  const box = article.getBoundingClientRect();
  const right = Math.min(box.right, document.documentElement.clientWidth) + 1;
  return [...article.querySelectorAll('img')]
    .filter(i => { const r = i.getBoundingClientRect(); return r.width > 0 && r.right > right; })
    .map(i => i.getAttribute('src'));
}"""


def _unusable(reason):
    """Skip, or fail where a build is required (make test)."""
    if os.environ.get("APPENDAGE_REQUIRE_BUILD") == "1":
        pytest.fail(f"{reason} (APPENDAGE_REQUIRE_BUILD=1: a skipped browser check is a failure)")
    pytest.skip(reason)


def _load_build_record():
    spec = importlib.util.spec_from_file_location(
        "appendage_build_record", ROOT / "book" / "_ext" / "build_record.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def html():
    """The build to check: _build/html when current, or APPENDAGE_BOOK_HTML as it is."""
    override = os.environ.get("APPENDAGE_BOOK_HTML")
    where = Path(override).resolve() if override else ROOT / "_build" / "html"
    if not (where / "index.html").exists():
        _unusable(f"no built book at {where}: run `make book`, then `pytest -m browser`")
    if not override:
        build_record = _load_build_record()
        try:
            built = json.loads((where / build_record.RECORD).read_text(encoding="utf-8"))
        except (OSError, ValueError):
            built = {}
        if built.get("sources_sha256") != build_record.sources_digest(ROOT):
            _unusable(f"the book in {where} was not built from the sources in the working tree "
                      "(book/, src/, _config.yml, _toc.yml differ from its build record, or it "
                      "has none): run `make book`, then `pytest -m browser`")
    return where


def _pages(html):
    skip = {"_static", "_sources", "_images", "reports"}
    return sorted(p for p in html.rglob("*.html") if not skip & set(p.relative_to(html).parts))


@pytest.fixture(scope="module")
def visited(html):
    """Open every page once at 1400 px, then at 400 px; return {page: status}."""
    if not CHROMIUM.exists():
        _unusable(f"{CHROMIUM} is missing: `apt-get install chromium` (.ci/run does this), "
                  "or point APPENDAGE_CHROMIUM at a Chromium")
    playwright = pytest.importorskip("playwright.sync_api", reason="playwright is not installed")

    results = {}
    with playwright.sync_playwright() as p:
        browser = p.chromium.launch(executable_path=str(CHROMIUM), args=ARGS)
        context = browser.new_context(offline=True, viewport={"width": WIDE, "height": 900})
        for path in _pages(html):
            page = context.new_page()
            errors = []
            page.on("console", lambda m, e=errors: m.type == "error" and e.append(m.text))
            page.on("pageerror", lambda exc, e=errors: e.append(f"page error: {exc}"))
            page.goto(path.as_uri(), wait_until="load")
            if 'http-equiv="refresh"' in path.read_text(encoding="utf-8").lower():
                # the root index.html redirects: wait for the page it leads to
                uri = path.as_uri()
                page.wait_for_url(lambda url, uri=uri: url != uri)
                page.wait_for_load_state("load")
            page.wait_for_function(
                "() => !document.querySelector('.math') || (window.MathJax && MathJax.startup"
                " && MathJax.startup.promise && document.querySelector('mjx-container'))",
                timeout=20_000)
            page.evaluate("() => window.MathJax && MathJax.startup && MathJax.startup.promise")
            status = page.evaluate(STATUS)
            status["download"] = page.evaluate(DOWNLOAD)
            status["errors"] = errors
            status["raw_tex"] = page.evaluate(RAW_TEX)
            if status["images"]:
                page.set_viewport_size({"width": COLUMN_WINDOW, "height": 900})
                status["column_images"] = page.evaluate(IMAGE_WIDTHS)
                page.set_viewport_size({"width": NARROW, "height": 900})
                status["narrow"] = page.evaluate(NARROW_STATUS)
            # the root index.html redirects to the root page: check what the browser shows
            shown = Path(unquote(urlparse(page.url).path))
            status["name"] = shown.relative_to(html).as_posix() if shown.is_relative_to(html) \
                else shown.name
            results[shown] = status
            page.close()
        browser.close()
    return results


def _report(problems, what):
    assert not problems, f"{len(problems)} {what}:\n" + "\n".join(problems)


def test_every_page_was_opened(visited, html):
    names = {p.relative_to(html).as_posix() for p in visited}
    for page in ["book/index.html", "book/model.html", "book/uniform.html", "book/exponential.html",
                 "book/square.html", "book/tether.html", "book/amplitude-laws.html",
                 "book/errata.html", "book/reproduce.html", "book/references.html"]:
        assert page in names, f"{page} was not built"


def test_math_is_typeset_offline(visited):
    pages_with_math = [p for p, s in visited.items() if s["math"]]
    assert pages_with_math, "no page has math: the check would be vacuous"
    for status in visited.values():
        assert not status["untypeset"], f"{status['name']}: untypeset {status['untypeset'][:3]}"


def test_images_load(visited):
    for status in visited.values():
        assert not status["brokenImages"], f"{status['name']}: broken {status['brokenImages']}"


def test_no_console_errors(visited):
    for status in visited.values():
        assert not status["errors"], f"{status['name']}: {status['errors']}"


def test_internal_links_resolve(visited):
    ids = {path.resolve(): set(status["ids"]) for path, status in visited.items()}
    broken = []
    for path, status in visited.items():
        for href in status["links"]:
            url = urlparse(href)
            if url.scheme in ("http", "https", "mailto", "data", "javascript"):
                continue
            target = (path.parent / unquote(url.path)).resolve() if url.path else path.resolve()
            if not target.exists():
                broken.append(f"{status['name']} -> {href}")
            elif (url.fragment and target.suffix == ".html" and target in ids
                  and url.fragment not in ids[target]):
                broken.append(f"{status['name']} -> {href} (no such anchor)")
    _report(broken, "broken internal links")


def test_no_cdn_scripts(html):
    for path in _pages(html):
        text = path.read_text(encoding="utf-8")
        remote = re.search(r"<script[^>]+src=\"https?://", text)
        assert not remote, f"{path.name} loads a remote script"


def test_tables_render_as_tables(html):
    """A Markdown table a cell displays is a table, not a paragraph of pipes (myst-nb parses
    displayed Markdown as CommonMark, without tables, unless told MyST: _config.yml)."""
    printed = []
    for path in _pages(html):
        for match in re.finditer(r"<p>\|([^<]{0,60})", path.read_text(encoding="utf-8")):
            printed.append(f"{path.relative_to(html)}: |{match.group(1)}")
    _report(printed, "tables printed as text")


def test_download_button_works(visited):
    """The download button offers the page's source, which exists, and a PDF print that prints."""
    problems = []
    for path, status in visited.items():
        download = status["download"]
        if not download["source"]:
            if status["name"].startswith("book/"):   # genindex and search have no source
                problems.append(f"{status['name']}: no download button")
            continue
        source = (path.parent / unquote(urlparse(download["source"]).path)).resolve()
        if not source.is_file() or source.stem != path.stem:
            problems.append(f"{status['name']}: the download button offers {download['source']}")
        if download["pdf"] and not download["printed"]:
            problems.append(f"{status['name']}: the download button's PDF item does not print")
    _report(problems, "download buttons that do not work")


def test_no_horizontal_overflow(visited):
    """Rule 1: display math and tables fit the article column at 1400 px."""
    problems = []
    for status in visited.values():
        problems += [f"{status['name']}: equation wider than the column: {e['tex']}"
                     for e in status["equations"] if e["overflow"]]
        problems += [f"{status['name']}: table wider than the column: {t['head']}"
                     for t in status["tables"] if t["overflow"]]
    _report(problems, "overflowing equations or tables")


def test_no_visible_code(visited):
    """Rule 2: code-cell inputs are hidden unless tagged show-input."""
    problems = []
    for status in visited.values():
        shown = [c for c in status["cells"] if c["visible"] and "show-input" not in c["tags"]]
        problems += [f"{status['name']}: visible code cell {c['code']!r} (tags {c['tags']})"
                     for c in shown]
    _report(problems, "visible code cells (tag them hide-input or remove-input)")


def _png_dpi(path):
    """The resolution a PNG declares in its pHYs chunk (dots per inch), or None."""
    try:
        data = path.read_bytes()
    except OSError:
        return None
    at = data.find(b"pHYs")
    if at < 0 or data[:8] != b"\x89PNG\r\n\x1a\n":
        return None
    x, _, unit = struct.unpack(">IIB", data[at + 4:at + 13])
    return round(x * 0.0254) if unit == 1 else None


def test_images_have_alt_text_and_200_dpi(visited):
    """Rule 3: alt text, >= 200 image pixels per displayed inch, and scaling at 400 px."""
    problems = []
    for path, status in visited.items():
        for image in status["images"]:
            src = image["src"] or ""
            name = Path(urlparse(src).path).name
            if not image["alt"] or image["alt"] in (src, name) or image["alt"].endswith(name):
                problems.append(f"{status['name']}: image without alt text: {name}")
            if image["width"] > 0 and image["natural"] * 96 < MIN_DPI * image["width"] - 0.5:
                dpi = image["natural"] * 96 / image["width"]
                declared = _png_dpi(path.parent / unquote(urlparse(src).path))
                problems.append(
                    f"{status['name']}: {name} is {dpi:.0f} dpi as displayed ({image['natural']}"
                    f" px shown {image['width']:.0f} px wide; PNG says {declared} dpi), under"
                    f" {MIN_DPI}: needs >= {image['width'] * MIN_DPI / 96:.0f} px")
        problems += [f"{status['name']}: image wider than the column at {NARROW} px: {src}"
                     for src in status.get("narrow", [])]
    _report(problems, "image problems")


# "the paper's Fig. 2" (straight or curly apostrophe) or "Fig. 2 of the paper" in a caption
_CLAIM = re.compile(r"(?:the paper['\u2019]s (Fig\.|Table)\s*(\d+)"
                    r"|(Fig\.|Table)\s*(\d+) of the paper)", re.IGNORECASE)


def test_numbers_are_the_papers(visited):
    """Rule 4: no automatic, duplicate or colliding equation, figure or table numbers."""
    problems = []
    given = defaultdict(list)
    for status in visited.values():
        page = status["name"]
        tags = defaultdict(int)
        for equation in status["equations"]:
            # either side may carry HTML entities ("&#x2013;" for the en dash of "36a–36c")
            written = [unescape(w).strip()
                       for w in re.findall(r"\\tag\*?\{([^}]*)\}", equation["source"])]
            numbers = [*([equation["sphinx"]] if equation["sphinx"] else []), *equation["labels"]]
            if equation["sphinx"]:
                problems.append(f"{page}: equation numbered {equation['sphinx']} by Sphinx's count,"
                                f" not the paper's: {equation['tex']}")
            for label in equation["labels"]:
                if unescape(label).strip("()") not in written:
                    problems.append(f"{page}: equation numbered {label} by MathJax's count: "
                                    f"{equation['tex']}")
            if len(numbers) > len(equation["labels"]) and equation["labels"]:
                problems.append(f"{page}: equation with two numbers {numbers}: {equation['tex']}")
            for label in equation["labels"]:
                tags[label] += 1
        problems += [f"{page}: equation number {tag} appears {count} times"
                     for tag, count in tags.items() if count > 1]
        for caption in status["captions"]:
            if not caption["number"]:
                continue
            match = re.match(r"(Fig\.|Table)\s*(\d+)", caption["number"])
            if not match:
                problems.append(f"{page}: unexpected caption number {caption['number']!r}")
                continue
            kind, number = match.group(1), int(match.group(2))
            given[(kind, number)].append(f"{page}#{caption['id']}")
            rest = caption["text"][len(caption["number"]):]
            claim = _CLAIM.search(rest)
            if claim:
                claimed_kind = (claim.group(1) or claim.group(3)).capitalize()
                claimed = int(claim.group(2) or claim.group(4))
                if (claimed_kind, claimed) != (kind, number):
                    problems.append(f"{page}#{caption['id']}: numbered {kind} {number} but"
                                    f" regenerates the paper's {claimed_kind} {claimed}")
            elif number in PAPER_NUMBERS[kind]:
                problems.append(f"{page}#{caption['id']}: numbered {kind} {number}, the number of"
                                f" the paper's {kind} {number}, which it is not")
    problems += [f"{kind} {number} is given {len(where)} times: {', '.join(where)}"
                 for (kind, number), where in given.items() if len(where) > 1]
    _report(problems, "colliding or duplicate numbers")


def test_figures_show_as_wide_as_the_figure_check_assumes(visited):
    """Rule 5: at a 1280-px window every image is shown DISPLAY_WIDTH px wide, or at its own
    width if narrower: the premise of appendage.figures' text-size check."""
    shown = [image for status in visited.values() for image in status.get("column_images", [])]
    assert shown, "no page has images: the check would be vacuous"
    problems = [f"{status['name']}: {Path(urlparse(image['src'] or '').path).name} shows "
                f"{image['width']:.0f} px wide, under {min(DISPLAY_WIDTH, image['natural'])}"
                for status in visited.values() for image in status.get("column_images", [])
                if image["width"] < min(DISPLAY_WIDTH, image["natural"]) - 0.5]
    _report(problems, f"images narrower than the figure check assumes at {COLUMN_WINDOW} px")


def test_no_raw_tex_in_the_rendered_text(visited):
    """Rule 6: no $, \\(, \\), \\[, \\] or \\' in a page's text after MathJax (code left out)."""
    problems = list(dict.fromkeys(f"{status['name']}: {match!r} in \u201c{context}\u201d"
                                  for status in visited.values()
                                  for context, match in status["raw_tex"]))
    _report(problems, "raw TeX in rendered text")


@pytest.fixture(scope="module")
def served(html):
    """The build served on the loopback interface (the search page fetches its summaries, which
    a file:// page may not); stopped after the module's tests."""
    handler = partial(_QuietHandler, directory=str(html))
    server = ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}"
    finally:
        server.shutdown()
        server.server_close()
        thread.join(timeout=10)


class _QuietHandler(SimpleHTTPRequestHandler):
    def log_message(self, format, *args):
        pass


def test_no_raw_tex_in_the_search_results(served):
    """Rule 6 for the search page: the summaries of the results for SEARCHED."""
    if not CHROMIUM.exists():
        _unusable(f"{CHROMIUM} is missing: `apt-get install chromium`")
    playwright = pytest.importorskip("playwright.sync_api", reason="playwright is not installed")
    summaries, problems = {}, []
    with playwright.sync_playwright() as p:
        browser = p.chromium.launch(executable_path=str(CHROMIUM), args=ARGS)
        context = browser.new_context(viewport={"width": WIDE, "height": 900})
        # nothing but the served build may load
        context.route("**/*", lambda route: route.continue_()
                      if route.request.url.startswith(served) else route.abort())
        page = context.new_page()
        for term in SEARCHED:
            page.goto(f"{served}/search.html?q={term}", wait_until="load")
            page.wait_for_function(SEARCH_DONE, timeout=30_000)
            summaries[term] = page.evaluate(
                "() => [...document.querySelectorAll('ul.search > li')].map(i => i.innerText)")
        browser.close()
    assert any(summaries.values()), "no search found anything: the check would be vacuous"
    for term, results in summaries.items():
        for result in results:
            for match in re.finditer(r"\$|\\[()\[\]']", result):
                context = result[max(0, match.start() - 40):match.start() + 40]
                problems.append(f"search {term!r}: {match.group(0)!r} in "
                                f"\u201c{' '.join(context.split())}\u201d")
    _report(problems, "raw TeX in the search results")

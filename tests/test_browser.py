"""The built book in a real headless browser, offline: every page typesets its math, shows its
images, logs no console error, and links only to pages and anchors that exist.

Run after `make book` (`make test` does both); needs Debian's Chromium at /usr/bin/chromium."""

import re
from pathlib import Path
from urllib.parse import unquote, urlparse

import pytest

pytestmark = pytest.mark.browser

HTML = Path(__file__).resolve().parents[1] / "_build" / "html"
CHROMIUM = Path("/usr/bin/chromium")
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking",
        "--disable-component-update", "--no-first-run", "--disable-sync", "--disable-quic"]

# A page's math is typeset when MathJax has replaced every \( \) and \[ \] of Sphinx's math
# elements by an mjx-container.
STATUS = """() => {
  const math = [...document.querySelectorAll('.math')];
  return {
    mathjax: typeof window.MathJax === 'object' && !!window.MathJax.startup,
    math: math.length,
    untypeset: math.filter(e => !e.querySelector('mjx-container'))
                   .map(e => e.textContent.slice(0, 60)),
    brokenImages: [...document.images].filter(i => !(i.complete && i.naturalWidth > 0))
                                      .map(i => i.getAttribute('src')),
    ids: [...document.querySelectorAll('[id]')].map(e => e.id),
    links: [...document.querySelectorAll('a[href]')].map(a => a.getAttribute('href')),
  };
}"""


def _pages():
    skip = {"_static", "_sources", "_images", "reports"}
    return sorted(p for p in HTML.rglob("*.html") if not skip & set(p.relative_to(HTML).parts))


@pytest.fixture(scope="module")
def visited():
    """Open every page once; return {page: status} with console errors added."""
    if not (HTML / "index.html").exists():
        pytest.fail(f"no built book at {HTML}: run `make book` first")
    if not CHROMIUM.exists():
        pytest.fail(f"{CHROMIUM} is missing: `apt-get install chromium` (.ci/run does this)")
    from playwright.sync_api import sync_playwright

    results = {}
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=str(CHROMIUM), args=ARGS)
        context = browser.new_context(offline=True)
        for path in _pages():
            page = context.new_page()
            errors = []
            page.on("console", lambda m, e=errors: m.type == "error" and e.append(m.text))
            page.on("pageerror", lambda exc, e=errors: e.append(f"page error: {exc}"))
            page.goto(path.as_uri(), wait_until="load")
            page.wait_for_function(
                "() => !document.querySelector('.math') || (window.MathJax && MathJax.startup"
                " && MathJax.startup.promise && document.querySelector('mjx-container'))",
                timeout=20_000)
            page.evaluate("() => window.MathJax && MathJax.startup && MathJax.startup.promise")
            status = page.evaluate(STATUS)
            status["errors"] = errors
            # the root index.html redirects to the root page: check what the browser shows
            results[Path(unquote(urlparse(page.url).path))] = status
            page.close()
        browser.close()
    return results


def test_every_page_was_opened(visited):
    names = {p.relative_to(HTML).as_posix() for p in visited}
    for page in ["book/index.html", "book/model.html", "book/uniform.html", "book/exponential.html",
                 "book/square.html", "book/tether.html", "book/amplitude-laws.html",
                 "book/errata.html", "book/references.html"]:
        assert page in names, f"{page} was not built"


def test_math_is_typeset_offline(visited):
    pages_with_math = [p for p, s in visited.items() if s["math"]]
    assert pages_with_math, "no page has math: the check would be vacuous"
    for path, status in visited.items():
        assert not status["untypeset"], f"{path.name}: untypeset math {status['untypeset'][:3]}"


def test_images_load(visited):
    for path, status in visited.items():
        assert not status["brokenImages"], f"{path.name}: broken images {status['brokenImages']}"


def test_no_console_errors(visited):
    for path, status in visited.items():
        assert not status["errors"], f"{path.name}: {status['errors']}"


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
                broken.append(f"{path.name} -> {href}")
            elif (url.fragment and target.suffix == ".html" and target in ids
                  and url.fragment not in ids[target]):
                broken.append(f"{path.name} -> {href} (no such anchor)")
    assert not broken, "broken internal links:\n" + "\n".join(broken)


def test_no_cdn_scripts():
    for path in _pages():
        html = path.read_text(encoding="utf-8")
        remote = re.search(r"<script[^>]+src=\"https?://", html)
        assert not remote, f"{path.name} loads a remote script"

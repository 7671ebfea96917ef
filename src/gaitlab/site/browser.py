"""Pages as a reader sees them: loaded over file:// in headless Chromium, offline.

Used by the tests (every page of the site and every notebook HTML) and by the
pipeline (the landing page's screenshot).  The browser is Debian's chromium
(`scripts/install_browser.sh`), driven by playwright; playwright's own browser
download is not used.  Chromium runs with a fresh profile (playwright's default),
the network is cut three ways (the context is offline, every non-file request is
aborted and counted as a failure, background networking is off) and no flag
loosens file:// (a reader's browser has none either).
"""
from __future__ import annotations

import os
import re
from contextlib import contextmanager
from dataclasses import dataclass, field
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

CHROMIUM = Path(os.environ.get("GAITLAB_CHROMIUM", "/usr/bin/chromium"))
FLAGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
         "--disable-component-update", "--disable-sync"]
WIDTH, HEIGHT = 1280, 900

# visible text outside code and rendered math; what MathJax did not typeset shows here
VISIBLE_TEXT_JS = """() => {
  const skip = 'pre, code, kbd, samp, script, style, textarea, mjx-container, .highlight, .MathJax';
  const out = [];
  const walk = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
  for (let n = walk.nextNode(); n; n = walk.nextNode()) {
    const el = n.parentElement;
    if (!el || el.closest(skip)) continue;
    if (!el.checkVisibility()) continue;
    out.push(n.textContent);
  }
  return out.join(' ');
}"""

WAIT_MATH_JS = """async () => {
  if (window.MathJax && MathJax.startup && MathJax.startup.promise) await MathJax.startup.promise;
}"""

PAGE_FACTS_JS = """() => ({
  broken_images: [...document.images].filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.src),
  links: [...document.querySelectorAll('a[href]')].map(a => a.href),
  scroll_width: document.documentElement.scrollWidth,
  width: window.innerWidth,
})"""


@dataclass
class PageReport:
    failed_requests: list[str] = field(default_factory=list)
    console_errors: list[str] = field(default_factory=list)
    raw_math: list[str] = field(default_factory=list)
    broken_images: list[str] = field(default_factory=list)
    links: list[str] = field(default_factory=list)
    overflow_px: int = 0


def available() -> bool:
    return CHROMIUM.is_file() and os.access(CHROMIUM, os.X_OK)


@contextmanager
def offline_page():
    """A headless Chromium page at 1280 px, offline, recording failures into ``page.report``."""
    from playwright.sync_api import sync_playwright

    if not available():
        raise FileNotFoundError(f"no Chromium at {CHROMIUM} (scripts/install_browser.sh installs Debian's)")
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=str(CHROMIUM), args=FLAGS, headless=True)
        try:
            context = browser.new_context(viewport={"width": WIDTH, "height": HEIGHT}, offline=True,
                                          device_scale_factor=1)
            page = context.new_page()
            yield page
        finally:
            browser.close()


def _raw_math(text: str) -> list[str]:
    found = re.findall(r"\$[^$\n]{1,80}\$", text) + re.findall(r"\\[A-Za-z]{2,}", text)
    return sorted(set(found))


def load(page, path: Path) -> PageReport:
    """Open one file, wait for math, and report what a reader would see go wrong."""
    rep = PageReport()

    def on_request_failed(req):
        rep.failed_requests.append(f"{req.url} ({req.failure})")

    def on_console(msg):
        if msg.type == "error":
            rep.console_errors.append(msg.text)

    def on_route(route):
        if route.request.url.startswith("file://"):
            route.continue_()
        else:
            rep.failed_requests.append(f"{route.request.url} (network request: refused offline)")
            route.abort()

    page.on("requestfailed", on_request_failed)
    page.on("console", on_console)
    page.on("pageerror", lambda err: rep.console_errors.append(f"uncaught: {err}"))
    page.route("**/*", on_route)
    try:
        page.goto(path.resolve().as_uri(), wait_until="load")
        page.evaluate(WAIT_MATH_JS)
        page.wait_for_load_state("networkidle")
        rep.raw_math = _raw_math(page.evaluate(VISIBLE_TEXT_JS))
        facts = page.evaluate(PAGE_FACTS_JS)
    finally:
        page.remove_listener("requestfailed", on_request_failed)
        page.remove_listener("console", on_console)
        page.unroute("**/*", on_route)
    rep.broken_images = facts["broken_images"]
    rep.links = facts["links"]
    rep.overflow_px = max(0, facts["scroll_width"] - facts["width"])
    return rep


class _Ids(HTMLParser):
    def __init__(self):
        super().__init__()
        self.ids: set[str] = set()

    def handle_starttag(self, tag, attrs):
        for k, v in attrs:
            if k in ("id", "name") and v:
                self.ids.add(v)


_ID_CACHE: dict[Path, set[str]] = {}


def ids_of(path: Path) -> set[str]:
    if path not in _ID_CACHE:
        parser = _Ids()
        parser.feed(path.read_text(errors="replace"))
        _ID_CACHE[path] = parser.ids
    return _ID_CACHE[path]


def broken_links(links: list[str]) -> list[str]:
    """Internal links (file://) whose file is missing or whose #anchor the file does not define."""
    bad = []
    for url in links:
        parts = urlsplit(url)
        if parts.scheme != "file":
            continue  # external links are allowed as text a reader may follow when online; none is loaded
        target = Path(unquote(parts.path))
        if target.is_dir():
            target = target / "index.html"
        if not target.is_file():
            bad.append(f"{url} (no such file)")
        elif parts.fragment and target.suffix == ".html" and unquote(parts.fragment) not in ids_of(target):
            bad.append(f"{url} (no anchor #{unquote(parts.fragment)})")
    return bad


def screenshot(page_path: Path, png: Path) -> Path:
    """The page at 1280 px, full length, as a reader opens it offline; written atomically."""
    png.parent.mkdir(parents=True, exist_ok=True)
    with offline_page() as page:
        rep = load(page, page_path)
        if rep.failed_requests or rep.console_errors:
            raise RuntimeError(f"{page_path}: failed requests {rep.failed_requests}, console errors {rep.console_errors}")
        tmp = png.with_name(f".{png.name}.part.png")  # moved into place only once complete
        try:
            page.screenshot(path=str(tmp), full_page=True, animations="disabled")
            os.replace(tmp, png)
        finally:
            tmp.unlink(missing_ok=True)
    return png

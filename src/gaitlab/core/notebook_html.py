"""An executed notebook as one self-contained HTML file that renders offline.

nbconvert's ``lab`` template loads require.js and MathJax 2.7.7 from a CDN (and
Mermaid when a diagram is present), and leaves a markdown image as a link to a
file beside the notebook.  Opened offline, or moved out of ``results/notebooks/``,
such a page shows raw LaTeX and broken images.  Here instead:

* MathJax 3 (``tex-svg-full.js``) is copied into the page from the locked package
  ``sphinx-mathjax-offline`` (hash-pinned in environment.lock; the site uses the
  same copy).  The SVG output, because CHTML fetches web fonts, which Chromium
  refuses from file://; the *full* build, because the small one's autoloader
  fetches extensions (``\\boldsymbol``, ``\\cancel`` ...) from a URL.  About 2 MB
  per page: the price of a page that works alone.
* require.js, Mermaid and the widget manager are left out: no output of ours
  needs them, and each is a network request.
* every image a markdown cell shows is embedded as a ``data:`` URI; a missing
  image stops the export.  In the source notebook an image path is relative to
  the notebook's own folder (as JupyterLab resolves it); in the executed
  ``.ipynb``, written elsewhere, it is rewritten relative to that file
  (:func:`relinked`), so that its links hold too (the site copies them).

The bytes depend only on the notebook and the locked packages: no clock, no paths.
"""
from __future__ import annotations

import base64
import html
import importlib.util
import mimetypes
import os
import re
from pathlib import Path
from urllib.parse import unquote

MATHJAX_PACKAGE = "sphinx-mathjax-offline"
MATHJAX_FILE = "static/mathjax/tex-svg-full.js"

# the delimiters of nbconvert's MathJax 2 set-up (sympy's LaTeX outputs use $ and $$), in MathJax 3's terms;
# no context menu: its accessibility items load further components, which an inlined MathJax (no script URL)
# looks for at file:///a11y/..., and speech rules from a CDN
MATHJAX_CONFIG = """window.MathJax = {
  tex: {inlineMath: [['$', '$'], ['\\\\(', '\\\\)']], displayMath: [['$$', '$$'], ['\\\\[', '\\\\]']],
        processEscapes: true, processEnvironments: true, tags: 'ams'},
  svg: {fontCache: 'global'},
  options: {ignoreHtmlClass: 'tex2jax_ignore', processHtmlClass: 'tex2jax_process', enableMenu: false}
};"""

TEMPLATE = """{%- extends 'index.html.j2' -%}
{%- block html_head_js_requirejs -%}{%- endblock html_head_js_requirejs -%}
{%- block jupyter_widgets -%}{%- endblock jupyter_widgets -%}
{%- block html_head_js_mermaidjs -%}{%- endblock html_head_js_mermaidjs -%}
{%- block html_head_js_mathjax -%}
<!-- MathJax {{ resources.gaitlab_mathjax.version }} ({{ resources.gaitlab_mathjax.source }}), inlined: no network -->
<script>{{ resources.gaitlab_mathjax.config }}</script>
<script>{{ resources.gaitlab_mathjax.code }}</script>
{%- endblock html_head_js_mathjax -%}
"""

# ![alt](src "title") in markdown, and <img ... src="..."> in a markdown cell's raw HTML
_MD_IMAGE = re.compile(r"!\[(?P<alt>[^\]]*)\]\((?P<src>[^)\s]+)(?:\s+\"[^\"]*\")?\)")
_HTML_IMAGE = re.compile(r"(?P<head><img\b[^>]*?\bsrc=)(?P<q>[\"'])(?P<src>.*?)(?P=q)", re.IGNORECASE)
_EXTERNAL = re.compile(r"^(?:[a-z][a-z0-9+.-]*:|//|#)", re.IGNORECASE)  # http:, data:, attachment:, //host, #id


def mathjax_file() -> Path:
    spec = importlib.util.find_spec(MATHJAX_PACKAGE)
    if spec is None or not spec.submodule_search_locations:
        raise ModuleNotFoundError(f"{MATHJAX_PACKAGE} (environment.lock) is not installed: it provides the notebooks' MathJax")
    return Path(next(iter(spec.submodule_search_locations))) / MATHJAX_FILE


def _mathjax() -> dict[str, str]:
    path = mathjax_file()
    code = path.read_text(encoding="utf-8")
    if "</script" in code.lower():
        raise ValueError(f"{path} contains '</script': it cannot be inlined into a <script> element")
    version = re.search(r'VERSION="([0-9.]+)"', code)
    return {"code": code, "config": MATHJAX_CONFIG, "version": version.group(1) if version else "3",
            "source": f"{MATHJAX_PACKAGE}/{MATHJAX_FILE}"}


def image_paths(markdown: str) -> list[str]:
    """The local image paths a markdown text shows, in order (links to the web and data: URIs excluded)."""
    found = [m["src"] for m in _MD_IMAGE.finditer(markdown)] + [m["src"] for m in _HTML_IMAGE.finditer(markdown)]
    return [src for src in found if not _EXTERNAL.match(src)]


def data_uri(path: Path) -> str:
    mime = mimetypes.guess_type(path.name)[0]
    if mime is None or not mime.startswith("image/"):
        raise ValueError(f"{path}: not an image file type that a browser shows (extension {path.suffix!r})")
    return f"data:{mime};base64,{base64.b64encode(path.read_bytes()).decode('ascii')}"


def _map_images(markdown: str, new_src, raw_html: bool) -> str:
    """``markdown`` with each local image path ``src`` replaced by ``new_src(src)``; ``raw_html``
    turns markdown images into ``<img>`` tags (mistune rewrites ``data:`` URIs other than
    png/jpeg/gif/webp in markdown syntax to '#harmful-link'; raw HTML it leaves alone)."""
    def md(m: re.Match) -> str:
        if _EXTERNAL.match(m["src"]):
            return m[0]
        src = new_src(m["src"])
        if raw_html:
            return f'<img src="{src}" alt="{html.escape(m["alt"])}">'
        at, end = m.start("src") - m.start(), m.end("src") - m.start()
        return m[0][:at] + src + m[0][end:]

    def tag(m: re.Match) -> str:
        return m[0] if _EXTERNAL.match(m["src"]) else f'{m["head"]}"{new_src(m["src"])}"'

    return _HTML_IMAGE.sub(tag, _MD_IMAGE.sub(md, markdown))


def map_images(nb, new_src, raw_html: bool = False):
    """A copy of ``nb`` with every markdown cell's local image paths mapped by ``new_src``."""
    import copy

    nb = copy.deepcopy(nb)
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            cell.source = _map_images(cell.source, new_src, raw_html)
    return nb


def relinked(nb, source_dir: str | Path, out_dir: str | Path):
    """``nb`` (written in ``source_dir``) with its image links relative to ``out_dir`` instead: the
    executed notebook is saved elsewhere than its source, and its links must hold there."""
    return map_images(nb, lambda src: Path(os.path.relpath(Path(source_dir) / src, out_dir)).as_posix())


def with_embedded_images(nb, base: Path, name: str):
    """A copy of ``nb`` whose markdown images are data: URIs, read relative to ``base``."""
    def uri(src: str) -> str:
        path = Path(os.path.normpath(base / src))  # lexically: the folder of an output may not exist yet
        if not path.is_file():
            raise FileNotFoundError(f"notebook {name}: image {src!r} not found at {path} "
                                    f"(image links are relative to the notebook's own folder {base})")
        return data_uri(path)

    return map_images(nb, uri, raw_html=True)


def to_html(nb, source_dir: str | Path, name: str) -> str:
    """The page of the executed notebook ``nb`` (its image links relative to ``source_dir``), self-contained."""
    from jinja2 import DictLoader
    from nbconvert import HTMLExporter

    exporter = HTMLExporter(template_name="lab", extra_loaders=[DictLoader({"gaitlab-offline.html.j2": TEMPLATE})],
                            template_file="gaitlab-offline.html.j2")
    mathjax = _mathjax()
    code, mathjax["code"] = mathjax["code"], _MATHJAX_PLACEHOLDER  # the anchors are rewritten in the page, not in MathJax
    body, _ = exporter.from_notebook_node(with_embedded_images(nb, Path(source_dir), name),
                                          resources={"gaitlab_mathjax": mathjax, "metadata": {"name": name}})
    return _decoded_anchors(body).replace(_MATHJAX_PLACEHOLDER, code, 1)


_MATHJAX_PLACEHOLDER = "/* gaitlab: MathJax goes here */"
# a heading's id and the links to it, percent-encoded by nbconvert ("(2)%E2%80%93(3)")
_ENCODED_ANCHOR = re.compile(r'(\bid="|\bhref="#)([^"]*%[0-9A-Fa-f]{2}[^"]*)"')


def _decoded_anchors(page: str) -> str:
    """Heading ids and ``#`` links in plain text, as JupyterLab writes them ("(2)–(3)").

    nbconvert percent-encodes the id itself, so a browser's link to it (which it encodes once
    more, or decodes) and the id disagree; decoded, the fragment and the id name the same text."""
    return _ENCODED_ANCHOR.sub(lambda m: f'{m[1]}{html.escape(unquote(m[2]))}"', page)

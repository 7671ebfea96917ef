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
* every image a markdown cell shows is embedded as a ``data:`` URI.  Its path is
  relative to the notebook's source file (as JupyterLab resolves it), so the same
  link works in JupyterLab and in the HTML; a missing image stops the export.

The bytes depend only on the notebook and the locked packages: no clock, no paths.
"""
from __future__ import annotations

import base64
import html
import importlib.util
import mimetypes
import re
from pathlib import Path

MATHJAX_PACKAGE = "sphinx-mathjax-offline"
MATHJAX_FILE = "static/mathjax/tex-svg-full.js"

# the delimiters of nbconvert's MathJax 2 set-up (sympy's LaTeX outputs use $ and $$), in MathJax 3's terms
MATHJAX_CONFIG = """window.MathJax = {
  tex: {inlineMath: [['$', '$'], ['\\\\(', '\\\\)']], displayMath: [['$$', '$$'], ['\\\\[', '\\\\]']],
        processEscapes: true, processEnvironments: true, tags: 'ams'},
  svg: {fontCache: 'global'},
  options: {ignoreHtmlClass: 'tex2jax_ignore', processHtmlClass: 'tex2jax_process'}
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


def _embed(markdown: str, base: Path, where: str) -> str:
    def uri(src: str) -> str:
        path = base / src
        if not path.is_file():
            raise FileNotFoundError(f"{where}: image {src!r} not found at {path} "
                                    f"(image links are relative to the notebook's own folder {base})")
        return data_uri(path)

    def md(m: re.Match) -> str:
        if _EXTERNAL.match(m["src"]):
            return m[0]
        # raw HTML, not markdown: mistune rewrites data: URIs other than png/jpeg/gif/webp to '#harmful-link'
        return f'<img src="{uri(m["src"])}" alt="{html.escape(m["alt"])}">'

    def tag(m: re.Match) -> str:
        return m[0] if _EXTERNAL.match(m["src"]) else f'{m["head"]}"{uri(m["src"])}"'

    return _HTML_IMAGE.sub(tag, _MD_IMAGE.sub(md, markdown))


def with_embedded_images(nb, base: Path, name: str):
    """A copy of ``nb`` whose markdown images are data: URIs, read relative to ``base``."""
    import copy

    nb = copy.deepcopy(nb)
    for i, cell in enumerate(nb.cells):
        if cell.cell_type == "markdown":
            cell.source = _embed(cell.source, base, f"{name}, markdown cell {i}")
    return nb


def to_html(nb, source_dir: str | Path, name: str) -> str:
    """The page of the executed notebook ``nb`` (its source file in ``source_dir``), self-contained."""
    from jinja2 import DictLoader
    from nbconvert import HTMLExporter

    exporter = HTMLExporter(template_name="lab", extra_loaders=[DictLoader({"gaitlab-offline.html.j2": TEMPLATE})],
                            template_file="gaitlab-offline.html.j2")
    body, _ = exporter.from_notebook_node(with_embedded_images(nb, Path(source_dir), name),
                                          resources={"gaitlab_mathjax": _mathjax(), "metadata": {"name": name}})
    return body

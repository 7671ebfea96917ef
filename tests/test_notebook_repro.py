"""Executed notebooks are byte-reproducible (split stdout/stderr streams are merged), and their HTML
is one self-contained file that renders offline (MathJax and images inlined, nothing fetched)."""
import multiprocessing
import shutil
import time

import nbformat
import pytest

from gaitlab.core.notebook import _merge_streams, execute
from gaitlab.site import browser

# prints in bursts with pauses longer than the kernel's flush interval, so that
# one cell's stdout arrives as several stream messages, differently each run
NOTEBOOK = '''# %%
import sys, time
for i in range(6):
    print("line", i)
    sys.stdout.flush()
    time.sleep(0.12 * (i % 2))
print("to stderr", file=sys.stderr)
print("after")
'''


def test_merge_streams_joins_consecutive_outputs_of_one_name():
    outs = [nbformat.v4.new_output("stream", name="stdout", text="a\n"),
            nbformat.v4.new_output("stream", name="stdout", text="b\n"),
            nbformat.v4.new_output("stream", name="stderr", text="e\n"),
            nbformat.v4.new_output("stream", name="stdout", text="c\n"),
            nbformat.v4.new_output("display_data", data={"text/plain": "x"}),
            nbformat.v4.new_output("stream", name="stdout", text=["d", "\n"])]
    merged = _merge_streams(outs)
    assert [(o.output_type, o.get("name"), o.get("text")) for o in merged] == [
        ("stream", "stdout", "a\nb\nc\n"), ("stream", "stderr", "e\n"),
        ("display_data", None, None), ("stream", "stdout", ["d", "\n"])]


def _burn(seconds: float) -> None:
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        pass


def test_notebook_bytes_equal_under_load(tmp_path):
    src = tmp_path / "nb.py"
    src.write_text(NOTEBOOK)
    outs = []
    for run in range(2):
        # the second run competes with a CPU burner: the kernel's flush timing shifts
        burner = multiprocessing.Process(target=_burn, args=(30.0,)) if run else None
        if burner:
            burner.start()
        try:
            execute(src, tmp_path / f"run{run}.ipynb", tmp_path / f"run{run}.html")
        finally:
            if burner:
                burner.terminate()
                burner.join()
        outs.append(((tmp_path / f"run{run}.ipynb").read_bytes(), (tmp_path / f"run{run}.html").read_bytes()))
    assert outs[0] == outs[1]
    nb = nbformat.reads(outs[0][0].decode(), as_version=4)
    streams = [o for o in nb.cells[0].outputs if o.output_type == "stream"]
    assert [o.name for o in streams] == ["stdout", "stderr"]
    assert streams[0].text == "".join(f"line {i}\n" for i in range(6)) + "after\n"


# --- the HTML: self-contained, offline ---------------------------------------------------------------------------

PNG = bytes.fromhex("89504e470d0a1a0a0000000d49484452000000010000000108060000001f15c4890000000d49444154789c63f8cf"
                    "c0f01f0005000201e0a1e8d80000000049454e44ae426082")  # a 1x1 PNG
SVG = b'<svg xmlns="http://www.w3.org/2000/svg" width="4" height="4"><rect width="4" height="4"/></svg>'
MATH_NOTEBOOK = '''# %% [markdown]
# # Inline $\\dot\\theta_1$ and display $$\\frac{a}{b}$$, (2)–(3)
# ![a png](../figs/dot.png) ![an svg](../figs/box.svg "title") <img src="../figs/dot.png" alt="raw">

# %%
import sympy as sp
q = sp.Symbol(r"\\dot{q}_{1}")
sp.Eq(sp.Function("f")(q), sp.sqrt(q) / 2)
'''


def _math_notebook(tmp_path):
    (tmp_path / "figs").mkdir()
    (tmp_path / "figs" / "dot.png").write_bytes(PNG)
    (tmp_path / "figs" / "box.svg").write_bytes(SVG)
    (tmp_path / "nb").mkdir()
    src = tmp_path / "nb" / "math.py"
    src.write_text(MATH_NOTEBOOK)
    return src


def test_html_is_self_contained(tmp_path):
    """No src/href to anything but data: URIs and the page itself; the images are the files' bytes;
    the MathJax inlined is the locked package's file, byte for byte."""
    import base64
    import re

    from gaitlab.core.notebook_html import mathjax_file

    src = _math_notebook(tmp_path)
    execute(src, tmp_path / "out" / "math.ipynb", tmp_path / "out" / "math.html")
    page = (tmp_path / "out" / "math.html").read_text()
    links = re.findall(r"""<(?:script|link|img|iframe|source)\b[^>]*?\b(?:src|href)=["']([^"']*)""", page)
    assert len(links) == 3 and [u for u in links if not u.startswith("data:")] == []  # the 3 images; scripts inline
    assert "cdnjs" not in page and "require.js" not in page and "unpkg" not in page
    images = re.findall(r'<img\b[^>]*?src="data:(image/[a-z+]+);base64,([^"]+)"', page)
    assert [(m, base64.b64decode(b)) for m, b in images] == [("image/png", PNG), ("image/svg+xml", SVG),
                                                            ("image/png", PNG)]
    assert mathjax_file().read_text() in page
    # the executed notebook's links are rewritten to hold where it is written (out/ is a sibling of nb/ and
    # figs/, so they read the same here), both markdown and raw HTML; the title survives
    cells = nbformat.reads((tmp_path / "out" / "math.ipynb").read_text(), as_version=4).cells
    assert cells[0].source.splitlines()[1] == ('![a png](../figs/dot.png) ![an svg](../figs/box.svg "title") '
                                               '<img src="../figs/dot.png" alt="raw">')


def test_executed_notebook_links_hold_where_it_is_written(tmp_path):
    from gaitlab.core.notebook_html import relinked

    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell(
        '![a](../figs/x.png "t") <img src="y.svg"> ![w](https://h/z.png)')])
    out = relinked(nb, tmp_path / "notebooks", tmp_path / "results" / "notebooks")
    assert out.cells[0].source == '![a](../../figs/x.png "t") <img src="../../notebooks/y.svg"> ![w](https://h/z.png)'
    assert nb.cells[0].source.startswith("![a](../figs/x.png")  # the input is left as it was


def test_missing_image_stops_the_export_before_any_write(tmp_path):
    src = _math_notebook(tmp_path)
    (tmp_path / "figs" / "box.svg").unlink()
    with pytest.raises(FileNotFoundError, match=r"notebook math: image '\.\./figs/box\.svg' not found"):
        execute(src, tmp_path / "out" / "math.ipynb", tmp_path / "out" / "math.html")
    assert not (tmp_path / "out").exists() or list((tmp_path / "out").iterdir()) == []


def test_heading_anchor_and_its_link_name_the_same_text():
    from gaitlab.core.notebook_html import _decoded_anchors

    page = '<h2 id="a-(2)%E2%80%93(3)-%5Cdot">t<a class="anchor-link" href="#a-(2)%E2%80%93(3)-%5Cdot">¶</a></h2>'
    assert _decoded_anchors(page) == '<h2 id="a-(2)–(3)-\\dot">t<a class="anchor-link" href="#a-(2)–(3)-\\dot">¶</a></h2>'
    assert _decoded_anchors('<img src="data:x%41">') == '<img src="data:x%41">'  # only ids and # links


def test_image_paths_are_the_local_ones():
    from gaitlab.core.notebook_html import image_paths

    md = '![a](x/y.png) ![b](https://h/z.png) ![c](data:image/png;base64,AA) <IMG class=k SRC="w.svg"> ![d](#id)'
    assert image_paths(md) == ["x/y.png", "w.svg"]


def test_html_renders_its_math_offline_after_a_move(tmp_path, chromium):
    """Moved away from its images, opened offline: no request, no error, no raw LaTeX, every image shown,
    and one typeset formula per $...$ (two in markdown, one sympy output)."""
    src = _math_notebook(tmp_path)
    execute(src, tmp_path / "out" / "math.ipynb", tmp_path / "out" / "math.html")
    moved = tmp_path / "elsewhere" / "deeper" / "math.html"
    moved.parent.mkdir(parents=True)
    (tmp_path / "out" / "math.html").rename(moved)
    shutil.rmtree(tmp_path / "figs")
    with browser.offline_page() as page:
        rep = browser.load(page, moved)
        typeset = page.eval_on_selector_all("mjx-container", "els => els.length")
        shown = page.eval_on_selector_all("img", "els => els.filter(i => i.naturalWidth > 0).length")
    assert rep.failed_requests == [] and rep.console_errors == []
    assert rep.raw_math == [] and typeset == 3
    assert rep.broken_images == [] and shown == 3
    assert len(rep.links) == 1 and browser.broken_links(rep.links) == []  # the heading's anchor, non-ASCII and all

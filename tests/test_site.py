"""The offline site: its grouping logic on hand-made cases, its build from the
pipeline's outputs (byte-reproducible, atomic, refusing bad input), and every page
of it -- and every notebook HTML -- opened as a reader would, in headless Chromium
over file:// with the network cut.

The browser tests skip when Debian's chromium is absent, unless
GAITLAB_REQUIRE_BROWSER=1 (CI), which turns its absence into a failure.
"""
from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import ROOT

from gaitlab.core.claims import DIFFERS, NOT_REPRODUCIBLE, REPRODUCED, Verdict
from gaitlab.site import browser
from gaitlab.site.build import build, figures_of
from gaitlab.site.data import config_value, derive_causes, reason_key

PAPERS = ["rod", "biped", "hopper"]


def _v(i, verdict, how, source="Eq. (1)"):
    return Verdict(id=i, statement="s", source=source, paper=1.0, ours=2.0, difference=1.0, tolerance="abs 0.1",
                   verdict=verdict, how=how)


# --- grouping by root cause, on hand-checked cases -------------------------------------------------------------

def test_reason_key_blanks_numbers_and_parenthesised_detail():
    a = reason_key("eigenvalue of Xi from the gait (residual 1.2e-05): 0.131 vs printed 0.123")
    b = reason_key("eigenvalue of Xi from the gait (residual 3e-7): -0.35 vs printed 0.092")
    assert a == b == "eigenvalue of xi from the gait: # vs printed #"
    assert reason_key("inverse problem: 4 gains") != reason_key("forward problem: 4 gains")


def test_causes_shared_reason_explicit_field_and_singletons():
    verdicts = [
        _v("a", DIFFERS, "gain from dead-beat design 1.0 (ours); the paper's rule is unstated"),
        _v("b", DIFFERS, "gain from dead-beat design 2.5 (ours); the paper's rule is unstated"),
        _v("c", DIFFERS, "one of a kind. More detail here"),
        _v("d", NOT_REPRODUCIBLE, "gain from dead-beat design 3; the paper's rule is unstated"),  # other verdict
        _v("e", DIFFERS, "whatever"),
        _v("f", REPRODUCED, ""),
        _v("g", DIFFERS, "word " * 60),
    ]
    causes = derive_causes(verdicts, explicit={"e": "the published inputs are a guess"})
    assert causes["a"] == causes["b"] == ("gain from dead-beat design 1.0 (ours)", True)
    assert causes["c"] == ("one of a kind", True)
    assert causes["d"] == ("gain from dead-beat design 3", True)
    assert causes["e"] == ("the published inputs are a guess", False)
    assert causes["f"] == ("", False)
    assert causes["g"][0].endswith(" …") and len(causes["g"][0]) <= 162


def test_config_value_names_the_bad_path():
    cfg = {"plant": {"m1": {"value": 1}}, "simulation": {}}
    assert config_value(cfg, "plant.m1") == {"value": 1}
    with pytest.raises(KeyError, match=r"'plant\.m9'.*\['plant', 'simulation'\]"):
        config_value(cfg, "plant.m9")


def test_figures_and_captions_must_name_the_same_set(tmp_path):
    (tmp_path / "figures" / "rod").mkdir(parents=True)
    for name in ("fig2.png", "fig2.svg", "fig4.png"):
        (tmp_path / "figures" / "rod" / name).write_bytes(b"")
    caps = {"rod": {"fig2": {"title": "Fig. 2", "caption": "c"}, "fig9": {"title": "Fig. 9", "caption": "c"}}}
    with pytest.raises(ValueError, match=r"without a caption \['fig4'\], captions without a figure \['fig9'\]"):
        figures_of(tmp_path, "rod", caps)
    caps["rod"] = {"fig4": caps["rod"]["fig2"], "fig2": caps["rod"]["fig2"]}
    assert [s for s, _, _ in figures_of(tmp_path, "rod", caps)] == ["fig4", "fig2"]  # the caption file's order


def test_command_line_refuses_bad_input_before_any_work(tmp_path):
    def run(*args):
        return subprocess.run([sys.executable, "-m", "gaitlab.site", *args], cwd=ROOT, capture_output=True, text=True, check=False)

    p = run("build", "--paper", "rod", "--paper", "walrus", "--out", str(tmp_path / "s"))
    assert p.returncode == 2 and "walrus" in p.stderr and "rod, biped, hopper" in p.stderr
    p = run("build", "--root", str(tmp_path), "--paper", "rod", "--out", str(tmp_path / "s"))
    assert p.returncode == 2 and "not a gaitlab checkout" in p.stderr
    p = run("screenshot", str(tmp_path / "nope.html"), str(tmp_path / "x.png"))
    assert p.returncode == 2 and "nope.html" in p.stderr
    assert not (tmp_path / "s").exists()


# --- the site built from the pipeline's outputs ----------------------------------------------------------------

@pytest.fixture(scope="session")
def site(pipeline):
    """results/site (and, where Chromium is, the landing page's screenshot) of the whole DAG's one build
    in a clean copy (conftest's ``pipeline``): the pages are read where they were built."""
    assert (pipeline / "results" / "site" / "index.html").is_file()
    return pipeline / "results" / "site"


def test_every_claim_figure_notebook_erratum_has_a_page(site):
    import yaml

    from gaitlab.core.claims import load

    for key in PAPERS:
        claims_html = (site / key / "claims.html").read_text()
        data = load(ROOT / "claims" / f"{key}.yaml")
        for c in data["claims"]:
            if c["kind"] != "overlay":
                assert f'id="{c["id"]}"' in claims_html, c["id"]
        errata_html = (site / key / "errata.html").read_text()
        for e in data.get("errata", []):
            assert f"<code class=\"docutils literal notranslate\"><span class=\"pre\">{e['id']}</span></code>" in errata_html, e["id"]
        captions = yaml.safe_load((ROOT / "claims" / "captions" / f"{key}.yaml").read_text())
        for stem in captions:
            assert (site / key / "figures" / f"{stem}.html").is_file(), stem
        for nb in sorted((site.parent / "notebooks").glob(f"{key}*.ipynb")):
            assert (site / key / "notebooks" / f"{nb.stem}.html").is_file(), nb.stem
    assert (site / "fmu.html").is_file() and (site / "search.html").is_file()


def test_landing_links_reach_everything_in_two_clicks(site):
    """From index.html: every claims table, errata, choices, notebook page in one click; every figure in two."""
    from html.parser import HTMLParser

    class Links(HTMLParser):
        def __init__(self):
            super().__init__()
            self.hrefs = set()

        def handle_starttag(self, tag, attrs):
            if tag == "a":
                self.hrefs.update(v.split("#")[0] for k, v in attrs if k == "href" and v)

    def links(page: Path) -> set[Path]:
        parser = Links()
        parser.feed(page.read_text())
        return {(page.parent / h).resolve() for h in parser.hrefs if h and "://" not in h}

    one = links(site / "index.html")
    two = set().union(*(links(p) for p in one if p.suffix == ".html" and p.is_file()))
    for key in PAPERS:
        for page in ["claims", "errata", "choices", "index"]:
            assert (site / key / f"{page}.html").resolve() in one, (key, page)
        for fig in (site / key / "figures").glob("*.html"):
            assert fig.resolve() in one | two, fig
        for nb in (site / key / "notebooks").glob("*.html"):
            assert nb.resolve() in one, nb
    assert (site / "fmu.html").resolve() in one


def test_provenance_on_every_page_and_no_clock(site):
    from gaitlab.site.provenance import REBUILD, provenance

    prov = provenance(site.parents[1])
    for page in _site_pages(site):
        text = page.read_text()
        for value in (prov["config"], prov["lock"], REBUILD):
            assert value in text, (page, value)


def test_build_is_byte_reproducible_and_atomic(site, tmp_path):
    """Two builds in different places give the same bytes; a failing build leaves the previous site untouched.

    (Two fresh builds, not one against results/site: the commit in the footer is not a
    Snakemake input, so results/site may carry an older commit of the same inputs.)"""
    built = site.parents[1]
    first = build(built, PAPERS, tmp_path / "first" / "site")
    again = build(built, PAPERS, tmp_path / "site")
    files = sorted(p.relative_to(first) for p in first.rglob("*") if p.is_file())
    assert files == sorted(p.relative_to(again) for p in again.rglob("*") if p.is_file())
    assert len(files) > 100
    differ = [str(f) for f in files if (first / f).read_bytes() != (again / f).read_bytes()]
    assert differ == []
    broken = tmp_path / "broken"
    shutil.copytree(built / "claims", broken / "claims")
    for d in ("config", "results", "figures", "fmu", "workflow", "src"):
        (broken / d).symlink_to(built / d)
    (broken / "environment.lock").symlink_to(built / "environment.lock")
    text = (broken / "claims" / "captions" / "rod.yaml").read_text().replace("inputs: [running_bar, fig9]",
                                                                             "inputs: [running_bar, fig99]")
    (broken / "claims" / "captions" / "rod.yaml").write_text(text)
    with pytest.raises(KeyError, match="fig99"):
        build(broken, PAPERS, again)
    assert sorted(p.relative_to(again) for p in again.rglob("*") if p.is_file()) == files
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []  # no temporary left behind
    assert {p.name for p in site.iterdir()} >= {"index.html", "search.html", "_static"}


# --- in the browser ------------------------------------------------------------------------------------------

def _site_pages(site: Path) -> list[Path]:
    return sorted(p for p in site.rglob("*.html") if "_static" not in p.parts and "_images" not in p.parts)


def _check_in_browser(pages: list[Path], root: Path) -> dict[str, dict]:
    problems = {}
    with browser.offline_page() as page:
        for path in pages:
            rep = browser.load(page, path)
            found = {k: v for k, v in {"failed_requests": rep.failed_requests, "console_errors": rep.console_errors,
                                           "raw_math": rep.raw_math, "broken_images": rep.broken_images,
                                           "broken_links": browser.broken_links(rep.links),
                                           "overflow_px": rep.overflow_px}.items() if v}
            if found:
                problems[str(path.relative_to(root))] = found
    return problems


def test_every_site_page_in_an_offline_browser(site, chromium):
    pages = _site_pages(site)
    assert len(pages) > 40
    assert _check_in_browser(pages, site.parents[1]) == {}


def test_every_notebook_html_in_an_offline_browser(site, chromium):
    """Each notebook's HTML is one self-contained file (MathJax and images inlined: core/notebook_html.py),
    so it reads the same wherever it is moved: no script, style or image it shows comes from a file or a URL."""
    import re

    notebooks = site.parent / "notebooks"
    pages = sorted(notebooks.glob("*.html"))
    assert len(pages) == len(list(notebooks.glob("*.ipynb"))) > 0
    for page in pages:
        fetched = re.findall(r"""<(?:img|script|link|iframe|source)\b[^>]*?\b(?:src|href)=["'](?!data:)([^"']*)""",
                             page.read_text())
        assert fetched == [], (page.name, fetched)
    assert _check_in_browser(pages, site.parents[1]) == {}


def test_search_works_offline(site, chromium):
    """Sphinx's search from file://: a word that only the rod's claims table holds finds that page."""
    with browser.offline_page() as page:
        page.goto((site / "search.html").as_uri() + "?q=treadmill", wait_until="load")
        page.wait_for_selector("#search-results ul.search li", timeout=30_000)
        hits = page.eval_on_selector_all("#search-results ul.search li a", "els => els.map(a => a.href)")
    assert any(h.split("#")[0].endswith("/rod/claims.html") for h in hits), hits


def test_landing_screenshot_is_a_pipeline_output(site, chromium):
    import struct

    png = site.parent / "report" / "site_landing.png"
    head = png.read_bytes()[:24]
    assert head[:8] == b"\x89PNG\r\n\x1a\n"
    width, height = struct.unpack(">II", head[16:24])
    assert width == browser.WIDTH and height >= browser.HEIGHT

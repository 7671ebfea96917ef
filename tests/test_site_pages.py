"""The site's verdict, claims and FMU pages, built by Sphinx in a small site of their own.

Without the pipeline: a hand-made paper (one claim per verdict and qualifier) and two hand-made
start-value files.  Sphinx runs with warnings as errors (a broken label or download fails it);
the built HTML must hold each verdict and qualifier definition once, an anchor for every
qualifier the claims table links to, and the start-value files as downloads.
"""
from __future__ import annotations

import json
import re
from collections import Counter

import pytest

from gaitlab.core.claims import DIFFERS, GUESSED_RULE, NOT_REPRODUCIBLE, QUALIFIERS, REPRODUCED, VERDICTS, Verdict
from gaitlab.site import build as site_build
from gaitlab.site import pages
from gaitlab.site.data import Claim, Paper


def _paper() -> Paper:
    def claim(i, verdict, qualifier="", cause=""):
        v = Verdict(id=f"toy.c{i}", statement=f"claim {i}", source="Table 2", paper=1.0, ours=1.5, difference=0.5,
                    tolerance="abs 0.005", verdict=verdict, how="because", qualifier=qualifier,
                    tol_reason="printed to two decimals", cause=cause)
        return Claim(v, "rad", v.tol_reason, cause, False)
    claims = [claim(1, REPRODUCED, "qualitative"), claim(2, DIFFERS, GUESSED_RULE, "the rule is a guess"),
              claim(3, DIFFERS, GUESSED_RULE, "the rule is a guess"), claim(4, NOT_REPRODUCIBLE, "inverse problem", "x")]
    return Paper(key="toy", title="A toy paper", authors="nobody", claims=claims, errata=[], choices=[], config={},
                 counts=Counter(c.verdict.verdict for c in claims))


SSV = """<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="n">
  <ssv:Parameters>
{}
  </ssv:Parameters>
</ssv:ParameterSet>
"""


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("site")
    src, out = tmp / "src", tmp / "html"
    (src / "toy").mkdir(parents=True)
    (src / "fmu").mkdir()
    files = []
    for k, gait in enumerate(("hold", "mirror")):
        values = {c: float(k + j) for j, c in enumerate(pages.START_COLUMNS)}
        body = "\n".join(f'    <ssv:Parameter name="{n}"><ssv:Real value="{v!r}"/></ssv:Parameter>' for n, v in values.items())
        (src / "fmu" / f"hopper_{gait}.ssv").write_text(SSV.format(body))
        files.append((f"fmu/hopper_{gait}.ssv", site_build.read_ssv_values(src / "fmu" / f"hopper_{gait}.ssv")))
        assert files[-1][1] == values  # the site's reader gives back what was written
    (src / "conf.py").write_text(site_build.CONF)
    (src / "provenance.json").write_text(json.dumps(dict(commit="c", config="h", lock="l", command="x")))
    (src / "index.md").write_text("# toy\n\n```{toctree}\n\nverdicts\nfmu\ntoy/claims\n```\n")
    (src / "verdicts.md").write_text(pages.verdicts_page().replace("[About](about.md)", "About"))
    (src / "fmu.md").write_text("# FMUs\n" + pages.start_values_section(files))
    (src / "toy" / "claims.md").write_text(pages.claims_page(_paper()))
    site_build.sphinx_build(src, out, tmp / "doctrees")  # raises on any warning
    return out


def _text(html: str) -> str:
    return re.sub(r"\s+", " ", re.sub(r"<[^>]+>", " ", html)).replace("&#8217;", "'").replace("&#39;", "'").replace("\u2019", "'")


def test_verdicts_and_qualifiers_defined_once_with_anchors(built):
    page = (built / "verdicts.html").read_text()
    text = _text(page)
    for word, definition in [*VERDICTS.items(), *QUALIFIERS.items()]:
        assert text.count(definition) == 1, word
    claims = (built / "toy" / "claims.html").read_text()
    links = set(re.findall(r'href="\.\./verdicts\.html#([\w-]+)"', claims))
    assert links == {pages.qualifier_anchor(q) for q in ("qualitative", GUESSED_RULE, "inverse problem")}
    for anchor in links:
        assert f'id="{anchor}"' in page, anchor


def test_claims_table_shows_tolerance_reason_qualifier_and_shared_cause(built):
    claims = (built / "toy" / "claims.html").read_text()
    assert claims.count("printed to two decimals") == 4
    assert claims.count("root cause: the rule is a guess") == 2
    assert "tol_reason:` field per claim would carry it" not in claims  # every tolerance has one now


def test_fmu_page_lists_the_start_value_files_as_downloads(built):
    page = (built / "fmu.html").read_text()
    for gait in ("hold", "mirror"):
        link = re.search(rf'href="(_downloads/[^"]+/hopper_{gait}\.ssv)"', page)
        assert link and (built / link.group(1)).is_file(), gait
    assert "Start values of the hopper" in _text(page) and "read_ssv" in page

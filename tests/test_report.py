"""The reproduction report (gaitlab.core.report) and the claims schema behind it.

Hand-built cases: a report from the shipped claims files with a value for every claim, a
model's own summary with h1/h2 headings (as the biped's and the hopper's are), a
malformed claims file; and, where Chromium is installed, the report's HTML at 1280 px.
"""
from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
import yaml

from gaitlab.core import claims as core_claims
from gaitlab.core import report
from gaitlab.core.claims import DIFFERS, NOT_REPRODUCIBLE, QUALIFIERS, REPRODUCED, VERDICTS

ROOT = Path(__file__).resolve().parent.parent
PAPERS = ("rod", "biped", "hopper", "robustness")


def _values(key: str) -> dict:
    """A value for every claim: the paper's own where it is a number or statement (reproduced), none
    for the rest (not reproducible) -- the report's structure does not depend on the values."""
    out = {}
    for c in core_claims.load(ROOT / "claims" / f"{key}.yaml")["claims"]:
        if c["kind"] in ("number", "bool"):
            out[c["id"]] = {"value": c["value"], "how": "hand-made"}
        elif c["kind"] == "formula":
            out[c["id"]] = {"not_reproducible": "no value in this test"}
    return out


@pytest.fixture
def report_text(tmp_path):
    papers = []
    for key in PAPERS:
        values = tmp_path / f"{key}.json"
        values.write_text(json.dumps(_values(key)))
        config = ROOT / "config" / f"{key}.yaml"
        papers.append((key, str(ROOT / "claims" / f"{key}.yaml"), str(values),
                       str(config if config.is_file() else ROOT / "config" / "robustness.yaml")))
    extra = tmp_path / "costs.md"  # a model's own table, written with its own h1 and h2 (as biped/analysis.py does)
    extra.write_text("# Cost of the gait searches at psi = 3 deg\n\n| a | b |\n|---|---|\n| 1 | 2 |\n\n## Detail\n\ntext\n")
    summary = tmp_path / "summary.md"  # the hopper's, naming claims by id and by pattern
    summary.write_text("## Hopper: claims per table and figure\n\n| item | claims |\n|---|---|\n"
                       "| Fig. 5 | `hopper.fig5_converges` |\n| K_f | `hopper.table2.*.Kf*` |\n| none | `hopper.nothing` |\n")
    return report.build(papers, [("biped", str(extra)), ("biped", str(extra)), ("hopper", str(summary))])


def _headings(text: str) -> list[tuple[int, str]]:
    return [(len(m.group(1)), m.group(2)) for m in re.finditer(r"^(#+) (.*)$", text, flags=re.M)]


def test_each_paper_is_one_h2_with_its_parts_as_h3_and_no_level_skipped(report_text):
    heads = _headings(report_text)
    assert heads[0] == (1, "gaitlab reproduction report") and [h for h in heads if h[0] == 1] == heads[:1]
    titles = [core_claims.load(ROOT / "claims" / f"{k}.yaml")["paper"]["title"] for k in PAPERS]
    assert [t for lvl, t in heads if lvl == 2] == titles  # one h2 per paper, nothing else at h2
    for (a, _), (b, title) in zip(heads, heads[1:]):
        assert b <= a + 1, f"heading level skipped before {title!r}"
    # the biped's own tables sit beside its Claims, Errata and Choices, not above them
    i = titles.index(core_claims.load(ROOT / "claims" / "biped.yaml")["paper"]["title"])
    section = report_text.split(f"## {titles[i]}\n")[1].split(f"## {titles[i + 1]}\n")[0]
    assert [t.split(" (")[0] for lvl, t in _headings(section) if lvl == 3] == [
        "Claims", "Cost of the gait searches at psi = 3 deg", "Cost of the gait searches at psi = 3 deg",
        "Errata", "Choices where the paper is silent"]
    assert (4, "Detail") in _headings(section)


def test_one_vocabulary_defined_once_and_shown_once(report_text):
    assert list(VERDICTS) == [REPRODUCED, DIFFERS, NOT_REPRODUCIBLE]
    for word, definition in [*VERDICTS.items(), *QUALIFIERS.items()]:
        assert report_text.count(definition) == 1, word  # the legend, once
    # no second vocabulary in any source: the hopper's former per-table verdicts are gone
    for path in (ROOT / "src").rglob("*.py"):
        text = path.read_text()
        assert "qualitative only" not in text and "to rounding (inverse problem)" not in text, path
    # every verdict in the report is one of the three, every qualifier one of the defined
    for cell in re.findall(r"\*\*([a-z ]+)\*\*(?: \(([a-z ]+)\))?", report_text):
        assert cell[0] in VERDICTS or cell[0] in ("pass",), cell
        assert not cell[1] or cell[1] in QUALIFIERS, cell


def test_summary_names_claims_and_the_report_judges_them(report_text):
    line = next(x for x in report_text.splitlines() if x.startswith("| Fig. 5 |"))
    assert "`hopper.fig5_converges` **reproduced** (qualitative)" in line
    kf = next(x for x in report_text.splitlines() if x.startswith("| K_f |"))
    assert "`hopper.table2.*.Kf*` 16 **reproduced** (guessed rule)" in kf  # 4 gaits x 4 gains, counted
    assert "`hopper.nothing` |" in report_text  # an unknown name is left as written


def test_tolerances_carry_reasons_and_shared_causes_are_counted(report_text):
    for key in PAPERS:
        for c in core_claims.load(ROOT / "claims" / f"{key}.yaml")["claims"]:
            if c["kind"] in ("number", "formula"):
                assert c["tol_reason"].strip(), c["id"]
                assert c["tol_reason"] in report_text, c["id"]
    verdicts = [core_claims.Verdict(id=f"b.e{i}", statement="", source="", paper=1.0, ours=2.0, difference=1.0,
                                    tolerance="abs 0.1", verdict=DIFFERS, how="", cause="one cause.")
                for i in range(9)]
    verdicts.append(core_claims.Verdict(id="b.x", statement="", source="", paper=1.0, ours=1.0, difference=0.0,
                                        tolerance="abs 0.1", verdict=REPRODUCED, how="", cause="one cause."))
    verdicts.append(core_claims.Verdict(id="b.y", statement="", source="", paper=1.0, ours=5.0, difference=4.0,
                                        tolerance="abs 0.1", verdict=DIFFERS, how="", cause="another"))
    assert report.cause_lines(verdicts) == ["1. 9 differs: one cause (b.e0 … b.e8).", "2. 1 differs: another (b.y)."]


def test_shipped_causes_group_the_biped_eigenvalues_and_the_hopper_gains():
    def causes(key):
        out = {}
        for c in core_claims.load(ROOT / "claims" / f"{key}.yaml")["claims"]:
            if c.get("cause"):
                out.setdefault(c["cause"], []).append(c["id"])
        return sorted(out.values(), key=len)

    assert [len(g) for g in causes("biped")] == [9]
    assert all(re.match(r"biped\.eq7_(6|11|16)_lambda", i) for i in causes("biped")[0])
    kf, fixed = causes("hopper")
    assert len(kf) == 16 and all(re.match(r"hopper\.table2\.\w+\.Kf\d$", i) for i in kf)
    assert len(fixed) == 20 and all(i.endswith("_lo") for i in fixed)


@pytest.mark.parametrize("edit, message", [
    (lambda c: c.pop("tol_reason"), r"hopper\.table2\.hold\.Kf1: a number claim needs 'tol_reason'"),
    (lambda c: c.update(tol_reason="  "), r"tol_reason must be a non-empty sentence"),
    (lambda c: c.update(tol_reson="typo"), r"unknown fields \['tol_reson'\]"),
    (lambda c: c.update(qualifier="roughly"), r"qualifier 'roughly' is not one of \['qualitative'"),
    (lambda c: c.update(kind="integer"), r"kind 'integer' is not one of"),
])
def test_claims_schema_refuses_a_bad_claim_naming_it(tmp_path, edit, message):
    data = yaml.safe_load((ROOT / "claims" / "hopper.yaml").read_text())
    edit(data["claims"][0])
    bad = tmp_path / "hopper.yaml"
    bad.write_text(yaml.safe_dump(data))
    with pytest.raises(ValueError, match=message):
        core_claims.load(bad)


def test_qualifier_defaults(tmp_path):
    assert core_claims.qualifier({"kind": "bool"}) == "qualitative"
    assert core_claims.qualifier({"kind": "number"}) == ""
    assert core_claims.qualifier({"kind": "bool", "qualifier": "inverse problem"}) == "inverse problem"


def test_report_html_wraps_every_table(report_text):
    html = report.to_html(report_text)
    assert html.count('<div class="table-wrap"><table>') == html.count("<table>") > 10


def test_report_html_fits_1280px(tmp_path, report_text, chromium):
    from gaitlab.site import browser

    html = report.to_html(report_text + "\n| a | b |\n|---|---|\n| " + "x" * 400 + " | " + "word " * 300 + " |\n")
    assert html.count('<div class="table-wrap"><table>') == html.count("<table>") > 10
    page = tmp_path / "report.html"
    page.write_text(html)
    with browser.offline_page() as p:
        p.goto(page.as_uri())
        width = p.evaluate("() => [document.documentElement.scrollWidth, window.innerWidth]")
    assert width[0] <= width[1] == browser.WIDTH, width


def test_headline_counts_the_claims_that_share_a_cause(tmp_path):
    """The hopper's 16 K_f rows made to differ (ours = paper + 1): one shared cause of 16 claims in the headline."""
    values = _values("hopper")
    for cid in values:
        if ".Kf" in cid:
            values[cid] = dict(values[cid], value=values[cid]["value"] + 1.0)
    path = tmp_path / "hopper.json"
    path.write_text(json.dumps(values))
    text = report.build([("hopper", str(ROOT / "claims/hopper.yaml"), str(path), str(ROOT / "config/hopper.yaml"))])
    assert "Overall: 34 reproduced, 16 differs. Of the 16 claims not reproduced, 16 come from 1 root cause that" in text
    assert "1. 16 differs: Table 2's K_f are the paper's inputs" in text
    assert text.count("(root cause 1)") == 16

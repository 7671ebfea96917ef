"""The reproduction report: every published number beside ours, with a verdict.

    python -m gaitlab.core.report --paper rod claims/rod.yaml results/rod/claims_values.json config/rod.yaml \
        [--paper biped ...] [--fmu results/fmu/rod_fmpy.json ...] --md results/report/report.md --html ...

One section per paper (an h2; its parts h3s): the claims table (paper, ours,
difference, tolerance and its reason, verdict and qualifier, how), the root causes
several claims share, the model's own summary tables, the errata found by the
derivations, and the choices made where the paper is silent (from the model's
config).  The verdict vocabulary is gaitlab.core.claims's, shown once as a legend.  With ``--fmu``, a last
section on the FMUs: which importers ran them here, their verdicts, and for an
importer that did not run, why and how to enable it.
"""
from __future__ import annotations

import argparse
import fnmatch
import re
import sys
from collections import Counter

import markdown
import yaml

from .claims import QUALIFIERS, REPRODUCED, VERDICTS, judge_all, load
from .io import markdown_table, read_json, write_text


def _fmt(v) -> str:
    if v is None:
        return "—"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return f"{v:.6g}"
    return str(v)


def _verdict_cell(v) -> str:
    return f"**{v.verdict}**" + (f" ({v.qualifier})" if v.qualifier else "")


def _tolerance_cell(v) -> str:
    return v.tolerance + (f" — {v.tol_reason}" if v.tol_reason else "")


def shared_causes(verdicts) -> list[tuple[str, str, list[str]]]:
    """(verdict, cause, claim ids) of the non-reproduced claims grouped by their `cause:` field,
    the largest group first: the report numbers them, and each claim's row names its number."""
    groups: dict[tuple[str, str], list[str]] = {}
    for v in verdicts:
        if v.verdict != REPRODUCED and v.cause:
            groups.setdefault((v.verdict, v.cause), []).append(v.id)
    return [(verdict, cause, ids) for (verdict, cause), ids in sorted(groups.items(), key=lambda kv: (-len(kv[1]), kv[0]))]


def cause_lines(verdicts) -> list[str]:
    return [f"{i}. {len(ids)} {verdict}: {cause.rstrip('.')} ({ids[0]}" + (f" … {ids[-1]})." if len(ids) > 1 else ").")
            for i, (verdict, cause, ids) in enumerate(shared_causes(verdicts), 1)]


def _counts(count: Counter) -> str:
    return ", ".join(f"{count[k]} {k}" for k in VERDICTS if count[k])


def extra_section(text: str, verdicts) -> str:
    """A model's own summary table, its headings moved so that the top one is an h3 (under the
    paper's h2), every claim id it names in backticks followed by that claim's verdict (a pattern
    such as `hopper.table2.*.Kf*`: the verdicts of the claims it matches, counted): the summary's
    verdicts are the claims', judged here, in the one vocabulary."""
    levels = [len(m) for m in re.findall(r"^(#+) ", text, flags=re.M)]
    shift = 3 - min(levels) if levels else 0
    text = re.sub(r"^(#+) ", lambda m: "#" * (len(m.group(1)) + shift) + " ", text, flags=re.M)
    def verdict_of(m):
        name = m.group(1)
        members = [v for v in verdicts if fnmatch.fnmatchcase(v.id, name)]
        if not members:
            return m.group(0)
        if len(members) == 1:
            return f"`{name}` {_verdict_cell(members[0])}"
        count = Counter(_verdict_cell(v) for v in members)  # a pattern: the verdicts of all it matches
        return f"`{name}` " + ", ".join(f"{n} {cell}" for cell, n in sorted(count.items(), key=lambda kv: -kv[1]))
    return re.sub(r"`([\w.*]+)`", verdict_of, text)


def paper_section(claims_path: str, values_path: str, config_path: str,
                  extra: list[str] = ()) -> tuple[str, Counter]:
    """One paper: an h2 with its claims, own summaries, errata and choices as h3s."""
    data = load(claims_path)
    values = read_json(values_path)
    verdicts = judge_all(data, values, require_all=True)
    paper = data["paper"]
    key = paper["key"]
    cfg = (yaml.safe_load(open(config_path)) or {}).get(key, {})
    count = Counter(v.verdict for v in verdicts)
    # the claims not reproduced that share a root cause with others, counted for the headline
    count["shared"] = sum(len(ids) for _, _, ids in shared_causes(verdicts) if len(ids) > 1)
    count["causes"] = sum(len(ids) > 1 for _, _, ids in shared_causes(verdicts))
    out = [f"## {paper['title']}\n", f"*{paper['authors']}*\n",
           f"Verdicts: {_counts(count)} (of {len(verdicts)} claims).\n"]
    causes = cause_lines(verdicts)
    if causes:
        out.append("Root causes of the claims not reproduced (the claims' `cause:`), the largest first:\n\n"
                   + "\n".join(causes) + "\n")
    number = {i: n for n, (_, _, ids) in enumerate(shared_causes(verdicts), 1) for i in ids}
    out.append("### Claims\n")
    rows = [[v.id, v.statement, v.source, _fmt(v.paper), _fmt(v.ours), _fmt(v.difference), _tolerance_cell(v),
             _verdict_cell(v), v.how + (f" (root cause {number[v.id]})" if v.id in number else "")] for v in verdicts]
    out.append(markdown_table(["id", "claim", "source", "paper", "ours", "difference", "tolerance — its reason",
                               "verdict", "how / why"], rows))
    for path in extra:  # a model's own summary tables (e.g. the claims per table and figure)
        out.append("\n" + extra_section(open(path).read(), verdicts))
    errata = data.get("errata", [])
    out.append(f"\n### Errata ({len(errata)})\n")
    if errata:
        out.append(markdown_table(["id", "equation", "printed", "correct", "what it changes", "checked by"],
                                  [[e["id"], e["equation"], e["printed"], e["correct"], e["effect"], e["checked_by"]]
                                   for e in errata]))
    else:
        out.append("None found.\n")
    choices = cfg.get("choices", [])
    out.append(f"\n### Choices where the paper is silent ({len(choices)})\n")
    out.append(markdown_table(["id", "choice"], [[c["id"], c["text"]] for c in choices]) if choices else "None.\n")
    return "\n".join(out) + "\n", count


def legend() -> str:
    """The verdicts and qualifiers, as defined once in gaitlab.core.claims (the site shows the same text)."""
    return ("Verdicts:\n\n" + "\n".join(f"- **{v}**: {d}." for v, d in VERDICTS.items())
            + "\n\nA qualifier beside a verdict says what it rests on, where that is not a plain comparison of two "
              "numbers:\n\n" + "\n".join(f"- *{q}*: {d}." for q, d in QUALIFIERS.items())
            + "\n\nEvery tolerance is followed by its reason.\n")


def build(papers: list[tuple[str, str, str, str]], extras: list[tuple[str, str]] = ()) -> str:
    sections, total = [], Counter()
    for key, claims_path, values_path, config_path in papers:
        text, count = paper_section(claims_path, values_path, config_path, [f for k, f in extras if k == key])
        sections.append(text)
        total += count
    head = ["# gaitlab reproduction report\n",
            "Every number and checkable statement the papers publish, beside the value this pipeline computes. "
            "Published values come only from `claims/*.yaml`; ours come from the pipeline's results.\n",
            legend(),
            f"Overall: {_counts(total)}. Of the {sum(total[k] for k in VERDICTS if k != REPRODUCED)} claims not "
            f"reproduced, {total['shared']} come from {total['causes']} root cause{'s' * (total['causes'] != 1)} "
            "that several claims share "
            "(each paper's section lists them); the rest each have their own reason, in their row.\n"]
    return "\n".join(head + sections)


def fmu_section(paths: list[str]) -> str:
    """The FMU section, from the cross-check results (one JSON per model and importer)."""
    runs = [read_json(p) for p in paths]
    importers = sorted({r["importer"] for r in runs})
    rows, missing = [], []
    for imp in importers:
        mine = sorted((r for r in runs if r["importer"] == imp), key=lambda r: r["model"])
        ran = [r for r in mine if r["ran"]]
        if not ran:
            reasons = sorted({r["not_run_reason"] for r in mine})
            missing.append(f"- **{imp}** did not run: " + "; ".join(reasons) + ".")
            rows.append([imp, mine[0]["source"], "—", "not run", "—"])
            continue
        cases = sorted({f"FMI {c['fmi_version']}.0 {c['interface'].upper()}" for r in ran for c in r["comparisons"]})
        failed = [f"{r['model']} {c['fmi_version']}.0 {c['interface'].upper()}: {c['message']}"
                  for r in ran for c in r["comparisons"] if not c["passed"]]
        verdict = "**pass**" if not failed and all(r["passed"] for r in ran) else "**FAIL**: " + "; ".join(failed)
        n_cmp = sum(len(r["comparisons"]) for r in ran)
        rows.append([imp, ran[0]["source"], ", ".join(cases), f"{len(ran)} models, {n_cmp} runs",
                     verdict + "".join(f" Not covered: {'; '.join(r['not_covered'])}." for r in ran[:1] if r["not_covered"])])
    out = ["## FMUs in other importers\n",
           "Each model's FMUs, simulated by each importer, against the Python reference: every event's time and "
           "post-event state, within the tolerances stated in `results/fmu/<model>_<importer>.md`.\n",
           "Importers that ran: " + (", ".join(r[0] for r in rows if r[3] != "not run") or "none") + ".\n",
           markdown_table(["importer", "from", "what ran", "runs", "verdict"], rows)]
    if missing:
        out += ["", *missing]
    return "\n".join(out) + "\n"


# The page fits a 1280 px window: the text column is bounded, and a table or code block wider than it
# scrolls inside its own box (a wrapper div) instead of widening the page; long words (ids, paths) may break.
HTML_HEAD = """<!DOCTYPE html>
<html><head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1">
<title>gaitlab reproduction report</title>
<style>body{font-family:sans-serif;max-width:80em;margin:auto;padding:1em;overflow-wrap:anywhere}
.table-wrap{max-width:100%;overflow-x:auto}
table{border-collapse:collapse;font-size:85%}td,th{border:1px solid #ccc;padding:3px 6px;vertical-align:top}
th{background:#eee}pre{max-width:100%;overflow-x:auto;white-space:pre-wrap}</style></head><body>
"""


def to_html(text: str) -> str:
    body = markdown.markdown(text, extensions=["tables", "toc"])
    body = body.replace("<table>", '<div class="table-wrap"><table>').replace("</table>", "</table></div>")
    return HTML_HEAD + body + "\n</body></html>\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m gaitlab.core.report", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--paper", nargs=4, action="append", required=True, metavar=("KEY", "CLAIMS", "VALUES", "CONFIG"))
    ap.add_argument("--section", nargs=2, action="append", default=[], metavar=("KEY", "MARKDOWN"),
                    help="a Markdown file appended to paper KEY's section")
    ap.add_argument("--fmu", nargs="+", default=[], metavar="JSON",
                    help="cross-check results (results/fmu/<model>_<importer>.json): the FMU section")
    ap.add_argument("--md", required=True)
    ap.add_argument("--html", required=True)
    args = ap.parse_args(argv)
    text = build(args.paper, args.section)
    if args.fmu:
        text += "\n" + fmu_section(args.fmu)
    write_text(args.md, text)
    write_text(args.html, to_html(text))
    return 0


if __name__ == "__main__":
    sys.exit(main())

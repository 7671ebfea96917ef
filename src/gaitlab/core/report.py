"""The reproduction report: every published number beside ours, with a verdict.

    python -m gaitlab.core.report --paper rod claims/rod.yaml results/rod/claims_values.json config/rod.yaml \
        [--paper biped ...] [--fmu results/fmu/rod_fmpy.json ...] --md results/report/report.md --html ...

One section per paper: the claims table (paper, ours, difference, tolerance,
verdict, how), the errata found by the derivations, and the choices made
where the paper is silent (from the model's config).  With ``--fmu``, a last
section on the FMUs: which importers ran them here, their verdicts, and for an
importer that did not run, why and how to enable it.
"""
from __future__ import annotations

import argparse
import re
import sys
from collections import Counter

import markdown
import yaml

from .claims import judge_all, load
from .io import markdown_table, read_json, write_text


def _fmt(v) -> str:
    if v is None:
        return "—"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return f"{v:.6g}"
    return str(v)


def paper_section(claims_path: str, values_path: str, config_path: str,
                  extra: list[str] = ()) -> tuple[str, Counter]:
    data = load(claims_path)
    values = read_json(values_path)
    verdicts = judge_all(data, values, require_all=True)
    paper = data["paper"]
    key = paper["key"]
    cfg = (yaml.safe_load(open(config_path)) or {}).get(key, {})
    count = Counter(v.verdict for v in verdicts)
    out = [f"## {paper['title']}\n", f"*{paper['authors']}*\n",
           "Verdicts: " + ", ".join(f"{n} {k}" for k, n in sorted(count.items())) + f" (of {len(verdicts)} claims).\n",
           "### Claims\n"]
    rows = [[v.id, v.statement, v.source, _fmt(v.paper), _fmt(v.ours), _fmt(v.difference), v.tolerance,
             f"**{v.verdict}**", v.how] for v in verdicts]
    out.append(markdown_table(["id", "claim", "source", "paper", "ours", "difference", "tolerance", "verdict", "how / why"],
                              rows))
    for path in extra:  # a model's own summary tables (e.g. a verdict per table and figure)
        out.append("\n" + re.sub(r"^(#+) ", r"#\1 ", open(path).read(), flags=re.M))  # one level down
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


def build(papers: list[tuple[str, str, str, str]], extras: list[tuple[str, str]] = ()) -> str:
    sections, total = [], Counter()
    for key, claims_path, values_path, config_path in papers:
        text, count = paper_section(claims_path, values_path, config_path, [f for k, f in extras if k == key])
        sections.append(text)
        total += count
    head = ["# gaitlab reproduction report\n",
            "Every number and checkable statement the papers publish, beside the value this pipeline computes. "
            "Published values come only from `claims/*.yaml`; ours come from the pipeline's results. "
            "Verdicts: **reproduced** (within the stated tolerance), **differs** (outside it; the last column says why), "
            "**not reproducible** (no value can be computed from what is published; the reason is given).\n",
            "Overall: " + ", ".join(f"{n} {k}" for k, n in sorted(total.items())) + ".\n"]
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


HTML_HEAD = """<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>gaitlab reproduction report</title>
<style>body{font-family:sans-serif;max-width:110em;margin:auto;padding:1em}
table{border-collapse:collapse;font-size:85%}td,th{border:1px solid #ccc;padding:3px 6px;vertical-align:top}
th{background:#eee}</style></head><body>
"""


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
    write_text(args.html, HTML_HEAD + markdown.markdown(text, extensions=["tables"]) + "\n</body></html>\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())

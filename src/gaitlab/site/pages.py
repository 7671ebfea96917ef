"""The site's MyST pages, written from a paper's gathered data (``gaitlab.site.data``).

Each function returns one page's MyST Markdown.  Tables that need colour and a
stable anchor per row are raw HTML (MyST passes it through; Sphinx's search
still indexes its text); everything else is plain MyST so that Sphinx checks
the cross-references at build time.
"""
from __future__ import annotations

import html
import re
from pathlib import Path

import yaml

from gaitlab.core.report import (
    _fmt,  # the report's number format: the site and its plain-text twin agree
)

from gaitlab.core.claims import QUALIFIERS, VERDICTS

from .data import VERDICT_CLASS, Paper, config_value, headlines


def _e(x) -> str:
    return html.escape(str(x), quote=True)


def verdict_badge(verdict: str, text: str | None = None) -> str:
    return f'<span class="verdict {VERDICT_CLASS[verdict]}">{_e(text or verdict)}</span>'


def qualifier_anchor(q: str) -> str:
    return "qualifier-" + q.replace(" ", "-")


def qualifier_note(q: str) -> str:
    """A verdict's qualifier, linked to its definition (nothing for a plain comparison of numbers)."""
    return (f'<div class="qualifier"><a href="../verdicts.html#{qualifier_anchor(q)}">{_e(q)}</a></div>'
            if q else "")


def _html_block(lines: list[str]) -> str:
    """One raw HTML block: MyST ends a raw block at a blank line, so none may appear inside."""
    return "\n".join(line for line in lines if line.strip()) + "\n"


def cause_table(p: Paper, claims_href: str) -> str:
    """Verdict counts of a paper, the non-reproduced ones split by root cause."""
    rows = []
    for verdict in VERDICTS:
        n = p.counts[verdict]
        if not n:
            continue
        groups = p.causes(verdict)
        rows.append(f'<tr><th scope="row">{verdict_badge(verdict)}</th><td class="num">{n}</td><td></td></tr>')
        for cause, members in groups if verdict != "reproduced" else []:
            first = members[0].verdict.id
            rows.append(f'<tr class="cause"><td></td><td class="num">{len(members)}</td>'
                        f'<td><a href="{claims_href}#{_e(first)}">{_e(cause)}</a></td></tr>')
    return _html_block([('<table class="causes"><thead><tr><th>verdict</th><th>claims</th><th>root cause</th></tr>'
                        '</thead><tbody>'), *rows, "</tbody></table>"])


def card(p: Paper, notebooks: list[str]) -> str:
    k = p.key
    nb = ", ".join(f"[{n}]({k}/notebooks/{n}.ipynb)" for n in notebooks) or "none"
    findings = "\n".join(f"- {h}" for h in headlines(p))
    return (f":::{{container}} card\n**[{_md(p.title)}]({k}/index.md)** — {_md(p.authors)}\n\n"
            f"{cause_table(p, f'{k}/claims.html')}\n{findings}\n\n"
            f"[Claims]({k}/claims.md) · [Figures]({k}/index.md#figures) · [Errata]({k}/errata.md) · "
            f"[Choices]({k}/choices.md) · Notebooks: {nb}\n:::\n")


def _md(text: str) -> str:
    """Plain text safe inside MyST: no stray markup characters."""
    return re.sub(r"([\\`*_\[\]<>$|])", r"\\\1", str(text))


def claims_page(p: Paper) -> str:
    head = ["id", "claim (source)", "paper", "ours", "unit", "difference", "tolerance", "verdict", "how / why"]
    rows = []
    for c in p.claims:
        v = c.verdict
        tol = _e(v.tolerance) + (f'<div class="why">{_e(c.tol_reason)}</div>' if c.tol_reason else "")
        # a derived cause is this reason's own first sentence (or a sibling's): shown only when the claims file names it
        cause = f'<div class="cause-of">root cause: {_e(c.cause)}</div>' if c.cause and not c.cause_derived else ""
        rows.append(
            f'<tr id="{_e(v.id)}" class="{VERDICT_CLASS[v.verdict]}">'
            f'<td class="id"><a class="anchor" href="#{_e(v.id)}">{_e(v.id)}</a></td><td class="claim">{_e(v.statement)}'
            f'<div class="why">{_e(v.source)}</div></td><td class="num">{_e(_fmt(v.paper))}</td><td class="num">{_e(_fmt(v.ours))}</td>'
            f'<td class="unit">{_e(c.unit)}</td><td class="num">{_e(_fmt(v.difference))}</td><td>{tol}</td>'
            f'<td>{verdict_badge(v.verdict)}{qualifier_note(v.qualifier)}</td><td class="how">{_e(v.how)}{cause}</td></tr>')
    table = _html_block(['<div class="table-wrap"><table class="claims"><thead><tr>',
                         "".join(f"<th>{h}</th>" for h in head), "</tr></thead><tbody>", *rows,
                         "</tbody></table></div>"])
    return (f"# Claims ({p.key})\n\n*{_md(p.title)}*\n\nEvery number and checkable statement the paper publishes, beside ours. "
            f"The verdicts and their qualifiers are defined on [one page](../verdicts.md); under each tolerance, "
            f"the reason for its width.\n\n{cause_table(p, 'claims.html')}\n{table}")


def errata_page(p: Paper) -> str:
    out = [f"# Errata ({p.key})\n\n*{_md(p.title)}*\n",
           f"{len(p.errata)} misprints found by the derivations, each checked by the test named.\n"]
    for e in p.errata:
        out.append(f"({e['id']})=\n:::{{admonition}} Erratum in {_md(e['equation'])} — `{e['id']}`\n:class: note\n\n"
                   f"**Printed:** `{e['printed']}`\n\n**Correct:** `{e['correct']}`\n\n"
                   f"**What it changes:** {_md(e['effect'])}\n\n**Checked by:** `{e['checked_by']}`\n:::\n")
    return "\n".join(out) if p.errata else out[0] + "\nNone found.\n"


def choices_page(p: Paper) -> str:
    out = [f"# Choices ({p.key})\n\n*{_md(p.title)}*\n",
           f"Where the paper is silent we chose; each choice is declared in `config/{p.key}.yaml` under `choices:`.\n"]
    for c in p.choices:
        out.append(f"({p.key}.choice.{c['id']})=\n## `{c['id']}`\n\n{_md(c['text'])}\n")
    return "\n".join(out) if p.choices else out[0] + "\nNone.\n"


def _fig_numbers(source: str) -> set[str]:
    """The figure numbers a claim's source names: 'Fig. 4', 'Figs. 7.9-7.11' (both ends), 'Fig. 7.1'."""
    found = set()
    for m in re.finditer(r"Fig(?:ure|s)?\.?\s*([\d.]+(?:\s*-\s*[\d.]+)?)", source):
        found.update(x.strip(" .") for x in m.group(1).split("-"))
    return found


def figure_page(p: Paper, stem: str, file: str, cap: dict) -> str:
    number = re.sub(r"^[^\d]*", "", cap["title"])
    related = [c for c in p.claims if number and number in _fig_numbers(c.verdict.source)]
    inputs = {path: config_value(p.config, path) for path in cap.get("inputs", [])}
    # a long caption stays beside the figure only: as a heading it would fill the screen and the navigation
    heading = cap["title"] if len(cap["caption"]) > 70 else f"{cap['title']}: {cap['caption'].rstrip('.')}"
    out = [f"# {heading}\n",
           ":::::{container} fig-pair\n", f"```{{image}} {file}\n:alt: our {cap['title']}\n:class: ours\n```\n",
           "::::{container} fig-side\n", f"**The paper's caption.** {cap['caption']}\n"]
    if cap.get("text"):
        out.append(f"**What the paper says it shows.** {cap['text']}\n")
    if cap.get("ours"):
        out.append(f"**Reading our figure.** {cap['ours']}\n")
    if related:
        out.append("**Claims read from this figure:**\n")
        out += [f'- <a href="../claims.html#{_e(c.verdict.id)}">{_e(c.verdict.id)}</a> {verdict_badge(c.verdict.verdict)}\n'
                for c in related]
    out.append("::::\n:::::\n")
    out.append("## Inputs we chose\n")
    out.append((f"From `config/{p.key}.yaml` as the pipeline validates it (a parameter it leaves out takes the model's "
                f"declared default, in `src/gaitlab/{p.key}/parameters.yaml`), each with its source; inputs the paper "
                f"leaves open are listed under [Choices](../choices.md):\n\n```yaml\n{yaml.safe_dump(inputs, sort_keys=False, width=100)}```\n")
               if inputs else "None: this figure has no model input.\n")
    svg = file.rsplit(".", 1)[0] + ".svg"
    if file.endswith(".png"):
        out.append(f"Download: {{download}}`PNG <{file}>`, {{download}}`SVG <{svg}>`.\n")
    return "\n".join(out)


def paper_page(p: Paper, figures: list[tuple[str, dict]], notebooks: list[str]) -> str:
    findings = "\n".join(f"- {h}" for h in headlines(p))
    figs = "\n".join(f"- [{cap['title']}](figures/{stem}.md): {cap['caption']}" for stem, cap in figures)
    nbs = "\n".join(f"- [{n}](notebooks/{n}.ipynb)" for n in notebooks) or "None."
    toc = "\n".join(["```{toctree}", ":hidden:", "", "claims", "errata", "choices",
                     *[f"figures/{stem}" for stem, _ in figures], *[f"notebooks/{n}" for n in notebooks], "```"])
    return (f"# {_md(p.title)}\n\n*{_md(p.authors)}*\n\n{toc}\n\n## Findings\n\n{findings}\n\n{cause_table(p, 'claims.html')}\n"
            f"[All claims](claims.md) · [Errata ({len(p.errata)})](errata.md) · [Choices ({len(p.choices)})](choices.md)\n\n"
            f"## Figures\n\n{figs}\n\n## Notebooks\n\nThe executed derivations, rendered from the pipeline's "
            f"notebooks (not re-run):\n\n{nbs}\n")


def verdicts_page() -> str:
    rows = "\n".join(f"- {verdict_badge(v)} — {d}." for v, d in VERDICTS.items())
    quals = "\n".join(f"({qualifier_anchor(q)})=\n### {q}\n\n{d}.\n" for q, d in QUALIFIERS.items())
    return ("# Verdicts\n\nEvery claim of every paper gets one of three verdicts; they are defined here and nowhere else "
            "(`gaitlab.core.claims`; the report's legend is the same text).\n\n"
            f"{rows}\n\n## Qualifiers\n\nWhere a verdict is not a plain comparison of two numbers, one qualifier beside it "
            f"says what it rests on:\n\n{quals}\nA claim's *root cause* groups claims that are not reproduced for one "
            "shared reason (its `cause:` field in the claims file, or else its shared reason text); "
            "see [About](about.md) for how it is derived.\n")


def start_values_section(files: list[tuple[str, dict]]) -> str:
    """The FMU page's section on the hopper's gait start values: (site path of the .ssv, its values) per gait."""
    if not files:
        return ""
    rows = []
    for rel, v in files:
        gait = Path(rel).stem.split("_", 1)[1]
        rows.append(f"| {gait} | {{download}}`{Path(rel).name} <{rel}>` | "
                    + " | ".join(_fmt(v[k]) for k in START_COLUMNS) + " |")
    return ("\n\n## Start values of the hopper's four gaits\n\n"
            "Each `.ssv` file beside the FMUs (SSP 1.0 parameter values) sets every settable variable of `Hopper.fmu` "
            "(FMI 2.0 and 3.0): all parameters -- the gait's published gains `Ks*`, `Kf*`, the offset `cf*` and "
            "design speed `dd0` of the inverse problem -- and the state, controller discretes and mode just after a "
            "lift-off from the gait's fixed point. Started there the FMU hops once and lifts off at the same state "
            "(`tests/test_hopper_startvalues.py` checks it for each file in fmpy). In fmpy:\n\n"
            "```python\nfrom fmpy import simulate_fmu\nfrom fmpy.ssp.ssd import read_ssv\n\n"
            "cast = {\"Real\": float, \"Integer\": int}\n"
            "start = {p.name: cast[p.type](p.value) for p in read_ssv(\"fmu/hopper_mirror.ssv\").parameters}\n"
            "result = simulate_fmu(\"fmu/Hopper.fmu\", start_values=start, stop_time=5.0)\n```\n\n"
            "| gait | file | " + " | ".join(START_COLUMNS) + " |\n|" + "---|" * (len(START_COLUMNS) + 2) + "\n"
            + "\n".join(rows) + "\n")


#: the columns of the start-values table: what makes the gaits differ, then where each starts
START_COLUMNS = ("Ks3", "Kf1", "Kf2", "Kf3", "Kf4", "dd0", "th1", "th2", "dx", "dy")

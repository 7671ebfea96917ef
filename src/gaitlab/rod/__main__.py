"""Command line of the rod (dispatch only; the work is in analysis, figures and claims).

    python -m gaitlab.rod fixed_point --config C --schema S --json OUT.json --md OUT.md
    python -m gaitlab.rod data fig6 --config C --schema S --json results/rod/fig6.json [--md ...] [--run ...]
    python -m gaitlab.rod figure fig6 --config C --schema S --data results/rod/fig6.json results/rod/fig6_run.json --png P --svg S
    python -m gaitlab.rod claims --config C --schema S --claims claims/rod.yaml --data results/rod/{fixed_point,fig4,...}.json --json OUT
"""
from __future__ import annotations

import sys
from pathlib import Path

from ..core import claims as core_claims
from ..core.cli import Verb, main
from ..core.io import read_json, write_json, write_text
from . import analysis as rod_analysis
from . import claims as rod_claims

#: saved result -> the analysis that computes it (extra outputs: the --md table, the --run trajectory)
DATA = {"fig2": rod_analysis.fig2_data, "fig4": rod_analysis.fig4_data, "fig6": rod_analysis.fig6_data,
        "fig7": rod_analysis.fig7_data, "fig8": rod_analysis.fig8_data, "fig9": rod_analysis.fig9_data}
#: the second output of an analysis that has one: fig4's table, fig6's trajectory
EXTRA_OUTPUT = {"fig4": "md", "fig6": "run"}
#: the results the claims are judged from
CLAIM_RESULTS = ("fixed_point", "fig4", "fig6", "fig7", "fig8", "fig9")


def _fixed_point(args, cfg):
    res, text = rod_analysis.fixed_point_report(cfg)
    write_json(args.json, res)
    write_text(args.md, text)


def _data(args, cfg):
    extra = EXTRA_OUTPUT.get(args.name)
    if extra and getattr(args, extra) is None:  # refused before any work
        print(f"python -m gaitlab.rod data {args.name}: needs --{extra}", file=sys.stderr)
        raise SystemExit(2)
    res = DATA[args.name](cfg)
    if extra:
        res, second = res
        (write_text if extra == "md" else write_json)(getattr(args, extra), second)
    write_json(args.json, res)


def _known(args, names):
    if args.name not in names:
        print(f"python -m gaitlab.rod figure: unknown figure {args.name!r}; known: {', '.join(names)}", file=sys.stderr)
        raise SystemExit(2)


def _figure(args, cfg):
    from . import figures as rod_figures
    _known(args, rod_figures.FIGURES)
    data = {Path(p).stem: read_json(p) for p in args.data}
    overlay = (core_claims.claim(core_claims.load(args.claims), "rod.experiment_point")
               if args.claims and args.name == "fig7" else None)
    rod_figures.draw(args.name, cfg, data, [args.png, args.svg], overlay)


def _claims(args, cfg):
    saved = {Path(p).stem: p for p in args.data}
    if sorted(saved) != sorted(CLAIM_RESULTS):
        print(f"python -m gaitlab.rod claims: --data must be results/rod/<name>.json for each of "
              f"{', '.join(CLAIM_RESULTS)}, got {', '.join(args.data)}", file=sys.stderr)
        raise SystemExit(2)
    write_json(args.json, rod_claims.claims_values(core_claims.load(args.claims), rod_analysis.bar_params(cfg, "running_bar"),
                                                   *(read_json(saved[k]) for k in CLAIM_RESULTS)))


VERBS = {
    "fixed_point": Verb(_fixed_point, "the running bar's fixed point: closed form against Newton", outputs=("json", "md")),
    "data": Verb(_data, "compute the saved result behind one figure", outputs=("json",),
                 options=(("name", dict(choices=sorted(DATA))), ("--md", dict(metavar="PATH", help="fig4's table")),
                          ("--run", dict(metavar="PATH", help="fig6's trajectory")))),
    "figure": Verb(_figure, "draw one figure from its saved results", outputs=("png", "svg"),
                   options=(("name", dict(help="a figure of rod/figures.py FIGURES")),
                            ("--data", dict(nargs="+", required=True, metavar="PATH", help="results/rod/<name>.json")),
                            ("--claims", dict(metavar="PATH", help="claims/rod.yaml (fig7's comparison point)")))),
    "claims": Verb(_claims, "our value for every claim of claims/rod.yaml", inputs=("claims",), outputs=("json",),
                   options=(("--data", dict(nargs="+", required=True, metavar="PATH",
                                            help="results/rod/<name>.json of " + ", ".join(CLAIM_RESULTS))),)),
}

if __name__ == "__main__":
    sys.exit(main("rod", __doc__, VERBS))

"""Command line of the biped (dispatch only; the work is in analysis, figures and claims).

    python -m gaitlab.biped stage gaits --config C --schema S --data results/biped/searches.json --json results/biped/gaits.json
    python -m gaitlab.biped analysis --data results/biped/{searches,gaits,stability,runs,families}.json --json results/biped/analysis.json
    python -m gaitlab.biped table gaits --data ... --md results/biped/gaits.md
    python -m gaitlab.biped figure fig7_2 --config C --schema S --data results/biped/gaits.json --png P --svg S
    python -m gaitlab.biped animation --config C --schema S --data results/biped/gaits.json --gif G
    python -m gaitlab.biped claims --data results/biped/analysis.json --json results/biped/claims_values.json
"""
from __future__ import annotations

import json
import sys
from pathlib import Path

from ..core import claims as core_claims
from ..core.cli import Verb, main
from ..core.io import read_json, write_json, write_text
from . import analysis as biped_analysis, claims as biped_claims


def _saved(args, needs) -> dict:
    """The merged results of ``--data``; refused before any work unless they are exactly the stages ``needs``."""
    given = [Path(p).stem for p in args.data]
    if sorted(given) != sorted(needs):
        print(f"python -m gaitlab.biped {args.verb} {getattr(args, 'name', '')}: --data must be the results of "
              f"{', '.join(needs) or 'no stage'} (results/biped/<stage>.json), got {', '.join(given) or 'none'}",
              file=sys.stderr)
        raise SystemExit(2)
    return biped_analysis.merge(read_json(p) for p in args.data)


def _stage(args, cfg):
    saved = _saved(args, biped_analysis.STAGES[args.name])
    # insertion order kept: the tables list the gaits and searches in the order they were computed
    write_json(args.json, biped_analysis.COMPUTE[args.name](cfg, saved), sort_keys=False)


def _analysis(args, cfg):
    res = _saved(args, list(biped_analysis.STAGES))
    write_text(args.json, json.dumps(res, indent=1, sort_keys=True, default=float) + "\n")


def _table(args, cfg):
    write_text(args.md, biped_analysis.TABLE_TEXT[args.name](_saved(args, biped_analysis.TABLES[args.name])))


def _figure(args, cfg):
    from . import figures as biped_figures
    if args.name not in biped_figures.FIGURES:
        print(f"python -m gaitlab.biped figure: unknown figure {args.name!r}; known: {', '.join(biped_figures.FIGURES)}",
              file=sys.stderr)
        raise SystemExit(2)
    if args.claims and args.name not in biped_figures.PRINTED_EIGENVALUES:
        print(f"python -m gaitlab.biped figure {args.name}: --claims is for the figures that overlay the thesis' "
              f"printed values ({', '.join(biped_figures.PRINTED_EIGENVALUES)})", file=sys.stderr)
        raise SystemExit(2)
    claims = core_claims.load(args.claims) if args.claims else None
    biped_figures.make(args.name, cfg, _saved(args, biped_figures.FIGURES[args.name]), [args.png, args.svg], claims)


def _animation(args, cfg):
    from . import figures as biped_figures
    biped_figures.make("animation", cfg, _saved(args, biped_figures.ANIMATION["animation"]), [args.gif])


def _claims(args, cfg):
    write_json(args.json, biped_claims.values(_saved(args, ["analysis"])))


_DATA = ("--data", dict(nargs="*", default=[], metavar="PATH", help="results/biped/<stage>.json it reads"))
VERBS = {
    "stage": Verb(_stage, "compute one analysis stage from the stages before it", outputs=("json",),
                  options=(("name", dict(choices=list(biped_analysis.STAGES))), _DATA)),
    "analysis": Verb(_analysis, "join the five stages into analysis.json", outputs=("json",), options=(_DATA,),
                     config=False),
    "table": Verb(_table, "one Markdown table of Chapter 7", outputs=("md",),
                  options=(("name", dict(choices=list(biped_analysis.TABLES))), _DATA), config=False),
    "figure": Verb(_figure, "one figure of the thesis", outputs=("png", "svg"),
                   options=(("name", dict(help="a figure of biped/figures.py FIGURES")), _DATA,
                            ("--claims", dict(default=None, metavar="PATH",
                                              help="claims/biped.yaml: the printed eigenvalues the figure overlays")))),
    "animation": Verb(_animation, "the walker animation (GIF)", outputs=("gif",), options=(_DATA,)),
    "claims": Verb(_claims, "our value for every claim of claims/biped.yaml", outputs=("json",), options=(_DATA,),
                   config=False),
}

if __name__ == "__main__":
    sys.exit(main("biped", __doc__, VERBS))

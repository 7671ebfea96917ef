"""Command line of the ball (dispatch only).

    python -m gaitlab.ball bounces --config C --schema S --json results/ball/bounces.json
    python -m gaitlab.ball figure bounces --config C --schema S --data results/ball/bounces.json --png P --svg S
    python -m gaitlab.ball claims --config C --schema S --data results/ball/bounces.json --json OUT
"""
from __future__ import annotations

import sys
from pathlib import Path

from ..core.cli import Verb, main
from ..core.io import read_json, write_json
from . import analysis as ball_analysis
from . import claims as ball_claims


def _bounces(args, cfg):
    write_json(args.json, ball_analysis.bounces(cfg))


def _figure(args, cfg):
    from . import figures as ball_figures
    ball_figures.draw(args.name, {Path(p).stem: read_json(p) for p in args.data}, [args.png, args.svg])


def _claims(args, cfg):
    write_json(args.json, ball_claims.claims_values(read_json(args.data)))


VERBS = {
    "bounces": Verb(_bounces, "the first impact times, simulated", outputs=("json",)),
    "figure": Verb(_figure, "draw one figure from its saved results", outputs=("png", "svg"),
                   options=(("name", dict(choices=["bounces"])),
                            ("--data", dict(nargs="+", required=True, metavar="PATH")))),
    "claims": Verb(_claims, "our value for every claim of claims/ball.yaml", outputs=("json",),
                   options=(("--data", dict(required=True, metavar="PATH", help="results/ball/bounces.json")),)),
}

if __name__ == "__main__":
    sys.exit(main("ball", __doc__, VERBS))

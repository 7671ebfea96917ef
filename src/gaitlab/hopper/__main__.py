"""Command line of the hopper (dispatch only; the work is in analysis, figures and claims).

    python -m gaitlab.hopper table2 --config C --schema S --claims claims/hopper.yaml --json J --md M --csv V
    python -m gaitlab.hopper matrices --config C --schema S --json J --md M
    python -m gaitlab.hopper gait mirror --config C --schema S --table2 results/hopper/table2.json --json J --png P --svg S
    python -m gaitlab.hopper basin --config C --schema S --table2 T --gaits results/hopper/fig*_*.json --json J --png P --svg S
    python -m gaitlab.hopper claims --table2 T --gaits results/hopper/fig*_*.json --basin B --json J --verdicts M
    python -m gaitlab.hopper startvalues mirror --run results/hopper/fig5_mirror.json --ssv fmu/hopper_mirror.ssv
"""
from __future__ import annotations

import sys
from pathlib import Path

from ..core.cli import Verb, main
from ..core.io import read_json, write_json, write_text
from . import analysis as hopper_analysis
from . import claims as hopper_claims
from . import gaits as hopper_gaits


def _gait_runs(args) -> dict:
    """gait -> its saved run, from the --gaits files (named <fig>_<gait>.json); all four or refused."""
    runs = {Path(p).stem.split("_", 1)[-1]: p for p in args.gaits}
    if sorted(runs) != sorted(hopper_gaits.GAITS):
        print(f"python -m gaitlab.hopper {args.verb}: --gaits must name one <fig>_<gait>.json for each of "
              f"{', '.join(hopper_gaits.GAITS)}, got {', '.join(args.gaits)}", file=sys.stderr)
        raise SystemExit(2)
    return {g: read_json(runs[g]) for g in hopper_gaits.GAITS}


def _table2(args, cfg):
    res = hopper_analysis.table2(cfg, args.claims)
    write_json(args.json, res)
    text, csv = hopper_analysis.table2_markdown(res)
    write_text(args.md, text)
    write_text(args.csv, "\n".join(",".join(str(v) for v in row) for row in csv) + "\n")


def _matrices(args, cfg):
    res = hopper_analysis.matrices_report(cfg)
    write_json(args.json, res)
    write_text(args.md, hopper_analysis.matrices_markdown(res))


def _gait(args, cfg):
    from .figures import gait_figure
    res, run = hopper_analysis.gait_run(cfg, args.name, read_json(args.table2))
    write_json(args.json, res)
    gait_figure(args.name, run, [args.png, args.svg])  # drawn from the live run: its trajectory is not saved


def _basin(args, cfg):
    from .figures import basin_figure
    runs = _gait_runs(args)
    res = hopper_analysis.basin_report(cfg, read_json(args.table2), runs)
    write_json(args.json, res)
    basin_figure(res, [args.png, args.svg])


def _claims(args, cfg):
    runs = _gait_runs(args)
    vals = hopper_claims.claims_values(read_json(args.table2), runs, read_json(args.basin))
    write_json(args.json, vals)
    write_text(args.verdicts, hopper_claims.verdicts_markdown(vals))


def _startvalues(args, cfg):
    from .startvalues import write_ssv
    run = read_json(args.run)
    if run.get("gait") != args.name:
        print(f"python -m gaitlab.hopper startvalues: {args.run} is the run of gait {run.get('gait')!r}, "
              f"not {args.name!r}", file=sys.stderr)
        raise SystemExit(2)
    write_ssv(args.ssv, args.name, run)


_GAITS = ("--gaits", dict(nargs="+", required=True, metavar="PATH", help="the four results/hopper/<fig>_<gait>.json"))
VERBS = {
    "table2": Verb(_table2, "Table 2: gains and fixed points by the paper's maps, and the inverse problem",
                   inputs=("claims",), outputs=("json", "md", "csv")),
    "matrices": Verb(_matrices, "the mapping matrices (9)-(13) against the full model", outputs=("json", "md")),
    "gait": Verb(_gait, "one gait of the full closed-loop model and its figure", inputs=("table2",),
                 outputs=("json", "png", "svg"), options=(("name", dict(choices=list(hopper_gaits.GAITS))),)),
    "basin": Verb(_basin, "the range of convergence of every gait and its figure", inputs=("table2",),
                  outputs=("json", "png", "svg"), options=(_GAITS,)),
    "claims": Verb(_claims, "our value for every claim of claims/hopper.yaml and the verdicts",
                   inputs=("table2", "basin"), outputs=("json", "verdicts"), options=(_GAITS,), config=False),
    "startvalues": Verb(_startvalues, "the FMU start values (SSP .ssv) that put the hopper FMU on one gait",
                        inputs=("run",), outputs=("ssv",), config=False,
                        options=(("name", dict(choices=list(hopper_gaits.GAITS))),)),
}

if __name__ == "__main__":
    sys.exit(main("hopper", __doc__, VERBS))

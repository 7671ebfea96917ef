"""The hopper's four basins of attraction: a 2-D slice of the lift-off section through each gait.

    python -m gaitlab.hopper.robustness shard --config config/robustness.yaml \
        --schema workflow/schemas/robustness.schema.yaml --gaits results/hopper/fig*_*.json \
        --shard 0 --of 4 --out s0.json
    python -m gaitlab.hopper.robustness merge --out hopper_basin.json s0.json s1.json ...
    python -m gaitlab.hopper.robustness summary --config ... --schema ... --basin hopper_basin.json \
        --gaits results/hopper/fig*_*.json --out hopper_summary.json
    python -m gaitlab.hopper.robustness claims --summary hopper_summary.json \
        --claims-values results/robustness/claims_values.json     # adds the hopper's entry

The section is the full model's lift-off, z = [th1, dth1, th2, dd] just before it
(:mod:`.poincare`); each gait's fixed point z* and the Jacobian J of its return map come
from the hopper pipeline's gait run (results/hopper/<fig>_<gait>.json), computed once
there.  The slice varies two coordinates of z (config ``plane``) about z*, the others stay
at z*.  Each start hops on the compiled engine (one continuous simulation, read at every
lift-off: :class:`.basin.FullReturnMap`) for at most ``max_hops`` hops and is classified
in the four classes of a basin slice (:data:`gaitlab.core.basin.CLASSES`):

* ``converges``: the Lyapunov level of the error (:class:`.basin.Lyapunov`, P from J)
  fell to ``q`` times its start value: the start is attracted by the gait.  The gaits
  contract at very different rates (rho(J) from about 0.2 to 0.95 per hop), so an absolute
  tolerance after 50 hops, as for the biped, would call a start of the slow mirror gait
  "other" however close it began; the level relative to the start is fair to all four;
* ``other``: still hopping after ``max_hops`` hops without that contraction (another
  attractor, or a transient slower than the horizon);
* ``falls``: |th1| past 60 deg;
* ``stalls``: the hopping stops: no lift-off or touch-down within 2 s, a lift-off without
  upward speed, an irregular hop, an integrator failure, or a start that is no valid
  lift-off state.

The summary (area, smallest radius) is the one of every basin slice (:func:`gaitlab.core.basin.summary`),
in the plane's own units and again in fractions of the section's scales
(:func:`.basin.section_scales`: 60 deg for th1, dd0 / r_c for dth1, ...), where the radius
meets the hopper's "narrow" threshold (choice basin_narrow of config/hopper.yaml).
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

from ..core.basin import grid, summary as slice_summary
from ..core.config import ConfigError, load
from ..core.io import read_json, write_json
from ..core.status import Status
from ..core.sweep import merge_files, run_shard
from . import basin as hopper_basin
from .gaits import GAITS
from .maps import Plant
from .poincare import SECTION_Z, FullHopper

TASK = "hopper_basin"

#: what each simulation outcome counts as (everything not listed: stalls)
OUTCOME = {Status.CONTRACTED: "converges", Status.NO_CONTRACTION: "other",
           Status.FALL: "falls", Status.TERMINAL: "falls"}


def load_config(config, schema) -> dict:
    return load(config, schema, "robustness")


def read_gaits(paths) -> dict:
    """gait -> its saved run (params, z_star, jacobian), in the order of :data:`.gaits.GAITS`."""
    runs = {}
    for p in paths:
        r = read_json(p)
        if r.get("gait") not in GAITS:
            raise ValueError(f"{p}: gait {r.get('gait')!r} is not one of {list(GAITS)}")
        runs[r["gait"]] = r
    missing = [g for g in GAITS if g not in runs]
    if missing:
        raise ValueError(f"gait runs missing for {missing} (got {sorted(runs)})")
    return {g: runs[g] for g in GAITS}


def spec(cfg: dict, gait: str) -> dict:
    """The slice of one gait in the shape of the biped's basin spec (plane, half_width, n)."""
    s = cfg[TASK]
    return {"plane": list(s["plane"]), "half_width": list(s["half_width"][gait]), "n": int(s["n"])}


def scales(run: dict) -> np.ndarray:
    """The section's scales (:func:`.basin.section_scales`) at the gait's parameters."""
    p = run["params"]
    return hopper_basin.section_scales(Plant.from_mapping(p), float(p["dd0"]))


class Gait:
    """One gait's fixed point, its Lyapunov level and its return map on the compiled engine."""

    def __init__(self, run: dict, s: dict, engine: str = "c"):
        self.z_star = np.array(run["z_star"], float)
        self.scale = scales(run)
        self.lyap = hopper_basin.Lyapunov.of(np.array(run["jacobian"], float), self.scale)
        if self.lyap is None:
            raise ValueError(f"gait {run['gait']}: its fixed point is unstable (rho(J) >= 1), it has no basin")
        self.map = hopper_basin.FullReturnMap(FullHopper(run["params"], engine=engine), float(s["rtol"]), float(s["atol"]))


def classify(g: Gait, z0, s: dict) -> dict:
    """A start's class, the status that decided it and the hops run."""
    dz = np.asarray(z0, float) - g.z_star
    if not np.any(dz):  # the fixed point itself (an odd grid's centre): converged at once
        return {"cls": "converges", "status": str(Status.CONTRACTED), "hops": 0}
    r = hopper_basin.converges(g.map, g.z_star, dz, g.lyap, float(s["q"]), int(s["max_hops"]), math.inf)
    return {"cls": OUTCOME.get(r["status"], "stalls"), "status": str(r["status"]), "hops": int(r["hops"])}


def points(cfg: dict) -> list[tuple[str, int, int]]:
    n = int(cfg[TASK]["n"])
    return [(g, i, j) for g in GAITS for i in range(n) for j in range(n)]


def start(cfg: dict, gait: str, z_star, i: int, j: int) -> np.ndarray:
    """Start (i, j) of a gait's slice: z* plus the offsets u[i], v[j] along the plane's coordinates."""
    sp = spec(cfg, gait)
    u, v = grid(sp)
    ia, ib = (SECTION_Z.index(c) for c in sp["plane"])
    z0 = np.array(z_star, float)
    z0[ia] += u[i]
    z0[ib] += v[j]
    return z0


def shard(cfg: dict, runs: dict, i: int, n: int) -> dict:
    built: dict[str, Gait] = {}  # each gait's model once per shard, and only the gaits the shard has

    def evaluate(pt):
        gait, a, b = pt
        g = built.get(gait) or built.setdefault(gait, Gait(runs[gait], cfg[TASK]))
        return {"gait": gait, "i": a, "j": b, **classify(g, start(cfg, gait, g.z_star, a, b), cfg[TASK])}
    return run_shard(points(cfg), evaluate, i, n)


def summary(cfg: dict, rows: list[dict], runs: dict) -> dict:
    """Per gait: counts, area and smallest radius (plane units and scaled), rho(J); the narrow verdict."""
    s = cfg[TASK]
    plane = list(s["plane"])
    out = {}
    for gait in GAITS:
        sp = spec(cfg, gait)
        mine = [r for r in rows if r["gait"] == gait]
        sc = scales(runs[gait])[[SECTION_Z.index(c) for c in plane]]
        scaled = dict(sp, half_width=[h / k for h, k in zip(sp["half_width"], sc)])
        raw, frac = slice_summary(sp, mine), slice_summary(scaled, mine)
        rho = float(np.max(np.abs(np.linalg.eigvals(np.array(runs[gait]["jacobian"], float)))))
        n_total, last = len(mine), int(s["n"]) - 1
        # a converging start on the slice's edge: the basin goes on beyond it, the area is a lower bound
        on_edge = any(r["cls"] == "converges" and (r["i"] in (0, last) or r["j"] in (0, last)) for r in mine)
        out[gait] = {**raw, "area_unit": f"({plane[0]} unit) x ({plane[1]} unit)",
                     "scaled_area": frac["area"], "scaled_smallest_radius": frac["smallest_radius"],
                     "scaled_slice_area": frac["slice_area"], "scale": [float(k) for k in sc],
                     "converging_fraction": raw["counts"]["converges"] / n_total,
                     "boundary_in_slice": raw["smallest_radius"] is not None, "converges_on_edge": on_edge,
                     "z_star": list(map(float, runs[gait]["z_star"])), "rho": rho,
                     "narrow": bool(frac["smallest_radius"] is not None and frac["smallest_radius"] < float(s["narrow"])),
                     "statuses": {st: sum(1 for r in mine if r["status"] == st) for st in sorted({r["status"] for r in mine})}}
    return {"plane": plane, "n": int(s["n"]), "max_hops": int(s["max_hops"]), "q": float(s["q"]),
            "narrow_threshold": float(s["narrow"]), "half_width": {g: list(s["half_width"][g]) for g in GAITS},
            "gaits": out, "narrow_all": bool(all(v["narrow"] for v in out.values()))}


def claims_values(summ: dict) -> dict:
    """Our value for robustness.hopper_narrow_convergence (claims/robustness.yaml), with how."""
    per = "; ".join(
        f"{g}: {v['counts']['converges']} of {summ['n'] ** 2} converge, area {v['scaled_area']:.4f}"
        + (" (the basin reaches the slice's edge: a lower bound)" if v["converges_on_edge"] else "") + ", smallest radius "
        + (f"{v['scaled_smallest_radius']:.3f}" if v["boundary_in_slice"] else "beyond the slice")
        + f" (rho(J) = {v['rho']:.3f})" for g, v in ((g, summ["gaits"][g]) for g in GAITS))
    return {"robustness.hopper_narrow_convergence": {
        "value": summ["narrow_all"],
        "how": f"full closed-loop model, slice ({', '.join(summ['plane'])}) of the lift-off section through each "
               f"gait's fixed point, {summ['n']} x {summ['n']} starts, <= {summ['max_hops']} hops on the compiled "
               f"engine, converging when the Lyapunov level falls to {summ['q']:g} of its start; area and radius in "
               f"fractions of the section's scales (60 deg, dd0 / r_c); narrow if the smallest distance from the "
               f"fixed point to a non-converging start is < {summ['narrow_threshold']:g} for every gait.  {per}"}}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m gaitlab.hopper.robustness", description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    for name in ("shard", "summary"):
        s = sub.add_parser(name)
        s.add_argument("--config", required=True)
        s.add_argument("--schema", required=True)
        s.add_argument("--gaits", nargs="+", required=True, help="the four gait runs results/hopper/<fig>_<gait>.json")
        s.add_argument("--out", required=True)
        if name == "shard":
            s.add_argument("--shard", type=int, required=True)
            s.add_argument("--of", type=int, required=True)
        else:
            s.add_argument("--basin", required=True, help="the merged sweep")
    m = sub.add_parser("merge")
    m.add_argument("--out", required=True)
    m.add_argument("inputs", nargs="+")
    c = sub.add_parser("claims")
    c.add_argument("--summary", required=True)
    c.add_argument("--claims-values", required=True, help="the robustness claims values file the entry is added to")
    a = ap.parse_args(argv)
    try:
        if a.cmd == "merge":
            merge_files(a.inputs, a.out)
        elif a.cmd == "claims":
            cv = Path(a.claims_values)
            write_json(cv, {**read_json(cv), **claims_values(read_json(a.summary))})
        else:
            if a.cmd == "shard" and not 0 <= a.shard < a.of:
                raise ValueError(f"--shard {a.shard}: must be in [0, {a.of - 1}] for --of {a.of}")
            cfg = load_config(a.config, a.schema)
            runs = read_gaits(a.gaits)
            if a.cmd == "shard":
                write_json(a.out, shard(cfg, runs, a.shard, a.of))
            else:
                write_json(a.out, summary(cfg, read_json(a.basin), runs))
    except (ConfigError, ValueError, OSError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())

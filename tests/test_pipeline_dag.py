"""End to end: the WHOLE DAG (rod, biped, hopper, FMUs, robustness sweeps on small grids, notebooks,
report) from a clean copy.

Every job runs shadowed (``GAITLAB_SHADOW=minimal``) with ``PYTHONPATH=src`` relative to
the job's directory, so a job that reads a file -- data or code -- it did not declare
fails.  The computed values are then checked against independent computations, the
verdicts against the claims' tolerances, and the DAG's bookkeeping (no-op rerun, a
deleted intermediate rebuilt, config overrides reaching exactly their model, the FMU
build depending on its config) by dry runs.
"""
import hashlib
import json
import math
import os
import re
from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import pipeline_snakemake

from gaitlab.core import claims as core_claims

MODELS = ["rod", "biped", "hopper"]


smk = pipeline_snakemake


def planned_jobs(cwd: Path, *args) -> dict[str, int]:
    """rule -> number of jobs a dry run plans (empty when there is nothing to do)."""
    proc = smk(cwd, "-n", *args)
    out = proc.stdout + proc.stderr
    if "Nothing to be done" in out:
        return {}
    table = out.split("Job stats:")[1].split("total")[0]
    return {m[1]: int(m[2]) for m in re.finditer(r"^(\S+)\s+(\d+)\s*$", table, re.M)}


@pytest.fixture(scope="module")
def built(pipeline):
    return pipeline


def _json(copy, rel):
    return json.loads((copy / rel).read_text())


def test_rerun_has_nothing_to_do(built):
    assert planned_jobs(built, "all") == {}


def test_verdicts_follow_the_tolerances(built):
    """Each verdict recomputed here from the claim's own tolerance, not by claims.judge."""
    for m in MODELS:
        data = core_claims.load(built / f"claims/{m}.yaml")
        values = _json(built, f"results/{m}/claims_values.json")
        verdicts = {v.id: v for v in core_claims.judge_all(data, values, require_all=True)}
        for c in data["claims"]:
            if c["kind"] == "overlay":
                continue
            v, mine = verdicts[c["id"]], values[c["id"]]
            if "not_reproducible" in mine:
                assert v.verdict == core_claims.NOT_REPRODUCIBLE, c["id"]
                continue
            paper = mine.get("paper_value", c.get("value"))
            if c["kind"] == "bool":
                expected = bool(mine["value"]) == bool(paper)
            else:
                ours, tol = float(mine["value"]), c.get("tol") or {}
                if "rounding" in tol:
                    expected = round(ours, tol["rounding"]) == round(float(paper), tol["rounding"])
                else:
                    bound = tol.get("abs", 0.0) + tol.get("rel", 0.0) * abs(float(paper))
                    expected = math.isfinite(ours) and abs(ours - float(paper)) <= bound
            assert v.verdict == (core_claims.REPRODUCED if expected else core_claims.DIFFERS), (c["id"], mine, paper)
        report = (built / "results/report/report.md").read_text()
        assert all(cid in report for cid in verdicts), m


def test_rod_fixed_point_against_the_closed_form(built):
    from gaitlab.rod import fixed_point

    res = _json(built, "results/rod/fixed_point.json")
    closed = np.array(fixed_point.fixed_point(res["params"]))  # (19)-(21), evaluated here
    assert np.max(np.abs(np.array(res["newton"]) - closed)) < 1e-7
    assert abs(res["mean_speed_simulated"] - res["mean_speed"]) < 1e-6 * abs(res["mean_speed"])
    assert np.max(np.abs(np.array(res["J_fd"]) - np.array(res["J_sym"]))) < 1e-4
    values = _json(built, "results/rod/claims_values.json")
    assert values["rod.eq19_theta_f"]["value"] == res["newton"][0]


def test_biped_stable_gait_is_a_periodic_walk(built):
    """One step simulated here from the saved gait returns to it, in the saved step time."""
    from gaitlab.biped.analysis import params
    from gaitlab.biped.fast import Biped

    cfg = yaml.safe_load((built / "results/biped/config.yaml").read_text())["biped"]
    gait = _json(built, "results/biped/gaits.json")["gaits"]["stable"]
    x_plus = [gait[k] for k in "aebf"]
    step = Biped(*params(cfg, cfg["slopes_deg"]["stable"])).step(x_plus)
    assert step.ok and np.max(np.abs(step.x_plus - x_plus)) < 1e-8
    stab = _json(built, "results/biped/stability.json")["stability"]["stable"]
    assert abs(step.T - stab["step_period_full"]) < 1e-8
    lam = [complex(*z) for z in stab["multipliers"]["variational"]]
    assert stab["stable"] == (max(map(abs, lam)) < 1)


def test_hopper_fixed_points_return_to_themselves(built):
    from gaitlab.hopper.figures import FIG_OF_GAIT
    from gaitlab.hopper.poincare import FullHopper

    for gait, fig in FIG_OF_GAIT.items():
        res = _json(built, f"results/hopper/{fig}_{gait}.json")
        z = np.array(res["z_star"])
        assert np.max(np.abs(FullHopper(res["params"]).return_map(z) - z)) < 1e-7, gait
        eig = [complex(e["re"], e["im"]) if isinstance(e, dict) else e for e in res["eig"]]
        assert abs(max(map(abs, eig)) - res["rho"]) < 1e-12, gait


def test_fmus_agree_with_the_python_reference(built):
    """Each importer's event times and post-event states within the stated tolerances of the
    Python reference (fmi-sim, an optional importer, only where it ran)."""
    for m in MODELS:
        for kind in ("fmpy", "libcosim", "fmisim"):
            data = _json(built, f"results/fmu/{m}_{kind}.json")
            if kind == "fmisim" and not data.get("comparisons"):
                continue
            assert data["passed"] and data["comparisons"], (m, kind)
            for c in data["comparisons"]:
                assert c["n_compared"] > 0, (m, kind, c)
                assert c["max_dt"] <= c["time_tol"] and c["max_dx"] <= c["state_tol"], (m, kind, c)


def test_a_deleted_intermediate_is_rebuilt(built):
    (built / "results/rod/fig6.json").unlink()
    jobs = planned_jobs(built, "all")
    assert jobs.get("rod_data_fig6") == 1, jobs
    smk(built, "--cores", "2", "all")
    assert (built / "results/rod/fig6.json").exists()
    assert planned_jobs(built, "all") == {}


def test_a_config_override_reruns_exactly_its_model(built, tmp_path):
    override = tmp_path / "override.yaml"
    override.write_text(yaml.safe_dump({"rod": {"fig6": {"max_steps": 30}}}))
    jobs = planned_jobs(built, "all", "--configfile", str(override))
    assert jobs.get("model_config") == 1 and jobs.get("rod_data_fig6") == 1, jobs
    assert not [r for r in jobs if r.startswith(("biped", "hopper", "fmu"))], jobs
    # ... and it reaches the job: the merged config is what the rod's jobs read
    smk(built, "--cores", "1", "results/rod/config.yaml", "--configfile", str(override))
    assert yaml.safe_load((built / "results/rod/config.yaml").read_text())["rod"]["fig6"]["max_steps"] == 30
    smk(built, "--cores", "1", "results/rod/config.yaml")  # back to config/rod.yaml as it is
    assert yaml.safe_load((built / "results/rod/config.yaml").read_text())["rod"]["fig6"]["max_steps"] == 60
    smk(built, "--touch", "all")  # the rod's outputs were made from exactly this config


def test_a_bad_override_is_refused_with_its_key(built, tmp_path):
    override = tmp_path / "bad.yaml"
    override.write_text(yaml.safe_dump({"rod": {"running_bar": {"e": {"value": 1.5, "unit": "1"}}}}))
    proc = smk(built, "-n", "all", "--configfile", str(override), check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "rod.running_bar.e.value = 1.5 is outside its valid range (0, 1)" in out and "--config/--configfile" in out
    proc = smk(built, "-n", "all", "--config", "no_such_model=1", check=False)
    assert proc.returncode != 0 and "no_such_model" in (proc.stdout + proc.stderr)


def test_the_fmu_build_depends_on_its_config(built):
    """A changed config/biped.yaml replans the biped's FMU builds.  (Changed in content: Snakemake 9
    compares a small input's checksum with the one it recorded, so a newer mtime alone replans nothing.)"""
    path = built / "config/biped.yaml"
    text, st = path.read_text(), path.stat()
    try:
        path.write_text(text + "\n# a comment the test adds: new bytes, same config\n")
        jobs = planned_jobs(built, "all")
        assert jobs.get("fmu_build_fmi2", 0) >= 1 and jobs.get("fmu_build_fmi3", 0) >= 1, jobs
    finally:
        path.write_text(text)
        os.utime(path, (st.st_atime, st.st_mtime))
    assert planned_jobs(built, "all") == {}


def _digests(root: Path, folders) -> dict[str, str]:
    return {str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
            for f in folders for p in sorted((root / f).rglob("*")) if p.is_file() and "benchmarks" not in p.parts}


def test_a_forced_rerun_gives_the_same_bytes(built):
    folders = ["results/rod", "figures/rod"]
    before = _digests(built, folders)
    smk(built, "--cores", "2", "--forceall", "rod_all")
    assert _digests(built, folders) == before

"""End to end: the rod's pipeline targets from a clean copy of the repository."""
import json

import yaml

from conftest import clean_copy, snakemake
from gaitlab.core import claims


def test_rod_pipeline_from_clean_copy(repo_copy):
    snakemake(repo_copy, "--cores", "2", "rod_all")
    for target in ["results/rod/claims_values.json", "results/notebooks/rod.html", "figures/rod/fig9.svg"]:
        assert (repo_copy / target).stat().st_size > 0, target
    values = json.loads((repo_copy / "results/rod/claims_values.json").read_text())
    data = claims.load(repo_copy / "claims/rod.yaml")
    verdicts = claims.judge_all(data, values)
    assert {v.id for v in verdicts} == {c["id"] for c in data["claims"] if c["kind"] != "overlay"}
    assert all(v.verdict in (claims.REPRODUCED, claims.DIFFERS, claims.NOT_REPRODUCIBLE) for v in verdicts)
    assert not any(v.how == "no value was computed" for v in verdicts)
    # a second run has nothing to do
    proc = snakemake(repo_copy, "--cores", "2", "rod_all")
    assert "Nothing to be done" in proc.stdout + proc.stderr


def test_figures_are_byte_reproducible(repo_copy, tmp_path):
    import subprocess
    import sys

    outs = []
    for k in range(2):
        stem = tmp_path / f"run{k}" / "fig7"
        subprocess.run([sys.executable, "-m", "gaitlab.rod", "fig7", "--config", "config/rod.yaml", "--schema",
                        "workflow/schemas/rod.schema.yaml", "--out", str(stem), "--data", str(stem) + ".json",
                        "--claims", "claims/rod.yaml"], check=True)
        outs.append([stem.with_suffix(s).read_bytes() for s in (".png", ".svg", ".json")])
    assert outs[0] == outs[1]


def test_bad_config_stops_the_pipeline_before_any_work(tmp_path):
    copy = clean_copy(tmp_path)
    cfg_path = copy / "config/rod.yaml"
    cfg = yaml.safe_load(cfg_path.read_text())
    cfg["rod"]["running_bar"] = {"e": {"value": 1.2, "unit": "1"}}
    cfg_path.write_text(yaml.safe_dump(cfg))
    proc = snakemake(copy, "--cores", "1", "rod_all", check=False)
    assert proc.returncode != 0
    assert "rod.running_bar.e.value = 1.2 is outside its valid range (0, 1)" in proc.stdout + proc.stderr
    assert not (copy / "results").exists() and not (copy / "figures/rod").exists()


def test_unknown_target_is_named(repo_copy):
    proc = snakemake(repo_copy, "--cores", "1", "no_such_target", check=False)
    assert proc.returncode != 0 and "no_such_target" in proc.stdout + proc.stderr

"""The model command lines and the workflow's front door: reproducible bytes, bad input refused early."""
import subprocess
import sys

import yaml
from conftest import clean_copy, snakemake

ROD = ["--config", "config/rod.yaml", "--schema", "workflow/schemas/rod.schema.yaml"]


def _run(*args, check=True):
    return subprocess.run([sys.executable, "-m", *args], check=check, capture_output=True, text=True)


def test_rod_data_and_figure_are_byte_reproducible(tmp_path):
    outs = []
    for k in range(2):
        d = tmp_path / f"run{k}"
        _run("gaitlab.rod", "data", "fig7", *ROD, "--json", str(d / "fig7.json"))
        _run("gaitlab.rod", "figure", "fig7", *ROD, "--data", str(d / "fig7.json"), "--claims", "claims/rod.yaml",
             "--png", str(d / "fig7.png"), "--svg", str(d / "fig7.svg"))
        outs.append([(d / f"fig7.{s}").read_bytes() for s in ("png", "svg", "json")])
    assert outs[0] == outs[1]
    assert not [p for p in tmp_path.rglob(".*")], "a temporary file of an atomic write was left behind"


def test_cli_errors_are_one_line_with_status_2(tmp_path):
    bad = tmp_path / "rod.yaml"
    cfg = yaml.safe_load(open("config/rod.yaml"))
    cfg["rod"]["running_bar"] = {"e": {"value": 1.2, "unit": "1"}}  # an override of the model's default
    bad.write_text(yaml.safe_dump(cfg))
    proc = _run("gaitlab.rod", "data", "fig7", "--config", str(bad), "--schema", "workflow/schemas/rod.schema.yaml",
                "--json", str(tmp_path / "x.json"), check=False)
    assert proc.returncode == 2 and "rod.running_bar.e.value = 1.2 is outside its valid range (0, 1)" in proc.stderr
    assert "Traceback" not in proc.stderr and not (tmp_path / "x.json").exists()
    proc = _run("gaitlab.rod", "data", "fig4", *ROD, "--json", str(tmp_path / "x.json"), check=False)
    assert proc.returncode == 2 and "needs --md" in proc.stderr
    proc = _run("gaitlab.biped", "figure", "fig7_4", "--config", "config/biped.yaml", "--schema",
                "workflow/schemas/biped.schema.yaml", "--png", "a.png", "--svg", "a.svg", check=False)
    assert proc.returncode == 2 and "--data must be the results of runs" in proc.stderr
    proc = _run("gaitlab.hopper", "no_such_verb", check=False)
    assert proc.returncode == 2 and "no_such_verb" in proc.stderr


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

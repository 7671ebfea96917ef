"""A real single-node SLURM cluster runs a sharded sweep; the result equals the local run byte for byte.

Needs root (scripts/slurm_single_node.sh installs Debian's slurm-wlm and munge with
apt-get when they are missing, and starts munged, slurmctld and slurmd).  The sweep
runs through the official executor plugin with profiles/slurm (squeue as status
command, no account); the local run uses one shard, the cluster three.
"""
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import ROOT, clean_copy

TARGET = "results/robustness/attractor.json"
CONFIG = ["robustness_config=config/robustness_small.yaml"]

pytestmark = pytest.mark.skipif(
    os.geteuid() != 0 or (shutil.which("apt-get") is None and shutil.which("slurmctld") is None),
    reason="a single-node SLURM needs root and apt-get (or an installed slurm-wlm)")


def _snakemake(workdir: Path, *args: str) -> subprocess.CompletedProcess:
    """The repository's Snakefile, in a fresh clean copy at ``workdir``."""
    clean_copy(workdir)
    env = dict(os.environ, PYTHONPATH=str(workdir / "src"), PYTHONHASHSEED="0", MPLBACKEND="Agg",
               PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}")
    env.pop("GAITLAB_ROBUSTNESS_CONFIG", None)
    return subprocess.run([sys.executable, "-m", "snakemake", *args],
                          check=False, cwd=workdir, env=env, capture_output=True, text=True, timeout=900)


def test_slurm_sweep_equals_local(tmp_path):
    up = subprocess.run(["bash", str(ROOT / "scripts" / "slurm_single_node.sh")], check=False, capture_output=True, text=True,
                        timeout=900)
    assert up.returncode == 0, up.stdout + up.stderr
    local = _snakemake(tmp_path / "local", "-c", "1", TARGET, "--config", *CONFIG, "robustness_shards=1")
    assert local.returncode == 0, local.stderr[-3000:]
    slurm = _snakemake(tmp_path / "slurm", "--profile", "profiles/slurm", TARGET,
                       "--config", *CONFIG, "robustness_shards=3")
    assert slurm.returncode == 0, slurm.stderr[-3000:]
    assert "submitted with SLURM jobid" in slurm.stderr  # the shards really went through the cluster
    assert len(list((tmp_path / "slurm" / "results" / "robustness" / "shards" / "attractor").glob("*_of_3.json"))) == 3
    assert (tmp_path / "local" / TARGET).read_bytes() == (tmp_path / "slurm" / TARGET).read_bytes()

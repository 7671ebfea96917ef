"""Sharding: partitions, merge checks, and byte-identical merged output for 1 and 3 shards
(the biped's sweeps and the hopper's basins)."""
import json
import subprocess
import sys
from pathlib import Path

import pytest

from gaitlab.biped import robustness as biped_robustness
from gaitlab.core.io import write_json
from gaitlab.core.sweep import merge, run_shard, shard_range
from gaitlab.hopper.gaits import GAITS
from test_robust_hopper_basin import hand_checked_run

ROOT = Path(__file__).resolve().parents[1]
SMALL = ROOT / "config" / "robustness_small.yaml"
SCHEMA = ROOT / "workflow" / "schemas" / "robustness.schema.yaml"


@pytest.mark.parametrize("n_points,n_shards", [(0, 1), (7, 1), (7, 3), (7, 7), (7, 9), (100, 6)])
def test_shards_partition_the_points(n_points, n_shards):
    got = [k for s in range(n_shards) for k in shard_range(n_points, s, n_shards)]
    assert got == list(range(n_points))
    sizes = [len(shard_range(n_points, s, n_shards)) for s in range(n_shards)]
    assert max(sizes) - min(sizes) <= 1


def test_bad_shard_refused():
    with pytest.raises(ValueError, match=r"shard 3: must be in \[0, 2\]"):
        shard_range(10, 3, 3)
    with pytest.raises(ValueError, match="shard count 0"):
        shard_range(10, 0, 0)


def test_merge_requires_every_point_once():
    pts = list(range(5))
    shards = [run_shard(pts, lambda k: {"v": k * k}, s, 2) for s in range(2)]
    assert [r["v"] for r in merge(shards[::-1])] == [0, 1, 4, 9, 16]
    with pytest.raises(ValueError, match="missing"):
        merge(shards[:1])
    with pytest.raises(ValueError, match="every point exactly once"):
        merge(shards + shards[:1])


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "gaitlab.biped.robustness", *map(str, args)],
                          check=False, capture_output=True, text=True, cwd=ROOT)


@pytest.mark.parametrize("task", ["attractor", "basin"])
def test_one_and_three_shards_byte_identical(tmp_path, task):
    cfg = biped_robustness.load_config(SMALL, SCHEMA)
    outs = {}
    for n in (1, 3):
        files = []
        for i in range(n):
            f = tmp_path / f"{task}_{i}_of_{n}.json"
            write_json(f, biped_robustness.shard(cfg, task, i, n))
            files.append(str(f))
        out = tmp_path / f"{task}_{n}.json"
        r = _cli("merge", "--out", out, *files)
        assert r.returncode == 0, r.stderr
        outs[n] = out.read_bytes()
    assert outs[1] == outs[3]


def test_hopper_basin_one_and_three_shards_byte_identical(tmp_path):
    """The hopper's four slices (the hand-checked hold gait under each gait's name and half width),
    through the hopper CLI's shard and merge, as the rules run them."""
    run = hand_checked_run()
    gaits = []
    for g in GAITS:
        gaits.append(tmp_path / f"{g}.json")
        write_json(gaits[-1], dict(run, gait=g))
    outs = {}
    for n in (1, 3):
        files = [tmp_path / f"hb_{i}_of_{n}.json" for i in range(n)]
        for i, f in enumerate(files):
            r = subprocess.run([sys.executable, "-m", "gaitlab.hopper.robustness", "shard", "--config", SMALL,
                                "--schema", SCHEMA, "--gaits", *gaits, "--shard", str(i), "--of", str(n),
                                "--out", f], check=False, capture_output=True, text=True, cwd=ROOT)
            assert r.returncode == 0, r.stderr
        out = tmp_path / f"hb_{n}.json"
        r = subprocess.run([sys.executable, "-m", "gaitlab.hopper.robustness", "merge", "--out", out, *files[::-1]],
                           check=False, capture_output=True, text=True, cwd=ROOT)
        assert r.returncode == 0, r.stderr
        outs[n] = out.read_bytes()
    assert outs[1] == outs[3]
    rows = json.loads(outs[1])
    n = biped_robustness.load_config(SMALL, SCHEMA)["hopper_basin"]["n"]
    assert [(r["gait"], r["i"], r["j"]) for r in rows] == [(g, i, j) for g in GAITS for i in range(n) for j in range(n)]


def test_cli_refuses_bad_input_before_work(tmp_path):
    r = _cli("shard", "nonsense", "--config", SMALL, "--schema", SCHEMA, "--shard", 0, "--of", 1, "--out", tmp_path / "x.json")
    assert r.returncode == 2 and "unknown sweep 'nonsense'" in r.stderr
    r = _cli("shard", "basin", "--config", SMALL, "--schema", SCHEMA, "--shard", 4, "--of", 3, "--out", tmp_path / "x.json")
    assert r.returncode == 2 and "--shard 4: must be in [0, 2]" in r.stderr
    bad = tmp_path / "bad.yaml"
    bad.write_text(SMALL.read_text().replace("shards: 3", "shards: 0"))
    r = _cli("shard", "basin", "--config", bad, "--schema", SCHEMA, "--shard", 0, "--of", 1, "--out", tmp_path / "x.json")
    assert r.returncode == 2 and "robustness.shards = 0 is outside its valid range [1, 10000]" in r.stderr
    assert not (tmp_path / "x.json").exists()

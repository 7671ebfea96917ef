"""Sharded sweeps: split a list of independent points into shards, merge the shards back.

Every point is evaluated on its own (no state carried from one point to the next),
so a point's result does not depend on which shard ran it; shards are contiguous
ranges of the point list and the merge orders rows by point index, so the merged
file is byte-identical whatever the shard count (tests/test_robust_sweep.py).
"""
from __future__ import annotations

from collections.abc import Callable, Sequence

from .io import read_json, write_json


def shard_range(n_points: int, shard: int, n_shards: int) -> range:
    """Points [start, stop) of shard ``shard`` of ``n_shards`` (sizes differ by at most one)."""
    if n_shards < 1:
        raise ValueError(f"shard count {n_shards}: must be >= 1")
    if not 0 <= shard < n_shards:
        raise ValueError(f"shard {shard}: must be in [0, {n_shards - 1}] for {n_shards} shards")
    base, extra = divmod(n_points, n_shards)
    start = shard * base + min(shard, extra)
    return range(start, start + base + (1 if shard < extra else 0))


def run_shard(points: Sequence, evaluate: Callable[[object], dict], shard: int, n_shards: int) -> dict:
    rows = [dict(index=k, **evaluate(points[k])) for k in shard_range(len(points), shard, n_shards)]
    return {"n_points": len(points), "shard": shard, "n_shards": n_shards, "rows": rows}


def merge(shards: Sequence[dict]) -> list[dict]:
    """The rows of all shards in point order; every point exactly once, else ValueError."""
    if not shards:
        raise ValueError("no shards to merge")
    n = {s["n_points"] for s in shards}
    if len(n) != 1:
        raise ValueError(f"shards of different sweeps (point counts {sorted(n)})")
    rows = sorted((r for s in shards for r in s["rows"]), key=lambda r: r["index"])
    idx = [r["index"] for r in rows]
    if idx != list(range(n.pop())):
        missing = sorted(set(range(len(idx))) - set(idx))
        raise ValueError(f"shards do not cover every point exactly once (missing {missing[:5]}, {len(idx)} rows)")
    return rows


def merge_files(paths: Sequence[str], out: str) -> list[dict]:
    rows = merge([read_json(p) for p in paths])
    write_json(out, rows)
    return rows

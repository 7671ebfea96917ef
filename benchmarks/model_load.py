"""Model load, cold against warm: what a process pays to get a model and its numerics.

    python benchmarks/model_load.py

For each model, in fresh processes: the library imports (sympy, numpy, the model
module), then ``build_model()`` plus its lambdified numerics, once with an empty
derived-model cache (cold: the sympy derivation and lambdify run) and once with
the cache it left (warm: both unpickled).  Prints the medians of 3 runs each and
the ratio; the issue's target is a warm model in <= 0.3 s.
"""
from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
import tempfile

PROBE = """
import json, time
t0 = time.perf_counter()
import gaitlab.{m}.model as M
from gaitlab.core.numeric import NumericModel
from gaitlab.core import cache
t1 = time.perf_counter()
model = M.build_model(); NumericModel(model)._fn
t2 = time.perf_counter()
print(json.dumps(dict(imports=t1 - t0, model=t2 - t1, outcome=cache.last_outcome)))
"""


def run(model: str, cache_dir: str) -> dict:
    env = dict(os.environ, GAITLAB_CACHE_DIR=cache_dir, GAITLAB_CACHE="on", PYTHONHASHSEED="0")
    out = subprocess.run([sys.executable, "-c", PROBE.format(m=model)], env=env, check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def main() -> None:
    print(f"{'model':8} {'imports s':>10} {'cold s':>8} {'warm s':>8} {'cold/warm':>10}")
    for model in ("rod", "biped", "hopper"):
        cold, warm, imports = [], [], []
        for _ in range(3):
            with tempfile.TemporaryDirectory() as d:
                c = run(model, d)
                w = run(model, d)
            assert set(c["outcome"].values()) == {"miss"} and set(w["outcome"].values()) == {"hit"}, (c, w)
            cold.append(c["model"]); warm.append(w["model"]); imports.append(w["imports"])
        mc, mw = statistics.median(cold), statistics.median(warm)
        print(f"{model:8} {statistics.median(imports):10.3f} {mc:8.3f} {mw:8.3f} {mc / mw:10.1f}")


if __name__ == "__main__":
    main()

"""The derived-model cache: hits return the same model and numerics; any change of source misses."""
import importlib
import sys
import textwrap

import numpy as np
import pytest

from gaitlab.core import cache
from gaitlab.core.numeric import NumericModel, lambdify_all

DEMO = '''
import sympy as sp
from gaitlab.core.cache import derived_once
from gaitlab.core.hybrid import Event, Flow, HybridModel, Parameter, State

G = {g}

@derived_once
def build_model():
    h, v, g = sp.symbols("h v g", real=True)
    extra = float(open({data!r}).read())  # a file outside the package: recorded, re-checked on load
    return HybridModel(name="Drop", description="a falling point", states=[State("h", h, "m", "", 1.0),
                       State("v", v, "m/s", "", 0.0)], parameters=[Parameter("g", g, "m/s**2", "", G + extra)],
                       flows={{0: Flow(rhs=sp.Matrix([v, -g]))}}, events=[Event("ground", h, {{v: -v / 2}})])
'''


@pytest.fixture
def cache_dir(tmp_path, monkeypatch):
    monkeypatch.setenv("GAITLAB_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.setenv("GAITLAB_CACHE", "on")
    return tmp_path / "cache"


@pytest.fixture
def demo(tmp_path, monkeypatch):
    pkg = tmp_path / "pkgs" / "cachedemo"
    pkg.mkdir(parents=True)
    (pkg / "__init__.py").write_text("")
    data = tmp_path / "extra.txt"
    data.write_text("0.0")
    monkeypatch.syspath_prepend(str(tmp_path / "pkgs"))

    def write(g: float):
        (pkg / "model.py").write_text(textwrap.dedent(DEMO.format(g=g, data=str(data))))
        cache._tree_digest.cache_clear()  # a new process would hash the tree afresh
        sys.modules.pop("cachedemo.model", None)
        return importlib.import_module("cachedemo.model")

    yield write, data
    sys.modules.pop("cachedemo.model", None)
    sys.modules.pop("cachedemo", None)


def test_hit_gives_the_same_model_and_numerics(cache_dir):
    from gaitlab.rod.model import build_model
    first = build_model()
    assert cache.last_outcome["gaitlab.rod.model.build_model"] == "miss"
    again = build_model()
    assert cache.last_outcome["gaitlab.rod.model.build_model"] == "hit"
    assert again == first and again.cache_key == first.cache_key is not None
    stored, fresh = NumericModel(again), lambdify_all(first)
    assert stored._fn is not None
    assert cache.last_outcome["numeric"] == "miss"
    stored = NumericModel(build_model())
    assert stored._fn is not None
    assert cache.last_outcome["numeric"] == "hit"
    rng = np.random.default_rng(7)
    p = first.parameter_vector()
    d = np.array([v.start for v in first.discretes])
    for _ in range(5):
        x = rng.normal(size=len(first.states))
        assert np.array_equal(stored.rhs(0, 0.3, x, d, p), np.asarray(fresh["rhs"][0](0.3, x, d, p), dtype=float))
        for i in range(len(first.events)):
            assert stored.indicator(i, 0.3, x, d, p) == float(fresh["indicators"][i](0.3, x, d, p))
            xs, ds = stored.reset(i, 0.3, x, d, p)
            fx, fd = fresh["resets"][i](0.3, x, d, p)
            assert np.array_equal(xs, np.asarray(fx, dtype=float)) and np.array_equal(ds, np.asarray(fd, dtype=float))


def test_change_of_source_or_of_a_read_file_misses(cache_dir, demo):
    write, data = demo
    label = "cachedemo.model.build_model"
    assert write(9.81).build_model().parameters[0].default == 9.81
    assert cache.last_outcome[label] == "miss"
    write(9.81).build_model()
    assert cache.last_outcome[label] == "hit"
    assert write(1.62).build_model().parameters[0].default == 1.62  # the source changed
    assert cache.last_outcome[label] == "miss"
    data.write_text("0.5")  # a file the build read changed: the stored entry is stale
    assert write(1.62).build_model().parameters[0].default == 2.12
    assert cache.last_outcome[label] == "miss"


def test_calls_with_arguments_and_the_off_switch_derive_afresh(cache_dir, monkeypatch):
    from gaitlab.rod import model as rod_model
    start = [0.0, 1.0, 0.1, 1.0, 0.0, 0.0]
    m = rod_model.build_model(start)
    assert m.cache_key is None and [s.start for s in m.states] == start
    monkeypatch.setenv("GAITLAB_CACHE", "off")
    rod_model.build_model()
    assert cache.last_outcome["gaitlab.rod.model.build_model"] == "off"
    assert not cache_dir.exists()


def test_default_cache_is_outside_the_repository(monkeypatch, tmp_path):
    from pathlib import Path
    monkeypatch.delenv("GAITLAB_CACHE_DIR", raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    repo = Path(__file__).resolve().parents[1]
    assert cache.cache_dir() == tmp_path / "gaitlab" / "derived"
    assert not cache.cache_dir().is_relative_to(repo)

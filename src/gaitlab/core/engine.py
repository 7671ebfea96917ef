"""Choose the simulation engine by name: ``engine(model, "python" | "c")``.

Both engines have the same ``simulate`` signature, defaults and result
(:class:`~gaitlab.core.simulate.Trajectory`): the Python reference
(:class:`~gaitlab.core.simulate.Simulator`, scipy's DOP853) and the generated C
behind the FMUs (:class:`gaitlab.fmi.capi.CModel`, compiled on first use).  One
instance per model and engine is kept: lambdifying or compiling a model is the
expensive part, not the runs.

The C engine adds batches with no Python between steps: ``simulate_batch`` (N starts
and/or N parameter vectors) and ``poincare`` (the k-th section crossing of N starts,
optionally with the variational Jacobian); :func:`gaitlab.core.section.crossings`
runs the Poincare map on either engine with one result type.
"""
from __future__ import annotations

from .hybrid import HybridModel
from .simulate import Simulator

ENGINES = ("python", "c")
#: (id(model), name) -> (model, engine); holding the model keeps its id unique.  Models are
#: built once per process (each model module caches build_model), so this stays small.
_CACHE: dict = {}


def check_engine(name: str) -> str:
    if name not in ENGINES:
        raise ValueError(f"engine = {name!r} is not one of {list(ENGINES)}")
    return name


def engine(model: HybridModel, name: str = "python"):
    """The (cached) engine ``name`` for ``model``."""
    check_engine(name)
    key = (id(model), name)
    if key not in _CACHE:
        if name == "python":
            eng = Simulator(model)
        else:
            from ..fmi.capi import CModel
            eng = CModel(model)
        _CACHE[key] = (model, eng)
    return _CACHE[key][1]

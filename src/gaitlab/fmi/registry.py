"""Which models get FMUs, and their cross-check scenarios.

Every model of :data:`gaitlab.models.REGISTRY` gets an FMU (its ``model.py``
defines ``fmu_scenario()``); ``"ball"`` is the FMU machinery's own test model
(:mod:`gaitlab.fmi.examples`), not a paper's, unless a registered model has that
name (CONTRIBUTING.md's example, and tests/test_extra_model.py's): a registered
model wins, so adding one never finds the example's code in its place.
"""
from __future__ import annotations

from importlib import import_module

from ..core.hybrid import HybridModel
from ..models import REGISTRY, spec

EXAMPLES = {"ball": "gaitlab.fmi.examples"}


def available_models() -> list[str]:
    """The registered models, in registry order (each one is exported as an FMU)."""
    return list(REGISTRY)


def _module(name: str):
    if name in EXAMPLES and name not in REGISTRY:
        return import_module(EXAMPLES[name])
    if name not in REGISTRY:
        raise KeyError(f"unknown model {name!r}; known models: {', '.join([*EXAMPLES, *REGISTRY])}")
    return spec(name).module()


def load_model(name: str) -> HybridModel:
    return _module(name).build_model()


def scenario(name: str) -> dict:
    """dict(start=..., parameters=..., stop_time=..., min_events=...) of model ``name``."""
    mod = _module(name)
    if not hasattr(mod, "fmu_scenario"):
        raise AttributeError(f"model module {mod.__name__} defines no fmu_scenario()")
    sc = dict(mod.fmu_scenario())
    missing = {"start", "parameters", "stop_time", "min_events"} - set(sc)
    if missing:
        raise ValueError(f"{mod.__name__}.fmu_scenario() lacks {sorted(missing)}")
    return sc

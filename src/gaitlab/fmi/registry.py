"""Which models get FMUs, and their cross-check scenarios.

A model name is a key of :data:`gaitlab.models.REGISTRY` (its module defines
``fmu_scenario()``), or ``"ball"``, the FMU machinery's own test model
(:mod:`gaitlab.fmi.examples`).
"""
from __future__ import annotations

from importlib import import_module, util

from ..core.hybrid import HybridModel
from ..models import REGISTRY, get_model

EXAMPLES = {"ball": "gaitlab.fmi.examples:build_model"}


def _module(name: str) -> str:
    table = {**REGISTRY, **EXAMPLES}
    if name not in table:
        raise KeyError(f"unknown model {name!r}; known models: {sorted(table)}")
    return table[name].split(":")[0]


def available_models() -> list[str]:
    """Registered models that are ready for FMUs: their module exists and
    defines ``fmu_scenario()`` (the biped and hopper arrive later)."""
    out = []
    for name, target in REGISTRY.items():
        mod = target.split(":")[0]
        try:
            if util.find_spec(mod) is None:
                continue
        except ModuleNotFoundError:
            continue
        if hasattr(import_module(mod), "fmu_scenario"):
            out.append(name)
    return out


def load_model(name: str) -> HybridModel:
    if name in EXAMPLES:
        mod, func = EXAMPLES[name].split(":")
        return getattr(import_module(mod), func)()
    return get_model(name)


def scenario(name: str) -> dict:
    """dict(start=..., parameters=..., stop_time=..., min_events=...) of model ``name``."""
    mod = import_module(_module(name))
    if not hasattr(mod, "fmu_scenario"):
        raise AttributeError(f"model module {mod.__name__} defines no fmu_scenario()")
    sc = dict(mod.fmu_scenario())
    missing = {"start", "parameters", "stop_time", "min_events"} - set(sc)
    if missing:
        raise ValueError(f"{mod.__name__}.fmu_scenario() lacks {sorted(missing)}")
    return sc

"""Registry of gaitlab's models: name -> factory of its HybridModel.

A model's factory returns the single symbolic definition from which its
simulator, notebook and FMU are all derived.
"""
from __future__ import annotations

from importlib import import_module

from .core.hybrid import HybridModel

#: model name -> "module:function" returning a HybridModel
REGISTRY = {
    "rod": "gaitlab.rod.model:build_model",
    "biped": "gaitlab.biped.model:build_model",
    "hopper": "gaitlab.hopper.model:build_model",
}


def get_model(name: str) -> HybridModel:
    """The HybridModel called ``name``; unknown names list the known ones."""
    try:
        target = REGISTRY[name]
    except KeyError:
        raise KeyError(f"unknown model {name!r}; known models: {sorted(REGISTRY)}") from None
    module, func = target.split(":")
    return getattr(import_module(module), func)()

"""A model's parameters, declared once in its package data (``<package>/parameters.yaml``).

Each entry gives name, description, unit (pint-parsable), default, valid range
with open or closed ends, and the source in the paper.  From that one list come
the model's :class:`~gaitlab.core.hybrid.Parameter` objects (hence the FMU's
ranges and the range messages), the config schema's entries for the keys that
mirror a parameter (:func:`schema_entry`) and the defaults a config may omit.

The file may also hold ``data:``, other model inputs that package code needs
without a checkout (the biped's stable-gait start and the perturbation (7.7)).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace
from functools import cache
from importlib import resources
from collections.abc import Mapping, Sequence

import sympy as sp
import yaml

from ..models import PARAMETERS_FILE as FILE
from . import units as core_units
from .hybrid import Parameter

_REQUIRED = ("name", "description", "unit", "default", "source")
_OPTIONAL = ("min", "max", "min_open", "max_open")


class DeclarationError(ValueError):
    """A parameters.yaml entry is malformed: a programming error of the model package."""


@dataclass(frozen=True)
class Declaration:
    """One declared parameter: its :class:`Parameter` (with a placeholder symbol of its name)
    and its source in the paper.  The Parameter's fields read through (``decl.unit``, ...)."""

    base: Parameter
    source: str

    def __getattr__(self, attr: str):  # only for names the dataclass lacks: name, unit, default, range_text, ...
        if attr == "base":
            raise AttributeError(attr)
        return getattr(self.base, attr)

    def parameter(self, symbol: sp.Symbol) -> Parameter:
        return replace(self.base, symbol=symbol)


def _declaration(entry: dict, where: str) -> Declaration:
    if not isinstance(entry, dict):
        raise DeclarationError(f"{where}: an entry must be a mapping, got {entry!r}")
    missing = [k for k in _REQUIRED if k not in entry]
    unknown = sorted(set(entry) - set(_REQUIRED) - set(_OPTIONAL))
    if missing or unknown:
        raise DeclarationError(f"{where} {entry.get('name', '?')}: missing {missing}, unknown {unknown}; "
                               f"fields: {list(_REQUIRED + _OPTIONAL)}")
    core_units.parse(entry["unit"])  # raises UnitError naming the unit
    num = {k: (None if entry.get(k) is None else float(entry[k])) for k in ("default", "min", "max")}
    if not all(v is None or math.isfinite(v) for v in num.values()):
        raise DeclarationError(f"{where} {entry['name']}: default and bounds must be finite numbers")
    base = Parameter(entry["name"], sp.Symbol(entry["name"]), entry["unit"], entry["description"], num["default"],
                     min=num["min"], max=num["max"], min_open=bool(entry.get("min_open", False)),
                     max_open=bool(entry.get("max_open", False)))
    decl = Declaration(base, entry["source"])
    if not decl.contains(decl.default):
        raise DeclarationError(f"{where} {decl.name}: default {decl.default!r} outside its range {decl.range_text()}")
    return decl


def read(text: str, where: str) -> tuple[tuple[Declaration, ...], dict]:
    """Declarations and ``data`` of a parameters.yaml text (``where`` names it in errors)."""
    doc = yaml.load(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader)) or {}
    unknown = sorted(set(doc) - {"parameters", "data"})
    if unknown:
        raise DeclarationError(f"{where}: unknown top-level keys {unknown}; known: ['data', 'parameters']")
    decls = tuple(_declaration(e, where) for e in doc.get("parameters", []))
    names = [d.name for d in decls]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise DeclarationError(f"{where}: parameters declared twice: {dup}")
    return decls, dict(doc.get("data") or {})


@cache
def _load(package: str) -> tuple[tuple[Declaration, ...], dict]:
    text = resources.files(package).joinpath(FILE).read_text()
    return read(text, f"{package}/{FILE}")


def declarations(package: str) -> tuple[Declaration, ...]:
    """The declared parameters of model package ``package`` (e.g. "gaitlab.rod"), in order."""
    return _load(package)[0]


def data(package: str) -> dict:
    """The ``data:`` section of the package's parameters.yaml (a copy)."""
    return yaml.safe_load(yaml.safe_dump(_load(package)[1]))


def build(package: str, symbols: Mapping[str, sp.Symbol]) -> list[Parameter]:
    """The model's Parameter list: every declaration with its sympy symbol.

    ``symbols`` must name exactly the declared parameters, so that a parameter
    can be neither declared and unused nor used and undeclared.
    """
    decls = declarations(package)
    names = [d.name for d in decls]
    if set(symbols) != set(names):
        raise DeclarationError(f"{package}: symbols for {sorted(symbols)} but parameters declared: {names}")
    return [d.parameter(symbols[d.name]) for d in decls]


def defaults(package: str) -> dict[str, float]:
    return {d.name: d.default for d in declarations(package)}


def vector(package: str, names: Sequence[str], **overrides: float) -> tuple[float, ...]:
    """Default values in the order ``names`` (e.g. the biped's (m, mH, a, b, g, psi)), with overrides.

    For numeric code whose argument order is not the model's declaration order.
    """
    values = defaults(package)
    unknown = sorted((set(names) | set(overrides)) - set(values))
    if unknown:
        raise KeyError(f"{package}: unknown parameters {unknown}; known: {list(values)}")
    values.update({k: float(v) for k, v in overrides.items()})
    by_name = {d.name: d for d in declarations(package)}
    for k, v in overrides.items():
        if not by_name[k].contains(float(v)):
            raise ValueError(f"{package}: parameter {k} = {v!r} is outside its valid range {by_name[k].range_text()}")
    return tuple(values[n] for n in names)


def bounds_schema(decl: Declaration, unit: str) -> dict:
    """JSON-schema bounds of ``decl``'s range expressed in ``unit``."""
    out = {}
    for bound, is_open, closed_kw, open_kw in ((decl.min, decl.min_open, "minimum", "exclusiveMinimum"),
                                              (decl.max, decl.max_open, "maximum", "exclusiveMaximum")):
        if bound is not None:
            out[open_kw if is_open else closed_kw] = core_units.convert(bound, decl.unit, unit)
    return out


def schema_entry(decl: Declaration, unit: str | None = None) -> dict:
    """JSON schema of a config entry ``{value, unit, source}`` mirroring ``decl``.

    ``unit`` is the key's declared unit (default: the parameter's own), e.g. a
    slope given in degrees for a parameter declared in radians.
    """
    unit = unit or decl.unit
    if not core_units.compatible(unit, decl.unit):
        raise DeclarationError(f"unit {unit!r} of a config key is not compatible with {decl.name}'s unit {decl.unit!r}")
    return {
        "type": "object",
        "description": f"{decl.description} ({unit}); valid range {decl.range_text()} {decl.unit}",
        "required": ["value"],
        "additionalProperties": False,
        "properties": {
            "value": {"type": "number", **bounds_schema(decl, unit)},
            "unit": {"type": "string"},
            "source": {"type": "string"},
        },
        "x-parameter": decl.name,
        "x-unit": unit,
    }

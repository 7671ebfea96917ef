"""FMI unit definitions derived with pint from a model's unit strings.

A model writes its units as pint reads them ("N m", "kg*m^2", "rad/s") or in
the Modelica syntax the FMI standard recommends ("N.m", "kg.m2", "m/s2").  The
modelDescription gets, for every unit, a valid name in the Modelica syntax, its
SI base-unit exponents and factor (``<BaseUnit kg="1" m="2"/>``) as pint
computes them, and for angles a ``deg`` display unit.  A unit pint cannot read
is an error naming it: no placeholder unit is ever generated.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from functools import cache

from ..core.units import UnitError, parse, registry  # the one pint registry of gaitlab

#: pint's base-unit names -> the attributes of FMI's <BaseUnit>
_FMI_BASE = {"kilogram": "kg", "meter": "m", "second": "s", "ampere": "A", "kelvin": "K", "mole": "mol",
             "candela": "cd", "radian": "rad"}


@dataclass(frozen=True)
class FmiUnit:
    name: str  # Modelica syntax: "N.m", "kg.m2", "m/s2", "1/s", "1"
    base: dict = field(default_factory=dict)  # FMI base unit exponents, e.g. {"kg": 1, "m": 2}
    factor: float = 1.0  # value in base units = factor * value in this unit
    display: tuple = ()  # (name, factor) display units: value in display = factor * value


def _pint_text(unit: str) -> str:
    """The Modelica syntax rewritten for pint: "kg.m2" -> "kg*m**2" ("N m" is left as it is)."""
    text = re.sub(r"(?<=[A-Za-z])(-?\d+)", r"**\1", unit.strip())
    return re.sub(r"(?<=\w)\.(?=[A-Za-z])", "*", text)


def _parse(unit: str):
    try:
        return parse(_pint_text(unit))
    except UnitError as exc:
        raise ValueError(f"unit {unit!r} is not a unit pint can read ({exc}); write it as pint or Modelica does, "
                         "e.g. 'N m', 'kg*m^2', 'N.m', 'kg.m2', 'm/s2'") from None


def _name(units) -> str:
    """Modelica-syntax name of a pint unit, numerator before denominator, in pint's order."""
    reg = registry()

    def part(items):
        return ".".join(reg.get_symbol(n) + ("" if abs(e) == 1 else f"{abs(e):g}") for n, e in items)

    items = list(units._units.items())
    num, den = [(n, e) for n, e in items if e > 0], [(n, e) for n, e in items if e < 0]
    if not den:
        return part(num) or "1"
    return f"{part(num) or '1'}/{part(den)}"


@cache
def fmi_unit(unit: str) -> FmiUnit:
    """The FMI definition of ``unit``; "" and "1" are dimensionless ("1")."""
    if unit.strip() in ("", "1"):
        return FmiUnit("1")
    u = _parse(unit)
    base = registry().Quantity(1.0, u).to_base_units()
    exps = {}
    for n, e in base.units._units.items():
        if n not in _FMI_BASE:
            raise ValueError(f"unit {unit!r}: pint's base unit {n!r} has no FMI BaseUnit attribute")
        exps[_FMI_BASE[n]] = int(e) if float(e).is_integer() else float(e)
    name = _name(u)
    display = ()
    if re.fullmatch(r"rad(/s\d*)?", name):  # an angle or its rate: shown in degrees
        display = (("deg" + name[3:], 180.0 / math.pi),)
    return FmiUnit(name, exps, float(base.magnitude), display)


def unit_name(unit: str) -> str:
    """The FMI name of a model's unit string; "" stays "" (no unit)."""
    return "" if not unit.strip() else fmi_unit(unit).name


def derivative_unit(unit: str) -> str:
    """Unit of d/dt of a quantity in ``unit`` ("m" -> "m/s", "m/s" -> "m/s2")."""
    if unit.strip() in ("", "1"):
        return "1/s"
    return _name(_parse(unit) / registry().second)

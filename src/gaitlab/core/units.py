"""Physical units: one pint registry for parameter declarations and configs.

Every unit in gaitlab is a pint-parsable string ("kg", "kg*m^2", "N/m",
"m/s^2", "rad", "1", ...).  The caret form of powers is used because pint reads
it and so does the FMI layer's base-unit parser.  pint is imported on first use
only: building its registry costs ~0.3 s, which a process that never converts a
unit should not pay.
"""
from __future__ import annotations

import math
import re
from functools import lru_cache, cache

#: spellings of "no unit"
DIMENSIONLESS = ("", "1")

#: FMI's base units (fmi2/fmi3 <BaseUnit>), from pint's base dimensions
_FMI_BASE = {"[mass]": "kg", "[length]": "m", "[time]": "s", "[current]": "A", "[temperature]": "K",
             "[substance]": "mol", "[luminosity]": "cd"}


class UnitError(ValueError):
    """A unit string pint cannot read, or a conversion between incompatible units."""


@lru_cache(maxsize=1)
def registry():
    import pint

    return pint.UnitRegistry()


@cache
def parse(unit: str):
    """The pint unit of ``unit``; :class:`UnitError` if pint cannot read it."""
    if unit in DIMENSIONLESS:
        return registry().dimensionless
    try:
        return registry().parse_units(unit)
    except Exception as exc:  # pint raises several types (UndefinedUnitError, syntax errors, ...)
        raise UnitError(f"unit {unit!r} is not a unit ({exc})") from None


def _spelling(unit: str) -> str:
    """A unit string with pint's equivalent spellings of a product and a power made one."""
    return re.sub(r"\s*\*\s*|\s+", "*", unit.strip()).replace("**", "^")


def compatible(a: str, b: str) -> bool:
    return parse(a).dimensionality == parse(b).dimensionality


def convert(value: float, from_unit: str, to_unit: str) -> float:
    """``value`` in ``from_unit`` expressed in ``to_unit``.

    Equal spellings return ``value`` itself (not a float round trip), so a
    config that already uses the declared unit gives exactly the same bytes.
    """
    if _spelling(from_unit) == _spelling(to_unit) or (from_unit in DIMENSIONLESS and to_unit in DIMENSIONLESS):
        return value  # also spares loading pint's registry (~0.3 s, seconds under load) for "kg m^2" vs "kg*m^2"
    if parse(from_unit) == parse(to_unit):  # two spellings of one unit ("kg m^2", "kg*m^2")
        return value
    if not compatible(from_unit, to_unit):
        raise UnitError(f"unit {from_unit!r} ({parse(from_unit).dimensionality}) cannot be converted to "
                        f"{to_unit!r} ({parse(to_unit).dimensionality})")
    out = registry().Quantity(value, parse(from_unit)).to(parse(to_unit)).magnitude
    return float(out)


def base_exponents(unit: str) -> dict[str, int]:
    """SI base-unit exponents of ``unit`` for an FMI <BaseUnit> ("kg*m^2" -> {kg: 1, m: 2}).

    Angles are dimensionless in pint; an FMI importer wants ``rad`` counted, so
    radians in the unit's own spelling are added back.
    """
    dims = parse(unit).dimensionality
    out = {}
    for dim, exp in dims.items():
        if dim not in _FMI_BASE or exp != int(exp):
            raise UnitError(f"unit {unit!r} has a dimension {dim}^{exp} with no FMI base unit")
        out[_FMI_BASE[dim]] = int(exp)
    rad = dict(parse(unit)._units).get("radian", 0)
    if rad and not math.isclose(rad, round(rad)):
        raise UnitError(f"unit {unit!r} has a non-integer power of rad")
    if rad:
        out["rad"] = int(round(rad))
    return out

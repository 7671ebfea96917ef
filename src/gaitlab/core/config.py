"""Loading and validating a model's config against its JSON schema.

The same schema is used by the Snakefile (through Snakemake's ``validate``)
and by every command-line entry point, so a bad value stops the work before
anything is computed, with a message naming the key, the value and the range.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

import jsonschema
import yaml


class ConfigError(ValueError):
    """A config value is missing, of the wrong type or out of its range."""


def _range(schema: dict) -> str | None:
    lo = ("(", schema["exclusiveMinimum"]) if "exclusiveMinimum" in schema else ("[", schema.get("minimum"))
    hi = (")", schema["exclusiveMaximum"]) if "exclusiveMaximum" in schema else ("]", schema.get("maximum"))
    if lo[1] is None and hi[1] is None:
        return None
    left = "(-inf" if lo[1] is None else f"{lo[0]}{lo[1]}"
    right = "inf)" if hi[1] is None else f"{hi[1]}{hi[0]}"
    return f"{left}, {right}"


def describe_errors(instance: Any, schema: dict, name: str) -> list[str]:
    """One line per schema violation: key path, value, and the valid range or rule."""
    validator = jsonschema.Draft202012Validator(schema)
    lines = []
    for err in sorted(validator.iter_errors(instance), key=lambda e: list(map(str, e.absolute_path))):
        key = ".".join([name, *map(str, err.absolute_path)])
        rng = _range(err.schema) if isinstance(err.schema, dict) else None
        if rng is not None and err.validator in ("minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum"):
            lines.append(f"config {key} = {err.instance!r} is outside its valid range {rng}")
        elif err.validator == "required":
            lines.append(f"config {key}: {err.message}")
        else:
            lines.append(f"config {key} = {err.instance!r}: {err.message}")
    return lines


def validate(section: dict, schema_path: str | Path, name: str) -> dict:
    """Validate ``section`` (the model's part of the config) or raise :class:`ConfigError`."""
    schema = yaml.safe_load(Path(schema_path).read_text())
    problems = describe_errors(section, schema, name)
    if problems:
        raise ConfigError("invalid configuration:\n  " + "\n  ".join(problems))
    return section


def load(config_path: str | Path, schema_path: str | Path, name: str) -> dict:
    """Read ``config_path`` (top-level key ``name``) and validate it."""
    data = yaml.safe_load(Path(config_path).read_text()) or {}
    if name not in data:
        raise ConfigError(f"config file {config_path} has no top-level key {name!r}")
    return validate(data[name], schema_path, name)


def value(entry: Any) -> float:
    """The number of a ``{value, unit, source}`` entry (or a bare number)."""
    return float(entry["value"]) if isinstance(entry, dict) else float(entry)

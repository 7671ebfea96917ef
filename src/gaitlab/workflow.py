"""Helpers of the Snakemake workflow (kept in Python so that rules files hold only rules)."""
from __future__ import annotations

import glob
import os

import yaml

from .core.config import ConfigError, validate


def load_model_configs(config: dict, snakemake_validate) -> dict:
    """Every config/<model>.yaml whose rules are included, validated against
    workflow/schemas/<model>.schema.yaml, first by gaitlab (messages that name
    the key, the value and the valid range), then by Snakemake's ``validate``.
    Runs before any rule: a value out of range stops the pipeline at once.
    """
    for path in sorted(glob.glob("config/*.yaml")):
        name = os.path.splitext(os.path.basename(path))[0]
        if not os.path.exists(f"workflow/rules/{name}.smk"):
            continue  # a model whose rules are not part of the workflow (yet)
        schema = f"workflow/schemas/{name}.schema.yaml"
        if not os.path.exists(schema):
            raise ConfigError(f"{path} has no schema {schema}")
        data = yaml.safe_load(open(path)) or {}
        if name not in data:
            raise ConfigError(f"config file {path} has no top-level key {name!r}")
        config.setdefault(name, data[name])
        try:
            validate(config[name], schema, name)
        except ConfigError as exc:
            raise ConfigError(f"{path}: {exc}") from None
        snakemake_validate(config[name], os.path.abspath(schema))
    return config


def gaitlab_sources(*packages: str) -> list[str]:
    """The .py files of gaitlab's sub-packages, so a rule reruns when its code changes."""
    files = ["src/gaitlab/__init__.py"]
    for pkg in packages:
        files += ["src/gaitlab/models.py"] if pkg == "models" else sorted(glob.glob(f"src/gaitlab/{pkg}/*.py"))
    return files


def notebook_outputs(name: str) -> list[str]:
    return [f"results/notebooks/{name}.ipynb", f"results/notebooks/{name}.html"]

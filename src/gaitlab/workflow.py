"""Helpers of the Snakemake workflow (kept in Python so that rules files hold only rules)."""
from __future__ import annotations

import glob
import os

from .core.config import ConfigError, read, validate
from .models import REGISTRY


def workflow_models() -> list[str]:
    """Registered models whose rules file exists (the Snakefile includes those)."""
    return [name for name, spec in REGISTRY.items() if spec.rules_file().exists()]


def report_papers() -> list[str]:
    """Models in the report: registered, with rules and a claims file."""
    return [name for name in workflow_models() if REGISTRY[name].claims_file().exists()]


def load_model_configs(config: dict, snakemake_validate) -> dict:
    """Every registered model's config/<model>.yaml (models whose rules are included),
    validated against workflow/schemas/<model>.schema.yaml, first by gaitlab
    (messages that name the key, the value and the valid range; units converted,
    declared defaults filled), then by Snakemake's ``validate``.  Runs before any
    rule: a bad value stops the pipeline at once.
    """
    for name in workflow_models():
        spec = REGISTRY[name]
        path, schema = spec.config_file(), spec.schema_file()
        if not schema.exists():
            raise ConfigError(f"{path} has no schema {schema}")
        overridden = name in config  # --config/--configfile gave this section: name that, not the file
        section = config[name] if overridden else read(path, name)
        try:
            config[name] = validate(section, schema, name)
        except ConfigError as exc:
            where = f"the {name!r} section given by --config/--configfile" if overridden else str(path)
            raise ConfigError(f"{where}: {exc}") from None
        snakemake_validate(config[name], os.path.abspath(schema))
    return config


def gaitlab_sources(*packages: str) -> list[str]:
    """The .py files and package data (parameters.yaml, config.schema.yaml) of gaitlab's
    sub-packages, so a rule reruns when its code or a declared parameter changes."""
    files = ["src/gaitlab/__init__.py"]
    for pkg in packages:
        if pkg == "models":
            files += ["src/gaitlab/models.py"]
        else:
            files += sorted(glob.glob(f"src/gaitlab/{pkg}/*.py") + glob.glob(f"src/gaitlab/{pkg}/*.yaml"))
    return files


def notebook_outputs(name: str) -> list[str]:
    return [f"results/notebooks/{name}.ipynb", f"results/notebooks/{name}.html"]

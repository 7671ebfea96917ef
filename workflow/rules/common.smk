# Shared helpers of the gaitlab workflow: config loading and validation, source lists.
import glob
import os

from snakemake.utils import validate

from gaitlab.core.config import ConfigError, validate as gaitlab_validate


def load_model_configs():
    """Every config/<model>.yaml, validated against workflow/schemas/<model>.schema.yaml.

    Validation happens before any rule runs: a value out of range stops the
    pipeline with the key, the value and the valid range.
    """
    for path in sorted(glob.glob("config/*.yaml")):
        name = os.path.splitext(os.path.basename(path))[0]
        if not os.path.exists(f"workflow/rules/{name}.smk"):
            continue  # a model whose rules are not part of the workflow (yet)
        schema = f"workflow/schemas/{name}.schema.yaml"
        if not os.path.exists(schema):
            raise ConfigError(f"{path} has no schema {schema}")
        configfile_data = __import__("yaml").safe_load(open(path)) or {}
        if name not in configfile_data:
            raise ConfigError(f"config file {path} has no top-level key {name!r}")
        config.setdefault(name, configfile_data[name])
        try:
            gaitlab_validate(config[name], schema, name)
        except ConfigError as exc:
            raise ConfigError(f"{path}: {exc}") from None
        validate(config[name], os.path.abspath(schema))


def gaitlab_sources(*packages):
    """The .py files of gaitlab's sub-packages (rerun a rule when its code changes)."""
    files = ["src/gaitlab/__init__.py"]
    for pkg in packages:
        files += sorted(glob.glob(f"src/gaitlab/{pkg}/*.py")) if pkg != "models" else ["src/gaitlab/models.py"]
    return files


def notebook_outputs(name):
    return [f"results/notebooks/{name}.ipynb", f"results/notebooks/{name}.html"]


load_model_configs()

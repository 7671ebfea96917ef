# Shared set-up of the gaitlab workflow: the registered models, their validated and
# merged configs, the files each job reads, and the catalogues the rules iterate over.
import ast
import glob
import os

import yaml
from snakemake.utils import update_config, validate

from gaitlab.core.config import ConfigError
from gaitlab.models import REGISTRY
from gaitlab.workflow import gaitlab_sources as _python_sources
from gaitlab.workflow import load_model_configs, notebook_outputs

MODELS = list(REGISTRY)
TARGETS = {}  # model -> every file its rules make (each model's rules file fills its entry)
NOTEBOOKS = {}  # notebook name -> the files it reads (filled by the model's rules file)


def _merge_overrides(config):
    """config/<model>.yaml with --configfile / --config overrides merged into it (a nested
    override changes only the keys it names); an override of no registered model is refused."""
    unknown = sorted(set(config) - set(MODELS))
    if unknown:
        raise ConfigError(f"--config / --configfile key(s) {', '.join(unknown)} name no model; "
                          f"the valid top-level keys are the models: {', '.join(MODELS)}")
    overridden = {}
    for m in MODELS:
        path = f"config/{m}.yaml"
        base = (yaml.safe_load(open(path)) or {}).get(m)
        if base is None:
            raise ConfigError(f"config file {path} has no top-level key {m!r}")
        if m in config:
            overridden[m] = config[m]
            update_config(base, config[m])
        config[m] = base
    return overridden


_OVERRIDDEN = _merge_overrides(config)
try:
    load_model_configs(config, validate)
except ConfigError as exc:
    if not _OVERRIDDEN:
        raise
    raise ConfigError(f"{exc}\n  (config/<model>.yaml merged with the --config / --configfile overrides of "
                      f"{', '.join(_OVERRIDDEN)})") from None


def model_config(model):
    """The validated, merged config every job of ``model`` reads (written by rule model_config)."""
    return dict(config=f"results/{model}/config.yaml", schema=f"workflow/schemas/{model}.schema.yaml")


def gaitlab_sources(*packages, drop=()):
    """The files a job that imports these gaitlab packages reads: their .py sources (less the
    basenames in ``drop``) and, for a model package, its package data and config/<model>.yaml,
    which its model declaration reads (so e.g. the FMU build reruns when the config changes)."""
    files = [f for f in _python_sources(*packages) if os.path.basename(f) not in drop]
    for pkg in packages:
        if pkg in REGISTRY:
            files += sorted(glob.glob(f"src/gaitlab/{pkg}/*.yaml")) + [f"config/{pkg}.yaml"]
    return files


def package_constant(model, module, name):
    """A literal catalogue (figure list, analysis stages ...) of src/gaitlab/<model>/<module>.py,
    read from its source, not imported: parsing the DAG must not import matplotlib or sympy."""
    path = f"src/gaitlab/{model}/{module}.py"
    for node in ast.parse(open(path).read(), path).body:
        if isinstance(node, ast.Assign) and any(getattr(t, "id", None) == name for t in node.targets):
            return ast.literal_eval(node.value)
    raise KeyError(f"{path} defines no literal {name}")


wildcard_constraints:
    model="|".join(MODELS),


rule model_config:
    # the merged config travels as params: an override that changes it reruns this rule and,
    # through its output, only the jobs of that model.  A shell job, not `run:`, which would
    # start a second Snakemake that parses the whole workflow again.
    input:
        config="config/{model}.yaml",
        schema="workflow/schemas/{model}.schema.yaml",
    output:
        "results/{model}/config.yaml",
    params:
        text=lambda w: yaml.safe_dump({w.model: config[w.model]}, sort_keys=False, width=120),
    shell:
        "printf '%s' {params.text:q} > {output}.tmp && mv {output}.tmp {output}"

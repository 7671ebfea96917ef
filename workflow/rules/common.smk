# Shared set-up of the gaitlab workflow: the registered models, their validated and
# merged configs, the files each job reads, and the catalogues the rules iterate over.
import ast
import os

import yaml
from snakemake.utils import update_config, validate

from gaitlab.core.config import ConfigError, read
from gaitlab.models import REGISTRY
from gaitlab.workflow import gaitlab_sources as _package_sources
from gaitlab.workflow import load_model_configs, notebook_outputs, report_papers, workflow_models

MODELS = workflow_models()  # the registered models (gaitlab.models.REGISTRY) with a rules file
TARGETS = {}  # model -> every file its rules make (each model's rules file fills its entry)
NOTEBOOKS = {}  # notebook name -> the files it reads (filled by the model's rules file)
REPORT_SECTIONS = {}  # model -> its own summary tables, appended to its section of the report (optional)
#: top-level config keys that are not models: options of workflow/rules/robustness.smk
WORKFLOW_OPTIONS = ("robustness_config", "robustness_schema", "robustness_out", "robustness_shards")


def _merge_overrides(config):
    """A --configfile / --config section of a model, merged into config/<model>.yaml (a nested
    override changes only the keys it names); a key that names no model or option is refused."""
    unknown = sorted(set(config) - set(MODELS) - set(WORKFLOW_OPTIONS))
    if unknown:
        raise ConfigError(f"--config / --configfile key(s) {', '.join(unknown)} name no model; the valid "
                          f"top-level keys are the models {', '.join(MODELS)} and {', '.join(WORKFLOW_OPTIONS)}")
    for m in MODELS:
        if m in config:
            base = read(f"config/{m}.yaml", m)
            update_config(base, config[m])
            config[m] = base


_merge_overrides(config)
load_model_configs(config, validate)


def model_config(model):
    """The validated, merged config every job of ``model`` reads (written by rule model_config)."""
    return dict(config=f"results/{model}/config.yaml", schema=f"workflow/schemas/{model}.schema.yaml")


def gaitlab_sources(*packages, drop=()):
    """The files a job that imports these gaitlab packages reads: their sources and package data
    (less the basenames in ``drop``) and, for a model package, config/<model>.yaml, which its
    model declaration reads (so e.g. the FMU build reruns when the config changes)."""
    if "core" in packages and "models" not in packages:
        packages = (*packages, "models")  # core.params reads the registry
    files = [f for f in _package_sources(*packages) if os.path.basename(f) not in drop]
    return files + [f"config/{pkg}.yaml" for pkg in packages if pkg in REGISTRY]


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

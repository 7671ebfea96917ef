# gaitlab: one DAG from config/ to every table, figure, notebook, FMU and the
# reproduction report of the three papers.  `snakemake -c all` builds it all.
#
# Overrides: `--configfile my.yaml` / `--config rod='{...}'` are merged into config/<model>.yaml,
# validated before any job, written to results/<model>/config.yaml (which every job of that
# model reads) and rerun exactly that model's outputs.
import os

from snakemake.utils import min_version

min_version("9.0")

# same inputs, same bytes: every job (and every notebook kernel) hashes strings alike
os.environ["PYTHONHASHSEED"] = "0"
os.environ.setdefault("MPLBACKEND", "Agg")


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"


# one rules file per registered model (gaitlab.models.REGISTRY); each fills TARGETS[<model>]
for _model in MODELS:

    include: f"workflow/rules/{_model}.smk"


include: "workflow/rules/fmu.smk"
include: "workflow/rules/robustness.smk"
include: "workflow/rules/notebooks.smk"
include: "workflow/rules/report.smk"
include: "workflow/rules/site.smk"

# GAITLAB_SHADOW=minimal runs every job in a directory that holds only its declared inputs:
# the pipeline test builds the whole DAG so, proving that no job reads an undeclared file
if os.environ.get("GAITLAB_SHADOW"):
    for _rule in workflow.rules:
        _rule.shadow_depth = os.environ["GAITLAB_SHADOW"]


rule all:
    default_target: True
    input:
        [f for m in MODELS for f in TARGETS[m]],
        FMU_TARGETS,
        ROBUSTNESS_TARGETS,
        REPORT_TARGETS,
        SITE_TARGETS,

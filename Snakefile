# gaitlab: one DAG from config/ to every table, figure, notebook, FMU and the
# reproduction report of the three papers.  `snakemake -c all` builds it all.
import os

from snakemake.utils import min_version

min_version("9.0")

# same inputs, same bytes: every job (and every notebook kernel) hashes strings alike
os.environ["PYTHONHASHSEED"] = "0"
os.environ.setdefault("MPLBACKEND", "Agg")


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"


# each model's rules define <NAME>_TARGETS; report.smk joins their claims
RULE_FILES = ["rod", "biped", "hopper", "fmu"]
TARGET_LISTS = []
for _name in RULE_FILES:
    if os.path.exists(f"workflow/rules/{_name}.smk"):
        include: f"workflow/rules/{_name}.smk"
        TARGET_LISTS.append(globals()[f"{_name.upper()}_TARGETS"])


include: "workflow/rules/report.smk"


rule all:
    default_target: True
    input:
        TARGET_LISTS,
        REPORT_TARGETS,

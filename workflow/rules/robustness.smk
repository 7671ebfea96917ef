# Robustness sweeps of the biped, the rod and the hopper (issue 12): every sweep sharded into independent jobs,
# merged by point index (byte-identical whatever the shard count), then summarised.
# Runs locally or unchanged on SLURM: snakemake --profile profiles/slurm ...
# Config file and output folder may be overridden: --config robustness_config=... robustness_out=...
import glob
import os

import yaml as _rob_yaml

from gaitlab.workflow import gaitlab_sources as _rob_sources

# (GAITLAB_ROBUSTNESS_CONFIG: the tests' whole-DAG run uses config/robustness_small.yaml)
ROB_CONFIG = config.get("robustness_config", os.environ.get("GAITLAB_ROBUSTNESS_CONFIG", "config/robustness.yaml"))
ROB_SCHEMA = config.get("robustness_schema", "workflow/schemas/robustness.schema.yaml")
ROB_OUT = config.get("robustness_out", "results/robustness")
with open(ROB_CONFIG) as _fh:
    ROB_SHARDS = int(config.get("robustness_shards", _rob_yaml.safe_load(_fh)["robustness"]["shards"]))
ROB_TASKS = ["attractor", "chart", "basin", "push", "slope_step", "rod_survival"]
ROB_CLI = "python -m gaitlab.biped.robustness"
# the sweeps walk the compiled model (gaitlab.fmi.capi builds the generated C with the shared layer)
ROB_CODE = (_rob_sources("core", "models", "biped", "rod", "fmi") + sorted(glob.glob("src/gaitlab/fmi/c/*"))
            + ["config/biped.yaml", "config/rod.yaml"])


rule robust_shard:
    input:
        config=ROB_CONFIG,
        schema=ROB_SCHEMA,
        code=ROB_CODE,
    output:
        ROB_OUT + "/shards/{task}/{i}_of_{n}.json",
    wildcard_constraints:
        task="|".join(ROB_TASKS),
        i=r"\d+",
        n=r"\d+",
    resources:
        runtime=60,
        mem_mb=1000,
    log:
        "logs/robustness/{task}_{i}_of_{n}.log",
    shell:
        ROB_CLI + " shard {wildcards.task} --config {input.config} --schema {input.schema} "
        "--shard {wildcards.i} --of {wildcards.n} --out {output} > {log} 2>&1"


rule robust_merge:
    input:
        lambda w: expand(ROB_OUT + "/shards/{task}/{i}_of_{n}.json", task=w.task, i=range(ROB_SHARDS), n=ROB_SHARDS),
    output:
        ROB_OUT + "/{task}.json",
    wildcard_constraints:
        task="|".join(ROB_TASKS),
    localrule: True
    log:
        "logs/robustness/{task}_merge.log",
    shell:
        ROB_CLI + " merge --out {output} {input} > {log} 2>&1"


rule robust_cascade:
    input:
        config=ROB_CONFIG,
        schema=ROB_SCHEMA,
        code=ROB_CODE,
    output:
        ROB_OUT + "/cascade.json",
    resources:
        runtime=60,
        mem_mb=1000,
    log:
        "logs/robustness/cascade.log",
    shell:
        ROB_CLI + " cascade --config {input.config} --schema {input.schema} --out {output} > {log} 2>&1"


# The hopper's four basins (issue 12 item 2): one sharded sweep over the slices of its four gaits,
# through the fixed points of the hopper pipeline's gait runs (workflow/rules/hopper.smk)
ROB_HOPPER_CLI = "python -m gaitlab.hopper.robustness"
ROB_HOPPER_GAITS = [f"results/hopper/{fig}_{gait}.json" for gait, fig in HOPPER_FIG.items()]
ROB_HOPPER_CODE = _rob_sources("core", "models", "biped", "hopper", "fmi") + sorted(glob.glob("src/gaitlab/fmi/c/*"))


rule robust_hopper_shard:
    input:
        config=ROB_CONFIG,
        schema=ROB_SCHEMA,
        gaits=ROB_HOPPER_GAITS,
        code=ROB_HOPPER_CODE,
    output:
        ROB_OUT + "/shards/hopper_basin/{i}_of_{n}.json",
    wildcard_constraints:
        i=r"\d+",
        n=r"\d+",
    resources:
        runtime=120,
        mem_mb=1000,
    log:
        "logs/robustness/hopper_basin_{i}_of_{n}.log",
    shell:
        ROB_HOPPER_CLI + " shard --config {input.config} --schema {input.schema} --gaits {input.gaits} "
        "--shard {wildcards.i} --of {wildcards.n} --out {output} > {log} 2>&1"


rule robust_hopper_merge:
    input:
        expand(ROB_OUT + "/shards/hopper_basin/{i}_of_{n}.json", i=range(ROB_SHARDS), n=ROB_SHARDS),
    output:
        ROB_OUT + "/hopper_basin.json",
    localrule: True
    log:
        "logs/robustness/hopper_basin_merge.log",
    shell:
        ROB_HOPPER_CLI + " merge --out {output} {input} > {log} 2>&1"


rule robust_hopper_summary:
    input:
        config=ROB_CONFIG,
        schema=ROB_SCHEMA,
        basin=ROB_OUT + "/hopper_basin.json",
        gaits=ROB_HOPPER_GAITS,
        code=ROB_HOPPER_CODE,
    output:
        ROB_OUT + "/hopper_summary.json",
    localrule: True
    log:
        "logs/robustness/hopper_summary.log",
    shell:
        ROB_HOPPER_CLI + " summary --config {input.config} --schema {input.schema} --basin {input.basin} "
        "--gaits {input.gaits} --out {output} > {log} 2>&1"


rule robust_hopper_figure:
    input:
        summary=ROB_OUT + "/hopper_summary.json",
        basin=ROB_OUT + "/hopper_basin.json",
        code=ROB_HOPPER_CODE,
    output:
        png="figures/robustness/hopper_basin.png",
        svg="figures/robustness/hopper_basin.svg",
    log:
        "logs/robustness/hopper_figure.log",
    shell:
        "python -m gaitlab.hopper.robustness_figures --summary {input.summary} --basin {input.basin} "
        "--out figures/robustness/hopper_basin > {log} 2>&1"


# the claims values of claims/robustness.yaml: the biped's and the rod's, then the hopper's entry added
rule robust_summary:
    input:
        config=ROB_CONFIG,
        schema=ROB_SCHEMA,
        sweeps=expand(ROB_OUT + "/{task}.json", task=ROB_TASKS),
        cascade=ROB_OUT + "/cascade.json",
        hopper=ROB_OUT + "/hopper_summary.json",
        code=list(dict.fromkeys(ROB_CODE + ROB_HOPPER_CODE)),
    output:
        ROB_OUT + "/summary.json",
        ROB_OUT + "/claims_values.json",
    localrule: True
    log:
        "logs/robustness/summary.log",
    shell:
        "(" + ROB_CLI + " summary --config {input.config} --schema {input.schema} --dir " + ROB_OUT + " && "
        + ROB_HOPPER_CLI + " claims --summary {input.hopper} --claims-values " + ROB_OUT + "/claims_values.json"
        ") > {log} 2>&1"


rule robust_figures:
    input:
        summary=ROB_OUT + "/summary.json",
        sweeps=expand(ROB_OUT + "/{task}.json", task=ROB_TASKS),
        cascade=ROB_OUT + "/cascade.json",
        code=ROB_CODE,
    output:
        expand("figures/robustness/{fig}.png", fig=["bifurcation", "chart", "basin", "push", "rod_survival"]),
    log:
        "logs/robustness/figures.log",
    shell:
        "python -m gaitlab.biped.robustness_figures --dir " + ROB_OUT + " --out figures/robustness > {log} 2>&1"


rule robustness_all:
    input:
        ROB_OUT + "/summary.json",
        rules.robust_figures.output,
        rules.robust_hopper_figure.output,


# the robustness notebook computes its own small examples with the compiled engine; it joins the
# one notebook rule of the main workflow
NOTEBOOKS["biped_4_robustness"] = dict(notebook="notebooks/biped_4_robustness.py", code=ROB_CODE)
ROBUSTNESS_TARGETS = [*rules.robustness_all.input, *notebook_outputs("biped_4_robustness")]

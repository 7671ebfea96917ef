# Lee & Oh, the SLIP hopper with an upper body: one rule per artefact.
HOPPER_CFG = dict(config="config/hopper.yaml", schema="workflow/schemas/hopper.schema.yaml")
HOPPER_FIG = {"hold": "fig4", "mirror": "fig5", "double": "fig6", "upright": "fig7"}


rule hopper_table2:
    input:
        **HOPPER_CFG,
        claims="claims/hopper.yaml",
        code=gaitlab_sources("core", "hopper"),
    output:
        json="results/hopper/table2.json",
        md="results/hopper/table2.md",
        csv="results/hopper/table2.csv",
    log:
        "logs/hopper/hopper_table2.log",
    benchmark:
        "results/benchmarks/hopper/hopper_table2.tsv"
    shell:
        "python -m gaitlab.hopper table2 --config {input.config} --schema {input.schema} --claims {input.claims} --out results/hopper/table2 > {log} 2>&1"


rule hopper_matrices:
    input:
        **HOPPER_CFG,
        code=gaitlab_sources("core", "hopper"),
    output:
        json="results/hopper/matrices.json",
        md="results/hopper/matrices.md",
    log:
        "logs/hopper/hopper_matrices.log",
    benchmark:
        "results/benchmarks/hopper/hopper_matrices.tsv"
    shell:
        "python -m gaitlab.hopper matrices --config {input.config} --schema {input.schema} --out results/hopper/matrices > {log} 2>&1"


rule hopper_gait:
    input:
        **HOPPER_CFG,
        table2="results/hopper/table2.json",
        code=gaitlab_sources("core", "hopper"),
    output:
        json="results/hopper/{fig}_{gait}.json",
        png="figures/hopper/{fig}_{gait}.png",
        svg="figures/hopper/{fig}_{gait}.svg",
    wildcard_constraints:
        gait="hold|mirror|double|upright",
        fig="fig4|fig5|fig6|fig7",
    log:
        "logs/hopper/hopper_gait_{fig}_{gait}.log",
    benchmark:
        "results/benchmarks/hopper/hopper_gait_{fig}_{gait}.tsv"
    shell:
        "python -m gaitlab.hopper gait --config {input.config} --schema {input.schema} --gait {wildcards.gait} --table2 {input.table2} "
        "--out results/hopper/{wildcards.fig}_{wildcards.gait} --figure figures/hopper/{wildcards.fig}_{wildcards.gait} > {log} 2>&1"


rule hopper_basin:
    input:
        **HOPPER_CFG,
        data=["results/hopper/table2.json", *[f"results/hopper/{fig}_{gait}.json" for gait, fig in HOPPER_FIG.items()]],
        code=gaitlab_sources("core", "hopper"),
    output:
        json="results/hopper/basin.json",
        png="figures/hopper/basin.png",
        svg="figures/hopper/basin.svg",
    log:
        "logs/hopper/hopper_basin.log",
    benchmark:
        "results/benchmarks/hopper/hopper_basin.tsv"
    shell:
        "python -m gaitlab.hopper basin --config {input.config} --schema {input.schema} --results results/hopper "
        "--out results/hopper/basin --figure figures/hopper/basin > {log} 2>&1"


rule hopper_claims_values:
    input:
        **HOPPER_CFG,
        claims="claims/hopper.yaml",
        data=["results/hopper/table2.json", *[f"results/hopper/{fig}_{gait}.json" for gait, fig in HOPPER_FIG.items()]],
        basin="results/hopper/basin.json",
        code=gaitlab_sources("core", "hopper"),
    output:
        json="results/hopper/claims_values.json",
        verdicts="results/hopper/verdicts.md",
    log:
        "logs/hopper/hopper_claims_values.log",
    benchmark:
        "results/benchmarks/hopper/hopper_claims_values.tsv"
    shell:
        "python -m gaitlab.hopper claims --config {input.config} --schema {input.schema} --results results/hopper --out {output.json} > {log} 2>&1"


rule hopper_notebook:
    input:
        notebook="notebooks/hopper.py",
        config="config/hopper.yaml",
        table2="results/hopper/table2.json",
        matrices="results/hopper/matrices.json",
        gaits=[f"results/hopper/{fig}_{gait}.json" for gait, fig in HOPPER_FIG.items()],
        basin="results/hopper/basin.json",
        code=gaitlab_sources("core", "hopper"),
    output:
        ipynb="results/notebooks/hopper.ipynb",
        html="results/notebooks/hopper.html",
    log:
        "logs/hopper/hopper_notebook.log",
    benchmark:
        "results/benchmarks/hopper/hopper_notebook.tsv"
    shell:
        "python -m gaitlab.core.notebook {input.notebook} {output.ipynb} {output.html} > {log} 2>&1"


HOPPER_TARGETS = [
    "results/hopper/table2.md",
    "results/hopper/table2.csv",
    "results/hopper/matrices.md",
    *[f"figures/hopper/{fig}_{gait}.{ext}" for gait, fig in HOPPER_FIG.items() for ext in ("png", "svg")],
    "results/hopper/basin.json",
    "figures/hopper/basin.png",
    "figures/hopper/basin.svg",
    "results/hopper/claims_values.json",
    "results/hopper/verdicts.md",
    *notebook_outputs("hopper"),
]


rule hopper_all:
    input:
        HOPPER_TARGETS,

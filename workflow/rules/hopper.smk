# Lee & Oh, the SLIP hopper with an upper body: one rule per artefact.
HOPPER_FIG = package_constant("hopper", "figures", "FIG_OF_GAIT")  # gait -> the paper's figure
HOPPER_GAITS = [f"results/hopper/{fig}_{gait}.json" for gait, fig in HOPPER_FIG.items()]
HOPPER_CODE = gaitlab_sources("core", "hopper")


rule hopper_table2:
    input:
        **model_config("hopper"),
        claims="claims/hopper.yaml",  # Table 2's fixed points: the targets of the inverse problem only
        code=HOPPER_CODE,
    output:
        json="results/hopper/table2.json",
        md="results/hopper/table2.md",
        csv="results/hopper/table2.csv",
    log:
        "logs/hopper/hopper_table2.log",
    benchmark:
        "results/benchmarks/hopper/hopper_table2.tsv"
    shell:
        "python -m gaitlab.hopper table2 --config {input.config} --schema {input.schema} --claims {input.claims}"
        " --json {output.json} --md {output.md} --csv {output.csv} > {log} 2>&1"


rule hopper_matrices:
    input:
        **model_config("hopper"),
        code=HOPPER_CODE,
    output:
        json="results/hopper/matrices.json",
        md="results/hopper/matrices.md",
    log:
        "logs/hopper/hopper_matrices.log",
    benchmark:
        "results/benchmarks/hopper/hopper_matrices.tsv"
    shell:
        "python -m gaitlab.hopper matrices --config {input.config} --schema {input.schema}"
        " --json {output.json} --md {output.md} > {log} 2>&1"


rule hopper_gait:
    input:
        **model_config("hopper"),
        table2="results/hopper/table2.json",
        code=HOPPER_CODE,
    output:
        json="results/hopper/{fig}_{gait}.json",
        png="figures/hopper/{fig}_{gait}.png",
        svg="figures/hopper/{fig}_{gait}.svg",
    wildcard_constraints:
        gait="|".join(HOPPER_FIG),
        fig="|".join(HOPPER_FIG.values()),
    log:
        "logs/hopper/hopper_gait_{fig}_{gait}.log",
    benchmark:
        "results/benchmarks/hopper/hopper_gait_{fig}_{gait}.tsv"
    shell:
        "python -m gaitlab.hopper gait {wildcards.gait} --config {input.config} --schema {input.schema}"
        " --table2 {input.table2} --json {output.json} --png {output.png} --svg {output.svg} > {log} 2>&1"


rule hopper_basin:
    input:
        **model_config("hopper"),
        table2="results/hopper/table2.json",
        gaits=HOPPER_GAITS,
        code=HOPPER_CODE,
    output:
        json="results/hopper/basin.json",
        png="figures/hopper/basin.png",
        svg="figures/hopper/basin.svg",
    log:
        "logs/hopper/hopper_basin.log",
    benchmark:
        "results/benchmarks/hopper/hopper_basin.tsv"
    shell:
        "python -m gaitlab.hopper basin --config {input.config} --schema {input.schema} --table2 {input.table2}"
        " --gaits {input.gaits} --json {output.json} --png {output.png} --svg {output.svg} > {log} 2>&1"


rule hopper_claims_values:
    input:
        table2="results/hopper/table2.json",
        gaits=HOPPER_GAITS,
        basin="results/hopper/basin.json",
        code=HOPPER_CODE,
    output:
        json="results/hopper/claims_values.json",
        verdicts="results/hopper/verdicts.md",
    log:
        "logs/hopper/hopper_claims_values.log",
    benchmark:
        "results/benchmarks/hopper/hopper_claims_values.tsv"
    shell:
        "python -m gaitlab.hopper claims --table2 {input.table2} --gaits {input.gaits} --basin {input.basin}"
        " --json {output.json} --verdicts {output.verdicts} > {log} 2>&1"


# the notebook derives and computes what it shows itself (it runs before, or without, the pipeline):
# it reads the model's package, config/hopper.yaml (in HOPPER_CODE) and the claims it compares with
NOTEBOOKS["hopper"] = dict(notebook="notebooks/hopper.py", claims="claims/hopper.yaml", code=HOPPER_CODE)

REPORT_SECTIONS["hopper"] = [rules.hopper_claims_values.output.verdicts]
TARGETS["hopper"] = [
    "results/hopper/config.yaml",
    *rules.hopper_table2.output,
    *rules.hopper_matrices.output,
    *HOPPER_GAITS,
    *[f"figures/hopper/{fig}_{gait}.{ext}" for gait, fig in HOPPER_FIG.items() for ext in ("png", "svg")],
    *rules.hopper_basin.output,
    *rules.hopper_claims_values.output,
    *notebook_outputs("hopper"),
]


rule hopper_all:
    input:
        TARGETS["hopper"],

# Anstensrud (2013), the compass-gait biped: one rule per analysis stage, table and figure, so a
# change reruns only what reads it (a figure's style reruns no search, a family no gait).
BIPED_STAGES = package_constant("biped", "analysis", "STAGES")  # stage -> the stages it reads
BIPED_TABLES = package_constant("biped", "analysis", "TABLES")  # table -> the stages it reads
BIPED_FIGURES = package_constant("biped", "figures", "FIGURES")  # figure -> the stages it draws
BIPED_PRINTED = package_constant("biped", "figures", "PRINTED_EIGENVALUES")  # figures overlaying claims
BIPED_CODE = gaitlab_sources("core", "biped", drop=("figures.py", "figures.yaml", "plotting.py"))
BIPED_PLOT_CODE = gaitlab_sources("core", "biped")


def biped_stages(names):
    return [f"results/biped/{s}.json" for s in names]


rule biped_stage:
    input:
        **model_config("biped"),
        data=lambda w: biped_stages(BIPED_STAGES[w.stage]),
        code=BIPED_CODE,
    output:
        json="results/biped/{stage}.json",
    wildcard_constraints:
        stage="|".join(BIPED_STAGES),
    log:
        "logs/biped/biped_{stage}.log",
    benchmark:
        "results/benchmarks/biped/biped_{stage}.tsv"
    shell:
        "python -m gaitlab.biped stage {wildcards.stage} --config {input.config} --schema {input.schema}"
        " --data {input.data} --json {output.json} > {log} 2>&1"


rule biped_analysis:
    input:
        data=biped_stages(BIPED_STAGES),
        code=BIPED_CODE,
    output:
        json="results/biped/analysis.json",
    log:
        "logs/biped/biped_analysis.log",
    benchmark:
        "results/benchmarks/biped/biped_analysis.tsv"
    shell:
        "python -m gaitlab.biped analysis --data {input.data} --json {output.json} > {log} 2>&1"


rule biped_table:
    input:
        data=lambda w: biped_stages(BIPED_TABLES[w.table]),
        code=BIPED_CODE,
    output:
        md="results/biped/{table}.md",
    wildcard_constraints:
        table="|".join(BIPED_TABLES),
    log:
        "logs/biped/biped_table_{table}.log",
    benchmark:
        "results/benchmarks/biped/biped_table_{table}.tsv"
    shell:
        "python -m gaitlab.biped table {wildcards.table} --data {input.data} --md {output.md} > {log} 2>&1"


rule biped_figure:
    input:
        **model_config("biped"),
        data=lambda w: biped_stages(BIPED_FIGURES[w.fig]),
        claims=lambda w: ["claims/biped.yaml"] if w.fig in BIPED_PRINTED else [],  # the thesis' values, overlaid
        code=BIPED_PLOT_CODE,
    output:
        png="figures/biped/{fig}.png",
        svg="figures/biped/{fig}.svg",
    params:
        claims=lambda w, input: f"--claims {input.claims}" if input.claims else "",
    wildcard_constraints:
        fig="|".join(BIPED_FIGURES),
    log:
        "logs/biped/biped_{fig}.log",
    benchmark:
        "results/benchmarks/biped/biped_{fig}.tsv"
    shell:
        "python -m gaitlab.biped figure {wildcards.fig} --config {input.config} --schema {input.schema}"
        " --data {input.data} {params.claims} --png {output.png} --svg {output.svg} > {log} 2>&1"


rule biped_animation:
    input:
        **model_config("biped"),
        data=biped_stages(package_constant("biped", "figures", "ANIMATION")["animation"]),
        code=BIPED_PLOT_CODE,
    output:
        gif="figures/biped/walker.gif",
    log:
        "logs/biped/biped_animation.log",
    benchmark:
        "results/benchmarks/biped/biped_animation.tsv"
    shell:
        "python -m gaitlab.biped animation --config {input.config} --schema {input.schema}"
        " --data {input.data} --gif {output.gif} > {log} 2>&1"


rule biped_claims_values:
    input:
        data="results/biped/analysis.json",
        claims="claims/biped.yaml",
        code=BIPED_CODE,
    output:
        json="results/biped/claims_values.json",
    log:
        "logs/biped/biped_claims_values.log",
    benchmark:
        "results/benchmarks/biped/biped_claims_values.tsv"
    shell:
        "python -m gaitlab.biped claims --data {input.data} --json {output.json} > {log} 2>&1"


for _nb in REGISTRY["biped"].notebooks:  # they read no result and no config but the model's
    NOTEBOOKS[_nb] = dict(notebook=f"notebooks/{_nb}.py", claims="claims/biped.yaml", code=BIPED_CODE)

REPORT_SECTIONS["biped"] = expand("results/biped/{t}.md", t=BIPED_TABLES)
TARGETS["biped"] = [
    "results/biped/config.yaml",
    *biped_stages(BIPED_STAGES),
    *rules.biped_analysis.output,
    *expand("results/biped/{t}.md", t=BIPED_TABLES),
    *expand("figures/biped/{fig}.{ext}", fig=BIPED_FIGURES, ext=["png", "svg"]),
    *rules.biped_animation.output,
    *rules.biped_claims_values.output,
    *[f for nb in REGISTRY["biped"].notebooks for f in notebook_outputs(nb)],
]


rule biped_all:
    input:
        TARGETS["biped"],

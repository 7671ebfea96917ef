# Anstensrud (2013), the compass-gait biped: one rule per artefact.
BIPED_CFG = dict(config="config/biped.yaml", schema="workflow/schemas/biped.schema.yaml")
BIPED_FIGS = ["fig2_1", "fig2_2", "fig4_1"] + [f"fig7_{k}" for k in range(1, 16)]
BIPED_NOTEBOOKS = ["biped_1_model", "biped_2_gaits", "biped_3_stability"]
BIPED_TABLES = ["gaits", "stability", "search_cost"]


rule biped_analysis:
    input:
        **BIPED_CFG,
        code=gaitlab_sources("core", "biped"),
    output:
        json="results/biped/analysis.json",
        tables=expand("results/biped/{t}.md", t=BIPED_TABLES),
    log:
        "logs/biped/biped_analysis.log",
    benchmark:
        "results/benchmarks/biped/biped_analysis.tsv"
    shell:
        "python -m gaitlab.biped.analysis --config {input.config} --schema {input.schema} --out results/biped > {log} 2>&1"


rule biped_figure:
    input:
        **BIPED_CFG,
        analysis="results/biped/analysis.json",
        code=gaitlab_sources("core", "biped"),
    output:
        png="figures/biped/{fig}.png",
        svg="figures/biped/{fig}.svg",
    wildcard_constraints:
        fig="fig2_1|fig2_2|fig4_1|fig7_[0-9]+",
    log:
        "logs/biped/biped_{fig}.log",
    benchmark:
        "results/benchmarks/biped/biped_{fig}.tsv"
    shell:
        "python -m gaitlab.biped.figures {wildcards.fig} --config {input.config} --schema {input.schema} "
        "--analysis {input.analysis} --out figures/biped/{wildcards.fig} > {log} 2>&1"


rule biped_animation:
    input:
        **BIPED_CFG,
        analysis="results/biped/analysis.json",
        code=gaitlab_sources("core", "biped"),
    output:
        gif="figures/biped/walker.gif",
    log:
        "logs/biped/biped_animation.log",
    benchmark:
        "results/benchmarks/biped/biped_animation.tsv"
    shell:
        "python -m gaitlab.biped.figures animation --config {input.config} --schema {input.schema} "
        "--analysis {input.analysis} --out {output.gif} > {log} 2>&1"


rule biped_claims_values:
    input:
        analysis="results/biped/analysis.json",
        claims="claims/biped.yaml",
        code=gaitlab_sources("core", "biped"),
    output:
        json="results/biped/claims_values.json",
    log:
        "logs/biped/biped_claims_values.log",
    benchmark:
        "results/benchmarks/biped/biped_claims_values.tsv"
    shell:
        "python -m gaitlab.biped.claims_values --analysis {input.analysis} --out {output.json} > {log} 2>&1"


rule biped_notebook:
    input:
        notebook="notebooks/{name}.py",
        code=gaitlab_sources("core", "biped"),
    output:
        ipynb="results/notebooks/{name}.ipynb",
        html="results/notebooks/{name}.html",
    wildcard_constraints:
        name="biped_[0-9]_[a-z]+",
    log:
        "logs/biped/{name}.log",
    benchmark:
        "results/benchmarks/biped/{name}.tsv"
    shell:
        "python -m gaitlab.core.notebook {input.notebook} {output.ipynb} {output.html} > {log} 2>&1"


BIPED_TARGETS = [
    "results/biped/analysis.json",
    *expand("results/biped/{t}.md", t=BIPED_TABLES),
    *expand("figures/biped/{fig}.{ext}", fig=BIPED_FIGS, ext=["png", "svg"]),
    "figures/biped/walker.gif",
    "results/biped/claims_values.json",
    *[f for nb in BIPED_NOTEBOOKS for f in notebook_outputs(nb)],
]


rule biped_all:
    input:
        BIPED_TARGETS,

# Miyamoto et al., the bouncing rod: one rule per artefact.
ROD_CFG = dict(config="config/rod.yaml", schema="workflow/schemas/rod.schema.yaml")
ROD_FIGS = ["fig2", "fig4", "fig6", "fig7", "fig8", "fig9"]


rule rod_fixed_point:
    input:
        **ROD_CFG,
        code=gaitlab_sources("core", "rod"),
    output:
        json="results/rod/fixed_point.json",
        md="results/rod/fixed_point.md",
    log:
        "logs/rod/rod_fixed_point.log",
    benchmark:
        "results/benchmarks/rod/rod_fixed_point.tsv"
    shell:
        "python -m gaitlab.rod fixed_point --config {input.config} --schema {input.schema} --out results/rod/fixed_point > {log} 2>&1"


rule rod_fig2:
    input:
        **ROD_CFG,
        code=gaitlab_sources("core", "rod"),
    output:
        png=report("figures/rod/fig2.png", caption="../report/rod_figure.rst", category="Rod"),
        svg="figures/rod/fig2.svg",
    log:
        "logs/rod/rod_fig2.log",
    benchmark:
        "results/benchmarks/rod/rod_fig2.tsv"
    shell:
        "python -m gaitlab.rod fig2 --config {input.config} --schema {input.schema} --out figures/rod/fig2 > {log} 2>&1"


rule rod_figure:
    input:
        **ROD_CFG,
        claims="claims/rod.yaml",
        code=gaitlab_sources("core", "rod"),
    output:
        png=report("figures/rod/{fig}.png", caption="../report/rod_figure.rst", category="Rod"),
        svg="figures/rod/{fig}.svg",
        data="results/rod/{fig}.json",
    wildcard_constraints:
        fig="fig6|fig7|fig8|fig9",
    log:
        "logs/rod/rod_{fig}.log",
    benchmark:
        "results/benchmarks/rod/rod_{fig}.tsv"
    shell:
        "python -m gaitlab.rod {wildcards.fig} --config {input.config} --schema {input.schema} --out figures/rod/{wildcards.fig} "
        "--data {output.data} --claims {input.claims} > {log} 2>&1"


rule rod_fig4:
    input:
        **ROD_CFG,
        code=gaitlab_sources("core", "rod"),
    output:
        png=report("figures/rod/fig4.png", caption="../report/rod_figure.rst", category="Rod"),
        svg="figures/rod/fig4.svg",
        data="results/rod/fig4.json",
        sensitivity="results/rod/fig4.md",
    log:
        "logs/rod/rod_fig4.log",
    benchmark:
        "results/benchmarks/rod/rod_fig4.tsv"
    shell:
        "python -m gaitlab.rod fig4 --config {input.config} --schema {input.schema} --out figures/rod/fig4 "
        "--data {output.data} > {log} 2>&1"


rule rod_claims_values:
    input:
        **ROD_CFG,
        claims="claims/rod.yaml",
        data=expand("results/rod/{name}.json", name=["fixed_point", "fig4", "fig6", "fig7", "fig8", "fig9"]),
        code=gaitlab_sources("core", "rod"),
    output:
        "results/rod/claims_values.json",
    log:
        "logs/rod/rod_claims_values.log",
    benchmark:
        "results/benchmarks/rod/rod_claims_values.tsv"
    shell:
        "python -m gaitlab.rod claims --config {input.config} --schema {input.schema} --claims {input.claims} --results results/rod "
        "--out {output} > {log} 2>&1"


rule rod_notebook:
    input:
        notebook="notebooks/rod.py",
        code=gaitlab_sources("core", "rod"),
    output:
        ipynb="results/notebooks/rod.ipynb",
        html="results/notebooks/rod.html",
    log:
        "logs/rod/rod_notebook.log",
    benchmark:
        "results/benchmarks/rod/rod_notebook.tsv"
    shell:
        "python -m gaitlab.core.notebook {input.notebook} {output.ipynb} {output.html} > {log} 2>&1"


ROD_TARGETS = [
    "results/rod/fixed_point.md",
    "results/rod/fig4.md",
    *expand("figures/rod/{fig}.{ext}", fig=ROD_FIGS, ext=["png", "svg"]),
    "results/rod/claims_values.json",
    *notebook_outputs("rod"),
]


rule rod_all:
    input:
        ROD_TARGETS,

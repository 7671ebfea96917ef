# Miyamoto et al., the bouncing rod: one rule per artefact; every figure is drawn from saved results.
ROD_FIGURES = package_constant("rod", "figures", "FIGURES")  # figure -> the results it is drawn from
ROD_CODE = gaitlab_sources("core", "rod", drop=("figures.py", "plotting.py"))  # what the analyses read
ROD_PLOT_CODE = gaitlab_sources("core", "rod")


rule rod_fixed_point:
    input:
        **model_config("rod"),
        code=ROD_CODE,
    output:
        json="results/rod/fixed_point.json",
        md="results/rod/fixed_point.md",
    log:
        "logs/rod/rod_fixed_point.log",
    benchmark:
        "results/benchmarks/rod/rod_fixed_point.tsv"
    shell:
        "python -m gaitlab.rod fixed_point --config {input.config} --schema {input.schema}"
        " --json {output.json} --md {output.md} > {log} 2>&1"


rule rod_data:
    input:
        **model_config("rod"),
        code=ROD_CODE,
    output:
        json="results/rod/{name}.json",
    wildcard_constraints:
        name="fig2|fig7|fig8|fig9",
    log:
        "logs/rod/rod_data_{name}.log",
    benchmark:
        "results/benchmarks/rod/rod_data_{name}.tsv"
    shell:
        "python -m gaitlab.rod data {wildcards.name} --config {input.config} --schema {input.schema}"
        " --json {output.json} > {log} 2>&1"


rule rod_data_fig4:
    input:
        **model_config("rod"),
        code=ROD_CODE,
    output:
        json="results/rod/fig4.json",
        md="results/rod/fig4.md",
    log:
        "logs/rod/rod_data_fig4.log",
    benchmark:
        "results/benchmarks/rod/rod_data_fig4.tsv"
    shell:
        "python -m gaitlab.rod data fig4 --config {input.config} --schema {input.schema}"
        " --json {output.json} --md {output.md} > {log} 2>&1"


rule rod_data_fig6:
    input:
        **model_config("rod"),
        code=ROD_CODE,
    output:
        json="results/rod/fig6.json",
        run="results/rod/fig6_run.json",
    log:
        "logs/rod/rod_data_fig6.log",
    benchmark:
        "results/benchmarks/rod/rod_data_fig6.tsv"
    shell:
        "python -m gaitlab.rod data fig6 --config {input.config} --schema {input.schema}"
        " --json {output.json} --run {output.run} > {log} 2>&1"


rule rod_figure:
    input:
        **model_config("rod"),
        data=lambda w: [f"results/rod/{name}.json" for name in ROD_FIGURES[w.fig]],
        claims=lambda w: ["claims/rod.yaml"] if w.fig == "fig7" else [],  # fig7 marks the paper's point
        code=ROD_PLOT_CODE,
    output:
        png="figures/rod/{fig}.png",
        svg="figures/rod/{fig}.svg",
    wildcard_constraints:
        fig="|".join(ROD_FIGURES),
    params:
        claims=lambda w, input: f"--claims {input.claims}" if input.claims else "",
    log:
        "logs/rod/rod_{fig}.log",
    benchmark:
        "results/benchmarks/rod/rod_{fig}.tsv"
    shell:
        "python -m gaitlab.rod figure {wildcards.fig} --config {input.config} --schema {input.schema}"
        " --data {input.data} {params.claims} --png {output.png} --svg {output.svg} > {log} 2>&1"


ROD_CLAIM_RESULTS = package_constant("rod", "__main__", "CLAIM_RESULTS")


rule rod_claims_values:
    input:
        **model_config("rod"),
        claims="claims/rod.yaml",
        data=expand("results/rod/{name}.json", name=ROD_CLAIM_RESULTS),
        code=ROD_CODE,
    output:
        "results/rod/claims_values.json",
    log:
        "logs/rod/rod_claims_values.log",
    benchmark:
        "results/benchmarks/rod/rod_claims_values.tsv"
    shell:
        "python -m gaitlab.rod claims --config {input.config} --schema {input.schema} --claims {input.claims}"
        " --data {input.data} --json {output} > {log} 2>&1"


for _nb in REGISTRY["rod"].notebooks:
    # the paper's defaults, from the package; its printed forms, from the claims file
    NOTEBOOKS[_nb] = dict(notebook=f"notebooks/{_nb}.py", claims="claims/rod.yaml", code=ROD_CODE)

TARGETS["rod"] = [
    "results/rod/config.yaml",
    *rules.rod_fixed_point.output,
    *expand("results/rod/{name}.json", name=["fig2", "fig7", "fig8", "fig9"]),
    *rules.rod_data_fig4.output,
    *rules.rod_data_fig6.output,
    *expand("figures/rod/{fig}.{ext}", fig=ROD_FIGURES, ext=["png", "svg"]),
    *rules.rod_claims_values.output,
    *[f for nb in REGISTRY["rod"].notebooks for f in notebook_outputs(nb)],
]


rule rod_all:
    input:
        TARGETS["rod"],

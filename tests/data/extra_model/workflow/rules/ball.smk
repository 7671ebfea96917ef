# The bouncing ball of tests/test_extra_model.py: its impact times, a figure, its claims values, its notebook.
BALL_FIGURES = package_constant("ball", "figures", "FIGURES")
BALL_CODE = gaitlab_sources("core", "ball", drop=("figures.py", "plotting.py"))


rule ball_bounces:
    input:
        **model_config("ball"),
        code=BALL_CODE,
    output:
        json="results/ball/bounces.json",
    log:
        "logs/ball/ball_bounces.log",
    shell:
        "python -m gaitlab.ball bounces --config {input.config} --schema {input.schema} --json {output.json} > {log} 2>&1"


rule ball_figure:
    input:
        **model_config("ball"),
        data=lambda w: [f"results/ball/{name}.json" for name in BALL_FIGURES[w.fig]],
        code=gaitlab_sources("core", "ball"),
    output:
        png="figures/ball/{fig}.png",
        svg="figures/ball/{fig}.svg",
    wildcard_constraints:
        fig="|".join(BALL_FIGURES),
    log:
        "logs/ball/ball_figure_{fig}.log",
    shell:
        "python -m gaitlab.ball figure {wildcards.fig} --config {input.config} --schema {input.schema}"
        " --data {input.data} --png {output.png} --svg {output.svg} > {log} 2>&1"


rule ball_claims_values:
    input:
        **model_config("ball"),
        data="results/ball/bounces.json",
        code=BALL_CODE,
    output:
        "results/ball/claims_values.json",
    log:
        "logs/ball/ball_claims_values.log",
    shell:
        "python -m gaitlab.ball claims --config {input.config} --schema {input.schema} --data {input.data}"
        " --json {output} > {log} 2>&1"


for _nb in REGISTRY["ball"].notebooks:
    NOTEBOOKS[_nb] = dict(notebook=f"notebooks/{_nb}.py", config=model_config("ball")["config"],
                          schema=model_config("ball")["schema"], code=BALL_CODE)

TARGETS["ball"] = [
    "results/ball/config.yaml",
    *rules.ball_bounces.output,
    *expand("figures/ball/{fig}.{ext}", fig=BALL_FIGURES, ext=["png", "svg"]),
    *rules.ball_claims_values.output,
    *[f for nb in REGISTRY["ball"].notebooks for f in notebook_outputs(nb)],
]

# The reproduction report: joins each paper's claims with the values its pipeline computed.
# a model's own summary tables, appended to its section of the report
REPORT_SECTIONS = {
    "biped": expand("results/biped/{t}.md", t=BIPED_TABLES),
    "hopper": [rules.hopper_claims_values.output.verdicts],
}
REPORT_PAPERS = report_papers()  # the models with a claims file
REPORT_EXTRA = [(m, f) for m in REPORT_PAPERS for f in REPORT_SECTIONS.get(m, [])]


rule report:
    input:
        claims=expand("claims/{m}.yaml", m=REPORT_PAPERS),
        values=expand("results/{m}/claims_values.json", m=REPORT_PAPERS),
        configs=[model_config(m)["config"] for m in REPORT_PAPERS],  # the choices, as the run used them
        sections=[f for _, f in REPORT_EXTRA],
        code=gaitlab_sources("core"),
    output:
        md="results/report/report.md",
        html="results/report/report.html",
    log:
        "logs/report/report.log",
    benchmark:
        "results/benchmarks/report/report.tsv"
    params:
        papers=lambda w, input: " ".join(
            f"--paper {m} {c} {v} {g}" for m, c, v, g in zip(REPORT_PAPERS, input.claims, input["values"], input.configs)
        )
        + "".join(f" --section {m} {f}" for m, f in REPORT_EXTRA),
    shell:
        "python -m gaitlab.core.report {params.papers} --md {output.md} --html {output.html} > {log} 2>&1"


REPORT_TARGETS = list(rules.report.output)

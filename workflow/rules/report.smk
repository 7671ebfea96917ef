# The reproduction report: joins each paper's claims with the values its pipeline computed.
REPORT_PAPERS = [m for m in ("rod", "biped", "hopper")
                 if os.path.exists(f"claims/{m}.yaml") and os.path.exists(f"workflow/rules/{m}.smk")]
# a model's own summary tables, appended to its section of the report
REPORT_SECTIONS = {
    "biped": ["results/biped/gaits.md", "results/biped/stability.md", "results/biped/search_cost.md"],
    "hopper": ["results/hopper/verdicts.md"],
}
REPORT_EXTRA = [(m, f) for m in REPORT_PAPERS for f in REPORT_SECTIONS.get(m, [])]


rule report:
    input:
        claims=expand("claims/{m}.yaml", m=REPORT_PAPERS),
        values=expand("results/{m}/claims_values.json", m=REPORT_PAPERS),
        configs=expand("config/{m}.yaml", m=REPORT_PAPERS),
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
        papers=" ".join(f"--paper {m} claims/{m}.yaml results/{m}/claims_values.json config/{m}.yaml"
                        for m in REPORT_PAPERS)
        + "".join(f" --section {m} {f}" for m, f in REPORT_EXTRA),
    shell:
        "python -m gaitlab.core.report {params.papers} --md {output.md} --html {output.html} > {log} 2>&1"


REPORT_TARGETS = ["results/report/report.md", "results/report/report.html"]

# The reproduction report: joins each paper's claims with the values its pipeline computed.
REPORT_PAPERS = [m for m in ("rod", "biped", "hopper")
                 if os.path.exists(f"claims/{m}.yaml") and os.path.exists(f"workflow/rules/{m}.smk")]


rule report:
    input:
        claims=expand("claims/{m}.yaml", m=REPORT_PAPERS),
        values=expand("results/{m}/claims_values.json", m=REPORT_PAPERS),
        configs=expand("config/{m}.yaml", m=REPORT_PAPERS),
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
                        for m in REPORT_PAPERS),
    shell:
        "python -m gaitlab.core.report {params.papers} --md {output.md} --html {output.html} > {log} 2>&1"


REPORT_TARGETS = ["results/report/report.md", "results/report/report.html"]

# The reproduction report: joins each paper's claims with the values its pipeline computed.
# (name, claims, computed values, config with the choices): each model with a claims file, and the
# robustness sweeps beyond the papers (workflow/rules/robustness.smk)
REPORT_PAPERS = [(m, f"claims/{m}.yaml", f"results/{m}/claims_values.json", model_config(m)["config"])
                 for m in report_papers()]
REPORT_PAPERS.append(("robustness", "claims/robustness.yaml", ROB_OUT + "/claims_values.json", ROB_CONFIG))
REPORT_EXTRA = [(m, f) for m, *_ in REPORT_PAPERS for f in REPORT_SECTIONS.get(m, [])]


rule report:
    input:
        claims=[c for _, c, _, _ in REPORT_PAPERS],
        values=[v for _, _, v, _ in REPORT_PAPERS],
        configs=[g for *_, g in REPORT_PAPERS],  # the choices, as the run used them
        sections=[f for _, f in REPORT_EXTRA],
        fmu=FMU_REPORT_INPUTS,  # which importers ran the FMUs, and their verdicts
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
            f"--paper {m} {c} {v} {g}"
            for (m, *_), c, v, g in zip(REPORT_PAPERS, input.claims, input["values"], input.configs)
        )
        + "".join(f" --section {m} {f}" for m, f in REPORT_EXTRA)
        + " --fmu " + " ".join(input.fmu),
    shell:
        "python -m gaitlab.core.report {params.papers} --md {output.md} --html {output.html} > {log} 2>&1"


REPORT_TARGETS = list(rules.report.output)

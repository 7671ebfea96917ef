# FMUs of every registered model that is ready (its module defines fmu_scenario()):
# FMI 2.0 and 3.0 builds, the fmpy, libcosim and (optional) fmi-sim cross-checks against
# the Python reference, both validators, the sanitizer run, the fmi-cross-check artefacts.
import glob

from gaitlab.fmi.targets import CROSSCHECK_TAGS, XCHECK_ROOT as FMU_XCHECK, artefact_paths, fmu_pair, models

FMU_NAME_OF = models()  # FMU identifier -> model name
FMU_IDENT = {m: i for i, m in FMU_NAME_OF.items()}
FMU_MODELS = list(FMU_IDENT)
FMU_CODE = gaitlab_sources("core", "fmi", "models") + sorted(glob.glob("src/gaitlab/fmi/c/*"))
FMU_CHECKS = CROSSCHECK_TAGS  # file tag -> importer
FMISIM_STATUS = "results/fmu/fmi-sim.json"
# the cross-check results the report's FMU section is written from
FMU_REPORT_INPUTS = [f"results/fmu/{m}_{tag}.json" for m in FMU_MODELS for tag in FMU_CHECKS]


wildcard_constraints:
    Model="[A-Z][A-Za-z0-9_]*",


rule fmu_build_fmi2:
    input:
        code=FMU_CODE,
        model_code=lambda w: gaitlab_sources(FMU_NAME_OF[w.Model]),
    output:
        "fmu/{Model}.fmu",
    params:
        name=lambda w: FMU_NAME_OF[w.Model],
    log:
        "logs/fmu/fmu_build_fmi2_{Model}.log",
    benchmark:
        "results/benchmarks/fmu/fmu_build_fmi2_{Model}.tsv"
    shell:
        "python -m gaitlab.fmi build {params.name} --fmi-version 2 --out {output} > {log} 2>&1"


rule fmu_build_fmi3:
    input:
        code=FMU_CODE,
        model_code=lambda w: gaitlab_sources(FMU_NAME_OF[w.Model]),
    output:
        "fmu/fmi3/{Model}.fmu",
    params:
        name=lambda w: FMU_NAME_OF[w.Model],
    log:
        "logs/fmu/fmu_build_fmi3_{Model}.log",
    benchmark:
        "results/benchmarks/fmu/fmu_build_fmi3_{Model}.tsv"
    shell:
        "python -m gaitlab.fmi build {params.name} --fmi-version 3 --out {output} > {log} 2>&1"


# One cross-check job per (model, importer): fmpy and libcosim come from the lock and always
# run; fmi-sim is optional (cargo + libclang) and waits for its own installer job, whose
# status says whether it is available (if not, its report says why and how to enable it).
rule fmu_crosscheck:
    input:
        unpack(lambda w: fmu_pair(FMU_IDENT[w.model])),
        code=FMU_CODE,
        model_code=lambda w: gaitlab_sources(w.model),
        status=lambda w: [FMISIM_STATUS] if w.tag == "fmisim" else [],
    output:
        json="results/fmu/{model}_{tag}.json",
        md="results/fmu/{model}_{tag}.md",
    wildcard_constraints:
        tag="|".join(FMU_CHECKS),
    params:
        importer=lambda w: FMU_CHECKS[w.tag],
        status=lambda w: f"--status {FMISIM_STATUS}" if w.tag == "fmisim" else "",
    log:
        "logs/fmu/fmu_crosscheck_{model}_{tag}.log",
    benchmark:
        "results/benchmarks/fmu/fmu_crosscheck_{model}_{tag}.tsv"
    shell:
        "python -m gaitlab.fmi crosscheck {wildcards.model} --importer {params.importer} {params.status}"
        " --fmu2 {input.fmu2} --fmu3 {input.fmu3} --json {output.json} --md {output.md} > {log} 2>&1"


rule fmu_validate:
    input:
        unpack(lambda w: fmu_pair(FMU_IDENT[w.model])),
        code=FMU_CODE,
    output:
        "results/fmu/{model}_validation.json",
    log:
        "logs/fmu/fmu_validate_{model}.log",
    benchmark:
        "results/benchmarks/fmu/fmu_validate_{model}.tsv"
    shell:
        "python -m gaitlab.fmi validate {input.fmu2} {input.fmu3} --json {output} > {log} 2>&1"


# fmi-sim's own job: builds it once (cargo) into ~/.cache/gaitlab, never in front of the
# DAG: it starts first (priority) on one core and everything that
# does not need it runs beside it.  It always succeeds (unless GAITLAB_REQUIRE_ALL_IMPORTERS=1)
# and records whether fmi-sim is available; the binary itself is outside the clone, so
# Snakemake never deletes it.
rule fmu_install_fmisim:
    input:
        "scripts/install_fmi_sim.sh",
    output:
        FMISIM_STATUS,
    # one core (cargo is told so), the rest of the DAG keeps the others; on a big machine
    # `--set-threads fmu_install_fmisim=8` builds it faster
    threads: 1
    priority: 100
    log:
        main="logs/fmu/fmu_install_fmisim.log",
        build="logs/fmu/fmu_install_fmisim.build.log",
    benchmark:
        "results/benchmarks/fmu/fmu_install_fmisim.tsv"
    shell:
        "CARGO_BUILD_JOBS={threads} python -m gaitlab.fmi fmisim-status --json {output}"
        " --log {log.build} > {log.main} 2>&1"


rule fmu_sanitizer:
    input:
        fmisim_status=FMISIM_STATUS,  # it also runs the sanitized FMUs in fmi-sim when that is available
        code=FMU_CODE,
        model_code=lambda w: gaitlab_sources(w.model),
    output:
        "results/fmu/{model}_sanitizer.json",
    log:
        "logs/fmu/fmu_sanitizer_{model}.log",
    benchmark:
        "results/benchmarks/fmu/fmu_sanitizer_{model}.tsv"
    shell:
        "python -m gaitlab.fmi sanitize {wildcards.model} --json {output} --build-dir build/fmi/asan > {log} 2>&1"


rule fmu_artefacts:
    input:
        unpack(lambda w: fmu_pair(w.Model)),
        code=FMU_CODE,
        model_code=lambda w: gaitlab_sources(FMU_NAME_OF[w.Model]),
    output:
        artefact_paths("{Model}"),
    params:
        name=lambda w: FMU_NAME_OF[w.Model],
        root=lambda w: FMU_XCHECK,
    log:
        "logs/fmu/fmu_artefacts_{Model}.log",
    benchmark:
        "results/benchmarks/fmu/fmu_artefacts_{Model}.tsv"
    shell:
        "python -m gaitlab.fmi artefacts {params.name} --fmu2 {input.fmu2} --fmu3 {input.fmu3}"
        " --root {params.root} > {log} 2>&1"


rule fmu_readme:
    input:
        code=FMU_CODE,
        model_code=[gaitlab_sources(m) for m in FMU_MODELS],
    output:
        "results/fmu/README.md",
    params:
        models=" ".join(FMU_MODELS),
    log:
        "logs/fmu/fmu_readme.log",
    benchmark:
        "results/benchmarks/fmu/fmu_readme.tsv"
    shell:
        "python -m gaitlab.fmi readme {params.models} --out {output} > {log} 2>&1"


FMU_TARGETS = [
    *[f"fmu/{FMU_IDENT[m]}.fmu" for m in FMU_MODELS],
    *[f"fmu/fmi3/{FMU_IDENT[m]}.fmu" for m in FMU_MODELS],
    *[f"results/fmu/{m}_{tag}.{ext}" for m in FMU_MODELS for tag in FMU_CHECKS for ext in ("json", "md")],
    *[f"results/fmu/{m}_{kind}.json" for m in FMU_MODELS for kind in ("validation", "sanitizer")],
    *[f for m in FMU_MODELS for f in artefact_paths(FMU_IDENT[m])],
    "results/fmu/README.md",
]


rule fmu_all:
    input:
        FMU_TARGETS,


# The hopper's four gaits as FMU start values beside its FMUs: fmu/hopper_<gait>.ssv (SSP 1.0 parameter
# values), every parameter and the state just after a lift-off from the gait's fixed point, from the
# gait's saved run (gaitlab.hopper.startvalues); the site's FMU page lists them.
HOPPER_SSV = [f"fmu/hopper_{gait}.ssv" for gait in HOPPER_FIG] if "hopper" in MODELS else []


rule fmu_hopper_startvalues:
    input:
        run=lambda w: f"results/hopper/{HOPPER_FIG[w.gait]}_{w.gait}.json",
        code=gaitlab_sources("core", "fmi", "hopper"),
    output:
        "fmu/hopper_{gait}.ssv",
    wildcard_constraints:
        gait="|".join(HOPPER_FIG) if "hopper" in MODELS else "$^",
    log:
        "logs/fmu/fmu_hopper_startvalues_{gait}.log",
    benchmark:
        "results/benchmarks/fmu/fmu_hopper_startvalues_{gait}.tsv"
    shell:
        "python -m gaitlab.hopper startvalues {wildcards.gait} --run {input.run} --ssv {output} > {log} 2>&1"


FMU_TARGETS += HOPPER_SSV

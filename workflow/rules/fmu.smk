# FMUs of every registered model that is ready (its module defines fmu_scenario()):
# FMI 2.0 and 3.0 builds, the fmpy and fmi-sim cross-checks against the Python
# reference, both validators, the sanitizer run, the fmi-cross-check artefacts.
import glob

from gaitlab.fmi.workflow import XCHECK_ROOT as FMU_XCHECK, artefact_paths, fmu_pair, models

FMU_NAME_OF = models()  # FMU identifier -> model name
FMU_IDENT = {m: i for i, m in FMU_NAME_OF.items()}
FMU_MODELS = list(FMU_IDENT)
FMU_CODE = gaitlab_sources("core", "fmi", "models") + sorted(glob.glob("src/gaitlab/fmi/c/*"))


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


rule fmu_crosscheck:
    input:
        unpack(lambda w: fmu_pair(FMU_IDENT[w.model])),
        code=FMU_CODE,
        model_code=lambda w: gaitlab_sources(w.model),
    output:
        json="results/fmu/{model}_crosscheck.json",
        md="results/fmu/{model}_crosscheck.md",
    log:
        "logs/fmu/fmu_crosscheck_{model}.log",
    benchmark:
        "results/benchmarks/fmu/fmu_crosscheck_{model}.tsv"
    shell:
        "python -m gaitlab.fmi crosscheck {wildcards.model} --fmu2 {input.fmu2} --fmu3 {input.fmu3}"
        " --json {output.json} --md {output.md} > {log} 2>&1"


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


rule fmu_install_fmisim:
    input:
        "scripts/install_fmi_sim.sh",
    output:
        # a stamp with the installed version: snakemake must never delete the binary itself
        "results/fmu/fmi-sim.version",
    log:
        "logs/fmu/fmu_install_fmisim.log",
    benchmark:
        "results/benchmarks/fmu/fmu_install_fmisim.tsv"
    shell:
        "scripts/install_fmi_sim.sh > {log} 2>&1 && tail -1 {log} > {output}"


rule fmu_fmisim:
    input:
        unpack(lambda w: fmu_pair(FMU_IDENT[w.model])),
        fmisim_version="results/fmu/fmi-sim.version",
        code=FMU_CODE,
        model_code=lambda w: gaitlab_sources(w.model),
    output:
        json="results/fmu/{model}_fmisim.json",
        md="results/fmu/{model}_fmisim.md",
    log:
        "logs/fmu/fmu_fmisim_{model}.log",
    benchmark:
        "results/benchmarks/fmu/fmu_fmisim_{model}.tsv"
    shell:
        "python -m gaitlab.fmi crosscheck {wildcards.model} --importer fmi-sim"
        " --fmu2 {input.fmu2} --fmu3 {input.fmu3} --json {output.json} --md {output.md} > {log} 2>&1"


rule fmu_sanitizer:
    input:
        fmisim_version="results/fmu/fmi-sim.version",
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
    *[f"results/fmu/{m}_{kind}.{ext}" for m in FMU_MODELS
      for kind, ext in (("crosscheck", "json"), ("crosscheck", "md"), ("validation", "json"),
                        ("fmisim", "json"), ("fmisim", "md"), ("sanitizer", "json"))],
    *[f for m in FMU_MODELS for f in artefact_paths(FMU_IDENT[m])],
    "results/fmu/README.md",
]


rule fmu_all:
    input:
        FMU_TARGETS,

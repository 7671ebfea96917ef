"""The FMU file and cross-check artefact paths the rules of workflow/rules/fmu.smk build (kept out of the Snakefile, as snakemake's linter asks)."""
from __future__ import annotations

from .artefacts import gaitlab_version
from .registry import available_models

XCHECK_ROOT = "results/fmu/fmi-cross-check"
#: results/fmu/<model>_<tag>.json|md -> the importer that produced it (a tag is a file-name part)
CROSSCHECK_TAGS = {"fmpy": "fmpy", "libcosim": "libcosim", "fmisim": "fmi-sim"}


def identifier(name: str) -> str:
    """The FMU identifier of a model name without building the model ("rod" -> "Rod")."""
    return name[:1].upper() + name[1:]


def models() -> dict[str, str]:
    """FMU identifier -> model name, for the models that are ready for FMUs."""
    return {identifier(m): m for m in available_models()}


def fmu_pair(ident: str) -> dict[str, str]:
    return {"fmu2": f"fmu/{ident}.fmu", "fmu3": f"fmu/fmi3/{ident}.fmu"}


def artefact_paths(ident: str) -> list[str]:
    """The fmi-cross-check files of one FMU (``ident`` may be a wildcard pattern)."""
    return [f"{XCHECK_ROOT}/fmus/{v}/{i}/linux64/gaitlab/{gaitlab_version()}/{ident}/{name}"
            for v in ("2.0", "3.0") for i in ("me", "cs")
            for name in (f"{ident}.fmu", f"{ident}_ref.csv", f"{ident}_ref.opt", "README.md")]

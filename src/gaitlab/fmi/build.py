"""Build binary FMUs (FMI 2.0 and 3.0, ME + CS, sources included) and the C API library.

Every FMU is the generated model C (:mod:`gaitlab.fmi.codegen`) plus the
shared C layer in ``gaitlab/fmi/c`` compiled by the system C compiler (``cc``,
or ``$CC``) against the FMI headers that fmpy ships.
"""
from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import tempfile
import zipfile
from pathlib import Path

import fmpy

from ..core.hybrid import HybridModel
from .codegen import generate_header, generate_jacobian_source, generate_source
from .modeldescription import SOURCES, build_description_xml, fmi2_xml, fmi3_xml, model_identifier

C_DIR = Path(__file__).parent / "c"
FMI_HEADERS = Path(fmpy.__file__).parent / "c-code"
SHARED = ("gl_model_api.h", "gl_math.h", "gl_solver.h", "gl_solver.c", "gl_instance.h", "gl_instance.c", "gl_simulate.h",
          "gl_simulate.c")
WRAPPER = {2: "fmi2.c", 3: "fmi3.c"}
PLATFORM = {2: "linux64", 3: "x86_64-linux"}
#: hidden visibility: a binary exports only what is marked for export (the FMI
#: API by the FMI headers, gl_simulate by gl_simulate.h), so that FMUs loaded
#: into one process with RTLD_GLOBAL never bind to each other's internals
CFLAGS = ["-std=c99", "-O2", "-fPIC", "-Wall", "-Wextra", "-Werror", "-fvisibility=hidden"]
SANITIZE = ["-fsanitize=address,undefined", "-fno-sanitize-recover=undefined", "-fno-omit-frame-pointer", "-g", "-O1"]


def write_sources(model: HybridModel, fmi_version: int, dest: Path) -> list[Path]:
    """Write the generated and the shared C sources of one FMU into ``dest``."""
    dest.mkdir(parents=True, exist_ok=True)
    (dest / "gl_model.h").write_text(generate_header(model))
    (dest / "gl_model.c").write_text(generate_source(model))
    for name in (*SHARED, WRAPPER[fmi_version]):
        shutil.copyfile(C_DIR / name, dest / name)
    if fmi_version == 3:
        (dest / "buildDescription.xml").write_text(build_description_xml(model))
    return [dest / f for f in (*SOURCES, WRAPPER[fmi_version])]


def compile_shared(sources: list[Path], include: list[Path], out: Path, sanitize: bool = False) -> None:
    cc = os.environ.get("CC", "cc")
    flags = CFLAGS + (SANITIZE if sanitize else [])
    cmd = [cc, *flags, "-shared", *[f"-I{p}" for p in include], *map(str, sources), "-o", str(out), "-lm"]
    res = subprocess.run(cmd, capture_output=True, text=True)
    if res.returncode != 0:
        raise RuntimeError(f"C compilation failed ({' '.join(cmd)}):\n{res.stderr}")


def build_fmu(model: HybridModel, fmi_version: int, out: Path, sanitize: bool = False,
              stop_time: float | None = None) -> Path:
    """Build ``out`` (a .fmu) for ``model`` in FMI ``fmi_version`` (2 or 3)."""
    if fmi_version not in (2, 3):
        raise ValueError(f"fmi_version = {fmi_version!r}; valid: 2 or 3")
    ident = model_identifier(model)
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        sources = write_sources(model, fmi_version, root / "sources")
        xml = fmi2_xml(model, stop_time) if fmi_version == 2 else fmi3_xml(model, stop_time)
        (root / "modelDescription.xml").write_text(xml)
        binary = root / "binaries" / PLATFORM[fmi_version] / f"{ident}.so"
        binary.parent.mkdir(parents=True)
        compile_shared(sources, [root / "sources", FMI_HEADERS], binary, sanitize)
        tmp_out = out.with_name(f".{out.name}.{os.getpid()}.tmp")  # atomic: parallel test workers
        with zipfile.ZipFile(tmp_out, "w", zipfile.ZIP_DEFLATED) as zf:
            for path in sorted(root.rglob("*")):
                if path.is_file():
                    info = zipfile.ZipInfo(str(path.relative_to(root)), date_time=(1980, 1, 1, 0, 0, 0))
                    info.compress_type = zipfile.ZIP_DEFLATED
                    info.external_attr = 0o644 << 16
                    zf.writestr(info, path.read_bytes())
        tmp_out.replace(out)
    return out


#: the C API library's sources beyond the FMUs' shared layer (SHARED): the batches and the
#: variational equations, which the FMUs do not need
CAPI_SOURCES = ("gl_jacobian.h", "gl_batch.c")


def build_library(model: HybridModel, out: Path, sanitize: bool = False) -> Path:
    """The C API of ``model`` (gl_simulate, the batches, the variational equations) as a shared library."""
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        src = Path(tmp)
        (src / "gl_model.h").write_text(generate_header(model))
        (src / "gl_model.c").write_text(generate_source(model))
        (src / "gl_jacobian.c").write_text(generate_jacobian_source(model))
        for name in (*SHARED, *CAPI_SOURCES):
            shutil.copyfile(C_DIR / name, src / name)
        tmp_out = out.with_name(f".{out.name}.{os.getpid()}.tmp")  # atomic: parallel builders
        compile_shared([src / n for n in ("gl_model.c", "gl_solver.c", "gl_simulate.c", "gl_batch.c", "gl_jacobian.c")],
                       [src], tmp_out, sanitize)
        tmp_out.replace(out)
    return out


def cached_fmu(model: HybridModel, fmi_version: int, root: Path = Path("build/fmi/cache"),
               sanitize: bool = False) -> Path:
    """The FMU of ``model``, built once per content of its sources (tests, benchmarks)."""
    h = hashlib.sha1((generate_header(model) + generate_source(model)
                      + (fmi2_xml(model) if fmi_version == 2 else fmi3_xml(model))).encode())
    for name in (*SHARED, WRAPPER[fmi_version]):
        h.update((C_DIR / name).read_bytes())
    out = Path(root) / f"{model_identifier(model)}_fmi{fmi_version}_{h.hexdigest()[:12]}{'_asan' if sanitize else ''}.fmu"
    if not out.exists():
        build_fmu(model, fmi_version, out, sanitize=sanitize)
    return out

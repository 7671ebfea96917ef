"""CLI of the FMU machinery.

    python -m gaitlab.fmi build <model> --fmi-version 2|3 --out fmu/<Model>.fmu [--sanitize]
    python -m gaitlab.fmi library <model> --out build/fmi/libgl_<model>.so
    python -m gaitlab.fmi crosscheck <model> [--importer fmpy|libcosim|fmi-sim] --fmu2 ... --fmu3 ... --json ... --md ...
    python -m gaitlab.fmi fmisim-status --json results/fmu/fmi-sim.json   (install fmi-sim if it can be; say if not)
    python -m gaitlab.fmi models
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .build import build_fmu, build_library
from .registry import available_models, load_model


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if argv and argv[0] == "crosscheck":
        from .crosscheck import main as crosscheck_main
        return crosscheck_main(argv[1:])
    if argv and argv[0] == "fmisim-status":
        from .fmisim import status_main
        return status_main(argv[1:])
    if argv and argv[0] in ("validate", "artefacts", "readme", "sanitize"):
        from importlib import import_module
        return import_module(f".{argv[0]}", __package__).main(argv[1:])
    ap = argparse.ArgumentParser(prog="python -m gaitlab.fmi", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    b = sub.add_parser("build", help="build an FMU")
    b.add_argument("model")
    b.add_argument("--fmi-version", type=int, choices=(2, 3), default=2)
    b.add_argument("--out", type=Path, required=True)
    b.add_argument("--sanitize", action="store_true", help="AddressSanitizer + UBSan build")
    lib = sub.add_parser("library", help="build the gl_simulate C API as a shared library")
    lib.add_argument("model")
    lib.add_argument("--out", type=Path, required=True)
    lib.add_argument("--sanitize", action="store_true")
    sub.add_parser("models", help="list the models that have FMUs")
    args = ap.parse_args(argv)
    if args.cmd == "models":
        print("\n".join(available_models()))
        return 0
    model = load_model(args.model)
    if args.cmd == "build":
        print(build_fmu(model, args.fmi_version, args.out, sanitize=args.sanitize))
    else:
        print(build_library(model, args.out, sanitize=args.sanitize))
    return 0


if __name__ == "__main__":
    sys.exit(main())

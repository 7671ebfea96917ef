"""Validate FMUs with two independent checkers: fmpy and fmu-manipulation-toolbox.

    python -m gaitlab.fmi validate FMU... --json results/fmu/<model>_validation.json

``fmpy.validation.validate_fmu`` checks the XML against the schema and the
FMI rules; ``fmutool -input FMU -check`` runs the toolbox's conformity and
semantic checks.  A problem is any fmpy message, or any fmutool line at level
WARNING or ERROR, or a missing "compliant" / "No semantic error" verdict.
"""
from __future__ import annotations

import argparse
import json
import re
import shutil
import subprocess
import sys
from pathlib import Path


def fmutool_exe() -> str:
    exe = Path(sys.executable).parent / "fmutool"
    return str(exe) if exe.exists() else (shutil.which("fmutool") or "fmutool")


def fmpy_problems(fmu: Path) -> list[str]:
    from fmpy.validation import validate_fmu
    return [str(p) for p in validate_fmu(str(fmu))]


def fmutool_problems(fmu: Path) -> list[str]:
    res = subprocess.run([fmutool_exe(), "-input", str(fmu), "-check"], capture_output=True, text=True)
    out = res.stdout + res.stderr
    problems = [ln.strip() for ln in out.splitlines() if re.match(r"\s*(WARNING|ERROR|CRITICAL)\b", ln)]
    if res.returncode != 0:
        problems.append(f"fmutool exited with status {res.returncode}")
    if "seems to be compliant" not in out:
        problems.append("fmutool: no conformity verdict")
    if "No semantic error" not in out:
        problems.append("fmutool: no semantic verdict")
    return problems


def validate(fmus: list[Path]) -> dict:
    report = {}
    for f in fmus:
        report[str(f)] = {"fmpy": fmpy_problems(f), "fmutool": fmutool_problems(f)}
    return report


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("fmus", nargs="+", type=Path)
    ap.add_argument("--json", type=Path, required=True)
    args = ap.parse_args(argv)
    report = validate(args.fmus)
    ok = all(not p for r in report.values() for p in r.values())
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps({"passed": ok, "fmus": report}, indent=2, sort_keys=True) + "\n")
    for f, r in report.items():
        print(f"{f}: fmpy {len(r['fmpy'])} problems, fmutool {len(r['fmutool'])} problems")
        for k, probs in r.items():
            for p in probs:
                print(f"  {k}: {p}")
    return 0 if ok else 1

"""Memory safety: AddressSanitizer + UndefinedBehaviorSanitizer builds of every FMU.

    python -m gaitlab.fmi sanitize <model> --json results/fmu/<model>_sanitizer.json

1. The FMUs (FMI 2.0 and 3.0) are built with ``-fsanitize=address,undefined``
   and driven through the whole fmpy cross-check suite (ME and CS) in a Python
   process that preloads the sanitizer runtimes, and through fmi-sim (CS) with
   the runtimes preloaded too; any report is written to a log file, and any
   log file is a failure.
2. ``c/gl_check.c`` (many instantiate/simulate/free cycles, FMU state round
   trips, misuse) is linked with the same sources under ASan, whose
   LeakSanitizer reports every leaked byte at exit.
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from .build import C_DIR, FMI_HEADERS, SANITIZE, build_fmu, write_sources
from .registry import load_model, scenario

CHECK_FLAGS = ["-std=c99", "-Wall", "-Wextra", "-Werror", *SANITIZE]


def runtime(lib: str) -> str:
    cc = os.environ.get("CC", "cc")
    path = subprocess.run([cc, f"-print-file-name={lib}"], capture_output=True, text=True).stdout.strip()
    if not path or not Path(path).exists():
        raise FileNotFoundError(f"the C compiler has no {lib} (sanitizer runtime)")
    return path


def sanitizer_env(log_dir: Path, leaks: bool) -> dict:
    env = dict(os.environ)
    env["ASAN_OPTIONS"] = f"detect_leaks={int(leaks)}:halt_on_error=1:abort_on_error=0:log_path={log_dir}/asan"
    env["UBSAN_OPTIONS"] = f"print_stacktrace=1:halt_on_error=1:log_path={log_dir}/ubsan"
    return env


def reports(log_dir: Path) -> list[str]:
    return [p.read_text()[:4000] for p in sorted(Path(log_dir).glob("*san*"))]


def build_check(name: str, out: Path) -> Path:
    model = load_model(name)
    src = Path(tempfile.mkdtemp())
    write_sources(model, 2, src)
    shutil.copyfile(C_DIR / "fmi3.c", src / "fmi3.c")
    shutil.copyfile(C_DIR / "gl_check.c", src / "gl_check.c")
    files = [src / f for f in ("gl_check.c", "gl_model.c", "gl_solver.c", "gl_instance.c", "fmi2.c", "fmi3.c")]
    cmd = [os.environ.get("CC", "cc"), *CHECK_FLAGS, f"-I{src}", f"-I{FMI_HEADERS}", *map(str, files), "-o", str(out), "-lm"]
    out.parent.mkdir(parents=True, exist_ok=True)
    res = subprocess.run(cmd, capture_output=True, text=True)
    shutil.rmtree(src)
    if res.returncode:
        raise RuntimeError(f"building gl_check failed:\n{res.stderr}")
    return out


def run_check(exe: Path, cycles: int, stop_time: float, log_dir: Path) -> dict:
    res = subprocess.run([str(exe), str(cycles), repr(stop_time)], capture_output=True, text=True,
                         env=sanitizer_env(log_dir, leaks=True))
    return {"returncode": res.returncode, "stdout": res.stdout.strip(), "stderr": res.stderr[-2000:],
            "reports": reports(log_dir)}


def run_crosscheck(name: str, fmu2: Path, fmu3: Path, log_dir: Path, work: Path) -> dict:
    env = sanitizer_env(log_dir, leaks=False)  # Python itself is not leak-clean: leaks are gl_check's job
    env["LD_PRELOAD"] = f"{runtime('libasan.so')}:{runtime('libubsan.so')}"
    cmd = [sys.executable, "-m", "gaitlab.fmi", "crosscheck", name, "--fmu2", str(fmu2), "--fmu3", str(fmu3),
           "--json", str(work / "cc.json"), "--md", str(work / "cc.md")]
    res = subprocess.run(cmd, capture_output=True, text=True, env=env)
    summary = json.loads((work / "cc.json").read_text()) if (work / "cc.json").exists() else {}
    return {"returncode": res.returncode, "stdout": res.stdout.strip(), "stderr": res.stderr[-2000:],
            "crosscheck_passed": bool(summary.get("passed")), "reports": reports(log_dir)}


def run_fmisim_cs(name: str, fmus: dict[int, Path], log_dir: Path, work: Path) -> dict:
    """fmi-sim (the Rust importer) runs the sanitized FMUs in CS with the sanitizer runtimes preloaded."""
    from .crosscheck import recorded_outputs
    from .fmisim import fmisim_exe, read_csv

    model, sc = load_model(name), scenario(name)
    env = sanitizer_env(log_dir, leaks=False)
    env["LD_PRELOAD"] = f"{runtime('libasan.so')}:{runtime('libubsan.so')}"
    runs = {}
    for v, fmu in sorted(fmus.items()):
        csv = work / f"fmisim{v}.csv"
        cmd = [fmisim_exe(), "--model", str(fmu), "-o", str(csv), "-q", "-q", "co-simulation", "--output-interval",
               repr(float(sc["stop_time"]) / 1000), "-s", "0", "-f", repr(float(sc["stop_time"]))]
        for k, val in {**sc["start"], **sc["parameters"]}.items():
            cmd += ["--init-values", f"{k}={float(val)!r}"]
        res = subprocess.run(cmd, capture_output=True, text=True, env=env)
        events = int(read_csv(csv, recorded_outputs(model)[:1])["event_count"][-1]) if csv.exists() else -1
        runs[f"fmi{v}"] = {"returncode": res.returncode, "events": events}
    return {"runs": runs, "reports": reports(log_dir),
            "passed": all(r["returncode"] == 0 and r["events"] >= int(sc["min_events"]) for r in runs.values())}


def sanitize(name: str, build_dir: Path, cycles: int = 50) -> dict:
    from .modeldescription import model_identifier
    model = load_model(name)
    ident = model_identifier(model)
    build_dir.mkdir(parents=True, exist_ok=True)
    fmus = {v: build_fmu(model, v, build_dir / f"fmi{v}" / f"{ident}.fmu", sanitize=True) for v in (2, 3)}
    result = {"model": name, "flags": SANITIZE}
    with tempfile.TemporaryDirectory() as tmp:
        logs = Path(tmp) / "logs_cc"
        logs.mkdir()
        result["crosscheck"] = run_crosscheck(name, fmus[2], fmus[3], logs, Path(tmp))
        logs = Path(tmp) / "logs_fmisim"
        logs.mkdir()
        from .fmisim import fmisim_exe
        try:
            fmisim_exe()
            result["fmisim_cs"] = run_fmisim_cs(name, fmus, logs, Path(tmp))
        except FileNotFoundError as exc:  # the optional importer is not installed here: say so
            result["fmisim_cs"] = {"runs": {}, "reports": [], "passed": None, "skipped": str(exc)}
        logs = Path(tmp) / "logs_check"
        logs.mkdir()
        exe = build_check(name, build_dir / f"gl_check_{name}")
        result["leak_check"] = run_check(exe, cycles, min(float(scenario(name)["stop_time"]), 2.0), logs)
        result["leak_check"]["cycles"] = cycles
    cc, lc, fs = result["crosscheck"], result["leak_check"], result["fmisim_cs"]
    result["passed"] = (cc["returncode"] == 0 and cc["crosscheck_passed"] and not cc["reports"]
                        and lc["returncode"] == 0 and not lc["reports"] and fs["passed"] is not False and not fs["reports"])
    return result


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="ASan+UBSan build of a model's FMUs through the cross-check and a leak check")
    ap.add_argument("model")
    ap.add_argument("--json", type=Path, required=True)
    ap.add_argument("--build-dir", type=Path, default=Path("build/fmi/asan"))
    ap.add_argument("--cycles", type=int, default=50)
    args = ap.parse_args(argv)
    res = sanitize(args.model, args.build_dir / args.model, args.cycles)
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps(res, indent=2, sort_keys=True) + "\n")
    print(f"{args.model}: cross-check under ASan/UBSan {'clean' if not res['crosscheck']['reports'] else 'REPORTS'} "
          f"(passed={res['crosscheck']['crosscheck_passed']}); fmi-sim CS {res['fmisim_cs']['runs']} "
          f"{'clean' if not res['fmisim_cs']['reports'] else 'REPORTS'}; leak check: {res['leak_check']['stdout']} "
          f"{'clean' if not res['leak_check']['reports'] else 'REPORTS'}")
    for part in ("crosscheck", "fmisim_cs", "leak_check"):
        for rep in res[part]["reports"]:
            print(rep)
    return 0 if res["passed"] else 1

"""Set-up on a fresh machine: ./run's lock against two commands at once, the
optional importer fmi-sim (libclang detection; a missing prerequisite is a
stated skip, or a failure under GAITLAB_REQUIRE_ALL_IMPORTERS=1) and the
report's FMU section that says which importers ran."""
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import ROOT

from gaitlab.core.report import fmu_section
from gaitlab.fmi.crosscheck import Comparison, write_report
from gaitlab.fmi.fmisim import REQUIRE_ALL, UNAVAILABLE

INSTALLER = ROOT / "scripts" / "install_fmi_sim.sh"


def path_without_cargo() -> str:
    return os.pathsep.join(d for d in os.environ["PATH"].split(os.pathsep)
                           if d and not (Path(d) / "cargo").exists())


def test_libclang_detection_matches_libclang_only():
    """libclang-cpp (installed with llvm) is not libclang: bindgen needs libclang.so* or libclang-<v>.so*."""
    names = ["/usr/lib/x86_64-linux-gnu/libclang-cpp.so.14", "/usr/lib/llvm-14/lib/libclang-cpp.so",
             "/usr/lib/libclangBasic.a", "/usr/lib/llvm-14/lib/libclang.so.1", "/usr/lib/x86_64-linux-gnu/libclang-14.so.13",
             "/usr/lib/libclang.so", "/usr/lib/x86_64-linux-gnu/libclang-14.so.14.0.6"]
    out = subprocess.run(["bash", str(INSTALLER), "--match-libclang", *names], capture_output=True, text=True,
                         check=True).stdout.split()
    assert out == names[3:]


def test_installer_without_cargo_says_why(tmp_path):
    env = dict(os.environ, PATH=path_without_cargo(), FMI_SIM_ROOT=str(tmp_path / "fmi-sim"))
    res = subprocess.run(["bash", str(INSTALLER)], check=False, capture_output=True, text=True, env=env)
    assert res.returncode == UNAVAILABLE
    assert res.stdout.strip().splitlines()[-1].startswith("unavailable: cargo (Rust) is not on PATH; install Rust")
    assert not (tmp_path / "fmi-sim" / "bin").exists()  # nothing attempted


def fmisim_status(tmp_path, required: bool) -> tuple[subprocess.CompletedProcess, dict]:
    env = dict(os.environ, PATH=path_without_cargo(), FMI_SIM_ROOT=str(tmp_path / "fmi-sim"),
               PYTHONPATH=str(ROOT / "src"), **{REQUIRE_ALL: "1" if required else "0"})
    env.pop("FMI_SIM", None)
    out = tmp_path / "status.json"
    res = subprocess.run([sys.executable, "-m", "gaitlab.fmi", "fmisim-status", "--json", str(out)],
                         check=False, capture_output=True, text=True, env=env)
    return res, json.loads(out.read_text())


@pytest.mark.parametrize("required", [False, True])
def test_fmisim_status_without_cargo(tmp_path, required):
    """The pipeline's fmi-sim job records why it is not available; it fails only when every importer is required."""
    res, status = fmisim_status(tmp_path, required)
    assert status["available"] is False and "cargo" in status["reason"] and "rustup.rs" in status["reason"]
    assert res.returncode == (1 if required else 0), res.stdout + res.stderr


def test_crosscheck_not_run_report(tmp_path):
    """fmi-sim's cross-check job, given an 'unavailable' status, writes a report that says why, and passes
    (fails under GAITLAB_REQUIRE_ALL_IMPORTERS=1)."""
    _, status = fmisim_status(tmp_path, False)
    status_file = tmp_path / "status.json"
    for required, rc in ((False, 0), (True, 1)):
        env = dict(os.environ, PYTHONPATH=str(ROOT / "src"), **{REQUIRE_ALL: "1" if required else "0"})
        res = subprocess.run([sys.executable, "-m", "gaitlab.fmi", "crosscheck", "rod", "--importer", "fmi-sim",
                              "--status", str(status_file), "--fmu2", "absent.fmu", "--fmu3", "absent.fmu",
                              "--json", str(tmp_path / "r.json"), "--md", str(tmp_path / "r.md")],
                             check=False, capture_output=True, text=True, env=env)
        assert res.returncode == rc, res.stdout + res.stderr
        data = json.loads((tmp_path / "r.json").read_text())
        assert data["ran"] is False and data["passed"] is None
        assert data["not_run_reason"] == f"{status['reason']}; then `./run pipeline --forcerun fmu_install_fmisim`"
        assert status["reason"] in (tmp_path / "r.md").read_text()


def comparison(importer, interface, version, passed=True, message=""):
    return Comparison(importer, interface, version, 12, 12, 12, 1e-12, 1e-11, 1e-8, 1e-7, 0, passed, message)


def test_report_fmu_section(tmp_path):
    """A hand-made case: fmpy ran (all pass), libcosim ran and failed once, fmi-sim did not run."""
    paths = []
    for model in ("rod", "biped"):
        for imp, comps, extra in (
                ("fmpy", [comparison("fmpy", i, v) for v in (2, 3) for i in ("me", "cs")], {}),
                ("libcosim", [comparison("libcosim", "cs", 2, model != "biped", "event counts differ")],
                 {"not_covered": ["FMI 3.0"]}),
                ("fmi-sim", [], {"not_run": "cargo (Rust) is not on PATH; then `./run pipeline --forcerun fmu_install_fmisim`"})):
            p = tmp_path / f"{model}_{imp}.json"
            write_report(model, comps, p, tmp_path / f"{model}_{imp}.md", imp, **extra)
            paths.append(str(p))
    text = fmu_section(paths)
    assert "Importers that ran: fmpy, libcosim." in text
    assert "| fmpy | environment.lock | FMI 2.0 CS, FMI 2.0 ME, FMI 3.0 CS, FMI 3.0 ME | 2 models, 8 runs | **pass** |" in text
    assert "**FAIL**: biped 2.0 CS: event counts differ" in text and "Not covered: FMI 3.0." in text
    assert "| fmi-sim | optional: built with cargo by scripts/install_fmi_sim.sh | — | not run | — |" in text
    assert ("- **fmi-sim** did not run: cargo (Rust) is not on PATH; "
            "then `./run pipeline --forcerun fmu_install_fmisim`.") in text


FAKE_PYTHON = """#!/usr/bin/env bash
# stands in for python3 and the venv's python: records each install, fails if two overlap
log={log}
if [ "$1 $2" = "-m venv" ]; then mkdir -p "$3/bin"; cp "$0" "$3/bin/python"; exit 0; fi
if [ "$1 $2 $3" = "-m pip install" ]; then
  if ! mkdir "$log.busy" 2>/dev/null; then echo overlap >> "$log"; exit 1; fi
  echo "install $$" >> "$log"; sleep 1; rmdir "$log.busy"; exit 0
fi
exit 0
"""


def test_two_runs_at_once_set_up_once(tmp_path):
    """Two ./run commands started together on a fresh clone: one sets up, the other waits and reuses it."""
    for f in ("run", "environment.lock", "pyproject.toml"):
        shutil.copy2(ROOT / f, tmp_path / f)
    log = tmp_path / "installs.log"
    fake = tmp_path / "python3"
    fake.write_text(FAKE_PYTHON.format(log=log))
    fake.chmod(0o755)
    env = dict(os.environ, PYTHON=str(fake))
    procs = [subprocess.Popen([str(tmp_path / "run"), "setup"], cwd=tmp_path, env=env,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) for _ in range(2)]
    outs = [p.communicate(timeout=60) for p in procs]
    assert [p.returncode for p in procs] == [0, 0], outs
    lines = log.read_text().splitlines()
    assert "overlap" not in lines
    assert len(lines) == 2  # the lock and the editable install, by one of the two commands only
    assert sum("setting up" in err for _, err in outs) == 1


FAKE_CARGO = """#!/usr/bin/env bash
# stands in for cargo: `cargo install fmi-sim ... --root R` makes R/bin/fmi-sim, slowly, and logs the call
echo "cargo $*" >> {log}
root=$(sed -n 's/.*--root \\([^ ]*\\).*/\\1/p' <<<"$*")
sleep 1
mkdir -p "$root/bin"
printf '#!/bin/sh\\necho "Error: fmi-sim 0.7.0" >&2\\n' > "$root/bin/fmi-sim"
chmod +x "$root/bin/fmi-sim"
"""


def test_installer_builds_once_for_two_callers(tmp_path):
    """With cargo (here a stand-in) and libclang present, two installers at once build once;
    the version is read back from the binary (fmi-sim prints it on stderr)."""
    if not subprocess.run(["bash", str(INSTALLER), "--find-libclang"], check=False, capture_output=True).stdout:
        from gaitlab.fmi.fmisim import REQUIRE_ALL, required

        message = "no libclang on this machine: the installer would stop before cargo"
        if required():  # CI: fmi-sim, and so libclang, is required
            pytest.fail(f"{message} ({REQUIRE_ALL}=1 requires every importer)")
        pytest.skip(message)
    bindir = tmp_path / "bin"
    bindir.mkdir()
    (bindir / "cargo").write_text(FAKE_CARGO.format(log=tmp_path / "cargo.log"))
    (bindir / "cargo").chmod(0o755)
    env = dict(os.environ, PATH=f"{bindir}{os.pathsep}{path_without_cargo()}", FMI_SIM_ROOT=str(tmp_path / "root"))
    procs = [subprocess.Popen(["bash", str(INSTALLER)], env=env, stdout=subprocess.PIPE, text=True) for _ in range(2)]
    outs = [p.communicate(timeout=60)[0] for p in procs]
    assert [p.returncode for p in procs] == [0, 0], outs
    assert len((tmp_path / "cargo.log").read_text().splitlines()) == 1
    assert all(o.strip().splitlines()[-1] == "fmi-sim 0.7.0" for o in outs), outs


def test_fmisim_job_is_never_in_front_of_the_dag(tmp_path):
    """Only fmi-sim's own checks (its cross-checks, the sanitizer run that uses it) and the
    report's FMU section wait for fmi-sim's job; every figure, table, notebook and FMU is
    built without it."""
    import re
    env = dict(os.environ, PYTHONPATH=str(ROOT / "src"), PATH=f"{Path(sys.executable).parent}:{os.environ['PATH']}")
    dot = subprocess.run([sys.executable, "-m", "snakemake", "--dag", "-F", "all"], cwd=ROOT, env=env,
                         check=True, capture_output=True, text=True).stdout
    label = {n: lab.replace("\\n", " ") for n, lab in re.findall(r'^\s*(\d+)\[label = "([^"]*)"', dot, re.M)}
    children: dict[str, set[str]] = {}
    for a, b in re.findall(r"^\s*(\d+) -> (\d+)", dot, re.M):
        children.setdefault(a, set()).add(b)
    (job,) = [n for n, lab in label.items() if lab == "fmu_install_fmisim"]
    waiting, todo = set(), [job]
    while todo:  # everything downstream of fmi-sim's job
        for c in children.get(todo.pop(), ()):
            if c not in waiting:
                waiting.add(c)
                todo.append(c)
    allowed = re.compile(r"^(fmu_crosscheck .* tag: fmisim|fmu_sanitizer .*|report|fmu_all|all)$")
    assert sorted(label[n] for n in waiting if not allowed.match(label[n])) == []
    assert sum(label[n].startswith("fmu_crosscheck") for n in waiting) == 3  # rod, biped, hopper

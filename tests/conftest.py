import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
os.chdir(ROOT)  # tests read config/ and claims/ relative to the repository root


def clean_copy(dest: Path) -> Path:
    """A copy of the repository as a fresh clone would have it (tracked and new, not ignored, files)."""
    files = subprocess.run(["git", "ls-files", "--cached", "--others", "--exclude-standard", "-z"], cwd=ROOT,
                           check=True, capture_output=True).stdout.decode().split("\0")
    for rel in filter(None, files):
        src = ROOT / rel
        if src.is_file():
            (dest / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / rel)
    return dest


def snakemake(cwd: Path, *args, check=True):
    env = dict(os.environ, PYTHONPATH=str(cwd / "src"), PATH=f"{Path(sys.executable).parent}:{os.environ['PATH']}")
    proc = subprocess.run([sys.executable, "-m", "snakemake", *args], cwd=cwd, env=env, capture_output=True, text=True)
    if check and proc.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed:\n{proc.stdout}\n{proc.stderr}")
    return proc


def pipeline_snakemake(cwd: Path, *args, shadow=False, check=True):
    """Snakemake in a copy as the whole-DAG tests run it: ``PYTHONPATH=src`` relative to each job's
    directory, the robustness sweeps on their tiny grids, and with ``shadow`` every job shadowed
    (``GAITLAB_SHADOW=minimal``), so a job that reads a file it did not declare fails."""
    env = dict(os.environ, PYTHONPATH="src", PATH=f"{Path(sys.executable).parent}:{os.environ['PATH']}",
               GAITLAB_ROBUSTNESS_CONFIG="config/robustness_small.yaml")
    env.pop("GAITLAB_SHADOW", None)
    if shadow:
        env["GAITLAB_SHADOW"] = "minimal"
    proc = subprocess.run([sys.executable, "-m", "snakemake", *args], cwd=cwd, env=env, capture_output=True, text=True)
    if check and proc.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed:\n{proc.stdout[-5000:]}\n{proc.stderr[-20000:]}")
    return proc


def pytest_collection_modifyitems(items):
    """Every test that reads the whole DAG's outputs (the ``pipeline`` fixture, directly or through
    another fixture) joins one xdist group; pytest runs with ``--dist loadgroup`` (pyproject's addopts),
    so they share one worker and the one build of ``pipeline`` below.  (xdist's own hook, which reads
    the mark, runs after this one: it is ``trylast``.)"""
    for item in items:
        if "pipeline" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.xdist_group("pipeline"))


@pytest.fixture(scope="session")
def pipeline(tmp_path_factory):
    """The WHOLE DAG (every model, FMU, sweep, notebook, the report and the site) built once, shadowed,
    in a clean copy of the repository -- never in the checkout, where the reader's own results live
    and where another test's Snakemake could race it."""
    copy = clean_copy(tmp_path_factory.mktemp("dag"))
    pipeline_snakemake(copy, "--cores", "2", "all", shadow=True)
    return copy


@pytest.fixture(scope="session")
def repo_copy(tmp_path_factory):
    return clean_copy(tmp_path_factory.mktemp("clone"))


@pytest.fixture(scope="session")
def fmisim_installed():
    """The optional importer fmi-sim: installed once (a cargo build the first time; the
    installer's lock makes parallel workers wait for one build).  Where cargo or libclang
    is missing, its tests skip with the reason and how to enable it -- unless
    $GAITLAB_REQUIRE_ALL_IMPORTERS=1 (set by .ci/run) makes that a failure."""
    from gaitlab.fmi.fmisim import REQUIRE_ALL, install, required

    status = install()
    if not status.available:
        message = f"fmi-sim not available: {status.reason}; then rerun the tests"
        if required():
            pytest.fail(f"{message} ({REQUIRE_ALL}=1 requires every importer)")
        pytest.skip(message)
    return status


@pytest.fixture(scope="session")
def chromium():
    """Debian's headless Chromium for the browser checks: they skip without it, unless
    $GAITLAB_REQUIRE_BROWSER=1 (set by .ci/run) makes its absence a failure."""
    from gaitlab.site import browser

    if not browser.available():
        reason = f"no Chromium at {browser.CHROMIUM} (scripts/install_browser.sh installs it)"
        if os.environ.get("GAITLAB_REQUIRE_BROWSER") == "1":
            pytest.fail(reason + "; GAITLAB_REQUIRE_BROWSER=1 requires it")
        pytest.skip(reason)
    return browser.CHROMIUM

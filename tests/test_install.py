"""``pip install`` of a real wheel, outside the checkout, gives a working library and ``gaitlab`` command.

The wheel is built from a copy of the sources (so the checkout gets no build/
or egg-info) and installed with --no-deps into a fresh venv whose dependencies
come from the running interpreter's site-packages through a plain ``.pth`` line
(not processed as a site dir, so the checkout's editable install is not seen).
Everything then runs in an empty folder with PYTHONPATH unset.
"""
import os
import shutil
import site
import subprocess
import sys
import sysconfig
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

pytestmark = pytest.mark.slow

CHECK = r"""
import pathlib, sys
import gaitlab
from gaitlab.core.config import load, schema
from gaitlab.models import REGISTRY
here = pathlib.Path(gaitlab.__file__).resolve()
assert pathlib.Path(sys.prefix).resolve() in here.parents, f"gaitlab imported from {here}, not the venv"
assert pathlib.Path(sys.argv[1]).resolve() not in here.parents
for name, spec in REGISTRY.items():
    model = spec.build()
    assert [p.name for p in model.parameters] == [d.name for d in spec.declarations()]
    assert schema(name)["properties"], name
    sc = spec.fmu_scenario()
    assert len(sc["start"]) == len(model.states), name
    print(name, len(model.parameters), "parameters", len(model.states), "states")
from gaitlab.biped.model import fmu_scenarios
assert fmu_scenarios()["perturbed"]["start"]["q1"] != fmu_scenarios()["stable"]["start"]["q1"]
print("ok", here)
"""


@pytest.fixture(scope="module")
def venv(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("install")
    src = tmp / "src-copy"
    src.mkdir()
    for name in ("pyproject.toml", "README.md"):
        shutil.copy(ROOT / name, src / name)
    shutil.copytree(ROOT / "src", src / "src", ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
    wheels = tmp / "wheels"
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q", "-w", str(wheels),
                    str(src)], check=True, capture_output=True, cwd=tmp)
    (wheel,) = wheels.glob("gaitlab-*.whl")
    env_dir = tmp / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(env_dir)], check=True)
    py = env_dir / "bin" / "python"
    purelib = subprocess.run([str(py), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                             check=True, capture_output=True, text=True).stdout.strip()
    deps = [p for p in [sysconfig.get_paths()["purelib"], *site.getsitepackages()] if Path(p).is_dir()]
    Path(purelib, "gaitlab_test_deps.pth").write_text("\n".join(dict.fromkeys(deps)) + "\n")
    subprocess.run([sys.executable, "-m", "pip", "--python", str(py), "install", "--no-deps", "-q", str(wheel)],
                   check=True, capture_output=True)
    work = tmp / "elsewhere"
    work.mkdir()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["GAITLAB_CACHE_DIR"] = str(tmp / "cache")  # derive afresh from the installed files, not the checkout's cache
    env["PATH"] = f"{env_dir / 'bin'}:{env.get('PATH', '')}"
    return dict(py=py, bin=env_dir / "bin", work=work, env=env, wheel=wheel)


def _run(venv, *argv, check=True):
    return subprocess.run([str(a) for a in argv], cwd=venv["work"], env=venv["env"], capture_output=True, text=True,
                          check=check)


def test_wheel_ships_the_package_data(venv):
    import zipfile

    names = zipfile.ZipFile(venv["wheel"]).namelist()
    for model in ("rod", "biped", "hopper"):
        assert f"gaitlab/{model}/parameters.yaml" in names and f"gaitlab/{model}/config.schema.yaml" in names
    assert "gaitlab/fmi/c/gl_instance.c" in names


def test_every_model_builds_from_package_data(venv):
    proc = _run(venv, venv["py"], "-c", CHECK, ROOT, check=False)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert proc.stdout.strip().splitlines()[-1].startswith("ok ")


def test_console_script_works_outside_the_checkout(venv):
    gaitlab = venv["bin"] / "gaitlab"
    assert gaitlab.exists()
    proc = _run(venv, gaitlab, "--help")
    assert "rod, biped, hopper" in proc.stdout and "simulate" in proc.stdout
    shutil.copy(ROOT / "config" / "hopper.yaml", venv["work"] / "mine.yaml")
    assert "valid hopper configuration" in _run(venv, gaitlab, "validate", "mine.yaml").stdout
    bad = _run(venv, gaitlab, "gait", "rod", "--set", "e=2", check=False)
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1 and "outside its valid range" in bad.stderr
    sim = _run(venv, gaitlab, "simulate", "rod", "--events", "2", "--out", "rod.csv")
    assert "2 events" in sim.stdout and (venv["work"] / "rod.csv").read_text().count("\n") == 4  # header, start, 2 events
    fmu = _run(venv, gaitlab, "fmu", "rod", "--out", "Rod.fmu", check=False)
    assert fmu.returncode == 0, fmu.stderr[-2000:]
    assert (venv["work"] / "Rod.fmu").stat().st_size > 0

"""Adding a model is one package and its data (issue 9, item 1), proved end to end.

In a clean copy of the repository, a tiny extra model -- a ball dropped on the
ground, kept as test data in tests/data/extra_model/ -- is added exactly as
CONTRIBUTING.md tells a contributor to: its package src/gaitlab/ball/, its
config, claims, captions, notebook and rules file, and ONE line in the
registry.  Then Snakemake builds its pipeline targets (the analysis result, a
figure, the claims values, the notebook), its FMUs (FMI 2 and 3) and their
cross-checks against the Python reference (fmpy, libcosim) in that copy, and
the outputs are checked against the ball's closed form.  The real tree is
never touched.
"""
from __future__ import annotations

import difflib
import json
import math
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ElementTree
import zipfile
from pathlib import Path

import pytest
import yaml

from conftest import ROOT, clean_copy, snakemake
from gaitlab.core.claims import REPRODUCED, judge_all
from gaitlab.models import REGISTRY

DATA = ROOT / "tests" / "data" / "extra_model"
#: the one line a contributor adds to src/gaitlab/models.py (CONTRIBUTING.md, step 4)
REGISTRY_LINE = '    ModelSpec("ball", "The bouncing ball (tests/test_extra_model.py)", notebooks=("ball",)),\n'
#: the ball's outputs: its own targets, the FMUs and the cross-checks (not the whole DAG)
TARGETS = ["results/ball/bounces.json", "figures/ball/bounces.png", "figures/ball/bounces.svg",
           "results/ball/claims_values.json", "results/notebooks/ball.ipynb", "results/notebooks/ball.html",
           "fmu/Ball.fmu", "fmu/fmi3/Ball.fmu", "results/fmu/ball_fmpy.json", "results/fmu/ball_libcosim.json"]
#: the declared defaults (tests/data/extra_model/src/gaitlab/ball/parameters.yaml) and the config's start
E, G, DROP_HEIGHT = 0.8, 9.81, 1.0


def impact_times(h: float, e: float, g: float, count: int) -> list[float]:
    """Closed form: the first landing after sqrt(2h/g); each flight lasts e times the previous one."""
    speed, times = math.sqrt(2 * g * h), [math.sqrt(2 * h / g)]
    for k in range(1, count):
        times.append(times[-1] + 2 * speed * e**k / g)
    return times


def add_model(repo: Path) -> None:
    """What CONTRIBUTING.md asks of a contributor: the package and its data files, one registry line."""
    for path in DATA.rglob("*"):
        if path.is_file() and path != DATA / "README.md":
            dest = repo / path.relative_to(DATA)
            dest.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(path, dest)
    models = repo / "src" / "gaitlab" / "models.py"
    text = models.read_text()
    assert text.count("\n)}\n") == 1, "the end of REGISTRY in models.py moved: update REGISTRY_LINE's anchor"
    models.write_text(text.replace("\n)}\n", "\n" + REGISTRY_LINE + ")}\n"))


def run(repo: Path, *args: str) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONPATH=str(repo / "src"), PYTHONHASHSEED="0", MPLBACKEND="Agg")
    proc = subprocess.run([sys.executable, *args], cwd=repo, env=env, capture_output=True, text=True)
    assert proc.returncode == 0, f"{' '.join(args)} failed:\n{proc.stdout}\n{proc.stderr}"
    return proc


@pytest.fixture(scope="module")
def repo(tmp_path_factory):
    repo = clean_copy(tmp_path_factory.mktemp("extra_model"))
    add_model(repo)
    run(repo, "-m", "gaitlab", "schema", "--write")  # CONTRIBUTING step 2: generate workflow/schemas/ball.schema.yaml
    snakemake(repo, "-c", "2", *TARGETS)
    return repo


def test_adding_the_model_changed_nothing_but_its_files_and_one_registry_line(repo):
    assert "ball" not in REGISTRY  # the real tree does not know the ball
    ours = {p.relative_to(DATA) for p in DATA.rglob("*") if p.is_file()} - {Path("README.md")}
    generated = {Path("workflow/schemas/ball.schema.yaml")}
    for path in clean_copy(repo.parent / "pristine").rglob("*"):
        rel = path.relative_to(repo.parent / "pristine")
        if path.is_file() and rel != Path("src/gaitlab/models.py"):
            assert (repo / rel).read_bytes() == path.read_bytes(), f"adding the model changed {rel}"
    assert not ours & {p.relative_to(ROOT) for p in ROOT.rglob("*") if p.is_file()}  # all of them new
    for rel in ours | generated:
        assert (repo / rel).is_file(), rel
    diff = [d for d in difflib.ndiff((ROOT / "src/gaitlab/models.py").read_text().splitlines(True),
                                     (repo / "src/gaitlab/models.py").read_text().splitlines(True))
            if d[:1] in "+-"]
    assert diff == ["+ " + REGISTRY_LINE]


def test_the_library_sees_it(repo):
    out = run(repo, "-m", "gaitlab", "params", "ball").stdout
    assert out.split("\n")[0].split()[:2] == ["e", str(E)] and "m/s^2" in out
    run(repo, "-m", "gaitlab", "validate", "config/ball.yaml")
    run(repo, "-m", "gaitlab", "schema")  # the generated schema is current


def test_bounce_times_match_the_closed_form(repo):
    result = json.loads((repo / "results/ball/bounces.json").read_text())
    config = yaml.safe_load((repo / "results/ball/config.yaml").read_text())["ball"]
    expected = impact_times(DROP_HEIGHT, E, G, config["bounces"])
    assert len(result["times"]) == config["bounces"] == len(expected)
    # the reset's 1e-12 m clearance shifts each impact by ~1e-12 s; the integrator's rtol is 1e-11
    assert result["times"] == pytest.approx(expected, abs=1e-9)
    speeds = [math.sqrt(2 * G * DROP_HEIGHT) * E**k for k in range(len(expected))]
    assert result["speeds"] == pytest.approx(speeds, rel=1e-9)


def test_claims_values_reproduce_the_textbook_values(repo):
    claims = yaml.safe_load((repo / "claims/ball.yaml").read_text())
    values = json.loads((repo / "results/ball/claims_values.json").read_text())
    verdicts = judge_all(claims, values, require_all=True)
    assert [v.verdict for v in verdicts] == [REPRODUCED] * len(claims["claims"])
    assert values["ball.first_impact"]["value"] == pytest.approx(math.sqrt(2 * DROP_HEIGHT / G), abs=1e-9)
    assert values["ball.interval_ratio"]["value"] == pytest.approx(E, abs=1e-8)


def test_figure_and_notebook(repo):
    assert (repo / "figures/ball/bounces.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert b"<svg" in (repo / "figures/ball/bounces.svg").read_bytes()[:2000]
    cells = json.loads((repo / "results/notebooks/ball.ipynb").read_text())["cells"]
    code = [c for c in cells if c["cell_type"] == "code"]
    assert code and all(o["output_type"] != "error" for c in code for o in c["outputs"])
    # the last cell ran (execution counts are stripped for reproducibility): its value, from the merged config
    assert code[-1]["outputs"][0]["data"]["text/plain"] == ["([('y', 'm'), ('v', 'm/s')], 6)"]


@pytest.mark.parametrize("path, version", [("fmu/Ball.fmu", "2.0"), ("fmu/fmi3/Ball.fmu", "3.0")])
def test_fmus_are_the_ball(repo, path, version):
    with zipfile.ZipFile(repo / path) as fmu:
        md = ElementTree.fromstring(fmu.read("modelDescription.xml"))
    assert md.get("fmiVersion") == version and md.get("modelName") == "ball"
    names = {v.get("name") for v in md.iter() if v.get("causality") or v.get("variability")}
    assert {"y", "v", "e", "g"} <= names, sorted(names)  # this model's variables, not the FMI example's ball


@pytest.mark.parametrize("importer, covered", [
    ("fmpy", {(2, "me"), (2, "cs"), (3, "me"), (3, "cs")}),
    ("libcosim", {(2, "cs")}),
])
def test_crosscheck_against_the_python_reference_and_the_closed_form(repo, importer, covered):
    report = json.loads((repo / f"results/fmu/ball_{importer}.json").read_text())
    comparisons = report["comparisons"]
    assert report["passed"] is True
    assert {(c["fmi_version"], c["interface"]) for c in comparisons} == covered
    stop = run(repo, "-c", "from gaitlab.fmi.registry import scenario; print(scenario('ball')['stop_time'])")
    expected = [t for t in impact_times(DROP_HEIGHT, E, G, 20) if t <= float(stop.stdout)]
    for c in comparisons:
        assert c["passed"] and c["missed"] == 0, c
        assert c["n_reference"] == c["n_fmu"] == c["n_compared"] == len(expected), c
        # each importer's own event times against the closed form, within the cross-check's time tolerance
        assert c["first_times"] == pytest.approx(expected[:len(c["first_times"])], abs=c["time_tol"]), c


def test_site_accepts_it(repo):
    """The site's inputs for the ball (its claims, values, config, captions, figure, notebook) are complete."""
    run(repo, "-c", "from pathlib import Path; from gaitlab.site.build import gather; "
                    "[i] = gather(Path('.'), ['ball']); assert [s for s, _, _ in i.figures] == ['bounces']")


def test_report_and_site_rules_take_it_from_the_registry(repo):
    """The whole DAG's report and site jobs list the ball (a dry run: not the other models' work)."""
    shell = snakemake(repo, "-n", "-p", "results/report/report.md", "results/site").stdout
    assert "--paper ball claims/ball.yaml results/ball/claims_values.json results/ball/config.yaml" in shell
    assert "--paper ball --out results/site" in shell


def test_report_judges_its_claims(repo, tmp_path):
    md = tmp_path / "report.md"
    run(repo, "-m", "gaitlab.core.report", "--paper", "ball", "claims/ball.yaml", "results/ball/claims_values.json",
        "results/ball/config.yaml", "--fmu", "results/fmu/ball_fmpy.json", "results/fmu/ball_libcosim.json",
        "--md", str(md), "--html", str(tmp_path / "report.html"))
    rows = [line for line in md.read_text().splitlines() if line.startswith("| ball.")]
    assert len(rows) == 2 and all(REPRODUCED in row for row in rows), rows

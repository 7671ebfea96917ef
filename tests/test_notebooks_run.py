"""Every notebook runs from notebooks/ -- where JupyterLab starts its kernel -- as it does from the
repository root, where the pipeline runs it, and gives the same bytes.

The pipeline's own run (rule ``notebook``, from the root) is brought up to date first; then
each notebook is executed again with its kernel in notebooks/, and both its .ipynb and its
HTML must equal the pipeline's byte for byte: nothing a notebook shows may depend on the
folder it was started from.
"""
from __future__ import annotations

import tempfile
from pathlib import Path

import pytest
from conftest import ROOT, snakemake

from gaitlab.core.notebook import execute

NOTEBOOKS = sorted(p.stem for p in (ROOT / "notebooks").glob("*.py"))
PIPELINE = ROOT / "results" / "notebooks"


def test_every_notebook_is_tested():
    assert len(NOTEBOOKS) == 6, NOTEBOOKS  # rod, biped 1-4, hopper: one more is one more param, automatically


@pytest.fixture(scope="module")
def pipeline_notebooks():
    """results/notebooks/*, executed from the root by the pipeline (a no-op when up to date)."""
    # --nolock: other tests dry-run the DAG in the same checkout at the same time (xdist)
    snakemake(ROOT, "--cores", "2", "--nolock", *[f"results/notebooks/{n}.ipynb" for n in NOTEBOOKS])
    return PIPELINE


@pytest.mark.slow
@pytest.mark.parametrize("name", NOTEBOOKS)
def test_notebook_runs_from_notebooks_folder_as_from_root(name, pipeline_notebooks):
    # written beside results/notebooks/ (same depth): the executed notebook's image links are relative to it
    with tempfile.TemporaryDirectory(dir=PIPELINE.parent, prefix=".notebooks-run-") as out:
        out = Path(out)
        execute(ROOT / "notebooks" / f"{name}.py", out / f"{name}.ipynb", out / f"{name}.html", cwd=ROOT / "notebooks")
        for ext in ("ipynb", "html"):
            ours, pipeline = (out / f"{name}.{ext}").read_bytes(), (pipeline_notebooks / f"{name}.{ext}").read_bytes()
            assert ours == pipeline, f"{name}.{ext}: run from notebooks/ differs from the pipeline's run from the root"


def test_repository_root_from_any_folder_below_it_and_a_clear_error_outside(tmp_path):
    from gaitlab.core.notebook import repository_root

    assert repository_root(ROOT / "notebooks") == ROOT
    assert repository_root(ROOT / "src" / "gaitlab" / "core") == ROOT
    assert repository_root(ROOT) == ROOT
    with pytest.raises(FileNotFoundError, match=f"{tmp_path}.*not inside a gaitlab checkout.*notebooks, src/gaitlab"):
        repository_root(tmp_path)


def test_at_repository_root_changes_the_working_directory(monkeypatch):
    import os

    from gaitlab.core.notebook import at_repository_root

    monkeypatch.chdir(ROOT / "notebooks")
    assert at_repository_root() == ROOT
    assert Path(os.getcwd()) == ROOT

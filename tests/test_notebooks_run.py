"""Every notebook runs from notebooks/ -- where JupyterLab starts its kernel -- as it does from the
repository root, where the pipeline runs it, and gives the same bytes.

The whole DAG's one build (conftest's ``pipeline``: a clean copy, every job shadowed) ran each
notebook from its job's root; here each is executed again in that copy with its kernel in
notebooks/, and both its .ipynb and its HTML must equal the pipeline's byte for byte: nothing a
notebook shows may depend on the folder it was started from.
"""
from __future__ import annotations

import tempfile
from pathlib import Path

import pytest
from conftest import ROOT

from gaitlab.core.notebook import execute

NOTEBOOKS = sorted(p.stem for p in (ROOT / "notebooks").glob("*.py"))


def test_every_notebook_is_tested():
    assert len(NOTEBOOKS) == 6, NOTEBOOKS  # rod, biped 1-4, hopper: one more is one more param, automatically


def run_from_notebooks_folder(root: Path, name: str) -> list[str]:
    """Run notebooks/<name>.py of the checkout ``root`` with its kernel in notebooks/; the outputs
    (.ipynb, .html) that differ from the pipeline's results/notebooks/<name>.*."""
    built = root / "results" / "notebooks"
    # written beside results/notebooks/ (same depth): the executed notebook's image links are relative to it
    with tempfile.TemporaryDirectory(dir=built.parent, prefix=".notebooks-run-") as out:
        out = Path(out)
        execute(root / "notebooks" / f"{name}.py", out / f"{name}.ipynb", out / f"{name}.html", cwd=root / "notebooks")
        return [ext for ext in ("ipynb", "html")
                if (out / f"{name}.{ext}").read_bytes() != (built / f"{name}.{ext}").read_bytes()]


@pytest.mark.slow
@pytest.mark.parametrize("name", NOTEBOOKS)
def test_notebook_runs_from_notebooks_folder_as_from_root(name, pipeline, monkeypatch):
    monkeypatch.setenv("PYTHONPATH", str(pipeline / "src"))  # the kernel imports the copy's gaitlab, as its jobs did
    assert run_from_notebooks_folder(pipeline, name) == [], f"{name}: run from notebooks/ differs from the pipeline's"


def test_repository_root_from_any_folder_below_it_and_a_clear_error_outside(tmp_path):
    from gaitlab.core.notebook import repository_root

    assert repository_root(ROOT / "notebooks") == ROOT
    assert repository_root(ROOT / "src" / "gaitlab" / "core") == ROOT
    assert repository_root(ROOT) == ROOT
    with pytest.raises(FileNotFoundError, match=f"{tmp_path}.*not inside a gaitlab checkout.*notebooks, src/gaitlab"):
        repository_root(tmp_path)

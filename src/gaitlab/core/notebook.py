"""Execute a jupytext text notebook and render it to HTML, reproducibly.

    python -m gaitlab.core.notebook notebooks/rod.py results/notebooks/rod.ipynb results/notebooks/rod.html

The notebook runs in a fresh kernel with the current directory as its working
directory (the pipeline runs it from the repository root); a failing cell (e.g.
an ``assert`` on an identity) fails the command.  Volatile metadata (execution
timestamps, kernel versions) is removed so that the same inputs give the same
bytes.  The HTML is self-contained and renders offline (:mod:`.notebook_html`).

A notebook that reads the checkout's files finds them from :func:`repository_root`,
so that it reads the same files whether the pipeline (from the root), a reader in
``notebooks/`` or JupyterLab (whose kernel starts in the notebook's folder) runs it.  (The executing machinery -- jupytext, nbclient, nbconvert --
is imported only by :func:`execute`: a notebook importing this module does not
pay for it.)
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

from .io import write_text

#: what marks a gaitlab checkout's root: the notebooks and the package source.  (Not the Snakefile:
#: a shadowed pipeline job runs in a folder holding only its declared inputs, and that folder --
#: not the checkout around it -- is the root its notebook must read from.)
ROOT_MARKERS = ("notebooks", "src/gaitlab")


def repository_root(start: str | Path | None = None) -> Path:
    """The gaitlab checkout holding ``start`` (default: the working directory): it or its first parent
    with every one of :data:`ROOT_MARKERS`."""
    here = Path.cwd() if start is None else Path(start)
    here = here.resolve()
    for folder in (here, *here.parents):
        if all((folder / m).exists() for m in ROOT_MARKERS):
            return folder
    raise FileNotFoundError(f"{here} is not inside a gaitlab checkout (no folder from it up holds "
                            f"{', '.join(ROOT_MARKERS)}): run the notebooks from the repository or its notebooks/")


def _text(text) -> str:
    return "".join(text) if isinstance(text, list) else text


def _merge_streams(outputs: list) -> list:
    """Join each run of consecutive ``stream`` outputs into one per name, stdout first.

    The kernel flushes stdout and stderr on its own timer, so one cell's printing
    arrives as a timing-dependent number of ``stream`` messages, and the order of
    stdout against stderr within a run depends on the machine's load.  (Display
    data flushes the streams first, so the runs themselves are deterministic.)
    Joined per run, the outputs are the same bytes whatever the load.
    """
    merged: list = []
    run: dict[str, object] = {}

    def close_run() -> None:
        merged.extend(run[name] for name in sorted(run, key=lambda n: (n != "stdout", n)))
        run.clear()

    for out in outputs:
        if out.get("output_type") != "stream":
            close_run()
            merged.append(out)
        elif out.get("name") in run:
            run[out["name"]]["text"] = _text(run[out["name"]]["text"]) + _text(out["text"])
        else:
            run[out.get("name")] = out
    close_run()
    return merged


def _scrub(nb) -> None:
    nb.metadata.pop("widgets", None)
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nb.metadata.pop("language_info", None)
    for i, cell in enumerate(nb.cells):
        cell.metadata.pop("execution", None)
        cell["id"] = f"cell-{i:03d}"
        if cell.cell_type == "code":
            cell.execution_count = None
            cell.outputs = _merge_streams(cell.get("outputs", []))
            for out in cell.get("outputs", []):
                if "execution_count" in out:
                    out["execution_count"] = None


def execute(source: str | Path, ipynb: str | Path, html: str | Path, timeout: int = 1800,
            cwd: str | Path | None = None) -> None:
    """Run ``source`` in a fresh kernel started in ``cwd`` (default: the working directory); write
    the executed notebook and its self-contained HTML (atomically, both only if every cell ran)."""
    import jupytext
    import nbformat
    from nbclient import NotebookClient

    from .notebook_html import relinked, to_html

    source = Path(source)
    cwd = Path.cwd() if cwd is None else Path(cwd)
    if not cwd.is_dir():
        raise NotADirectoryError(f"working directory {cwd} of notebook {source} is not a folder")
    os.environ["PYTHONHASHSEED"] = "0"  # the kernel inherits it: set and dict orders are reproducible
    nb = jupytext.read(source)
    nb.metadata.pop("jupytext", None)
    client = NotebookClient(nb, timeout=timeout, kernel_name="python3",
                            resources={"metadata": {"path": str(cwd.resolve())}})
    client.execute()
    _scrub(nb)
    nb = relinked(nb, source.parent, Path(ipynb).parent)
    page = to_html(nb, Path(ipynb).parent, source.stem)  # before any write: a missing image leaves neither file
    write_text(ipynb, nbformat.writes(nb))
    write_text(html, page)


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    execute(*argv)
    return 0


if __name__ == "__main__":
    sys.exit(main())

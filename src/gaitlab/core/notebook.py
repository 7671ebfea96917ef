"""Execute a jupytext text notebook and render it to HTML, reproducibly.

    python -m gaitlab.core.notebook notebooks/rod.py results/notebooks/rod.ipynb results/notebooks/rod.html

The notebook runs in a fresh kernel with the repository root as working
directory; a failing cell (e.g. an ``assert`` on an identity) fails the
command.  Volatile metadata (execution timestamps, kernel versions) is removed
so that the same inputs give the same bytes.
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

import jupytext
import nbformat
from nbclient import NotebookClient
from nbconvert import HTMLExporter

from .io import write_text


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


def execute(source: str | Path, ipynb: str | Path, html: str | Path, timeout: int = 1800) -> None:
    os.environ["PYTHONHASHSEED"] = "0"  # the kernel inherits it: set and dict orders are reproducible
    nb = jupytext.read(source)
    nb.metadata.pop("jupytext", None)
    client = NotebookClient(nb, timeout=timeout, kernel_name="python3",
                            resources={"metadata": {"path": str(Path.cwd())}})
    client.execute()
    _scrub(nb)
    write_text(ipynb, nbformat.writes(nb))
    body, _ = HTMLExporter(template_name="lab").from_notebook_node(nb)
    write_text(html, body)


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    execute(*argv)
    return 0


if __name__ == "__main__":
    sys.exit(main())

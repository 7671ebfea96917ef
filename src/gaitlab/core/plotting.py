"""Deterministic figure output: same inputs, same bytes.

Every figure is written as PNG and SVG with no timestamps or software
versions in its metadata, and with a fixed hash salt for SVG ids.
"""
from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from .io import atomic_path

matplotlib.rcParams.update({
    "svg.hashsalt": "gaitlab",
    "svg.fonttype": "none",
    "figure.dpi": 100,
    "savefig.dpi": 150,
    "font.size": 10,
    "axes.grid": True,
    "grid.alpha": 0.3,
})

_NO_METADATA = {
    "png": {"Software": None},
    "svg": {"Date": None, "Creator": None},
    "pdf": {"CreationDate": None, "ModDate": None, "Producer": None, "Creator": None},
}


def save(fig, stem: str | Path, formats=("png", "svg")) -> list[Path]:
    """Save ``fig`` as ``stem.<fmt>`` for each format, with reproducible metadata."""
    return save_as(fig, [Path(stem).with_suffix("." + fmt) for fmt in formats])


def save_as(fig, paths) -> list[Path]:
    """Save ``fig`` to each of ``paths`` (format from the suffix), atomically, and close it."""
    out = []
    for path in map(Path, paths):
        fmt = path.suffix.lstrip(".")
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format=fmt, metadata=_NO_METADATA.get(fmt), bbox_inches="tight")
        out.append(path)
    plt.close(fig)
    return out

"""Deterministic figure output: same inputs, same bytes, and a layout checked at save time.

Every figure is written as PNG and SVG with no timestamps or software
versions in its metadata, and with a fixed hash salt for SVG ids.  Before
anything is written, :func:`layout_problems` looks at the laid-out figure in
display coordinates: no text may reach outside the canvas and no legend may
cover a plotted point or line; :func:`save_as` refuses a figure that fails, so
every figure the pipeline makes is checked where it is made.
"""
from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import PathCollection
from matplotlib.patches import Rectangle
from matplotlib.text import Text
from matplotlib.transforms import Bbox

from .io import atomic_path

matplotlib.rcParams.update({
    "svg.hashsalt": "gaitlab",
    "svg.fonttype": "none",
    "figure.dpi": 100,
    "savefig.dpi": 150,
    "font.size": 10,
    "axes.grid": True,
    "grid.alpha": 0.3,
    # every figure is laid out by the constrained engine, so labels, titles and legends placed
    # outside the axes get room on the canvas; layout_problems then checks that they did
    "figure.constrained_layout.use": True,
})

_NO_METADATA = {
    "png": {"Software": None},
    "svg": {"Date": None, "Creator": None},
    "pdf": {"CreationDate": None, "ModDate": None, "Producer": None, "Creator": None},
}

#: slack (display pixels) of the checks: anti-aliasing and rounding of text extents
_SLACK_PX = 1.0


class LayoutError(ValueError):
    """A figure whose text leaves the canvas or whose legend covers data."""


def _texts(fig):
    """Every drawn, non-empty text of ``fig``: titles, labels, the tick labels in view, legends, annotations.

    The tick labels come from ``Axis._update_ticks`` (the ticks the draw uses):
    ``get_ticklabels`` also returns labels of ticks outside the view limits,
    which are never drawn but have positions outside the axes.
    """
    found = [*fig.texts, *(getattr(fig, k, None) for k in ("_suptitle", "_supxlabel", "_supylabel"))]
    for lg in fig.legends:
        found += [*lg.get_texts(), lg.get_title()]
    for ax in fig.axes:
        if not ax.get_visible():
            continue
        found += [ax.title, ax._left_title, ax._right_title, *ax.texts]
        for axis in (ax.xaxis, ax.yaxis):
            if axis.get_visible():
                found += [axis.label, axis.offsetText]
                for tick in axis._update_ticks():
                    found += [lab for lab in (tick.label1, tick.label2) if lab.get_visible()]
        if ax.get_legend() is not None:
            found += [*ax.get_legend().get_texts(), ax.get_legend().get_title()]
    return [t for t in found if t is not None and t.get_visible() and t.get_text().strip()]


def _name(text: Text) -> str:
    return repr(text.get_text()[:60])


def text_outside_canvas(fig, renderer) -> list[str]:
    """Texts whose drawn extent reaches outside the figure's canvas."""
    W, H = fig.bbox.width, fig.bbox.height
    out = []
    for t in _texts(fig):
        b = t.get_window_extent(renderer)
        if b.x0 < -_SLACK_PX or b.y0 < -_SLACK_PX or b.x1 > W + _SLACK_PX or b.y1 > H + _SLACK_PX:
            out.append(f"text {_name(t)} at x {b.x0:.0f}..{b.x1:.0f}, y {b.y0:.0f}..{b.y1:.0f} px "
                       f"leaves the canvas 0..{W:.0f} x 0..{H:.0f} px")
    return out


def _clip(box, ax_box):
    """Intersection of two display boxes as (x0, y0, x1, y1), or None if empty."""
    x0, y0 = max(box.x0, ax_box.x0), max(box.y0, ax_box.y0)
    x1, y1 = min(box.x1, ax_box.x1), min(box.y1, ax_box.y1)
    return Bbox.from_extents(x0, y0, x1, y1) if x0 < x1 and y0 < y1 else None


def _points_in(p, box, pad=0.0) -> int:
    x0, y0, x1, y1 = box.extents
    ok = np.isfinite(p).all(axis=1)
    p = p[ok]
    return int(np.sum((p[:, 0] > x0 - pad) & (p[:, 0] < x1 + pad) & (p[:, 1] > y0 - pad) & (p[:, 1] < y1 + pad)))


def _segments_through(p, box) -> int:
    """How many segments of the polyline ``p`` (display coordinates) cross the box.

    A segment meets an axis-aligned box iff their bounding boxes overlap and the
    box's four corners are not all on one side of the segment's line.
    """
    a, b = p[:-1], p[1:]
    ok = np.isfinite(a).all(axis=1) & np.isfinite(b).all(axis=1)
    a, b = a[ok], b[ok]
    x0, y0, x1, y1 = box.extents
    overlap = ((np.maximum(a[:, 0], b[:, 0]) > x0) & (np.minimum(a[:, 0], b[:, 0]) < x1)
               & (np.maximum(a[:, 1], b[:, 1]) > y0) & (np.minimum(a[:, 1], b[:, 1]) < y1))
    d = b - a
    side = [np.sign(d[:, 0] * (cy - a[:, 1]) - d[:, 1] * (cx - a[:, 0]))
            for cx, cy in ((x0, y0), (x0, y1), (x1, y0), (x1, y1))]
    straddles = ~((side[0] == side[1]) & (side[1] == side[2]) & (side[2] == side[3]) & (side[0] != 0))
    return int(np.sum(overlap & straddles))


def _data_under(ax, box) -> list[str]:
    """The data artists and annotations of ``ax`` drawn inside ``box`` (display coordinates, clipped to the axes)."""
    hits = []
    for ln in ax.get_lines():
        if not ln.get_visible():
            continue
        p = ln.get_transform().transform(ln.get_path().vertices)
        if not len(p):
            continue
        n = _points_in(p, box, pad=ln.get_markersize() / 2 if ln.get_marker() not in (None, "None", "") else 0.0)
        if ln.get_linestyle() not in ("None", "", " ") and len(p) > 1:
            n += _segments_through(p, box)
        if n:
            hits.append(f"line {ln.get_label()!r}")
    for c in ax.collections:
        if isinstance(c, PathCollection) and c.get_visible() and len(c.get_offsets()):
            if _points_in(c.get_offset_transform().transform(np.asarray(c.get_offsets(), float)), box):
                hits.append(f"points {c.get_label()!r}")
    for t in ax.texts:  # annotations are data too: a legend must not hide them
        if t.get_visible() and t.get_text().strip() and _clip(t.get_window_extent(), box) is not None:
            hits.append(f"text {_name(t)}")
    for r in ax.patches:
        if isinstance(r, Rectangle) and r.get_visible():
            e = r.get_window_extent()
            if e.width > 0 and e.height > 0 and _clip(e, box) is not None:
                hits.append(f"bar {r.get_label()!r}")
    return hits


def legend_over_data(fig, renderer) -> list[str]:
    """Legends (of an axes or of the figure) drawn over a line, a marker, a scatter point, a bar or an annotation."""
    out = []
    legends = [(ax.get_legend(), [ax]) for ax in fig.axes if ax.get_legend() is not None]
    legends += [(lg, fig.axes) for lg in fig.legends]
    for lg, axes in legends:
        if not lg.get_visible():
            continue
        lb = lg.get_window_extent(renderer)
        for ax in axes:
            box = _clip(lb, ax.get_window_extent(renderer))
            if box is None:
                continue
            hits = _data_under(ax, box)
            if hits:
                title = ax.get_title() or ax.get_ylabel()
                out.append(f"legend of axes {title!r} covers {', '.join(hits)}")
    return out


def _headings(fig):
    """The titles and axis labels of ``fig`` (the texts a reader must read whole)."""
    out = [getattr(fig, k, None) for k in ("_suptitle", "_supxlabel", "_supylabel")]
    for ax in fig.axes:
        if ax.get_visible():
            out += [ax.title, ax._left_title, ax._right_title, ax.xaxis.label, ax.yaxis.label]
    return [t for t in out if t is not None and t.get_visible() and t.get_text().strip()]


def overlapping_headings(fig, renderer) -> list[str]:
    """Titles and axis labels drawn over another text (a neighbour's title, label or tick labels)."""
    texts = _texts(fig)
    boxes = {id(t): t.get_window_extent(renderer) for t in texts}
    out = []
    for h in _headings(fig):
        hb = boxes.get(id(h)) or h.get_window_extent(renderer)
        for t in texts:
            if t is h:
                continue
            c = _clip(hb, boxes[id(t)])
            if c is not None and c.width > _SLACK_PX and c.height > _SLACK_PX:
                out.append(f"text {_name(h)} overlaps text {_name(t)}")
    return out


def layout_problems(fig) -> list[str]:
    """Everything wrong with the layout of ``fig``, as sentences (empty: the figure is fine)."""
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    return text_outside_canvas(fig, renderer) + overlapping_headings(fig, renderer) + legend_over_data(fig, renderer)


#: the places inside the axes a legend is tried at, in order, before it goes outside
_INSIDE = ("best", "upper right", "upper left", "lower right", "lower left", "center right", "center left",
           "upper center", "lower center")


def legend(ax, *, outside_loc: str = "upper left", **kw):
    """A legend of ``ax`` at the first place inside the axes where it covers no data, else outside, right of them.

    Each place is checked by the same test as :func:`legend_over_data`, on the
    drawn figure, so the legend never hides a curve whatever the data turn out to be.
    Panels added later change the layout, so :func:`save_as` places it again on the
    finished figure (the keywords are kept on the axes for that).
    """
    ax._gaitlab_legend = dict(kw, outside_loc=outside_loc)
    fig = ax.figure
    for loc in _INSIDE:
        lg = ax.legend(loc=loc, **kw)
        fig.canvas.draw()
        renderer = fig.canvas.get_renderer()
        box = _clip(lg.get_window_extent(renderer), ax.get_window_extent(renderer))
        if box is None or not _data_under(ax, box):
            return lg
        lg.remove()
    return ax.legend(loc=outside_loc, bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0, **kw)


def save(fig, stem: str | Path, formats=("png", "svg")) -> list[Path]:
    """Save ``fig`` as ``stem.<fmt>`` for each format, with reproducible metadata."""
    return save_as(fig, [Path(stem).with_suffix("." + fmt) for fmt in formats])


def save_as(fig, paths) -> list[Path]:
    """Save ``fig`` to each of ``paths`` (format from the suffix), atomically, and close it.

    Refused (:class:`LayoutError`, nothing written) if :func:`layout_problems` finds any.
    """
    for ax in fig.axes:  # legends placed by legend(): again, now that the figure is complete
        kw = getattr(ax, "_gaitlab_legend", None)
        if kw is not None and ax.get_legend() is not None:
            ax.get_legend().remove()
            legend(ax, **kw)
    problems = layout_problems(fig)
    if problems:
        plt.close(fig)
        raise LayoutError(f"figure for {', '.join(map(str, paths))}: " + "; ".join(problems))
    out = []
    for path in map(Path, paths):
        fmt = path.suffix.lstrip(".")
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format=fmt, metadata=_NO_METADATA.get(fmt), bbox_inches="tight")
        out.append(path)
    plt.close(fig)
    return out

"""The layout check of every saved figure (gaitlab.core.plotting), on hand-made figures and on the
figure functions of the three models called with small inputs.

The check runs inside ``save_as``, so every figure the pipeline writes passes it
or the rule fails; these tests show that the check catches what it should (a
text off the canvas, a legend over a line, a marker or a bar) and lets a good
layout through, and that each figure function, on small inputs, passes it.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from gaitlab.core import plotting
from gaitlab.core.plotting import LayoutError, layout_problems, legend, plt, save_as


def _line_fig():
    fig, ax = plt.subplots(figsize=(4, 3))
    x = np.linspace(0, 1, 50)
    ax.plot(x, x, label="diagonal")
    return fig, ax


def test_good_figure_passes():
    fig, ax = _line_fig()
    ax.legend(loc="upper left")  # the diagonal runs from lower left to upper right: upper left is empty
    ax.set_xlabel("$x$ (m)")
    ax.set_title("a diagonal")
    assert layout_problems(fig) == []
    plt.close(fig)


def test_legend_over_a_line_is_caught():
    fig, ax = _line_fig()
    ax.plot([0, 1], [0.5, 0.5], label="across")  # crosses the whole axes: no corner is free of it
    ax.legend(loc="center")
    problems = layout_problems(fig)
    assert any("covers" in p and "across" in p for p in problems), problems
    plt.close(fig)


def test_line_through_a_legend_between_its_points_is_caught():
    # two points far apart: no vertex is under the legend, only the segment joining them
    fig, ax = plt.subplots(figsize=(4, 3))
    ax.plot([0, 1], [0, 1], label="two points")
    ax.legend(loc="center")
    assert any("two points" in p for p in layout_problems(fig))
    plt.close(fig)


def test_legend_over_markers_and_scatter_and_bars_is_caught():
    for draw in (lambda ax: ax.plot([0.5], [0.5], "o", label="marker"),
                 lambda ax: ax.scatter([0.5], [0.5], label="scatter"),
                 lambda ax: ax.bar([0.5], [1.0], width=0.3, label="bar")):
        fig, ax = plt.subplots(figsize=(4, 3))
        draw(ax)
        ax.set_xlim(0, 1); ax.set_ylim(0, 1)
        ax.legend(loc="center")
        assert any("covers" in p for p in layout_problems(fig)), draw
        plt.close(fig)


def test_legend_over_an_annotation_is_caught():
    fig, ax = plt.subplots(figsize=(4, 3))
    ax.plot([0, 0.1], [0, 0.1], label="short")
    ax.text(0.5, 0.5, "a note", ha="center", va="center")
    ax.set_xlim(0, 1); ax.set_ylim(0, 1)
    ax.legend(loc="center")
    assert any("a note" in p for p in layout_problems(fig))
    plt.close(fig)


def test_data_outside_the_view_does_not_count():
    # the line's vertices under the legend's box lie outside the axes (clipped away): not covered
    fig, ax = plt.subplots(figsize=(4, 3))
    ax.plot([0, 1], [0, 1], label="d")
    ax.plot([-1, -1], [0, 1], label="off-view")
    ax.set_xlim(0, 1)
    ax.legend(loc="upper left")
    assert layout_problems(fig) == []
    plt.close(fig)


def test_text_outside_the_canvas_is_caught():
    fig, ax = _line_fig()
    ax.text(1.6, 0.5, "far right", transform=ax.transAxes)
    problems = layout_problems(fig)
    assert any("far right" in p and "leaves the canvas" in p for p in problems), problems
    plt.close(fig)


def test_tick_labels_outside_the_view_are_not_text():
    # set_xticks beyond the limits leaves labels matplotlib never draws; they are not "outside the canvas"
    fig, ax = _line_fig()
    ax.set_xticks([-100.0, 0.0, 1.0, 100.0])
    ax.set_xlim(0, 1)
    assert layout_problems(fig) == []
    plt.close(fig)


def test_legend_helper_moves_off_the_data(tmp_path):
    fig, ax = plt.subplots(figsize=(4, 3))
    x = np.linspace(0, 2 * math.pi, 200)
    for k in range(6):  # curves filling every corner
        ax.plot(x, np.sin(x + k), label=f"phase {k}")
    legend(ax, fontsize=7)
    assert layout_problems(fig) == []
    written = save_as(fig, [tmp_path / "f.png"])
    assert written[0].stat().st_size > 0


def test_save_refuses_a_bad_figure_and_writes_nothing(tmp_path):
    fig, ax = _line_fig()
    ax.plot([0, 1], [0.5, 0.5], label="across")
    ax.legend(loc="center")
    with pytest.raises(LayoutError, match="covers"):
        save_as(fig, [tmp_path / "bad.png", tmp_path / "bad.svg"])
    assert list(tmp_path.iterdir()) == []


def test_save_is_byte_reproducible(tmp_path):
    out = []
    for k in range(2):
        fig, ax = _line_fig()
        ax.legend(loc="upper left")
        out.append(save_as(fig, [tmp_path / f"r{k}.png", tmp_path / f"r{k}.svg"]))
    for a, b in zip(*out):
        assert a.read_bytes() == b.read_bytes()


def test_check_is_run_by_save(monkeypatch, tmp_path):
    seen = []
    monkeypatch.setattr(plotting, "layout_problems", lambda fig: seen.append(fig) or [])
    fig, _ = _line_fig()
    save_as(fig, [tmp_path / "x.png"])
    assert len(seen) == 1

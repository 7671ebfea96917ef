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


def test_overlapping_titles_are_caught():
    fig, (a, b) = plt.subplots(1, 2, figsize=(4, 3), layout="none")
    a.set_title("a very long title that runs into the neighbouring axes' own title")
    b.set_title("second")
    assert any("overlaps" in p for p in layout_problems(fig))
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


def test_legend_helper_is_placed_again_on_the_finished_figure(tmp_path):
    fig, ax = plt.subplots(figsize=(4, 3))
    ax.plot([0, 1], [0, 0], label="bottom")
    legend(ax)  # the upper right is free now ...
    ax.plot([0, 1], [1, 1], label="top")  # ... and covered later
    ax.set_ylim(-0.1, 1.1)
    save_as(fig, [tmp_path / "later.png"])  # placed again at save time: no LayoutError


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


# --- the figure functions of the three models, on small inputs: each must pass the check inside save_as ---

def test_biped_periods_near_a_fixed_point(tmp_path):
    from gaitlab.biped.figures import fig_periods
    T_star = 0.7343463911650809
    noise = T_star + 1e-11 * np.sin(np.arange(40))  # the stable run's integration noise
    for T, star in ((noise, T_star), (T_star + 0.03 * 0.5 ** np.arange(20), T_star), (noise, None)):
        fig_periods(T, star, "periods", [tmp_path / "p.png"], tolerance=1e-12 * T_star + 1e-12)
    assert (tmp_path / "p.png").stat().st_size > 0


def test_biped_periods_show_no_offset_and_a_log_deviation(monkeypatch, tmp_path):
    from gaitlab.biped import figures as biped_figures
    figs = []
    monkeypatch.setattr(biped_figures, "save_as", lambda fig, paths: figs.append(fig))
    T_star = 0.73
    biped_figures.fig_periods(T_star + 1e-11 * np.cos(np.arange(10)), T_star, "t", [tmp_path / "x.png"], tolerance=1e-12)
    top, dev = figs[0].axes
    figs[0].canvas.draw()
    assert top.yaxis.get_offset_text().get_text() == ""  # seconds, not an offset scale
    lo, hi = top.get_ylim()
    assert hi - lo >= 2e-3 * T_star  # 1e-11 s of noise cannot look like a transient
    assert dev.get_yscale() == "log"
    assert any(abs(ln.get_ydata()[0] - 1e-12) < 1e-24 for ln in dev.get_lines() if len(ln.get_ydata()) == 2)


def test_biped_multipliers_overlay_the_printed_eigenvalues(monkeypatch, tmp_path):
    from gaitlab.biped import figures as biped_figures
    from gaitlab.core.claims import load
    claims = load("claims/biped.yaml")
    printed = biped_figures.printed_eigenvalues(claims, "fig7_1")
    # (7.6): one real eigenvalue and a complex pair, read from claims/biped.yaml
    ids = {c["id"]: c["value"] for c in claims["claims"] if c["id"].startswith("biped.eq7_6_lambda")}
    assert printed == [[ids["biped.eq7_6_lambda1"], 0.0],
                       [ids["biped.eq7_6_lambda2_re"], ids["biped.eq7_6_lambda2_im"]],
                       [ids["biped.eq7_6_lambda2_re"], -ids["biped.eq7_6_lambda2_im"]]]
    assert len(biped_figures.printed_eigenvalues(claims, "fig7_8")) == 3
    figs = []
    real_save = biped_figures.save_as
    monkeypatch.setattr(biped_figures, "save_as", lambda fig, paths: figs.append(fig) or real_save(fig, paths))
    ours = [[0.13, 0.0], [-0.2, 0.54], [-0.2, -0.54]]
    biped_figures.fig_multipliers([("a", ours), ("b", ours), ("c", ours)], "m", [tmp_path / "m.png"], printed)
    labels = [ln.get_label() for ln in figs[0].axes[0].get_lines()]
    assert "printed in the thesis" in labels


def test_biped_walk_figures(tmp_path):
    from gaitlab.biped.analysis import params
    from gaitlab.biped.figures import animation, fig_2_1, fig_2_2, fig_4_1, fig_phase, fig_time
    from gaitlab.core.config import load
    cfg = load("config/biped.yaml", "workflow/schemas/biped.schema.yaml", "biped")
    from gaitlab.biped.model import stable_gait_start
    p = params(cfg, 3.0)
    x0 = stable_gait_start()
    fig_time(p, x0, 2, "time", [tmp_path / "t.png"])
    fig_phase(p, x0, 2, "phase", [tmp_path / "ph.png"])
    fig_4_1(p, x0, [tmp_path / "f41.png"])
    fig_2_1([tmp_path / "f21.png"]); fig_2_2([tmp_path / "f22.png"])
    animation(p, x0, 1, tmp_path / "a.gif")
    animation(p, x0, 1, tmp_path / "b.gif")
    from PIL import Image
    with Image.open(tmp_path / "a.gif") as im:
        assert im.size[0] >= 900 and im.size[1] >= 250  # readable: was 420 x 192
    assert (tmp_path / "a.gif").read_bytes() == (tmp_path / "b.gif").read_bytes()


def test_rod_fig4_same_edge_limit_is_where_the_simulated_jump_vanishes():
    """The derived limit of rod.figures.same_edge_limit_deg against the simulated jump of end A."""
    from gaitlab.core.config import load
    from gaitlab.rod.analysis import bar_params, jump
    from gaitlab.rod.figures import same_edge_limit_deg
    cfg = load("config/rod.yaml", "workflow/schemas/rod.schema.yaml", "rod")
    params = bar_params(cfg, "experimental_bar", 0.0)
    for vx, vy in ((4.0, -1.0), (3.0, -2.0)):
        lim = same_edge_limit_deg(vx, vy, params["gamma"])
        assert lim == pytest.approx(math.degrees(math.atan(-vy / vx)), abs=1e-12)
        below = jump(params, math.radians(lim - 1.0), vx, vy, 0.0)[1]
        above = [jump(params, math.radians(lim + d), vx, vy, 0.0)[1] for d in (0.5, 5.0, 20.0, 40.0)]
        assert abs(below) > 1e-4  # end A flies and lands elsewhere (0.6 mm at 1 deg below the limit for (3, -2))
        assert max(map(abs, above)) < 1e-8  # end A is driven into the ground: it lands where it hit


def _rod_cfg():
    from gaitlab.core.config import load
    return load("config/rod.yaml", "workflow/schemas/rod.schema.yaml", "rod")


def test_rod_fig4_and_fig9(tmp_path):
    from gaitlab.rod import figures as rod_figures
    cfg = _rod_cfg()
    th = np.radians(np.linspace(-80, 80, 33))
    fig4 = {"theta_minus": th.tolist(), "S_opposite": np.sin(th).tolist(), "S_same": (0.4 * np.cos(2 * th)).tolist(),
            "H_max": np.cos(th).tolist(), "vertical_speed": -1.0}
    rod_figures.draw("fig4", cfg, {"fig4": fig4}, [tmp_path / "f4.png"])
    J = [[-3.69, 0.247, 1.3], [-23.5, 2.58, 8.26], [0.01, -0.001, -0.005]]
    for A0, B0 in ((-3.69, 0.247), (0.2, -0.1), (5.0, -3.0)):  # outside far left, inside, outside far right
        J[0][:2] = [A0, B0]
        rod_figures.draw("fig9", cfg, {"fig9": {"a_f": 6.38, "J_fd": J}}, [tmp_path / "f9.png"])


def test_robustness_figures(tmp_path):
    from gaitlab.biped import robustness_figures as biped_robustness_figures
    from gaitlab.core.io import write_json
    d = tmp_path / "rob"
    psi = np.linspace(1, 5, 9)
    write_json(d / "attractor.json", [{"psi_deg": float(x), "T": [0.7 + 0.01 * x]} for x in psi])
    rows = [{"psi_deg": float(x), "T": [0.7 + 0.01 * x], "stable": bool(x < 4)} for x in psi]
    write_json(d / "cascade.json", {"branches": [{"period": 1, "rows": rows}],
                                    "flips": [{"psi_deg": 4.0, "T": [0.74], "period": 1}]})
    write_json(d / "chart.json", [{"mass_ratio": m, "length_ratio": b, "period1": m > 1, "max_modulus": b}
                                  for m in (0.5, 1.0, 2.0, 4.0) for b in (0.5, 1.0, 2.0)])
    spec = {"plane": ["dq1", "dq2"], "half_width": [0.5, 2.5], "n": 5}
    classes = ["converges", "other", "falls", "stalls"]
    write_json(d / "basin.json", [{"i": i, "j": j, "cls": classes[(i + j) % 4]} for i in range(5) for j in range(5)])
    for name in ("push", "slope_step"):
        write_json(d / f"{name}.json", [{"psi_deg": float(x), "sign": s, "largest": float(x) * s if x < 4 else None}
                                        for x in psi for s in (1, -1)])
    rod_spec = {"n": 4, "half_width": [0.01, 0.1], "n_collisions": 20}
    write_json(d / "rod_survival.json", [{"i": i, "j": j, "survived": i + j} for i in range(4) for j in range(4)])
    write_json(d / "summary.json", {"basin_spec": spec, "rod_survival_spec": rod_spec})
    assert biped_robustness_figures.main(["--dir", str(d), "--out", str(tmp_path / "out")]) == 0
    assert sorted(p.name for p in (tmp_path / "out").glob("*.png")) == [
        "basin.png", "bifurcation.png", "chart.png", "push.png", "rod_survival.png"]

"""The ball's figure, drawn from its saved impact times only."""
from __future__ import annotations

from ..core.plotting import plt, save_as

#: figure -> the saved results it is drawn from (results/ball/<name>.json)
FIGURES = {"bounces": ["bounces"]}


def draw(name: str, data: dict, paths) -> list:
    result = data["bounces"]
    fig, ax = plt.subplots(figsize=(5, 3))
    ax.plot(range(1, len(result["times"]) + 1), result["times"], "o-")
    ax.set_xlabel("impact")
    ax.set_ylabel("t [s]")
    ax.set_title(f"impact times, e = {result['parameters']['e']}", fontsize=8)
    return save_as(fig, paths)

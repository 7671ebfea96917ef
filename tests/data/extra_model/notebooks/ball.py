# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # The bouncing ball
#
# Energy is conserved in flight, and an impact scales the speed by $e$, so the
# flight between impacts $k$ and $k+1$ lasts $2 e^k u / g$.

# %%
import sympy as sp

from gaitlab.ball import model as ball_model
from gaitlab.core.config import load

model = ball_model.build_model()
cfg = load("results/ball/config.yaml", "workflow/schemas/ball.schema.yaml", "ball")
flow = model.flows[0].rhs
energy = model.outputs[0].expr
assert sp.simplify(sp.diff(energy, ball_model.y) * flow[0] + sp.diff(energy, ball_model.v) * flow[1]) == 0
[(s.name, s.unit) for s in model.states], cfg["bounces"]

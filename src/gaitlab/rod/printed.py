"""The closed forms the paper prints, typed in: comparison targets only.

Nothing in the library computes with these; the notebook and tests/test_rod_derivation.py
compare each with the step of :mod:`.derivation` that derives it.  The fixed point (19)-(22)
and a_f are also claims (claims/rod.yaml, ``printed:``); a test checks that both agree.
Where the OCR of the paper is garbled the form was read from the equation's neighbours.
"""
from __future__ import annotations

import sympy as sp

from . import model as rod_model
from .derivation import dtheta_k, theta_k, theta_k1, x_t, xdot_k, ydot_k
from .model import I, M, e, g, gamma, l

_tan = sp.tan(gamma)

#: (3), at an end-A collision in the model's variables
EQ3 = (M * l * (rod_model.dx * sp.cos(rod_model.theta + gamma) - rod_model.dy * sp.sin(rod_model.theta + gamma))
       + I * rod_model.dtheta) / (M * l**2 + I)
EQ6 = ydot_k / xdot_k * x_t - g * x_t**2 / (2 * xdot_k**2)
EQ8 = 2 * xdot_k * (ydot_k + xdot_k * _tan) / g
EQ9 = 2 * (ydot_k + xdot_k * _tan) / g
EQ11 = -ydot_k - 2 * xdot_k * _tan
#: (15): ydot-_{k+1} = -ydot+_k / e
EQ15 = -ydot_k / e
#: (16): Ldot+_k = ydot+_k
EQ16 = ydot_k
EQ17 = 2 * e * _tan / (1 - e) * xdot_k
#: (18), its second line: pi = 2 thetadot+ (ydot+ + xdot+ tan gamma) / g
EQ18 = 2 * dtheta_k * (ydot_k + xdot_k * _tan) / g
EQ19 = -gamma
EQ20 = sp.sqrt((1 - e) * sp.pi * g / (2 * (1 + e) * l * _tan))
EQ21 = sp.sqrt(2 * e**2 * sp.pi * l * g * _tan / ((1 + e) * (1 - e)))
EQ22 = sp.sqrt((1 - e) * sp.pi * l * g / ((1 + e) * sp.sin(2 * gamma)))
A_F = M * l * sp.pi * g / (M * l**2 + I) * sp.sqrt(2 * (1 + e) * l * _tan / ((1 - e) * sp.pi * g))
EQ33 = (theta_k1 - theta_k + sp.pi) / dtheta_k
_cos_k, _sin_k = sp.cos(theta_k + gamma), sp.sin(theta_k + gamma)
_cos_k1, _sin_k1 = sp.cos(theta_k1 + gamma), sp.sin(theta_k1 + gamma)
EQ38 = (M * l**2 * dtheta_k * _cos_k * _cos_k1 / (M * l**2 + I) + M * l**2 * dtheta_k * _sin_k * _sin_k1 / (M * l**2 + I)
        + M * l * g * (theta_k1 - theta_k + sp.pi) * _sin_k1 / (dtheta_k * (M * l**2 + I)) + I * dtheta_k / (M * l**2 + I))


def stability_conditions(A, B, a_f) -> list[sp.Rel]:
    """(30)-(32) on A = d theta_{k+1}/d theta_k and B = d theta_{k+1}/d thetadot_k."""
    return [A < 1, a_f * B < 0, -a_f * B - 2 * A < 2]

"""Display of a derived result as an equation labelled with the thesis' number.

The biped notebooks show each step of the derivation as ``lhs = rhs  (3.5)``,
rendered as math (IPython's ``Math``: the ``text/latex`` output that the HTML
export and JupyterLab typeset); ``\\tag`` puts the thesis' number where a
reader looks for it.
"""
from __future__ import annotations

import sympy as sp


def labelled(tag: str, lhs, rhs, relation: str = "="):
    """``lhs = rhs`` with the equation number ``tag`` (e.g. "3.5"); either side may be a LaTeX string."""
    from IPython.display import Math  # only the notebooks display: IPython is theirs, not the library's
    left, right = (side if isinstance(side, str) else sp.latex(side) for side in (lhs, rhs))
    return Math(rf"{left} {relation} {right} \tag{{{tag}}}" if tag else rf"{left} {relation} {right}")

"""Display of a derived result as an equation labelled with the thesis' number.

The biped notebooks show each step of the derivation as ``lhs = rhs  (3.5)``,
rendered as math (IPython's ``Math``: the ``text/latex`` output that the HTML
export and JupyterLab typeset); ``\\tag`` puts the thesis' number where a
reader looks for it.
"""
from __future__ import annotations

import sympy as sp


def labelled(tag: str, lhs, rhs, relation: str = "="):
    """``lhs = rhs`` with the equation number ``tag`` (e.g. "3.5"); lhs may be a LaTeX string."""
    from IPython.display import Math  # only the notebooks display: IPython is theirs, not the library's
    left = lhs if isinstance(lhs, str) else sp.latex(lhs)
    return Math(rf"{left} {relation} {sp.latex(rhs)} \tag{{{tag}}}")

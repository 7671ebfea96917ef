"""Display of a derived result as an equation labelled with the paper's number.

Every notebook shows each step of a derivation as ``lhs = rhs  (3.5)``, rendered as
math (IPython's ``Math``: the ``text/latex`` output that the HTML export and
JupyterLab typeset); ``\\tag`` puts the paper's number where a reader looks for it.
"""
from __future__ import annotations

import sympy as sp


def _tex(side) -> str:
    return side if isinstance(side, str) else sp.latex(side)


def labelled(tag: str, lhs, rhs=None, relation: str = "="):
    """``lhs = rhs`` with the equation number ``tag`` (e.g. "3.5"; "" for none); either side may be a
    LaTeX string.  Without ``rhs``, ``lhs`` is the whole statement (a sympy relation or a string)."""
    from IPython.display import Math  # only the notebooks display: IPython is theirs, not the library's
    body = _tex(lhs) if rhs is None else f"{_tex(lhs)} {relation} {_tex(rhs)}"
    return Math(rf"{body} \tag{{{tag}}}" if tag else body)

"""The default gait search over 22 parameter sets (issue 12 item 4): it finds the gait, says how,
and every gait it finds is periodic in the full simulation of the HybridModel (independent of
the search's own residual, which lives in the reduced VHC problem)."""
from __future__ import annotations

import numpy as np
import pytest

from gaitlab.biped import returnmap as biped_returnmap
from gaitlab.biped.fast import Biped
from gaitlab.biped.search import GRID, Problem1, default_search, grid_label, grid_params, newton
from gaitlab.core.status import Status

PATHS = {"newton-broyden", "levenberg-marquardt", "nelder-mead+newton"}


def _y(gait: dict) -> np.ndarray:
    return biped_returnmap.read([gait["a"], gait["e"], gait["b"], gait["f"]])


@pytest.mark.parametrize("row", GRID, ids=[grid_label(r) for r in GRID])
def test_default_search_finds_a_gait_periodic_in_the_full_simulation(row):
    p = grid_params(row)
    res = default_search(p)
    assert res.success, res.message
    assert res.method in PATHS and res.message == Status.CONVERGED and res.residual <= 1e-10
    # the full hybrid model, reference simulator: one step from x+ lands on x+ again
    y = _y(res.gait)
    y1, ev, _ = biped_returnmap.core_map(Biped(*p), "python").step(y)
    assert ev.name == "heel_strike"
    assert np.max(np.abs(y1 - y)) < 1e-8, (row, y1 - y)


def test_the_old_stall_ends_at_once_and_the_chain_rescues_it():
    """a = b = 0.65 from (7.2): the fresh Jacobian's step and half step fail.  The old search
    discarded the fresh Jacobian and recomputed it 30 times; now Newton backtracks to 1e-4 and,
    a few iterations on, stops (STALLED, or SINGULAR when a difference column leaves Problem 1's
    domain), and the default search goes on to Levenberg-Marquardt."""
    p = grid_params({"a": 0.65, "b": 0.65})
    alone = newton(Problem1(p, 2), [0.20, -1.0])
    assert alone.status in (Status.STALLED, Status.SINGULAR) and not alone.success and alone.iterations < 30
    res = default_search(p)
    assert res.success and res.method == "levenberg-marquardt"


def test_no_gait_found_is_a_status_with_the_residual():
    # a light hip (2 kg): (7.2) has no real root of (5.13), every method stops at once
    p = grid_params({"mH": 2.0})
    res = default_search(p)
    assert not res.success and res.status == Status.NO_GAIT and res.residual == np.inf
    assert res.message.startswith("no_gait_found: best residual inf") and "nelder-mead: non_finite" in res.message
    # a budget too small (Newton alone where it stalls): the best residual, finite
    res = default_search(grid_params({"a": 0.65, "b": 0.65}), chain=("newton-broyden",))
    assert not res.success and res.status == Status.NO_GAIT
    assert any(f"newton-broyden: {s} (" in res.message for s in (Status.STALLED, Status.SINGULAR))
    assert 1e-10 < res.residual < 1.0

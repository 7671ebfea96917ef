"""One vocabulary of outcomes for simulators, the C API, solvers, basins and searches.

``Status`` is a ``StrEnum``: a member *is* its string (``Status.OK == "ok"``), so
it is written to JSON, compared with and formatted exactly like the bare strings it
replaces, and saved results keep their bytes.  Every outcome has one spelling here
and one sentence in :data:`DESCRIPTION`, which reports and figure captions use.
"""
from __future__ import annotations

from enum import StrEnum


class Status(StrEnum):
    # --- simulation (Python reference and C engine)
    OK = "ok"  # reached t_end
    MAX_EVENTS = "max_events"  # stopped after the requested number of events
    TERMINAL = "terminal"  # a terminal event (a fall) fired
    NO_EVENT = "no_event"  # no event within max_interval of the last one
    INVALID_RESET = "invalid_reset"  # a reset left an active indicator <= 0
    SOLVER_FAILED = "solver_failed"  # the integrator gave up (step size underflow, non-finite state)
    # --- equation solvers and searches
    CONVERGED = "converged"
    NOT_CONVERGED = "not_converged"  # the iteration budget ran out
    STALLED = "stalled"  # no step along the (fresh) Newton direction reduces the residual
    SINGULAR = "singular"  # the Jacobian could not be solved with
    NON_FINITE = "non_finite"  # the residual is not finite at the start
    NO_GAIT = "no_gait_found"  # every method of a search failed
    # --- basins (a start's fate on a return map)
    CONTRACTED = "contracted"
    DIVERGING = "diverging"
    NO_CONTRACTION = "no_contraction"
    FALL = "fall"
    INVALID_START = "invalid_start"
    IRREGULAR_HOP = "irregular_hop"
    STANCE_INVALID = "stance_invalid"


#: one sentence per status, for reports and captions
DESCRIPTION = {
    Status.OK: "reached the end time",
    Status.MAX_EVENTS: "stopped after the requested number of events",
    Status.TERMINAL: "a terminal event (a fall) fired",
    Status.NO_EVENT: "no event within the allowed interval",
    Status.INVALID_RESET: "an event indicator is <= 0 right after a reset",
    Status.SOLVER_FAILED: "integrator failure",
    Status.CONVERGED: "converged to the tolerance",
    Status.NOT_CONVERGED: "iteration budget exhausted above the tolerance",
    Status.STALLED: "no step along a fresh Newton direction reduces the residual",
    Status.SINGULAR: "singular Jacobian",
    Status.NON_FINITE: "the residual is not finite at the start",
    Status.NO_GAIT: "no gait found: every search method failed",
    Status.CONTRACTED: "converged: the Lyapunov level fell to q V0",
    Status.DIVERGING: "Lyapunov level above growth x V0 (or the state is no longer finite)",
    Status.NO_CONTRACTION: "no contraction to q V0 within the horizon",
    Status.FALL: "falls",
    Status.INVALID_START: "the start is not a valid state",
    Status.IRREGULAR_HOP: "a hop without the apex, touch-down, bottom, lift-off sequence",
    Status.STANCE_INVALID: "the approximate stance map is undefined",
}
assert set(DESCRIPTION) == set(Status), "every Status needs its description"


def status(value: str | int | Status) -> Status:
    """The Status of a string (or of a C API code), with a clear error for anything else."""
    if isinstance(value, int) and not isinstance(value, bool):
        if value not in C_CODES:
            raise ValueError(f"C status code {value!r} is not one of {sorted(C_CODES)}")
        return C_CODES[value]
    try:
        return Status(value)
    except ValueError:
        raise ValueError(f"status {value!r} is not one of {[s.value for s in Status]}") from None


#: the codes gl_simulate writes to its ``status`` argument (GL_OK, GL_MAX_EVENTS, GL_TERMINAL)
C_CODES = {0: Status.OK, 1: Status.MAX_EVENTS, 2: Status.TERMINAL}

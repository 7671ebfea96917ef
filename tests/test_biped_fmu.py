"""The biped FMU against the Python reference from the two scenarios of issue 3 (stable gait, perturbed start (7.7))."""
from __future__ import annotations

import pytest

from gaitlab.biped.model import build_model, fmu_scenarios
from gaitlab.fmi.build import cached_fmu
from gaitlab.fmi.crosscheck import compare, output_interval, reference_events, run_fmpy


@pytest.mark.parametrize("scenario", ["stable", "perturbed"])
@pytest.mark.parametrize("interface", ["me", "cs"])
def test_biped_fmu_step_times_match_python(scenario, interface):
    model = build_model()
    sc = fmu_scenarios()[scenario]
    fmu = cached_fmu(model, 2)
    ref = reference_events(model, sc)
    got = run_fmpy(model, sc, fmu, interface, output_interval(ref, float(sc["stop_time"])))
    c = compare(model, ref, got, "fmpy", interface, 2, int(sc["min_events"]))
    assert c.passed, c.message
    assert c.n_compared >= 20
    # heel strikes to 1e-7 s (ME) / 1e-8 s (CS): the tolerances of gaitlab.fmi.crosscheck
    assert c.max_dt <= c.time_tol

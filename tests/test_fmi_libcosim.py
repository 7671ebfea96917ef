"""libcosim (OSP's co-simulation master, C++ on the FMI Library; from the lock as
libcosimpy) runs every FMI 2.0 Co-Simulation FMU; event times and post-event
states match the Python reference within the stated tolerances
(gaitlab.fmi.crosscheck.TOLERANCES), and a wrong FMU fails the comparison."""
import dataclasses

import pytest

from gaitlab.fmi.build import cached_fmu
from gaitlab.fmi.crosscheck import TOLERANCES
from gaitlab.fmi.libcosim import NS, crosscheck_libcosim, run_libcosim, step_grid
from gaitlab.fmi.registry import available_models, load_model, scenario


@pytest.mark.parametrize("name", ["ball", *available_models()])
def test_libcosim_matches_reference(name):
    model = load_model(name)
    results = crosscheck_libcosim(name, {v: cached_fmu(model, v) for v in (2, 3)})
    assert [(r.fmi_version, r.interface) for r in results] == [(2, "cs")]  # FMI 3.0 is not libcosim's
    (r,) = results
    assert r.passed, r.message
    assert r.n_compared == r.n_reference >= scenario(name)["min_events"]
    assert r.max_dt <= TOLERANCES[("libcosim", "cs")][0]


def test_libcosim_detects_a_wrong_fmu():
    """An FMU with another restitution than the reference fails the comparison."""
    from gaitlab.fmi.examples import build_model
    model = build_model()
    e = model.parameter("e")
    wrong = dataclasses.replace(model, parameters=[dataclasses.replace(e, default=0.75) if q is e else q
                                                   for q in model.parameters])
    (r,) = crosscheck_libcosim("ball", {2: cached_fmu(wrong, 2)})
    assert not r.passed


def test_libcosim_refuses_fmi3_before_loading_it():
    """libcosim would crash on an FMI 3.0 FMU: it must be refused with a message instead."""
    fmu = cached_fmu(load_model("ball"), 3)
    with pytest.raises(ValueError, match="FMI 2.0 FMUs only.*FMI 3.0"):
        run_libcosim(fmu, {}, 1.0, 0.01, ["event_count"])


def test_libcosim_names_an_unknown_variable():
    fmu = cached_fmu(load_model("ball"), 2)
    with pytest.raises(KeyError, match="no_such_variable"):
        run_libcosim(fmu, {"no_such_variable": 1.0}, 1.0, 0.01, ["event_count"])


@pytest.mark.parametrize("stop, interval", [(2.0, 0.006), (6.0, 1e-3), (3.0, 0.0123), (0.5, 1.0), (1.7, 3e-4)])
def test_step_grid_lands_on_the_stop_time(stop, interval):
    step, n = step_grid(stop, interval)
    assert step * n == round(stop * NS)  # whole nanoseconds, ending exactly at stop
    assert step <= interval * NS + 1  # never coarser than asked (at most the rounding of one ns)


def test_step_grid_refuses_nonpositive_values():
    with pytest.raises(ValueError, match="must be > 0"):
        step_grid(1.0, 0.0)

"""The hopper FMU's start-value files (fmu/hopper_<gait>.ssv) put it on each of the four gaits.

Each file is generated here as the pipeline's rule does (gaitlab.hopper.startvalues), from a
fixed point found independently of the pipeline's saved runs (Newton on the compiled C
return map), read back by fmpy's SSP reader (validated against the SSP schema), and run in
the FMU by fmpy (Co-Simulation: the FMU's own integrator, not the engine that found the
fixed point): one hop later the FMU lifts off at the state it started from.
"""
from __future__ import annotations

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.ssp.ssd import read_ssv

from gaitlab.core.config import load as load_config
from gaitlab.fmi.build import cached_fmu
from gaitlab.hopper import analysis as hopper_analysis
from gaitlab.hopper import model as hopper_model
from gaitlab.hopper.gaits import GAITS
from gaitlab.hopper.poincare import FullHopper
from gaitlab.hopper.startvalues import ssv_text, start_values

# the state after a lift-off, which a fixed point repeats (x advances by a stride; the controller's
# timers restart): the tolerance is the FMU integrator's and event location's (tolerance 1e-10), with margin
RETURNING = ("y", "th1", "th2", "d", "dx", "dy", "dth1", "dth2", "dd")
TOL = 1e-6


@pytest.fixture(scope="module")
def gait_starts(tmp_path_factory):
    """gait -> (its .ssv file, its fixed point run), from Table 2's inverse problem as the gait rule uses it."""
    cfg = load_config("config/hopper.yaml", "workflow/schemas/hopper.schema.yaml", "hopper")
    t2 = hopper_analysis.table2(cfg, "claims/hopper.yaml")
    out = {}
    folder = tmp_path_factory.mktemp("ssv")
    for gait in GAITS:
        Ks, Kf, _, cs = hopper_analysis.published_gait(cfg, gait)
        inv = t2[gait]["inverse"]
        params = hopper_analysis.full_params(cfg, Ks, Kf, np.array(inv["c_f"]), cs, inv["dd0"])
        fh = FullHopper(params, engine="c")
        z_star, _ = fh.fixed_point(hopper_analysis.section_z(inv["x"], inv["dy"]), h=1e-6)
        run = dict(gait=gait, params=params, z_star=z_star)
        path = folder / f"hopper_{gait}.ssv"
        path.write_text(ssv_text(gait, start_values(run)))
        out[gait] = (path, run)
    return out


def _read(path) -> dict:
    cast = {"Real": float, "Integer": int}
    return {p.name: cast[p.type](p.value) for p in read_ssv(str(path), validate=True).parameters}


@pytest.mark.parametrize("fmi_version", [2, 3])
@pytest.mark.parametrize("gait", GAITS)
def test_start_values_return_to_the_fixed_point_after_one_hop(gait_starts, gait, fmi_version):
    path, run = gait_starts[gait]
    start = _read(path)
    fmu = cached_fmu(hopper_model.build_model(), fmi_version)
    outputs = ["event_count", "hops", *[f"{k}_after_last_event" for k in RETURNING], "x_after_last_event"]
    res = simulate_fmu(str(fmu), fmi_type="CoSimulation", start_values=start, stop_time=0.6, output_interval=1e-3,
                       output=outputs)
    events = res["event_count"]
    one_hop = np.nonzero(events == 4)[0]  # apex, touch-down, bottom, lift-off
    assert len(one_hop), f"{gait}: the FMU made events {sorted(set(events.tolist()))} in 0.6 s, never exactly 4"
    row = res[one_hop[0]]
    assert row["hops"] == start["hops"] + 1
    for k in RETURNING:
        assert abs(row[f"{k}_after_last_event"] - start[k]) < TOL, (gait, k, row[f"{k}_after_last_event"], start[k])
    stride = row["x_after_last_event"] - start["x"]
    assert (abs(stride) < TOL) if gait == "hold" else (stride > 0.01), (gait, stride)  # in place, or forward


def test_start_values_are_every_settable_variable_and_read_back_exactly(gait_starts):
    from gaitlab.fmi.variables import fmu_variables

    settable = [v.name for v in fmu_variables(hopper_model.build_model()) if v.initial == "exact"]
    for gait, (path, run) in gait_starts.items():
        start = _read(path)
        assert list(start) == settable
        assert start == start_values(run, engine="c")  # repr of a double reads back to the same double
        for k, v in run["params"].items():
            assert start[k] == v, (gait, k)
        assert start["mode"] == hopper_model.FLIGHT_UP and start["th1"] == run["z_star"][0]


def test_a_wrong_gait_is_refused_before_any_work(tmp_path):
    with pytest.raises(ValueError, match="unknown gait 'trot'.*valid gaits"):
        ssv_text("trot", {})

"""fmi-cross-check artefacts: the layout, and the reference CSV (from the Python
simulator) reproduced by the FMU run with the .opt settings; the FMU README's
variable table lists every FMU variable."""
import csv

import numpy as np
import pytest
import fmpy

from gaitlab.fmi.artefacts import artefact_files, sensitivity, write_artefacts
from gaitlab.fmi.build import cached_fmu
from gaitlab.fmi.readme import render
from gaitlab.fmi.registry import load_model
from gaitlab.fmi.variables import fmu_variables


def test_cross_check_layout_and_reference(tmp_path):
    model = load_model("ball")
    fmus = {v: cached_fmu(model, v) for v in (2, 3)}
    written = write_artefacts("ball", fmus, tmp_path)
    assert sorted(written) == sorted(artefact_files(tmp_path, "ball"))
    d = tmp_path / "fmus/2.0/cs/linux64/gaitlab"
    (ref_csv,) = d.glob("*/Ball/Ball_ref.csv")
    opt = dict(line.split(",") for line in (ref_csv.parent / "Ball_ref.opt").read_text().splitlines())
    assert set(opt) == {"StartTime", "StopTime", "StepSize", "RelTol"}
    with open(ref_csv) as fh:
        rows = list(csv.reader(fh))
    header, table = rows[0], np.array(rows[1:], dtype=float)
    assert header[0] == "time"
    assert header[1:] == [v.name for v in fmu_variables(model) if v.causality == "output"]
    res = fmpy.simulate_fmu(str(ref_csv.parent / "Ball.fmu"), fmi_type="CoSimulation",
                            stop_time=float(opt["StopTime"]), output_interval=float(opt["StepSize"]),
                            relative_tolerance=float(opt["RelTol"]), output=["n", "dn", "bounces"])
    n = min(len(res), len(table))
    for col in ("n", "dn", "bounces"):
        assert np.max(np.abs(res[col][:n] - table[:n, header.index(col)])) < 1e-6


def test_readme_lists_every_variable():
    text = render(["ball"])
    for v in fmu_variables(load_model("ball")):
        assert f"| `{v.name}` |" in text
    assert "fmi-sim" in text and "CVode" in text


def test_cross_check_readme_states_the_sensitivity_and_the_tolerance(tmp_path):
    model = load_model("ball")
    written = write_artefacts("ball", {v: cached_fmu(model, v) for v in (2, 3)}, tmp_path)
    readmes = [p for p in written if p.name == "README.md"]
    assert len(readmes) == 4  # FMI 2.0 and 3.0, ME and CS
    text = readmes[0].read_text()
    sens = sensitivity("ball")
    assert f"about {sens['growth']:.2g} per event" in text and "tolerance a correct importer should meet" in text
    measured = float(text.split("reproduces every column of the CSV to ")[1].split(" ")[0])
    assert measured < 1e-6  # the FMU's own CS against the reference (the same bound as the layout test)


def test_sensitivity_is_linear_in_the_perturbation():
    """Second measurement: twice the perturbation gives twice the event-time changes and the same growth."""
    a, b = sensitivity("ball", 1e-9), sensitivity("ball", 2e-9)
    assert b["first_dt"] / a["first_dt"] == pytest.approx(2.0, rel=1e-3)
    assert b["last_dt"] / a["last_dt"] == pytest.approx(2.0, rel=1e-2)
    assert b["growth"] == pytest.approx(a["growth"], rel=1e-3)

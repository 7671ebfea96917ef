"""fmpy simulates every FMU (FMI 2.0 and 3.0, ME with CVode and CS with our
solver); event times and post-event states match the Python reference within
the stated tolerances (gaitlab.fmi.crosscheck.TOLERANCES)."""
import json

import pytest

from gaitlab.fmi.build import cached_fmu
from gaitlab.fmi.crosscheck import crosscheck_fmpy, write_report
from gaitlab.fmi.registry import available_models, load_model, scenario

MODELS = ["ball", *available_models()]


@pytest.mark.parametrize("name", MODELS)
def test_fmpy_matches_reference(name, tmp_path):
    model = load_model(name)
    fmus = {v: cached_fmu(model, v) for v in (2, 3)}
    results = crosscheck_fmpy(name, fmus)
    assert len(results) == 4
    for r in results:
        assert r.passed, f"{r.importer} FMI{r.fmi_version} {r.interface}: {r.message}"
        assert r.n_compared >= scenario(name)["min_events"]
    write_report(name, results, tmp_path / "x.json", tmp_path / "x.md")
    data = json.loads((tmp_path / "x.json").read_text())
    assert data["passed"] and len(data["comparisons"]) == 4
    assert "| fmpy | 3.0 | CS |" in (tmp_path / "x.md").read_text()


def test_crosscheck_detects_a_wrong_fmu():
    """An FMU with another restitution than the reference fails the comparison."""
    import dataclasses

    from gaitlab.fmi.examples import build_model
    model = build_model()
    e = model.parameter("e")
    wrong = dataclasses.replace(model, parameters=[dataclasses.replace(e, default=0.75) if q is e else q
                                                   for q in model.parameters])
    fmu = cached_fmu(wrong, 2)
    results = crosscheck_fmpy("ball", {2: fmu})
    assert not any(r.passed for r in results)

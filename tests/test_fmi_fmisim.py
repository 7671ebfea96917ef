"""The independent importer fmi-sim (Rust) runs every FMU, FMI 2.0 and 3.0,
ME and CS, and matches the Python reference within the stated tolerances.
fmi-sim is installed by scripts/install_fmi_sim.sh (idempotent; a cargo build
the first time)."""

import pytest

from gaitlab.fmi.build import cached_fmu
from gaitlab.fmi.fmisim import crosscheck_fmisim
from gaitlab.fmi.registry import available_models, load_model, scenario

pytestmark = [pytest.mark.slow, pytest.mark.usefixtures("fmisim_installed")]


@pytest.mark.parametrize("name", ["ball", *available_models()])
def test_fmisim_matches_reference(name):
    model = load_model(name)
    results = crosscheck_fmisim(name, {v: cached_fmu(model, v) for v in (2, 3)})
    assert {(r.fmi_version, r.interface) for r in results} == {(2, "me"), (2, "cs"), (3, "me"), (3, "cs")}
    for r in results:
        assert r.passed, f"fmi-sim FMI{r.fmi_version} {r.interface}: {r.message}"
        assert r.n_fmu >= scenario(name)["min_events"]

"""Both validators (fmpy and fmu-manipulation-toolbox's fmutool -check) find no
problem in any FMU, FMI 2.0 and 3.0; and they do find a planted one."""
import zipfile

import pytest

from gaitlab.fmi.build import cached_fmu
from gaitlab.fmi.registry import available_models, load_model
from gaitlab.fmi.validate import fmpy_problems, fmutool_problems

MODELS = ["ball", *available_models()]


@pytest.mark.parametrize("version", [2, 3])
@pytest.mark.parametrize("name", MODELS)
def test_validators_report_no_problems(name, version):
    fmu = cached_fmu(load_model(name), version)
    assert fmpy_problems(fmu) == []
    assert fmutool_problems(fmu) == []


def test_validators_catch_a_broken_description(tmp_path):
    good = cached_fmu(load_model("ball"), 2)
    bad = tmp_path / "Broken.fmu"
    with zipfile.ZipFile(good) as zin, zipfile.ZipFile(bad, "w") as zout:
        for item in zin.infolist():
            data = zin.read(item.filename)
            if item.filename == "modelDescription.xml":
                # two variables called e
                assert b'name="c" valueReference="5"' in data
                data = data.replace(b'name="c" valueReference="5"', b'name="e" valueReference="5"')
            zout.writestr(item, data)
    assert any("not unique" in p for p in fmpy_problems(bad))
    assert any("used by several variables" in p for p in fmutool_problems(bad))

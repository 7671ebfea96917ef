"""The ``gaitlab`` command line: verbs, refusals (one line, exit 2, before any work), outputs checked by a second method."""
import csv
import subprocess
import sys
import zipfile

import numpy as np
import pytest

from gaitlab.cli import main
from gaitlab.models import REGISTRY


def run(capsys, *argv):
    rc = main(list(argv))
    out, err = capsys.readouterr()
    return rc, out, err


def test_help_lists_models_and_verbs(capsys):
    with pytest.raises(SystemExit) as info:
        main(["--help"])
    assert info.value.code == 0
    out = capsys.readouterr().out
    for word in [*REGISTRY, "gait", "simulate", "fmu", "validate", "params", "models", "schema"]:
        assert word in out


@pytest.mark.parametrize("argv,expected", [
    (["gait", "rodd"], "invalid choice: 'rodd'"),
    (["gait", "rod", "--set", "mass=1"], "rod parameter 'mass' is unknown; known: M, I, L, e, gamma, g"),
    (["gait", "rod", "--set", "e=1"], "rod parameter e = 1.0 is outside its valid range (0.0, 1.0)"),
    (["gait", "rod", "--set", "M=2e6 g"], "rod parameter M = 2000.0 kg is outside its valid range (0.0, 1000.0]"),
    (["gait", "rod", "--set", "M=3 m"], "rod parameter M = '3 m': unit 'm'"),
    (["gait", "rod", "--set", "M=heavy"], "rod parameter M = 'heavy' is not a number"),
    (["gait", "rod", "--set", "M=nan"], "is not a number"),
    (["gait", "rod", "--set", "M"], "rod parameter 'M': expected NAME=VALUE"),
    (["simulate", "rod", "--events", "0", "--out", "x.csv"], "--events = 0 is outside its valid range [1, inf)"),
    (["simulate", "rod", "--events", "3", "--out", "x.csv", "--start", "thetaa=1"], "rod state 'thetaa' is unknown"),
    (["simulate", "rod", "--out", "x.csv"], "the following arguments are required: --events"),
    (["simulate", "rod", "--events", "three", "--out", "x.csv"], "invalid int value: 'three'"),
    (["fmu", "rod", "--out", "Rod.zip"], "an FMU file name ends in .fmu"),
    (["validate", "no/such.yaml", "--model", "rod"], "config file no/such.yaml does not exist"),
    (["frobnicate"], "invalid choice: 'frobnicate'"),
])
def test_bad_input_is_one_line_and_exit_2(capsys, tmp_path, monkeypatch, argv, expected):
    monkeypatch.chdir(tmp_path) if argv[0] == "simulate" else None
    rc, out, err = run(capsys, *argv)
    assert rc == 2
    assert err.count("\n") == 1 and err.startswith("gaitlab: error: ") and expected in err, err
    assert not list(tmp_path.iterdir()), "nothing written before the refusal"


def test_bad_config_is_one_line(capsys, tmp_path):
    text = open("config/rod.yaml").read().replace("max_steps: 60", "max_steps: 81.0")
    (tmp_path / "rod.yaml").write_text(text.replace("duration: 0.6", "duration: 0.01"))
    rc, _, err = run(capsys, "validate", str(tmp_path / "rod.yaml"))
    assert rc == 2 and err.count("\n") == 1
    assert "rod.fig6.max_steps = 81.0: 81.0 is not of type 'integer'" in err


def test_validate_every_shipped_config(capsys):
    for name, s in REGISTRY.items():
        rc, out, _ = run(capsys, "validate", str(s.config_file()))
        assert rc == 0 and f"valid {name} configuration" in out


def test_schema_check_passes_in_the_checkout(capsys):
    assert run(capsys, "schema")[0] == 0


def test_params_lists_every_declared_parameter(capsys):
    rc, out, _ = run(capsys, "params", "hopper")
    assert rc == 0
    assert [line.split()[0] for line in out.splitlines()] == [d.name for d in REGISTRY["hopper"].declarations()]


def _read(path):
    with open(path) as fh:
        return list(csv.DictReader(fh))


def test_simulate_writes_every_event_and_matches_one_continuous_run(capsys, tmp_path):
    from gaitlab.core.simulate import Simulator

    out = tmp_path / "rod.csv"
    rc, stdout, _ = run(capsys, "simulate", "rod", "--events", "4", "--out", str(out))
    assert rc == 0 and "4 events" in stdout
    rows = _read(out)
    assert [r["event"] for r in rows] == ["0", "1", "2", "3", "4"]
    # second method: one simulation of 4 events (the CLI restarts at each event for its progress bar)
    model = REGISTRY["rod"].build()
    tr = Simulator(model).simulate([s.start for s in model.states], None, max_events=4)
    np.testing.assert_allclose([float(r["t"]) for r in rows[1:]], [e.t for e in tr.events], rtol=0, atol=1e-12)
    np.testing.assert_allclose([float(rows[-1][s.name]) for s in model.states], tr.events[-1].x_plus, rtol=1e-9, atol=1e-12)
    assert [r["name"] for r in rows[1:]] == [e.name for e in tr.events]


def test_a_value_in_another_unit_gives_the_same_run(capsys, tmp_path):
    a, b = tmp_path / "a.csv", tmp_path / "b.csv"
    assert run(capsys, "simulate", "rod", "--events", "2", "--out", str(a))[0] == 0
    assert run(capsys, "simulate", "rod", "--events", "2", "--out", str(b), "--set", "M=460g", "--set", "L=57cm")[0] == 0
    ra, rb = _read(a), _read(b)
    assert [r["name"] for r in ra] == [r["name"] for r in rb]
    num = [k for k in ra[0] if k not in ("name",)]
    # 57 cm is 0.5700000000000001 m in floating point: the same run to rounding, not the same bytes
    np.testing.assert_allclose([[float(r[k]) for k in num] for r in rb], [[float(r[k]) for k in num] for r in ra],
                               rtol=1e-12, atol=1e-12)


def test_gait_of_the_rod_is_the_closed_form(capsys):
    from gaitlab.rod.fixed_point import fixed_point

    rc, out, _ = run(capsys, "gait", "rod", "--set", "e=0.002")
    assert rc == 0
    values = {line.split()[0]: float(line.split("=")[1]) for line in out.splitlines() if line.startswith("  ") and "=" in line
              and not line.strip().startswith("(")}
    params = dict(REGISTRY["rod"].parameter_defaults(), e=0.002)
    theta, dtheta, ldot = fixed_point(params)
    assert values["theta"] == pytest.approx(theta, abs=1e-8)
    assert values["dtheta"] == pytest.approx(dtheta, rel=1e-8)
    assert values["Ldot"] == pytest.approx(ldot, rel=1e-6, abs=1e-9)
    assert "unstable" in out or "stable" in out


def test_fmu_is_built_with_the_models_identifier(capsys, tmp_path):
    out = tmp_path / "Rod.fmu"
    rc, stdout, _ = run(capsys, "fmu", "rod", "--out", str(out))
    assert rc == 0 and stdout.strip() == str(out)
    with zipfile.ZipFile(out) as zf:
        xml = zf.read("modelDescription.xml").decode()
    assert 'modelIdentifier="Rod"' in xml


def test_console_errors_have_no_traceback():
    proc = subprocess.run([sys.executable, "-m", "gaitlab", "gait", "biped", "--set", "psi=95deg"],
                          capture_output=True, text=True)
    assert proc.returncode == 2
    assert proc.stderr.strip().splitlines() == [
        "gaitlab: error: biped parameter psi = 1.6580627893946132 rad is outside its valid range (0.0, 1.5707963267948966)"]
    assert "Traceback" not in proc.stderr and proc.stdout == ""


def test_gait_of_the_biped_is_a_fixed_point_of_one_step(capsys):
    """Second method: one simulated step from the printed gait returns to it."""
    from gaitlab.biped.fast import Biped

    rc, out, _ = run(capsys, "gait", "biped")
    assert rc == 0 and out.strip().endswith(")") and "\nstable" in out
    values = {line.split()[0]: float(line.split("=")[1]) for line in out.splitlines()
              if line.startswith("  q") or line.startswith("  dq")}
    x = np.array([values[k] for k in ("q1", "q2", "dq1", "dq2")])
    step = Biped.default().step(x)
    assert step.ok
    np.testing.assert_allclose(step.x_plus, x, atol=1e-9)

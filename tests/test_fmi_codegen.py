"""The generated C and the shared solver, through the gl_simulate C API.

Independent references: the closed-form impact times of a bouncing ball on a
slope, the Python reference simulator, and the modelDescription.xml parsed
back (one variable list generates the XML and the C tables).
"""
import re
import xml.etree.ElementTree as ElementTree
import zipfile

import numpy as np
import pytest

from gaitlab.core.simulate import Simulator
from gaitlab.fmi.build import cached_fmu
from gaitlab.fmi.capi import CModel
from gaitlab.fmi.codegen import generate_source
from gaitlab.fmi.crosscheck import start_vectors
from gaitlab.fmi.examples import ball_impact_times
from gaitlab.fmi.registry import load_model, scenario
from gaitlab.fmi.units import derivative_unit, fmi_unit
from gaitlab.fmi.variables import fmu_variables


@pytest.fixture(scope="module")
def ball():
    return load_model("ball")


@pytest.fixture(scope="module")
def cball(ball):
    return CModel(ball)


def test_ball_impact_times_match_closed_form_to_1e_9(ball, cball):
    # a heavy ball (m = 3: the mass matrix is not the identity) on a 0.3 rad slope
    p = ball.parameter_vector({"m": 3.0, "alpha": 0.3, "e": 0.7})
    res = cball.simulate([0.0, 0.8, 0.2, 0.5], p, t_end=2.5, max_events=50)
    bounces = res.event_times("bounce")
    exact = ball_impact_times(0.8, 0.5, 9.81, 0.3, 0.7, len(bounces))
    assert len(bounces) >= 10
    # the clearance of 1e-12 m after each bounce shifts the impacts by < 1e-11 s
    assert np.max(np.abs(bounces - exact)) < 1e-9


def test_guard_terminal_and_mode_switch(ball, cball):
    res = cball.simulate([0.0, 1.0, 0.5, 0.0], t_end=10.0, max_events=100)
    names = [e.name for e in res.events]
    assert res.status == "terminal" and names[-1] == "rest"
    assert names.count("enter_drag_zone") == 1 and res.mode_final == 1
    # every bounce hit faster than v_rest (the guard), the rest slower
    v_rest = ball.parameter("v_rest").default
    speeds = -res.event_states("x_minus")[:, 3]
    assert np.all(speeds[np.array(names) == "bounce"] > v_rest)
    assert speeds[-1] <= v_rest
    # the discretes count the bounces and record the last one's time (a reset using t)
    assert res.d_final[0] == names.count("bounce")
    assert res.d_final[1] == pytest.approx(res.event_times("bounce")[-1], abs=0)


def test_frozen_after_terminal_event(ball, cball):
    res = cball.simulate([0.0, 1.0, 0.5, 0.0], t_end=10.0, max_events=100)
    again = cball.simulate(res.x_final, d0=res.d_final, mode0=res.mode_final, t0=res.t_final, t_end=20.0)
    assert not again.events or again.status == "terminal"


def test_c_api_matches_python_reference_on_the_rod():
    model = load_model("rod")
    sc = scenario("rod")
    x0, d0, p = start_vectors(model, sc)
    ref = Simulator(model).simulate(x0, p, d0=d0, t_end=sc["stop_time"])
    res = CModel(model).simulate(x0, p, d0=d0, t_end=sc["stop_time"], max_events=100)
    assert len(res.events) == len(ref.events) >= sc["min_events"]
    assert np.max(np.abs(res.event_times() - ref.event_times())) < 1e-8
    assert np.max(np.abs(res.event_states("x_plus") - ref.event_states("x_plus"))) < 1e-7


def test_parameter_out_of_range_is_rejected_by_name(ball, cball):
    p = ball.parameter_vector()
    p[ball.p.index(ball.parameter("e").symbol)] = 1.0  # e lives in the open interval (0, 1)
    with pytest.raises(ValueError, match="parameter e = 1 "):
        cball.simulate([0.0, 1.0, 0.5, 0.0], p, t_end=1.0)


@pytest.mark.parametrize("version", [2, 3])
def test_xml_and_c_tables_come_from_one_list(ball, version):
    fmu = cached_fmu(ball, version)
    with zipfile.ZipFile(fmu) as zf:
        root = ElementTree.fromstring(zf.read("modelDescription.xml"))
        c_src = zf.read("sources/gl_model.c").decode()
    tag = "ScalarVariable" if version == 2 else "*"
    xml_vars = {int(v.get("valueReference")): v.get("name") for v in root.find("ModelVariables").iter(tag)
                if v.get("valueReference") is not None}
    c_vars = {int(vr): name for name, vr in re.findall(r'\{"([^"]+)", GL_\w+, GL_\w+, \d+\}, /\* vr (\d+) \*/', c_src)}
    listed = {v.vr: v.name for v in fmu_variables(ball)}
    assert xml_vars == c_vars == listed
    assert len(set(listed.values())) == len(listed)


def test_generated_c_uses_common_subexpressions_and_named_locals():
    src = generate_source(load_model("rod"))
    assert re.search(r"const double cse_\d+ = ", src)
    # each function names the symbols it reads, once: "const double x = x_[0], ..., gamma = p_[4];"
    assert re.search(r"const double x = x_\[0\], y = x_\[1\], theta = x_\[2\], L = p_\[2\], gamma = p_\[4\];", src)
    body = src[src.index("void gl_indicators"):]
    assert not re.search(r"[^_]\b[xdp]\[\d+\]", body)  # no bare array access outside the named locals
    assert "#define M_PI" not in src and '#include "gl_math.h"' in src  # the constants live in one header


def test_units_from_pint():
    """Unit names, base units and display units, checked against hand-derived SI exponents."""
    assert fmi_unit("kg m2") == fmi_unit("kg.m2") == fmi_unit("kg*m**2")
    assert fmi_unit("kg m2").name == "kg.m2" and fmi_unit("kg m2").base == {"kg": 1, "m": 2}
    assert fmi_unit("N m").name == "N.m" and fmi_unit("N m").base == {"kg": 1, "m": 2, "s": -2}
    assert fmi_unit("m/s2").base == {"m": 1, "s": -2}
    assert fmi_unit("1").base == {} and fmi_unit("").name == "1"
    assert fmi_unit("rad").display == (("deg", 180 / np.pi),) and fmi_unit("rad/s").display[0][0] == "deg/s"
    assert fmi_unit("deg").factor == pytest.approx(np.pi / 180) and fmi_unit("deg").base == {"rad": 1}
    with pytest.raises(ValueError, match="unit 'rad per gizmo' is not a unit pint can read"):
        fmi_unit("rad per gizmo")
    assert derivative_unit("m") == "m/s" and derivative_unit("m/s") == "m/s2" and derivative_unit("rad") == "rad/s"


def test_build_cli_and_errors(tmp_path, capsys):
    from gaitlab.fmi.__main__ import main

    out = tmp_path / "fmu" / "Ball.fmu"
    assert main(["build", "ball", "--fmi-version", "3", "--out", str(out)]) == 0
    with zipfile.ZipFile(out) as zf:
        names = set(zf.namelist())
    assert {"modelDescription.xml", "binaries/x86_64-linux/Ball.so", "sources/gl_model.c", "sources/fmi3.c",
            "sources/buildDescription.xml"} <= names
    with pytest.raises(KeyError, match="unknown model 'nope'; known models"):
        main(["build", "nope", "--out", str(out)])
    with pytest.raises(SystemExit):
        main(["build", "ball", "--fmi-version", "4", "--out", str(out)])


@pytest.mark.parametrize("version", [2, 3])
def test_shipped_sources_compile_standalone(ball, version, tmp_path):
    """An importer can rebuild the binary from sources/ and the FMI headers alone."""
    import subprocess

    from gaitlab.fmi.build import FMI_HEADERS

    with zipfile.ZipFile(cached_fmu(ball, version)) as zf:
        zf.extractall(tmp_path)
        root = ElementTree.fromstring(zf.read("modelDescription.xml"))
    if version == 2:
        files = [f.get("name") for f in root.find("CoSimulation").find("SourceFiles")]
    else:
        files = [f.get("name") for f in ElementTree.parse(tmp_path / "sources/buildDescription.xml").iter("SourceFile")]
    src = tmp_path / "sources"
    subprocess.run(["cc", "-std=c99", "-shared", "-fPIC", f"-I{FMI_HEADERS}", f"-I{src}",
                    *[str(src / f) for f in files], "-o", str(tmp_path / "rebuilt.so"), "-lm"], check=True)
    assert (tmp_path / "rebuilt.so").stat().st_size > 0


@pytest.mark.parametrize("version", [2, 3])
def test_one_phase_table_per_fmi_version(version):
    """Every entry point with an instance starts with ENTER(MASK_<its own name>) (or a shared
    row for the functions the FMU does not provide), every row is used, and the shared
    instance layer checks no phase."""
    from gaitlab.fmi.build import C_DIR

    src = (C_DIR / f"fmi{version}.c").read_text()
    rows = set(re.findall(rf"#define (MASK_fmi{version}\w+)", src))
    starts = [(m.start(), m.group(1)) for m in re.finditer(rf"^fmi{version}Status (fmi{version}\w+)\(", src, re.M)]
    ends = [p for p, _ in starts[1:]] + [len(src)]
    bodies = [(name, src[p:end]) for (p, name), end in zip(starts, ends)]
    bodies += [(f"fmi{version}{t}", "ENTER(MASK_NO_GET)") for t in re.findall(r"NO_GETSET\((\w+),", src)]
    used = set()
    for name, body in bodies:
        mask = re.search(r"ENTER\((MASK_\w+)\)", body)
        assert mask, f"{name} does not check its phase"
        assert mask.group(1) in (f"MASK_{name}", "MASK_NO_GET", "MASK_NO_SET", "MASK_UNSUPPORTED"), name
        used.add(mask.group(1))
    assert rows <= used, f"unused rows {sorted(rows - used)}"
    assert len(bodies) > 30
    shared = (C_DIR / "gl_instance.c").read_text()
    assert "phase &" not in shared and "gl_check_phase" not in shared

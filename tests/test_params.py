"""Parameters declared once (package data) -> Parameter lists, schema entries, units; the model registry."""
import re
from pathlib import Path

import pytest
import yaml

from gaitlab.core import params, units as core_units
from gaitlab.core.config import schema, schema_text
from gaitlab.fmi.variables import c_name
from gaitlab.models import REGISTRY, ModelSpec, spec

SRC = Path("src/gaitlab")


@pytest.fixture(scope="module")
def models():
    return {name: s.build() for name, s in REGISTRY.items()}


def test_parameter_lists_are_the_declarations(models):
    for name, model in models.items():
        decls = spec(name).declarations()
        assert [p.name for p in model.parameters] == [d.name for d in decls]
        for par, d in zip(model.parameters, decls):
            assert (par.unit, par.description, par.default, par.min, par.max, par.min_open, par.max_open) == \
                   (d.unit, d.description, d.default, d.min, d.max, d.min_open, d.max_open)
        # the symbol carries the LaTeX name the notebooks show (m_H, \\sigma_s); the FMU's variable is the
        # declared name, and the C names derived from the symbols stay distinct identifiers
        assert all(p.name.isidentifier() for p in model.parameters), name
        c_names = [c_name(str(p.symbol)) for p in model.parameters]
        assert all(n.isidentifier() for n in c_names) and len(set(c_names)) == len(c_names), (name, c_names)


def test_every_unit_is_pint_parsable_and_every_entry_has_a_source():
    for name, s in REGISTRY.items():
        for d in s.declarations():
            core_units.parse(d.unit)
            assert d.source.strip() and d.description.strip(), (name, d.name)
            assert d.unit not in ("",), (name, d.name, "dimensionless is spelt '1'")


def _rad_power(unit_a: str, unit_b: str) -> dict:
    product = core_units.parse(unit_a) * core_units.parse(unit_b)
    return {k: v for k, v in dict(product._units).items() if v}


def test_hopper_gains_have_a_unit_per_entry():
    """Delta theta_2 = K (x + c): each c entry has its state's unit, each K entry turns it into rad."""
    hopper = {d.name: d.unit for d in spec("hopper").declarations()}
    model_units = {s.name: s.unit for s in spec("hopper").build().states}
    flight = [model_units[k] for k in ("th1", "dth1", "th2", "dx")]  # xbar_f = [th1, th1d, th2, xd]
    stance = [model_units[k] for k in ("th1", "dth1", "th2", "dd")]  # x_s = [th1, th1d, th2, dd]
    for gain, ref, state in (("Kf", "cf", flight), ("Ks", "cs", stance)):
        for i, u in enumerate(state, start=1):
            assert core_units.parse(hopper[f"{ref}{i}"]) == core_units.parse(u)
            assert _rad_power(hopper[f"{gain}{i}"], u) == {"radian": 1}, (gain, i)
    assert hopper["Kf2"] == "s" and hopper["Kf4"] == "rad*s/m" and "per unit" not in str(hopper)


def _parameter_nodes(node):
    if isinstance(node, dict):
        if "x-parameter" in node:
            yield node
        for v in node.values():
            yield from _parameter_nodes(v)
    elif isinstance(node, list):
        for v in node:
            yield from _parameter_nodes(v)


def test_schema_ranges_are_the_models(models):
    """Every config entry that mirrors a parameter has exactly the parameter's range, in its own unit."""
    for name, model in models.items():
        nodes = list(_parameter_nodes(schema(name)))
        assert nodes, name
        for node in nodes:
            par = model.parameter(node["x-parameter"])
            bounds = node if node.get("x-bare") else node["properties"]["value"]
            back = {k: core_units.convert(v, node["x-unit"], par.unit) for k, v in bounds.items()
                    if k in ("minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum")}
            lo = back.get("exclusiveMinimum", back.get("minimum"))
            hi = back.get("exclusiveMaximum", back.get("maximum"))
            assert lo == pytest.approx(par.min, rel=1e-15) if par.min is not None else lo is None, (name, par.name)
            assert hi == pytest.approx(par.max, rel=1e-15) if par.max is not None else hi is None, (name, par.name)
            assert ("exclusiveMinimum" in back) == (par.min is not None and par.min_open), (name, par.name)
            assert ("exclusiveMaximum" in back) == (par.max is not None and par.max_open), (name, par.name)


def test_every_parameter_reaches_the_config_schema():
    for name, s in REGISTRY.items():
        named = {n["x-parameter"] for n in _parameter_nodes(schema(name))}
        assert named == {d.name for d in s.declarations()}, name


def test_generated_schema_files_are_current():
    for name, s in REGISTRY.items():
        assert s.schema_file().read_text() == schema_text(name), f"run `gaitlab schema --write` ({name})"


def test_vector_orders_and_range_checks():
    names = ("m", "mH", "a", "b", "g", "psi")
    v = spec("biped").parameter_values(names, psi=0.06)
    assert v == (5.0, 10.0, 0.5, 0.5, 9.81, 0.06)
    with pytest.raises(ValueError, match=r"parameter psi = 2.0 is outside its valid range \(0.0, 1.5707963267948966\)"):
        spec("biped").parameter_values(names, psi=2.0)
    with pytest.raises(KeyError, match=r"unknown parameters \['mass'\]"):
        spec("biped").parameter_values(("mass",))


@pytest.mark.parametrize("entry,expected", [
    ("{name: M, description: d, unit: kg, default: 1.0, source: s, colour: red}", r"unknown \['colour'\]"),
    ("{name: M, description: d, unit: kg, default: 1.0}", r"missing \['source'\]"),
    ("{name: M, description: d, unit: kg, default: 0.0, min: 0.0, min_open: true, source: s}", r"default 0.0 outside"),
    ("{name: M, description: d, unit: kgg, default: 1.0, source: s}", r"unit 'kgg' is not a unit"),
    ("{name: M, description: d, unit: kg, default: .nan, source: s}", r"must be finite"),
])
def test_malformed_declarations_are_refused(entry, expected):
    with pytest.raises(ValueError, match=expected):
        params.read(f"parameters:\n  - {entry}\n", "test")


def test_duplicate_declaration_is_refused():
    e = "{name: M, description: d, unit: kg, default: 1.0, source: s}"
    with pytest.raises(params.DeclarationError, match=r"declared twice: \['M'\]"):
        params.read(f"parameters:\n  - {e}\n  - {e}\n", "test")


def test_build_requires_exactly_the_declared_symbols():
    import sympy as sp

    with pytest.raises(params.DeclarationError, match="symbols for"):
        params.build("gaitlab.rod", {"M": sp.Symbol("M")})


@pytest.mark.parametrize("unit,expected", [
    ("kg*m^2", {"kg": 1, "m": 2}), ("N/m", {"kg": 1, "s": -2}), ("rad*s/m", {"s": 1, "m": -1, "rad": 1}),
    ("1", {}), ("m/s^2", {"m": 1, "s": -2}), ("rad/s", {"s": -1, "rad": 1}),
])
def test_base_exponents(unit, expected):
    assert core_units.base_exponents(unit) == expected


def test_unit_conversion():
    assert core_units.convert(460, "g", "kg") == pytest.approx(0.46, rel=1e-15)
    assert core_units.convert(0.2424, "kg m^2", "kg*m^2") == 0.2424  # two spellings: the value itself
    assert core_units.convert(180, "deg", "rad") == pytest.approx(3.141592653589793, rel=1e-15)
    with pytest.raises(core_units.UnitError, match="cannot be converted"):
        core_units.convert(1.0, "kg", "m")


def test_fmu_identifier_is_the_models_own_name(models):
    from gaitlab.fmi.modeldescription import model_identifier

    for name, model in models.items():
        assert REGISTRY[name].fmu_identifier == model_identifier(model)


def test_spec_paths_and_errors():
    s = spec("biped")
    assert s.config_file() == Path("config/biped.yaml") and s.claims_file().exists()
    assert all(p.exists() for p in s.notebook_files()) and s.rules_file().name == "biped.smk"
    assert s.parameters_file.is_file() and s.schema_source_file.is_file()
    with pytest.raises(KeyError, match="unknown model 'bipedd'; known models: rod, biped, hopper"):
        spec("bipedd")
    with pytest.raises(ValueError, match="lower-case Python identifier"):
        ModelSpec("Bad-Name", "x")


def test_no_list_of_models_outside_the_registry():
    """The library names its models only in gaitlab.models (the Snakefile side is the workflow's)."""
    names = "|".join(REGISTRY)
    pattern = re.compile(rf"""["']({names})["']\s*,\s*["']({names})["']""")
    hits = [f"{p}:{i}" for p in sorted(SRC.rglob("*.py")) if p.name != "models.py"
            for i, line in enumerate(p.read_text().splitlines(), 1) if pattern.search(line)]
    assert not hits, hits


def test_every_registered_package_ships_its_data():
    text = Path("pyproject.toml").read_text()
    for s in REGISTRY.values():
        for f in (s.parameters_file, s.schema_source_file):
            assert f.is_file()
            pattern = f"*/{f.name}"
            assert pattern in text, f"pyproject package-data lacks {pattern}"
    yaml.safe_load(spec("rod").parameters_file.read_text())

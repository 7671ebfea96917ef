"""Config validation (every bad value stops before any work, naming key, value and range) and the claims verdicts."""
import copy
import math

import pytest
import yaml

from gaitlab.core import claims as core_claims
from gaitlab.core.config import ConfigError, load, validate
from gaitlab.models import REGISTRY

ROD = yaml.safe_load(open("config/rod.yaml"))["rod"]
SCHEMA = "workflow/schemas/rod.schema.yaml"


def _set(cfg, path, value):
    node = cfg
    for key in path[:-1]:
        node = node.setdefault(key, {})
    node[path[-1]] = value
    return cfg


def _rejects(path, value, expected, cfg=ROD, name="rod"):
    bad = _set(copy.deepcopy(cfg), path, value)
    with pytest.raises(ConfigError, match=expected):
        validate(bad, f"workflow/schemas/{name}.schema.yaml", name)


@pytest.mark.parametrize("path,value,expected", [
    (("running_bar", "e", "value"), 1.0, r"rod.running_bar.e.value = 1.0 is outside its valid range \(0, 1\)"),
    (("experimental_bar", "M", "value"), -0.78, r"rod.experimental_bar.M.value = -0.78 is outside its valid range \(0, 1000\] kg"),
    (("slope", "value"), 90, r"rod.slope.value = 90 is outside its valid range \[0, 90\) deg"),
    (("experimental_bar", "L", "value"), 0, r"rod.experimental_bar.L.value = 0 is outside its valid range \(0, 100\] m"),
    # the schema's ranges are the model's: L <= 100 m (the old schema let L = 150 through)
    (("experimental_bar", "L", "value"), 150.0, r"rod.experimental_bar.L.value = 150.0 is outside its valid range \(0, 100\] m"),
    (("fig9", "slope_deg"), 95.0, r"rod.fig9.slope_deg = 95.0 is outside its valid range \[0, 90\) deg"),
])
def test_out_of_range_config_names_key_value_and_range(path, value, expected):
    _rejects(path, value, expected)


def test_shipped_configs_are_valid():
    for name, spec in REGISTRY.items():
        load(spec.config_file(), spec.schema_file(), name)


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
def test_non_finite_numbers_are_refused(value):
    _rejects(("fig2", "spin"), value, rf"rod.fig2.spin = {value!r} is not a finite number")
    _rejects(("experimental_bar", "M", "value"), value, r"rod.experimental_bar.M.value = .* is not a finite number")


def test_non_finite_yaml_spelling_is_refused(tmp_path):
    text = open("config/rod.yaml").read().replace("spin: 0.0                  # rad/s before the collision\n",
                                                 "spin: .nan\n", 1)
    assert ".nan" in text
    path = tmp_path / "rod.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError, match=r"rod.fig2.spin = nan is not a finite number"):
        load(path, SCHEMA, "rod")


def test_float_is_not_an_integer():
    _rejects(("fig6", "max_steps"), 81.0, r"rod.fig6.max_steps = 81.0: 81.0 is not of type 'integer'")
    biped = yaml.safe_load(open("config/biped.yaml"))["biped"]
    _rejects(("family", "n"), 24.0, r"biped.family.n = 24.0: 24.0 is not of type 'integer'", biped, "biped")
    _rejects(("fig6", "max_steps"), True, r"rod.fig6.max_steps = True: True is not of type 'integer'")


def test_required_keys():
    cfg = copy.deepcopy(ROD)
    del cfg["fig6"]["upright_limit_deg"]
    with pytest.raises(ConfigError, match=r"config rod.fig6: 'upright_limit_deg' is a required property"):
        validate(cfg, SCHEMA, "rod")


@pytest.mark.parametrize("name,path", [
    ("rod", ("fig2", "colision_time")),
    ("rod", ("running_bar", "mass")),
    ("biped", ("search", "tolerence")),
    ("biped", ("parameters", "mh")),
    ("hopper", ("plant", "KK")),
    ("hopper", ("basin", "stepz")),
    ("hopper", ("published_input",)),
])
def test_unknown_keys_are_refused_for_every_model(name, path):
    cfg = yaml.safe_load(open(f"config/{name}.yaml"))[name]
    bad = _set(copy.deepcopy(cfg), path, 1.0)
    with pytest.raises(ConfigError) as info:
        validate(bad, f"workflow/schemas/{name}.schema.yaml", name)
    msg = str(info.value)
    assert f"unknown key {path[-1]!r}" in msg and "known keys: " in msg
    assert len(msg) < 400, msg  # one short line, not the whole schema


def test_misspelt_key_gets_a_suggestion():
    _rejects(("fig2", "colision_time"), 0.1, r"unknown key 'colision_time' \(did you mean 'collision_time'\?\)")


def test_related_fields_are_compared():
    _rejects(("fig2", "collision_time"), 10.0, r"rod.fig2.collision_time = 10.0 must be less than rod.fig2.duration = 0.6")
    _rejects(("fig7", "gamma_deg", "start"), 50.0,
             r"rod.fig7.gamma_deg.start = 50.0 must be less than rod.fig7.gamma_deg.stop = 45.0")
    hopper = yaml.safe_load(open("config/hopper.yaml"))["hopper"]
    _rejects(("basin", "r_min"), 1.0, r"hopper.basin.r_min = 1.0 must be less than hopper.basin.r_max = 1.0", hopper, "hopper")


def test_compatible_unit_is_converted():
    cfg = _set(copy.deepcopy(ROD), ("experimental_bar", "M"), {"value": 780, "unit": "g", "source": "x"})
    out = validate(cfg, SCHEMA, "rod")
    assert out["experimental_bar"]["M"] == {"value": pytest.approx(0.78, rel=1e-15), "unit": "kg", "source": "x"}
    # a slope in radians, converted to the key's declared unit (deg)
    cfg = _set(copy.deepcopy(ROD), ("slope",), {"value": math.radians(18.5), "unit": "rad", "source": "x"})
    assert validate(cfg, SCHEMA, "rod")["slope"]["value"] == pytest.approx(18.5, rel=1e-14)
    # the example: M = 460 g is the default running bar's 0.46 kg, not 460 kg
    cfg = _set(copy.deepcopy(ROD), ("running_bar", "M"), {"value": 460, "unit": "g"})
    assert validate(cfg, SCHEMA, "rod")["running_bar"]["M"]["value"] == pytest.approx(0.46, rel=1e-15)


def test_a_quantity_that_is_not_a_parameter_has_its_unit_checked_too():
    cfg = _set(copy.deepcopy(ROD), ("fig4", "horizontal_speed"), {"value": 14.4, "unit": "km/h", "source": "x"})
    assert validate(cfg, SCHEMA, "rod")["fig4"]["horizontal_speed"]["value"] == pytest.approx(4.0, rel=1e-15)
    _rejects(("fig4", "horizontal_speed"), {"value": 4.0, "unit": "kg", "source": "x"},
             r"rod.fig4.horizontal_speed.unit = 'kg' is not a unit of rod.fig4.horizontal_speed \(declared unit 'm/s'\)")


def test_converted_value_is_range_checked_in_the_declared_unit():
    _rejects(("running_bar", "M"), {"value": 2e6, "unit": "g"},
             r"rod.running_bar.M.value = 2000.0 is outside its valid range \(0, 1000\] kg")


@pytest.mark.parametrize("unit,expected", [
    ("m", r"rod.running_bar.M.unit = 'm' is not a unit of M \(declared unit 'kg'\)"),
    ("furlongs_per_fortnight", r"rod.running_bar.M.unit = 'furlongs_per_fortnight' is not a unit of M"),
])
def test_incompatible_or_unknown_unit_is_refused(unit, expected):
    _rejects(("running_bar", "M"), {"value": 460, "unit": unit}, expected)


def test_omitted_parameters_take_the_declared_defaults():
    out = validate(copy.deepcopy(ROD), SCHEMA, "rod")
    assert {k: out["running_bar"][k]["value"] for k in "MILe"} == {k: v for k, v in REGISTRY["rod"].parameter_defaults().items()
                                                                      if k in "MILe"}
    assert out["g"]["value"] == REGISTRY["rod"].parameter_defaults()["g"]
    hop = load("config/hopper.yaml", None, "hopper")
    assert hop["plant"]["K"] == {"value": 8000.0, "unit": "N/m", "source": "Table 1 (spring constant)"}
    biped = load("config/biped.yaml", None, "biped")
    assert biped["perturbation"] == [0.01] * 4


def test_overrides_replace_only_their_entry():
    cfg = _set(copy.deepcopy(ROD), ("running_bar", "e"), {"value": 0.01, "unit": "1"})
    out = validate(cfg, SCHEMA, "rod")
    assert out["running_bar"]["e"]["value"] == 0.01 and out["running_bar"]["M"]["value"] == 0.46


def test_a_bar_given_in_full_is_required_in_full():
    cfg = copy.deepcopy(ROD)
    del cfg["experimental_bar"]["I"]
    with pytest.raises(ConfigError, match=r"rod.experimental_bar: 'I' is a required property"):
        validate(cfg, SCHEMA, "rod")


def test_every_problem_is_listed_at_once():
    cfg = _set(_set(copy.deepcopy(ROD), ("fig6", "max_steps"), 0), ("fig2", "spin"), "fast")
    with pytest.raises(ConfigError) as info:
        validate(cfg, SCHEMA, "rod")
    assert "rod.fig2.spin = 'fast'" in str(info.value) and "rod.fig6.max_steps = 0" in str(info.value)


def test_missing_file_and_key(tmp_path):
    with pytest.raises(ConfigError, match=r"config file .*nope.yaml does not exist"):
        load(tmp_path / "nope.yaml", None, "rod")
    (tmp_path / "x.yaml").write_text("biped: {}\n")
    with pytest.raises(ConfigError, match=r"has no top-level key 'rod'"):
        load(tmp_path / "x.yaml", None, "rod")


def test_verdicts():
    c = {"id": "x", "statement": "s", "source": "src", "kind": "number", "value": 10.0, "tol": {"rel": 0.1}}
    assert core_claims.judge(c, {"value": 10.9}).verdict == core_claims.REPRODUCED
    assert core_claims.judge(c, {"value": 11.5}).verdict == core_claims.DIFFERS
    assert core_claims.judge(c, {"value": None, "not_reproducible": "why"}).verdict == core_claims.NOT_REPRODUCIBLE
    assert core_claims.judge(c, None).verdict == core_claims.NOT_REPRODUCIBLE
    b = {"id": "y", "statement": "s", "source": "src", "kind": "bool", "value": True}
    assert core_claims.judge(b, {"value": False}).verdict == core_claims.DIFFERS
    r = dict(c, tol={"rounding": 1})
    assert core_claims.judge(r, {"value": 10.04}).verdict == core_claims.REPRODUCED


def test_report_demands_an_entry_for_every_claim():
    data = {"paper": {"key": "x"}, "claims": [
        {"id": "a", "statement": "s", "source": "src", "kind": "bool", "value": True},
        {"id": "b", "statement": "s", "source": "src", "kind": "bool", "value": True}]}
    assert len(core_claims.judge_all(data, {"a": {"value": True}})) == 2
    with pytest.raises(KeyError, match=r"no computed entry for claims \['b'\]"):
        core_claims.judge_all(data, {"a": {"value": True}}, require_all=True)


def test_workflow_validation_accepts_every_shipped_config():
    """The Snakefile's path: gaitlab's checks, then Snakemake's own validate on the generated schema."""
    from snakemake.utils import validate as snakemake_validate

    from gaitlab.workflow import load_model_configs, workflow_models

    config = load_model_configs({}, snakemake_validate)
    assert sorted(config) == sorted(workflow_models()) == sorted(REGISTRY)
    assert config["biped"]["parameters"]["psi"]["value"] == REGISTRY["biped"].parameter_defaults()["psi"]


def test_workflow_validation_names_where_the_bad_section_came_from():
    from gaitlab.workflow import load_model_configs

    bad = copy.deepcopy(ROD)
    bad["fig6"]["max_steps"] = 81.0
    with pytest.raises(ConfigError, match=r"the 'rod' section given by --config/--configfile: invalid configuration:\n"
                                          r"  config rod.fig6.max_steps = 81.0"):
        load_model_configs({"rod": bad}, lambda *a: None)

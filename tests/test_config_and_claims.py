"""Config validation messages and the claims verdicts."""
import copy

import pytest
import yaml

from gaitlab.core import claims
from gaitlab.core.config import ConfigError, validate

ROD = yaml.safe_load(open("config/rod.yaml"))["rod"]
SCHEMA = "workflow/schemas/rod.schema.yaml"


@pytest.mark.parametrize("path,value,expected", [
    (("running_bar", "e", "value"), 1.0, r"rod.running_bar.e.value = 1.0 is outside its valid range \(0, 1\)"),
    (("experimental_bar", "M", "value"), -0.78, r"rod.experimental_bar.M.value = -0.78 is outside its valid range \(0, inf\)"),
    (("slope", "value"), 90, r"rod.slope.value = 90 is outside its valid range \(0, 90\)"),
    (("experimental_bar", "L", "value"), 0, r"rod.experimental_bar.L.value = 0 is outside its valid range \(0, inf\)"),
])
def test_out_of_range_config_names_key_value_and_range(path, value, expected):
    cfg = copy.deepcopy(ROD)
    node = cfg
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    with pytest.raises(ConfigError, match=expected):
        validate(cfg, SCHEMA, "rod")


def test_shipped_config_is_valid():
    validate(copy.deepcopy(ROD), SCHEMA, "rod")


def test_verdicts():
    c = {"id": "x", "statement": "s", "source": "src", "kind": "number", "value": 10.0, "tol": {"rel": 0.1}}
    assert claims.judge(c, {"value": 10.9}).verdict == claims.REPRODUCED
    assert claims.judge(c, {"value": 11.5}).verdict == claims.DIFFERS
    assert claims.judge(c, {"value": None, "not_reproducible": "why"}).verdict == claims.NOT_REPRODUCIBLE
    assert claims.judge(c, None).verdict == claims.NOT_REPRODUCIBLE
    b = {"id": "y", "statement": "s", "source": "src", "kind": "bool", "value": True}
    assert claims.judge(b, {"value": False}).verdict == claims.DIFFERS
    r = dict(c, tol={"rounding": 1})
    assert claims.judge(r, {"value": 10.04}).verdict == claims.REPRODUCED


def test_report_demands_an_entry_for_every_claim():
    data = {"paper": {"key": "x"}, "claims": [
        {"id": "a", "statement": "s", "source": "src", "kind": "bool", "value": True},
        {"id": "b", "statement": "s", "source": "src", "kind": "bool", "value": True}]}
    assert len(claims.judge_all(data, {"a": {"value": True}})) == 2
    with pytest.raises(KeyError, match=r"no computed entry for claims \['b'\]"):
        claims.judge_all(data, {"a": {"value": True}}, require_all=True)

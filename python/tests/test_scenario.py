"""Scenarios from Python: the same fields, validation and messages as the CLI."""

import pickle
import tomllib

import pytest

import ehagp


def cli_error(cli, *args):
    p = cli(*args)
    assert p.returncode == 2, p.stderr
    return p.stderr


def test_to_toml_is_config_dump(cli):
    for name in ehagp.scenario_names():
        p = cli("config", "--dump", "--scenario", name)
        assert p.returncode == 0
        assert ehagp.scenario(name).to_toml() == p.stdout


def test_set_get_and_overrides(cli):
    s = ehagp.scenario("cobem2019-tuned")
    w30 = s.set("gp.window", 30)
    assert w30 is not s and w30.get("gp.window") == 30
    assert s.get("gp.window") == 10  # set returns a new scenario, s is unchanged
    with pytest.raises(ValueError, match="gp.feature_scales has 1 entries"):
        s.set("gp.features", ["s", "xdot"])  # validated at once: the scales must change with it
    two = s.update({"gp.features": ["s", "xdot"], "gp.feature_scales": [1.0, 0.5]})
    assert two.get("gp.features") == ["s", "xdot"] and two.get("gp.feature_scales") == [1.0, 0.5]
    assert s.get("gp.features") == ["s"] and s.to_toml() == cli("config", "--dump", "--scenario", "cobem2019-tuned").stdout
    t = ehagp.scenario("cobem2019-tuned", gp__window=30, **{"sensor.noise_std_m": 1e-5, "scenario.name": "w30"})
    p = cli("config", "--dump", "--scenario", "cobem2019-tuned", "--set", "gp.window=30",
            "--set", "sensor.noise_std_m=1e-5", "--set", "scenario.name=w30")
    assert t.to_toml() == p.stdout
    assert t.name == "w30"


def test_scenario_file(tmp_path, cli):
    f = tmp_path / "w30.toml"
    f.write_text('[scenario]\nbase = "cobem2019-tuned"\nname = "w30"\n\n[gp]\nwindow = 30\n')
    assert ehagp.scenario(f).to_toml() == cli("config", "--dump", "--config", f).stdout
    assert tomllib.loads(ehagp.scenario(str(f)).to_toml())["gp"]["window"] == 30


@pytest.mark.parametrize("key,value,cli_value", [
    ("gp.window", 0, "0"),
    ("gp.window", 6000, "6000"),
    ("gp.policy", "lifo", "lifo"),
    ("controller.lambda", -1.0, "-1.0"),
    ("gp.no_such_key", 1, "1"),
    ("simulation.duration_s", "long", "long"),
])
def test_bad_value_is_the_cli_message(cli, key, value, cli_value):
    stderr = cli_error(cli, "run", "--scenario", "cobem2019-tuned", "--set", f"{key}={cli_value}")
    s = ehagp.scenario("cobem2019-tuned")
    before = s.to_toml()
    with pytest.raises(ValueError) as e:
        s.set(key, value)
    message = str(e.value)
    assert key in message
    assert message in stderr
    assert s.to_toml() == before  # a rejected change leaves the scenario as it was


def test_unknown_scenario_and_controller(cli):
    stderr = cli_error(cli, "run", "--scenario", "nope")
    with pytest.raises(ValueError) as e:
        ehagp.scenario("nope")
    assert str(e.value).startswith(stderr.strip().removeprefix("ehagp: ").split(" (or")[0][:40])
    stderr = cli_error(cli, "run", "--scenario", "cobem2019-tuned", "--controller", "pid")
    with pytest.raises(ValueError) as e:
        ehagp.run("cobem2019-tuned", controller="pid")
    assert str(e.value) in stderr


def test_scenario_pickles():
    s = ehagp.scenario("cobem2019-tuned", gp__window=12)
    t = pickle.loads(pickle.dumps(s))
    assert t.to_toml() == s.to_toml()


def test_params_equal_cli(cli):
    import json
    for name in ("cobem2019", "cobem2019-mismatch"):
        p = cli("params", "--json", "--scenario", name)
        printed = json.loads(p.stdout)
        units = printed.pop("units")
        assert ehagp.params(name) == printed
        assert set(units) == set(printed) and units["omega_h_hz"] == "Hz"


def test_help_is_useful():
    doc = ehagp.run.__doc__
    for word in ("metrics", "KeyboardInterrupt", "controller", "smc-gp", "ValueError"):
        assert word in doc

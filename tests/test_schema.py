"""`dragval schema`: every property described (units and bounds), no auto-titles."""

import json

from validation.cli import main


def _properties(node, where=""):
    """(path, property schema) for every property at any depth of a JSON Schema."""
    if isinstance(node, dict):
        for key, value in node.get("properties", {}).items():
            yield f"{where}.{key}", value
        for key, value in node.items():
            if key != "properties":
                yield from _properties(value, f"{where}/{key}")
    elif isinstance(node, list):
        for item in node:
            yield from _properties(item, where)


def test_every_property_has_a_description_and_no_auto_title(capsys):
    assert main(["schema"]) == 0
    schema = json.loads(capsys.readouterr().out)
    props = list(_properties(schema))
    assert len(props) > 80
    assert not [p for p, v in props if not v.get("description", "").strip()]
    assert not [p for p, v in props if "title" in v]  # no "Rho Kg M3"
    # a field whose name carries a unit says it (or its bounds) in the description
    unit_words = {"_m_s": "m/s", "_s_per_m": "s/m", "_kg_m3": "kg/m³", "_km": "km", "_m2": "m²",
                  "_deg": "deg", "_days": "day", "_kg": "kg", "_s": " s", "_m": " m"}

    def unit(path):  # the longest unit suffix of a property's name
        return next((w for suffix, w in unit_words.items() if path.endswith(suffix)), None)

    vague = [p for p, v in props if unit(p) and unit(p) not in v["description"]]
    assert not vague, vague


def test_a_satellites_own_spacecraft_parameters_merge_over_the_fleets():
    from conftest import BASE_SCENARIO

    from validation.config.scenario import parse_scenario

    doc = {**BASE_SCENARIO, "fleet": {"orbit": {"altitude_km": 400}, "satellites": [
        {"name": "a"}, {"name": "b", "spacecraft": {"mass_kg": 9.8, "area_max_m2": 0.3}}]}}
    scenario = parse_scenario(doc)
    assert scenario.spacecraft_of(0) == scenario.spacecraft
    own = scenario.spacecraft_of(1)
    assert (own.mass_kg, own.area_max_m2) == (9.8, 0.3)
    assert own.drag_coefficient == scenario.spacecraft.drag_coefficient


def test_a_planner_scenario_refuses_a_satellites_own_areas():
    import yaml

    from validation.config.errors import InputError
    from validation.config.scenario import parse_scenario

    doc = yaml.safe_load(open("scenarios/sin_2017_n5_lp.yaml"))
    doc["fleet"] = {"orbit": doc["fleet"]["orbit"], "satellites": [
        {"name": f"s{k}", **({"spacecraft": {"area_max_m2": 0.3}} if k == 2 else {})}
        for k in range(5)]}
    try:
        parse_scenario(doc)
    except InputError as exc:
        assert exc.field == "fleet.satellites[2].spacecraft.area_max_m2"
    else:
        raise AssertionError("a planner scenario took a satellite's own area")
    doc["fleet"]["satellites"][2]["spacecraft"] = {"mass_kg": 5.5}  # the replay's alone: fine
    assert parse_scenario(doc).spacecraft_of(2).mass_kg == 5.5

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

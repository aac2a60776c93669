"""Fuzzing the scenario loader: no malformed document ends in a traceback.

Documents are valid scenarios with keys deleted, values of the wrong type, numbers out of range,
unknown keys, bad dates, corrupted YAML text, or random YAML and bytes. Each goes through
`parse_scenario` (as a mapping) and `dragval validate` (as a file): the outcome is exit 2 with
one line naming a field of the scenario, or, when the mutation left a valid scenario, exit 0
for a document that really is valid.
"""

import contextlib
import copy
import io
import math
import re
import tempfile
from datetime import timezone
from pathlib import Path

import pytest
import yaml
from conftest import BASE_SCENARIO
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from validation.cli import main
from validation.config.errors import InputError
from validation.config.scenario import json_schema, parse_scenario

RICH = {
    "name": "rich.fleet-1",
    "description": "every block the schema has, so that mutations reach all of them",
    "tags": ["nightly", "fuzz"],
    "epoch": "2014-02-11T00:00:00Z",
    "duration_days": 0.5,
    "sample_step_s": 120,
    "spacecraft": {"mass_kg": 4.9, "drag_coefficient": 2.2, "reflectivity_coefficient": 1.3,
                   "area_nominal_m2": 0.0371, "area_max_m2": 0.225, "srp_area_m2": 0.0371},
    "fleet": {"satellites": [{"name": "a"},
                             {"name": "b", "offsets": {"altitude_km": 1.0, "arg_latitude_deg": 2.0,
                                                       "raan_deg": 0.1, "inclination_deg": 0.1}}],
              "orbit": {"semi_major_axis_km": 6778.0, "eccentricity": 0.001, "inclination_deg": 51.6,
                        "raan_deg": 10.0, "arg_perigee_deg": 0.0, "arg_latitude_deg": 5.0}},
    "schedule": {"kind": "intervals", "intervals": [
        {"satellite": "b", "start_utc": "2014-02-11T01:00:00Z", "end_utc": "2014-02-11T02:00:00Z",
         "area_m2": 0.1},
        {"satellite": 0, "start_utc": "2014-02-11T03:00:00Z", "end_utc": "2014-02-11T04:00:00Z"}]},
    "truth": {"gravity": {"degree": 4, "order": 4}, "srp": {"enabled": False},
              "third_bodies": {"sun": True, "moon": False},
              "density": [{"mode": "constant", "rho_kg_m3": 3e-12},
                          {"mode": "variable", "model": "harris-priester"}],
              "integrator": {"type": "dormand_prince_853", "position_tolerance_m": 2.0,
                             "min_step_s": 0.01, "max_step_s": 200}},
    "execution": {"threads": 1},
}
PLANNED = {  # the planner blocks (checked at parse time; planning itself is not run here)
    "name": "planned", "epoch": "2014-02-11T00:00:00Z", "duration_days": 2, "sample_step_s": 600,
    "fleet": {"count": 3, "orbit": {"altitude_km": 400}},
    "schedule": {"kind": "planner"},
    "planner": {"method": "li-mason-sbb", "theta_target_deg": 20, "horizon_days": 2,
                "density_kg_m3": 2.5e-12, "options": {"n_intervals": 10}},
    "utility": {"kind": "hbt", "params": {"steepness": 10.0, "centre_fraction": 0.75}},
    "lifetime": {"c1_s": 1.96e115, "c2_s_per_m": -0.0324},
    "truth": {"density": [{"mode": "constant"}]},
}
SEEDS = [BASE_SCENARIO, RICH, PLANNED]


def _schema_names(node, names: set) -> set:
    if isinstance(node, dict):
        names.update(node.get("properties", {}))
        for value in node.values():
            _schema_names(value, names)
    elif isinstance(node, list):
        for value in node:
            _schema_names(value, names)
    return names


FIELD_NAMES = _schema_names(json_schema(), set())
DATE_KEYS = {"epoch", "start_utc", "end_utc"}
# pydantic names the union member it tried (`satellite: int | str`, planner options);
# scenario._field_path drops it (test_interval_errors_name_the_exact_field)
UNION_MEMBERS = {"int", "str", "float", "bool"}


def _paths(node, prefix=()):
    """Every location in a document, as key/index tuples."""
    items = node.items() if isinstance(node, dict) else enumerate(node) if isinstance(node, list) else ()
    for key, value in items:
        yield prefix + (key,)
        yield from _paths(value, prefix + (key,))


def _at(doc, path):
    for key in path:
        doc = doc[key]
    return doc


def _parent(doc, path):
    return _at(doc, path[:-1])


scalars = st.one_of(st.none(), st.booleans(), st.integers(-10**12, 10**12),
                    st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=12),
                    st.dates(), st.datetimes(timezones=st.just(timezone.utc)))
wrong_types = st.one_of(scalars, st.lists(scalars, max_size=3),
                        st.dictionaries(st.text(max_size=6), scalars, max_size=2))
numbers = st.one_of(st.sampled_from([0, -1, -1e-300, 1e-300, 1e300, -1e300, 1e9, 2**63, -2**63,
                                     0.5, 101, 3001, 86401, 1e-7, math.nan, math.inf, -math.inf]),
                    st.floats(allow_nan=True, allow_infinity=True), st.integers())
bad_dates = st.one_of(st.sampled_from([
    "2014-02-30T00:00:00Z", "2014-13-01T00:00:00Z", "2014-02-11", "2014-02-11T00:00:00",
    "2014-02-11T25:00:00Z", "2014-02-11T00:61:00Z", "yesterday", "", " ", "Z",
    "2014-02-11T00:00:00+25:00", "0001-01-01T00:00:00Z", "9999-12-31T23:59:59Z",
    "2014-02-11T00:00:00.123456789Z", "1950-01-01T00:00:00Z", "2014-02-11T00:00:00-23:59",
    "2014-02-11T00:00:00ZZ", "+2014-02-11T00:00:00Z", "2014-W07-2T00:00:00Z"]),
    st.dates(), st.datetimes(), st.text(alphabet="0123456789-:TZ+. ", max_size=25))
identifiers = st.from_regex(r"[A-Za-z_][A-Za-z0-9_]{0,11}", fullmatch=True)


@st.composite
def mutated_documents(draw):
    doc = copy.deepcopy(draw(st.sampled_from(SEEDS)))
    for _ in range(draw(st.integers(1, 3))):
        paths = list(_paths(doc))
        kind = draw(st.sampled_from(["delete", "retype", "number", "unknown", "date"]))
        if kind == "unknown":
            mappings = [()] + [p for p in paths if isinstance(_at(doc, p), dict)]
            _at(doc, draw(st.sampled_from(mappings)))[draw(identifiers)] = draw(wrong_types)
            continue
        if kind == "number":
            paths = [p for p in paths if isinstance(_at(doc, p), (int, float))] or paths
        elif kind == "date":
            paths = [p for p in paths if p[-1] in DATE_KEYS] or paths
        path = draw(st.sampled_from(paths))
        parent = _parent(doc, path)
        if kind == "delete":
            del parent[path[-1]]
        else:
            parent[path[-1]] = draw({"retype": wrong_types, "number": numbers, "date": bad_dates}[kind])
    return doc


@st.composite
def corrupted_text(draw):
    text = yaml.safe_dump(draw(st.sampled_from(SEEDS)), sort_keys=False)
    at = draw(st.integers(0, len(text)))
    if draw(st.booleans()):
        return text[:at] + draw(st.text(alphabet=":-[]{}#&*!|>'\"%@`,?\t\n ", min_size=1, max_size=6)) + text[at:]
    return text[:at]  # truncated


yaml_values = st.recursive(scalars, lambda inner: st.lists(inner, max_size=3)
                           | st.dictionaries(st.one_of(st.text(max_size=8), st.integers()), inner,
                                             max_size=3), max_leaves=8)

documents = st.one_of(  # mutated valid documents three times as often as each raw form
    mutated_documents().map(lambda d: ("mapping", d)),
    mutated_documents().map(lambda d: ("mapping", d)),
    mutated_documents().map(lambda d: ("mapping", d)),
    corrupted_text().map(lambda t: ("text", t)),
    yaml_values.map(lambda v: ("value", v)),
    st.text(max_size=60).map(lambda t: ("text", t)),
    st.binary(max_size=60).map(lambda b: ("bytes", b)),
)


def _keys(node, found: set) -> set:
    if isinstance(node, dict):
        for key, value in node.items():
            # as written, and as the one-line message escapes it (a key may hold \r or \n)
            for form in (str(key), str(key).replace("\r", "\\r").replace("\n", "\\n")):
                found.update(re.findall(r"[^.\[\]\s]+", form))
            _keys(value, found)
    elif isinstance(node, list):
        for value in node:
            _keys(value, found)
    return found


def _assert_names_a_field(line: str, path: Path, loaded) -> None:
    assert line.startswith("dragval: error: ") and "Traceback" not in line, line
    field, _, problem = line.removeprefix("dragval: error: ").partition(": ")
    assert problem, line
    if field == str(path):  # the file itself cannot be read as YAML text
        assert "YAML" in problem or "UTF-8" in problem, line
        return
    if field == "scenario":  # the whole document: not a mapping, or fields that disagree
        assert not isinstance(loaded, dict) or FIELD_NAMES & set(re.findall(r"\w+", problem)), line
        return
    tokens = re.findall(r"[^.\[\]\s]+", field)
    known = FIELD_NAMES | _keys(loaded, set())
    assert tokens and tokens[0] in known, line
    assert all(t in known or t in UNION_MEMBERS or t.isdigit() for t in tokens), line


COUNTS = {"documents": 0, "malformed": 0, "valid": 0}


def _check_one(folder: Path, example) -> None:
    form, content = example
    path = folder / "fuzz.yaml"
    if form == "bytes":
        path.write_bytes(content)
    else:
        path.write_text(content if form == "text" else yaml.safe_dump(content, sort_keys=False))

    direct = None
    if form == "mapping":
        try:
            direct = parse_scenario(content)
        except InputError as exc:
            direct = exc  # any other exception is a traceback and fails the test

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(["validate", str(path)])
    # split on newlines only: a message must stay one line even for a key holding '\n'
    lines = err.getvalue().strip().split("\n")
    COUNTS["documents"] += 1
    try:
        loaded = yaml.safe_load(path.read_text())
    except (yaml.YAMLError, UnicodeDecodeError):
        loaded = None
    if code == 2:
        COUNTS["malformed"] += 1
        message = "\n".join(lines)
        _assert_names_a_field(message, path, loaded)
        if isinstance(direct, InputError) and loaded == content and repr(loaded) == repr(content):
            # the file says what the mapping said (when YAML gave the mapping back unchanged:
            # equal is not enough, a datetime's fold=1 compares equal but YAML drops it and
            # the message quotes the value)
            assert message == f"dragval: error: {direct.one_line()}"
        return
    assert code == 0, (code, lines)
    COUNTS["valid"] += 1
    # valid after all: it must really be a scenario, the same one however it is read
    assert lines == [""] and ": ok (" in out.getvalue()
    # (digests, not ==, so the comparison does not depend on float identity)
    scenario = parse_scenario(loaded)
    assert parse_scenario(scenario.resolved_dict()).digest() == scenario.digest()
    if form == "mapping":
        assert direct.digest() == scenario.digest()


def test_malformed_scenarios_exit_2_naming_a_field(orekit):
    COUNTS.update(documents=0, malformed=0, valid=0)
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)

        @settings(max_examples=1500, deadline=None, database=None,
                  suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
        @given(documents)
        def check(example):
            _check_one(folder, example)

        check()
    assert COUNTS["malformed"] >= 1000, COUNTS
    assert COUNTS["valid"] > 0, COUNTS  # the escape hatch was exercised, so it is checked too


def test_seeds_are_valid():
    for seed in SEEDS:
        assert parse_scenario(copy.deepcopy(seed)).name == seed["name"]


def _variant(seed: dict, **changes) -> dict:
    doc = copy.deepcopy(seed)
    for dotted, value in changes.items():
        *parents, leaf = dotted.split(".")
        _at(doc, tuple(int(k) if k.isdigit() else k for k in parents))[leaf] = value
    return doc


# Found by the fuzzing above but rarely drawn there, so pinned; the same contract applies.
PINNED = {
    # iso_utc writes years below 1000 unpadded ('999-06-01T…'), which parse_utc then refuses
    "epoch before year 1000": _variant(BASE_SCENARIO, epoch="0999-06-01T00:00:00Z",
                                       schedule={"kind": "nominal"}),
    "interval in year 1": _variant(BASE_SCENARIO, **{
        "schedule.intervals.0.start_utc": "0001-01-01T00:00:00Z"}),
    # OverflowError: epoch + duration_days past 9999, or before year 1 once in UTC
    "run ends past year 9999": _variant(BASE_SCENARIO, epoch="9999-12-31T23:59:59Z",
                                        schedule={"kind": "nominal"}),
    "epoch before year 1 in UTC": _variant(BASE_SCENARIO, epoch="0001-01-01T00:00:00+01:00",
                                           schedule={"kind": "nominal"}),
    # check_planner lets the planner's ValueError out ("n_sat=1: phasing needs at least 2")
    "planner for one satellite": _variant(PLANNED, **{"fleet.count": 1}),
}


@pytest.mark.parametrize("doc", PINNED.values(), ids=PINNED)
def test_documents_found_by_fuzzing(tmp_path, orekit, doc):
    _check_one(tmp_path, ("mapping", doc))


def test_error_message_is_one_line_whatever_the_key(tmp_path, capsys):
    path = tmp_path / "key.yaml"
    path.write_text(yaml.safe_dump(_variant(BASE_SCENARIO, **{"fleet.orbit": {"\nX": 1}})))
    assert main(["validate", str(path)]) == 2
    assert len(capsys.readouterr().err.strip().split("\n")) == 1


@pytest.mark.parametrize("path, value", [
    (("fleet", "orbit", "raan_deg"), math.nan),
    (("fleet", "orbit", "arg_latitude_deg"), math.inf),
    (("spacecraft", "mass_kg"), math.inf),
])
def test_non_finite_numbers_are_refused(path, value):
    doc = copy.deepcopy(BASE_SCENARIO)
    doc.setdefault("spacecraft", {})
    _parent(doc, path)[path[-1]] = value
    with pytest.raises(InputError, match=".".join(path)):
        parse_scenario(doc)


def test_interval_errors_name_the_exact_field():
    doc = copy.deepcopy(BASE_SCENARIO)
    doc["schedule"]["intervals"][0]["satellite"] = 0.5
    with pytest.raises(InputError) as exc:
        parse_scenario(doc)
    assert exc.value.field == "schedule.intervals[0].satellite"

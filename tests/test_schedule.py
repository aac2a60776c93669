from pathlib import Path

import numpy as np
import pytest

from validation.config.errors import InputError
from validation.config.scenario import parse_scenario
from validation.config.schedule import resolve_profiles


def _profiles(doc):
    return resolve_profiles(parse_scenario(doc), Path("."))


def test_interval_becomes_two_switches(scenario_doc):
    p0, p1 = _profiles(scenario_doc)
    assert p0.switch_s == (3 * 3600.0, 9 * 3600.0)
    assert p0.areas_m2 == (0.225, 0.0371)
    assert p1.switch_s == ()
    area = p0.area_at(np.array([0.0, 3 * 3600.0 - 1, 3 * 3600.0, 9 * 3600.0 - 1, 9 * 3600.0]))
    assert area.tolist() == [0.0371, 0.0371, 0.225, 0.225, 0.0371]


def test_adjacent_intervals_merge_and_equal_areas_do_not_switch(scenario_doc):
    scenario_doc["schedule"]["intervals"] = [
        {"satellite": 0, "start_utc": "2014-02-11T01:00:00Z", "end_utc": "2014-02-11T02:00:00Z"},
        {"satellite": 0, "start_utc": "2014-02-11T02:00:00Z", "end_utc": "2014-02-11T03:00:00Z"},
        {"satellite": 1, "start_utc": "2014-02-11T01:00:00Z", "end_utc": "2014-02-11T02:00:00Z",
         "area_m2": 0.0371},
    ]
    p0, p1 = _profiles(scenario_doc)
    assert p0.switch_s == (3600.0, 3 * 3600.0)
    assert p1.switch_s == ()


def test_intermediate_area_and_names(scenario_doc):
    scenario_doc["schedule"]["intervals"] = [
        {"satellite": "sat1", "start_utc": "2014-02-11T01:00:00Z", "end_utc": "2014-02-11T02:00:00Z",
         "area_m2": 0.1}]
    _, p1 = _profiles(scenario_doc)
    assert p1.areas_m2 == (0.1, 0.0371)


@pytest.mark.parametrize("change, field", [
    ({"satellite": 7}, "satellite"),
    ({"satellite": "nosuch"}, "satellite"),
    ({"end_utc": "2014-02-11T02:00:00Z"}, "end_utc"),
    ({"end_utc": "2014-02-13T00:00:00Z"}, "intervals[0]"),
    ({"area_m2": 0.3}, "area_m2"),
])
def test_bad_intervals_name_the_field(scenario_doc, change, field):
    scenario_doc["schedule"]["intervals"][0].update(change)
    with pytest.raises(InputError) as err:
        _profiles(scenario_doc)
    assert field in err.value.one_line()


def test_overlap_is_rejected(scenario_doc):
    scenario_doc["schedule"]["intervals"].append(
        {"satellite": 0, "start_utc": "2014-02-11T08:00:00Z", "end_utc": "2014-02-11T10:00:00Z"})
    with pytest.raises(InputError, match="overlap"):
        _profiles(scenario_doc)

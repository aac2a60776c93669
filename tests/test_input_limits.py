"""The limits and folder rule of scenario inputs (issue 13), checked below the CLI: schedule CSVs
come only from the scenario's folder tree and stop at their size limits while being read;
baselines are read with the same care as scenarios."""

import copy
import os

import pytest
import yaml
from conftest import BASE_SCENARIO

from validation.config import scenario as scenario_module
from validation.config.errors import InputError
from validation.config.scenario import json_schema, load_scenario, parse_scenario
from validation.config.schedule import resolve_profiles
from validation.ops import baseline

HEADER = "satellite,start_utc,end_utc,area_m2\n"
ROW = "0,2014-02-11T01:00:00Z,2014-02-11T02:00:00Z,0.1\n"


def _csv_scenario(folder, file, csv_text=None, csv_at=None):
    doc = copy.deepcopy(BASE_SCENARIO)
    doc["schedule"] = {"kind": "csv", "file": file}
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "s.yaml").write_text(yaml.safe_dump(doc))
    if csv_text is not None:
        target = folder / (csv_at or file)
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(csv_text)
    return folder / "s.yaml"


def _profiles(path):
    return resolve_profiles(*load_scenario(path))


def test_csv_schedule_in_a_subfolder_and_through_an_inner_symlink_is_read(tmp_path):
    path = _csv_scenario(tmp_path, "plans/a.csv", HEADER + ROW)
    os.symlink("plans", tmp_path / "link")
    assert _profiles(path)[0].switch_s == (3600.0, 7200.0)
    path = _csv_scenario(tmp_path, "link/a.csv")
    assert _profiles(path)[0].switch_s == (3600.0, 7200.0)


def test_csv_schedule_outside_the_scenario_folder_is_refused_even_via_symlink(tmp_path):
    (tmp_path / "secret.csv").write_text(HEADER + ROW)
    path = _csv_scenario(tmp_path / "scen", "s.csv")
    os.symlink("../secret.csv", tmp_path / "scen" / "s.csv")
    with pytest.raises(InputError, match="leads outside the scenario's folder") as err:
        _profiles(path)
    assert err.value.field == "schedule.file"


def test_csv_header_error_names_the_expected_header_and_quotes_nothing(tmp_path):
    path = _csv_scenario(tmp_path, "s.csv", "AWS_SECRET=hunter2,b,c,d\n" + ROW)
    with pytest.raises(InputError, match="satellite,start_utc,end_utc,area_m2") as err:
        _profiles(path)
    assert "hunter2" not in err.value.one_line()


def test_csv_reading_stops_at_the_interval_limit_before_later_rows(tmp_path, monkeypatch):
    monkeypatch.setattr(scenario_module, "MAX_INTERVALS", 3)
    # a broken row after the limit is never reached: rows are checked as they are read
    path = _csv_scenario(tmp_path, "s.csv", HEADER + ROW * 4 + "garbage\n")
    with pytest.raises(InputError, match="more than 3 intervals"):
        _profiles(path)


def test_csv_of_100001_intervals_is_refused(tmp_path):
    rows = "".join(f"{k % 2},2014-02-11T00:00:00Z,2014-02-11T00:00:01Z,0.1\n" for k in range(100_001))
    path = _csv_scenario(tmp_path, "s.csv", HEADER + rows)
    with pytest.raises(InputError, match="more than 100000 intervals"):
        _profiles(path)


def test_csv_with_a_field_above_the_csv_module_limit_is_refused(tmp_path):
    path = _csv_scenario(tmp_path, "s.csv", HEADER + '"' + "x" * 200_000 + '",a,b,c\n')
    with pytest.raises(InputError, match="line"):
        _profiles(path)


def test_deeply_nested_baseline_is_refused_naming_the_file(tmp_path):
    path = tmp_path / "deep.yaml"
    path.write_text("[" * 1000 + "]" * 1000)
    with pytest.raises(InputError, match="nests too deeply") as err:
        baseline.load(path)
    assert err.value.field == str(path)


def test_baseline_path_that_is_a_folder_is_refused_naming_it(tmp_path):
    path = tmp_path / "demo.yaml"
    path.mkdir()
    with pytest.raises(InputError, match="is not a file") as err:
        baseline.load(path)
    assert err.value.field == str(path)


def test_baseline_with_a_repeated_key_is_refused(tmp_path):
    path = tmp_path / "b.yaml"
    path.write_text("- metric: a\n  value: 1.0\n  value: 2.0\n  tolerance: 0.1\n  why: test\n")
    with pytest.raises(InputError, match=r"twice \(lines 2 and 3\)") as err:
        baseline.load(path)
    assert err.value.field == f"{path} [0].value"


def test_yaml_merge_keys_may_still_override(tmp_path):
    path = tmp_path / "m.yaml"
    path.write_text(yaml.safe_dump(BASE_SCENARIO) +
                    "spacecraft:\n  <<: {mass_kg: 4.9, drag_coefficient: 2.2}\n  mass_kg: 5.5\n")
    scenario, _ = load_scenario(path)
    assert scenario.spacecraft.mass_kg == 5.5


@pytest.mark.parametrize("changes", [{"sample_step_s": 1e-9},
                                     {"duration_days": 3650, "sample_step_s": 0.1}])
def test_sample_steps_overflowing_orekits_int_sample_count_are_refused_by_the_schema(changes):
    # the CLI's row budget catches these too, but not with --yes-large nor in the library
    with pytest.raises(InputError) as err:
        parse_scenario(dict(copy.deepcopy(BASE_SCENARIO), **changes))
    assert err.value.field == "sample_step_s"


def test_whole_numbers_are_still_accepted_where_a_float_is_expected():
    doc = copy.deepcopy(BASE_SCENARIO)
    doc["spacecraft"] = {"mass_kg": 5, "area_max_m2": 1}
    sc = parse_scenario(doc)
    assert sc.spacecraft.mass_kg == 5.0 and isinstance(sc.spacecraft.mass_kg, float)


def test_resolved_scenario_reads_back_under_strict_types():
    sc = parse_scenario(copy.deepcopy(BASE_SCENARIO))
    assert parse_scenario(sc.resolved_dict()).digest() == sc.digest()


def test_schema_shows_the_bounds_in_the_field_descriptions():
    schema = json_schema()["$defs"]
    assert "10,000 kg" in schema["Spacecraft"]["properties"]["mass_kg"]["description"]
    assert "0.1" in json_schema()["properties"]["sample_step_s"]["description"]
    assert "1990" in json_schema()["properties"]["epoch"]["description"]
    assert "inside the YAML's folder" in schema["CsvSchedule"]["properties"]["file"]["description"]

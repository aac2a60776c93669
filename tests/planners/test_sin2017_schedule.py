"""Plan -> schedule table: merged runs, ISO 'Z' times, lossless round trip."""

import numpy as np
import pandas as pd
import pytest

from validation.planners.sin2017.schedule import COLUMNS, plan_to_schedule, schedule_to_plan

EPOCH = "2018-01-01T00:00:00Z"


def test_merges_consecutive_equal_days():
    u = np.array([[0.0371, 0.0371, 0.225, 0.225, 0.225],
                  [0.1, 0.1 + 1e-12, 0.1, 0.2, 0.1]])
    df = plan_to_schedule(u, EPOCH)
    assert list(df.columns) == COLUMNS
    assert df.to_dict("records") == [
        {"satellite": 0, "start_utc": "2018-01-01T00:00:00Z", "end_utc": "2018-01-03T00:00:00Z", "area_m2": 0.0371},
        {"satellite": 0, "start_utc": "2018-01-03T00:00:00Z", "end_utc": "2018-01-06T00:00:00Z", "area_m2": 0.225},
        {"satellite": 1, "start_utc": "2018-01-01T00:00:00Z", "end_utc": "2018-01-04T00:00:00Z", "area_m2": 0.1},
        {"satellite": 1, "start_utc": "2018-01-04T00:00:00Z", "end_utc": "2018-01-05T00:00:00Z", "area_m2": 0.2},
        {"satellite": 1, "start_utc": "2018-01-05T00:00:00Z", "end_utc": "2018-01-06T00:00:00Z", "area_m2": 0.1},
    ]


def test_round_trip_and_coverage():
    rng = np.random.default_rng(0)
    u = rng.choice([0.0371, 0.1, 0.225], size=(7, 71))
    df = plan_to_schedule(u, "2018-03-10T12:00:00Z")
    np.testing.assert_array_equal(schedule_to_plan(df, "2018-03-10T12:00:00Z", 71), u)
    span = pd.to_datetime(df["end_utc"]) - pd.to_datetime(df["start_utc"])
    assert (span.groupby(df["satellite"]).sum() == pd.Timedelta(days=71)).all()
    assert df["start_utc"].str.endswith("Z").all() and df["end_utc"].str.endswith("Z").all()


def test_rejects_a_naive_epoch_and_a_flat_plan():
    with pytest.raises(ValueError):
        plan_to_schedule(np.ones((2, 3)), "2018-01-01T00:00:00")
    with pytest.raises(ValueError):
        plan_to_schedule(np.ones(3), EPOCH)

"""The planned-trajectory and planned-schedule schema (planners/plan.py), on synthetic frames."""

import math

import numpy as np
import pandas as pd
import pytest

from validation.config.constants import EARTH_MU_M3_S2
from validation.planners.plan import (
    SCHEDULE_COLUMNS,
    TRAJECTORY_COLUMNS,
    PlannedTrajectoryError,
    PlanResult,
    arglat_unwrapped_deg,
    check_planned_schedule,
    check_planned_trajectory,
    planned_schedule,
    trajectory_frame,
)

EPOCH = "2014-02-11T00:00:00Z"
NAMES = ["sat0", "sat1", "sat2"]


def _frame(step_s=86400.0, days=5, sma_km=6778.137):
    """Three satellites on circular Keplerian orbits, 1 deg apart, sampled every step_s."""
    t = np.arange(0.0, days * 86400.0 + 1, step_s)
    n_deg_s = math.degrees(math.sqrt(EARTH_MU_M3_S2 / (sma_km * 1e3) ** 3))
    arglat = np.array([10.0 - k + n_deg_s * t for k in range(3)])
    return trajectory_frame(EPOCH, NAMES, t, arglat, np.full((3, t.size), sma_km),
                            np.full((3, t.size), 0.0371)), arglat


def test_trajectory_frame_follows_the_schema():
    frame, arglat = _frame()
    assert tuple(frame.columns) == TRAJECTORY_COLUMNS
    assert str(frame["time_utc"].dtype) == "datetime64[ns, UTC]"
    assert frame["sat_index"].dtype == np.int32 and frame["elapsed_s"].dtype == np.float64
    assert check_planned_trajectory(frame, NAMES) is frame
    assert frame["arglat_deg"].between(0, 360, inclusive="left").all()
    assert frame["arglat_deg"].to_numpy() == pytest.approx(np.mod(arglat, 360).ravel(), abs=1e-9)
    assert frame["time_utc"].iloc[1] == pd.Timestamp("2014-02-12T00:00:00Z")
    assert frame["satellite"].tolist()[:2] == ["sat0", "sat0"] and frame["sat_index"].iloc[-1] == 2


def test_tiny_negative_angles_wrap_to_zero_not_360():
    frame = trajectory_frame(EPOCH, ["a"], [0.0], [[-1e-17]], [[6778.0]], [[0.0371]])
    assert frame["arglat_deg"].iloc[0] == 0.0
    check_planned_trajectory(frame)


def _drop_row(f):
    return f.drop(index=4).reset_index(drop=True)


def _shift_time(f):
    f = f.copy()
    f.loc[3, "time_utc"] += pd.Timedelta(seconds=1)
    return f


@pytest.mark.parametrize("mutate, message", [
    (lambda f: f.drop(columns="area_m2"), "columns"),
    (lambda f: f[list(reversed(f.columns))], "columns"),
    (lambda f: f.astype({"sat_index": "int64"}), "sat_index is int64"),
    (lambda f: f.assign(elapsed_s=f["elapsed_s"].astype("float32")), "elapsed_s is float32"),
    (lambda f: f.assign(time_utc=f["time_utc"].dt.tz_localize(None)), "time_utc is datetime64"),
    (lambda f: f.assign(satellite=f["sat_index"]), "satellite is not text"),
    (lambda f: f.assign(sma_km=f["sma_km"].where(f.index != 2)), "sma_km has NaN"),
    (lambda f: f.assign(arglat_deg=f["arglat_deg"].where(f.index != 2, 360.0)), r"outside \[0, 360\)"),
    (lambda f: f.assign(area_m2=f["area_m2"].where(f.index != 2, 0.0)), "area_m2 is not positive"),
    (lambda f: f.sort_values(["elapsed_s", "sat_index"]).reset_index(drop=True), "sorted by sat_index"),
    (_drop_row, "every satellite has every time step"),
    (lambda f: f.assign(satellite=f["satellite"].where(f.index != 0, "sat9")), "one to one"),
    (lambda f: f.assign(elapsed_s=f["elapsed_s"].where(f["sat_index"] != 1, f["elapsed_s"] + 1)),
     "every satellite has every time step"),
    (_shift_time, "time_utc is not epoch"),
])
def test_each_fault_is_named(mutate, message):
    frame, _ = _frame()
    with pytest.raises(PlannedTrajectoryError, match=message):
        check_planned_trajectory(mutate(frame))


def test_names_must_be_the_fleets_in_order():
    frame, _ = _frame()
    with pytest.raises(PlannedTrajectoryError, match="not the fleet's"):
        check_planned_trajectory(frame, ["sat1", "sat0", "sat2"])


def test_time_must_increase_strictly():
    frame = trajectory_frame(EPOCH, ["a"], [0.0, 60.0], [[0.0, 1.0]], [[6778.0] * 2], [[0.0371] * 2])
    frame.loc[1, ["elapsed_s", "time_utc"]] = [0.0, frame.loc[0, "time_utc"]]
    with pytest.raises(PlannedTrajectoryError, match="increase strictly"):
        check_planned_trajectory(frame)


@pytest.mark.parametrize("step_s", [60.0, 5550.0, 6 * 3600.0, 86400.0])
def test_arglat_unwraps_on_any_planner_grid(step_s):
    """A day is ~15.5 revolutions at 400 km: the turns come from the planned sma, not the samples."""
    frame, arglat = _frame(step_s=step_s)
    unwrapped = arglat_unwrapped_deg(frame)
    assert list(unwrapped.columns) == NAMES
    assert unwrapped.to_numpy().T == pytest.approx(arglat - 360.0 * np.floor(arglat[:, :1] / 360.0),
                                                   abs=1e-6)


def _schedule():
    return pd.DataFrame({"satellite": [1, 0, 0],
                         "start_utc": ["2014-02-11T00:00:00Z", "2014-02-12T00:00:00.5Z", "2014-02-11T00:00:00Z"],
                         "end_utc": ["2014-02-13T00:00:00Z", "2014-02-13T00:00:00Z", "2014-02-12T00:00:00.5Z"],
                         "area_m2": [0.225, 0.0371, 0.225]})


def test_planned_schedule_is_tidy_and_sorted():
    table = planned_schedule(_schedule(), NAMES)
    assert tuple(table.columns) == SCHEDULE_COLUMNS
    assert table["satellite"].tolist() == ["sat0", "sat0", "sat1"]
    assert table["sat_index"].dtype == np.int32
    assert str(table["start_utc"].dtype) == "datetime64[ns, UTC]"
    assert table["start_utc"].iloc[1] == pd.Timestamp("2014-02-12T00:00:00.5Z")
    assert table["area_m2"].tolist() == [0.225, 0.0371, 0.225]


def test_planned_schedule_refuses_overlap_and_unknown_satellites():
    bad = _schedule()
    bad.loc[2, "end_utc"] = "2014-02-12T12:00:00Z"
    with pytest.raises(PlannedTrajectoryError, match="overlap"):
        planned_schedule(bad, NAMES)
    with pytest.raises(PlannedTrajectoryError, match="outside 0 ... 0"):
        planned_schedule(_schedule(), ["sat0"])
    table = planned_schedule(_schedule(), NAMES)
    with pytest.raises(PlannedTrajectoryError, match="do not match"):
        check_planned_schedule(table, ["x", "y", "z"])


def test_plan_result_schedule_table_takes_names_from_its_trajectory():
    frame, _ = _frame()
    result = PlanResult("test", _schedule(), pd.DataFrame(), trajectory=frame)
    assert result.schedule_table()["satellite"].tolist() == ["sat0", "sat0", "sat1"]
    with pytest.raises(ValueError, match="needs the scenario"):
        PlanResult("test", _schedule(), pd.DataFrame()).schedule_table()


def test_schema_survives_a_parquet_round_trip(tmp_path):
    """What a run folder would store (planned_trajectory.parquet) reads back valid."""
    frame, _ = _frame()
    frame.to_parquet(tmp_path / "planned_trajectory.parquet")
    check_planned_trajectory(pd.read_parquet(tmp_path / "planned_trajectory.parquet"), NAMES)
    table = planned_schedule(_schedule(), NAMES)
    table.to_parquet(tmp_path / "planned_schedule.parquet")
    check_planned_schedule(pd.read_parquet(tmp_path / "planned_schedule.parquet"), NAMES)

"""Table builder: replay hook, "not run" cells, files written."""

import pandas as pd

from validation.planners.sin2017.model import Sin2017Params
from validation.reports.sin_2017 import NOT_RUN, REPLAY_COLUMNS, build_tables

FAST = dict(params=Sin2017Params(n_steps=55), fleet_sizes=(2,), nlp_sizes=(), figures=False,
            mpc_ipm=False)


def test_without_replay_columns_say_not_run(tmp_path):
    df = build_tables(tmp_path, **FAST)
    assert set(df["case_id"]) == {"lp_n2", "mpc_highs_n2"}
    for col in REPLAY_COLUMNS:
        assert (df[col] == NOT_RUN).all()
    for ext in ("md", "csv", "tex"):
        assert (tmp_path / f"planner_table.{ext}").stat().st_size > 0
    assert len(pd.read_csv(tmp_path / "planner_table.csv")) == 2


def test_replay_callback_fills_its_columns(tmp_path):
    seen = []

    def replay(schedule, meta):
        seen.append((schedule, meta))
        return {"orekit_const_drop_km": 1.5}

    df = build_tables(tmp_path, replay, **FAST)
    assert len(seen) == 2
    schedule, meta = seen[0]
    assert list(schedule.columns) == ["satellite", "start_utc", "end_utc", "area_m2"]
    assert meta["params"]["n_sat"] == 2 and meta["epoch_utc"].endswith("Z")
    assert (df["orekit_const_drop_km"] == 1.5).all()
    assert (df["orekit_var_drop_km"] == NOT_RUN).all()


def test_infeasible_lp_row_has_no_plan_and_a_relaxed_companion(tmp_path):
    # N = 2 needs 51 days to open 180 deg; at 50 the LP is infeasible
    df = build_tables(tmp_path, lambda s, m: {}, **{**FAST, "params": Sin2017Params(n_steps=50)})
    lp = df.set_index("case_id")
    assert not lp.loc["lp_n2", "planner_feasible"]
    assert "infeasible" in lp.loc["lp_n2", "status"]
    assert (lp.loc["lp_n2", list(REPLAY_COLUMNS)] == "no plan").all()
    assert lp.loc["lp_relaxed_n2", "eps_theta_deg"] > 0.1
    assert lp.loc["lp_relaxed_n2", "orekit_const_drop_km"] == NOT_RUN


def test_scaling_study_fits_a_power_law_and_draws_it(tmp_path):
    from validation.reports.sin_2017 import scaling_study, write_scaling_summary

    df, fits = scaling_study(tmp_path, params=Sin2017Params(n_steps=55), fleet_sizes=(2, 3, 4),
                             fit_from=2, with_mpc=False)
    assert list(df["N"]) == [2, 3, 4] and (df["lp_time_s"] > 0).all()
    assert set(fits) == {"lp_time_s", "lp_cpu_s"}
    assert (tmp_path / "fig_scaling.png").stat().st_size > 0
    text = write_scaling_summary(tmp_path, df, fits).read_text()
    assert "N^3" in text and "lp_time_s" in text

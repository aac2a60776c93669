"""Planner-side tables and figures for the Sin 2017 / Andenmatten 2018 reproduction.

`build_tables` runs every planner case, writes Markdown, CSV and LaTeX beside the published
numbers, and leaves room for the Orekit replay: pass ``replay(schedule_df, plan_meta) -> dict``
and its values fill the `REPLAY_COLUMNS`; without it (or for a key it does not return) the cells
read "not run". `scaling_study` times LP and MPC against N. Figures follow the papers: area
commands and spacing against time.

Every "model" metric is the plan re-simulated in the discrete nonlinear model, the common yardstick
for all planners; "predicted" is what the planner itself believed (the LP's frozen-reference
prediction, the MPC plant, the NLP's own model).
"""

from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np
import pandas as pd

from ..planners.sin2017.lp import (
    InfeasibleLP,
    build_problem,
    meets_terminal_constraints,
    plan_open_loop,
    try_solve_lp,
)
from ..planners.sin2017.model import (
    Sin2017Params,
    initial_state,
    propagate,
    relative_rate_rad_s,
    spacing_error_rad,
)
from ..planners.sin2017.mpc import run_mpc
from ..planners.sin2017.nlp import solve_nlp
from ..planners.sin2017.schedule import plan_to_schedule

# The planner model has no epoch dependence; the Orekit replay's variable-density runs do, so
# the epoch is a parameter and is written into every plan_meta.
DEFAULT_EPOCH_UTC = "2018-01-01T00:00:00Z"

# Published altitude drops (km): Sin 2017 and the 2018 recreation (Andenmatten et al.).
PUBLISHED_KM = {
    ("lp", 105): {"sin2017": 11.64, "recreation": 11.55},
    ("mpc", 105): {"sin2017": 10.71, "recreation": 11.16},
    ("lp", 5): {"recreation": 7.94},
    ("mpc", 5): {"recreation": 8.06},
    ("nlp", 5): {"recreation": 7.13},
}

# Filled by the lead's Orekit replay callback; each key is optional.
REPLAY_COLUMNS = {
    "orekit_const_drop_km": "Orekit, constant density: drop (km)",
    "orekit_const_spacing_err_deg": "Orekit, constant density: worst spacing error (deg)",
    "orekit_var_drop_km": "Orekit, variable density: drop (km)",
    "orekit_var_spacing_err_deg": "Orekit, variable density: worst spacing error (deg)",
}
NOT_RUN = "not run"

Replay = Callable[[pd.DataFrame, dict], dict]


@dataclass
class Case:
    """One planner run: its plan (None when there is none) and what we measured."""

    case_id: str
    family: str          # lp | mpc | nlp: which published numbers it is compared with
    label: str
    params: Sin2017Params
    u_m2: np.ndarray | None
    metrics: dict
    trajectory: dict = field(default_factory=dict)   # dtheta_rad N x (T+1) for the figures


def model_metrics(u_m2: np.ndarray, p: Sin2017Params) -> dict:
    """Plan re-simulated in the discrete nonlinear model from the common initial orbit."""
    sim = propagate(initial_state(p), u_m2, p)
    return {
        "model_drop_km": float(np.max(-sim.dr_m[:, -1])) / 1e3,
        "model_spacing_err_deg": math.degrees(
            float(np.max(np.abs(spacing_error_rad(sim.dtheta_rad[:, -1]))))),
        "model_rate_rad_s": float(np.max(np.abs(relative_rate_rad_s(sim.domega_rad_s[:, -1])))),
        "met_in_model": meets_terminal_constraints(sim.dtheta_rad[:, -1], sim.domega_rad_s[:, -1], p),
        "_dtheta": sim.dtheta_rad,
    }


def _case_from_plan(case_id, family, label, p, u, predicted_drop_m, predicted_err_rad,
                    planner_ok, status, seconds, extra=None) -> Case:
    m = model_metrics(u, p)
    dtheta = m.pop("_dtheta")
    metrics = {"predicted_drop_km": predicted_drop_m / 1e3,
               "predicted_spacing_err_deg": math.degrees(float(np.max(np.abs(predicted_err_rad)))),
               **m, "planner_feasible": planner_ok, "status": status, "solve_time_s": seconds,
               **(extra or {})}
    return Case(case_id, family, label, p, u, metrics, {"dtheta_rad": dtheta})


def lp_cases(p: Sin2017Params) -> list[Case]:
    """Open-loop LP; when infeasible also the LP at the smallest feasible eps_theta."""
    n = p.n_sat
    t0 = time.perf_counter()
    try:
        plan = plan_open_loop(p)
    except InfeasibleLP as exc:
        seconds = time.perf_counter() - t0
        e_min = exc.min_eps_theta_rad
        cases = [Case(f"lp_n{n}", "lp", "LP open loop", p, None, {
            "planner_feasible": False, "solve_time_s": seconds,
            "status": f"infeasible ({exc.family}); smallest feasible eps_theta "
                      f"{math.degrees(e_min):.4f} deg"})]
        # The boundary itself is feasible to the solver's tolerance; a hair above it, robustly.
        relaxed = p.with_edges(eps_theta_deg=math.degrees(e_min) * (1 + 1e-6))
        t0 = time.perf_counter()
        plan = plan_open_loop(relaxed)
        cases.append(_case_from_plan(
            f"lp_relaxed_n{n}", "lp", f"LP open loop, eps_theta = {math.degrees(e_min):.4f} deg",
            relaxed, plan.u_m2, plan.predicted_drop_m, plan.spacing_error_rad, True,
            plan.message, time.perf_counter() - t0))
        return cases
    return [_case_from_plan(f"lp_n{n}", "lp", "LP open loop", p, plan.u_m2, plan.predicted_drop_m,
                            plan.spacing_error_rad, True, plan.message,
                            time.perf_counter() - t0)]


def mpc_case(p: Sin2017Params, lp_method: str = "highs") -> Case:
    res = run_mpc(p, lp_method=lp_method)
    relaxed = [(d.day, d.max_slack_spacing_deg, d.max_slack_rate_rad_s)
               for d in res.days if d.relaxed]
    label = "MPC (shrinking horizon)" + ("" if lp_method == "highs" else f", {lp_method}")
    status = (f"{len(relaxed)} relaxed day(s): " + "; ".join(
        f"day {d}: {s:.3g} deg, {w:.3g} rad/s" for d, s, w in relaxed)) if relaxed else "no relaxed day"
    case = _case_from_plan(f"mpc_{lp_method}_n{p.n_sat}", "mpc", label, p, res.u_m2,
                           res.final_drop_m, res.final_spacing_error_rad, res.feasible, status,
                           res.wall_time_s, {"lp_solve_time_s": res.solve_time_s,
                                             "relaxed_days": [d for d, _, _ in relaxed]})
    case.trajectory["dtheta_rad"] = res.dtheta_rad
    return case


def nlp_case(p: Sin2017Params, enforce_rate: bool = True) -> Case:
    res = solve_nlp(p, enforce_rate=enforce_rate)
    suffix = "" if enforce_rate else " without rate constraint (what fmincon's 1e-6 tolerance solves)"
    return _case_from_plan(f"nlp{'' if enforce_rate else '_norate'}_n{p.n_sat}", "nlp",
                           "NLP (CasADi + IPOPT)" + suffix, p, res.u_m2, res.drop_m,
                           res.spacing_error_rad, res.feasible,
                           f"{res.ipopt_status}, {res.iterations} it", res.solve_time_s + res.build_time_s,
                           {"ipopt_solve_time_s": res.solve_time_s})


def run_cases(p: Sin2017Params | None = None, fleet_sizes=(5, 105), nlp_sizes=(5, 105),
              mpc_ipm: bool = True) -> list[Case]:
    base = p or Sin2017Params()
    cases = []
    for n in fleet_sizes:
        q = base.with_edges(n_sat=n)
        cases += lp_cases(q)
        cases.append(mpc_case(q))
        if mpc_ipm:
            cases.append(mpc_case(q, "highs-ipm"))
        if n in nlp_sizes:
            cases.append(nlp_case(q))
            if n == 5:
                cases.append(nlp_case(q, enforce_rate=False))
    return cases


def plan_meta(case: Case, epoch_utc: str) -> dict:
    """What a replay needs beside the schedule: constants, epoch and the planner's numbers."""
    return {"case_id": case.case_id, "label": case.label, "epoch_utc": epoch_utc,
            "params": asdict(case.params),
            **{k: v for k, v in case.metrics.items() if not k.startswith("_")}}


def _replay_cells(case: Case, replay: Replay | None, epoch_utc: str) -> dict:
    if case.u_m2 is None:
        return {k: "no plan" for k in REPLAY_COLUMNS}
    if replay is None:
        return {k: NOT_RUN for k in REPLAY_COLUMNS}
    schedule = plan_to_schedule(case.u_m2, epoch_utc, case.params.dt_s)
    try:
        got = replay(schedule, plan_meta(case, epoch_utc))
    except Exception as exc:  # one failed replay must not lose the other rows
        return {k: f"failed: {type(exc).__name__}: {exc}"[:120] for k in REPLAY_COLUMNS}
    return {k: got.get(k, NOT_RUN) for k in REPLAY_COLUMNS}


def table_frame(cases: list[Case], replay: Replay | None = None,
                epoch_utc: str = DEFAULT_EPOCH_UTC) -> pd.DataFrame:
    rows = []
    for c in cases:
        pub = PUBLISHED_KM.get((c.family, c.params.n_sat), {})
        m = c.metrics
        rows.append({
            "case_id": c.case_id, "N": c.params.n_sat,
            "T_days": c.params.n_steps * c.params.dt_s / 86400, "method": c.label,
            "eps_theta_deg": math.degrees(c.params.eps_theta_rad),
            "predicted_drop_km": m.get("predicted_drop_km", math.nan),
            "model_drop_km": m.get("model_drop_km", math.nan),
            "model_spacing_err_deg": m.get("model_spacing_err_deg", math.nan),
            "model_rate_rad_s": m.get("model_rate_rad_s", math.nan),
            "planner_feasible": m["planner_feasible"],
            "met_in_model": m.get("met_in_model", False),
            "solve_time_s": m["solve_time_s"],
            "published_sin2017_km": pub.get("sin2017", math.nan),
            "published_recreation_km": pub.get("recreation", math.nan),
            **_replay_cells(c, replay, epoch_utc),
            "status": m["status"],
        })
    return pd.DataFrame(rows)


def _fmt(value) -> str:
    if isinstance(value, (bool, np.bool_)):
        return "yes" if value else "no"
    if isinstance(value, float):
        if math.isnan(value):
            return "—"
        if value != 0 and (abs(value) < 1e-3 or abs(value) >= 1e5):
            return f"{value:.2e}"
        return f"{value:.4g}" if abs(value) < 100 else f"{value:.1f}"
    return str(value)


def to_markdown(df: pd.DataFrame) -> str:
    head = "| " + " | ".join(df.columns) + " |"
    rule = "|" + "|".join("---" for _ in df.columns) + "|"
    body = ["| " + " | ".join(_fmt(v).replace("|", "/") for v in row) + " |"
            for row in df.itertuples(index=False)]
    return "\n".join([head, rule, *body]) + "\n"


def _tex(text: str) -> str:
    for a, b in (("\\", r"\textbackslash{}"), ("_", r"\_"), ("%", r"\%"), ("&", r"\&"),
                 ("#", r"\#"), ("$", r"\$"), ("—", "--")):
        text = text.replace(a, b)
    return text


def to_latex(df: pd.DataFrame) -> str:
    lines = [r"\begin{tabular}{" + "l" * len(df.columns) + "}", r"\hline",
             " & ".join(_tex(c) for c in df.columns) + r" \\", r"\hline"]
    lines += [" & ".join(_tex(_fmt(v)) for v in row) + r" \\" for row in df.itertuples(index=False)]
    lines += [r"\hline", r"\end{tabular}"]
    return "\n".join(lines) + "\n"


def write_table(df: pd.DataFrame, out_dir: Path, stem: str) -> list[Path]:
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = [out_dir / f"{stem}.md", out_dir / f"{stem}.csv", out_dir / f"{stem}.tex"]
    paths[0].write_text(to_markdown(df))
    df.to_csv(paths[1], index=False)
    paths[2].write_text(to_latex(df))
    return paths


def plot_case(case: Case, path: Path) -> Path:
    """Area commands and sequential spacing (nonlinear model) against time, as in the papers."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    p, u = case.params, case.u_m2
    days = np.arange(u.shape[1] + 1) * p.dt_s / 86400
    fig, (ax_u, ax_s) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for i in range(u.shape[0]):
        ax_u.step(days, np.append(u[i], u[i, -1]), where="post", lw=0.8)
    ax_u.set_ylabel("area command (m²)")
    ax_u.set_title(f"{case.label}, N = {p.n_sat}")
    dth = case.trajectory["dtheta_rad"]
    spacing_deg = np.degrees(dth[:-1] - dth[1:])  # theta_i - theta_{i+1}, without the wrap row
    for row in spacing_deg:
        ax_s.plot(days, row, lw=0.8)
    ax_s.axhline(360 / p.n_sat, color="k", ls="--", lw=0.8, label="360°/N")
    ax_s.set_xlabel("time (days)")
    ax_s.set_ylabel("spacing θᵢ − θᵢ₊₁ (deg)")
    ax_s.legend(loc="upper left")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def build_tables(out_dir, replay: Replay | None = None, *, params: Sin2017Params | None = None,
                 fleet_sizes=(5, 105), nlp_sizes=(5, 105), epoch_utc: str = DEFAULT_EPOCH_UTC,
                 figures: bool = True, mpc_ipm: bool = True) -> pd.DataFrame:
    """Run the planner cases and write planner_table.{md,csv,tex} (+ PNG figures) to out_dir."""
    out = Path(out_dir)
    cases = run_cases(params, fleet_sizes, nlp_sizes, mpc_ipm)
    df = table_frame(cases, replay, epoch_utc)
    write_table(df, out, "planner_table")
    if figures:
        for c in cases:
            if c.u_m2 is not None:
                plot_case(c, out / f"fig_{c.case_id}.png")
    return df


def scaling_study(out_dir, *, params: Sin2017Params | None = None,
                  fleet_sizes=(2, 5, 10, 20, 35, 50, 75, 105), fit_from: int = 10,
                  with_mpc: bool = True) -> tuple[pd.DataFrame, dict]:
    """Solve time against N at the params' horizon for the LP and the MPC; log-log fit and PNG.

    LP time includes building the problem (reference propagation) and is the time to a verified
    answer, which at large N may be a proof of infeasibility (column lp_outcome says which).
    Process CPU time is recorded beside wall time: on a shared machine it is the steadier one.
    """
    base = params or Sin2017Params()
    rows = []
    for n in fleet_sizes:
        q = base.with_edges(n_sat=n)
        t0, c0 = time.perf_counter(), time.process_time()
        plan = try_solve_lp(build_problem(initial_state(q), q))
        row = {"N": n, "lp_time_s": time.perf_counter() - t0, "lp_cpu_s": time.process_time() - c0,
               "lp_outcome": "optimal" if plan is not None else "infeasible"}
        if with_mpc:
            c0 = time.process_time()
            res = run_mpc(q)
            row.update(mpc_time_s=res.wall_time_s, mpc_cpu_s=time.process_time() - c0,
                       mpc_lp_time_s=res.solve_time_s, mpc_relaxed_days=len(res.relaxed_days),
                       mpc_feasible=res.feasible)
        rows.append(row)
    df = pd.DataFrame(rows)
    fits = {}
    sel = df["N"] >= fit_from
    for col in ("lp_time_s", "lp_cpu_s", "mpc_time_s", "mpc_cpu_s"):
        if col in df and sel.sum() >= 2:
            slope, icpt = np.polyfit(np.log(df.loc[sel, "N"]), np.log(df.loc[sel, col]), 1)
            fits[col] = {"exponent": float(slope), "coefficient_s": float(math.exp(icpt))}
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    df.to_csv(out / "scaling.csv", index=False)
    _plot_scaling(df, fits, out / "fig_scaling.png", fit_from)
    return df, fits


# The recreation's report: time ~ N^3, about 8000 s at N = 50 (T = 71).
RECREATION_SCALING = {"exponent": 3.0, "time_s_at_50": 8000.0}


def _plot_scaling(df: pd.DataFrame, fits: dict, path: Path, fit_from: int) -> Path:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 5))
    n = df["N"].to_numpy(float)
    grid = np.geomspace(n.min(), n.max(), 50)
    for col, label, marker in (("lp_time_s", "LP open loop (HiGHS)", "o"),
                               ("mpc_time_s", "MPC, 71 re-solves (HiGHS)", "s")):
        if col not in df:
            continue
        ax.loglog(n, df[col], marker, label=label)
        if col in fits:
            f = fits[col]
            ax.loglog(grid, f["coefficient_s"] * grid ** f["exponent"], "-", lw=0.8,
                      label=f"fit N≥{fit_from}: ∝ N^{f['exponent']:.2f}")
    ref = RECREATION_SCALING
    ax.loglog(grid, ref["time_s_at_50"] * (grid / 50) ** ref["exponent"], "k--", lw=0.8,
              label="recreation: ∝ N³, ~8000 s at N = 50 (fmincon)")
    ax.set_xlabel("number of satellites N")
    ax.set_ylabel("wall time (s)")
    ax.set_title("Compute time vs N, T = 71 days")
    ax.legend(fontsize=8)
    ax.grid(True, which="both", lw=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def write_scaling_summary(out_dir, scaling: pd.DataFrame, fits: dict,
                          nlp_rows: list[dict] | None = None) -> Path:
    """scaling.md: the measured times, the fitted exponents and the recreation's beside them."""
    out = Path(out_dir)
    import os

    load = os.getloadavg()
    lines = ["# Compute time against N (T = 71 days)", "",
             "Measured wall and process-CPU times (s); LP includes the reference propagation and "
             "assembly, and at N where the LP is infeasible it is the time to HiGHS's proof of "
             "infeasibility. Written by `python -m validation.reports.sin_2017 "
             f"{out}`; {os.cpu_count()} CPUs, load average at the end {load[0]:.2f} / "
             f"{load[1]:.2f} / {load[2]:.2f} (shared machine).", "",
             to_markdown(scaling), ""]
    for col, f in fits.items():
        lines.append(f"- {col}: time ∝ N^{f['exponent']:.2f} (fit over N ≥ 10)")
    lines.append(f"- recreation (fmincon): ∝ N^{RECREATION_SCALING['exponent']:.0f}, "
                 f"~{RECREATION_SCALING['time_s_at_50']:.0f} s at N = 50")
    if nlp_rows:
        lines += ["", "## NLP (CasADi + IPOPT): how far N scales", "",
                  to_markdown(pd.DataFrame(nlp_rows)), ""]
    path = out / "scaling.md"
    path.write_text("\n".join(lines) + "\n")
    return path


def main(argv=None) -> None:
    """python -m validation.reports.sin_2017 OUT_DIR [--no-scaling]"""
    import argparse

    from ..planners.sin2017.nlp import nlp_scaling

    ap = argparse.ArgumentParser(description="Sin 2017 planner tables, figures and scaling")
    ap.add_argument("out_dir", type=Path)
    ap.add_argument("--no-scaling", action="store_true")
    args = ap.parse_args(argv)
    df = build_tables(args.out_dir)
    print(to_markdown(df))
    if not args.no_scaling:
        scaling, fits = scaling_study(args.out_dir)
        nlp_rows = nlp_scaling(Sin2017Params())
        print(write_scaling_summary(args.out_dir, scaling, fits, nlp_rows).read_text())


if __name__ == "__main__":
    main()

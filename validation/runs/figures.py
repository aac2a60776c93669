"""The run folder's `figures/`: planned (dashed) beside achieved (solid), as PNGs.

Per density case `separations_<stem>.png` (successive separations, deg) and `altitude_<stem>.png`
(mean altitude a - R_E, km); once `area.png` (commanded area, m^2: replay flies one schedule in
every case, so the first case's `area_m2` stands for all). One case per figure, never two cases
in one panel. Up to MAX_LEGEND lines get a legend outside the axes; more (a 105-satellite fleet
has 104 pairs) are thin lines coloured by index with a colorbar, and the area a heat map.

The bytes depend on the inputs only (Agg canvas, matplotlib's default style whatever the user's
matplotlibrc, no Software or date metadata), so `dragval compare` rebuilds identical files; each
is written atomically (`storage.write_bytes_atomic`: `.<name>.<random>.tmp`, then renamed).
"""

from __future__ import annotations

import io
import math
import re
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ..config.constants import WGS84_EQUATORIAL_RADIUS_M
from .storage import TMP_NAME, write_bytes_atomic

if TYPE_CHECKING:  # the names above serve the run-folder check, which needs no pandas
    import pandas as pd

    from .comparison import Comparison

FIGURES_DIR = "figures"  # the run folder's subfolder holding them
FIGURE_NAME = re.compile(r"^(?:(?:separations|altitude)_[a-z0-9_-]{1,60}|area)\.png$")
MAX_POINTS = 2000  # per plotted line: a 60-day run at 600 s has 8640 samples per satellite
MAX_LEGEND = 10  # lines beyond which a colorbar replaces the legend
SIZE_IN, DPI = (8.0, 4.5), 110
_DAY = 86400.0
_R_E_KM = WGS84_EQUATORIAL_RADIUS_M / 1e3
_TIME_LABEL = "time since epoch (days)"


def is_figure_name(name: str, *, temporary: bool = False) -> bool:
    """Whether `name` is a file name write_figures may write (any case label's stem); with
    `temporary`, also its atomic writer's `.<name>.<random>.tmp` that a SIGKILL can leave."""
    m = TMP_NAME.match(name) if temporary else None
    return bool(FIGURE_NAME.match(m.group("name") if m else name))


def case_stems(cases) -> dict[str, str]:
    """A file-name stem per case label, in order: lowercase [a-z0-9_-], at most 60 characters,
    unique (a collision gets -2, -3, ...), never empty."""
    stems: dict[str, str] = {}
    for case in cases:
        base = re.sub(r"_+", "_", re.sub(r"[^a-z0-9_-]", "_", str(case).lower()))
        base = base.strip("_-")[:50] or "case"
        stem, k = base, 2
        while stem in stems.values():
            stem, k = f"{base}-{k}", k + 1
        stems[case] = stem
    return stems


def figure_names(cases, n_satellites: int = 2) -> list[str]:
    """The file names write_figures writes for these case labels (sorted); no separations
    figures for a single satellite."""
    stems = case_stems(cases).values()
    kinds = ("separations", "altitude") if n_satellites > 1 else ("altitude",)
    return sorted([f"{k}_{s}.png" for s in stems for k in kinds] + ["area.png"])


def every(n: int, max_points: int = MAX_POINTS) -> np.ndarray:
    """Indices of every k-th of n samples, first and last kept: at most max_points + 1."""
    if n == 0:
        return np.zeros(0, dtype=int)
    idx = np.arange(0, n, max(1, math.ceil(n / max_points)))
    return idx if idx[-1] == n - 1 else np.append(idx, n - 1)


def _text(label) -> str:
    return str(label).replace("$", r"\$")[:60]  # a user's '$' must not start mathtext


def _wide(frame: pd.DataFrame, key: str, values: str, order: list[str]):
    t = np.sort(frame["elapsed_s"].unique())
    t = t[every(t.size)]
    sub = frame[frame["elapsed_s"].isin(t)]
    return t / _DAY, sub.pivot(index="elapsed_s", columns=key, values=values)[order].to_numpy()


def _new_figure(height_in: float = SIZE_IN[1], rows: int = 1, sharey: bool = False):
    from matplotlib.figure import Figure

    fig = Figure(figsize=(SIZE_IN[0], height_in), layout="constrained")
    return fig, fig.subplots(rows, 1, sharex=True, sharey=sharey, squeeze=False)[:, 0]


def _lines(fig, ax, t_days, values, labels, what, planned=None):
    """values (time x line) solid, `planned` (t_days, values) dashed in the same colour; a
    legend outside the axes for few lines, else thin lines by index and a colorbar."""
    import matplotlib
    from matplotlib.cm import ScalarMappable
    from matplotlib.colors import Normalize

    m = values.shape[1]
    many = m > MAX_LEGEND
    cmap = matplotlib.colormaps["viridis" if many else "tab10"]
    for i in range(m):
        colour = cmap(i / max(m - 1, 1)) if many else cmap(i)
        # planned is drawn thinner on top, so a plan the fleet flew exactly still shows
        lines = ax.plot(t_days, values[:, i], color=colour, lw=0.6 if many else 2.0,
                        alpha=0.8 if many or planned is None else 0.55,
                        label="_" if many else _text(labels[i]), gid=f"achieved:{labels[i]}")
        if planned is not None:
            lines += ax.plot(planned[0], planned[1][:, i], color=colour, ls="--",
                             lw=0.6 if many else 1.1, label="_", gid=f"planned:{labels[i]}")
        for line in lines:  # clipped to the axes anyway; measuring them slows the layout
            line.set_in_layout(False)
    if many:
        bar = fig.colorbar(ScalarMappable(Normalize(0, m - 1), cmap), ax=ax, pad=0.01)
        bar.set_label(f"{what} index (fleet order)")
    ax.set_xlabel(_TIME_LABEL)
    ax.set_xlim(0.0, max(t_days[-1], planned[0][-1] if planned is not None else 0.0))
    ax.grid(alpha=0.3)


def _title(case, what: str, has_plan: bool) -> str:
    side = "planned (dashed) vs achieved (solid)" if has_plan else "achieved (no plan)"
    return f"{_text(case)}: {what}, {side}"


def separations_figure(comparison: Comparison, case):
    """The successive separations of one case (deg) against time (days), planned where the
    summary says the case has a plan; the summary's target as a thin black line."""
    rows = comparison.separations[comparison.separations["case"] == case]
    import pandas as pd

    pairs = list(pd.unique(rows["pair"]))
    summary = comparison.summary[comparison.summary["case"] == case]
    has_plan = bool(summary["has_plan"].any())
    t_days, achieved = _wide(rows, "pair", "achieved_sep_deg", pairs)
    planned = (t_days, _wide(rows, "pair", "planned_sep_deg", pairs)[1]) if has_plan else None
    fig, (ax,) = _new_figure()
    _lines(fig, ax, t_days, achieved, pairs, "pair", planned)
    target = summary["target_deg"].to_numpy(float)
    if target.size and np.isfinite(target[0]):
        ax.axhline(target[0], color="k", lw=0.8, label=f"target {target[0]:.4g}°")
    ax.set_ylabel("successive separation (deg)")
    ax.set_title(_title(case, "successive separations", has_plan), fontsize=10)
    if len(pairs) <= MAX_LEGEND:
        fig.legend(loc="outside right upper", fontsize=8)
    elif target.size and np.isfinite(target[0]):  # the colorbar keys the pairs: only the target
        fig.legend(loc="outside lower center", fontsize=8)
    return fig


def altitude_figure(traj: pd.DataFrame, case, planned: pd.DataFrame | None):
    """Mean altitude (sma_mean_km - WGS-84 a, km) per satellite of one case against time."""
    names = traj.drop_duplicates("satellite").sort_values("sat_index")["satellite"].tolist()
    t_days, alt_km = _wide(traj, "satellite", "sma_mean_km", names)
    plan = None
    if planned is not None:
        tp_days, sma_km = _wide(planned, "satellite", "sma_km", names)
        plan = (tp_days, sma_km - _R_E_KM)
    fig, (ax,) = _new_figure()
    _lines(fig, ax, t_days, alt_km - _R_E_KM, names, "satellite", plan)
    ax.set_ylabel("mean altitude a − R_E (km)")
    ax.set_title(_title(case, "mean altitude", planned is not None), fontsize=10)
    if len(names) <= MAX_LEGEND:
        fig.legend(loc="outside right upper", fontsize=8)
    return fig


def _steps(t_s: np.ndarray, values: np.ndarray):
    """The samples where a step signal changes, first and last kept: exact for where='post'."""
    keep = np.r_[True, values[1:] != values[:-1]]
    keep[-1] = True
    return t_s[keep] / _DAY, values[keep]


def area_figure(traj: pd.DataFrame, planned: pd.DataFrame | None):
    """Commanded area (m^2) per satellite: planned dashed steps and as flown solid, one panel
    per satellite; for many satellites two heat maps (planned above as flown) sharing time."""
    names = traj.drop_duplicates("satellite").sort_values("sat_index")["satellite"].tolist()
    flown = traj.pivot(index="elapsed_s", columns="satellite", values="area_m2")[names]
    t_s, end_s = flown.index.to_numpy(float), float(flown.index.max())
    plan = None
    if planned is not None:
        plan = planned.pivot(index="elapsed_s", columns="satellite", values="area_m2")[names]
        end_s = max(end_s, float(plan.index.max()))
    side = "planned (dashed) vs as flown (solid)" if plan is not None else "as flown (no plan)"
    n = len(names)
    if n > MAX_LEGEND:
        return _area_maps(names, flown, plan, end_s)
    fig, axes = _new_figure(max(SIZE_IN[1], 1.0 + 0.75 * n), n, sharey=True)
    for i, (ax, name) in enumerate(zip(axes, names)):
        colour = f"C{i}"
        ax.step(*_steps(t_s, flown[name].to_numpy()), where="post", color=colour, lw=2.0,
                alpha=1.0 if plan is None else 0.55, gid=f"flown:{name}")
        if plan is not None:  # the plan holds its last area beyond its end: draw it to the run's
            tp, ap = _steps(plan.index.to_numpy(float), plan[name].to_numpy())
            ax.step(np.r_[tp, end_s / _DAY], np.r_[ap, ap[-1]], where="post", color=colour,
                    ls="--", lw=1.1, gid=f"planned:{name}")
        ax.set_ylabel(_text(name), rotation=0, ha="right", va="center", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel(_TIME_LABEL)
    axes[-1].set_xlim(0.0, end_s / _DAY)
    fig.supylabel("commanded area (m²)", fontsize=9)
    fig.suptitle(f"commanded area, {side}", fontsize=10)
    return fig


def _area_maps(names, flown: pd.DataFrame, plan, end_s: float):
    """Satellite x time heat maps of the area in force, on a grid as fine as the pixels."""
    grid_s = np.linspace(0.0, end_s, 800)
    tables = ([("planned", plan)] if plan is not None else []) + [("as flown", flown)]
    vmin = min(float(np.nanmin(t.to_numpy())) for _, t in tables)
    vmax = max(float(np.nanmax(t.to_numpy())) for _, t in tables)
    fig, axes = _new_figure(rows=len(tables))
    for ax, (label, table) in zip(axes, tables):
        t = table.index.to_numpy(float)
        at = np.clip(np.searchsorted(t, grid_s, side="right") - 1, 0, t.size - 1)
        image = ax.imshow(table.to_numpy()[at].T, aspect="auto", origin="lower",
                          interpolation="nearest", cmap="cividis", vmin=vmin, vmax=vmax,
                          extent=(0.0, end_s / _DAY, -0.5, len(names) - 0.5))
        ax.set_ylabel(f"{label}\nsatellite index")
    axes[-1].set_xlabel(_TIME_LABEL)
    fig.colorbar(image, ax=list(axes), pad=0.01, label="commanded area (m²)")
    side = "planned vs as flown" if plan is not None else "as flown (no plan)"
    fig.suptitle(f"commanded area, {side}", fontsize=10)
    return fig


def import_matplotlib() -> None:
    """Import what the figures are drawn with (~0.4 s in a fresh process). A replay calls it on
    a thread of its own while Java propagates (replay._propagate), when the Python side only
    waits; anything drawing later waits on Python's import lock if it is not done yet."""
    import matplotlib.style  # noqa: F401
    from matplotlib import cm, colors, figure  # noqa: F401
    from matplotlib.backends import backend_agg  # noqa: F401


def png_bytes(fig) -> bytes:
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    FigureCanvasAgg(fig)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=DPI, metadata={"Software": None})
    return buf.getvalue()


def write_figures(directory: Path, comparison: Comparison, trajectories: pd.DataFrame,
                  planned: pd.DataFrame | None = None, *, prune: bool = False) -> list[Path]:
    """Write the PNGs into `directory` (created if missing) and return their paths, sorted.

    `comparison` of `trajectories` and `planned` (`comparison.compare`); without a plan, the
    achieved figures. `prune`: also delete figure-named files (is_figure_name) this call did not
    write, e.g. those of a case label no longer in the run."""
    import matplotlib.style

    directory = Path(directory)
    import pandas as pd

    cases = list(pd.unique(trajectories["case"]))
    if not cases:
        return []
    stems = case_stems(cases)
    written = []
    with matplotlib.style.context("default"):  # a user's matplotlibrc must not change the bytes
        def save(name, fig):
            write_bytes_atomic(directory / name, png_bytes(fig))
            written.append(directory / name)

        for case in cases:
            traj = trajectories[trajectories["case"] == case]
            if traj["satellite"].nunique() > 1:
                save(f"separations_{stems[case]}.png", separations_figure(comparison, case))
            save(f"altitude_{stems[case]}.png", altitude_figure(traj, case, planned))
        first = trajectories[trajectories["case"] == cases[0]]
        save("area.png", area_figure(first, planned))
    if prune:
        for p in directory.iterdir():
            if is_figure_name(p.name) and p not in written:
                p.unlink(missing_ok=True)
    return sorted(written)


__all__ = ["FIGURES_DIR", "FIGURE_NAME", "is_figure_name", "case_stems", "figure_names",
           "write_figures", "separations_figure", "altitude_figure", "area_figure", "every"]

"""The `estimated` density: a scale on the planner's density fitted to the observed decay.

Over a trailing window of navigation fixes (times t_j, mean semi-major axes a_i(t_j)), the
planner's own model predicts each satellite's decay rate da/dt = m_i(t) for the areas it flew
(for a circular orbit under drag da/dt = -(C_D A / m) rho sqrt(mu a), times whatever factors the
model carries: co-rotation, J2). If the true air is s times the model's, a_i(t) = c_i + s P_i(t)
with P_i the running integral of m_i. The scale is the least-squares s with one free offset c_i
per satellite (the absolute height is known, the decay is what is fitted):

    s = sum_ij (a_ij - mean_j a_i)(P_ij - mean_j P_i) / sum_ij (P_ij - mean_j P_i)^2.

It is a ballistic-coefficient estimate as much as a density one: any error in C_D A / m of the
planner's model is folded into s, which is what the planner needs to predict its own decay.

Per satellite (`per_satellite`): satellites differ (C_D, and how much of the high-drag area
really acts: Planet's usable ballistic ratio was ~3:1 against ~10:1 geometric), and one scale
cannot say so. Split each satellite's predicted decay into N_i, what its nominal area alone
would give, and E_i, the extra of the area it flew above nominal; then

    a_i(t) = c_i + alpha_i N_i(t) + beta_i E_i(t),

where alpha_i is its low-drag factor (density and C_D) and beta_i / alpha_i its high-drag
authority relative to the planner's spacecraft. A satellite that flew (almost) no high drag
says nothing of its authority: the previous authority holds it (a weak prior).

Over a whole history the air changes from day to day (tens of per cent at 400 km in 2014), and
a satellite's authority is seen on the days it flew high drag: it is read against that day's
density. `fit_drag_history` therefore fits, in hindsight, one fleet scale s_d per interval
between fixes (the fleet's decay over that interval alone, with the satellites' current
factors), together with the factors:

    a_i(t_k) = c_i + sum_{d < k} s_d (alpha_i dN_id + beta_i dE_id),

fitted jointly (the product s_d alpha_i is what the fixes determine, so the factors are
normalised to the starting fleet mean of alpha; the planner's own scale carries the rest).
"""

from __future__ import annotations

from typing import Callable

import numpy as np


def predicted_decay_m(times_s, sma_m, area_at: Callable, rate_m_s: Callable,
                      substep_s: float = 600.0) -> np.ndarray:
    """P_i(t_j), (n, K) metres: the model's decay from t_0 to each fix, integrated (trapezoid on
    a grid of at most `substep_s`) along a(t) interpolated linearly between the fixes, with the
    areas flown (`area_at(t) -> (n, len(t))`) and the model's rate `rate_m_s(t, a (n, m),
    area (n, m)) -> (n, m)` (negative: decay)."""
    t = np.asarray(times_s, float)
    a = np.atleast_2d(np.asarray(sma_m, float))
    out = np.zeros((a.shape[0], t.size))
    if t.size > 1 and np.all((np.diff(t) > 0) & (np.diff(t) <= substep_s)):
        return _one_step_per_fix(t, a, area_at, rate_m_s, out)
    return _sub_stepped(t, a, area_at, rate_m_s, substep_s, out)


def _sub_stepped(t, a, area_at, rate_m_s, substep_s, out):
    """`predicted_decay_m` fix by fix, each interval on its own sub-step grid."""
    for j in range(1, t.size):
        m = max(int(np.ceil((t[j] - t[j - 1]) / substep_s)), 1)
        grid = np.linspace(t[j - 1], t[j], m + 1)
        frac = (grid - t[j - 1]) / (t[j] - t[j - 1])
        a_grid = a[:, j - 1:j] + frac[None, :] * (a[:, j:j + 1] - a[:, j - 1:j])
        # the area holding on each sub-interval, sampled at its middle (switches fall on fixes
        # or inside: the trapezoid below then smears one sub-step, ~1e-3 of a day)
        rate = rate_m_s(grid, a_grid, area_at(grid))
        out[:, j] = out[:, j - 1] + np.sum(0.5 * (rate[:, 1:] + rate[:, :-1]) * np.diff(grid), axis=1)
    return out


def _one_step_per_fix(t, a, area_at, rate_m_s, out):
    """`predicted_decay_m` when no two fixes are more than a sub-step apart (the fixes of every
    sample): `_sub_stepped`'s arithmetic for every interval at once. Each interval's grid is its
    two fixes and a(t) at its right end is a_{j-1} + 1 * (a_j - a_{j-1}), as `_sub_stepped` has
    it, so the bits are the same (tests/test_density_estimate.py); a replan that refits the
    whole history no longer pays a Python iteration per fix (O(days^2) over a closed loop:
    a 40-day history of 5 satellites took 1 s a call, now 6 ms)."""
    left, right = t[:-1], t[1:]
    grid = np.column_stack([left, right]).ravel()  # (t_0, t_1), (t_1, t_2), ...
    frac = np.tile([0.0, 1.0], left.size)
    lo, hi = a[:, :-1], a[:, 1:]
    a_grid = np.repeat(lo, 2, axis=1) + frac[None, :] * np.repeat(hi - lo, 2, axis=1)
    rate = rate_m_s(grid, a_grid, area_at(grid))
    step = 0.5 * (rate[:, 1::2] + rate[:, 0::2]) * (right - left)[None, :]
    out[:, 1:] = np.cumsum(step, axis=1)
    return out


def fit_density_scale(sma_m, predicted_m) -> float:
    """The least-squares scale s of the module docstring from fixes a (n, K) and the model's
    running decay P (n, K); NaN when the window holds no predicted decay to fit."""
    a = np.atleast_2d(np.asarray(sma_m, float))
    p = np.atleast_2d(np.asarray(predicted_m, float))
    da = a - a.mean(axis=1, keepdims=True)
    dp = p - p.mean(axis=1, keepdims=True)
    denominator = float(np.sum(dp * dp))
    if a.shape[1] < 2 or denominator <= 0.0:
        return float("nan")
    return float(np.sum(da * dp)) / denominator


# The weight of the previous authority in `fit_drag_history`: an authority 1 away from it costs
# as much as this misfit of one fix. It holds the authority of a satellite that has flown no
# high drag (its excess decay is metres) and is nothing against the kilometres of one that has.
PRIOR_AUTHORITY_M = 5.0


def fit_drag_history(sma_m, nominal_m, excess_m, low, authority,
                     prior_m: float = PRIOR_AUTHORITY_M):
    """(scales (K-1), alpha (n), beta (n)) of the module docstring's hindsight fit from fixes a
    (n, K) and the model's running decays at unit scale, at nominal area N (n, K) and of the
    area above it E (n, K): one joint least-squares problem in every interval's fleet scale and
    every satellite's factors (from scales 1 and the factors `low` (n) and `authority` (n)), on
    the decays over the intervals, with the previous authority as a prior of weight `prior_m`.
    alpha is normalised to mean(low), the scales carrying the rest. NaN factors when the fit
    fails.

    Each decay residual touches one interval's scale and one satellite's two factors, so the
    Jacobian is analytic and sparse (3 entries a row) and the steps are LSMR's (scipy's trust
    region reflective): a dense Levenberg-Marquardt costs O(K^2 n) per Jacobian and O(K^3 n) per
    factorisation, minutes for 105 satellites over 150 days. The gauge (s_d alpha_i is what the
    fixes determine) is held by one residual on mean(alpha), then fixed exactly."""
    from scipy import sparse
    from scipy.optimize import least_squares

    a, nom, exc = (np.atleast_2d(np.asarray(x, float)) for x in (sma_m, nominal_m, excess_m))
    d_a, d_n, d_e = np.diff(a, axis=1), np.diff(nom, axis=1), np.diff(exc, axis=1)
    n, k = d_a.shape
    low = np.asarray(low, float)
    prior = np.asarray(authority, float)
    mean_low = float(np.mean(low))
    nothing = np.full(n, np.nan)
    if k < 1 or not np.all(np.isfinite(d_a)):
        return np.full(k, np.nan), nothing, nothing
    # unknowns x = [scales (k), alpha (n), authority u (n)]; beta = u alpha
    sat, day = np.repeat(np.arange(n), k), np.tile(np.arange(k), n)
    gauge_w = float(np.sqrt(np.sum(d_n * d_n) / n)) or 1.0  # an alpha column's size

    def residual(x):
        scales, alpha, u = x[:k], x[k:k + n], x[k + n:]
        decay = scales[None, :] * alpha[:, None] * (d_n + u[:, None] * d_e)
        return np.concatenate([(decay - d_a).ravel(), prior_m * (u - prior),
                               [gauge_w * (np.mean(alpha) - mean_low)]])

    rows = np.concatenate([np.tile(np.arange(n * k), 3), n * k + np.arange(n), np.full(n, n * k + n)])
    cols = np.concatenate([day, k + sat, k + n + sat, k + n + np.arange(n), k + np.arange(n)])
    fixed = np.concatenate([np.full(n, prior_m), np.full(n, gauge_w / n)])

    def jacobian(x):
        scales, alpha, u = x[:k], x[k:k + n], x[k + n:]
        g = d_n + u[:, None] * d_e
        values = np.concatenate([(alpha[:, None] * g).ravel(), (scales[None, :] * g).ravel(),
                                 (scales[None, :] * alpha[:, None] * d_e).ravel(), fixed])
        return sparse.csr_matrix((values, (rows, cols)), shape=(n * k + n + 1, k + 2 * n))

    x0 = np.concatenate([np.ones(k), low, prior])
    # tolerances past the fixes' metres, so that the answer is the minimum's, not the path's
    sol = least_squares(residual, x0, jac=jacobian, method="trf", tr_solver="lsmr",
                        x_scale="jac", ftol=1e-12, xtol=1e-12, gtol=1e-12,
                        tr_options={"atol": 1e-14, "btol": 1e-14})
    if not sol.success:
        return np.full(k, np.nan), nothing, nothing
    scales, alpha, u = sol.x[:k], sol.x[k:k + n], sol.x[k + n:]
    c = mean_low / float(np.mean(alpha))
    return scales / c, alpha * c, u * alpha * c


__all__ = ["predicted_decay_m", "fit_density_scale", "fit_drag_history", "PRIOR_AUTHORITY_M"]

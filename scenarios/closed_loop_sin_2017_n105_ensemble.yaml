# Closed-loop Monte-Carlo ensemble (issue #20 item 4): the N = 105 study
# (closed_loop_sin_2017_n105.yaml) with the N = 5 ensemble's dispersions and per-satellite drag
# fit (closed_loop_sin_2017_n5_ensemble.yaml), 100 members. Each member is up to 27,300
# satellite-days of truth (it stops the day after the member's horizon end: ~20,400 at the
# median date of day ~193): ~2 million for the ensemble, ~11 h on 2 cores at the measured 38 ms
# of CPU per satellite-day (reports/benchmarks.md, "Monte-Carlo ensembles") plus its daily
# replans; run it on a Dask cluster (`dragval run ... --dask ADDRESS`) or with `--members` fewer.
name: closed_loop_sin_2017_n105_ensemble
description: >
  105 3U CubeSats co-deployed at 475 km (above the recreation's 6371 km sphere) in a polar
  orbit on 2018-01-01, spread to the 3.43 deg ring by Sin 2017's LP over the remaining horizon,
  replanned every day from navigation with 1 km (1 sigma) along-track error per fix, the mean
  semi-major axis fitted over a trailing 24 h of fixes, a density scale fitted to the observed
  decay over a 10-day window and each satellite's low-drag factor and high-drag authority to
  its own decay since deployment; truth: 10x10 gravity, SRP, Sun/Moon, NRLMSISE-00. The
  planner's horizon is the paper's 71 days; the truth runs 260, so that when the planner proves
  the ring unreachable in the remaining horizon the loop can fly the shortest horizon it finds
  feasible (knowing its draws, a member's LP needs 152-241 days, median 193, in the first 20
  members: reports.closed_loop.member_shortest_horizons). Terminal tolerances: 0.5 deg of spacing (the paper's 0.1 is infeasible at N = 105)
  and 1e-9 rad/s of rate (0.005 deg/day), as the N = 5 study's.
tags: [closed-loop, robustness, sin-2017]
epoch: "2018-01-01T00:00:00Z"
duration_days: 260
sample_step_s: 600
spacecraft: {mass_kg: 4.9, drag_coefficient: 2.2, reflectivity_coefficient: 1.3,
             area_nominal_m2: 0.0371, area_max_m2: 0.225, srp_area_m2: 0.0371}
fleet:
  count: 105
  orbit: {semi_major_axis_km: 6846.0, eccentricity: 0.0, inclination_deg: 90.0, raan_deg: 0, arg_latitude_deg: 0}
schedule: {kind: planner}
planner:
  method: sin2017-mpc
  horizon_days: 71
  options: {eps_theta_deg: 0.5, eps_omega_rad_s: 1.0e-9}
truth:
  gravity: {degree: 10, order: 10}
  srp: {enabled: true}
  third_bodies: {sun: true, moon: true}
  density:
    - {mode: variable, model: nrlmsise00}
operations:
  replan_every_days: 1
  navigation: {radial_sigma_m: 0, along_track_sigma_m: 1000, cross_track_sigma_m: 0, seed: 20,
               fit_window_h: 24}
  latency_h: 0
  # each member's satellites differ (C_D, authority: monte_carlo below): the loop fits each
  # satellite's factors to its decay since deployment and the LP plans with them
  density: {kind: estimated, window_days: 10, minimum_days: 3, per_satellite: true}
  # the scores read the horizon end and the free day after it; a member reaching its date
  # early (median ~193 of the 260 days) stops its truth there, not at day 260
  truth_after_horizon_days: 1
comparison: {tolerance_deg: 1.0}  # issue #20: the ring within 1 deg of its spacing
monte_carlo:
  # As the robustness scenarios (reports/robustness/README.md): density forecast error ~30 % RMS
  # at 3 days and ~41 % at 10 days ahead (JGR 2009, doi 10.1029/2009JA014285): a member scale of
  # sigma(ln) 0.3 and a daily Gauss-Markov multiplier of sigma(ln) 0.2 (tau 3 d), together
  # sigma(ln) 0.36; C_D within +-10 %; high-drag authority down to Planet's ~3:1 usable
  # ballistic ratio, 0.4 of the area above nominal; TLE-grade initial states, ~1 km along track.
  members: 100
  seed: 2018
  density: {scale_log_sigma: 0.3, markov_log_sigma: 0.2, markov_correlation_days: 3, markov_step_days: 1}
  drag_coefficient_scale_range: [0.9, 1.1]
  high_drag_area_scale_range: [0.4, 1.0]
  initial_state_sigma: {radial_m: 0, along_track_m: 1000, cross_track_m: 0}

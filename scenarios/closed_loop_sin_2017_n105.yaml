# Closed loop (issue #20): the Sin 2017 LP (the MPC's daily problem) for the paper's N = 105
# ring, replanned every day on NRLMSISE-00 at solar minimum (2018), with the N = 5 study's
# operations block (closed_loop_sin_2017_n5.yaml). `dragval run` flies it (validation.operations).
# eps_theta 0.5 deg: the paper's 0.1 deg cannot be met at N = 105 in 71 days (smallest 0.98 deg,
# reports/sin_2017/planner_table.md), and the issue's target is the ring within 1 deg; half of
# that leaves the truth's last day room (even in the paper's air 71 days give 0.98 deg at best,
# so the first replan, before any estimate, is already a verdict). In 2018's air it costs no
# horizon: from the deployment at 0.27x the density (2018's air, the N = 5 loop's estimate)
# the shortest feasible horizon is 138 days for 0.1, 0.5 and 1 deg alike (131 at 0.3x, 146
# at 0.24x).
# duration_days 150: that 138 plus the days the loop's estimate moves it (N = 5: from 124 at
# deployment to 150); each further day is 105 satellite-days of truth per run.
name: closed_loop_sin_2017_n105
description: >
  105 3U CubeSats co-deployed at 475 km (above the recreation's 6371 km sphere) in a polar
  orbit on 2018-01-01, spread to the 3.43 deg ring by Sin 2017's LP over the remaining horizon,
  replanned every day from navigation with 1 km (1 sigma) along-track error per fix, the mean
  semi-major axis fitted over a trailing 24 h of fixes, and a density scale fitted to the
  observed decay over a 10-day window; truth: 10x10 gravity, SRP, Sun/Moon, NRLMSISE-00. The
  planner's horizon is the paper's 71 days; the truth runs 150, so that when the planner proves
  the ring unreachable in the remaining horizon the loop can fly the shortest horizon it finds
  feasible. Terminal tolerances: 0.5 deg of spacing (the paper's 0.1 is infeasible at N = 105)
  and 1e-9 rad/s of rate (0.005 deg/day), as the N = 5 study's.
tags: [closed-loop, sin-2017, weekly]  # 15,750 sat-days a run: `--tag weekly`
epoch: "2018-01-01T00:00:00Z"
duration_days: 150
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
  density: {kind: estimated, window_days: 10, minimum_days: 3}
comparison: {tolerance_deg: 1.0}  # issue #20: the ring within 1 deg of its spacing

# Closed loop (issue #20): the Sin 2017 LP (the MPC's daily problem) replanned every day on
# NRLMSISE-00 at solar minimum (2018). `dragval run` flies it (validation.operations);
# closed_loop_sin_2017_n5_ensemble.yaml is its 100-member Monte-Carlo ensemble.
name: closed_loop_sin_2017_n5
description: >
  Five 3U CubeSats co-deployed at 475 km (above the recreation's 6371 km sphere) in a polar
  orbit on 2018-01-01, spread to the 72 deg ring by Sin 2017's LP over the remaining horizon,
  replanned every day from navigation with 1 km (1 sigma) along-track error per fix, the mean
  semi-major axis fitted over a trailing 24 h of fixes, and a density scale
  fitted to the observed decay over a 10-day window (at 475 km in 2018 the fleet decays ~15 m a
  day, against mean-element scatter of tens of metres); truth: 10x10 gravity, SRP, Sun/Moon,
  NRLMSISE-00. The planner's horizon is the paper's 71 days; the truth runs 150, so that when
  the planner proves the ring unreachable in the remaining horizon the loop can fly the
  shortest horizon it finds feasible. The terminal rate tolerance is 1e-9 rad/s (0.005 deg/day),
  as the MPC-on-Orekit table's: a closed loop cannot meet the paper's 1e-18 from navigation.
tags: [closed-loop, sin-2017]
epoch: "2018-01-01T00:00:00Z"
duration_days: 150
sample_step_s: 600
spacecraft: {mass_kg: 4.9, drag_coefficient: 2.2, reflectivity_coefficient: 1.3,
             area_nominal_m2: 0.0371, area_max_m2: 0.225, srp_area_m2: 0.0371}
fleet:
  count: 5
  orbit: {semi_major_axis_km: 6846.0, eccentricity: 0.0, inclination_deg: 90.0, raan_deg: 0, arg_latitude_deg: 0}
schedule: {kind: planner}
planner:
  method: sin2017-mpc
  horizon_days: 71
  options: {eps_theta_deg: 0.1, eps_omega_rad_s: 1.0e-9}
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

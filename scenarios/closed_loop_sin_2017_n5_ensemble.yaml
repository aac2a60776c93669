# Closed-loop Monte-Carlo ensemble (issue #20 item 4): the Sin 2017 LP (the MPC's daily
# problem) replanned daily on NRLMSISE-00 (2018), 100 members. Every member is one closed loop
# (validation.operations.ensemble) whose truth carries its dispersions; the planner and its
# navigation (a seed per member) see what they would in reality.
name: closed_loop_sin_2017_n5_ensemble
description: >
  Five 3U CubeSats co-deployed at 475 km (above the recreation's 6371 km sphere) in a polar
  orbit on 2018-01-01, spread to the 72 deg ring by Sin 2017's LP over the remaining horizon,
  replanned every day from navigation with 1 km (1 sigma) along-track error per fix, the mean
  semi-major axis fitted over a trailing 24 h of fixes, a density scale
  fitted to the observed decay over a 10-day window and each satellite's low-drag factor and
  high-drag authority to its own decay since deployment (at 475 km in 2018 the fleet decays ~15 m a
  day, against mean-element scatter of tens of metres); truth: 10x10 gravity, SRP, Sun/Moon,
  NRLMSISE-00. The planner's horizon is the paper's 71 days; the truth runs 230, so that when
  the planner proves the ring unreachable in the remaining horizon the loop can fly the
  shortest horizon it finds feasible (knowing its draws, a member's LP needs 149 days at the
  median, 190 at the 95th percentile, 212 at most). The terminal rate tolerance is 1e-9 rad/s (0.005 deg/day),
  as the MPC-on-Orekit table's: a closed loop cannot meet the paper's 1e-18 from navigation.
tags: [closed-loop, robustness, sin-2017]
epoch: "2018-01-01T00:00:00Z"
duration_days: 230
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
  # each member's satellites differ (C_D, authority: monte_carlo below): the loop fits each
  # satellite's factors to its decay since deployment and the LP plans with them
  density: {kind: estimated, window_days: 10, minimum_days: 3, per_satellite: true}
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

# Issue #19: Monte-Carlo dispersions of the sin_2017_n5_mpc.yaml plan, in NRLMSISE-00.
name: robustness_sin_mpc_nrlmsise00
description: >
  Ensemble of 100 dispersed replays of one plan (see monte_carlo).
  Five 3U CubeSats co-deployed at 475 km (above the recreation's 6371 km sphere) in a polar
  orbit, spread to 72 deg ring spacing by the shrinking-horizon MPC of daily LPs on the
  discrete model with the simplified Harris-Priester density. Replayed in Orekit with 10x10
  gravity + SRP + Sun/Moon, in a constant density (5.9616e-13 kg/m3, the planner's at 475 km) and in NRLMSISE-00.
tags: [robustness]
epoch: "2018-01-01T00:00:00Z"
duration_days: 71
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
  options: {eps_theta_deg: 0.1, eps_omega_rad_s: 1.0e-18}
truth:
  gravity: {degree: 10, order: 10}
  srp: {enabled: true}
  third_bodies: {sun: true, moon: true}
  density:
    - {mode: variable, model: nrlmsise00}
monte_carlo:
  # Published magnitudes (reports/robustness/README.md): density forecast error ~30 % RMS at
  # 3 days and ~41 % at 10 days ahead (JGR 2009, doi 10.1029/2009JA014285): a member scale of
  # sigma(ln) 0.3 and a daily Gauss-Markov multiplier of sigma(ln) 0.2 (tau 3 d) together give
  # sigma(ln) 0.36, i.e. ~41 %; high-drag authority down to Planet's ~3:1 usable ballistic
  # ratio against 0.225/0.0371 = 6.1:1 geometric here, (3 - 1)/(6.1 - 1) = 0.4 of the area
  # above nominal; TLE-grade initial states, ~1 km along track (a radial error at fixed velocity
  # would be an energy error, ~2x itself in semi-major axis: a TLE pins the mean motion far
  # better, so none here).
  members: 100
  seed: 2018
  density: {scale_log_sigma: 0.3, markov_log_sigma: 0.2, markov_correlation_days: 3, markov_step_days: 1}
  drag_coefficient_scale_range: [0.9, 1.1]
  high_drag_area_scale_range: [0.4, 1.0]
  initial_state_sigma: {radial_m: 0, along_track_m: 1000, cross_track_m: 0}

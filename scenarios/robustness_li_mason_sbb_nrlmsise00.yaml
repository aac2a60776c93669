# Issue #19: Monte-Carlo dispersions of the li_mason_2014_sbb_hbt.yaml plan, in NRLMSISE-00.
name: robustness_li_mason_sbb_nrlmsise00
description: >
  Ensemble of 100 dispersed replays of one plan (see monte_carlo).
  Five Flock 1 Doves co-deployed from an ISS-like 400 km, 51.6 deg orbit, phased to 20 deg
  successive separations by the singular bang-bang (one maximum-drag manoeuvre each) planner
  with the HBT utility, in the paper's constant density. Replayed with 10x10 gravity + SRP +
  Sun/Moon in one density case (below).
tags: [robustness]
epoch: "2014-02-11T00:00:00Z"
duration_days: 60
sample_step_s: 600
spacecraft: {mass_kg: 4.9, drag_coefficient: 2.2, reflectivity_coefficient: 1.3,
             area_nominal_m2: 0.0371, area_max_m2: 0.225, srp_area_m2: 0.0371}
fleet:
  count: 5
  orbit: {altitude_km: 400, eccentricity: 0.0, inclination_deg: 51.6, raan_deg: 0, arg_latitude_deg: 0}
schedule: {kind: planner}
planner:
  method: li-mason-sbb
  theta_target_deg: 20
  horizon_days: 60
  density_kg_m3: 2.5e-12
utility:
  kind: hbt
  params: {steepness: 10.0, centre_fraction: 0.75}
lifetime: {c1_s: 1.9643295952395989e+115, c2_s_per_m: -0.032395718584578924}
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
  seed: 1914
  density: {scale_log_sigma: 0.3, markov_log_sigma: 0.2, markov_correlation_days: 3, markov_step_days: 1}
  drag_coefficient_scale_range: [0.9, 1.1]
  high_drag_area_scale_range: [0.4, 1.0]
  initial_state_sigma: {radial_m: 0, along_track_m: 1000, cross_track_m: 0}

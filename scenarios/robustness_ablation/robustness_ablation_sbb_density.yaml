# Issue #19 ablation: robustness_li_mason_sbb_constant with only its density dispersion.
name: robustness_ablation_sbb_density
description: >
  Ensemble of 20 dispersed replays of one plan (see monte_carlo).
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
    - {mode: constant, rho_kg_m3: 2.5e-12}
monte_carlo:
  members: 20  # attributes the medians; 100 would add 96,000 satellite-days
  seed: 1914
  density: {scale_log_sigma: 0.3, markov_log_sigma: 0.2, markov_correlation_days: 3, markov_step_days: 1}

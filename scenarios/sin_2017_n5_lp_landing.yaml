# Sin 2017 N = 5 LP planned in the replay's constant density with the planning-model corrections.
name: sin_2017_n5_lp_landing
description: >
  The N = 5 open-loop LP of sin_2017_n5_lp planned in the replay's constant density
  (planner.density_kg_m3, instead of the simplified Harris-Priester table) with the
  planning-model corrections (co-rotating atmosphere, J2 drift, J2 mean start;
  reports/planning_model.md), replayed with 10x10 gravity + SRP + Sun/Moon in that density.
tags: [sin-2017, planning-model]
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
  method: sin2017-lp
  horizon_days: 71
  options: {eps_theta_deg: 0.1, eps_omega_rad_s: 1.0e-18, corotating_atmosphere: true, j2_drift: true,
            j2_mean_start: true}
  density_kg_m3: 5.9616e-13
truth:
  gravity: {degree: 10, order: 10}
  srp: {enabled: true}
  third_bodies: {sun: true, moon: true}
  density: {mode: constant, rho_kg_m3: 5.9616e-13}

# Li & Mason 2014 SBB/HBT with the planning-model corrections (issue #17 item 3), constant density.
name: li_mason_2014_sbb_hbt_landing
description: >
  The SBB/HBT plan of li_mason_2014_sbb_hbt made with the planning-model corrections
  (co-rotating atmosphere, J2 drift of the mean argument of latitude, J2 mean start;
  reports/planning_model.md) and replayed in the paper's constant density with 10x10
  gravity + SRP + Sun/Moon: the planned 20 deg separations should land.
tags: [li-mason-2014, planning-model]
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
  options: {corotating_atmosphere: true, j2_drift: true, j2_mean_start: true}
  density_kg_m3: 2.5e-12
utility:
  kind: hbt
  params: {steepness: 10.0, centre_fraction: 0.75}
lifetime: {c1_s: 1.9643295952395989e+115, c2_s_per_m: -0.032395718584578924}
truth:
  gravity: {degree: 10, order: 10}
  srp: {enabled: true}
  third_bodies: {sun: true, moon: true}
  density: {mode: constant, rho_kg_m3: 2.5e-12}

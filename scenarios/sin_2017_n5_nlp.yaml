# Sin et al. 2017 as recreated by Andenmatten et al. 2018: N = 5, T = 71 days, NLP planner.
name: sin_2017_n5_nlp
description: >
  Five 3U CubeSats co-deployed at 475 km (above the recreation's 6371 km sphere) in a polar
  orbit, spread to 72 deg ring spacing by the nonlinear program (CasADi + IPOPT) on the
  discrete model with the simplified Harris-Priester density. Replayed in Orekit with 10x10
  gravity + SRP + Sun/Moon, in a constant density (5.9616e-13 kg/m3, the planner's at 475 km) and in NRLMSISE-00.
tags: [sin-2017, paper, nightly]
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
  method: sin2017-nlp
  horizon_days: 71
  options: {eps_theta_deg: 0.1, eps_omega_rad_s: 1.0e-18}
truth:
  gravity: {degree: 10, order: 10}
  srp: {enabled: true}
  third_bodies: {sun: true, moon: true}
  density:
    - {mode: constant, rho_kg_m3: 5.9616e-13}
    - {mode: variable, model: nrlmsise00}

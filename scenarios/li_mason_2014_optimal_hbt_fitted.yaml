# Li & Mason 2014, Table 1 row "optimal/HBT" planned with the Orekit-fitted lifetime L(v) (dragval lifetime-fit).
name: li_mason_2014_optimal_hbt_fitted
description: >
  Five Flock 1 Doves co-deployed from an ISS-like 400 km, 51.6 deg orbit, phased to 20 deg
  successive separations by the optimal-control (CasADi + IPOPT) planner
  with the HBT utility, in the paper's constant density. Replayed with 10x10 gravity + SRP +
  Sun/Moon and constant density (the paper's case) and with NRLMSISE-00 (historic space weather).
  As li_mason_2014_optimal_hbt, but Eq 12's lifetime L(v) = c1 exp(c2 v) is the fit to Orekit decay
  runs (reports/li_mason_2014/lifetime_fit.json; the fit gives 199 days at 400 km, where the decay
  run took 225) instead of the provisional analytic one (292 days).
tags: [li-mason-2014]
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
  method: li-mason-optimal
  theta_target_deg: 20
  horizon_days: 60
  density_kg_m3: 2.5e-12
utility:
  kind: hbt
  params: {steepness: 10.0, centre_fraction: 0.75}
lifetime: {c1_s: 2.5099717093618715e+130, c2_s_per_m: -0.03698150174836782}
truth:
  gravity: {degree: 10, order: 10}
  srp: {enabled: true}
  third_bodies: {sun: true, moon: true}
  density:
    - {mode: constant, rho_kg_m3: 2.5e-12}
    - {mode: variable, model: nrlmsise00}

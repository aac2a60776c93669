# Reference cross-check (issue #16 item 6): one Dove replayed by dragval, to be compared through
# CCSDS OEM files with benchmarks/crosscheck_orekit.py, a plain-Orekit propagation written
# independently with the same physical configuration. Results: reports/crosscheck.md.
# Everything below is dragval's default except the fleet size, the 600 s sampling and the
# second density case; the integrator is DP853 on equinoctial elements at 1e-7 m (tight).
name: crosscheck_tight
description: >
  One satellite, 400 km circular, 51.6 deg, 10 days from 2014-02-11, full truth model, in the
  papers' constant density and in NRLMSISE-00; a tight integrator (DP853, equinoctial, 1e-7 m), to
  separate dragval's integration error from configuration differences.
tags: [crosscheck]
epoch: "2014-02-11T00:00:00Z"
duration_days: 10
sample_step_s: 600
spacecraft:
  mass_kg: 4.9
  drag_coefficient: 2.2
  reflectivity_coefficient: 1.3
  area_nominal_m2: 0.0371
  area_max_m2: 0.225
  srp_area_m2: 0.0371
fleet:
  count: 1
  orbit:
    altitude_km: 400
    eccentricity: 0.0
    inclination_deg: 51.6
    raan_deg: 0
    arg_perigee_deg: 0
    arg_latitude_deg: 0
schedule: {kind: nominal}
truth:
  gravity: {degree: 10, order: 10}
  srp: {enabled: true}
  third_bodies: {sun: true, moon: true}
  density:
    - {mode: constant, rho_kg_m3: 2.5e-12}
    - {mode: variable, model: nrlmsise00}
  integrator:
    type: dormand_prince_853
    orbit_type: equinoctial
    position_tolerance_m: 1.0e-7
    min_step_s: 0.001
    max_step_s: 3000
execution:
  threads: 2

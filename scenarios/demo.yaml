# The quick-start demo: five co-deployed Doves spread by one high-drag interval each.
name: demo
description: >
  Five 3U CubeSats deployed together from an ISS-like 400 km, 51.6 deg orbit. Each flies one
  maximum-drag interval starting at deployment, shortest for the last satellite, so they fan out
  along the orbit. Replayed with the papers' constant density and with NRLMSISE-00.
tags: [demo, nightly]
epoch: "2014-02-11T00:00:00Z"
duration_days: 10
sample_step_s: 60
spacecraft:
  mass_kg: 4.9
  drag_coefficient: 2.2
  reflectivity_coefficient: 1.3
  area_nominal_m2: 0.0371
  area_max_m2: 0.225
  srp_area_m2: 0.0371
fleet:
  count: 5
  orbit:
    altitude_km: 400
    eccentricity: 0.0
    inclination_deg: 51.6
    raan_deg: 0
    arg_latitude_deg: 0
schedule:
  kind: intervals
  intervals:
    - {satellite: 0, start_utc: "2014-02-11T00:00:00Z", end_utc: "2014-02-13T00:00:00Z"}
    - {satellite: 1, start_utc: "2014-02-11T00:00:00Z", end_utc: "2014-02-12T14:24:00Z"}
    - {satellite: 2, start_utc: "2014-02-11T00:00:00Z", end_utc: "2014-02-12T04:48:00Z"}
    - {satellite: 3, start_utc: "2014-02-11T00:00:00Z", end_utc: "2014-02-11T19:12:00Z"}
    - {satellite: 4, start_utc: "2014-02-11T00:00:00Z", end_utc: "2014-02-11T09:36:00Z", area_m2: 0.225}
comparison:
  target_deg: 4          # what the fan-out aims at: scores the spacing error and time to target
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
    position_tolerance_m: 1.0e-4
    min_step_s: 0.001
    max_step_s: 3000
execution:
  threads: 2

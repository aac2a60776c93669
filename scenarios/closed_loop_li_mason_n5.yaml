# Closed loop (issue #20): Li & Mason's optimal control / HBT replanned daily on NRLMSISE-00.
# `dragval run` flies it (validation.operations); closed_loop_li_mason_n5_ensemble.yaml is its
# 100-member Monte-Carlo ensemble.
name: closed_loop_li_mason_n5
description: >
  Five Flock 1 Doves co-deployed from an ISS-like 400 km, 51.6 deg orbit on 2014-02-11, phased
  to 20 deg successive separations by Li & Mason's optimal control (HBT utility), replanned
  every day from navigation with 1 km (1 sigma) along-track error per fix, the mean semi-major
  axis fitted over a trailing 24 h of fixes, a density scale fitted to the fleet's decay over
  3 days (the last day through the margin) and each satellite's low-drag factor and high-drag authority to its own decay since
  deployment, arriving 5 days before the horizon end and replanning twice a day from then; truth: 10x10 gravity, SRP, Sun/Moon, NRLMSISE-00. The truth flies
  one day past the 60-day horizon at nominal area, so the drift after arrival is measured.
tags: [closed-loop, li-mason-2014]
epoch: "2014-02-11T00:00:00Z"
duration_days: 61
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
lifetime: {c1_s: 1.9643295952395989e+115, c2_s_per_m: -0.032395718584578924}
truth:
  gravity: {degree: 10, order: 10}
  srp: {enabled: true}
  third_bodies: {sun: true, moon: true}
  density:
    - {mode: variable, model: nrlmsise00}
operations:
  replan_every_days: 1
  navigation: {radial_sigma_m: 0, along_track_sigma_m: 1000, cross_track_sigma_m: 0, seed: 20,
               fit_window_h: 24, fit_angles: true}
  latency_h: 0
  arrival_margin_days: 5  # arrive by day 55, then hold the target to day 60
  margin_replan_every_days: 0.5  # replanned twice a day through the margin
  density: {kind: estimated, window_days: 3, minimum_days: 1, per_satellite: true,
            margin_window_days: 1}  # through the margin, the last day's air

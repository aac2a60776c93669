# Baseline of scenario 'sin_2017_n5_nlp' for `dragval nightly`: a run passes when |metric - value| <= tolerance.
# Written by `dragval baseline accept`; edit tolerance and why by hand, accept a new run to move values.
- metric: constant.altitude_drop_km.sat0
  value: 7.512660862648772
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.altitude_drop_km.sat1
  value: 7.478928496081608
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.altitude_drop_km.sat2
  value: 7.492649090215309
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.altitude_drop_km.sat3
  value: 7.470889262079254
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.altitude_drop_km.sat4
  value: 7.452017164685458
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.achieved.acquisition_deg_days
  value: 6135.714572259767
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.achieved.altitude_spent_km
  value: 7.512660862648772
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.achieved.final_error_max_deg
  value: 17.91608063178137
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.achieved.final_error_rms_deg
  value: 8.97265967363608
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.achieved.utility_deg_days
  value: 219534.47277375872
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.has_plan
  value: 1.0
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.planned.acquisition_deg_days
  value: 6883.980309993542
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.planned.altitude_spent_km
  value: 7.965890143348588
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.planned.final_error_max_deg
  value: 0.099999999278225
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.planned.final_error_rms_deg
  value: 0.05001214065778191
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.planned.time_to_target_days
  value: 70.0
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.planned.utility_deg_days
  value: 258926.53408799772
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.target_deg
  value: 72.0
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.tolerance_deg
  value: 0.5
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.utility_ratio
  value: 0.8478639454508305
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.window_days
  value: 71.0
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.duration_days
  value: 71.0
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.final_raan_spread_deg
  value: 0.0037958678963702537
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.final_successive_separation_deg.sat0-sat1
  value: 66.78593146055937
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.final_successive_separation_deg.sat1-sat2
  value: 67.39118994009914
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.final_successive_separation_deg.sat2-sat3
  value: 67.51776013174094
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.final_successive_separation_deg.sat3-sat4
  value: 68.38903783581918
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.max_altitude_drop_km
  value: 7.512660862648772
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.altitude_drop_km.sat0
  value: 2.106713756015779
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.altitude_drop_km.sat1
  value: 2.2045710941220023
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.altitude_drop_km.sat2
  value: 2.3227336043883042
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.altitude_drop_km.sat3
  value: 2.374009825880421
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.altitude_drop_km.sat4
  value: 2.455535908843558
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.achieved.acquisition_deg_days
  value: 0.28423693566066516
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.achieved.altitude_spent_km
  value: 2.455535908843558
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.achieved.final_error_max_deg
  value: 215.9795295597869
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.achieved.final_error_rms_deg
  value: 107.99154310141938
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.achieved.utility_deg_days
  value: 235349.62019978647
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.has_plan
  value: 1.0
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.planned.acquisition_deg_days
  value: 6883.980309993542
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.planned.altitude_spent_km
  value: 7.965890143348588
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.planned.final_error_max_deg
  value: 0.099999999278225
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.planned.final_error_rms_deg
  value: 0.05001214065778191
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.planned.time_to_target_days
  value: 70.0
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.planned.utility_deg_days
  value: 258926.53408799772
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.target_deg
  value: 72.0
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.tolerance_deg
  value: 0.5
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.utility_ratio
  value: 0.9089436161061868
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.window_days
  value: 71.0
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.duration_days
  value: 71.0
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.final_raan_spread_deg
  value: 0.001222455079470261
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat0-sat1
  value: 16.973233199794777
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat1-sat2
  value: 17.824264120485168
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat2-sat3
  value: 18.402248636237346
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat3-sat4
  value: 18.820724483637605
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.max_altitude_drop_km
  value: 2.455535908843558
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'

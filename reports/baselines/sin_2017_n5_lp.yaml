# Baseline of scenario 'sin_2017_n5_lp' for `dragval nightly`: a run passes when |metric - value| <= tolerance.
# Written by `dragval baseline accept`; edit tolerance and why by hand, accept a new run to move values.
- metric: constant.altitude_drop_km.sat0
  value: 7.786787376163375
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.altitude_drop_km.sat1
  value: 7.832427971117795
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.altitude_drop_km.sat2
  value: 7.725243442317151
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.altitude_drop_km.sat3
  value: 7.685209148011381
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.altitude_drop_km.sat4
  value: 7.6325374346242825
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.achieved.acquisition_deg_days
  value: 7261.42046537223
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.achieved.altitude_spent_km
  value: 7.832427971117795
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.achieved.final_error_max_deg
  value: 1.5424695194815286
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.achieved.final_error_rms_deg
  value: 0.8684404862030981
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.achieved.utility_deg_days
  value: 219602.6704970643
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
  value: 7349.3041327050605
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.planned.altitude_spent_km
  value: 7.941938476295036
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.planned.final_error_max_deg
  value: 0.1000000000349246
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.planned.final_error_rms_deg
  value: 0.08944271910519784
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
  value: 259500.96490852587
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
  value: 0.8462499188566573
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
  value: 0.004156885522714263
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.final_successive_separation_deg.sat0-sat1
  value: 73.54246951948153
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.final_successive_separation_deg.sat1-sat2
  value: 72.25404229294509
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.final_successive_separation_deg.sat2-sat3
  value: 71.33428792253835
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.final_successive_separation_deg.sat3-sat4
  value: 71.08483728795545
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.max_altitude_drop_km
  value: 7.832427971117795
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.altitude_drop_km.sat0
  value: 2.204191464194082
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.altitude_drop_km.sat1
  value: 2.2548298517494914
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.altitude_drop_km.sat2
  value: 2.3437006136964555
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.altitude_drop_km.sat3
  value: 2.374635328340446
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.altitude_drop_km.sat4
  value: 2.5040098723593474
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.achieved.acquisition_deg_days
  value: 0.42857961534150213
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.achieved.altitude_spent_km
  value: 2.5040098723593474
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.achieved.final_error_max_deg
  value: 210.3894945360371
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.achieved.final_error_rms_deg
  value: 105.19978754997533
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.achieved.utility_deg_days
  value: 234934.87700490162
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
  value: 7349.3041327050605
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.planned.altitude_spent_km
  value: 7.941938476295036
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.planned.final_error_max_deg
  value: 0.1000000000349246
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.planned.final_error_rms_deg
  value: 0.08944271910519784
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
  value: 259500.96490852587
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
  value: 0.9053333465935904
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
  value: 0.0013822035392121595
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat0-sat1
  value: 18.764926602249034
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat1-sat2
  value: 21.03172820940381
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat2-sat3
  value: 19.842384048271924
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat3-sat4
  value: 17.97146660403814
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.max_altitude_drop_km
  value: 2.5040098723593474
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'

# Baseline of scenario 'li_mason_2014_optimal_linear' for `dragval nightly`: a run passes when |metric - value| <= tolerance.
# Written by `dragval baseline accept`; edit tolerance and why by hand, accept a new run to move values.
- metric: constant.altitude_drop_km.sat0
  value: 12.75718479999523
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.altitude_drop_km.sat1
  value: 12.742545475144652
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.altitude_drop_km.sat2
  value: 12.711407148046419
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.altitude_drop_km.sat3
  value: 12.740009634060698
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.altitude_drop_km.sat4
  value: 12.783805109124842
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.achieved.acquisition_deg_days
  value: 3435.5895822631333
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.achieved.altitude_spent_km
  value: 12.783805109124842
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.achieved.final_error_max_deg
  value: 1.4876523385173641
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.achieved.final_error_rms_deg
  value: 1.4861199400567906
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.achieved.utility_deg_days
  value: 20002.111845027455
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
  value: 3708.403766758315
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.planned.altitude_spent_km
  value: 13.838230635101354
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.planned.final_error_max_deg
  value: 0.0
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.planned.final_error_rms_deg
  value: 0.0
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.planned.time_to_target_days
  value: 25.536703120689097
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.planned.utility_deg_days
  value: 21837.678716736333
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.target_deg
  value: 20.0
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
  value: 0.9159449639534213
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.window_days
  value: 60.0
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.duration_days
  value: 60.0
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.final_raan_spread_deg
  value: 0.1549679930396337
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.final_successive_separation_deg.sat0-sat1
  value: 18.512347661482636
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.final_successive_separation_deg.sat1-sat2
  value: 18.513765577110462
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.final_successive_separation_deg.sat2-sat3
  value: 18.514203024446033
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.final_successive_separation_deg.sat3-sat4
  value: 18.51520539727062
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.max_altitude_drop_km
  value: 12.783805109124842
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.altitude_drop_km.sat0
  value: 29.27651126555429
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.altitude_drop_km.sat1
  value: 29.152632179226202
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.altitude_drop_km.sat2
  value: 29.136501901361044
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.altitude_drop_km.sat3
  value: 28.85026084049514
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.altitude_drop_km.sat4
  value: 28.564098340038072
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.achieved.acquisition_deg_days
  value: 840.9407310387855
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.achieved.altitude_spent_km
  value: 29.27651126555429
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.achieved.final_error_max_deg
  value: 27.06250184343662
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.achieved.final_error_rms_deg
  value: 23.913578699886717
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.achieved.utility_deg_days
  value: 13058.04920702577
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
  value: 3708.403766758315
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.planned.altitude_spent_km
  value: 13.838230635101354
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.planned.final_error_max_deg
  value: 0.0
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.planned.final_error_rms_deg
  value: 0.0
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.planned.time_to_target_days
  value: 25.536703120689097
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.planned.utility_deg_days
  value: 21837.678716736333
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.target_deg
  value: 20.0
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
  value: 0.5979595806132141
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.window_days
  value: 60.0
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.duration_days
  value: 60.0
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.final_raan_spread_deg
  value: 0.3628322814620901
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat0-sat1
  value: 42.035208271990996
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat1-sat2
  value: 41.80944657884538
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat2-sat3
  value: 44.36915294494247
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat3-sat4
  value: 47.06250184343662
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.max_altitude_drop_km
  value: 29.27651126555429
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'

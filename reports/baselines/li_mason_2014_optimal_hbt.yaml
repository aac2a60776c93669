# Baseline of scenario 'li_mason_2014_optimal_hbt' for `dragval nightly`: a run passes when |metric - value| <= tolerance.
# Written by `dragval baseline accept`; edit tolerance and why by hand, accept a new run to move values.
- metric: constant.altitude_drop_km.sat0
  value: 12.871876699582572
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.altitude_drop_km.sat1
  value: 12.856475734698506
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.altitude_drop_km.sat2
  value: 12.82584647692147
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.altitude_drop_km.sat3
  value: 12.826099190813693
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.altitude_drop_km.sat4
  value: 12.874505458247768
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.achieved.acquisition_deg_days
  value: 3510.2753144350036
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.achieved.altitude_spent_km
  value: 12.874505458247768
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.achieved.final_error_max_deg
  value: 1.488072432752233
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.achieved.final_error_rms_deg
  value: 1.486336404799481
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.achieved.utility_deg_days
  value: 20153.258438863857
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
  value: 3659.215814095362
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.planned.altitude_spent_km
  value: 13.952172237981358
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
  value: 30.65253477676675
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.comparison.planned.utility_deg_days
  value: 21872.457302118153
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
  value: 0.9213989155627335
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
  value: 0.1421980561270857
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.final_successive_separation_deg.sat0-sat1
  value: 18.513678606948815
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.final_successive_separation_deg.sat1-sat2
  value: 18.514359357010107
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.final_successive_separation_deg.sat2-sat3
  value: 18.51469038100913
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.final_successive_separation_deg.sat3-sat4
  value: 18.511927567247767
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: constant.max_altitude_drop_km
  value: 12.874505458247768
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.altitude_drop_km.sat0
  value: 29.532556299251155
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.altitude_drop_km.sat1
  value: 29.28909007578659
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.altitude_drop_km.sat2
  value: 29.55879244238895
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.altitude_drop_km.sat3
  value: 29.495114268697762
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.altitude_drop_km.sat4
  value: 28.827340434833786
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.achieved.acquisition_deg_days
  value: 3972.946351778882
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.achieved.altitude_spent_km
  value: 29.55879244238895
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.achieved.final_error_max_deg
  value: 34.85398252506275
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.achieved.final_error_rms_deg
  value: 26.897768450403568
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.achieved.utility_deg_days
  value: 16214.344012775802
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
  value: 3659.215814095362
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.planned.altitude_spent_km
  value: 13.952172237981358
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
  value: 30.65253477676675
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.comparison.planned.utility_deg_days
  value: 21872.457302118153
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
  value: 0.741313323364247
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
  value: 0.3659812145431829
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat0-sat1
  value: 50.294470873021055
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat1-sat2
  value: 23.34131788177183
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat2-sat3
  value: 47.39051518175984
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat3-sat4
  value: 54.85398252500454
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'
- metric: nrlmsise00.max_altitude_drop_km
  value: 29.55879244238895
  tolerance: 0.001
  why: '2026-12-24 session 17: the shadow''s detectors no longer fire on the day side
    (5cc8ec3, 11 % fewer evaluations, 71-day errors smaller, same physics): achieved
    utilities moved by <= 0.061 deg.d of 2.35e5 (Li & Mason <= 0.015 of 1.4e4), acquisitions
    by <= 0.013 deg.d, final separations by <= 0.001 deg, altitude drops by <= 3e-5
    km; planned scores unchanged'

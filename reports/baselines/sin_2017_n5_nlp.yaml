# Baseline of scenario 'sin_2017_n5_nlp' for `dragval nightly`: a run passes when |metric - value| <= tolerance.
# Written by `dragval baseline accept`; edit tolerance and why by hand, accept a new run to move values.
- metric: constant.altitude_drop_km.sat0
  value: 7.5126772471548975
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.altitude_drop_km.sat1
  value: 7.478950044785961
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.altitude_drop_km.sat2
  value: 7.492657447711281
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.altitude_drop_km.sat3
  value: 7.470900344991605
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.altitude_drop_km.sat4
  value: 7.452038334772624
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.achieved.acquisition_deg_days
  value: 6135.727827959669
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.achieved.altitude_spent_km
  value: 7.5126772471548975
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.achieved.final_error_max_deg
  value: 17.915734102833085
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.achieved.final_error_rms_deg
  value: 8.97248193688444
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.achieved.utility_deg_days
  value: 219534.42266711942
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.has_plan
  value: 1.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.planned.acquisition_deg_days
  value: 6883.980309993542
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.planned.altitude_spent_km
  value: 7.965890143348588
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.planned.final_error_max_deg
  value: 0.099999999278225
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.planned.final_error_rms_deg
  value: 0.05001214065778191
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.planned.time_to_target_days
  value: 70.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.planned.utility_deg_days
  value: 258926.53408799772
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.target_deg
  value: 72.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.tolerance_deg
  value: 0.5
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.utility_ratio
  value: 0.8478637519340113
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.window_days
  value: 71.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.duration_days
  value: 71.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.final_raan_spread_deg
  value: 0.003795904269895369
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.final_successive_separation_deg.sat0-sat1
  value: 66.7861351321335
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.final_successive_separation_deg.sat1-sat2
  value: 67.39121500658803
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.final_successive_separation_deg.sat2-sat3
  value: 67.51794677210273
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.final_successive_separation_deg.sat3-sat4
  value: 68.38896898634266
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.max_altitude_drop_km
  value: 7.5126772471548975
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.altitude_drop_km.sat0
  value: 2.1067271061028805
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.altitude_drop_km.sat1
  value: 2.2045789073508786
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.altitude_drop_km.sat2
  value: 2.322749485209897
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.altitude_drop_km.sat3
  value: 2.3740258938869374
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.altitude_drop_km.sat4
  value: 2.455550507886983
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.achieved.acquisition_deg_days
  value: 0.28423876674053195
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.achieved.altitude_spent_km
  value: 2.455550507886983
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.achieved.final_error_max_deg
  value: 215.9794132388779
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.achieved.final_error_rms_deg
  value: 107.99148494966387
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.achieved.utility_deg_days
  value: 235349.5633310528
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.has_plan
  value: 1.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.planned.acquisition_deg_days
  value: 6883.980309993542
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.planned.altitude_spent_km
  value: 7.965890143348588
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.planned.final_error_max_deg
  value: 0.099999999278225
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.planned.final_error_rms_deg
  value: 0.05001214065778191
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.planned.time_to_target_days
  value: 70.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.planned.utility_deg_days
  value: 258926.53408799772
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.target_deg
  value: 72.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.tolerance_deg
  value: 0.5
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.utility_ratio
  value: 0.9089433964734872
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.window_days
  value: 71.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.duration_days
  value: 71.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.final_raan_spread_deg
  value: 0.001222484145835527
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat0-sat1
  value: 16.973280093399808
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat1-sat2
  value: 17.82420555187855
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat2-sat3
  value: 18.402397821482737
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat3-sat4
  value: 18.82070329436101
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.max_altitude_drop_km
  value: 2.455550507886983
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'

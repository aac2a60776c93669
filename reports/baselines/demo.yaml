# Baseline of scenario 'demo' for `dragval nightly`: a run passes when |metric - value| <= tolerance.
# Written by `dragval baseline accept`; edit tolerance and why by hand, accept a new run to move values.
- metric: constant.altitude_drop_km.sat0
  value: 3.350807743054247
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.altitude_drop_km.sat1
  value: 2.9939469790961084
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.altitude_drop_km.sat2
  value: 2.6417234913833454
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.altitude_drop_km.sat3
  value: 2.295857308374252
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.altitude_drop_km.sat4
  value: 1.957800781701735
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.achieved.acquisition_deg_days
  value: 30.825245984396123
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.achieved.altitude_spent_km
  value: 3.350807743054247
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.achieved.final_error_max_deg
  value: 0.43261590696056373
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.achieved.final_error_rms_deg
  value: 0.2594692533405861
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.achieved.time_to_target_days
  value: 9.845833333333333
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.achieved.utility_deg_days
  value: 3996.106821388651
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.has_plan
  value: 0.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.comparison.target_deg
  value: 4.0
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
- metric: constant.comparison.window_days
  value: 10.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.duration_days
  value: 10.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.final_raan_spread_deg
  value: 0.019891490234918763
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.final_successive_separation_deg.sat0-sat1
  value: 3.5673840930394363
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.final_successive_separation_deg.sat1-sat2
  value: 3.7409368771259324
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.final_successive_separation_deg.sat2-sat3
  value: 3.915033193756244
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.final_successive_separation_deg.sat3-sat4
  value: 4.088360573587124
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: constant.max_altitude_drop_km
  value: 3.350807743054247
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.altitude_drop_km.sat0
  value: 6.933915707938468
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.altitude_drop_km.sat1
  value: 6.130114683827742
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.altitude_drop_km.sat2
  value: 5.338018093466417
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.altitude_drop_km.sat3
  value: 4.588268850779059
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.altitude_drop_km.sat4
  value: 3.883004444569451
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.achieved.acquisition_deg_days
  value: 86.68826518460286
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.achieved.altitude_spent_km
  value: 6.933915707938468
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.achieved.final_error_max_deg
  value: 3.976411413648748
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.achieved.final_error_rms_deg
  value: 3.846283427832069
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.achieved.utility_deg_days
  value: 3799.3603353231406
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.has_plan
  value: 0.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.comparison.target_deg
  value: 4.0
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
- metric: nrlmsise00.comparison.window_days
  value: 10.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.duration_days
  value: 10.0
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.final_raan_spread_deg
  value: 0.04054941064956097
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat0-sat1
  value: 7.790483085154847
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat1-sat2
  value: 7.976411413648748
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat2-sat3
  value: 7.849231522486662
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.final_successive_separation_deg.sat3-sat4
  value: 7.765553314675344
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'
- metric: nrlmsise00.max_altitude_drop_km
  value: 6.933915707938468
  tolerance: 0.001
  why: '2026-12-24 session 16: the propagator carries the eccentric longitude (2ab437f,
    5 % less CPU, same physics): achieved utilities moved by <= 0.029 deg.d of 2.35e5,
    final separations by <= 1e-4 deg, altitude drops by <= 1e-5 km; planned scores
    unchanged'

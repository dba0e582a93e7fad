target_sources(tiplab PRIVATE
  estimation/cog_estimator.cpp
  estimation/differentiator.cpp
  estimation/error_scope.cpp
  estimation/estimator_base.cpp
  estimation/estimator_factory.cpp
  estimation/estimator_params.cpp
  estimation/filters.cpp
  estimation/kalman_zmp_estimator.cpp
  estimation/motion_from_sensors.cpp
  estimation/noise.cpp
  estimation/point_mass_zmp.cpp
  estimation/sczmp_compensator.cpp
  estimation/sczmp_estimator.cpp
  estimation/stability_measures.cpp
  estimation/stroke_kalman.cpp
  estimation/zmp_estimator.cpp
)

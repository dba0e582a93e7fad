target_sources(tiplab_sensors PRIVATE
  sensors/noise.cpp
  sensors/realistic_sensors.cpp
  sensors/sensor_csv.cpp
  sensors/sensor_model.cpp
)

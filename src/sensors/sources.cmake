target_sources(tiplab PRIVATE
  sensors/realistic_sensors.cpp
  sensors/sensor_model.cpp
)

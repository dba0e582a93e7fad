target_sources(tiplab PRIVATE
  sensors/sensor_model.cpp
)

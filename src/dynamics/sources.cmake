# Simbody ground truth. Every unit here includes Simbody: never compile it with NDEBUG.
target_sources(tiplab_dynamics PRIVATE
  dynamics/contact_law.cpp
  dynamics/cvode_adapter.cpp
  dynamics/cylinder_drive.cpp
  dynamics/cylinder_force.cpp
  dynamics/drive_registry.cpp
  dynamics/excavator_system.cpp
  dynamics/external_loads.cpp
  dynamics/hunt_crossley_law.cpp
  dynamics/hydraulic_cylinder.cpp
  dynamics/hydraulic_drive.cpp
  dynamics/kinematic_drive.cpp
  dynamics/passive_drive.cpp
  dynamics/point_load_force.cpp
  dynamics/plastic_soil_law.cpp
  dynamics/scenario.cpp
  dynamics/scenario_loads.cpp
  dynamics/servo_drive.cpp
  dynamics/simulate.cpp
  dynamics/soil_memory.cpp
  dynamics/stroke_command.cpp
  dynamics/tip_load_force.cpp
  dynamics/track_contact.cpp
  dynamics/track_friction.cpp
  dynamics/truth_record.cpp
)

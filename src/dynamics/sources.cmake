# Simbody ground truth. Every unit here includes Simbody: never compile it with NDEBUG.
target_sources(tiplab PRIVATE
  dynamics/contact_law.cpp
  dynamics/excavator_system.cpp
  dynamics/hydraulic_cylinder.cpp
  dynamics/scenario.cpp
  dynamics/simulate.cpp
  dynamics/stroke_command.cpp
  dynamics/truth_record.cpp
)
target_link_libraries(tiplab PUBLIC tiplab_simbody)

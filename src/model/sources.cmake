# The model's types (data, ground, support rectangle): the bottom of the model, used by kinematics.
target_sources(tiplab_model PRIVATE
  model/excavator_model.cpp
  model/ground_params.cpp
  model/support.cpp
)
# Reading and checking model files (the strict loader, the physical checks, the summary). Above
# kinematics: the checks close the linkage over every stroke (layer model_loader, src/layers.cmake).
target_sources(tiplab_model_loader PRIVATE
  model/model_checks.cpp
  model/model_loader.cpp
  model/model_summary.cpp
)

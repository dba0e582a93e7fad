target_sources(tiplab PRIVATE
  model/excavator_model.cpp
  model/ground_params.cpp
  model/model_checks.cpp
  model/model_loader.cpp
  model/model_summary.cpp
  model/support.cpp
)

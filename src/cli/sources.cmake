target_sources(tiplab_cli PRIVATE
  cli/main.cpp
  cli/check_command.cpp
  cli/experiment_commands.cpp
  cli/simulate_command.cpp
  cli/tune_command.cpp
  cli/validate_command.cpp
  cli/liftchart_command.cpp
  cli/animate_command.cpp
  cli/plugin_loader.cpp
  cli/external_commands.cpp
)


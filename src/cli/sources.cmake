target_sources(tiplab_cli PRIVATE
  cli/main.cpp
  cli/check_command.cpp
  cli/simulate_command.cpp
)

# The git revision, written into every run's metadata ("unknown" outside a git checkout).
execute_process(COMMAND git describe --always --dirty --abbrev=12
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE TIPLAB_GIT_REVISION
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT TIPLAB_GIT_REVISION)
  set(TIPLAB_GIT_REVISION unknown)
endif()
target_compile_definitions(tiplab_cli PRIVATE TIPLAB_GIT_REVISION="${TIPLAB_GIT_REVISION}")

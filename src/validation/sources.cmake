# tiplab_validation: validation problems of the dynamics engine (Andrews' squeezing mechanism:
# a Simbody model against the published DAE integrated by the isolated IDA; the excavator's
# integrator cross-check). The layer `validation` (src/layers.cmake): only the CLI and its tests
# use it.
target_sources(tiplab_validation PRIVATE
  validation/andrews_compare.cpp
  validation/andrews_cvode.cpp
  validation/andrews_equations.cpp
  validation/andrews_ida.cpp
  validation/andrews_ida_ggl.cpp
  validation/andrews_report.cpp
  validation/andrews_simbody.cpp
  validation/andrews_simbody_cvode.cpp
  validation/andrews_simbody_model.cpp
  validation/andrews_trajectory.cpp
  validation/andrews_validation.cpp
  validation/integrator_check.cpp
)

# tiplab_validation: validation problems of the dynamics engine (Andrews' squeezing mechanism:
# a Simbody model against the published DAE integrated by the isolated IDA; the excavator's
# integrator cross-check). A library of its own: the validation runs stay out of the core
# tiplab library, which the CLI and the experiment runner use.
add_library(tiplab_validation STATIC
  andrews_compare.cpp
  andrews_cvode.cpp
  andrews_equations.cpp
  andrews_ida.cpp
  andrews_ida_ggl.cpp
  andrews_report.cpp
  andrews_simbody.cpp
  andrews_simbody_cvode.cpp
  andrews_simbody_model.cpp
  andrews_trajectory.cpp
  andrews_validation.cpp
  integrator_check.cpp
)
target_link_libraries(tiplab_validation PUBLIC tiplab tiplab_sundials
  PRIVATE tiplab_simbody tiplab_warnings)

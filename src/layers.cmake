# The layers of the tiplab library and what each may use: the one table behind both the link
# lines (src/CMakeLists.txt makes one static library tiplab_<layer> per row and links it to the
# libraries of its row, nothing else) and the include check (tests/layering/check_includes.cmake
# fails when a file includes a header of a layer not reachable from its own row, or Simbody
# from a layer that cannot reach `simbody`). Lower rows never use higher ones.
#
# A layer is a folder of src/, except where TIPLAB_LAYER_<name>_FILES lists the file stems of
# that folder it takes (model/ holds two layers: the types below kinematics, the loader above).
# `sundials` is the symbol-isolated shared library (src/sundials/CMakeLists.txt); `simbody` is
# Simbody itself (tiplab_simbody).
set(TIPLAB_LAYERS common model kinematics model_loader truth estimation sensors dynamics
    analysis experiments validation)

set(TIPLAB_LAYER_common_USES "")
# Model types: ExcavatorModel, ground parameters, the support rectangle.
set(TIPLAB_LAYER_model_USES common)
# Cylinder <-> joint, bucket four-bar, forward kinematics, CoG (Eigen only).
set(TIPLAB_LAYER_kinematics_USES model)
# Model files: strict loader, physical checks (they close the linkage: kinematics), summary.
set(TIPLAB_LAYER_model_loader_USES kinematics)
set(TIPLAB_LAYER_model_loader_FILES model/model_loader model/model_checks model/model_summary)
# The ground truth as plain data: TruthRecord, tip-over events.
set(TIPLAB_LAYER_truth_USES kinematics)
# On-board estimators and the sensor sample they read.
set(TIPLAB_LAYER_estimation_USES kinematics)
# Sensor streams sampled from truth records, portable noise.
set(TIPLAB_LAYER_sensors_USES estimation truth)
# The Simbody ground truth.
set(TIPLAB_LAYER_dynamics_USES truth sundials simbody)
# Lift chart (kinematics) and its check on the ground truth (dynamics).
set(TIPLAB_LAYER_analysis_USES dynamics)
# Experiment files, cases, the runner, metrics, tables, claims.
set(TIPLAB_LAYER_experiments_USES dynamics sensors model_loader)
# Andrews' squeezer: Simbody against the published DAE.
set(TIPLAB_LAYER_validation_USES dynamics)
# The tiplab program (not a library; checked by the include scan only).
set(TIPLAB_LAYER_cli_USES experiments analysis validation)
set(TIPLAB_LAYER_sundials_USES "")

# The layers that must not reach Simbody (checked at configure time and by the include check).
set(TIPLAB_SIMBODY_FREE common model kinematics model_loader truth estimation sensors)

# tiplab_layer_closure(<layer> <out-var>): every layer (and `simbody`/`sundials`) reachable
# from <layer>, itself included.
function(tiplab_layer_closure layer out)
  set(seen ${layer})
  set(todo ${layer})
  while(todo)
    list(POP_FRONT todo l)
    foreach(d IN LISTS TIPLAB_LAYER_${l}_USES)
      if(NOT d IN_LIST seen)
        list(APPEND seen ${d})
        list(APPEND todo ${d})
      endif()
    endforeach()
  endwhile()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()

# tiplab_sundials: CVODE and IDA behind a small C++ API, symbol-isolated from Simbody.
# libSimTKmath exports the symbols of an old bundled SUNDIALS (N_V*, Dense*, ...); a process
# that links both libraries binds one set of calls to the wrong copy (../shared/notes/platform.md).
# So this shared library links SUNDIALS statically, compiles with -fvisibility=hidden and hides
# every archive symbol with --exclude-libs,ALL: it exports only the TIPLAB_SUNDIALS_API classes.
# tests/sundials/ checks both integrators in one process and the exported symbol list.
#
# Debian's libsundials_cvode.a and libsundials_ida.a each bundle the generic SUNDIALS objects,
# the serial N_Vector, dense matrix, dense linear solver and Newton solver (ar t), so these two
# archives are all that is linked.
find_library(TIPLAB_SUNDIALS_CVODE_A NAMES libsundials_cvode.a REQUIRED)
find_library(TIPLAB_SUNDIALS_IDA_A NAMES libsundials_ida.a REQUIRED)

add_library(tiplab_sundials SHARED
  cvode_bdf.cpp
  ida_dae.cpp
)
target_include_directories(tiplab_sundials PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>
  $<INSTALL_INTERFACE:include/tiplab>)
set_target_properties(tiplab_sundials PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(tiplab_sundials PRIVATE
  ${TIPLAB_SUNDIALS_CVODE_A} ${TIPLAB_SUNDIALS_IDA_A} m tiplab_warnings)
target_link_options(tiplab_sundials PRIVATE
  -Wl,--exclude-libs,ALL -Wl,--no-undefined)

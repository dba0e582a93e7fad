# Build types of this project. None of them defines NDEBUG: Debian's Simbody is built with
# assertions on and segfaults when a caller is compiled with NDEBUG.
#   Optimized - -O2 with debug symbols off; the default, used for experiments and benchmarks
#   Debug     - -O0 -g
#   Asan      - address and undefined-behaviour sanitizers, -O1 -g
set(CMAKE_CXX_FLAGS_OPTIMIZED "-O2" CACHE STRING "Flags of the Optimized build type" FORCE)
set(CMAKE_CXX_FLAGS_DEBUG "-O0 -g" CACHE STRING "Flags of the Debug build type" FORCE)
set(CMAKE_CXX_FLAGS_ASAN "-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined"
    CACHE STRING "Flags of the Asan build type" FORCE)
set(CMAKE_EXE_LINKER_FLAGS_ASAN "-fsanitize=address,undefined" CACHE STRING "" FORCE)
set(CMAKE_SHARED_LINKER_FLAGS_ASAN "-fsanitize=address,undefined" CACHE STRING "" FORCE)
set(CMAKE_EXE_LINKER_FLAGS_OPTIMIZED "" CACHE STRING "" FORCE)
set(CMAKE_SHARED_LINKER_FLAGS_OPTIMIZED "" CACHE STRING "" FORCE)

set(tiplab_build_types Optimized Debug Asan)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Optimized CACHE STRING "Build type" FORCE)
endif()
set_property(CACHE CMAKE_BUILD_TYPE PROPERTY STRINGS ${tiplab_build_types})
if(NOT CMAKE_BUILD_TYPE IN_LIST tiplab_build_types)
  message(FATAL_ERROR "CMAKE_BUILD_TYPE '${CMAKE_BUILD_TYPE}' is not one of ${tiplab_build_types}: "
          "the standard optimised types define NDEBUG, which breaks Debian's Simbody.")
endif()
if(CMAKE_CXX_FLAGS MATCHES "NDEBUG")
  message(FATAL_ERROR "CMAKE_CXX_FLAGS defines NDEBUG; Simbody-using code must not be built with it.")
endif()

# An estimator of your own against the built-in ones, built outside the tiplab source tree
# against an installed tiplab (docs/tutorial.md):
#   cmake --install build/opt --prefix $HOME/tiplab
#   cmake -S examples/custom_estimator -B /tmp/custom -DCMAKE_PREFIX_PATH=$HOME/tiplab
#   cmake --build /tmp/custom && /tmp/custom/custom_estimator examples/custom_estimator/experiment.yaml /tmp/custom/out
cmake_minimum_required(VERSION 3.25)
project(custom_estimator LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(tiplab 0.1 CONFIG REQUIRED)

add_executable(custom_estimator main.cpp lowpass_cog_estimator.cpp)
# tiplab::experiments brings the runner and everything below it (estimation, sensors, dynamics).
target_link_libraries(custom_estimator PRIVATE tiplab::experiments)
target_compile_options(custom_estimator PRIVATE -Wall -Wextra -Wpedantic)

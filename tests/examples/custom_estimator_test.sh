#!/bin/sh
# Issue 16 item 1: stages `cmake --install` of the build into a temporary prefix, configures and
# builds examples/custom_estimator against it as an out-of-tree project (find_package(tiplab
# CONFIG), Release: the package must undo NDEBUG for Simbody), runs it on its experiment and
# checks that the registered estimator was scored beside the built-in ones.
#   custom_estimator_test.sh BUILD_DIR SOURCE_DIR
set -eu
build=$1
src=$2
tmp=$(mktemp -d /tmp/tiplab-custom-estimator.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >"$tmp/install.log"
test -f "$tmp/prefix/lib/cmake/tiplab/tiplabConfig.cmake"
test -f "$tmp/prefix/include/tiplab/estimation/estimator.h"
cmake -S "$src/examples/custom_estimator" -B "$tmp/build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$tmp/prefix" >"$tmp/configure.log"
cmake --build "$tmp/build" -j2 >"$tmp/build.log" || { cat "$tmp/build.log"; exit 1; }
"$tmp/build/custom_estimator" "$src/examples/custom_estimator/experiment.yaml" "$tmp/out"
# Every estimator of the experiment, the registered one included, has its rows in the table.
for est in cog sczmp lowpass_cog; do
  grep -q "$est" "$tmp/out/summary.csv" || { echo "no $est in summary.csv"; cat "$tmp/out/summary.csv"; exit 1; }
done
echo "custom estimator built against the staged install and scored"

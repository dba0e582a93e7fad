#!/bin/sh
# Instructions per simulated second of one ground-truth configuration (callgrind counts are
# repeatable on a shared machine; wall times are not). Runs ground_truth_benchmark for one
# drive:integrator with truth.csv written, no reference run, under callgrind, and prints the
# total instruction count (Ir) and Ir per simulated second (settling included), plus the
# functions with the most inclusive instructions.
#   benchmarks/callgrind_truth.sh BUILD_DIR DRIVE:INTEGRATOR [benchmark options...]
# e.g. benchmarks/callgrind_truth.sh build/opt kinematic:rk_merson --duration 0.5 --settle 0.2
set -eu
build=$1
config=$2
shift 2
out=$(mktemp -d "${TMPDIR:-/tmp}/callgrind_truth.XXXXXX")
valgrind --tool=callgrind --callgrind-out-file="$out/cg.out" \
  "$build/benchmarks/ground_truth_benchmark" --only "$config" --no-reference --no-bare "$@" \
  > "$out/table.md" 2> "$out/valgrind.log"
cat "$out/table.md"
# Simulated seconds: settling + duration as the benchmark's title line states them.
sim=$(sed -n '1s/.*: \([0-9.e+-]*\) s after \([0-9.e+-]*\) s settling.*/\1 \2/p' "$out/table.md" |
      awk '{print $1 + $2}')
ir=$(callgrind_annotate "$out/cg.out" 2>/dev/null | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}')
echo
echo "instructions (Ir): $ir; simulated seconds: $sim; Ir per simulated second: $(awk -v i="$ir" -v s="$sim" 'BEGIN {printf "%.4g", i / s}')"
echo "(the count includes building the system and the process start; profile: $out/cg.out)"
callgrind_annotate --inclusive=yes "$out/cg.out" 2>/dev/null | sed -n '/Ir *file:function/,$p' | head -25

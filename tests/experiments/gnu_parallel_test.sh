#!/usr/bin/env bash
# Runs the tiny experiment as 3 shards under GNU parallel, merges them, and compares the merge
# with a one-process run byte for byte (provenance.json names the build, not a result).
# Usage: gnu_parallel_test.sh TIPLAB EXPERIMENT
set -euo pipefail
tiplab="$1"
experiment="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$tiplab" run "$experiment" --out "$work/single" --threads 1 --quiet --no-plots > /dev/null
parallel --halt now,fail=1 "$tiplab" run "$experiment" --out "$work/shard{}" --shard {}/3 \
  --threads 1 --quiet --no-plots ::: 0 1 2 > /dev/null
"$tiplab" merge "$work/shard0" "$work/shard1" "$work/shard2" --out "$work/merged" --no-plots > /dev/null
if diff -r -x provenance.json "$work/single" "$work/merged"; then
  echo "gnu_parallel_test: 3 shards under GNU parallel merged to the single run's bytes"
else
  echo "gnu_parallel_test: merged shards differ from the single run" >&2
  exit 1
fi

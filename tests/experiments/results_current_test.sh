#!/usr/bin/env bash
# Fails when the committed reference results under results/ no longer match what the code
# produces: reruns each committed experiment and compares its tables byte for byte.
# Regenerate with scripts/update-results.sh. Usage: results_current_test.sh TIPLAB SOURCE_DIR
set -euo pipefail
tiplab="$1"
src="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
status=0
for dir in "$src"/results/*/; do
  exp="$(basename "$dir")"
  "$tiplab" run "$src/experiments/$exp.yaml" --out "$work/$exp" --quiet --no-plots > /dev/null
  for f in experiment.resolved.txt summary.csv summary.md summary.tex metrics.csv claims.md; do
    [ -f "$dir/$f" ] || continue
    if ! cmp -s "$dir/$f" "$work/$exp/$f"; then
      echo "results/$exp/$f is out of date (run scripts/update-results.sh):" >&2
      diff "$dir/$f" "$work/$exp/$f" | head -20 >&2 || true
      status=1
    fi
  done
  echo "results/$exp: checked"
done
exit $status

#!/usr/bin/env bash
# Regenerates the committed reference results under results/ from the bundled experiments.
# The test ResultsAreCurrent fails when the committed tables no longer match the code's output.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh opt
for exp in paper_reproduction monte_carlo_small; do
  tmp="$(mktemp -d)"
  ./build/opt/tiplab run "experiments/$exp.yaml" --out "$tmp/$exp" --quiet
  rm -rf "results/$exp"
  mkdir -p "results/$exp/plots"
  for f in experiment.json experiment.resolved.txt summary.csv summary.md summary.tex metrics.csv claims.md; do
    [ -f "$tmp/$exp/$f" ] && cp "$tmp/$exp/$f" "results/$exp/"
  done
  cp "$tmp/$exp"/plots/*.png "results/$exp/plots/" 2>/dev/null || true
  rm -rf "$tmp"
done
echo "results/ updated"

#!/usr/bin/env bash
# Regenerates the committed reference results under results/ from the bundled experiments.
# The test ResultsAreCurrent fails when the committed tables no longer match the code's output.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh opt
# fair_*, load_sensing: the fair protocol (docs/experiments.md); their tuned parameters are inputs under
# experiments/tuned/ (retune with tiplab tune only when the train set or the grids change).
for exp in paper_reproduction monte_carlo_small fair_realistic fair_paper_sensors load_sensing; do
  tmp="$(mktemp -d)"
  ./build/opt/tiplab run "experiments/$exp.yaml" --out "$tmp/$exp" --quiet
  rm -rf "results/$exp"
  mkdir -p "results/$exp/plots"
  for f in experiment.json experiment.resolved.txt summary.csv summary.md summary.tex metrics.csv claims.md; do
    [ -f "$tmp/$exp/$f" ] && cp "$tmp/$exp/$f" "results/$exp/"
  done
  cp "$tmp/$exp"/plots/*.png "results/$exp/plots/" 2>/dev/null || true
  case "$exp" in
    fair_*)
      ./build/opt/tiplab tradeoff "experiments/$exp.yaml" --out "results/$exp/tradeoff" > /dev/null
      /usr/bin/python3 tools/plot_tradeoff.py "results/$exp/tradeoff" || true ;;
  esac
  rm -rf "$tmp"
done
echo "results/ updated"

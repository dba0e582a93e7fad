#!/usr/bin/python3
"""Energy and constraint drift of `tiplab simulate` runs (docs/validation.md).

Usage: /usr/bin/python3 tools/drift_summary.py RUN_DIR...
Prints, per run folder (truth.csv, metadata.json): integrator, accuracy, steps, wall time,
max |E(t) - E(0)| with E = kinetic + potential energy [J] (a balance in passive runs only: a
driven run adds the cylinders' work, which is not recorded), max kinetic energy [J] and max
constraint_error [m] over the records, as a Markdown table.
"""
import json
import sys
from pathlib import Path

import pandas as pd


def main() -> None:
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    print("| run | integrator | accuracy | ok | steps | wall [s] | max abs(E - E0) [J] "
          "| max KE [J] | max constraint_error [m] |")
    print("|---|---|---|---|---|---|---|---|---|")
    for d in map(Path, sys.argv[1:]):
        t = pd.read_csv(d / "truth.csv")
        meta = json.loads((d / "metadata.json").read_text())
        e = t["passive_kinetic_energy"] + t["passive_potential_energy"]
        integ = meta.get("integrator", {})
        print(f"| {d.name} | {integ['method']} | {integ['accuracy']:g} "
              f"| {meta['ok']} | {integ['steps_taken']} | {meta['wall_seconds']:.3f} "
              f"| {(e - e.iloc[0]).abs().max():.3e} | {t['passive_kinetic_energy'].max():.3f} "
              f"| {t['constraint_error'].max():.3e} |")


if __name__ == "__main__":
    main()

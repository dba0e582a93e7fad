#!/usr/bin/python3
"""Work-precision plot of `tiplab validate integrators --out DIR`.

Usage: /usr/bin/python3 tools/plot_work_precision.py DIR/integrators.csv OUT.png
  (run with /usr/bin/python3, which has matplotlib)
One panel per drive mode: max CoP difference against the reference run versus wall time,
log-log, one line per integrator (points labelled by accuracy). Failed runs are left out.
Also writes convergence_order.md beside OUT.png: per drive and integrator, the least-squares
slope of log10(CoP error) against log10(accuracy), over all accuracies and over those <= 1e-5.
"""
from pathlib import Path
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402


def slope(g: pd.DataFrame) -> str:
    if len(g) < 2:
        return "-"
    return f"{np.polyfit(np.log10(g['accuracy']), np.log10(g['max_cop_difference_m']), 1)[0]:.2f}"


def write_orders(df: pd.DataFrame, path: Path) -> None:
    lines = ["| drive | integrator | slope (all accuracies) | slope (accuracy <= 1e-5) |",
             "|---|---|---|---|"]
    for (drive, name), g in df.groupby(["drive", "integrator"], sort=False):
        lines.append(f"| {drive} | {name} | {slope(g)} | {slope(g[g['accuracy'] <= 1e-5])} |")
    path.write_text("\n".join(lines) + "\n")


def main() -> None:
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    df = pd.read_csv(sys.argv[1])
    df = df[(df["reference"] == 0) & (df["ok"] == 1) & (df["max_cop_difference_m"] > 0)]
    write_orders(df, Path(sys.argv[2]).parent / "convergence_order.md")
    drives = list(dict.fromkeys(df["drive"]))
    fig, axes = plt.subplots(1, max(len(drives), 1), figsize=(4.5 * max(len(drives), 1), 4),
                             squeeze=False)
    for ax, drive in zip(axes[0], drives):
        d = df[df["drive"] == drive]
        for name, g in d.groupby("integrator", sort=False):
            g = g.sort_values("accuracy")
            err = g["max_cop_difference_m"].clip(lower=1e-16)
            ax.loglog(g["wall_s"], err, "o-", label=name)
            for x, y, a in zip(g["wall_s"], err, g["accuracy"]):
                ax.annotate(f"{a:g}", (x, y), fontsize=6, textcoords="offset points",
                            xytext=(3, 3))
        ax.set(xlabel="wall time (s)", ylabel="max |CoP - CoP_ref| (m)", title=drive)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("Excavator, paper Table 3 inputs: integrator work-precision")
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=120)


if __name__ == "__main__":
    main()

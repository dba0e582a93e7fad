#!/usr/bin/python3
"""Plots DIR/tradeoff.csv (tiplab tradeoff): mean lead time against false alarms per minute,
one curve per estimator, the warning threshold varying along each curve. Writes
DIR/tradeoff.png. Run with /usr/bin/python3 (matplotlib; docs/building.md)."""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(folder):
    rows = list(csv.DictReader(open(folder + "/tradeoff.csv")))
    fig, ax = plt.subplots(figsize=(6, 4))
    for label in dict.fromkeys(r["estimator"] for r in rows):
        pts = [r for r in rows if r["estimator"] == label]
        x = [float(r["false_alarms_per_minute"]) for r in pts]
        y = [float(r["mean_lead_time"]) for r in pts]
        ax.plot(x, y, marker="o", label=label)
        for r, xi, yi in zip(pts, x, y):
            ax.annotate(r["threshold"], (xi, yi), fontsize=6)
    ax.set_xlabel("false alarms per minute")
    ax.set_ylabel("mean lead time of warned events [s]")
    events = max(int(float(r["events"])) for r in rows)
    if events == 0:
        # No tip-over event in the scored cases: there is no lead time to trade; every warning
        # is a false alarm. Say so instead of drawing flat curves at zero.
        ax.set_title("Warning trade-off: NO events in these cases (lead time undefined;\n"
                     "every warning is a false alarm)", fontsize=9)
    else:
        ax.set_title(f"Warning trade-off (threshold along each curve; {events} events)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(folder + "/tradeoff.png", dpi=150)


if __name__ == "__main__":
    main(sys.argv[1])

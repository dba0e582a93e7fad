#!/usr/bin/python3
"""Plots DIR/tradeoff.csv (tiplab tradeoff): mean lead time against false alarms per minute,
one curve per estimator, the warning threshold varying along each curve. A threshold at which
an estimator warned of no event at all is drawn in the "missed" band below the axis (an
estimator that never warns, such as the CoG or SCZMP on the scale machine, is a row of crosses
there, not left out); a threshold at which it missed some is a hollow marker, the count beside
the legend. One colour per estimator (tools/palette.py). Writes DIR/tradeoff.png.
Usage: /usr/bin/python3 tools/plot_tradeoff.py DIR [TITLE]; TITLE defaults to the experiment
name of DIR/../experiment.json. Run with /usr/bin/python3 (matplotlib; docs/building.md)."""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import palette  # noqa: E402


def experiment_name(folder):
    path = os.path.join(folder, "..", "experiment.json")
    if os.path.exists(path):
        return json.load(open(path))["name"]
    return os.path.basename(os.path.abspath(folder))


def main(folder, title=None):
    rows = list(csv.DictReader(open(os.path.join(folder, "tradeoff.csv"))))
    title = title or experiment_name(folder)
    events = max(int(float(r["events"])) for r in rows)
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    leads = [float(r["mean_lead_time"]) for r in rows if int(r["missed"]) < int(r["events"])]
    top = max(leads + [0.5])
    labels = list(dict.fromkeys(r["estimator"] for r in rows))
    band = -0.12 * top  # the "missed" band's centre, below zero lead; one row per estimator
    row_step = 0.9 * abs(band) / max(1, len(labels))
    for k, label in enumerate(labels):
        pts = [r for r in rows if r["estimator"] == label]
        c = palette.colour(label)
        warned = [r for r in pts if int(r["missed"]) < int(r["events"])]
        never = [r for r in pts if events > 0 and int(r["missed"]) == int(r["events"])]
        worst = max(int(r["missed"]) for r in pts)
        legend = label if worst == 0 else f"{label} (misses up to {worst}/{events})"
        if not warned:
            legend = f"{label}: warned of no event ({events}/{events} missed)"
        x = [float(r["false_alarms_per_minute"]) for r in warned]
        y = [float(r["mean_lead_time"]) for r in warned]
        if warned:
            ax.plot(x, y, "-", color=c, lw=1.2, label=legend)
            full = [(xi, yi) for r, xi, yi in zip(warned, x, y) if int(r["missed"]) == 0]
            part = [(xi, yi) for r, xi, yi in zip(warned, x, y) if int(r["missed"]) > 0]
            if full:
                ax.plot(*zip(*full), "o", color=c, ms=4)
            if part:
                ax.plot(*zip(*part), "o", mfc="white", mec=c, ms=5)
            for r, xi, yi in zip(warned, x, y):
                ax.annotate(r["threshold"], (xi, yi), fontsize=6, color=c,
                            xytext=(3, 2), textcoords="offset points")
        if never:
            y_row = band + 0.45 * abs(band) - (k + 0.5) * row_step
            ax.plot([float(r["false_alarms_per_minute"]) for r in never], [y_row] * len(never), "x",
                    color=c, ms=6, mew=1.5, label=None if warned else legend)
    if events == 0:
        # No tip-over event in the scored cases: there is no lead time to trade; every warning
        # is a false alarm. Say so instead of drawing flat curves at zero.
        ax.set_title(f"{title}: warning trade-off, NO events in the test cases\n"
                     "(lead time undefined; every warning is a false alarm)", fontsize=9)
    else:
        ax.axhspan(1.55 * band, 0.45 * band, color="0.92", zorder=0)
        ax.text(0.99, band, "missed: no warning before any event ", ha="right", va="center",
                fontsize=7, color="0.3", transform=ax.get_yaxis_transform())
        ax.set_ylim(1.6 * band, 1.1 * top)
        ax.set_title(f"{title}: warning lead time against false alarms, test set\n"
                     f"(threshold on the normalised margin along each curve; {events} events)",
                     fontsize=9)
    ax.set_xscale("symlog", linthresh=1.0)  # the low false-alarm rates matter: spread them
    ax.set_xlim(left=-0.2)
    ax.set_xlabel("false alarms per minute [1/min] (linear below 1, logarithmic above)")
    ax.set_ylabel("mean lead time of the warned events [s]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5))
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "tradeoff.png"), dpi=150, bbox_inches="tight")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else None)

#!/usr/bin/env python3
"""Plots a lift chart written by `tiplab liftchart`: rated load [kg] over load-point radius and
height, over the front and over the side, each point labelled with its value and coloured by the
limit that governs it (tipping or hydraulics); out-of-reach points as grey crosses.

Usage: plot_liftchart.py liftchart.csv liftchart.png   (a .pdf is written beside the .png)
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLOURS = {"tipping": "#1f77b4", "hydraulic (boom)": "#d62728", "hydraulic (arm)": "#ff7f0e"}


def main(src, dst):
    rows = list(csv.DictReader(open(src, newline="")))
    fig, axes = plt.subplots(1, 2, figsize=(12, 5), sharey=True)
    for ax, direction in zip(axes, ("front", "side")):
        seen = set()
        for r in rows:
            if r["direction"] != direction:
                continue
            x, z = float(r["radius_m"]), float(r["height_m"])
            if r["reachable"] != "1":
                ax.plot(x, z, "x", color="0.7", ms=5)
                continue
            gov = r["governing"]
            kg = float(r["rated_load_kg"])
            label = gov if gov not in seen else None
            seen.add(gov)
            ax.plot(x, z, "o", color=COLOURS.get(gov, "k"), ms=7, label=label)
            text = f"{kg:.0f}" if kg >= 100 else f"{kg:.1f}" if kg >= 10 else f"{kg:.2f}"
            ax.annotate(text, (x, z), textcoords="offset points", xytext=(0, 7),
                        ha="center", fontsize=7)
        ax.set_title(f"rated load [kg], over the {direction}")
        ax.set_xlabel("load-point radius from the swing axis [m]")
        ax.grid(True, lw=0.3)
    axes[0].set_ylabel("load-point height above ground [m]")
    handles = [plt.Line2D([], [], ls="", marker="o", color=c, label=g) for g, c in COLOURS.items()]
    handles.append(plt.Line2D([], [], ls="", marker="x", color="0.7", label="out of reach"))
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=9,
               title="governing limit", title_fontsize=9)
    fig.suptitle("ISO 10567 lift chart (75 % tipping, 87 % hydraulic), bucket removed, firm level ground")
    fig.tight_layout(rect=(0, 0.1, 1, 1))
    fig.savefig(dst, dpi=120)
    if dst.endswith(".png"):
        fig.savefig(dst[:-4] + ".pdf")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])

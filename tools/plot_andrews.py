#!/usr/bin/python3
"""Plots the Andrews validation time series written by `tiplab validate andrews --out DIR`.

Usage: /usr/bin/python3 tools/plot_andrews.py DIR ACCURACY
  (e.g. DIR=build/andrews-study ACCURACY=1e-10; run with /usr/bin/python3, which has matplotlib)
Writes DIR/andrews_angles_<ACCURACY>.png (the seven angles of the Simbody RK-Merson run) and
DIR/andrews_difference_<ACCURACY>.png (|Simbody - IDA GGL| per angle over time, log scale).
"""
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

NAMES = ["beta", "theta", "gamma", "phi", "delta", "Omega", "epsilon"]


def main() -> None:
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    out, acc = Path(sys.argv[1]), sys.argv[2]
    simbody = pd.read_csv(out / f"andrews_simbody-rk-merson_{acc}.csv")
    ida = pd.read_csv(out / f"andrews_ida-ggl-index2_{acc}.csv")

    fig, ax = plt.subplots(figsize=(7, 4))
    for n in NAMES:
        ax.plot(simbody["t"] * 1e3, simbody[f"q_{n}"], label=n)
    ax.set(xlabel="t (ms)", ylabel="angle (rad)",
           title=f"Andrews' squeezer, Simbody RK-Merson, accuracy {acc}")
    ax.legend(ncol=4, fontsize=8)
    fig.tight_layout()
    fig.savefig(out / f"andrews_angles_{acc}.png", dpi=120)

    fig, ax = plt.subplots(figsize=(7, 4))
    for n in NAMES:
        diff = (simbody[f"q_{n}"] - ida[f"q_{n}"]).abs()
        ax.semilogy(simbody["t"] * 1e3, diff.clip(lower=1e-17), label=n)
    ax.set(xlabel="t (ms)", ylabel="|q_Simbody - q_IDA| (rad)",
           title=f"Simbody vs published DAE (IDA, GGL form), accuracy {acc}")
    ax.legend(ncol=4, fontsize=8)
    fig.tight_layout()
    fig.savefig(out / f"andrews_difference_{acc}.png", dpi=120)


if __name__ == "__main__":
    main()

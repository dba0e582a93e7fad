#!/usr/bin/env python3
"""Plots of a tiplab results folder (run by `tiplab report`; needs Debian's python3-matplotlib).

Usage: /usr/bin/python3 tools/plot_results.py RESULTS_DIR
Writes RESULTS_DIR/plots/*.png and *.pdf:
  series_<scenario>.{png,pdf}  every estimator's x against time with the true CoP and the
                               support-polygon edges (seed 0, base sweep point): the analogue of
                               the paper's Figs. 11-12
  errors.{png,pdf}             distribution of the x error per estimator, over all cases
  sweep_<axis>.{png,pdf}       RMSE x against a one-axis sweep's values
  tradeoff.{png,pdf}           accuracy (RMSE x) against warning lead time per estimator
"""
import csv
import json
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def save(fig, out, name):
    for ext in ("png", "pdf"):
        fig.savefig(os.path.join(out, f"{name}.{ext}"), dpi=130, bbox_inches="tight")
    plt.close(fig)


def main(d):
    out = os.path.join(d, "plots")
    os.makedirs(out, exist_ok=True)
    model_half = None
    cases = sorted(f for f in os.listdir(os.path.join(d, "cases")) if f.endswith(".json"))
    infos = [json.load(open(os.path.join(d, "cases", f))) for f in cases]
    # Support half-length from the model copy (undercarriage.track_length).
    for line in open(os.path.join(d, "model.yaml")):
        s = line.strip()
        if s.startswith("track_length:"):
            model_half = 0.5 * float(s.split(":")[1].split("#")[0])
    # Time series, seed 0 of the base point of each scenario.
    for info in infos:
        if info["seed_index"] != 0 or info["point_index"] != 0 or not info["simulation_ok"]:
            continue
        path = os.path.join(d, "series", "case_%06d.csv" % info["index"])
        if not os.path.exists(path):
            continue
        rows = read_csv(path)
        t = [float(r["t"]) for r in rows]
        fig, ax = plt.subplots(figsize=(8, 4))
        ax.plot(t, [1e3 * float(r["true_x"]) for r in rows], "k-", lw=2.0, label="true CoP")
        for e in info["estimators"]:
            lab = e["label"]
            ax.plot(t, [1e3 * float(r[lab + "_x"]) for r in rows], lw=0.9, label=lab)
        if model_half:
            for s in (-1, 1):
                ax.axhline(1e3 * s * model_half, color="r", ls="--", lw=0.8)
        if info["tipover_time"] >= 0:
            ax.axvline(info["tipover_time"], color="grey", ls=":", lw=0.8)
        ax.set_xlabel("t [s]")
        ax.set_ylabel("x in U [mm]")
        ax.set_title(f"{info['scenario']}: estimates and the true centre of pressure")
        ax.legend(fontsize=7, ncol=3)
        save(fig, out, "series_" + info["scenario"])
    # Error distributions from metrics.csv (RMSE x per case).
    metrics = [r for r in read_csv(os.path.join(d, "metrics.csv")) if r["status"] == "ok"]
    labels = list(dict.fromkeys(r["estimator"] for r in metrics))
    if metrics:
        fig, ax = plt.subplots(figsize=(6, 4))
        ax.boxplot([[1e3 * float(r["rmse_x"]) for r in metrics if r["estimator"] == l] for l in labels],
                   labels=labels)
        ax.set_ylabel("RMSE x per case [mm]")
        ax.set_title("error distribution over cases")
        save(fig, out, "errors")
    # Sweep curves when the sweep has one axis: RMSE x against its value.
    summary = read_csv(os.path.join(d, "summary.csv"))
    points = list(dict.fromkeys(r["point"] for r in summary))
    if len(points) > 1 and all("=" in p and ", " not in p for p in points):
        axis = points[0].split("=")[0]
        fig, ax = plt.subplots(figsize=(6, 4))
        for scen in dict.fromkeys(r["scenario"] for r in summary):
            for l in labels:
                rows = [r for r in summary if r["scenario"] == scen and r["estimator"] == l]
                try:
                    xs = [float(r["point"].split("=")[1].strip('"')) for r in rows]
                except ValueError:
                    xs = list(range(len(rows)))
                ax.errorbar(xs, [1e3 * float(r["rmse_x"]) for r in rows],
                            yerr=[1e3 * float(r["rmse_x_ci"]) if r["rmse_x_ci"] not in ("nan", "") else 0
                                  for r in rows], marker="o", capsize=2, label=f"{l} ({scen})")
        ax.set_xlabel(axis)
        ax.set_ylabel("RMSE x [mm]")
        ax.legend(fontsize=6)
        save(fig, out, "sweep_" + axis.replace(".", "_"))
    # Accuracy against warning lead time.
    fig, ax = plt.subplots(figsize=(6, 4))
    for l in labels:
        rows = [r for r in summary if r["estimator"] == l and r["lead_time"] not in ("nan", "")]
        ax.scatter([float(r["lead_time"]) for r in rows], [1e3 * float(r["rmse_x"]) for r in rows], label=l)
    ax.set_xlabel("warning lead time [s]")
    ax.set_ylabel("RMSE x [mm]")
    ax.legend(fontsize=7)
    save(fig, out, "tradeoff")


if __name__ == "__main__":
    main(sys.argv[1])

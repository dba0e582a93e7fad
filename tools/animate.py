#!/usr/bin/env python3
"""Draws a recorded run from the data `tiplab animate` computes (POSES.csv: the machine's pins in
U per record, the true CoP and the loaded track rows; POSES.json: track geometry, title and the
estimator series file if the run kept one).

Three panels: side view (x-z of U), top view (x-y of U) with the support rectangle, and the CoP's
x against time with a cursor. Every estimator keeps one colour (tools/palette.py, shared by every plot).

Usage: animate.py POSES.csv POSES.json OUT(.gif|.mp4|.png) [--fps N] [--speed S] [--frames T ...]
"""
import argparse
import csv
import json
import math
import os
import shutil
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.animation as animation  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import palette  # noqa: E402  one colour per estimator across the project's plots

TRUE_COLOUR = palette.TRUTH

LINKS = [  # (from, to, width): upper structure, boom, arm, bucket, linkage; cylinders thinner
    ("swing_base", "swing_top", 4), ("swing_top", "A1", 4), ("A1", "A2", 4),
    ("A1", "B3", 5), ("A1", "B1", 3), ("B1", "B2", 3), ("B2", "B3", 3),
    ("B3", "C4", 4), ("B3", "C1", 2), ("C1", "C2", 2), ("C2", "C3", 2), ("C3", "C4", 2),
    ("C4", "D1", 3), ("D1", "D2", 3), ("C4", "D2", 3),
    ("C3", "E1", 2), ("E1", "D1", 2),
]
CYLINDERS = [("A2", "B1"), ("B2", "C1"), ("C2", "E1")]


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    out = {k: [float(r[k]) if r[k] not in ("", "nan") else math.nan for r in rows]
           for k in rows[0].keys()}
    return out


def nearest(ts, t):
    lo, hi = 0, len(ts) - 1
    while lo < hi:
        mid = (lo + hi) // 2
        if ts[mid] < t:
            lo = mid + 1
        else:
            hi = mid
    if lo > 0 and abs(ts[lo - 1] - t) <= abs(ts[lo] - t):
        return lo - 1
    return lo


class Picture:
    def __init__(self, poses, meta, series):
        self.p, self.m, self.s = poses, meta, series
        self.labels = []
        if series:
            self.labels = [k[:-2] for k in series if k.endswith("_x") and k != "true_x"]
        L, g, w = meta["track_length"], meta["gauge"], meta["shoe_width"]
        self.fig = plt.figure(figsize=(13, 6.5))
        grid = self.fig.add_gridspec(2, 2, height_ratios=[3, 2])
        self.side = self.fig.add_subplot(grid[0, 0])
        self.top = self.fig.add_subplot(grid[0, 1])
        self.cop = self.fig.add_subplot(grid[1, :])
        xs = [v for k, vs in poses.items() if k.endswith("_x") and "cop" not in k for v in vs]
        zs = [v for k, vs in poses.items() if k.endswith("_z") for v in vs]
        ys = [v for k, vs in poses.items() if k.endswith("_y") and "cop" not in k for v in vs]
        pad = 0.05 * (max(xs) - min(xs))
        xlim = (min(min(xs), -L / 2) - pad, max(max(xs), L / 2) + pad)
        self.side.set_xlim(*xlim)
        self.side.set_ylim(min(min(zs), -0.05 * L) - pad, max(zs) + pad)
        self.top.set_xlim(*xlim)
        half = max(max(abs(v) for v in ys), (g + w) / 2) + pad
        self.top.set_ylim(-half, half)
        for ax, title in ((self.side, "side view (x-z of U)"), (self.top, "top view (x-y of U)")):
            ax.set_aspect("equal")
            ax.set_title(title, fontsize=10)
            ax.set_xlabel("x_U [m]")
            ax.grid(True, lw=0.3)
        self.side.set_ylabel("z_U [m]")
        self.top.set_ylabel("y_U [m]")
        # Ground line and the track's outline (side), tracks and support rectangle (top).
        self.side.axhline(0, color="0.5", lw=0.8)
        self.side.add_patch(plt.Rectangle((-L / 2, -0.03 * L), L, 0.03 * L, color="0.85"))
        for yc in (-g / 2, g / 2):
            self.top.add_patch(plt.Rectangle((-L / 2, yc - w / 2), L, w, color="0.85"))
        self.top.add_patch(plt.Rectangle((-L / 2, -(g + w) / 2), L, g + w, fill=False,
                                         ls="--", color="0.4", lw=1, label="support polygon"))
        (self.loaded,) = self.side.plot([], [], color="tab:green", lw=5, solid_capstyle="butt",
                                        label="loaded rows")
        self.link_lines = [self.side.plot([], [], color="0.25", lw=w_)[0] for _, _, w_ in LINKS]
        self.cyl_lines = [self.side.plot([], [], color="tab:brown", lw=2.5)[0] for _ in CYLINDERS]
        (self.top_arm,) = self.top.plot([], [], color="0.25", lw=3)
        (self.cop_side,) = self.side.plot([], [], "o", color=TRUE_COLOUR, ms=7, label="true CoP")
        (self.cop_top,) = self.top.plot([], [], "o", color=TRUE_COLOUR, ms=7, label="true CoP")
        self.est_side, self.est_top = [], []
        for i, lab in enumerate(self.labels):
            c = palette.colour(lab)
            self.est_side.append(self.side.plot([], [], "^", color=c, ms=6, label=lab)[0])
            self.est_top.append(self.top.plot([], [], "^", color=c, ms=6, label=lab)[0])
        self.top.legend(loc="upper right", fontsize=7)
        self.side.legend(loc="upper left", fontsize=7)
        # CoP x against time, edges dashed, and a cursor.
        t = poses["t"]
        self.cop.plot(t, poses["cop_u_x"], color=TRUE_COLOUR, lw=1.5, label="true CoP x")
        if series:
            for i, lab in enumerate(self.labels):
                self.cop.plot(series["t"], series[lab + "_x"], color=palette.colour(lab),
                              lw=1, label=lab)
        for e in (-L / 2, L / 2):
            self.cop.axhline(e, color="0.4", ls="--", lw=0.8)
        self.cop.set_xlabel("t [s]")
        self.cop.set_ylabel("CoP x_U [m]")
        self.cop.set_xlim(t[0], t[-1])
        self.cop.legend(loc="lower left", fontsize=7, ncol=min(6, 1 + len(self.labels)))
        self.cop.grid(True, lw=0.3)
        self.cursor = self.cop.axvline(t[0], color="tab:red", lw=1)
        self.suptitle = self.fig.suptitle("")
        self.fig.tight_layout(rect=(0, 0, 1, 0.95))

    def pt(self, name, i):
        return self.p[name + "_x"][i], self.p[name + "_y"][i], self.p[name + "_z"][i]

    def draw(self, t):
        i = nearest(self.p["t"], t)
        for line, (a, b, _) in zip(self.link_lines, LINKS):
            pa, pb = self.pt(a, i), self.pt(b, i)
            line.set_data([pa[0], pb[0]], [pa[2], pb[2]])
        for line, (a, b) in zip(self.cyl_lines, CYLINDERS):
            pa, pb = self.pt(a, i), self.pt(b, i)
            line.set_data([pa[0], pb[0]], [pa[2], pb[2]])
        chain = ["swing_top", "A1", "B3", "C4", "D2"]
        self.top_arm.set_data([self.pt(n, i)[0] for n in chain], [self.pt(n, i)[1] for n in chain])
        L, rows = self.m["track_length"], self.m["rows"]
        r0, r1 = self.p["first_loaded_row"][i], self.p["last_loaded_row"][i]
        if r0 >= 0 and rows > 1:
            x0, x1 = -L / 2 + L * r0 / (rows - 1), -L / 2 + L * r1 / (rows - 1)
            self.loaded.set_data([x0, x1], [0, 0])
        else:
            self.loaded.set_data([], [])
        cx, cy = self.p["cop_u_x"][i], self.p["cop_u_y"][i]
        self.cop_side.set_data([cx], [0])
        self.cop_top.set_data([cx], [cy])
        if self.s:
            k = nearest(self.s["t"], t)
            for lab, ls, lt in zip(self.labels, self.est_side, self.est_top):
                ex, ey = self.s[lab + "_x"][k], self.s[lab + "_y"][k]
                ls.set_data([ex], [0])
                lt.set_data([ex], [ey])
        self.cursor.set_xdata([t, t])
        self.suptitle.set_text("{} - {}: t = {:.3f} s, pitch {:+.2f} deg, roll {:+.2f} deg".format(
            self.m["title"], self.m["model"], self.p["t"][i],
            math.degrees(self.p["pitch"][i]), math.degrees(self.p["roll"][i])))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("poses")
    ap.add_argument("meta")
    ap.add_argument("out")
    ap.add_argument("--fps", type=float, default=20)
    ap.add_argument("--speed", type=float, default=1)
    ap.add_argument("--frames", type=float, nargs="*", default=[])
    a = ap.parse_args()
    poses = read_csv(a.poses)
    meta = json.load(open(a.meta))
    series = read_csv(meta["series"]) if meta.get("series") else None
    pic = Picture(poses, meta, series)
    stem, ext = os.path.splitext(a.out)
    for t in a.frames:
        pic.draw(t)
        pic.fig.savefig("{}_t{:.3f}.png".format(stem, t), dpi=100)
    if ext == ".png":
        return
    t0, t1 = poses["t"][0], poses["t"][-1]
    n = max(2, int((t1 - t0) / a.speed * a.fps) + 1)
    times = [t0 + (t1 - t0) * k / (n - 1) for k in range(n)]
    if ext == ".mp4":
        if not shutil.which("ffmpeg"):
            sys.exit("animate.py: .mp4 needs ffmpeg (apt-get install ffmpeg), or write a .gif")
        writer = animation.FFMpegWriter(fps=a.fps)
    else:
        writer = animation.PillowWriter(fps=a.fps)
    anim = animation.FuncAnimation(pic.fig, lambda k: pic.draw(times[k]), frames=n, blit=False)
    anim.save(a.out, writer=writer, dpi=80)


if __name__ == "__main__":
    main()

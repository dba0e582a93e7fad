#!/usr/bin/env python3
"""The static centre-of-gravity (CoG) estimator outside tiplab: numpy and the standard library.

Reads a case's sensor CSV (`tiplab sensors`) and the estimator's model (`tiplab sensors
--model-json`), writes an estimate CSV (t, x, y, warning, valid) for `tiplab score`. It is the
built-in `cog` estimator (src/estimation/cog_estimator.cpp) written again from the documents
only (docs/notation.md, docs/sensor-csv.md), so that scoring it reproduces the built-in's metrics:

  cylinder lengths -> joint angles (cylinder triangles) -> bucket four-bar -> link mass centres
  in S -> swing into U -> mass-weighted mean (x, y) in U  [m]

and the warning when the normalised margin min(1 - |x|/(L/2), 1 - |y|/(W/2)) drops below a
threshold (with hysteresis and debounce as the built-in warning logic).

    python3 cog_estimator.py sensors.csv model.json estimate.csv [--threshold 0.1]
"""
import argparse
import json
import math
import sys

import numpy as np


def rotate(v, angle):
    """v turned counter-clockwise by `angle` in the side plane (x forward, z up)."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([c * v[0] - s * v[1], s * v[0] + c * v[1]])


def signed_angle(a, b):
    """Counter-clockwise angle from a to b [rad]."""
    return math.atan2(a[0] * b[1] - a[1] * b[0], a[0] * b[0] + a[1] * b[1])


class CylinderTriangle:
    """A joint turned by a cylinder: pivot, cylinder base pin and rod pin (reference pose)."""

    def __init__(self, pivot, base, rod):
        self.r_base = float(np.linalg.norm(base - pivot))
        self.r_rod = float(np.linalg.norm(rod - pivot))
        self.phi_ref = signed_angle(base - pivot, rod - pivot)

    def angle(self, length):
        """Joint angle from the reference pose for a pin-to-pin length [m]; None if no triangle."""
        k = self.r_base * self.r_rod
        c = (self.r_base ** 2 + self.r_rod ** 2 - length * length) / (2.0 * k)
        if not length > 0 or abs(c) > 1.0:
            return None
        phi = math.copysign(math.acos(c), 1.0 if self.phi_ref >= 0 else -1.0)
        return phi - self.phi_ref


class FourBar:
    """The bucket linkage C3-E1-D1-C4: rocker angle -> bucket and connecting-link angles."""

    def __init__(self, c3, c4, e1, d1):
        self.c3, self.c4, self.e1_ref, self.d1_ref = c3, c4, e1, d1
        self.b = float(np.linalg.norm(d1 - e1))
        self.c = float(np.linalg.norm(d1 - c4))
        cross = (e1 - c4)[0] * (d1 - c4)[1] - (e1 - c4)[1] * (d1 - c4)[0]
        self.side = 1.0 if cross >= 0 else -1.0
        self.link_ref = math.atan2((d1 - e1)[1], (d1 - e1)[0])

    def from_rocker(self, rocker):
        """(bucket, link) angles [rad] for a rocker angle, or None when the loop cannot close."""
        e1 = self.c3 + rotate(self.e1_ref - self.c3, rocker)
        pq = e1 - self.c4
        d = float(np.linalg.norm(pq))
        cos_g = (self.c ** 2 + d * d - self.b ** 2) / (2.0 * self.c * d)
        if not d > 0 or abs(cos_g) > 1.0:
            return None
        d1 = self.c4 + self.c * rotate(pq / d, self.side * math.acos(cos_g))
        bucket = signed_angle(self.d1_ref - self.c4, d1 - self.c4)
        link = math.remainder(math.atan2((d1 - e1)[1], (d1 - e1)[0]) - self.link_ref, 2.0 * math.pi)
        return bucket, link


class CogEstimator:
    """Mass-weighted mean of the seven bodies' mass centres, in U."""

    def __init__(self, model):
        pin = {k: np.array(v, dtype=float) for k, v in model["pins"].items()}
        self.pin = pin
        self.joints = [
            CylinderTriangle(pin["boom_foot"], pin["boom_cylinder_base"], pin["boom_cylinder_rod"]),
            CylinderTriangle(pin["arm_pivot"], pin["arm_cylinder_base"], pin["arm_cylinder_rod"]),
            CylinderTriangle(pin["rocker_pivot"], pin["bucket_cylinder_base"], pin["rocker_link"]),
        ]
        self.four_bar = FourBar(pin["rocker_pivot"], pin["bucket_pivot"], pin["rocker_link"],
                                pin["link_bucket"])
        b = model["bodies"]
        self.links = [b[n] for n in ("boom", "arm", "bucket", "rocker", "link")]
        self.under, self.upper = b["undercarriage"], b["upper_structure"]
        self.origin_s = np.array([model["swing"]["axis_x"], 0.0, model["swing"]["bearing_height"]])
        masses = [self.under["mass"], self.upper["mass"]] + [l["mass"] for l in self.links]
        self.total_mass = sum(masses)
        # The links' proximal pins (their frames' origins) at the reference pose.
        self.origin_ref = [pin["boom_foot"], pin["arm_pivot"], pin["bucket_pivot"],
                           pin["rocker_pivot"], pin["rocker_link"]]

    def com(self, lengths, swing):
        """Mass centre (x, y, z) in U [m], or None when a cylinder length fits no posture."""
        q = [j.angle(l) for j, l in zip(self.joints, lengths)]
        if any(a is None for a in q):
            return None
        linkage = self.four_bar.from_rocker(q[2])
        if linkage is None:
            return None
        bucket, link = linkage
        pin = self.pin
        th_arm = q[0] + q[1]
        theta = [q[0], th_arm, th_arm + bucket, th_arm + q[2], th_arm + link]
        o_arm = pin["boom_foot"] + rotate(pin["arm_pivot"] - pin["boom_foot"], theta[0])
        o_rocker = o_arm + rotate(pin["rocker_pivot"] - pin["arm_pivot"], th_arm)
        origins = [pin["boom_foot"], o_arm,
                   o_arm + rotate(pin["bucket_pivot"] - pin["arm_pivot"], th_arm), o_rocker,
                   o_rocker + rotate(pin["rocker_link"] - pin["rocker_pivot"], theta[3])]
        c, s = math.cos(swing), math.sin(swing)

        def in_u(p_s):  # a point of S into U: swing about z, then S's origin in U
            return self.origin_s + np.array([c * p_s[0] - s * p_s[1], s * p_s[0] + c * p_s[1], p_s[2]])

        total = self.under["mass"] * np.array(self.under["com"], dtype=float)
        total = total + self.upper["mass"] * in_u(np.array(self.upper["com"], dtype=float))
        for body, o, o_ref, th in zip(self.links, origins, self.origin_ref, theta):
            ref = np.array([body["com"][0], body["com"][2]]) - o_ref
            p = o + rotate(ref, th)
            total = total + body["mass"] * in_u(np.array([p[0], body["com"][1], p[1]]))
        return total / self.total_mass


class Warning:
    """Warn while the normalised margin is below threshold; clear above threshold + hysteresis;
    a change needs `debounce` seconds of samples (the built-in WarningLogic)."""

    def __init__(self, threshold, hysteresis, debounce, sample_period):
        self.threshold, self.hysteresis = threshold, hysteresis
        self.n = max(1, int(math.floor(debounce / sample_period + 0.5)))
        self.on, self.count = False, 0

    def step(self, margin, valid):
        if self.on:
            change = valid and margin >= self.threshold + self.hysteresis
        else:
            change = (not valid) or margin < self.threshold
        self.count = self.count + 1 if change else 0
        if self.count >= self.n:
            self.on, self.count = not self.on, 0
        return self.on


def read_sensor_csv(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, i] for i, name in enumerate(header)}


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sensors", help="sensor CSV of `tiplab sensors`")
    ap.add_argument("model", help="estimator model JSON of `tiplab sensors --model-json`")
    ap.add_argument("out", help="estimate CSV to write (t, x, y, warning, valid)")
    ap.add_argument("--threshold", type=float, default=0.1, help="warning threshold [-]")
    ap.add_argument("--hysteresis", type=float, default=0.0, help="[-]")
    ap.add_argument("--debounce", type=float, default=0.0, help="[s]")
    args = ap.parse_args(argv)

    with open(args.model) as f:
        model = json.load(f)
    if model.get("tiplab_estimator_model") != 1:
        sys.exit(f"{args.model}: not a version-1 tiplab estimator model")
    s = read_sensor_csv(args.sensors)
    t = s["t"]
    lengths = np.column_stack([s["length_boom"], s["length_arm"], s["length_bucket"]])
    est = CogEstimator(model)
    half_l, half_w = model["support"]["half_length"], model["support"]["half_width"]
    period = float(t[1] - t[0]) if len(t) > 1 else 1.0
    warn = Warning(args.threshold, args.hysteresis, args.debounce, period)

    rows = ["t,x,y,warning,valid"]
    last, margin = np.zeros(2), 1.0
    for i in range(len(t)):
        com = est.com(lengths[i], s["swing_angle"][i])
        valid = com is not None
        if valid:
            last = com[:2]
            margin = min(1.0 - abs(last[0]) / half_l, 1.0 - abs(last[1]) / half_w)
        on = warn.step(margin, valid)
        rows.append(f"{float(t[i])!r},{float(last[0])!r},{float(last[1])!r},{int(on)},{int(valid)}")
    with open(args.out, "w") as f:
        f.write("\n".join(rows) + "\n")
    print(f"cog_estimator.py: {len(t)} samples -> {args.out}")


if __name__ == "__main__":
    main(sys.argv[1:])

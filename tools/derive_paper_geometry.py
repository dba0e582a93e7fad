#!/usr/bin/env python3
"""Derives the pin table of models/paper_scale.yaml from the full-size pin table.

The paper (Table 2) gives only link lengths L1..L3, mass-centre distances l1..l3 with angular
offsets alpha1..3, and x_joint. Its cylinder pins are not published. This script keeps the shape
of the full-size mechanism (MathWorks Excavator-Simscape "Design A", models/full_size.yaml) and
scales each link about its proximal joint so that |A1 B3| = L1, |B3 C4| = L2, |C4 D2| = L3:
  boom pins (B1, B2, B3) and the upper-structure pin A2 scale by s1 about A1,
  arm pins (C1, C2, C3, C4) by s2 about B3, bucket pins (D1, D2) by s3 about C4, and the
  rocker-link pin E1 by s2 about C3 (it moves with the arm-side rocker).
Cylinder length limits are those that give the full-size joint-angle range at each end.
Run: /usr/bin/python3 tools/derive_paper_geometry.py   (prints YAML fragments)
"""
import math

FULL = {  # (x, z) in m, reference pose
    "A1": (0.0, 0.70), "A2": (0.9000, 0.4750), "B1": (1.6825, 3.6050), "B2": (1.8050, 4.1269),
    "B3": (5.7012, 3.2253), "C1": (5.6642, 4.2641), "C2": (6.4528, 3.6418), "C3": (7.2375, 1.5979),
    "C4": (7.5958, 0.9339), "E1": (8.0225, 2.0441), "D1": (8.1467, 1.3393), "D2": (8.3501, -0.8885),
}
FULL_LIMITS = {"boom": (2.60, 3.90), "arm": (3.10, 4.60), "bucket": (1.90, 2.90)}  # models/full_size.yaml
L1, L2, L3 = 0.36840, 0.13659, 0.11578
X_JOINT, Z_JOINT = 0.05174, 0.06  # x_joint from Table 2; the height is an assumption


def sub(a, b): return (a[0] - b[0], a[1] - b[1])
def add(a, b): return (a[0] + b[0], a[1] + b[1])
def mul(s, a): return (s * a[0], s * a[1])
def norm(a): return math.hypot(a[0], a[1])
def ang(a, b): return math.atan2(a[0] * b[1] - a[1] * b[0], a[0] * b[0] + a[1] * b[1])


def length_at(pivot, base, rod, q):
    rb, rr = norm(sub(base, pivot)), norm(sub(rod, pivot))
    phi = ang(sub(base, pivot), sub(rod, pivot)) + q
    return math.sqrt(rb * rb + rr * rr - 2 * rb * rr * math.cos(phi))


def angle_at(pivot, base, rod, length):
    rb, rr = norm(sub(base, pivot)), norm(sub(rod, pivot))
    phi_ref = ang(sub(base, pivot), sub(rod, pivot))
    c = (rb * rb + rr * rr - length * length) / (2 * rb * rr)
    return math.copysign(math.acos(c), phi_ref) - phi_ref


f = FULL
s1 = L1 / norm(sub(f["B3"], f["A1"]))
s2 = L2 / norm(sub(f["C4"], f["B3"]))
s3 = L3 / norm(sub(f["D2"], f["C4"]))
p = {"A1": (X_JOINT, Z_JOINT)}
for k in ("A2", "B1", "B2", "B3"):
    p[k] = add(p["A1"], mul(s1, sub(f[k], f["A1"])))
for k in ("C1", "C2", "C3", "C4"):
    p[k] = add(p["B3"], mul(s2, sub(f[k], f["B3"])))
for k in ("D1", "D2"):
    p[k] = add(p["C4"], mul(s3, sub(f[k], f["C4"])))
p["E1"] = add(p["C3"], mul(s2, sub(f["E1"], f["C3"])))

names = {"A1": "boom_foot", "A2": "boom_cylinder_base", "B1": "boom_cylinder_rod",
         "B2": "arm_cylinder_base", "B3": "arm_pivot", "C1": "arm_cylinder_rod",
         "C2": "bucket_cylinder_base", "C3": "rocker_pivot", "C4": "bucket_pivot",
         "E1": "rocker_link", "D1": "link_bucket", "D2": "bucket_tip"}
print(f"# scales s1 = {s1:.6f}, s2 = {s2:.6f}, s3 = {s3:.6f}")
for k, n in names.items():
    print(f"    {n + ':':<22}[{p[k][0]:.6f}, {p[k][1]:.6f}]   # {k}")

tri = {"boom": ("A1", "A2", "B1"), "arm": ("B3", "B2", "C1"), "bucket": ("C3", "C2", "E1")}
for cyl, (pv, b, r) in tri.items():
    lo, hi = FULL_LIMITS[cyl]
    qlo = angle_at(f[pv], f[b], f[r], lo)
    qhi = angle_at(f[pv], f[b], f[r], hi)
    llo = length_at(p[pv], p[b], p[r], qlo)
    lhi = length_at(p[pv], p[b], p[r], qhi)
    lref = length_at(p[pv], p[b], p[r], 0.0)
    print(f"# {cyl}: full range {math.degrees(qlo):+.2f}..{math.degrees(qhi):+.2f} deg;"
          f" length_min {llo:.6f}, length_max {lhi:.6f}, reference {lref:.6f}")

# Mass centres: at l_i from the proximal joint, rotated alpha_i counter-clockwise from the link
# line (assumption: the paper does not say to which side).
for name, (a, b, l, al) in {"boom": ("A1", "B3", 0.16020, 14.70), "arm": ("B3", "C4", 0.05080, 10.79),
                            "bucket": ("C4", "D2", 0.06049, 23.84)}.items():
    d = sub(p[b], p[a]); u = mul(1 / norm(d), d); t = math.radians(al)
    r = (u[0] * math.cos(t) - u[1] * math.sin(t), u[0] * math.sin(t) + u[1] * math.cos(t))
    c = add(p[a], mul(l, r))
    print(f"# {name} com: [{c[0]:.6f}, 0.0, {c[1]:.6f}]")

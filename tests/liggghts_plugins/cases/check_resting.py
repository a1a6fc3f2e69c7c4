"""Case test: contact force and local hold-up grid (resting.in).
References: a fine resting on a frozen sphere at its static overlap presses
with its weight m g: the contact force on the sphere is (0, 0, -m g), on the
fines (0, 0, +m g), one contact each (tolerance 1e-6 relative: the fine
starts exactly at equilibrium); the hold-up grid holds each fine's volume in
its cell (4 x 4 x 4 cells of 0.01 m), in vol %, zero elsewhere (1e-9).
usage: check_resting.py EXE SCRATCH"""
import math
import sys

import demcase

exe, scratch = sys.argv[1], sys.argv[2]
demcase.run_liggghts(exe, scratch, "resting.in", {})
m = demcase.sphere_mass(0.0025, 2450.0)
w = m * 9.81
failures = []
for name, sign in (("coarse", -1), ("fines", 1)):
    t, fx, fy, fz, f, contacts = demcase.read_table_csv(scratch + "/post/force_%s.csv" % name)[-1]
    print("on %s: F = (%.3e, %.3e, %.6e) N, %d contacts; weight of the fine %.6e N" % (name, fx, fy, fz, contacts, w))
    if abs(fz - sign * w) > 1e-6 * w or abs(fx) > 1e-9 * w or abs(fy) > 1e-9 * w or contacts != 1:
        failures.append(name)

vtk = open(scratch + "/post/vtk/holdup_100.vtk").read().split("LOOKUP_TABLE default")[1].split()
values = [float(v) for v in vtk]
cell = 0.01 ** 3
v_fine = 4.0 / 3.0 * math.pi * 0.00125 ** 3


def index(x, y, z):
    c = [int((q + 0.02) / 0.01) for q in (x, y, z)]
    return (c[2] * 4 + c[1]) * 4 + c[0]


expected = [0.0] * 64
z0 = 0.0125 + 0.00125 - w / 1000
expected[index(0.0, 0.0, z0)] += 100 * v_fine / cell
expected[index(0.015, 0.015, -0.015)] += 100 * v_fine / cell
worst = max(abs(a - b) for a, b in zip(values, expected))
print("hold-up grid: %d cells, largest deviation %.2e vol%% (a fine holds %.4f vol%% of a cell)"
      % (len(values), worst, 100 * v_fine / cell))
if len(values) != 64 or worst > 1e-9 * 100 * v_fine / cell:
    failures.append("grid")
if failures:
    raise SystemExit("FAIL: " + ", ".join(failures))
print("PASS")

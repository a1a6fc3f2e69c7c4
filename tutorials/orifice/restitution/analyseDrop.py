#!/usr/bin/python3
"""Reads a drop run (DEM/drop.dat and the coarse sphere's dumps) and appends
one row to postProcessing/restitution.csv:
K,e_set,dt,impact_speed,rebound_speed,e_measured,peak_overlap,overlap_percent_of_d,steps_in_contact,coarse_moved

impact speed: |vz| at the last step before the contact force appears (fz
departs from the weight);
rebound speed: vz at the first step after it vanishes (gravity changes the
speed by g dt per step, 1e-5 m/s at dt 1e-6).
usage: analyseDrop.py RUN_FOLDER K E DT [CSV]"""
import os
import sys

run, K, e, dt = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
csv = sys.argv[5] if len(sys.argv) > 5 else "postProcessing/restitution.csv"
rows = []
with open(os.path.join(run, "drop.dat")) as f:
    for line in f:
        try:
            rows.append([float(x) for x in line.split()])
        except ValueError:
            pass
weight = rows[0][3]  # fz in free fall: gravity only
contact = [i for i, r in enumerate(rows) if abs(r[3] - weight) > 1e-9 * abs(weight)]
if not contact:
    raise SystemExit("analyseDrop: no contact in %s/drop.dat" % run)
first, last = contact[0], contact[-1]
if last + 1 >= len(rows):
    raise SystemExit("analyseDrop: the contact had not ended at the end of the run")
impact = -rows[first - 1][2]
rebound = rows[last + 1][2]
rFine, rCoarse = 0.00125, 0.0125
overlap = (rFine + rCoarse) - min(r[1] for r in rows)


def body(path):
    with open(os.path.join(run, path)) as f:
        return f.read().split("ITEM: ATOMS")[1]


moved = body("coarse_before.dump") != body("coarse_after.dump")
os.makedirs(os.path.dirname(csv) or ".", exist_ok=True)
new = not os.path.exists(csv)
with open(csv, "a") as f:
    if new:
        f.write("K,e_set,dt,impact_speed,rebound_speed,e_measured,peak_overlap,"
                "overlap_percent_of_d,steps_in_contact,coarse_moved\n")
    f.write("%g,%g,%g,%.6f,%.6f,%.6f,%.4e,%.2f,%d,%d\n"
            % (K, e, dt, impact, rebound, rebound / impact, overlap, 100 * overlap / (2 * rFine),
               last - first + 1, int(moved)))
print("K %g N/m, dt %g s: impact %.4f m/s, rebound %.4f m/s, e %.4f (set %g), peak overlap %.3e m "
      "(%.1f %% of d), %d steps in contact, fixed sphere %s"
      % (K, dt, impact, rebound, rebound / impact, e, overlap, 100 * overlap / (2 * rFine),
         last - first + 1, "MOVED" if moved else "bitwise still"))

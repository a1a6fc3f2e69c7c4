"""Case test: the study's restitution calibration (tutorials/orifice/restitution),
a 2.5 mm glass sphere dropped under gravity from 60 mm onto a frozen 25 mm
sphere with the study's K = 100 N/m, e = 0.92, dt = 1e-6 s.
Reference: rebound/impact speed = 0.92 (the set e, exact for the linear law
with tension; gravity shifts it by ~g/(omega v) ~ 0.04 %), tolerance 1 %;
the frozen sphere must stay bitwise still; the overlap is reported.

usage: check_drop.py EXE SCRATCH TUTORIAL_DIR"""
import csv
import os
import shutil
import subprocess
import sys

import demcase

exe, scratch, tutorial = sys.argv[1], sys.argv[2], sys.argv[3]
K, e, dt = 100, 0.92, 1e-6
run = os.path.join(scratch, "run")
shutil.rmtree(scratch, ignore_errors=True)
os.makedirs(run)
shutil.copy(os.path.join(tutorial, "DEM", "in.drop"), run)
exe = os.path.abspath(exe)
demcase.run_liggghts(exe, run, "in.drop", {"K": K, "e": e, "dt": dt}, wipe=False)
table = os.path.join(scratch, "restitution.csv")
subprocess.run(["/usr/bin/python3", os.path.join(tutorial, "analyseDrop.py"), run, str(K), str(e), str(dt), table],
               check=True)
row = list(csv.DictReader(open(table)))[0]
e_meas = float(row["e_measured"])
err = (e_meas - e) / e
print("drop: e measured %.5f (set %.2f, err %+.3f %%), impact %s m/s, peak overlap %s m (%s %% of d), moved %s"
      % (e_meas, e, 100 * err, row["impact_speed"], row["peak_overlap"], row["overlap_percent_of_d"],
         row["coarse_moved"]))
if abs(err) > 0.01 or row["coarse_moved"] != "0":
    raise SystemExit("FAIL")
print("PASS")

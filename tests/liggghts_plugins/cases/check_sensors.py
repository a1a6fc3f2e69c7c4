"""Case test: sensor-plane crossing times of fines falling from rest
(sensors.in) against free fall, t = sqrt(2 (h0 - z) / g), and the passing
time between the planes; tolerance 1e-6 s (the integrator's own error at
dt = 1e-5 s is ~g dt t ~ 1e-7 s).
usage: check_sensors.py EXE SCRATCH [NPROCS]  (2: the particles are spread
over two ranks, the events gathered on rank 0)"""
import math
import sys

import demcase

exe, scratch = sys.argv[1], sys.argv[2]
nprocs = int(sys.argv[3]) if len(sys.argv) > 3 else 1
g, up, low = 9.81, 0.012, 0.004
dt = 1e-5
demcase.run_liggghts(exe, scratch, "sensors.in", {"dt": dt, "steps": 8000}, nprocs=nprocs)
rows = demcase.read_table_csv(scratch + "/post/sensors.csv")
heights = {1: 0.020, 2: 0.025, 3: 0.030}
worst = 0.0
for r in rows:
    h0 = heights[int(r[0])]
    tu, tl = math.sqrt(2 * (h0 - up) / g), math.sqrt(2 * (h0 - low) / g)
    worst = max(worst, abs(r[1] - tu), abs(r[2] - tl), abs(r[3] - (tl - tu)))
    print("particle %d: t_upper %.7f (exact %.7f), t_lower %.7f (exact %.7f), passing %.7f s"
          % (int(r[0]), r[1], tu, r[2], tl, r[3]))
print("largest error %.2e s" % worst)
if len(rows) != 3 or worst > 1e-6:
    raise SystemExit("FAIL")
print("PASS")

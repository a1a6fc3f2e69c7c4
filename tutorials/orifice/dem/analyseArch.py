#!/usr/bin/python3
"""From an arch run (RUN/postProcessing/count.csv, above.csv, fines_final.dump)
writes postProcessing/arch_K<K>.csv (time, fines in the prism, fines above the
orifice plane) and reports an arch when fines stay above the orifice with an
unchanged count over the last ARCH_WINDOW (0.1 s) and a mean speed below
1 mm/s at the end.
usage: analyseArch.py RUN K"""
import csv
import math
import os
import sys

run, K = sys.argv[1], sys.argv[2]
window = 0.1


def rows(name):
    return list(csv.DictReader(open(os.path.join(run, "postProcessing", name))))


count, above = rows("count.csv"), rows("above.csv")
os.makedirs("postProcessing", exist_ok=True)
with open("postProcessing/arch_K%s.csv" % K, "w") as f:
    f.write("time,in_prism,above_orifice,escaped\n")
    for c, a in zip(count, above):
        f.write("%s,%s,%s,%s\n" % (c["time[s]"], c["inBedCount"], a["inBedCount"], c["escapedCount"]))
t_end = float(above[-1]["time[s]"])
recent = [int(a["inBedCount"]) for a in above if float(a["time[s]"]) >= t_end - window]
speeds = []
with open(os.path.join(run, "postProcessing", "fines_final.dump")) as f:
    for line in f.read().split("ITEM: ATOMS")[1].splitlines()[1:]:
        v = [float(x) for x in line.split()]
        speeds.append(math.sqrt(v[4] ** 2 + v[5] ** 2 + v[6] ** 2))
mean_speed = sum(speeds) / len(speeds) if speeds else 0.0
held = recent[-1]
arch = held > 0 and len(set(recent)) == 1 and mean_speed < 1e-3
print("K %s: at t = %.3f s %s fines in the prism, %d above the orifice, %s escaped; mean speed %.2e m/s: %s"
      % (K, t_end, count[-1]["inBedCount"], held, count[-1]["escapedCount"], mean_speed,
         "ARCH (%d fines held above the orifice for the last %.2f s)" % (held, window) if arch else "no arch"))

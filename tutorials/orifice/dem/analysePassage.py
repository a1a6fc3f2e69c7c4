#!/usr/bin/python3
"""From a drops run (RUN/postProcessing/sensors.csv and RUN/drops.csv) appends
to postProcessing/passage.csv rows  position,K,member,passing_time  (member 0
the unperturbed drop) and to postProcessing/passage_summary.csv rows
position,K,drops,passed,member0_passing_time,mean,std  (mean and standard
deviation over the members that crossed both planes; a fine that never
crosses the lower plane, e.g. trapped or bounced out, has no passing time).
usage: analysePassage.py RUN K"""
import csv
import math
import os
import sys

run, K = sys.argv[1], sys.argv[2]
drops = {int(r["id"]): r for r in csv.DictReader(open(os.path.join(run, "DEM", "drops.csv")))}
passing = {}
for r in csv.DictReader(open(os.path.join(run, "postProcessing", "sensors.csv"))):
    passing[int(r["id"])] = float(r["passing_time[s]"])

os.makedirs("postProcessing", exist_ok=True)


def append(path, header, rows):
    new = not os.path.exists(path)
    with open(path, "a") as f:
        if new:
            f.write(header + "\n")
        for row in rows:
            f.write(",".join(str(x) for x in row) + "\n")


rows, summary = [], []
for position in "ABCDEF":
    ids = sorted(i for i, d in drops.items() if d["position"] == position)
    times = []
    for i in ids:
        t = passing.get(i)
        rows.append((position, K, drops[i]["member"], "%.6f" % t if t is not None else ""))
        if t is not None:
            times.append(t)
    t0 = passing.get(ids[0])
    mean = sum(times) / len(times) if times else float("nan")
    std = math.sqrt(sum((t - mean) ** 2 for t in times) / (len(times) - 1)) if len(times) > 1 else float("nan")
    summary.append((position, K, len(ids), len(times), "%.6f" % t0 if t0 is not None else "", "%.6f" % mean, "%.6f" % std))
    print("K %s position %s: %d/%d drops passed; member 0 %s s, mean %.4f s, spread (std) %.4f s"
          % (K, position, len(times), len(ids), "%.4f" % t0 if t0 is not None else "-", mean, std))
append("postProcessing/passage.csv", "position,K,member,passing_time", rows)
append("postProcessing/passage_summary.csv", "position,K,drops,passed,member0_passing_time,mean,std", summary)

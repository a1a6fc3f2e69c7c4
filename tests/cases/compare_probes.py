#!/usr/bin/python3
"""Compare the last probe rows of two runs of a case (e.g. 1 and 2 MPI ranks).

usage: compare_probes.py caseA caseB field [relative_tolerance]
Every number of the last row must agree within the tolerance (default 1e-8,
relative to the largest magnitude in that row).
"""
import sys, re, pathlib

def last(case, field):
    files = sorted((pathlib.Path(case) / "postProcessing" / "probes").glob("*/" + field))
    if not files:
        sys.exit(f"compare_probes: no probes file for {field} under {case}")
    rows = [l for l in files[-1].read_text().splitlines() if l and not l.startswith("#")]
    return [float(v) for v in re.findall(r"[-+0-9.eE]+", rows[-1])]

a, b, field = sys.argv[1:4]
tol = float(sys.argv[4]) if len(sys.argv) > 4 else 1e-8
ra, rb = last(a, field), last(b, field)
if len(ra) != len(rb):
    sys.exit(f"compare_probes: {field}: rows differ in length ({len(ra)} vs {len(rb)})")
scale = max(abs(v) for v in ra[1:]) or 1.0
worst = max(abs(x - y) for x, y in zip(ra, rb)) / scale
print(f"{field}: largest relative difference {worst:.3e} (tolerance {tol:.0e})")
sys.exit(0 if worst <= tol else 1)

"""Case test: hold-up of known placements (placements.in) against the exact
sphere-slice volumes computed here: band 1 holds one whole fine and half of
the one on the band edge, band 2 the other half; void basis removes the bed
sphere's volume from band 2.  Tolerance 1e-9 relative (round-off).
usage: check_placements.py EXE SCRATCH"""
import math
import sys

import demcase

exe, scratch = sys.argv[1], sys.argv[2]
demcase.run_liggghts(exe, scratch, "placements.in", {})
vs = 4.0 / 3.0 * math.pi * 0.001 ** 3
vbed = 4.0 / 3.0 * math.pi * 0.003 ** 3
band = 1e-4 * 0.01
expected_total = [100 * 1.5 * vs / band, 100 * 0.5 * vs / band]
expected_void = [100 * 1.5 * vs / band, 100 * 0.5 * vs / (band - vbed)]
ok = True
for name, expected in (("total", expected_total), ("void", expected_void)):
    rows = demcase.read_table_csv(scratch + "/post/holdup_%s.csv" % name)
    got = rows[-1][1:]
    print("hold-up %s basis: %s vol%%, exact %s" % (name, got, expected))
    ok = ok and all(abs(g - x) <= 1e-9 * x for g, x in zip(got, expected)) and len(got) == 2
if not ok:
    raise SystemExit("FAIL")
print("PASS")

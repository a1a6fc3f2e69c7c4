"""Case test: bedflow/frozen keeps frozen-frozen pairs out of the neighbour
lists (exclude_pairs yes, the default): two overlapping frozen spheres of the
mobile particles' type show no contact and no force; with exclude_pairs no
the same pair is listed (one contact; LIGGGHTS then computes its force, 0.1 N
on each sphere, internal to the bed so its sum is zero), which proves the
check can fail.
usage: check_frozen_pairs.py EXE SCRATCH"""
import sys

import demcase

exe, scratch = sys.argv[1], sys.argv[2]
seen = {}
for exclude in ("yes", "no"):
    demcase.run_liggghts(exe, scratch + "/" + exclude, "frozen_pairs.in", {"exclude": exclude})
    t, fx, fy, fz, f, contacts = demcase.read_table_csv(scratch + "/" + exclude + "/post/bed_force.csv")[-1]
    seen[exclude] = contacts
    print("exclude_pairs %s: %d frozen-frozen contacts listed, net force on the bed %.3e N" % (exclude, contacts, f))
if seen["yes"] != 0 or seen["no"] != 1:
    raise SystemExit("FAIL")
print("PASS")

"""Case test: bedflow/frozen's prune_list (after each neighbour build, the
atoms that own no pair and are no one's partner leave the pair's list) does
not change the motion: 9 mobile spheres falling onto a frozen layer, over 48
neighbour builds with contacts held across them, end bitwise where they end
with prune_list no, whichever atoms come first in the arrays (first all: the
bed owns the bed-mobile pairs; first mobile: the mobile spheres own them and
the bed atoms stay listed as partners only) and on 2 ranks; and with yes the
list holds fewer atoms than were built (so the pruning is on: the check
can fail both ways). The contact counts and forces that
bedflow/contactforce reads from its copy of the pair's list (every 50
steps) must be the same too.
usage: check_frozen_prune.py EXE SCRATCH"""
import re
import sys

import demcase

exe, scratch = sys.argv[1], sys.argv[2]
failed = False
for first, nprocs in (("all", 1), ("mobile", 1), ("mobile", 2)):
    ends, counts = {}, {}
    for prune in ("yes", "no"):
        folder = "%s/%s-np%d-%s" % (scratch, first, nprocs, prune)
        out = demcase.run_liggghts(exe, folder, "frozen_prune.in", {"prune": prune, "first": first}, nprocs=nprocs)
        m = re.search(r"pair list: (\S+) of (\S+) atoms", out)
        counts[prune] = (float(m.group(1)), float(m.group(2))) if m else None
        with open(folder + "/post/mobile.txt") as f:
            atoms = f.read().split("ITEM: ATOMS")[-1]
        with open(folder + "/post/contacts.csv") as f:
            ends[prune] = (atoms, f.read())
    mobile = len([l for l in ends["yes"][0].splitlines()[1:] if l.strip()])
    same = ends["yes"] == ends["no"]
    print("first %s, %d rank(s): %d mobile spheres at the end; pruned list %s of %s atoms; motion %s"
          % (first, nprocs, mobile, *(counts["yes"] or ("?", "?")),
             "and contacts bitwise the same as without pruning" if same else "or contacts DIFFER from the run without pruning"))
    if not same or mobile != 9 or not counts["yes"] or not counts["yes"][0] < counts["yes"][1] \
            or counts["no"] != (0.0, 0.0):
        failed = True
if failed:
    raise SystemExit("FAIL")
print("PASS")

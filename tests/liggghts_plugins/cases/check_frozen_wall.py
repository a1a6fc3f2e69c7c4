"""Case test: bedflow/frozen keeps frozen atoms out of mesh walls' neighbour
lists (exclude_pairs yes): a frozen sphere pressed 0.1 mm into a mesh floor
is listed by no triangle, the mobile sphere 0.2 mm above it by one or two;
with exclude_pairs no the frozen sphere is listed (so the check can fail);
with the mesh fix on group all the frozen sphere stays listed and the run
warns how to avoid it, unless mesh_walls keep says the deck wants it so.
usage: check_frozen_wall.py EXE SCRATCH"""
import struct
import sys

import demcase

exe, scratch = sys.argv[1], sys.argv[2]


def neighbours(folder):
    """Triangles listing each atom (id -> count) at the last dump."""
    rows, last = {}, {}
    with open(folder + "/post/neighbours.txt") as f:
        lines = f.read().split("ITEM: TIMESTEP")[-1].splitlines()
    start = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS")) + 1
    for line in lines[start:]:
        if line.strip():
            i, n = line.split()
            # LIGGGHTS keeps the count as an int in the double's bits
            last[int(i)] = struct.unpack("<q", struct.pack("<d", float(n)))[0]
    return last


failed = False
for exclude, group, walls, frozenListed, warns in (("yes", "mobile", "exclude", False, False),
                                                   ("no", "mobile", "exclude", True, False),
                                                   ("yes", "all", "exclude", True, True),
                                                   ("yes", "mobile", "keep", True, False),
                                                   ("yes", "all", "keep", True, False)):
    folder = "%s/%s-%s-%s" % (scratch, exclude, group, walls)
    out = demcase.run_liggghts(exe, folder, "frozen_wall.in",
                               {"exclude": exclude, "meshGroup": group, "meshWalls": walls})
    n = neighbours(folder)
    warned = "lists every atom" in out
    print("exclude_pairs %s, mesh group %s, mesh_walls %s: frozen sphere listed by %d triangles, mobile by %d;"
          " warning: %s" % (exclude, group, walls, n[1], n[2], warned))
    if (n[1] > 0) != frozenListed or n[2] < 1 or warned != warns:
        print("  expected: frozen listed %s, mobile listed, warning %s" % (frozenListed, warns))
        failed = True
if failed:
    raise SystemExit("FAIL")
print("PASS")

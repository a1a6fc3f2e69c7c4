#!/bin/bash
# Case 2's smoke run with the static bed (BEDFLOW_BED=static: bedflow/staticbed,
# the beads outside LIGGGHTS' atoms) against the same run with the frozen-atom
# bed (the default, the finished case.packedBed.case2.smoke): the fines enter
# at the same places (bedflow/inject avoids static beads as it avoids atoms)
# and end at the same positions, within the fines VTK file's print resolution
# (6 significant digits: at most 1e-7 m for coordinates below 0.1 m); their
# counts per area and the mass balance are the same. A consistency check of
# two implementations of one contact law (the single-fine comparison to
# 1e-9 m is liggghts_plugins.case.static_bed_same_trajectory).
#   staticbed_smoke.sh <finished case-2 smoke folder> <scratch folder>
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
ref="$1"; dst="$2"
[ -f "$ref/postProcessing/fines.csv" ] || { echo "staticbed_smoke: no finished case-2 smoke run in $ref"; exit 1; }
BEDFLOW_BED=static BEDFLOW_REUSE_BED="$ref" bash "$here/packedbed.sh" case2 "$dst"
grep -q "^fix *bed fines bedflow/staticbed" "$dst/in.bed.static" \
    && grep -q "bedModel string static" "$dst/geometry.in" \
    || { echo "FAIL: the run did not select the static bed"; exit 1; }
/usr/bin/python3 - "$ref" "$dst" <<'PY'
import glob, math, os, re, sys
ref, dst = sys.argv[1:3]
def last_vtk(folder):
    files = [f for f in glob.glob(folder + "/VTK/fines_*.vtk") if "boundingBox" not in f]
    return max(files, key=lambda f: int(re.search(r"fines_(\d+)\.vtk", f).group(1)))
def fines(path):
    words = open(path).read().split()
    n = int(words[words.index("POINTS") + 1])
    k = words.index("POINTS") + 3
    pts = [tuple(float(w) for w in words[k + 3 * i:k + 3 * i + 3]) for i in range(n)]
    k = words.index("id") + 4
    ids = [int(w) for w in words[k:k + n]]
    return dict(zip(ids, pts))
a, b = last_vtk(ref), last_vtk(dst)
if os.path.basename(a) != os.path.basename(b):
    sys.exit("FAIL: last fines files differ: %s vs %s" % (a, b))
# the frozen bed's beads take the first atom ids: the fines follow them, in
# the same order as the static bed's fines from id 1
fa, fb = fines(a), fines(b)
ia, ib = sorted(fa), sorted(fb)
if len(ia) != len(ib) or any(x - ia[0] != y - ib[0] for x, y in zip(ia, ib)):
    sys.exit("FAIL: the fines present differ (ids %s vs %s)" % (ia, ib))
worst = max((math.dist(fa[x], fb[y]) for x, y in zip(ia, ib)), default=0.0)
print("static vs frozen bed: %d fines at %s, largest distance %.3g m (bound 1e-7 m)" % (len(fa), os.path.basename(a), worst))
bad = worst > 1e-7
for f in ("fines.csv", "holdUp.csv"):
    same = open(ref + "/postProcessing/" + f).read() == open(dst + "/postProcessing/" + f).read()
    print("%s: %s" % (f, "the same" if same else "DIFFERENT"))
    bad = bad or not same
if bad:
    sys.exit("FAIL")
print("PASS")
PY

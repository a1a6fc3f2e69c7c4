#!/bin/bash
# The packed-bed pour in layers (in.pour's path for the full column, which
# no quick or smoke case takes): a short model-B bed (case 2's smoke mesh,
# its extra bed lowered to z = 0.06, 3 cm of alumina) poured in two layers
# of 1.5 cm on 2 ranks (-var pourLayer 0.015 -var pourFree 0.006: layer 1
# frozen below 6 mm under its top, the beads below that band stored off the
# DEM and read back at the end), and in one layer on 1 rank as the
# reference. Checks:
#  - beads were stored off the DEM (extra-bed and alumina ones), and every one
#    of them is in bed.dump as it was stored (type, position, radius exact);
#  - no two beads overlap by more than 5 % of the smaller diameter (the
#    pour's springs are set for less; a layer that fell into a stored one
#    would overlap by far more);
#  - the alumina's porosity (z 0.069-0.081, across the seam at 0.075) is
#    within 0.02 of the one-layer pour's, and its bead count within 4 %:
#    the two pours differ by the freeze and the rank count, and a pour is
#    chaotic (one measured pair: 0.4104 against 0.4181, 3046 against 2998 beads;
#    the layered pour on 1 rank gave 0.4152 and 3045).
# About 100 s.
#   layeredpour.sh <scratch folder>
here="$(cd "$(dirname "$0")" && pwd)"
export BEDFLOW_DIR="$(cd "$here/../.." && pwd)"
. "$BEDFLOW_DIR/etc/bashrc"     # (OpenFOAM's setup does not take set -u)
set -euo pipefail
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work="$1"
tools="$BEDFLOW_DIR/tutorials/packedBed"
rm -rf "$work"; mkdir -p "$work"
d="$work/setup"
cp -r "$tools/case2" "$d"
(cd "$d" && for f in 0.orig constant system in.pour; do cp -rn "$tools/common/$f" .; done)
(cd "$d" && /usr/bin/python3 "$tools/packedbed.py" setup case2 smoke > log.setup)
(cd "$d" && blockMesh > log.blockMesh 2>&1) || { echo "layeredpour: blockMesh failed in $d"; exit 1; }
(cd "$d" && /usr/bin/python3 "$tools/packedbed.py" walls)
# a bed three times as deep as the smoke's, the extra bed lowered to make room
sed -i 's/^\(variable *zExtra equal\) .*/\1 0.06/; s/^\(variable *nExtra equal\) .*/\1 170/;
        s/^\(variable *nAlu equal\) .*/\1 3456/' "$d/bed.in"
grep -q "zExtra equal 0.06" "$d/bed.in" && grep -q "nAlu equal 3456" "$d/bed.in" \
    || { echo "layeredpour: could not edit $d/bed.in"; exit 1; }
for run in layered single; do
    cp -r "$d" "$work/$run"
done
(cd "$work/layered" && mpirun -np 2 liggghts-bedflow -in in.pour -log log.liggghts.pour -screen none \
    -var pourLayer 0.015 -var pourFree 0.006) || { echo "layeredpour: the layered pour failed"; tail -5 "$work/layered/log.liggghts.pour"; exit 1; }
(cd "$work/single" && liggghts-bedflow -in in.pour -log log.liggghts.pour -screen none) \
    || { echo "layeredpour: the one-layer pour failed"; tail -5 "$work/single/log.liggghts.pour"; exit 1; }
grep -h "^alumina layer\|stored off the DEM read back" "$work/layered/log.liggghts.pour" "$work/single/log.liggghts.pour"

/usr/bin/python3 - "$work" "$tools" <<'PY'
import math, pathlib, sys
work = pathlib.Path(sys.argv[1])
sys.path.insert(0, sys.argv[2])
from packedbed import R_COL, dem_variables, porosity, read_dump

fails = []
def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        fails.append(what)

layered = read_dump(work / "layered" / "bed.dump")
single = read_dump(work / "single" / "bed.dump")
stored = read_dump(work / "layered" / "bed.deep_1.dump")
types = {t for (t, *_ ) in stored}
check(len(stored) > 0 and {2, 3} <= types,
      f"{len(stored)} beads stored off the DEM after layer 1, of types {sorted(types)} (expected 2 and 3 among them)")
present = set(layered)
missing = [b for b in stored if b not in present]
check(not missing, f"every stored bead is in bed.dump as stored ({len(missing)} missing or moved)")

# largest overlap, relative to the smaller diameter, over all pairs (cells of 12 mm)
def worst_overlap(beads):
    h = 0.012
    cells = {}
    for k, (_, x, y, z, r) in enumerate(beads):
        cells.setdefault((math.floor(x / h), math.floor(y / h), math.floor(z / h)), []).append(k)
    worst = 0.0
    for (i, j, l), ks in cells.items():
        near = [m for a in (-1, 0, 1) for b in (-1, 0, 1) for c in (-1, 0, 1) for m in cells.get((i + a, j + b, l + c), [])]
        for k in ks:
            _, x, y, z, r = beads[k]
            for m in near:
                if m <= k:
                    continue
                _, x2, y2, z2, r2 = beads[m]
                gap = r + r2 - math.dist((x, y, z), (x2, y2, z2))
                if gap > 0:
                    worst = max(worst, gap / (2 * min(r, r2)))
    return worst
w = worst_overlap(layered)
check(w < 0.05, f"largest overlap in the layered bed {100 * w:.2f} % of the smaller diameter (limit 5 %)")

g = dem_variables(work / "layered")
z0, z1 = g["zExtra"] + 2 * g["dAlu"], g["zBed"] - 2 * g["dAlu"]
pl, _ = porosity(layered, z0, z1, R_COL, 10, 60000, g["dxMesh"])
ps, _ = porosity(single, z0, z1, R_COL, 10, 60000, g["dxMesh"])
check(abs(pl - ps) < 0.02, f"alumina porosity (z {z0:.3f}-{z1:.3f}) layered {pl:.4f}, one layer {ps:.4f} (within 0.02)")
nl = sum(1 for b in layered if b[0] == 3)
ns = sum(1 for b in single if b[0] == 3)
check(abs(nl - ns) < 0.04 * ns, f"alumina beads layered {nl}, one layer {ns} (within 4 %)")
if fails:
    sys.exit(f"layeredpour: {len(fails)} check(s) failed")
print("layeredpour: passed")
PY

#!/bin/bash
# The packed-bed cases' wall pressure probes (system/controlDict: wallTaps,
# at r = rWallProbe on the x axis, from packedbed.py setup) lie in a cell of
# the wall's layer, for each mode (smoke, quick, full) and mesh (the O-grid
# and the stair-stepped box), models A (case 1) and B (case 2): the mesh is
# made (blockMesh, and topoSet/subsetMesh for the stepped one) and the cell
# nearest to each probe must own a face of the walls patch. (An earlier O-grid
# put the full mode's probes one cell layer in: 4 radial cells of
# 6.9 mm, the probe at 7.5 mm from the wall.) The tap sampling
# (packedbed.py taps, topoSet) is checked on the same meshes: each tap lies
# between the two layer centres it interpolates, no layer between them, and
# each of their cellZones holds every cell centred at that layer's height
# (and more than none). A few seconds per mesh.
#   wallprobes.sh <scratch folder>
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
export BEDFLOW_DIR="$(cd "$here/../.." && pwd)"
work="$1"
common="$BEDFLOW_DIR/tutorials/packedBed/common"
rm -rf "$work"; mkdir -p "$work"
fail=0
for mesh in ogrid stepped; do
    for c in case1 case2; do
        for mode in smoke quick full; do
            d="$work/$c-$mode-$mesh"
            cp -r "$BEDFLOW_DIR/tutorials/packedBed/$c" "$d"
            (cd "$d" && for f in 0.orig constant system; do cp -rn "$common/$f" .; done && cp -r 0.orig 0)
            (cd "$d" && /usr/bin/python3 "$BEDFLOW_DIR/tutorials/packedBed/packedbed.py" setup "$c" "$mode" "$mesh" > /dev/null)
            (cd "$d" && blockMesh > log.blockMesh 2>&1) || { echo "wallprobes: blockMesh failed in $d"; exit 1; }
            if [ "$mesh" = stepped ]; then
                (cd "$d" && topoSet > log.topoSet 2>&1 && subsetMesh inside -patch walls -overwrite > log.subsetMesh 2>&1) \
                    || { echo "wallprobes: topoSet/subsetMesh failed in $d"; exit 1; }
            fi
            (cd "$d" && postProcess -func writeCellCentres -time 0 > log.cellCentres 2>&1) \
                || { echo "wallprobes: writeCellCentres failed in $d"; exit 1; }
            (cd "$d" && /usr/bin/python3 "$BEDFLOW_DIR/tutorials/packedBed/packedbed.py" taps > log.taps \
                && topoSet -dict system/topoSetDict.taps > log.topoSet.taps 2>&1) \
                || { echo "wallprobes: the tap sampling failed in $d"; cat "$d/log.taps"; exit 1; }
            /usr/bin/python3 - "$d" "$c $mode $mesh" "$BEDFLOW_DIR/tutorials/packedBed" <<'PY' || fail=1
import math, pathlib, re, sys
d, label = pathlib.Path(sys.argv[1]), sys.argv[2]
sys.path.insert(0, sys.argv[3])
from packedbed import mesh_levels, patch_faces, read_foam_list

C = [tuple(float(w) for w in l.strip("()").split()) for l in read_foam_list(d / "0" / "C")]
n = len(C)
owner = [int(l) for l in read_foam_list(d / "constant" / "polyMesh" / "owner")]
sF, nF = patch_faces(d / "constant" / "polyMesh", "walls")
wall = set(owner[sF:sF + nF])
par = dict(re.findall(r"^(\w+)\s+([^;]+);", (d / "system" / "runParameters").read_text(), re.M))
r = float(par["rWallProbe"])
taps = [float(par[f"tap{k}"]) for k in range(4)]
bad = 0
for z in taps:
    i = min(range(n), key=lambda k: (C[k][0] - r) ** 2 + C[k][1] ** 2 + (C[k][2] - z) ** 2)
    ok = i in wall
    bad += not ok
    if not ok:
        print(f"wallprobes: {label}: the probe at r {r:.5g}, z {z:.5g} lies in cell {i} (centre r "
              f"{math.hypot(C[i][0], C[i][1]):.5g}), not in the wall's layer")
print(f"wallprobes: {label}: rWallProbe {r:.5g} m, {len(taps) - bad} of {len(taps)} probes in a wall cell"
      f" {'ok' if not bad else 'FAIL'}")
env = dict(re.findall(r'^(\w+)="([^"]*)"', (d / "setup.env").read_text(), re.M))
heights = [float(z) for z in env["TAP_LAYERS"].split()]
levels = mesh_levels(d / "constant" / "polyMesh")
def layer(h):
    z0, z1 = max(l for l in levels if l < h), min(l for l in levels if l > h)
    return z0, z1, sum(1 for c in C if z0 < c[2] < z1)
sizes = dict(re.findall(r"cellZoneSet (\w+) now size (\d+)", (d / "log.topoSet.taps").read_text()))
for k, z in enumerate(taps):
    lo, hi = heights[2 * k], heights[2 * k + 1]
    (a0, a1, nlo), (b0, b1, nhi) = layer(lo), layer(hi)
    zlo, zhi = int(sizes.get(f"tap{k}lo", -1)), int(sizes.get(f"tap{k}hi", -1))
    ok = lo <= z <= hi and a1 == b0 and zlo == nlo == zhi == nhi > 0
    bad += not ok
    print(f"wallprobes: {label}: tap {z:.5g} between layers centred at {lo:.5g} and {hi:.5g} "
          f"({'adjacent' if a1 == b0 else 'NOT adjacent'}), zones of {zlo} and {zhi} cells (layers of {nlo} and {nhi})"
          f" {'ok' if ok else 'FAIL'}")
sys.exit(1 if bad else 0)
PY
        done
    done
done
[ "$fail" = 0 ] && echo "wallprobes: PASS" || { echo "wallprobes: FAIL"; exit 1; }

#!/bin/bash
# Case test of a packed-bed tutorial in smoke mode (a thin bed poured by
# LIGGGHTS, a few coupled CFD steps), in a scratch copy:
#   packedbed.sh <case: case1 ... case5> <scratch folder> [Allrun args, e.g. -np 2]
# Checks (each can fail; the run's own outputs are the data):
#   - the tutorial's own check: CSV headers, no empty or NaN rows, and the
#     fines' mass balance injected = inBed + escaped + present, exact in
#     whole particles on every row (LIGGGHTS' bedflow/massbalance counts)
#   - the same check run again here on the scratch copy's files
#   - the injected count follows the set count rate: floor(rate x t) at the
#     last row (bedflow/inject delivers whole particles, deterministically)
#   - the mesh's coupling settings and the fines' integrator (BEDFLOW_MESH,
#     BEDFLOW_ROTATION) reached the solver and LIGGGHTS
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
case="$1"; dst="$2"; shift 2
bash "$here/tutorial.sh" "tutorials/packedBed/$case" "$dst" --smoke "$@"
cd "$dst"
/usr/bin/python3 "$here/../../tutorials/packedBed/packedbed.py" check
for f in postProcessing/holdUp.png postProcessing/pressureDrop.png; do
    [ -s "$f" ] || { echo "FAIL: no plot $f"; exit 1; }
done
last=$(ls -d [0-9]* | sort -g | tail -1)
for f in holdUp holdUpMean voidFraction p U; do
    [ -f "$last/$f" ] || { echo "FAIL: no field $f in the last time folder $last"; exit 1; }
done
# the mesh's own settings reached the solver (constant/meshCoupling)
if [ "${BEDFLOW_MESH:-ogrid}" = ogrid ]; then
    grep -q "^fixedBed: .* void-fraction model spread, smoothingLength 0.008 m" log.demPimpleFoam \
        || { echo "FAIL: the O-grid run's fixed bed is not spread and smoothed (log.demPimpleFoam)"; exit 1; }
    [ ! -f log.topoSet ] || { echo "FAIL: the O-grid run ran topoSet (the stair-stepped mesh)"; exit 1; }
else
    grep -q "^fixedBed: .* void-fraction model divided, smoothingLength 0 m" log.demPimpleFoam \
        || { echo "FAIL: the stepped mesh's fixed bed is not divided and unsmoothed (log.demPimpleFoam)"; exit 1; }
    [ -f log.subsetMesh ] || { echo "FAIL: BEDFLOW_MESH=stepped did not cut the box (no log.subsetMesh)"; exit 1; }
fi
# the fines' integrator follows BEDFLOW_ROTATION (on: nve/sphere, off: nve)
want=nve/sphere; [ "${BEDFLOW_ROTATION:-on}" = off ] && want=nve
grep -Eq "^fix +integrate fines $want\s*$" log.liggghts \
    || { echo "FAIL: BEDFLOW_ROTATION=${BEDFLOW_ROTATION:-on} but the fines are not integrated by fix $want (log.liggghts)"; exit 1; }
/usr/bin/python3 - "$here/../../tutorials/packedBed" <<'PY'
import csv, math, pathlib, sys
sys.path.insert(0, sys.argv[1])
from packedbed import dem_variables
g = dem_variables(pathlib.Path("."))
rows = list(csv.DictReader(open("postProcessing/fines.csv")))
t, injected = float(rows[-1]["time"]), int(rows[-1]["injected"])
expected = math.floor(g["fineRate"] * min(t, g["injectStop"]) + 1e-9)
print(f"injected {injected} fines by t = {t:g} s; count rate {g['fineRate']:g}/s gives {expected}")
if injected != expected or injected == 0:
    sys.exit("FAIL: the injected count does not follow the set count rate")
PY
echo "packedbed.sh: PASS"

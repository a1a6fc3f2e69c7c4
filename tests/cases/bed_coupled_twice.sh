#!/bin/bash
# A packed bed whose coupled DEM group holds the frozen bed (couplingProperties
# without `group fines`: the default group is all) while the gas has the bed
# as fixedBed too is refused at start-up, naming the group, the frozen bed's
# group and the fix, before any step (the bed would be counted twice).
# Uses the finished case-2 smoke run (its mesh, bed and DEM inputs).
#   bed_coupled_twice.sh <finished case-2 smoke folder> <scratch folder>
here="$(cd "$(dirname "$0")" && pwd)"
export BEDFLOW_DIR="$(cd "$here/../.." && pwd)"
[ -n "${WM_PROJECT_DIR:-}" ] || . "$BEDFLOW_DIR/etc/bashrc"
set -uo pipefail
src="$1"; work="$2"
[ -f "$src/constant/bed.csv" ] || { echo "bed_coupled_twice: no finished case-2 smoke run in $src"; exit 1; }
rm -rf "$work"; mkdir -p "$work"
cp -r "$src/0.orig" "$src/constant" "$src/system" "$src"/in.* "$src"/geometry.in "$src"/bed.in "$src"/bed.data \
      "$src"/walls.stl "$work/"
cp -r "$src/0.orig" "$work/0"
cd "$work"
grep -q "^ *group *fines;" constant/couplingProperties || { echo "bed_coupled_twice: no 'group fines' to remove"; exit 1; }
sed -i '/^ *group *fines;/d' constant/couplingProperties
rm -f system/runResume
if demPimpleFoam > log 2>&1; then
    echo "FAIL: demPimpleFoam accepted a coupled group that holds the fixed bed"; exit 1
fi
if grep -q "the coupled DEM group 'all' holds [0-9]* particles of the frozen bed (fix bedflow/frozen, group 'bed'), and the gas has the bed as fixedBed too" log \
   && ! grep -q "^Time = " log; then
    echo "ok: refused before the first step: $(grep -o "holds [0-9]* particles of the frozen bed" log)"
else
    echo "FAIL: no refusal before the first step:"; grep -i "error\|frozen\|counted" log | head -5; tail -5 log; exit 1
fi

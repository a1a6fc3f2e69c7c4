#!/bin/bash
# A coupled run stopped at a write time and resumed with startFrom latestTime
# reproduces the uninterrupted run: the settling smoke case run 0 -> 0.05 s
# in one go, and 0 -> 0.025 s then 0.025 -> 0.05 s. The particle's final
# position and velocity and the gas velocity field at 0.05 s must agree
# within 1e-8 (relative; ASCII fields with 12 digits, DEM restart binary).
#   restart.sh <scratch folder>
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
export BEDFLOW_DIR="$(cd "$here/../.." && pwd)"
[ -n "${WM_PROJECT_DIR:-}" ] || . "$BEDFLOW_DIR/etc/bashrc"
work="$1"; rm -rf "$work"; mkdir -p "$work"
cp -r "$BEDFLOW_DIR/tutorials/validation/settling" "$work/tut"
cd "$work/tut"
./settling.py make whole 0.388e-3 0.3 SchillerNaumann 0.05 divided 2
sed -i 's/^writeInterval .*/writeInterval   0.025;/' runs/whole/system/controlDict
cp -r runs/whole runs/split
(cd runs/whole && blockMesh > log.blockMesh 2>&1 && demPimpleFoam > log.demPimpleFoam 2>&1)
(
    cd runs/split && blockMesh > log.blockMesh 2>&1
    sed -i 's/^endTime .*/endTime         0.025;/' system/controlDict
    demPimpleFoam > log.first 2>&1
    sed -i 's/^endTime .*/endTime         0.05;/' system/controlDict
    demPimpleFoam > log.second 2>&1
    grep -q "resuming the DEM from .*restart/liggghts.0.025" log.second
)
/usr/bin/python3 - "$work/tut/runs" <<'PY'
import pathlib, re, sys
runs = pathlib.Path(sys.argv[1])
def last_row(run):
    rows = [l.split() for l in (runs / run / "particle.dat").read_text().splitlines() if l and l[0].isdigit()]
    return [float(v) for v in rows[-1]]
def field(run):
    text = (runs / run / "0.05" / "U").read_text()
    return [float(v) for v in re.findall(r"\(([^()\s]+) ([^()\s]+) ([^()\s]+)\)", text.split("boundaryField")[0]) for v in v]
a, b = last_row("whole"), last_row("split")
ua, ub = field("whole"), field("split")
dp = max(abs(x - y) / max(abs(x), 1e-30) for x, y in zip(a[1:], b[1:]))
du = max(abs(x - y) for x, y in zip(ua, ub)) / max(abs(x) for x in ua)
print(f"restart: particle t={a[0]:g}/{b[0]:g}, largest relative difference {dp:.2e}; gas U {du:.2e} (tolerance 1e-8)")
sys.exit(0 if abs(a[0] - b[0]) < 1e-9 and dp <= 1e-8 and du <= 1e-8 else 1)
PY

#!/bin/bash
# A packed-bed run stopped at a written time and resumed (./Allrun --resume)
# reproduces the uninterrupted run: case 2 in smoke mode run 0 -> 0.004 s in
# one go, and 0 -> 0.002 s, then resumed 0.002 -> 0.004 s (the second run
# continues the fines' injection, the mass balance and the hold-up files
# from LIGGGHTS' restart file). Checks, each can fail:
#   - the resumed run read the restart file and started at 0.002; a resume
#     in another mode is refused with a message that names both; a new run
#     (no --resume) over the stopped one is refused and deletes nothing; a
#     resume with an edited input is refused naming it, and with --force
#     goes on and is recorded in postProcessing/provenance.txt
#   - fines.csv: the rows of both runs at the same times are equal (whole
#     particles: injected, in the bed, escaped, present), and the resumed
#     file has no row twice
#   - every row before the resume point of every output table (fines.csv,
#     holdUp.csv, pressureDrop.csv, and the DEM's holdup.raw.csv and
#     massbalance.raw.csv) is the uninterrupted run's, byte for byte, and
#     the blockage detector's clean-bed window is the same
#   - holdUp.csv and the gas velocity field at 0.004 s agree within 1e-8
#     (U relative to its largest value; fields in ASCII with 12 digits, the
#     DEM restart binary). Measured 1.3e-12 on the O-grid (1 and 2 ranks)
#     and 1.2e-12 on the stepped mesh (1 rank). Until the coupling put each new
#     force into the DEM's next half-kick (DemSession::setCouplingForces),
#     the first DEM step after a write time integrated the previous
#     interval's force in the uninterrupted run and the new one in the
#     resumed run (whose set-up recomputes the forces): 1.4e-6 on the
#     O-grid, 3.3e-8 stepped, and this test had to allow 1e-5
#   [BEDFLOW_MESH=stepped] packedbed_restart.sh <scratch folder> [Allrun args, e.g. -np 2]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
export BEDFLOW_DIR="$(cd "$here/../.." && pwd)"
[ -n "${WM_PROJECT_DIR:-}" ] || . "$BEDFLOW_DIR/etc/bashrc"
work="$1"; shift
rm -rf "$work"; mkdir -p "$work"
BEDFLOW_END_TIME=0.004 bash "$here/tutorial.sh" tutorials/packedBed/case2 "$work/whole" --smoke "$@" > "$work/log.whole"
cp -r "$BEDFLOW_DIR/tutorials/packedBed/case2" "$work/split"
cp "$work/whole"/bed.smoke.dump "$work/whole"/bed.smoke.stamp "$work/split/"   # the same pour
(
    cd "$work/split"
    BEDFLOW_END_TIME=0.002 ./Allrun --smoke "$@" > log.first
    # a run that stopped before its end (the end moved past its last written
    # time, as when it was interrupted) is not deleted by a new run
    sed -i 's/^endTime .*/endTime         0.004;/' system/runParameters
    if ./Allrun --smoke "$@" > log.refused 2>&1; then
        echo "FAIL: a new run deleted the stopped, resumable run"; exit 1
    fi
    grep -q "holds a run that stopped at t = 0.002 before its end 0.004 and can be resumed" log.refused \
        || { echo "FAIL: unclear refusal:"; cat log.refused; exit 1; }
    [ -d 0.002 ] && [ -f restart/liggghts.0.002 ] || { echo "FAIL: the refused run deleted files"; exit 1; }
    # a resume with an input edited since the set-up is refused, naming it
    cp in.coupled in.coupled.orig && echo "# edited" >> in.coupled
    if BEDFLOW_END_TIME=0.004 ./Allrun --smoke --resume "$@" > log.edited 2>&1; then
        echo "FAIL: a resume with an edited in.coupled was not refused"; exit 1
    fi
    grep -q "inputs changed since the run was set up: in.coupled" log.edited \
        || { echo "FAIL: unclear refusal:"; cat log.edited; exit 1; }
    mv in.coupled.orig in.coupled
    BEDFLOW_END_TIME=0.004 ./Allrun --smoke --resume "$@" > log.second
    grep -q "Reusing the poured bed" log.first
    grep -q "^Resuming from t = 0.002" log.second
    grep -q "resuming the DEM from .*restart/liggghts.0.002" log.demPimpleFoam.resume
    # a resume in another mode than the run's is refused, naming both
    if ./Allrun --resume "$@" > log.wrongMode 2>&1; then
        echo "FAIL: --resume in quick mode of a smoke run was not refused"; exit 1
    fi
    grep -q "is in smoke mode, not quick" log.wrongMode || { echo "FAIL: unclear refusal:"; cat log.wrongMode; exit 1; }
    # ... and with --force it goes on and is recorded beside the outputs (in
    # a copy: the comparison below needs the unforced run)
    cp -r . ../forced && cd ../forced
    echo "# edited" >> in.coupled
    BEDFLOW_END_TIME=0.006 ./Allrun --smoke --resume --force "$@" > log.forced 2>&1 \
        || { echo "FAIL: --resume --force was refused"; tail -5 log.forced; exit 1; }
    grep -q "resumed from t = 0.004 with --force; changed inputs:" postProcessing/provenance.txt \
        && grep -q "^  in.coupled: was [0-9a-f]\{64\}, now [0-9a-f]\{64\}$" postProcessing/provenance.txt \
        || { echo "FAIL: the forced resume is not recorded:"; cat postProcessing/provenance.txt; exit 1; }
)
tolU=1e-8
/usr/bin/python3 - "$work" "$tolU" <<'PY'
import csv, pathlib, re, sys
work = pathlib.Path(sys.argv[1])
tolU = float(sys.argv[2])
def rows(run, name):
    return {float(r["time"]): r for r in csv.DictReader(open(work / run / "postProcessing" / name))}
def field(run, name):
    text = (work / run / "0.004" / name).read_text().split("boundaryField")[0]
    return [float(v) for v in re.findall(r"[-+]?\d[\d.]*(?:e[-+]?\d+)?", text.split("(", 1)[1])]
failed = []
fa, fb = rows("whole", "fines.csv"), rows("split", "fines.csv")
times = [float(r["time"]) for r in csv.DictReader(open(work / "split" / "postProcessing" / "fines.csv"))]
if len(times) != len(set(times)):
    failed.append("the resumed fines.csv has a time twice")
common = sorted(set(fa) & set(fb))
if not common or max(common) < 0.004 - 1e-9 or min(common) > 0.002:
    failed.append(f"fines.csv: the runs share no rows across the restart ({len(common)} common times)")
diff = [t for t in common if any(fa[t][k] != fb[t][k] for k in ("injected", "inBed", "escaped", "present"))]
if diff:
    failed.append(f"fines.csv differs at {len(diff)} of {len(common)} times, first t = {diff[0]:g}: "
                  f"{dict(fa[diff[0]])} / {dict(fb[diff[0]])}")
# the rows before the resume point: the uninterrupted run's, byte for byte
for name in ("fines.csv", "holdUp.csv", "pressureDrop.csv", "holdup.raw.csv", "massbalance.raw.csv"):
    la = (work / "whole" / "postProcessing" / name).read_text().splitlines()
    lb = (work / "split" / "postProcessing" / name).read_text().splitlines()
    before = [l for l in la[1:] if float(l.split(",")[0]) < 0.002 - 1e-12]
    kept = lb[1:1 + len(before)]
    if not before:
        failed.append(f"{name}: the uninterrupted run has no row before 0.002 s")
    elif la[0] != lb[0] or kept != before:
        bad = next((i for i, (x, y) in enumerate(zip(before, kept)) if x != y), min(len(before), len(kept)))
        failed.append(f"{name}: the resumed run keeps {sum(1 for x, y in zip(before, kept) if x == y)} of the "
                      f"{len(before)} rows before 0.002 s; first difference at row {bad + 1}: "
                      f"'{before[bad] if bad < len(before) else '-'}' / '{kept[bad] if bad < len(kept) else '-'}'")
def window(log):
    m = re.search(r"clean bed \(t ([^)]*)\)", (work / log).read_text())
    return m.group(1) if m else None
wa, wb = window("log.whole"), window("split/log.second")
if wa is None or wa != wb:
    failed.append(f"the blockage detector's clean-bed window moved: {wa} (uninterrupted) / {wb} (resumed)")
ha, hb = rows("whole", "holdUp.csv"), rows("split", "holdUp.csv")
scale = max(max(abs(float(v)) for k, v in r.items() if k != "time") for r in ha.values()) or 1.0
dh = max(abs(float(ha[t][k]) - float(hb[t][k])) for t in set(ha) & set(hb) for k in ha[t] if k != "time") / scale
ua, ub = field("whole", "U"), field("split", "U")
du = max(abs(x - y) for x, y in zip(ua, ub)) / max(abs(x) for x in ua)
if len(ua) != len(ub) or not ua:
    failed.append("the U fields at 0.004 s differ in size")
print(f"packedbed_restart: {len(common)} common rows of fines.csv "
      f"(last: {dict(fb[max(common)]) if common else '-'}); holdUp.csv largest difference {dh:.2e}, "
      f"U at 0.004 s {du:.2e} (relative to the largest; tolerances 1e-8 and {tolU:g})")
if dh > 1e-8: failed.append(f"holdUp.csv differs by {dh:.2e}")
if du > tolU: failed.append(f"U at 0.004 s differs by {du:.2e}")
for f in failed: print("FAIL:", f)
sys.exit(1 if failed else 0)
PY
echo "packedbed_restart.sh: PASS"

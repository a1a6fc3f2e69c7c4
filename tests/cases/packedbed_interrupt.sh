#!/bin/bash
# A packed-bed run stopped by SIGINT and resumed loses nothing: case 2 in
# smoke mode to 0.021 s (written every 0.003 s) in one go, and three copies
# each interrupted with SIGINT (to the whole Allrun process group) 0.05 s
# after time 0.006, 0.009 or 0.012 is written whole (its DEM restart file,
# written last, is in place: the samples of that time follow within the
# next step); in the second the
# newest time's DEM restart file is then removed, as if the run had stopped
# while writing it (the resume must start from the time before). Each is
# resumed with ./Allrun --resume to 0.021 s (three write intervals after
# the last stop: with one, a fast run could end before the signal came).
# For each resumed run,
# every output table (fines.csv, holdUp.csv, pressureDrop.csv,
# holdup.raw.csv, massbalance.raw.csv):
#   - has the uninterrupted run's header and its rows before the resume
#     point byte for byte,
#   - has the same times after it (within 1e-9 relative: the DEM's clock
#     restarts from the resume time, so its sums round differently), each
#     number within 1e-8 of the uninterrupted run's (relative to the
#     column's largest magnitude; the restart test measures 0 for the
#     hold-up and 1.5e-12 for U),
# and the gas velocity at 0.021 s agrees within 1e-8. The resume point is
# the last time written whole (the one with its DEM restart file).
#   packedbed_interrupt.sh <scratch folder>
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
export BEDFLOW_DIR="$(cd "$here/../.." && pwd)"
[ -n "${WM_PROJECT_DIR:-}" ] || . "$BEDFLOW_DIR/etc/bashrc"
work="$1"; shift
rm -rf "$work"; mkdir -p "$work"
end=0.021
BEDFLOW_END_TIME=$end bash "$here/tutorial.sh" tutorials/packedBed/case2 "$work/whole" --smoke > "$work/log.whole"
for at in 0.006 0.009 0.012; do
    d="$work/stop$at"
    cp -r "$BEDFLOW_DIR/tutorials/packedBed/case2" "$d"
    cp "$work/whole"/bed.smoke.dump "$work/whole"/bed.smoke.stamp "$d/"   # the same pour
    (
        cd "$d"
        set -m   # the run in its own process group, which the signal goes to
        BEDFLOW_END_TIME=$end ./Allrun --smoke > log.first 2>&1 &
        pid=$!
        set +m
        for _ in $(seq 1 1200); do
            [ -f "restart/liggghts.$at" ] && break
            kill -0 "$pid" 2>/dev/null || break
            sleep 0.05
        done
        [ -f "restart/liggghts.$at" ] || { echo "FAIL: time $at was never written"; tail -5 log.first; exit 1; }
        # a few steps on, past the sampling of that time (a signal in the
        # instant between a written time and its samples is not covered:
        # OpenFOAM samples a time at the start of the next step)
        sleep 0.05
        kill -INT -- "-$pid" 2>/dev/null || true
        wait "$pid" && { echo "FAIL: the run interrupted at $at exited 0"; exit 1; }
        [ -d "$end" ] && { echo "FAIL: the run interrupted at $at reached its end: the signal came too late"; exit 1; }
        if [ "$at" = 0.009 ]; then
            # as if stopped while writing its newest time: that time's DEM
            # restart file missing, so the resume must start from the one before
            newest=$(ls -d [0-9]* | grep -E '^[0-9.]+$' | sort -g | tail -1)
            rm -f "restart/liggghts.$newest"
        fi
        BEDFLOW_END_TIME=$end ./Allrun --smoke --resume > log.second 2>&1 \
            || { echo "FAIL: the resume after $at failed"; tail -20 log.second; exit 1; }
        sed -n 's/^Resuming from t = \([^ ]*\) .*/\1/p' log.second > resumedFrom
        echo "stopped after $at appeared; resumed from $(cat resumedFrom)$(grep -o ' (the run stopped while writing it)' log.second || true)"
    )
done
/usr/bin/python3 - "$work" "$end" <<'PY'
import pathlib, re, sys
work, end = pathlib.Path(sys.argv[1]), sys.argv[2]
tol = 1e-8
failed = []
def table(run, name):
    return (work / run / "postProcessing" / name).read_text().splitlines()
def field(run):
    text = (work / run / end / "U").read_text().split("boundaryField")[0]
    return [float(v) for v in re.findall(r"[-+]?\d[\d.]*(?:e[-+]?\d+)?", text.split("(", 1)[1])]
ua = field("whole")
for d in sorted(p.name for p in work.glob("stop*")):
    t0 = float((work / d / "resumedFrom").read_text())
    for name in ("fines.csv", "holdUp.csv", "pressureDrop.csv", "holdup.raw.csv", "massbalance.raw.csv"):
        a, b = table("whole", name), table(d, name)
        if a[0] != b[0]:
            failed.append(f"{d} {name}: header differs"); continue
        ra = [l for l in a[1:]]; rb = [l for l in b[1:]]
        before_a = [l for l in ra if float(l.split(",")[0]) < t0 - 1e-12]
        before_b = [l for l in rb if float(l.split(",")[0]) < t0 - 1e-12]
        if before_a != before_b:
            n = sum(1 for x, y in zip(before_a, before_b) if x == y)
            failed.append(f"{d} {name}: {n} of the {len(before_a)} rows before {t0:g} s kept byte for byte "
                          f"(resumed file has {len(before_b)})")
        after_a = [[float(v) for v in l.split(",")] for l in ra if float(l.split(",")[0]) >= t0 - 1e-12]
        after_b = [[float(v) for v in l.split(",")] for l in rb if float(l.split(",")[0]) >= t0 - 1e-12]
        if len(after_a) != len(after_b) or any(abs(x[0] - y[0]) > 1e-9 * max(x[0], 1e-3)
                                               for x, y in zip(after_a, after_b)):
            failed.append(f"{d} {name}: the times after {t0:g} s differ ({len(after_a)} / {len(after_b)} rows)")
            continue
        worst = 0.0
        for c in range(1, len(after_a[0]) if after_a else 1):
            scale = max(abs(r[c]) for r in after_a) or 1.0
            worst = max(worst, max(abs(x[c] - y[c]) for x, y in zip(after_a, after_b)) / scale)
        if worst > tol:
            failed.append(f"{d} {name}: rows after {t0:g} s differ by {worst:.2e} (tolerance {tol:g})")
    ub = field(d)
    du = max(abs(x - y) for x, y in zip(ua, ub)) / max(abs(x) for x in ua)
    print(f"packedbed_interrupt: {d}: resumed from {t0:g} s; U at {end} s differs by {du:.2e}")
    if len(ua) != len(ub) or du > tol:
        failed.append(f"{d}: U at {end} s differs by {du:.2e}")
for f in failed:
    print("FAIL:", f)
sys.exit(1 if failed else 0)
PY
echo "packedbed_interrupt.sh: PASS"

#!/bin/bash
# The gas on its own step (adjustTimeStep yes with particles liggghts), on the
# settling tutorial (one fine in still air, DEM step 1e-5 s): every CFD step
# is a whole number of DEM steps; the planned number rises by at most one
# per CFD step and falls at once after a step whose Courant number passed
# maxCo (0.003 here, so that it does); the steps land exactly on the write
# times (writeInterval 0.0105, not a multiple of the step) and on the end
# time; a run resumed from t = 0.0105 takes the same steps and ends with the
# same gas velocity (relative 1e-8: a consistency check, as the fixed-step
# restart tests); the same run on 2 ranks (the Courant number reduced over
# both) takes the same steps and follows the same trajectory (relative
# 1e-8, as the fixed-step rank tests). Then a writeInterval that is no whole
# number of DEM steps is refused.
#   gas_step.sh <scratch folder>
here="$(cd "$(dirname "$0")" && pwd)"
export BEDFLOW_DIR="$(cd "$here/../.." && pwd)"
[ -n "${WM_PROJECT_DIR:-}" ] || . "$BEDFLOW_DIR/etc/bashrc"
set -uo pipefail
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work="$1"; rm -rf "$work"; mkdir -p "$work"
cp -r "$BEDFLOW_DIR/tutorials/validation/settling" "$work/settling"
cd "$work/settling"
./settling.py make base 0.388e-3 0.3 SchillerNaumann 0.01 divided 2 > /dev/null || exit 1
./settling.py make np2 0.388e-3 0.3 SchillerNaumann 0.01 divided 2 2 > /dev/null || exit 1
cd runs
for run in base np2; do
    (
        cd $run
        blockMesh > log.blockMesh 2>&1 || exit 1
        sed -i 's/^adjustTimeStep .*/adjustTimeStep  yes;\nmaxCo           0.003;\nmaxDeltaT       0.001;/;
                s/^endTime .*/endTime         0.05;/; s/^writeInterval .*/writeInterval   0.0105;/' system/controlDict
        if [ $run = np2 ]; then
            decomposePar > log.decomposePar 2>&1 || exit 1
            mpirun -np 2 --oversubscribe demPimpleFoam -parallel > log 2>&1 \
                || { echo "FAIL: demPimpleFoam with adjustTimeStep yes on 2 ranks"; tail -20 log; exit 1; }
        else
            demPimpleFoam > log 2>&1 || { echo "FAIL: demPimpleFoam with adjustTimeStep yes"; tail -20 log; exit 1; }
        fi
    ) || exit 1
done
rm -rf resumed && cp -r base resumed && (cd resumed && rm -rf 0.021 0.0315 0.042 0.05 && demPimpleFoam > log 2>&1) \
    || { echo "FAIL: the resumed run"; tail -20 resumed/log; exit 1; }
/usr/bin/python3 - <<'PY'
import os, re, sys
dt_dem, max_co = 1e-5, 0.003
def steps(log):
    out = []
    for line in open(log):
        m = re.match(r"deltaT = (\S+) \((\d+) DEM steps; planned (\d+), Courant number (\S+) at t = (\S+)\)", line)
        if m:
            out.append((float(m.group(1)), int(m.group(2)), int(m.group(3)), float(m.group(4)), float(m.group(5))))
    return out
s = steps("base/log")
bad = []
if len(s) < 20:
    bad.append("only %d steps logged" % len(s))
whole = all(abs(dt - n * dt_dem) <= 1e-9 * dt for dt, n, _, _, _ in s)
rises = all(b[2] - a[2] <= 1 for a, b in zip(s, s[1:]))
# the Courant number printed with a step is that of the step before it
falls = [k for k in range(1, len(s) - 1) if s[k][3] > max_co]
fell = all(s[k][2] < s[k - 1][2] for k in falls)
print("%d CFD steps, %d to %d DEM steps each; whole numbers of DEM steps: %s; planned rises by <= 1: %s; "
      "after each of the %d steps above maxCo the plan fell: %s" % (len(s), min(x[1] for x in s), max(x[1] for x in s),
                                                                   whole, rises, len(falls), fell))
if not (whole and rises and fell and falls):
    bad.append("step rules broken (or maxCo never reached)")
times = sorted(float(d) for d in os.listdir("base") if re.match(r"^[0-9.e+-]+$", d) and float(d) > 0)
expected = [0.0105, 0.021, 0.0315, 0.042]
print("written times", times)
if times != expected:
    bad.append("written times %s, expected %s" % (times, expected))
end = s[-1][4] + s[-1][0]
print("last step ends at t = %.12g (endTime 0.05)" % end)
if abs(end - 0.05) > 1e-12:
    bad.append("the run did not end on endTime")
r = steps("resumed/log")
tail = [x[1] for x in s[len(s) - len(r):]]
same = tail == [x[1] for x in r]
print("resumed from 0.0105: %d steps, the same DEM steps per CFD step as the uninterrupted run: %s" % (len(r), same))
if not same:
    bad.append("the resumed run took other steps")
def U(p):
    t = open(p).read(); i = t.index("internalField"); body = t[i:t.index(")\n;", i)]
    return [float(v) for m in re.findall(r"\(([-\d.e+]+) ([-\d.e+]+) ([-\d.e+]+)\)", body) for v in m]
a, b = U("base/0.042/U"), U("resumed/0.042/U")
rel = max(abs(x - y) for x, y in zip(a, b)) / max(abs(x) for x in a)
print("gas velocity at t = 0.042, resumed vs uninterrupted: relative %.3g (bound 1e-8)" % rel)
if len(a) != len(b) or rel > 1e-8:
    bad.append("resumed gas velocity differs")
p = steps("np2/log")
same2 = [x[1] for x in p] == [x[1] for x in s]
print("on 2 ranks: %d steps, the same DEM steps per CFD step as on one: %s" % (len(p), same2))
if not same2:
    bad.append("2 ranks took other steps")
if bad:
    print("FAIL: " + "; ".join(bad)); sys.exit(1)
PY
[ $? -eq 0 ] || exit 1
/usr/bin/python3 "$here/check_coupling.py" trajectories base np2 1e-8 || { echo "FAIL: 2 ranks left the 1-rank trajectory"; exit 1; }
# a writeInterval that the steps cannot land on
rm -rf refused && cp -r base refused && cd refused && rm -rf 0.0* restart
sed -i 's/^writeInterval .*/writeInterval   0.010005;/' system/controlDict
if demPimpleFoam > log 2>&1; then echo "FAIL: a writeInterval of 1000.5 DEM steps was accepted"; exit 1; fi
grep -q "the writeInterval 0.010005 s must be a whole number of DEM steps of 1e-05 s" log \
    || { echo "FAIL: no message for the writeInterval:"; grep -A3 "FATAL" log; exit 1; }
echo "ok: a writeInterval of 1000.5 DEM steps is refused"
echo PASS

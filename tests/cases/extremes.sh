#!/bin/bash
# Numerical extremes of the supported range on the coupled hindered-settling case
# (tutorials/validation/hinderedSettling, Di Felice in the gradP form, as the
# tutorial judges it; 0.2 mm glass beads in water, solid fraction 0.10):
#   outside the supported range, the run is refused with a clear message and
#   writes nothing (no time folder, no NaN):
#     - K so soft that the impact overlap passes the advisor's limit (K 0.1 N/m)
#     - DEM step at 2x the advisor's limit (dt = 2 x t_c/20)
#     - alpha_f below the floor (alphaMin 0.95 above the suspension's 0.90)
#   inside it, the run stays bounded and within the tutorial's 10 % of
#   Richardson-Zaki:
#     - e = 0.05 and e = 1 (the ends of the supported restitution range)
#     - DEM step at 0.95x the advisor's limit
#     - CFD step at 0.95x the beads' response time rho_p v_t/((rho_p-rho_f) g)
# Covered elsewhere, not repeated here: e = 0 and e > 1 (liggghts_plugins
# bad_input_voigt_zero_restitution / _restitution_above_one), a CFD step
# beyond the response time for a moving fine and a fixed bed below alphaMin
# (coupling_errors.sh responseTime, belowFloor).
#   extremes.sh <scratch folder>
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
export BEDFLOW_DIR="$(cd "$here/../.." && pwd)"
[ -n "${WM_PROJECT_DIR:-}" ] || . "$BEDFLOW_DIR/etc/bashrc"
work="$1"; rm -rf "$work"; mkdir -p "$work"
tut="$BEDFLOW_DIR/tutorials/validation/hinderedSettling"
base="$work/base"
mkdir -p "$base"
cp -r "$tut/0" "$tut/constant" "$tut/system" "$tut/in.liggghts" "$base/"
sed -i "s/@DRAG_LAW@/DiFelice/; s/@MOMENTUM_FORM@/gradP/" "$base/constant/couplingProperties"
sed -i "s/@PROCESSORS@/1 1 1/" "$base/in.liggghts"
(cd "$base" && blockMesh > log.blockMesh 2>&1) || { echo "FAIL: blockMesh"; exit 1; }

fails=0
edit() {   # edit <case> <file> <sed expression>...
    local c="$1" f="$2"; shift 2
    for e in "$@"; do sed -i "$e" "$c/$f"; grep -q . "$c/$f"; done
}
new() { rm -rf "$work/$1"; cp -r "$base" "$work/$1"; echo "$work/$1"; }
refused() {   # refused <name> <expected text>: the case folder is already edited
    local c="$work/$1"
    if (cd "$c" && demPimpleFoam > log 2>&1); then
        echo "FAIL $1: demPimpleFoam accepted it"; fails=$((fails+1)); return
    fi
    if ls -d "$c"/[1-9]* "$c"/0.[0-9]* > /dev/null 2>&1; then
        echo "FAIL $1: refused, but a time folder was written"; fails=$((fails+1)); return
    fi
    if grep -q -- "$2" "$c/log"; then echo "ok   $1: refused"
    else echo "FAIL $1: no '$2' in the output:"; tail -n 15 "$c/log"; fails=$((fails+1)); fi
}
accurate() {   # accurate <name>: runs, no NaN, Richardson-Zaki within 10 %
    local c="$work/$1"
    if ! (cd "$c" && demPimpleFoam > log 2>&1); then
        echo "FAIL $1: the run stopped:"; tail -n 15 "$c/log"; fails=$((fails+1)); return
    fi
    local last; last=$(ls -d "$c"/[0-9]* | sort -g | tail -1)
    if grep -qiwE "nan|inf" "$c/settling.dat" "$last/U" "$last/p"; then
        echo "FAIL $1: NaN written"; fails=$((fails+1)); return
    fi
    if out=$(cd "$work" && /usr/bin/python3 "$tut/checkRichardsonZaki" "$c" DiFelice gradP); then
        echo "ok   $1: $out"
    else
        echo "FAIL $1: $out"; fails=$((fails+1))
    fi
}

# contact 1-1 (two beads): t_c = 2.328e-4 s at K 1 N/m, e 0.5; the advisor
# wants >= 20 steps, i.e. dt <= 1.164e-5 s
c=$(new softSpring)
edit "$c" in.liggghts 's/^\(fix *kn all property\/global kn peratomtypepair 1\) .*/\1 0.1/' \
                      's/^timestep .*/timestep 2e-5/'
edit "$c" system/controlDict 's/^deltaT .*/deltaT 1e-4;/'
refused softSpring "% allowed (max_overlap)"

c=$(new demStep2xLimit)
edit "$c" in.liggghts 's/^timestep .*/timestep 2.328e-5/'
edit "$c" system/controlDict 's/^deltaT .*/deltaT 9.312e-5;/'
refused demStep2xLimit "at least 20 steps per contact are needed"

c=$(new belowFloor)
edit "$c" constant/couplingProperties 's/^alphaMin .*/alphaMin 0.95;/'
refused belowFloor "alpha_f = 0\.8[0-9]* is below alphaMin 0.95"

c=$(new e0.05)
edit "$c" in.liggghts 's/^\(fix *cor all property\/global coefficientRestitution peratomtypepair 1\) .*/\1 0.05/'
accurate e0.05

c=$(new e1)
edit "$c" in.liggghts 's/^\(fix *cor all property\/global coefficientRestitution peratomtypepair 1\) .*/\1 1/'
accurate e1

c=$(new demStep0.95Limit)
edit "$c" in.liggghts 's/^timestep .*/timestep 1.1e-5/'
edit "$c" system/controlDict 's/^deltaT .*/deltaT 1.1e-4;/'
accurate demStep0.95Limit

# response time at the single bead's terminal speed v_t = 0.02292 m/s:
# 2500 x 0.02292 / (1500 x 9.81) = 3.89e-3 s; 0.95 of it is 369 DEM steps
c=$(new cfdStep0.95ResponseTime)
edit "$c" system/controlDict 's/^deltaT .*/deltaT 3.69e-3;/'
accurate cfdStep0.95ResponseTime

# ... and at 2x it (778 DEM steps) with the beads released at rest: refused
# at the first coupling step (the drag laws' zero-slip limit gives the
# response time of particles at rest)
c=$(new cfdStep2xResponseTimeAtRest)
edit "$c" system/controlDict 's/^deltaT .*/deltaT 7.78e-3;/'
refused cfdStep2xResponseTimeAtRest "Advisor (responseTime): the CFD step 0.00778 s is"

[ $fails -eq 0 ]

#!/bin/bash
# demPimpleFoam rejects bad constant/couplingProperties with a message that
# names the file, the key, the value and what is allowed, and exits non-zero.
#   coupling_errors.sh <scratch folder>
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
export BEDFLOW_DIR="$(cd "$here/../.." && pwd)"
[ -n "${WM_PROJECT_DIR:-}" ] || . "$BEDFLOW_DIR/etc/bashrc"
work="$1"; rm -rf "$work"; mkdir -p "$work"
base="$work/base"
cp -r "$BEDFLOW_DIR/tutorials/validation/fixedBedErgun" "$base"
(cd "$base" && ./makeLatticeBed && blockMesh > log.blockMesh 2>&1) || exit 1

fails=0
check() {   # check <name> <sed expression> <expected text> [file to edit]
    local c="$work/$1" file="${4:-constant/couplingProperties}"
    cp -r "$base" "$c"
    sed -i "$2" "$c/$file"
    if (cd "$c" && demPimpleFoam > log 2>&1); then
        echo "FAIL $1: demPimpleFoam accepted it"; fails=$((fails+1)); return
    fi
    if grep -q -- "$3" "$c/log"; then echo "ok   $1"
    else echo "FAIL $1: no '$3' in the output:"; tail -n 15 "$c/log"; fails=$((fails+1)); fi
}
check unknownKey      's/^alphaMin .*/&\nalphaMax 0.9;/' "Unknown key 'alphaMax' in .*couplingProperties. Allowed keys are: particles, rhoGas, dragLaw, voidFraction, alphaMin, fixedBed"
check typoDragLaw     's/^dragLaw .*/dragLaw Gidaspov;/' "Unknown drag law type Gidaspov. Valid types are: Beetstra, DiFelice, Ergun, Gidaspow, GidaspowBlended, KochHill, SchillerNaumann, WenYu"
check badVoidFraction 's/^voidFraction .*/voidFraction center;/' "Unknown voidFraction type center. Valid types are: centre, divided"
check badParticles    's/^particles .*/particles moving;/' "Unknown particles type moving .*Valid types are: none, fixedBed, liggghts"
check alphaMinRange   's/^alphaMin .*/alphaMin 1.5;/' "alphaMin 1.5 .* must lie in (0, 1)"
check negativeRho     's/^rhoGas .*/rhoGas -1;/' "rhoGas -1 .* must be > 0"
check missingBedFile  's|constant/bed.csv|constant/nobed.csv|' "Cannot open the fixed-bed file .*nobed.csv"
check belowFloor      's/^alphaMin .*/alphaMin 0.5;/' "alpha_f = 0.4764.* below alphaMin 0.5 .* in cell"
check badBedDensity   's|file .*|&\n        density -5;|' "density -5 .* must be > 0"
check unknownBedKey   's|file .*|&\n        scale 2;|' "Unknown key 'scale' in .*fixedBed"
check badBedVoidFraction 's|file .*|&\n        voidFraction exact;|' "Unknown voidFraction type exact. Valid types are: centre, divided, spread (fixedBed/voidFraction in"
# beads of 20 kg/m3 under gravity: the gas force is many times their weight
c="$work/bedLiftRefused"; cp -r "$base" "$c"
sed -i 's/^value .*/value (0 0 -9.81);/' "$c/constant/g"
sed -i 's|file .*|&\n        density 20;|; s/^dragLaw .*/&\nadvisor { bedLift refuse; }/' "$c/constant/couplingProperties"
if (cd "$c" && demPimpleFoam > log 2>&1); then echo "FAIL bedLiftRefused: demPimpleFoam accepted it"; fails=$((fails+1))
elif grep -q "Advisor (bedLift): the gas force on the fixed bed is .* times its weight" "$c/log"; then echo "ok   bedLiftRefused"
else echo "FAIL bedLiftRefused:"; tail -n 15 "$c/log"; fails=$((fails+1)); fi
check missingKey      '/^dragLaw/d' "Entry 'dragLaw' not found in dictionary .*couplingProperties"
check badMomentumForm 's/^dragLaw .*/&\nmomentumForm alphaGradp;/' "Unknown momentumForm alphaGradp .*Valid forms are: alphaGradP .*gradP"
check badPressureGradient 's/^dragLaw .*/&\npressureGradient cellCentered;/' "Unknown pressureGradient cellCentered .*Valid types are: faceFlux .*cellCentred"
check badGasMomentum  's/^dragLaw .*/&\ngasMomentum conservativ;/' "Unknown gasMomentum conservativ .*Valid forms are: convective .*conservative"
check badAdvisorAction 's/^dragLaw .*/&\nadvisor { bedLift stop; }/' "Unknown advisor action 'stop' for bedLift .*Valid actions are: refuse, warn, off"
check unknownAdvisorKey 's/^dragLaw .*/&\nadvisor { lift warn; }/' "Unknown key 'lift' in .*advisor. Allowed keys are: responseTime, cellSize, courant, bedLift"
# Coupled (LIGGGHTS) settings, on a short settling run
tut="$work/settling"
cp -r "$BEDFLOW_DIR/tutorials/validation/settling" "$tut"
(cd "$tut" && ./settling.py make base 0.388e-3 0.3 SchillerNaumann 0.01 divided 2 \
    && cd runs/base && blockMesh > log.blockMesh 2>&1) || exit 1
base="$tut/runs/base"
check dtNotMultiple   's/^deltaT .*/deltaT 2.5e-5;/' "The CFD time step 2.5e-05 s .* is not a multiple of the DEM time step 1e-05 s" system/controlDict
check responseTime    's/^deltaT .*/deltaT 0.3;/' "Advisor (responseTime): the CFD step 0.3 s is .* times the fastest particle response time" system/controlDict
check missingScript   's/in.liggghts/in.missing/' "cannot read the DEM input script .*in.missing"
check negativeSmoothing 's/^smoothingLength .*/smoothingLength -1;/' "smoothingLength -1 .* must be >= 0"
check missingGroup    's/inputScript "in.liggghts";/&\n    group fines;/' "defines no group 'fines' to couple"
check badMomentum     's/^momentumCoupling .*/momentumCoupling implicit;/' "Unknown momentumCoupling type implicit .*Valid types are: semiImplicit, explicit"
check demScriptError  's/^timestep .*/&\nfix bogus all no_such_fix_style/' "LIGGGHTS stopped the run:" in.liggghts
check unknownDemKey   's/inputScript "in.liggghts";/&\n    screen on;/' "Unknown key 'screen' in .*liggghts"
check demScriptRuns   's/^fix             integrate all nve\/sphere/&\nrun 1000/' "the DEM input script .*in.liggghts runs the DEM itself (a 'run' command): its clock stands at 0.01 s before the coupling starts" in.liggghts
check demNoTimestep   '/^timestep /d' "the DEM input script .*in.liggghts sets no 'timestep': LIGGGHTS would run its default of 1e-08 s" in.liggghts
# a smoothing length that puts every kernel point of the one particle
# outside the mesh: the coupling would be off, so the run stops
check kernelOutside   's/^smoothingLength .*/smoothingLength 10;/' "every one of the 1 coupled particles has its whole smoothing kernel .*smoothingLength 10 m.* outside the mesh"
# bad physics the drag law cannot evaluate (a negative viscosity): a message
# that names the law, the particle and its inputs, not an uncaught exception
check negativeViscosity 's/^nu .*/nu              -1.5e-5;/' "the drag law SchillerNaumann (dragLaw in couplingProperties) cannot be evaluated at time 0 for DEM particle 1 .*Reynolds number must be > 0" constant/transportProperties

# Particles outside the mesh are counted and reported at every step, and the
# run goes on (they feel no gas): a second particle above the column's top
c="$work/outsideMesh"
cp -r "$base" "$c"
top=$(awk '$1=="region" && $2=="domain" {print $9}' "$c/in.liggghts")
sed -i "s/^region          domain block \(.*\) $top units box/region          domain block \1 $(python3 -c "print($top+0.01)") units box/" "$c/in.liggghts"
x0=$(awk '$1=="create_atoms" {print $4}' "$c/in.liggghts")
sed -i "s/^create_atoms .*/&\ncreate_atoms    1 single $x0 $x0 $(python3 -c "print($top+0.005)") units box/" "$c/in.liggghts"
sed -i "s/^set             atom 1 diameter/set             group all diameter/" "$c/in.liggghts"
if (cd "$c" && demPimpleFoam > log 2>&1) && grep -q "demCoupling: 1 particles at time .* lie outside the mesh" "$c/log"; then
    echo "ok   outsideMesh"
else
    echo "FAIL outsideMesh: no report of the particle outside the mesh:"; grep -i "outside\|error" "$c/log" | head -5; tail -5 "$c/log"; fails=$((fails+1))
fi

[ $fails -eq 0 ]

#!/bin/bash
# A diverging gas solution stops demPimpleFoam with a message that names the
# last written time, and that time stays on disk. The run: a duct with a
# negative viscosity (nu -1e-2: anti-diffusion, diverges at any step), gas
# only, writing every 20 steps; once with adjustTimeStep (maxCo 0.5: the
# step shrinks after the growing velocity until it is a millionth of the
# first) and once with a fixed step (the Courant number explodes).
#   divergence.sh <scratch folder>
here="$(cd "$(dirname "$0")" && pwd)"
export BEDFLOW_DIR="$(cd "$here/../.." && pwd)"
[ -n "${WM_PROJECT_DIR:-}" ] || . "$BEDFLOW_DIR/etc/bashrc"
set -uo pipefail
work="$1"; rm -rf "$work"; mkdir -p "$work"
hdr() { echo "FoamFile { version 2.0; format ascii; class $1; object $2; }"; }
fails=0
for variant in "adjustTimeStep yes; maxCo 0.5;" "adjustTimeStep no;"; do
    d="$work/$(echo "$variant" | cut -d' ' -f2 | tr -d ';')"
    mkdir -p "$d/0" "$d/constant" "$d/system"
    (
    cd "$d"
    { hdr dictionary blockMeshDict; cat <<'EOT'
vertices ((0 0 0) (0.1 0 0) (0.1 0.1 0) (0 0.1 0) (0 0 0.3) (0.1 0 0.3) (0.1 0.1 0.3) (0 0.1 0.3));
blocks (hex (0 1 2 3 4 5 6 7) (6 6 18) simpleGrading (1 1 1));
boundary (inlet { type patch; faces ((0 3 2 1)); } outlet { type patch; faces ((4 5 6 7)); }
          walls { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)); });
EOT
    } > system/blockMeshDict
    { hdr uniformDimensionedVectorField g; echo "dimensions [0 1 -2 0 0 0 0]; value (0 0 0);"; } > constant/g
    { hdr volScalarField p; echo "dimensions [0 2 -2 0 0 0 0]; internalField uniform 0;"
      echo "boundaryField { inlet { type zeroGradient; } outlet { type fixedValue; value uniform 0; } walls { type zeroGradient; } }"; } > 0/p
    { hdr volVectorField U; echo "dimensions [0 1 -1 0 0 0 0]; internalField uniform (0 0 5.5);"
      echo "boundaryField { inlet { type fixedValue; value uniform (0 0 5.5); } outlet { type zeroGradient; } walls { type noSlip; } }"; } > 0/U
    { hdr dictionary couplingProperties; echo "particles none; rhoGas 1.2;"; } > constant/couplingProperties
    { hdr dictionary transportProperties; echo "transportModel Newtonian; nu -1e-2;"; } > constant/transportProperties
    { hdr dictionary controlDict; cat <<EOT
application demPimpleFoam; startFrom startTime; startTime 0; stopAt endTime; endTime 0.5; deltaT 1e-3;
writeControl timeStep; writeInterval 20; writeFormat ascii; writePrecision 12; timeFormat general; timePrecision 10;
runTimeModifiable false; $variant
EOT
    } > system/controlDict
    { hdr dictionary fvSchemes; cat <<'EOT'
ddtSchemes { default Euler; } gradSchemes { default Gauss linear; }
divSchemes { default none; div(alphaPhi,U) Gauss linear; div((alphafNu*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; } interpolationSchemes { default linear; } snGradSchemes { default corrected; }
EOT
    } > system/fvSchemes
    { hdr dictionary fvSolution; cat <<'EOT'
solvers { p { solver GAMG; smoother GaussSeidel; tolerance 1e-8; relTol 0; } pFinal { $p; }
  "(U|UFinal)" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-10; relTol 0; } }
PIMPLE { nOuterCorrectors 1; nCorrectors 2; nNonOrthogonalCorrectors 0; }
EOT
    } > system/fvSolution
    blockMesh > log.blockMesh 2>&1
    timeout 600 demPimpleFoam > log 2>&1
    echo $? > rc
    )
    rc=$(cat "$d/rc")
    last=$(sed -n 's/.*The last good state is the last written time, \([^;]*\);.*/\1/p' "$d/log" | head -1)
    if [ "$rc" = 0 ] || [ "$rc" = 124 ]; then
        echo "FAIL $variant: demPimpleFoam did not stop with an error (exit $rc)"; fails=$((fails+1))
    elif ! grep -q "the gas solution is diverging at time" "$d/log" || [ -z "$last" ]; then
        echo "FAIL $variant: no divergence message naming the last written time:"; tail -12 "$d/log"; fails=$((fails+1))
    elif [ "$last" != 0 ] && [ ! -f "$d/$last/U" ]; then
        echo "FAIL $variant: the named last good time $last is not on disk"; fails=$((fails+1))
    else
        echo "ok   $variant: stopped at $(sed -n 's/.*diverging at time \([^:]*\):.*/\1/p' "$d/log" | head -1), last good time $last kept"
    fi
done
[ $fails -eq 0 ]

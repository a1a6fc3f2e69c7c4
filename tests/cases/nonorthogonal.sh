#!/bin/bash
# demPimpleFoam on a non-orthogonal mesh: a duct whose outlet face is
# shifted by 0.03 m (cells 6 degrees off orthogonal), gas only, 5.5 m/s in.
# With pressureGradient cellCentred it must run as OpenFOAM's pimpleFoam does
# and agree with it: probes within 2e-3 relative to the largest value after
# 100 steps (measured 8.3e-4 for U, 3.8e-4 for p; the solvers differ in the
# continuity-error term -Sp(ddt(alpha_f) + div(alpha_f phi)) U, which
# pimpleFoam lacks). The default faceFlux form diverges here within 5
# steps (docs/coupling.md).
#   nonorthogonal.sh <scratch folder>
here="$(cd "$(dirname "$0")" && pwd)"
export BEDFLOW_DIR="$(cd "$here/../.." && pwd)"
[ -n "${WM_PROJECT_DIR:-}" ] || . "$BEDFLOW_DIR/etc/bashrc"
set -euo pipefail
work="$1"; rm -rf "$work"; mkdir -p "$work/case/0" "$work/case/constant" "$work/case/system"
cd "$work/case"
hdr() { echo "FoamFile { version 2.0; format ascii; class $1; object $2; }"; }
{ hdr dictionary couplingProperties; echo "particles none; rhoGas 1.2; pressureGradient cellCentred;"; } > constant/couplingProperties
{ hdr dictionary transportProperties; echo "transportModel Newtonian; nu 1e-4;"; } > constant/transportProperties
{ hdr dictionary turbulenceProperties; echo "simulationType laminar;"; } > constant/turbulenceProperties.pimpleFoam
{ hdr uniformDimensionedVectorField g; echo "dimensions [0 1 -2 0 0 0 0]; value (0 0 0);"; } > constant/g
{ hdr dictionary blockMeshDict; cat <<'EOT'
vertices ((0 0 0) (0.1 0 0) (0.1 0.1 0) (0 0.1 0) (0.03 0 0.3) (0.13 0 0.3) (0.13 0.1 0.3) (0.03 0.1 0.3));
blocks (hex (0 1 2 3 4 5 6 7) (6 6 18) simpleGrading (1 1 1));
boundary (inlet { type patch; faces ((0 3 2 1)); } outlet { type patch; faces ((4 5 6 7)); }
          walls { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)); });
EOT
} > system/blockMeshDict
{ hdr volVectorField U; echo "dimensions [0 1 -1 0 0 0 0]; internalField uniform (0 0 5.5);"
  echo "boundaryField { inlet { type fixedValue; value uniform (0 0 5.5); } outlet { type zeroGradient; } walls { type noSlip; } }"; } > 0/U
{ hdr volScalarField p; echo "dimensions [0 2 -2 0 0 0 0]; internalField uniform 0;"
  echo "boundaryField { inlet { type zeroGradient; } outlet { type fixedValue; value uniform 0; } walls { type zeroGradient; } }"; } > 0/p
{ hdr dictionary controlDict; cat <<'EOT'
application demPimpleFoam; startFrom startTime; startTime 0; stopAt endTime; endTime 0.02; deltaT 2e-4;
writeControl timeStep; writeInterval 1000; writeFormat ascii; writePrecision 12; timeFormat general;
runTimeModifiable false; adjustTimeStep no;
functions { probes { type probes; libs ("libsampling.so"); writeControl timeStep; writeInterval 1;
  fields (p U); probeLocations ((0.06 0.05 0.1) (0.08 0.03 0.2) (0.1 0.07 0.28)); } }
EOT
} > system/controlDict
{ hdr dictionary fvSchemes; cat <<'EOT'
ddtSchemes { default Euler; } gradSchemes { default Gauss linear; }
divSchemes { default none; div(alphaPhi,U) Gauss linear; div((alphafNu*dev2(T(grad(U))))) Gauss linear;
  div(phi,U) Gauss linear; div((nuEff*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; } interpolationSchemes { default linear; } snGradSchemes { default corrected; }
EOT
} > system/fvSchemes
{ hdr dictionary fvSolution; cat <<'EOT'
solvers { p { solver GAMG; smoother GaussSeidel; tolerance 1e-10; relTol 0; } pFinal { $p; }
  "(U|UFinal)" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-12; relTol 0; } }
PIMPLE { nOuterCorrectors 1; nCorrectors 2; nNonOrthogonalCorrectors 1; }
EOT
} > system/fvSolution
blockMesh > log.blockMesh 2>&1
checkMesh > log.checkMesh 2>&1
grep -q "Mesh non-orthogonality Max: [1-9]" log.checkMesh || { echo "nonorthogonal: the mesh is not non-orthogonal"; exit 1; }
cp -r . "$work/pimple"
( cd "$work/pimple" && mv constant/turbulenceProperties.pimpleFoam constant/turbulenceProperties \
  && sed -i 's/^application demPimpleFoam;/application pimpleFoam;/' system/controlDict \
  && pimpleFoam > log.pimpleFoam 2>&1 ) || { echo "nonorthogonal: pimpleFoam failed"; tail "$work/pimple/log.pimpleFoam"; exit 1; }
demPimpleFoam > log.demPimpleFoam 2>&1 || { echo "nonorthogonal: demPimpleFoam failed (diverged?)"; tail -20 log.demPimpleFoam; exit 1; }
/usr/bin/python3 "$here/compare_probes.py" "$work/case" "$work/pimple" U 2e-3
/usr/bin/python3 "$here/compare_probes.py" "$work/case" "$work/pimple" p 2e-3

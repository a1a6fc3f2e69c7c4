#!/bin/bash
# demPimpleFoam's pressure-gradient forms on a non-orthogonal mesh: a duct
# whose outlet face is shifted by 0.03 m over its 0.3 m length (side cells
# 5.7 degrees off orthogonal), gas only, 5.5 m/s in, nu 1e-4, run to 0.15 s
# (2.75 flow-through times, the developing flow steady) at Courant 0.5, on
# two meshes (6 x 6 x 18 and 12 x 12 x 36 cells, the time step halved with
# the cell).
# faceFlux (the default):
#  1. Against Debian's DPMFoam with an empty cloud on the same case: the
#     same corrector (velocity from the reconstruct of the face fluxes), so
#     every probe of U and p must agree to 1e-8 of the largest value (the
#     solvers' tolerances: p 1e-10, U 1e-12, absolute).
#  2. Against OpenFOAM's pimpleFoam (cell-centred Gauss gradient): a
#     different discretisation of the same equations, so the probes' largest
#     difference must at least halve when the cells are halved (both are at
#     least first order; the probes sit on the duct's core, two coarse cells
#     or more from every wall, where pimpleFoam's zeroGradient wall gradient
#     is not first-order accurate on sheared cells).
# cellCentred: pimpleFoam's gradient; it differs from pimpleFoam by the
# continuity-error term -Sp(ddt(alpha_f) + div(alpha_f phi)) U only, which
# vanishes as the mesh converges: the same halving bar.
#   nonorthogonal.sh <scratch folder> faceFlux|cellCentred
here="$(cd "$(dirname "$0")" && pwd)"
export BEDFLOW_DIR="$(cd "$here/../.." && pwd)"
[ -n "${WM_PROJECT_DIR:-}" ] || . "$BEDFLOW_DIR/etc/bashrc"
set -euo pipefail
work="$1"; form="${2:-}"
case "$form" in faceFlux|cellCentred) ;; *) echo "nonorthogonal: form must be faceFlux or cellCentred, got '$form'"; exit 2 ;; esac
rm -rf "$work"; mkdir -p "$work"

hdr() { echo "FoamFile { version 2.0; format ascii; class $1; object $2; }"; }

# make_case <folder> <solver> <cells across> <deltaT>
make_case()
{
    local d="$1" app="$2" n="$3" dt="$4" Un=U
    [ "$app" = DPMFoam ] && Un=U.air
    mkdir -p "$d/0" "$d/constant" "$d/system"
    ( cd "$d"
    { hdr dictionary blockMeshDict; cat <<EOT
vertices ((0 0 0) (0.1 0 0) (0.1 0.1 0) (0 0.1 0) (0.03 0 0.3) (0.13 0 0.3) (0.13 0.1 0.3) (0.03 0.1 0.3));
blocks (hex (0 1 2 3 4 5 6 7) ($n $n $((3 * n))) simpleGrading (1 1 1));
boundary (inlet { type patch; faces ((0 3 2 1)); } outlet { type patch; faces ((4 5 6 7)); }
          walls { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)); });
EOT
    } > system/blockMeshDict
    { hdr uniformDimensionedVectorField g; echo "dimensions [0 1 -2 0 0 0 0]; value (0 0 0);"; } > constant/g
    { hdr volScalarField p; echo "dimensions [0 2 -2 0 0 0 0]; internalField uniform 0;"
      echo "boundaryField { inlet { type zeroGradient; } outlet { type fixedValue; value uniform 0; } walls { type zeroGradient; } }"; } > 0/p
    { hdr volVectorField $Un; echo "dimensions [0 1 -1 0 0 0 0]; internalField uniform (0 0 5.5);"
      echo "boundaryField { inlet { type fixedValue; value uniform (0 0 5.5); } outlet { type zeroGradient; } walls { type noSlip; } }"; } > 0/$Un
    case "$app" in
        demPimpleFoam)
            { hdr dictionary couplingProperties; echo "particles none; rhoGas 1.2; pressureGradient $form;"; } > constant/couplingProperties
            { hdr dictionary transportProperties; echo "transportModel Newtonian; nu 1e-4;"; } > constant/transportProperties ;;
        pimpleFoam)
            { hdr dictionary transportProperties; echo "transportModel Newtonian; nu 1e-4;"; } > constant/transportProperties
            { hdr dictionary turbulenceProperties; echo "simulationType laminar;"; } > constant/turbulenceProperties ;;
        DPMFoam)
            { hdr dictionary transportProperties; echo "continuousPhase air; rho.air 1.2; transportModel Newtonian; nu 1e-4;"; } > constant/transportProperties
            { hdr dictionary turbulenceProperties.air; echo "simulationType laminar;"; } > constant/turbulenceProperties.air
            { hdr dictionary kinematicCloudProperties; cat <<'EOT'
solution { active true; coupled true; transient yes; cellValueSourceCorrection off;
  interpolationSchemes { rho.air cell; U.air cellPoint; mu.air cell; } integrationSchemes { U Euler; }
  sourceTerms { schemes { U semiImplicit 1; } } }
constantProperties { parcelTypeId 1; rhoMin 1e-15; minParcelMass 1e-15; rho0 2500; youngsModulus 1e8;
  poissonsRatio 0.35; constantVolume false; alphaMax 0.99; }
subModels { particleForces { sphereDrag; } injectionModels { } dispersionModel none;
  patchInteractionModel standardWallInteraction; standardWallInteractionCoeffs { type rebound; e 0.97; mu 0.09; }
  heatTransferModel none; surfaceFilmModel none; collisionModel none; stochasticCollisionModel none; radiation off; }
cloudFunctions {}
EOT
            } > constant/kinematicCloudProperties ;;
    esac
    { hdr dictionary controlDict; cat <<EOT
application $app; startFrom startTime; startTime 0; stopAt endTime; endTime 0.15; deltaT $dt;
writeControl timeStep; writeInterval 100000; writeFormat ascii; writePrecision 12; timeFormat general;
runTimeModifiable false; adjustTimeStep no;
functions { probes { type probes; libs ("libsampling.so"); writeControl timeStep; writeInterval 1; fields (p $Un);
  probeLocations ((0.06 0.05 0.1) (0.065 0.05 0.15) (0.07 0.05 0.2) (0.06 0.04 0.1) (0.07 0.06 0.2)); } }
EOT
    } > system/controlDict
    { hdr dictionary fvSchemes; cat <<'EOT'
ddtSchemes { default Euler; } gradSchemes { default Gauss linear; }
divSchemes { default none; div(alphaPhi,U) Gauss linear; div((alphafNu*dev2(T(grad(U))))) Gauss linear;
  div(phi,U) Gauss linear; div((nuEff*dev2(T(grad(U))))) Gauss linear;
  div(alphaPhi.air,U.air) Gauss linear; div(((alpha.air*nuEff.air)*dev2(T(grad(U.air))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; } interpolationSchemes { default linear; } snGradSchemes { default corrected; }
EOT
    } > system/fvSchemes
    { hdr dictionary fvSolution; cat <<'EOT'
solvers { p { solver GAMG; smoother GaussSeidel; tolerance 1e-10; relTol 0; } pFinal { $p; }
  "(U|UFinal|U.air|U.airFinal)" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-12; relTol 0; } }
PIMPLE { nOuterCorrectors 1; nCorrectors 2; nNonOrthogonalCorrectors 1; momentumPredictor yes; }
EOT
    } > system/fvSolution
    blockMesh > log.blockMesh 2>&1
    "$app" > "log.$app" 2>&1 || { echo "nonorthogonal: $app failed on $n cells across (diverged?)"; tail -20 "log.$app"; exit 1; }
    [ "$app" = DPMFoam ] && ln -s U.air postProcessing/probes/0/U
    true )
}

# largest probe difference between two runs, relative to the largest value
diff_of() { { /usr/bin/python3 "$here/compare_probes.py" "$1" "$2" "$3" 1e9 || true; } | sed "s/.*difference \([^ ]*\) .*/\1/"; }

for n in 6 12; do
    dt=$(awk -v n=$n 'BEGIN { printf "%g", 1.5e-3 * 6 / n }')
    apps="demPimpleFoam pimpleFoam"; [ "$form" = faceFlux ] && apps="$apps DPMFoam"
    for app in $apps; do make_case "$work/n$n/$app" $app $n "$dt"; done
    ( cd "$work/n$n/demPimpleFoam" && checkMesh > log.checkMesh 2>&1 )
    grep -q "Mesh non-orthogonality Max: [1-9]" "$work/n$n/demPimpleFoam/log.checkMesh" \
        || { echo "nonorthogonal: the mesh is not non-orthogonal"; exit 1; }
    [ "$form" = faceFlux ] || continue
    for f in U p; do
        echo -n "$n cells across, against DPMFoam (empty cloud): "
        /usr/bin/python3 "$here/compare_probes.py" "$work/n$n/demPimpleFoam" "$work/n$n/DPMFoam" $f 1e-8
    done
done
status=0
for f in U p; do
    d6=$(diff_of "$work/n6/demPimpleFoam" "$work/n6/pimpleFoam" $f)
    d12=$(diff_of "$work/n12/demPimpleFoam" "$work/n12/pimpleFoam" $f)
    if awk -v a="$d6" -v b="$d12" 'BEGIN { exit !(b <= a / 2) }'; then verdict=ok; else verdict=FAIL; status=1; fi
    echo "$form, $f against pimpleFoam: $d6 on 6 cells across, $d12 on 12 (ratio $(awk -v a="$d6" -v b="$d12" 'BEGIN { printf "%.2f", a / b }'), must be >= 2): $verdict"
done
exit $status

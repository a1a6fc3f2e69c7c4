#!/bin/bash
# demPimpleFoam's laminar gas two ways: without constant/turbulenceProperties
# (the solver's own viscous term) and with "simulationType laminar" (OpenFOAM's
# Stokes model, alpha_f weighted): the same terms, so the probes must agree to
# round-off (1e-12). On the fixed lattice bed (alpha_f 0.48 inside, 1 outside,
# jumping at its ends), so that a wrong or missing alpha_f weighting shows.
#   turbulence_laminar.sh <scratch folder>
here="$(cd "$(dirname "$0")" && pwd)"
export BEDFLOW_DIR="$(cd "$here/../.." && pwd)"
[ -n "${WM_PROJECT_DIR:-}" ] || . "$BEDFLOW_DIR/etc/bashrc"
set -euo pipefail
work="$1"; rm -rf "$work"; mkdir -p "$work"
for v in own stokes; do
    cp -r "$BEDFLOW_DIR/tutorials/validation/fixedBedErgun" "$work/$v"
    "$work/$v/Allclean" > /dev/null
done
cat > "$work/stokes/constant/turbulenceProperties" <<'EOT'
FoamFile { version 2.0; format ascii; class dictionary; object turbulenceProperties; }
simulationType  laminar;
laminar { laminarModel Stokes; }
EOT
sed -i 's/^    default         none;/    default         none;\n    div(((voidFraction*nuEff)*dev2(T(grad(U))))) Gauss linear;/' \
    "$work/stokes/system/fvSchemes"
for v in own stokes; do
    (cd "$work/$v" && ./makeLatticeBed > log.makeLatticeBed 2>&1 && blockMesh > log.blockMesh 2>&1 \
        && demPimpleFoam > log.demPimpleFoam 2>&1) \
        || { echo "turbulence_laminar: $v run failed:"; tail -20 "$work/$v/log.demPimpleFoam"; exit 1; }
done
grep -q "Selecting laminar stress model Stokes" "$work/stokes/log.demPimpleFoam" \
    || { echo "turbulence_laminar: the Stokes model was not selected"; exit 1; }
grep -q "No constant/turbulenceProperties: laminar gas" "$work/own/log.demPimpleFoam" \
    || { echo "turbulence_laminar: the run without turbulenceProperties did not report laminar"; exit 1; }
/usr/bin/python3 "$here/compare_probes.py" "$work/own" "$work/stokes" p 1e-12

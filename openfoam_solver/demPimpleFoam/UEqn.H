// Gas momentum, volume averaged; momentumForm alphaGradP (default, the
// study's form, Zhou et al. 2010 model A):
//   ddt(alpha_f U) + div(alpha_f phi U) - div(alpha_f nu grad U)
//     = -alpha_f grad p + alpha_f g - Kd (U - U_p)
// momentumForm gradP (model B): -grad p + g - Kd (U - U_p), Kd then being
// the model-A coefficient over alpha_f (demCoupling, fixedBed); the g
// instead of alpha_f g is the reaction of the particles' buoyancy.
// alphapf is alpha_f on faces (alphaGradP) or 1 (gradP).
// Drag is semi-implicit by default: -Kd U through fvm::Sp, KdUp = sum c_p U_p
// explicit (zero for a fixed bed). With momentumCoupling explicit the moving
// particles' drag is all explicit, -KdDem U0 + KdUp with U0 the gas velocity
// at the start of the step, which the particles' forces then use as well.
// The explicit forces enter as face fluxes (phiForces) so that pressure and
// forces balance face by face.
// This face-flux form (pressureGradient faceFlux, the default) is DPMFoam's
// and runs on non-orthogonal meshes (it needs noRestrict.H there).
// pressureGradient cellCentred corrects U with the cell gradient
// alpha_f grad p instead, as pimpleFoam does; it loses the face-by-face
// balance of pressure and forces (docs/coupling.md).

if (bed)
{
    bed->updateDragCoefficient(alphaf, U, laminarTransport.nu()(), KdBed);
}
const bool explicitDrag = coupling.momentumCoupling == "explicit";
Kd = KdBed + (explicitDrag ? 0 : 1)*KdDem;
const volVectorField KdUpExplicit
(
    "KdUpExplicit",
    KdUp - (explicitDrag ? 1 : 0)*KdDem*U.oldTime()
);

// the viscous (and Reynolds) stress -div(alpha_f nu_eff dev2(grad U + grad U^T))
tmp<fvVectorMatrix> tStress;
if (turbulence)
{
    tStress = turbulence->divDevRhoReff(U);
}
else
{
    const volScalarField alphafNu("alphafNu", alphaf*laminarTransport.nu());
    tStress = -fvm::laplacian(alphafNu, U) - fvc::div(alphafNu*dev2(T(fvc::grad(U))));
}

// gasMomentum convective (default, DPMFoam's) subtracts the continuity
// error that alpha_f's change leaves in the step (the flux is the last
// step's); within one PISO pass that moves momentum when particles change
// cells. conservative keeps the flux form, so that what the particles lose
// the gas gains. Converged outer iterations make the two the same.
tmp<fvVectorMatrix> tUEqn
(
    fvm::ddt(alphaf, U) + fvm::div(alphaPhi, U)
  + tStress
  + fvm::Sp(Kd, U)
 ==
    fvOptions(U)
);
fvVectorMatrix& UEqn = tUEqn.ref();
if (coupling.convectiveGasMomentum())
{
    UEqn -= fvm::Sp(fvc::ddt(alphaf) + fvc::div(alphaPhi), U);
}

UEqn.relax();

fvOptions.constrain(UEqn);

volScalarField rAU(1.0/UEqn.A());
surfaceScalarField rAUf("rAUf", fvc::interpolate(rAU));

// The forces as face fluxes weighted like the pressure flux (rAUf times
// the face force): then the corrector's rAU reconstruct gives the gas each
// force's full momentum. DPMFoam's flux(rAU F) weights each cell's force
// with its own rAU, which is larger in cells that hold particles (smaller
// alpha_f), and creates momentum there.
surfaceScalarField phiForces
(
    "phiForces",
    rAUf*fvc::flux(KdUpExplicit) + alphapf*rAUf*(g & mesh.Sf())
);

// pressureGradient cellCentred: the cell gradient, alpha_f grad p
// (alphaGradP) or grad p (gradP), as pimpleFoam's -grad p; the forces stay
// face fluxes
auto cellGradP = [&]() -> tmp<volVectorField>
{
    return coupling.gradPForm() ? fvc::grad(p) : alphaf*fvc::grad(p);
};

if (pimple.momentumPredictor())
{
    if (coupling.cellPressureGradient())
    {
        solve(UEqn == fvc::reconstruct(phiForces/rAUf) - cellGradP());
    }
    else
    {
        solve
        (
            UEqn
         ==
            fvc::reconstruct(phiForces/rAUf - alphapf*fvc::snGrad(p)*mesh.magSf())
        );
    }

    fvOptions.correct(U);
}

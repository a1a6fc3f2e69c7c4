// Pressure corrector for the volume-averaged continuity equation
//   ddt(alpha_f) + div(alpha_f phi) = 0
// with phi = phiHbyA - alphapf rAU snGrad(p) |Sf| (alphapf: alpha_f on faces
// in the alphaGradP form, 1 in the gradP form).

volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));
surfaceScalarField phiHbyA
(
    "phiHbyA",
    fvc::flux(HbyA) + alphaff*rAUf*fvc::ddtCorr(U, phi)
);

if (p.needReference())
{
    adjustPhi(phiHbyA, U, p);
}

phiHbyA += phiForces;

if (pimple.nCorrPISO() <= 1)
{
    tUEqn.clear();
}

// Pressure diffusivity alphapf rAU on faces
const surfaceScalarField Dp("Dp", alphapf*rAUf);

constrainPressure(p, U, phiHbyA, Dp);

while (pimple.correctNonOrthogonal())
{
    fvScalarMatrix pEqn
    (
        fvm::laplacian(alphaff*Dp, p)
     ==
        fvc::ddt(alphaf) + fvc::div(alphaff*phiHbyA)
    );

    pEqn.setReference(pRefCell, pRefValue);

    pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

    if (pimple.finalNonOrthogonalIter())
    {
        phi = phiHbyA - pEqn.flux()/alphaff;
        alphaPhi = alphaff*phi;

        p.relax();

        if (coupling.cellPressureGradient())
        {
            U = HbyA + rAU*(fvc::reconstruct(phiForces/rAUf) - cellGradP());
        }
        else
        {
            U = HbyA + rAU*fvc::reconstruct((phiForces - pEqn.flux()/alphaff)/rAUf);
        }
        U.correctBoundaryConditions();
        fvOptions.correct(U);
    }
}

#include "continuityErrs.H"

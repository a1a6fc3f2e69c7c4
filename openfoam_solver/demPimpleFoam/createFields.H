#include "readGravitationalAcceleration.H"

Info<< "Reading field p (kinematic, p/rho)\n" << endl;
volScalarField p
(
    IOobject("p", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field U (interstitial gas velocity)\n" << endl;
volVectorField U
(
    IOobject("U", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

#include "createPhi.H"

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());

singlePhaseTransportModel laminarTransport(U, phi);

Info<< "Reading constant/couplingProperties\n" << endl;
Foam::bedflow::couplingProperties coupling(mesh);

// Void fraction alpha_f (1 where no particles), its face values, and the
// gas volume flux alpha_f phi
volScalarField alphaf
(
    IOobject("voidFraction", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    mesh,
    dimensionedScalar("one", dimless, 1.0),
    zeroGradientFvPatchScalarField::typeName
);

// Drag coefficient per unit gas mass Kd = K_sl/rho_f [1/s]; the gas
// momentum equation gets -Kd (U - U_p)
volScalarField Kd
(
    IOobject("Kd", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
    mesh,
    dimensionedScalar(dimless/dimTime, Zero),
    zeroGradientFvPatchScalarField::typeName
);

std::unique_ptr<Foam::bedflow::fixedBed> bed;
if (coupling.particles == "fixedBed")
{
    bed.reset(new Foam::bedflow::fixedBed(mesh, coupling));

    // A fixed bed's void fraction is computed once
    alphaf.primitiveFieldRef() = 1 - bed->solidFraction()().field();
    // Checked per rank, so that the message names a local cell
    const label celli = findMin(alphaf.primitiveField());
    if (celli >= 0 && alphaf[celli] < coupling.alphaMin)
    {
        FatalErrorInFunction
            << "The fixed bed gives alpha_f = " << alphaf[celli]
            << " below alphaMin " << coupling.alphaMin << " ("
            << coupling.name() << ") in cell " << celli
            << " at " << mesh.C()[celli]
            << ". Use the divided void-fraction model or a coarser mesh."
            << exit(FatalError);
    }
    const scalar alphaLow = gMin(alphaf.primitiveField());
    alphaf.correctBoundaryConditions();
    Info<< "Fixed bed: alpha_f min " << alphaLow
        << ", mean " << alphaf.weightedAverage(mesh.V()).value() << nl << endl;
}

surfaceScalarField alphaff("alphaff", fvc::interpolate(alphaf));
surfaceScalarField alphaPhi("alphaPhi", alphaff*phi);

#include "createFvOptions.H"

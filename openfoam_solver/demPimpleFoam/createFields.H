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
// gas volume flux alpha_f phi. On an inlet (a patch other than a wall whose
// U is fixed) alpha_f is 1: the gas arrives from outside the bed, so the
// inflow U prescribes is the gas's volume flow (a flowRateInletVelocity of
// Q gives Q, not alpha_f Q when particles sit in the inlet cells). Other
// patches: zero gradient.
wordList alphafPatchTypes(mesh.boundary().size(), zeroGradientFvPatchScalarField::typeName);
forAll(mesh.boundary(), patchi)
{
    if (!isA<wallFvPatch>(mesh.boundary()[patchi]) && U.boundaryField()[patchi].fixesValue())
    {
        alphafPatchTypes[patchi] = fixedValueFvPatchScalarField::typeName;
    }
}
volScalarField alphaf
(
    IOobject("voidFraction", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    mesh,
    dimensionedScalar("one", dimless, 1.0),
    alphafPatchTypes
);

// Drag coefficient per unit gas mass Kd = K_sl/rho_f [1/s], total and per
// source; KdUp = sum c_p U_p of the moving particles [m/s2]. The gas
// momentum equation gets -Kd U + KdUp.
const dimensionedScalar zeroKd(dimless/dimTime, Zero);
volScalarField Kd
(
    IOobject("Kd", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
    mesh, zeroKd, zeroGradientFvPatchScalarField::typeName
);
volScalarField KdBed("KdBed", Kd);
volScalarField KdDem("KdDem", Kd);
volVectorField KdUp
(
    IOobject("KdUp", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
    mesh,
    dimensionedVector(dimVelocity/dimTime, Zero),
    zeroGradientFvPatchVectorField::typeName
);

// Solid fraction of the fixed bed, computed once and cached
volScalarField::Internal alphaBed
(
    IOobject("alphaBed", runTime.timeName(), mesh),
    mesh,
    dimensionedScalar(dimless, Zero)
);

std::unique_ptr<Foam::bedflow::fixedBed> bed;
if (!coupling.fixedBedFile.empty())
{
    bed.reset(new Foam::bedflow::fixedBed(mesh, coupling));
    alphaBed = bed->solidFraction();
}

// Hold-up of the coupled (moving) particles: their volume per cell volume,
// in vol % (written with particles liggghts only)
volScalarField holdUp
(
    IOobject
    (
        "holdUp", runTime.timeName(), mesh, IOobject::NO_READ,
        coupling.particles == "liggghts" ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
    ),
    mesh,
    dimensionedScalar(dimless, Zero),
    zeroGradientFvPatchScalarField::typeName
);

std::unique_ptr<Foam::bedflow::demCoupling> dem;
if (coupling.particles == "liggghts")
{
    dem.reset(new Foam::bedflow::demCoupling(mesh, coupling));
    if (bed)
    {
        dem->checkBedNotCoupled();
    }
    dem->receive();   // the initial particles' void fraction
}

surfaceScalarField alphaff("alphaff", fvc::interpolate(alphaf));
surfaceScalarField alphaPhi("alphaPhi", alphaff*phi);
// what multiplies grad p and g in the gas momentum: alpha_f on faces
// (alphaGradP; a reference, so it follows alphaff) or 1 (gradP)
autoPtr<surfaceScalarField> unitFaces;
if (coupling.gradPForm())
{
    unitFaces.reset
    (
        new surfaceScalarField
        (
            IOobject("one", runTime.timeName(), mesh),
            mesh,
            dimensionedScalar("one", dimless, 1.0)
        )
    );
}
const surfaceScalarField& alphapf =
    coupling.gradPForm() ? unitFaces() : alphaff;

alphaf.oldTime();   // keep the old time level: alpha_f changes with the DEM
#include "updateVoidFraction.H"

// Turbulence: with constant/turbulenceProperties, OpenFOAM's models for a
// gas of volume fraction alpha_f (libDPMTurbulenceModels, as DPMFoam's):
// simulationType laminar or RAS (kEpsilon, kOmegaSST, ...) or LES. Without
// the file, laminar through the solver's own viscous term, the very terms
// of the models' laminar Stokes (the cases without it are unchanged)
autoPtr<gasTurbulenceModel> turbulence;
if
(
    IOobject
    (
        turbulenceModel::propertiesName, runTime.constant(), mesh,
        IOobject::MUST_READ
    ).typeHeaderOk<IOdictionary>(true)
)
{
    turbulence = gasTurbulenceModel::New(alphaf, U, alphaPhi, phi, laminarTransport);
    turbulence->validate();
}
else
{
    Info<< "No constant/" << turbulenceModel::propertiesName
        << ": laminar gas" << nl << endl;
}

// The first DEM interval already feels the initial gas; after a restart the
// forces in effect at the restart time came back with the DEM's restart file
if (dem)
{
    dem->updateDrag(alphaf, U, laminarTransport.nu()(), KdDem, KdUp);
    dem->advise();
    if (!dem->restarted())
    {
        dem->sendForces(U, p, KdDem, KdUp);
    }
}


#include "createFvOptions.H"

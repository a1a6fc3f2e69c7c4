/*---------------------------------------------------------------------------*\
  bedflow: CFD-DEM of fines hold-up in packed beds
-------------------------------------------------------------------------------
Application
    demPimpleFoam

Description
    Transient PIMPLE solver for the gas of a CFD-DEM case, volume averaged
    in the alpha_f grad p form (docs/coupling.md):

        ddt(alpha_f U) + div(alpha_f phi U) - div(alpha_f nu grad U)
          = -alpha_f grad p + alpha_f g - Kd (U - U_p)
        ddt(alpha_f) + div(alpha_f U) = 0

    With momentumForm gradP the gas feels -grad p + g instead and the
    particles the drag over alpha_f and buoyancy (docs/coupling.md).

    U is the interstitial gas velocity and p the kinematic pressure p/rho
    (times rhoGas of constant/couplingProperties for Pa). Kd = K_sl/rho_f is
    the drag coefficient of the particles in each cell. What the gas sees is
    set in constant/couplingProperties: no particles (alpha_f = 1), a fixed
    bed whose void fraction is computed once, and/or moving particles of a
    LIGGGHTS instance hosted on the same MPI ranks, advanced by a whole
    number of DEM steps per CFD step. The gas is laminar unless
    constant/turbulenceProperties selects one of OpenFOAM's turbulence
    models (RAS or LES), weighted by alpha_f as in DPMFoam; nu in the
    equation above is then nu + nu_t.

\*---------------------------------------------------------------------------*/

#include "noRestrict.H"   // first: see the header
#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "PhaseIncompressibleTurbulenceModel.H"
#include "wallFvPatch.H"
#include "pimpleControl.H"
#include "fvOptions.H"
#include "couplingProperties.H"
#include "fixedBed.H"
#include "demCoupling.H"

namespace Foam
{
    // OpenFOAM's turbulence models for a phase of volume fraction alpha_f,
    // as libDPMTurbulenceModels instantiates them for DPMFoam
    typedef PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>
        gasTurbulenceModel;
}

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Transient PIMPLE solver for the gas of bedflow's CFD-DEM cases."
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createControl.H"
    #include "createTimeControls.H"
    #include "initContinuityErrs.H"
    #include "createFields.H"
    #include "CourantNo.H"
    if (!dem)
    {
        // (with LIGGGHTS the step stays a whole number of DEM steps: the
        // coupling sets it in the time loop)
        #include "setInitialDeltaT.H"
    }

    const scalar firstDeltaT = runTime.deltaTValue();
    word lastWrittenTime = runTime.timeName();

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readTimeControls.H"
        #include "CourantNo.H"
        #include "adviseCourant.H"
        if (dem)
        {
            // a whole number of DEM steps (adjustTimeStep: from CoNum)
            dem->setDeltaT(runTime, CoNum, maxCo, maxDeltaT);
        }
        else
        {
            #include "setDeltaT.H"
        }
        #include "divergenceGuard.H"

        ++runTime;
        if (dem)
        {
            dem->alignTime(runTime);
        }

        Info<< "Time = " << runTime.timeName() << nl << endl;

        if (dem)
        {
            dem->evolve();
            #include "updateVoidFraction.H"
            dem->updateDrag(alphaf, U, laminarTransport.nu()(), KdDem, KdUp);
            dem->advise();   // once, at the first step with particles
        }

        while (pimple.loop())
        {
            #include "UEqn.H"

            while (pimple.correct())
            {
                #include "pEqn.H"
            }

            if (pimple.turbCorr())
            {
                laminarTransport.correct();
                if (turbulence)
                {
                    turbulence->correct();
                }
            }
        }

        if (bed)
        {
            bed->reportForces(U, alphaf, KdBed, p, g.value());
        }
        if (dem)
        {
            // the gas velocity the gas's drag source used
            dem->sendForces
            (
                coupling.momentumCoupling == "explicit" ? U.oldTime() : U,
                p, KdDem, KdUp
            );
        }

        runTime.write();
        if (runTime.writeTime())
        {
            lastWrittenTime = runTime.timeName();
        }
        if (dem)
        {
            dem->write();
        }

        runTime.printExecutionTime(Info);
    }

    if (dem)
    {
        dem->reportTiming();
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //

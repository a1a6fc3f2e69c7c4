/*---------------------------------------------------------------------------*\
  bedflow: CFD-DEM of fines hold-up in packed beds
-------------------------------------------------------------------------------
Application
    demPimpleFoam

Description
    Transient PIMPLE solver for the incompressible gas of a CFD-DEM case.

    This first version solves the single-phase equations (alpha_f = 1):

        ddt(U) + div(phi, U) - div(nuEff dev2(grad(U)^T)) = -grad(p) + S_U
        div(U) = 0

    The volume-averaged form with void fraction and particle drag, and the
    in-process LIGGGHTS coupling, build on this loop (see docs/).

    Required fields:
        U   | gas velocity [m/s]
        p   | kinematic pressure, p/rho [m2/s2]; pressures are reported in Pa
            | by the function objects of the tutorials (times rho)

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "turbulentTransportModel.H"
#include "pimpleControl.H"
#include "fvOptions.H"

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
    #include "setInitialDeltaT.H"

    turbulence->validate();

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readTimeControls.H"
        #include "CourantNo.H"
        #include "setDeltaT.H"

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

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
                turbulence->correct();
            }
        }

        runTime.write();

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //

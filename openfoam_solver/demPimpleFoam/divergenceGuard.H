// A diverging gas solution stops the run with a message; the last written
// time stays the last good state. Diverging: a Courant number that is not
// finite or above 1000 (the velocity has blown up: with a fixed deltaT the
// next steps would end in a floating-point exception), or, with
// adjustTimeStep, a deltaT shrunk below a millionth of the first one (the
// time step chasing a velocity that grows without end).

if
(
    !std::isfinite(CoNum)
 || CoNum > 1000
 || (adjustTimeStep && runTime.deltaTValue() < 1e-6*firstDeltaT)
)
{
    FatalErrorInFunction
        << "the gas solution is diverging at time " << runTime.timeName()
        << ": Courant number " << CoNum << ", deltaT "
        << runTime.deltaTValue() << " s (the first " << firstDeltaT
        << " s). The last good state is the last written time, "
        << lastWrittenTime << "; look at the inputs changed since the last"
        << " run that went through (time step, boundary conditions,"
        << " transportProperties, couplingProperties)" << exit(FatalError);
}

// The advisor's Courant check (advisor { courant warn; } by default): PIMPLE
// with one outer corrector loses accuracy above a gas Courant number of 1

if (CoNum > 1)
{
    OStringStream msg;
    msg << "the gas Courant number is " << CoNum << " at time "
        << runTime.timeName() << " (above 1: lower deltaT or add"
        << " nOuterCorrectors)";
    coupling.advise("courant", msg.str());
}

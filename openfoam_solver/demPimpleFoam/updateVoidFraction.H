// alpha_f = 1 - (fixed bed, cached) - (moving particles), with the floor
// checked per rank so that the message names a local cell

{
    scalarField& af = alphaf.primitiveFieldRef();
    af = 1 - alphaBed.field();
    if (dem)
    {
        const tmp<volScalarField::Internal> talphap(dem->solidFraction());
        af -= talphap().field();
        // hold-up of the coupled particles: their volume per cell volume [%]
        holdUp.primitiveFieldRef() = 100*talphap().field();
        holdUp.correctBoundaryConditions();
    }
    const label celli = findMin(af);
    if (celli >= 0 && af[celli] < coupling.alphaMin)
    {
        FatalErrorInFunction
            << "alpha_f = " << af[celli] << " is below alphaMin "
            << coupling.alphaMin << " (" << coupling.name().c_str()
            << ") in cell " << celli << " at " << mesh.C()[celli]
            << ", time " << runTime.timeName()
            << ". The last written time is the last good state."
            << (
                   coupling.voidFraction == "spread"
                 ? " With the spread void-fraction model, cells inside a"
                   " particle or at the contact of two are (nearly) solid:"
                   " use cells larger than the particles, or a smoothingLength."
                 : coupling.voidFraction == "divided"
                 ? " Particles as large as cells put more than their share"
                   " into one cell: use voidFraction spread with a"
                   " smoothingLength (for a fixed bed: fixedBed {"
                   " voidFraction spread; smoothingLength L; }), or a"
                   " coarser mesh."
                 : " Use the divided void-fraction model (spread with a"
                   " smoothingLength for particles as large as cells), or a"
                   " coarser mesh."
               )
            << exit(FatalError);
    }
    alphaf.correctBoundaryConditions();
    if (bed || dem)
    {
        Info<< "alpha_f min " << gMin(af) << ", mean "
            << alphaf.weightedAverage(mesh.V()).value() << endl;
    }
}
alphaff = fvc::interpolate(alphaf);
alphaPhi = alphaff*phi;

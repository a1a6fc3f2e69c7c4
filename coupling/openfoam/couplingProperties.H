/*---------------------------------------------------------------------------*\
  bedflow: CFD-DEM of fines hold-up in packed beds
-------------------------------------------------------------------------------
Class
    Foam::bedflow::couplingProperties

Description
    The case's coupling settings, read from constant/couplingProperties.
    Every key is checked; an unknown key or a bad value is a fatal IO error
    naming the file, the key, the value and what is allowed.

    \verbatim
    particles       fixedBed;       // none | fixedBed | liggghts
    rhoGas          1.2;            // gas density [kg/m3]; p is p/rho

    // with particles other than none:
    dragLaw         Gidaspow;       // SchillerNaumann | Ergun | WenYu | Gidaspow
    voidFraction    divided;        // centre | divided
    alphaMin        0.2;            // floor on alpha_f, in (0, 1)
    fixedBed                        // a bed that never moves (required
    {                               // for fixedBed, optional for liggghts)
        file        "constant/bed.csv"; // header, then x,y,z,d [m] per line
        density     1106;           // optional [kg/m3]: the advisor then
    }                               // reports gas force / bed weight
    liggghts                        // for particles liggghts
    {
        inputScript "in.liggghts";  // DEM input script, relative to the case
        restartScript "in.liggghts.restart"; // optional: read instead of
                                    // inputScript when the run starts from
                                    // a written time; it must read_restart
                                    // ${restartFile}
        group       fines;          // optional: the coupled LIGGGHTS group
    }                               // (default all; a frozen bed given as
                                    // fixedBed stays out of the exchange)
    momentumCoupling semiImplicit;  // liggghts only, optional: semiImplicit
                                    // (default) | explicit
    smoothingLength 0;              // liggghts only, optional [m]: spread each
                                    // particle's volume and drag over a sphere
                                    // of this radius (0: off)
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef bedflow_couplingProperties_H
#define bedflow_couplingProperties_H

#include "IOdictionary.H"
#include "fvMesh.H"

namespace Foam
{
namespace bedflow
{

class couplingProperties
:
    public IOdictionary
{
public:

    //- What the gas sees: none (alpha_f = 1) or fixedBed
    word particles;

    //- Drag law name, validated against the coupling core's registry
    word dragLaw;

    //- Void-fraction model name, validated against the core
    word voidFraction;

    //- Floor on alpha_f [-]
    scalar alphaMin;

    //- Gas density [kg/m3]
    scalar rhoGas;

    //- Radius of the sphere over which a moving particle's volume and drag
    //  are spread, when larger than the particle [m]; 0: off
    scalar smoothingLength;

    //- semiImplicit (drag coefficient in the gas matrix) or explicit
    word momentumCoupling;

    //- Fixed-bed particle file (empty without a fixed bed)
    fileName fixedBedFile;

    //- Density of the fixed bed's beads [kg/m3]; 0 when not given
    scalar fixedBedDensity;

    //- DEM input script, relative to the case (particles liggghts)
    fileName demInputScript;

    //- DEM script for a restart (particles liggghts); empty: no restart
    fileName demRestartScript;

    //- The coupled LIGGGHTS group (particles liggghts)
    word demGroup;

    explicit couplingProperties(const fvMesh& mesh);

private:

    //- Fatal error for any key of dict not in allowed
    static void checkKeys(const dictionary& dict, const wordList& allowed);
};

} // End namespace bedflow
} // End namespace Foam

#endif

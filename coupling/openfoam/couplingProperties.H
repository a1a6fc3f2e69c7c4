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
    voidFraction    divided;        // centre | divided | spread
    alphaMin        0.2;            // floor on alpha_f, in (0, 1)
    fixedBed                        // a bed that never moves (required
    {                               // for fixedBed, optional for liggghts)
        file        "constant/bed.csv"; // header, then x,y,z,d [m] per line
        density     1106;           // optional [kg/m3]: the advisor then
                                    // reports gas force / bed weight
        smoothingLength 0;          // optional [m]: spread each bead over a
                                    // sphere of this radius (0: off)
        voidFraction spread;        // optional: the bed's own model (default
    }                               // the voidFraction above); computed once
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
    momentumForm    alphaGradP;     // optional: alphaGradP (default; the gas
                                    // feels -alpha_f grad p, particles the
                                    // pressure-gradient force) | gradP (the
                                    // gas feels -grad p, particles drag/alpha_f
                                    // and buoyancy); docs/coupling.md
    gasMomentum     convective;     // optional: convective (default;
                                    // DPMFoam's and CFDEM's: the continuity
                                    // error alpha_f's change leaves in the
                                    // step is subtracted) | conservative
                                    // (ddt(alpha_f U) + div(alpha_f phi U):
                                    // what the particles lose the gas gains
                                    // also within a single PISO pass);
                                    // docs/coupling.md
    pressureGradient faceFlux;      // optional: faceFlux (default; DPMFoam's:
                                    // the gas velocity corrected with the
                                    // pressure equation's face fluxes, which
                                    // balance pressure and forces face by
                                    // face) | cellCentred (pimpleFoam's
                                    // cell gradient); docs/coupling.md
    advisor                         // optional: what each check does when it
    {                               // fails: refuse | warn | off
        responseTime refuse;        // CFD step > particle response time
        cellSize     warn;          // particles too large for the model
        courant      warn;          // gas Courant number above 1
        bedLift      warn;          // gas force on the fixed bed > its weight
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef bedflow_couplingProperties_H
#define bedflow_couplingProperties_H

#include "IOdictionary.H"
#include "fvMesh.H"
#include "HashTable.H"
#include "HashSet.H"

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

    //- The fixed bed's void-fraction model (fixedBed/voidFraction, default
    //  voidFraction): the bed's is computed once, so an exact model costs
    //  nothing per step where the moving particles keep a cheaper one
    word fixedBedVoidFraction;

    //- Floor on alpha_f [-]
    scalar alphaMin;

    //- Gas density [kg/m3]
    scalar rhoGas;

    //- Radius of the sphere over which a moving particle's volume and drag
    //  are spread, when larger than the particle [m]; 0: off
    scalar smoothingLength;

    //- semiImplicit (drag coefficient in the gas matrix) or explicit
    word momentumCoupling;

    //- alphaGradP (the study's form, default) or gradP
    word momentumForm;

    //- True for the gradP form (-grad p on the gas, drag/alpha_f and
    //  buoyancy on the particles)
    bool gradPForm() const
    {
        return momentumForm == "gradP";
    }

    //- convective (default) or conservative: the form of the gas's
    //  momentum equation
    word gasMomentum;

    //- True for the convective form
    bool convectiveGasMomentum() const
    {
        return gasMomentum == "convective";
    }

    //- faceFlux (default) or cellCentred: how grad p enters the gas
    //  velocity in the momentum predictor and corrector
    word pressureGradient;

    //- True for cellCentred
    bool cellPressureGradient() const
    {
        return pressureGradient == "cellCentred";
    }

    //- Fixed-bed particle file (empty without a fixed bed)
    fileName fixedBedFile;

    //- Density of the fixed bed's beads [kg/m3]; 0 when not given
    scalar fixedBedDensity;

    //- Radius of the sphere over which each bead's volume and drag are
    //  spread, when larger than the bead [m]; 0: off. For beds in cells
    //  smaller than their beads (the O-grid's cone)
    scalar fixedBedSmoothingLength;

    //- DEM input script, relative to the case (particles liggghts)
    fileName demInputScript;

    //- DEM script for a restart (particles liggghts); empty: no restart
    fileName demRestartScript;

    //- The coupled LIGGGHTS group (particles liggghts)
    word demGroup;

    explicit couplingProperties(const fvMesh& mesh);

    //- What the advisor does when check (responseTime, cellSize, courant,
    //  bedLift) fails: refuse, warn or off
    const word& advisorAction(const word& check) const;

    //- Act on a failed advisor check: a fatal error (refuse), a warning
    //  (warn; once per check and run) or nothing (off)
    void advise(const word& check, const std::string& message) const;

private:

    //- Advisor action per check
    HashTable<word> advisor_;

    //- Checks already warned about
    mutable wordHashSet warned_;

    //- Fatal error for any key of dict not in allowed
    static void checkKeys(const dictionary& dict, const wordList& allowed);

    //- Read the optional advisor sub-dictionary (defaults: responseTime
    //  refuse, the others warn)
    void readAdvisor();
};

} // End namespace bedflow
} // End namespace Foam

#endif

/*---------------------------------------------------------------------------*\
  bedflow: CFD-DEM of fines hold-up in packed beds
-------------------------------------------------------------------------------
Class
    Foam::bedflow::fixedBed

Description
    A bed of spheres that never moves (restrained), read once from a file.

    Its solid volume fraction is computed once with the chosen void-fraction
    model (each sub-point located in the mesh; shares of particles whose
    points fall outside every local cell are left to the rank that owns
    them, and points outside the whole mesh are counted and reported).
    Its drag on the gas is semi-implicit: per cell

        Kd = sum_p alpha_f beta_p V_p / (V_cell rho_f)          [1/s]

    with beta_p from the drag law at the cell's alpha_f and |U| (the
    particles are at rest), and the gas momentum equation gets -Kd U.
    The force on the bed, F = rho_f sum_cells Kd U V_cell [N], is the exact
    opposite of what the gas loses.

\*---------------------------------------------------------------------------*/

#ifndef bedflow_fixedBed_H
#define bedflow_fixedBed_H

#include "volFields.H"
#include "couplingProperties.H"

#include <memory>

namespace bedflow { namespace coupling { class DragLaw; } }

namespace Foam
{
namespace bedflow
{

class fixedBed
{
    const fvMesh& mesh_;
    const couplingProperties& props_;
    std::unique_ptr<::bedflow::coupling::DragLaw> drag_;

    //- Per local cell: the beads' distinct diameters and the volume of
    //  each (their shares summed; built at construction)
    List<scalarList> cellDiameters_;
    List<scalarList> cellVolumes_;
    scalarField diameters_;
    label nParticles_;
    label nOutside_;
    scalar volumeInMesh_;   //!< the beads' volume inside the mesh [m3]
    scalarField alphaBed_;  //!< the bed's solid fraction per cell

public:

    fixedBed(const fvMesh& mesh, const couplingProperties& props);
    ~fixedBed();

    //- Number of particles in the file
    label size() const { return nParticles_; }

    //- Solid volume fraction alpha_p of the bed per cell (computed once,
    //  at construction)
    tmp<volScalarField::Internal> solidFraction() const;

    //- Force of the gas on the bed [N]: drag rho_f sum Kd U V plus the
    //  pressure-gradient force -rho_f sum alpha_p grad(p) V (p kinematic)
    //  With the bed's density given, also the ratio of that force (which
    //  includes buoyancy) to the bed's weight: above 1 an unrestrained bed would lift (the
    //  bed is held as restrained; the ratio says how far from that it is)
    void reportForces
    (
        const volVectorField& U,
        const volScalarField& alphaf,
        const volScalarField& Kd,
        const volScalarField& p,
        const vector& g
    ) const;

    //- Update Kd [1/s] from the gas velocity, void fraction and kinematic
    //  viscosity nu [m2/s]
    void updateDragCoefficient
    (
        const volScalarField& alphaf,
        const volVectorField& U,
        const volScalarField& nu,
        volScalarField& Kd
    ) const;
};

} // End namespace bedflow
} // End namespace Foam

#endif

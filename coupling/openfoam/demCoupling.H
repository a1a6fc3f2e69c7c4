/*---------------------------------------------------------------------------*\
  bedflow: CFD-DEM of fines hold-up in packed beds
-------------------------------------------------------------------------------
Class
    Foam::bedflow::demCoupling

Description
    Moving particles from a LIGGGHTS instance hosted on the solver's ranks.

    Each particle is represented on the mesh by a kernel: the points of the
    void-fraction model (centre: 1, divided: 48, spread: a lattice of a
    quarter of the centre cell's size, see SubPoints.hpp) inside a sphere
    of radius R = max(r_p, smoothingLength), each with a weight w_j (sum 1).
    The same weights spread the particle's volume (alpha_p) and its drag,
    and average the gas velocity it sees. One coupling step (per CFD time
    step):
      1. evolve(): the DEM advances deltaT/dt_DEM steps with the forces of
         the previous step; each DEM rank sends its local particles to the
         CFD ranks whose subdomain box the kernel touches;
      2. solidFraction(): every CFD rank adds the weights of the kernel
         points in its cells;
      3. updateDrag(): the kernel averages of alpha_f and U are summed over
         CFD ranks back on the particle's DEM rank, which evaluates the drag
         law: C_p = alpha_f beta V_p [kg/s]; C_p goes back to the CFD ranks,
         which add w_j C_p/(rho V_j) to Kd and w_j C_p U_p/(rho V_j) to KdUp;
      4. sendForces(): after the gas solve each particle gets
         sum_j w_j C_p (U_j - U_p) - V_p rho sum_j w_j grad(p)_j, with the
         same solved U_j that multiply Kd in the gas equation: the momentum
         exchanged is equal and opposite to round-off (reported each step).

    Limits: kernel points outside the mesh (beyond a wall) give their weight
    to the particle's other points; a particle with no point in the mesh
    feels no gas and is counted and reported. The centre model with
    smoothingLength 0 is the classic one-cell coupling, fit for particles
    much smaller than cells (d_p/dx <= 0.1 keeps the particle's own gas
    disturbance below 0.5 % of its settling speed, tutorials/validation/settling).

\*---------------------------------------------------------------------------*/

#ifndef bedflow_demCoupling_H
#define bedflow_demCoupling_H

#include "volFields.H"
#include "Map.H"
#include "couplingProperties.H"

#include <array>
#include <memory>
#include <vector>

namespace bedflow { namespace coupling {
class DemSession; class ParticleExchange; class DragLaw; struct ParticleRecord;
enum class VoidFractionModel;
} }

namespace Foam
{
namespace bedflow
{

class demCoupling
{
    const fvMesh& mesh_;
    const couplingProperties& props_;
    bool ownsMpi_;
    std::unique_ptr<::bedflow::coupling::DemSession> dem_;
    std::unique_ptr<::bedflow::coupling::ParticleExchange> exchange_;
    std::unique_ptr<::bedflow::coupling::DragLaw> drag_;
    const ::bedflow::coupling::VoidFractionModel voidFractionModel_;
    label nDemSteps_;
    bool restarted_;

    //- The gas on its own step (controlDict adjustTimeStep yes): the DEM
    //  step [s], the planned DEM steps per CFD step (the taken step may be
    //  shorter to land on a write or the end time), and the DEM steps since
    //  time 0, which set the CFD clock
    bool adjustTimeStep_ = false;
    scalar dtDem_ = 0;
    label plannedSteps_ = 0;
    long long stepCount_ = 0;

    //- <restart file>.steps: the planned DEM steps per CFD step, so that a
    //  resumed run takes the steps the uninterrupted one takes
    static fileName plannedStepsFile(const fileName& restart);

    //- This rank's DEM particles and the particles received, as of the
    //  last evolve()
    std::vector<::bedflow::coupling::ParticleRecord> local_;
    std::vector<::bedflow::coupling::ParticleRecord> received_;

    //- Kernel of each received particle on this rank (CSR): cells and
    //  weights of its points that lie in local cells
    labelList kernelStart_;
    DynamicList<label> kernelCell_;
    DynamicList<scalar> kernelWeight_;

    //- Drag coefficient C_p [kg/s] per received particle
    std::vector<double> Cp_;

    //- Work space of the coupling step, kept from step to step so that a
    //  step allocates nothing once the particle count has settled
    labelList centres_;                      //!< cell of each received centre
    label lastKernelMissed_ = 0;             //!< particles last reported with no kernel point in the mesh
    std::vector<double> radiusOverCell_;     //!< kernel radius / centre cell
    std::vector<double> kernelSums_;         //!< per received particle
    std::vector<double> kernelSumsLocal_;    //!< summed per local particle
    std::vector<double> dragSums_;           //!< updateDrag's, 6 per particle
    std::vector<double> CpLocal_;            //!< C_p per local particle
    std::vector<std::array<double, 3>> forcesReceived_, forcesLocal_;

    //- Smallest m_p/C_p seen on this rank [s]
    scalar minResponseTime_;

    //- The advisor has checked this run (at its first step with particles)
    bool advised_;

    //- Wall time spent [s]: in the DEM, in the coupling (exchange,
    //  location, void fraction, drag, forces), and the coupling steps
    mutable double demSeconds_ = 0, couplingSeconds_ = 0;
    mutable label couplingSteps_ = 0;

    //- Tracking: the tags and cells of the last step's received
    //  particles, in the order they came
    std::vector<std::int64_t> lastTag_;
    labelList lastCell_;

    //- Sf/|Sf| of every face, for the cell walk (the mesh does not move)
    const vectorField faceNormals_;

    //- centres_: per received particle, the cell holding its centre, -1
    //  if none on this rank, starting each walk from the particle's last cell
    void locateCentres();

    //- radiusOverCell_: per received particle, kernel radius over the size
    //  of the cell holding its centre (collective), for the spread model's
    //  lattice; 0 for the other models
    void kernelRadiusOverCell();

public:

    demCoupling(const fvMesh& mesh, const couplingProperties& props);
    ~demCoupling();

    //- Print the time spent in the DEM and in the coupling so far
    void reportTiming() const;

    //- DEM steps per CFD step (of the step being taken)
    label nDemSteps() const { return nDemSteps_; }

    //- Before ++runTime: with adjustTimeStep, the CFD step as a whole number
    //  of DEM steps from the globally reduced Courant number CoNum of the
    //  last step: lowered at once to keep Co <= maxCo, raised by one DEM step
    //  per CFD step while Co of the longer step stays 5 % below maxCo,
    //  within maxDeltaT and a tenth of the fastest particle response time;
    //  shortened to land exactly on the next write time and the end time.
    //  Without adjustTimeStep the step stays deltaT.
    void setDeltaT(Time& runTime, scalar CoNum, scalar maxCo, scalar maxDeltaT);

    //- After ++runTime: the CFD time is the DEM step count times the DEM
    //  step (no drift of a sum of steps)
    void alignTime(Time& runTime);

    //- Whether the DEM resumed from a restart file; the coupling forces in
    //  effect at the restart time came back with it
    bool restarted() const { return restarted_; }

    //- Refuses a coupled group that holds particles of a frozen DEM bed
    //  when the gas has the bed as a fixedBed already (counted twice)
    void checkBedNotCoupled() const;

    //- The DEM restart file of a write time: <case>/restart/liggghts.<time>
    fileName restartFile(const word& timeName) const;

    //- At OpenFOAM's write times, write the DEM restart file, so that
    //  startFrom latestTime resumes both codes at the same time
    void write() const;

    //- Advance the DEM over one CFD step and receive the particles
    void evolve();

    //- Receive the DEM's current particles (no DEM steps)
    void receive();

    //- Checks of the coupling settings against the particles, once, after
    //  the first updateDrag that has particles: coupling interval vs
    //  particle response time, particle vs cell size for the void-fraction
    //  model (each refused, warned or off as couplingProperties' advisor says)
    void advise();

    //- Solid volume fraction of the moving particles per local cell
    tmp<volScalarField::Internal> solidFraction() const;

    //- Drag coefficients from the current gas state (before the gas solve)
    void updateDrag
    (
        const volScalarField& alphaf,
        const volVectorField& U,
        const volScalarField& nu,
        volScalarField& Kd,
        volVectorField& KdUp
    );

    //- Forces on the particles from the solved gas; sends them to the DEM.
    //  Reports the sums of particle drag and of the gas source, which must
    //  be equal and opposite.
    void sendForces
    (
        const volVectorField& U,
        const volScalarField& p,
        const volScalarField& Kd,
        const volVectorField& KdUp
    );
};

} // End namespace bedflow
} // End namespace Foam

#endif

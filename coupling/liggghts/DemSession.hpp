// bedflow coupling: a LIGGGHTS instance hosted by the gas solver.
//
// No LIGGGHTS (or OpenFOAM) header leaks out of this interface: the solver's
// translation units include it with OpenFOAM's flags. The instance runs on a
// duplicate of the communicator it is given, with bedflow's styles
// registered, reads the case's DEM input script, and exposes the local
// particles and the coupling force fix.
#pragma once

#include "bedflow/coupling/exchange/ParticleExchange.hpp"

#include <mpi.h>

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace bedflow::coupling {

class DemSession {
public:
    //- Creates LIGGGHTS on a duplicate of comm, reads inputScript (which
    //  must define the particles and their integration; the session adds
    //  the force fix `bedflowCouplingForce` itself). LIGGGHTS' screen output
    //  goes to screenFile, its log to logFile. Throws std::runtime_error
    //  with the reason when the script cannot be read.
    //  Only the particles of `group` (a LIGGGHTS group defined by the
    //  script, "all" by default) are coupled: a frozen bed whose gas side
    //  is a cached fixed bed stays out of the exchange.
    //  Each (name, value) of `variables` is defined as a LIGGGHTS string
    //  variable before the script is read (e.g. restartFile).
    //  startTime >= 0 sets the DEM's clock once the script is read, before
    //  the first run's set-up (a resumed run: LIGGGHTS 3.8 restores the step
    //  count but not the time, and fixes that continue their output files
    //  from a restart read the time at that set-up).
    DemSession(MPI_Comm comm, const std::string& inputScript,
               const std::string& logFile, const std::string& screenFile,
               const std::string& group = "all",
               const std::vector<std::pair<std::string, std::string>>& variables = {},
               double startTime = -1.0);
    ~DemSession();
    DemSession(const DemSession&) = delete;
    DemSession& operator=(const DemSession&) = delete;

    //- The DEM time step [s] set by the script
    double timeStep() const;

    //- Advances the DEM by nSteps steps (the force fix applies the last
    //  coupling forces on every step)
    void run(long nSteps);

    //- The local coupled particles of this rank (those of the group), into
    //  `particles` (its capacity is reused from step to step)
    void localParticles(std::vector<ParticleRecord>& particles) const;

    //- Sets the coupling force [N] of each local particle, in the order of
    //  the last localParticles(), for the next run's steps, including the
    //  first step's half-kick (which reuses the last step's forces): each
    //  interval integrates one force, resumed from a restart or not
    void setCouplingForces(const std::vector<std::array<double, 3>>& forces);

    //- Sets the DEM's simulation time [s] (after a restart: LIGGGHTS 3.8's
    //  restart files keep the step count but not the elapsed time)
    void setTime(double time);

    //- Writes LIGGGHTS' restart file. write_restart re-initialises
    //  LIGGGHTS and may move atoms between ranks (and reorder them), which
    //  leaves the neighbour lists and the last step's forces stale: the
    //  next run() does a full set-up (neighbour lists, forces with the
    //  current coupling force), the very state a run resumed from the file
    //  starts from
    void writeRestart(const std::string& file);

    //- Executes one LIGGGHTS command
    void command(const std::string& line);

    //- Total particle count over all ranks
    long totalParticles() const;

    //- The coupled particles that are also in the group of a bedflow/frozen
    //  fix, over all ranks, and the first such fix's group name
    std::pair<long, std::string> coupledFrozen() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace bedflow::coupling

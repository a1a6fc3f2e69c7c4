// bedflow coupling core: moving particles between DEM and CFD ranks.
//
// DEM (LIGGGHTS) and CFD (OpenFOAM) decompose space independently on the same
// MPI ranks. Each DEM rank sends each of its local particles only to the CFD
// ranks whose subdomain box, grown by the particle's reach, holds it, and
// receives forces back along the same routes. There are no global particle
// arrays: a rank's cost grows with its own particles (plus one all-to-all of
// counts per exchange, which is O(ranks)).
//
//   ParticleExchange ex(comm, myCfdBox);   // once: boxes allgathered
//   ex.toCfd(particles, reach) -> records this CFD rank must treat
//   ex.gather(values, w)   CFD -> DEM: w numbers per received record,
//                          summed per local DEM particle over CFD ranks
//   ex.scatter(values, w)  DEM -> CFD: w numbers per local DEM particle,
//                          delivered with every copy of the particle
//   ex.toDem(forces)       gather of 3-vectors
#pragma once

#include <mpi.h>

#include <array>
#include <cstdint>
#include <vector>

namespace bedflow::coupling {

//- Axis-aligned box [m]
struct Box {
    std::array<double, 3> min;
    std::array<double, 3> max;
    //- Whether the sphere at x with radius reach touches the box
    bool touches(const std::array<double, 3>& x, double reach) const;
};

//- What a CFD rank needs of one DEM particle
struct ParticleRecord {
    std::array<double, 3> position;  //!< [m]
    std::array<double, 3> velocity;  //!< [m/s]
    double radius;                   //!< [m]
    double density;                  //!< [kg/m3]
    std::int64_t tag;                //!< LIGGGHTS atom id
};

class ParticleExchange {
public:
    //- Collective over comm: every rank gives its CFD subdomain's box
    ParticleExchange(MPI_Comm comm, const Box& localCfdBox);

    //- Collective: send the local DEM particles to the CFD ranks that need
    //  them (those whose box the sphere of radius max(radius, minReach)
    //  touches) and return what this rank received, in a stable order (by
    //  source rank, then index)
    std::vector<ParticleRecord> toCfd(const std::vector<ParticleRecord>& local,
                                      double minReach = 0.0);

    //- Collective: width numbers per received record (row-major) back to
    //  the particles' DEM ranks, summed per local particle
    std::vector<double> gather(const std::vector<double>& perReceived, int width) const;

    //- Collective: width numbers per local DEM particle (row-major, in the
    //  order of the last toCfd) to every CFD rank that received it
    std::vector<double> scatter(const std::vector<double>& perLocal, int width) const;

    //- Collective: send one force per received record (same order as the
    //  last toCfd) back; returns one force per local DEM particle, summed
    //  over every CFD rank that treated it
    std::vector<std::array<double, 3>> toDem(
        const std::vector<std::array<double, 3>>& forces) const;

    //- Local particles that touched no CFD box in the last toCfd
    //  (outside the mesh); the caller reports them
    const std::vector<std::size_t>& outside() const { return outside_; }

    const std::vector<Box>& cfdBoxes() const { return boxes_; }

private:
    MPI_Comm comm_;
    int nRanks_;
    std::vector<Box> boxes_;

    // Routes of the last toCfd
    std::vector<int> sendCounts_, recvCounts_;
    std::vector<std::size_t> sendIndex_;  //!< local particle of each sent record
    std::vector<std::size_t> outside_;
    std::size_t nLocal_ = 0;
};

}  // namespace bedflow::coupling

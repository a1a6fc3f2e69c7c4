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
// Each call has a form that fills a vector given by the caller, whose
// capacity is reused: the coupling calls these every CFD step.
// ParticleExchange is not copyable (it owns an MPI datatype).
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

//- MPI counts and displacements of width numbers per particle copy
//  (counts[r] copies with rank r). MPI takes them as int: throws
//  std::overflow_error, naming the numbers, when a count or the total
//  exceeds 2^31 - 1 (about 3.6e8 copies on one rank at width 6)
void scaledCountsAndDisplacements(const std::vector<int>& counts, int width,
                                  std::vector<int>& scaledCounts, std::vector<int>& displ);

class ParticleExchange {
public:
    //- Collective over comm: every rank gives its CFD subdomain's box
    ParticleExchange(MPI_Comm comm, const Box& localCfdBox);
    ~ParticleExchange();
    ParticleExchange(const ParticleExchange&) = delete;
    ParticleExchange& operator=(const ParticleExchange&) = delete;

    //- Collective: send the local DEM particles to the CFD ranks that need
    //  them (those whose box the sphere of radius max(radius, minReach)
    //  touches) and return what this rank received, in a stable order (by
    //  source rank, then index)
    std::vector<ParticleRecord> toCfd(const std::vector<ParticleRecord>& local,
                                      double minReach = 0.0);

    //- As above, into `received` (its capacity is reused from step to
    //  step; it must not be `local` itself)
    void toCfd(const std::vector<ParticleRecord>& local, double minReach,
               std::vector<ParticleRecord>& received);

    //- Collective: width numbers per received record (row-major) back to
    //  the particles' DEM ranks, summed per local particle
    std::vector<double> gather(const std::vector<double>& perReceived, int width);

    //- As above, into `perLocal` (capacity reused)
    void gather(const std::vector<double>& perReceived, int width,
                std::vector<double>& perLocal);

    //- Collective: width numbers per local DEM particle (row-major, in the
    //  order of the last toCfd) to every CFD rank that received it
    std::vector<double> scatter(const std::vector<double>& perLocal, int width);

    //- As above, into `perReceived` (capacity reused)
    void scatter(const std::vector<double>& perLocal, int width,
                 std::vector<double>& perReceived);

    //- Collective: send one force per received record (same order as the
    //  last toCfd) back; returns one force per local DEM particle, summed
    //  over every CFD rank that treated it
    std::vector<std::array<double, 3>> toDem(
        const std::vector<std::array<double, 3>>& forces);

    //- As above, into `perLocal` (capacity reused)
    void toDem(const std::vector<std::array<double, 3>>& forces,
               std::vector<std::array<double, 3>>& perLocal);

    //- Number of records received by the last toCfd
    std::size_t nReceived() const { return nRecv_; }

    //- Local particles that touched no CFD box in the last toCfd
    //  (outside the mesh); the caller reports them
    const std::vector<std::size_t>& outside() const { return outside_; }

    const std::vector<Box>& cfdBoxes() const { return boxes_; }

private:
    MPI_Comm comm_;
    int nRanks_;
    std::vector<Box> boxes_;
    MPI_Datatype recordType_ = MPI_DATATYPE_NULL;  //!< one ParticleRecord, as bytes

    // Routes of the last toCfd
    std::vector<int> sendCounts_, recvCounts_;
    std::vector<std::size_t> sendIndex_;  //!< local particle of each sent record
    bool identityRoutes_ = false;  //!< sendIndex_ is 0, 1, ..., nLocal_-1
    std::vector<std::size_t> outside_;
    std::size_t nLocal_ = 0, nRecv_ = 0;

    // Scratch kept from call to call, so that a coupling step allocates
    // (and page-faults) nothing once the particle count has settled
    std::vector<int> routeRank_;
    std::vector<std::size_t> routeParticle_;
    std::vector<ParticleRecord> sendRecords_;
    std::vector<double> sendBuf_, recvBuf_;
    std::vector<int> sc_, rc_, sd_, rd_;

    //- Alltoallv of width doubles per record along (send, recv) counts
    void exchange(const double* send, const std::vector<int>& sendCounts,
                  double* recv, const std::vector<int>& recvCounts, int width);

    //- The reverse routes of the last toCfd: width doubles per received
    //  record back to their DEM ranks, summed into nLocal_ x width
    //  perLocal (gather and toDem)
    void sumBack(const double* perReceived, int width, double* perLocal);
};

}  // namespace bedflow::coupling

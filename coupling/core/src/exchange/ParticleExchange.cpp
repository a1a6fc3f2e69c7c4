#include "bedflow/coupling/exchange/ParticleExchange.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace bedflow::coupling {

namespace {

// Records travel as raw bytes (one MPI datatype of sizeof(ParticleRecord)):
// no packing, and the tag arrives exact whatever its size
static_assert(std::is_trivially_copyable_v<ParticleRecord>,
              "ParticleRecord is sent as bytes");

}  // namespace

void scaledCountsAndDisplacements(const std::vector<int>& counts, int width,
                                  std::vector<int>& scaledCounts, std::vector<int>& displ)
{
    // MPI counts and displacements are int: on one rank, copies x width
    // (and their running sum) must stay below 2^31, about 3.6e8 particle
    // copies for the widest exchange (6 numbers). Past that, stop with the
    // numbers instead of wrapping round into a wrong exchange
    constexpr long long limit = std::numeric_limits<int>::max();
    scaledCounts.resize(counts.size());
    displ.resize(counts.size());
    long long offset = 0;
    for (std::size_t i = 0; i < counts.size(); ++i) {
        const long long scaled = static_cast<long long>(counts[i]) * width;
        if (scaled > limit || offset + scaled > limit) {
            throw std::overflow_error(
                "ParticleExchange: " + std::to_string(offset + scaled)
                + " numbers to exchange on one rank (" + std::to_string(counts[i])
                + " particle copies with rank " + std::to_string(i) + " x "
                + std::to_string(width) + ") exceed MPI's int count limit "
                + std::to_string(limit) + "; run on more ranks");
        }
        scaledCounts[i] = static_cast<int>(scaled);
        displ[i] = static_cast<int>(offset);
        offset += scaled;
    }
}

bool Box::touches(const std::array<double, 3>& x, double reach) const
{
    for (int i = 0; i < 3; ++i) {
        if (x[i] + reach < min[i] || x[i] - reach > max[i]) {
            return false;
        }
    }
    return true;
}

ParticleExchange::ParticleExchange(MPI_Comm comm, const Box& localCfdBox)
: comm_(comm)
{
    MPI_Comm_size(comm_, &nRanks_);
    boxes_.resize(nRanks_);
    std::array<double, 6> mine{localCfdBox.min[0], localCfdBox.min[1], localCfdBox.min[2],
                               localCfdBox.max[0], localCfdBox.max[1], localCfdBox.max[2]};
    std::vector<double> all(6 * nRanks_);
    MPI_Allgather(mine.data(), 6, MPI_DOUBLE, all.data(), 6, MPI_DOUBLE, comm_);
    for (int r = 0; r < nRanks_; ++r) {
        for (int i = 0; i < 3; ++i) {
            boxes_[r].min[i] = all[6 * r + i];
            boxes_[r].max[i] = all[6 * r + 3 + i];
        }
    }
    sendCounts_.assign(nRanks_, 0);
    recvCounts_.assign(nRanks_, 0);
    MPI_Type_contiguous(static_cast<int>(sizeof(ParticleRecord)), MPI_BYTE, &recordType_);
    MPI_Type_commit(&recordType_);
}

ParticleExchange::~ParticleExchange()
{
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (!finalized && recordType_ != MPI_DATATYPE_NULL) {
        MPI_Type_free(&recordType_);
    }
}

std::vector<ParticleRecord> ParticleExchange::toCfd(
    const std::vector<ParticleRecord>& local, double minReach)
{
    std::vector<ParticleRecord> received;
    toCfd(local, minReach, received);
    return received;
}

void ParticleExchange::toCfd(const std::vector<ParticleRecord>& local, double minReach,
                             std::vector<ParticleRecord>& received)
{
    nLocal_ = local.size();
    outside_.clear();
    std::fill(sendCounts_.begin(), sendCounts_.end(), 0);

    // Routes (rank, particle), in particle order
    routeRank_.clear();
    routeParticle_.clear();
    for (std::size_t p = 0; p < local.size(); ++p) {
        const double reach = std::max(local[p].radius, minReach);
        bool any = false;
        for (int r = 0; r < nRanks_; ++r) {
            if (boxes_[r].touches(local[p].position, reach)) {
                routeRank_.push_back(r);
                routeParticle_.push_back(p);
                ++sendCounts_[r];
                any = true;
            }
        }
        if (!any) {
            outside_.push_back(p);
        }
    }

    // Sorted by rank, stable in particle order (a counting sort)
    const std::size_t nRouted = routeRank_.size();
    scaledCountsAndDisplacements(sendCounts_, 1, sc_, sd_);
    sendIndex_.resize(nRouted);
    for (std::size_t k = 0; k < nRouted; ++k) {
        sendIndex_[sd_[routeRank_[k]]++] = routeParticle_[k];
    }
    // Most often (one rank, or particles each in one box and already in
    // rank order) the routes are the particles in order: no copy needed
    identityRoutes_ = nRouted == nLocal_;
    for (std::size_t k = 0; identityRoutes_ && k < nRouted; ++k) {
        identityRoutes_ = sendIndex_[k] == k;
    }
    const ParticleRecord* send = local.data();
    if (!identityRoutes_) {
        sendRecords_.resize(nRouted);
        for (std::size_t k = 0; k < nRouted; ++k) {
            sendRecords_[k] = local[sendIndex_[k]];
        }
        send = sendRecords_.data();
    }

    MPI_Alltoall(sendCounts_.data(), 1, MPI_INT, recvCounts_.data(), 1, MPI_INT, comm_);
    nRecv_ = static_cast<std::size_t>(
        std::accumulate(recvCounts_.begin(), recvCounts_.end(), std::size_t{0}));
    received.resize(nRecv_);
    scaledCountsAndDisplacements(sendCounts_, 1, sc_, sd_);
    scaledCountsAndDisplacements(recvCounts_, 1, rc_, rd_);
    MPI_Alltoallv(send, sc_.data(), sd_.data(), recordType_,
                  received.data(), rc_.data(), rd_.data(), recordType_, comm_);
}

void ParticleExchange::exchange(const double* send, const std::vector<int>& sendCounts,
                                double* recv, const std::vector<int>& recvCounts, int width)
{
    scaledCountsAndDisplacements(sendCounts, width, sc_, sd_);
    scaledCountsAndDisplacements(recvCounts, width, rc_, rd_);
    MPI_Alltoallv(send, sc_.data(), sd_.data(), MPI_DOUBLE,
                  recv, rc_.data(), rd_.data(), MPI_DOUBLE, comm_);
}

std::vector<double> ParticleExchange::gather(const std::vector<double>& perReceived, int width)
{
    std::vector<double> perLocal;
    gather(perReceived, width, perLocal);
    return perLocal;
}

void ParticleExchange::gather(const std::vector<double>& perReceived, int width,
                              std::vector<double>& perLocal)
{
    if (width < 1 || perReceived.size() != nRecv_ * width) {
        throw std::invalid_argument(
            "ParticleExchange::gather: " + std::to_string(perReceived.size())
            + " numbers given for " + std::to_string(nRecv_) + " received particles x "
            + std::to_string(width));
    }
    perLocal.resize(nLocal_ * width);
    sumBack(perReceived.data(), width, perLocal.data());
}

void ParticleExchange::sumBack(const double* perReceived, int width, double* perLocal)
{
    // Reverse routes: what we received we send back, and vice versa
    if (identityRoutes_) {
        // one copy per local particle, in order: nothing to sum
        exchange(perReceived, recvCounts_, perLocal, sendCounts_, width);
        return;
    }
    recvBuf_.resize(width * sendIndex_.size());
    exchange(perReceived, recvCounts_, recvBuf_.data(), sendCounts_, width);
    std::fill(perLocal, perLocal + nLocal_ * width, 0.0);
    for (std::size_t k = 0; k < sendIndex_.size(); ++k) {
        double* to = perLocal + sendIndex_[k] * width;
        const double* from = &recvBuf_[k * width];
        for (int i = 0; i < width; ++i) to[i] += from[i];
    }
}

std::vector<double> ParticleExchange::scatter(const std::vector<double>& perLocal, int width)
{
    std::vector<double> perReceived;
    scatter(perLocal, width, perReceived);
    return perReceived;
}

void ParticleExchange::scatter(const std::vector<double>& perLocal, int width,
                               std::vector<double>& perReceived)
{
    if (width < 1 || perLocal.size() != nLocal_ * width) {
        throw std::invalid_argument(
            "ParticleExchange::scatter: " + std::to_string(perLocal.size())
            + " numbers given for " + std::to_string(nLocal_) + " local particles x "
            + std::to_string(width));
    }
    const double* send = perLocal.data();
    if (!identityRoutes_) {
        sendBuf_.resize(width * sendIndex_.size());
        for (std::size_t k = 0; k < sendIndex_.size(); ++k) {
            const double* from = &perLocal[sendIndex_[k] * width];
            double* to = &sendBuf_[k * width];
            for (int i = 0; i < width; ++i) to[i] = from[i];
        }
        send = sendBuf_.data();
    }
    perReceived.resize(nRecv_ * width);
    exchange(send, sendCounts_, perReceived.data(), recvCounts_, width);
}

std::vector<std::array<double, 3>> ParticleExchange::toDem(
    const std::vector<std::array<double, 3>>& forces)
{
    std::vector<std::array<double, 3>> perLocal;
    toDem(forces, perLocal);
    return perLocal;
}

void ParticleExchange::toDem(const std::vector<std::array<double, 3>>& forces,
                             std::vector<std::array<double, 3>>& perLocal)
{
    // std::array<double, 3> is three contiguous doubles: the forces go as
    // a flat n x 3 block both ways
    static_assert(sizeof(std::array<double, 3>) == 3 * sizeof(double));
    if (forces.size() != nRecv_) {
        throw std::invalid_argument(
            "ParticleExchange::toDem: " + std::to_string(forces.size())
            + " forces given for " + std::to_string(nRecv_) + " received particles");
    }
    perLocal.resize(nLocal_);
    sumBack(forces.empty() ? nullptr : forces[0].data(), 3,
            perLocal.empty() ? nullptr : perLocal[0].data());
}

}  // namespace bedflow::coupling

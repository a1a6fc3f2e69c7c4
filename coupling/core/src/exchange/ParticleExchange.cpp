#include "bedflow/coupling/exchange/ParticleExchange.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace bedflow::coupling {

namespace {

constexpr int doublesPerRecord = 9;  // position, velocity, radius, density, tag

std::vector<int> displacements(const std::vector<int>& counts)
{
    std::vector<int> d(counts.size(), 0);
    for (std::size_t i = 1; i < counts.size(); ++i) {
        d[i] = d[i - 1] + counts[i - 1];
    }
    return d;
}

std::vector<int> scaled(const std::vector<int>& v, int k)
{
    std::vector<int> out(v);
    for (int& x : out) x *= k;
    return out;
}

}  // namespace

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
}

std::vector<ParticleRecord> ParticleExchange::toCfd(
    const std::vector<ParticleRecord>& local, double minReach)
{
    nLocal_ = local.size();
    outside_.clear();
    std::vector<std::vector<std::size_t>> routes(nRanks_);
    for (std::size_t p = 0; p < local.size(); ++p) {
        bool any = false;
        for (int r = 0; r < nRanks_; ++r) {
            if (boxes_[r].touches(local[p].position, std::max(local[p].radius, minReach))) {
                routes[r].push_back(p);
                any = true;
            }
        }
        if (!any) {
            outside_.push_back(p);
        }
    }

    std::size_t nRouted = 0;
    for (const auto& route : routes) nRouted += route.size();
    sendIndex_.clear();
    sendIndex_.reserve(nRouted);
    std::vector<double> sendBuf;
    sendBuf.reserve(nRouted * doublesPerRecord);
    for (int r = 0; r < nRanks_; ++r) {
        sendCounts_[r] = static_cast<int>(routes[r].size());
        for (std::size_t p : routes[r]) {
            const ParticleRecord& q = local[p];
            sendIndex_.push_back(p);
            sendBuf.insert(sendBuf.end(), q.position.begin(), q.position.end());
            sendBuf.insert(sendBuf.end(), q.velocity.begin(), q.velocity.end());
            sendBuf.push_back(q.radius);
            sendBuf.push_back(q.density);
            sendBuf.push_back(static_cast<double>(q.tag));  // exact below 2^53
        }
    }

    MPI_Alltoall(sendCounts_.data(), 1, MPI_INT, recvCounts_.data(), 1, MPI_INT, comm_);
    const int nRecv = std::accumulate(recvCounts_.begin(), recvCounts_.end(), 0);
    std::vector<double> recvBuf(static_cast<std::size_t>(nRecv) * doublesPerRecord);
    const auto sc = scaled(sendCounts_, doublesPerRecord);
    const auto rc = scaled(recvCounts_, doublesPerRecord);
    const auto sd = displacements(sc), rd = displacements(rc);
    MPI_Alltoallv(sendBuf.data(), sc.data(), sd.data(), MPI_DOUBLE,
                  recvBuf.data(), rc.data(), rd.data(), MPI_DOUBLE, comm_);

    std::vector<ParticleRecord> out(nRecv);
    for (int k = 0; k < nRecv; ++k) {
        const double* b = &recvBuf[static_cast<std::size_t>(k) * doublesPerRecord];
        out[k].position = {b[0], b[1], b[2]};
        out[k].velocity = {b[3], b[4], b[5]};
        out[k].radius = b[6];
        out[k].density = b[7];
        out[k].tag = static_cast<std::int64_t>(b[8]);
    }
    return out;
}

std::vector<double> ParticleExchange::gather(
    const std::vector<double>& perReceived, int width) const
{
    const int nRecv = std::accumulate(recvCounts_.begin(), recvCounts_.end(), 0);
    if (width < 1 || perReceived.size() != static_cast<std::size_t>(nRecv) * width) {
        throw std::invalid_argument(
            "ParticleExchange::gather: " + std::to_string(perReceived.size())
            + " numbers given for " + std::to_string(nRecv) + " received particles x "
            + std::to_string(width));
    }
    // Reverse routes: what we received we send back, and vice versa
    const auto sc = scaled(recvCounts_, width), rc = scaled(sendCounts_, width);
    const auto sd = displacements(sc), rd = displacements(rc);
    std::vector<double> recvBuf(width * sendIndex_.size());
    MPI_Alltoallv(perReceived.data(), sc.data(), sd.data(), MPI_DOUBLE,
                  recvBuf.data(), rc.data(), rd.data(), MPI_DOUBLE, comm_);

    std::vector<double> out(nLocal_ * width, 0.0);
    for (std::size_t k = 0; k < sendIndex_.size(); ++k) {
        for (int i = 0; i < width; ++i) out[sendIndex_[k] * width + i] += recvBuf[k * width + i];
    }
    return out;
}

std::vector<double> ParticleExchange::scatter(
    const std::vector<double>& perLocal, int width) const
{
    if (width < 1 || perLocal.size() != nLocal_ * width) {
        throw std::invalid_argument(
            "ParticleExchange::scatter: " + std::to_string(perLocal.size())
            + " numbers given for " + std::to_string(nLocal_) + " local particles x "
            + std::to_string(width));
    }
    std::vector<double> sendBuf(width * sendIndex_.size());
    for (std::size_t k = 0; k < sendIndex_.size(); ++k) {
        for (int i = 0; i < width; ++i) sendBuf[k * width + i] = perLocal[sendIndex_[k] * width + i];
    }
    const int nRecv = std::accumulate(recvCounts_.begin(), recvCounts_.end(), 0);
    const auto sc = scaled(sendCounts_, width), rc = scaled(recvCounts_, width);
    const auto sd = displacements(sc), rd = displacements(rc);
    std::vector<double> out(static_cast<std::size_t>(nRecv) * width);
    MPI_Alltoallv(sendBuf.data(), sc.data(), sd.data(), MPI_DOUBLE,
                  out.data(), rc.data(), rd.data(), MPI_DOUBLE, comm_);
    return out;
}

std::vector<std::array<double, 3>> ParticleExchange::toDem(
    const std::vector<std::array<double, 3>>& forces) const
{
    std::vector<double> flat(3 * forces.size());
    for (std::size_t k = 0; k < forces.size(); ++k) {
        for (int i = 0; i < 3; ++i) flat[3 * k + i] = forces[k][i];
    }
    const auto summed = gather(flat, 3);
    std::vector<std::array<double, 3>> out(nLocal_);
    for (std::size_t p = 0; p < nLocal_; ++p) {
        out[p] = {summed[3 * p], summed[3 * p + 1], summed[3 * p + 2]};
    }
    return out;
}

}  // namespace bedflow::coupling

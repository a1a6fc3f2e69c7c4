// ParticleExchange under MPI (run on 1 and 2 ranks by ctest). The reference is
// a brute-force count: with CFD boxes splitting [0,1]^3 at x = 0.5 between
// the ranks, a particle must reach exactly the ranks whose box its sphere
// touches, and forces sent back must sum per particle over those ranks.
#include "bedflow/coupling/exchange/ParticleExchange.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <limits>
#include <string>

using namespace bedflow::coupling;

namespace {

struct Mpi {
    int rank = 0, size = 1;
    Mpi() { MPI_Comm_rank(MPI_COMM_WORLD, &rank); MPI_Comm_size(MPI_COMM_WORLD, &size); }
};

Box slab(int rank, int size)
{
    const double w = 1.0 / size;
    return Box{{rank * w, 0.0, 0.0}, {(rank + 1) * w, 1.0, 1.0}};
}

//- DEM particles of this rank: a deterministic set, different on each rank
//  (as if LIGGGHTS had split space along y instead of x)
std::vector<ParticleRecord> demParticles(int rank, int size)
{
    std::vector<ParticleRecord> p;
    for (int i = 0; i < 20; ++i) {
        const double x = (i + 0.5) / 20.0;
        const double y = (rank + 0.5) / size;
        p.push_back({{x, y, 0.5}, {0.1 * i, 0.0, -1.0}, 0.02, 1369.0,
                     static_cast<std::int64_t>(1000 * rank + i)});
    }
    return p;
}

}  // namespace

TEST(ParticleExchange, EachParticleReachesExactlyTheRanksItTouches)
{
    Mpi mpi;
    ParticleExchange ex(MPI_COMM_WORLD, slab(mpi.rank, mpi.size));
    const auto local = demParticles(mpi.rank, mpi.size);
    const auto received = ex.toCfd(local);
    EXPECT_TRUE(ex.outside().empty());

    // Brute force: count over all ranks' particles which touch my slab
    int expected = 0;
    for (int r = 0; r < mpi.size; ++r) {
        for (const auto& q : demParticles(r, mpi.size)) {
            expected += slab(mpi.rank, mpi.size).touches(q.position, q.radius) ? 1 : 0;
        }
    }
    EXPECT_EQ(static_cast<int>(received.size()), expected);
    for (const auto& q : received) {
        EXPECT_TRUE(slab(mpi.rank, mpi.size).touches(q.position, q.radius));
        EXPECT_DOUBLE_EQ(q.density, 1369.0);
        EXPECT_DOUBLE_EQ(q.velocity[2], -1.0);
        EXPECT_DOUBLE_EQ(q.velocity[0], 0.1 * (q.tag % 1000));
    }

    // Each CFD rank answers with its own rank + 1 along x and the tag along
    // y: summed on the DEM side, x must be the sum over touched ranks.
    std::vector<std::array<double, 3>> forces;
    for (const auto& q : received) {
        forces.push_back({mpi.rank + 1.0, static_cast<double>(q.tag), 0.0});
    }
    const auto back = ex.toDem(forces);
    ASSERT_EQ(back.size(), local.size());
    for (std::size_t i = 0; i < local.size(); ++i) {
        double sumRanks = 0.0;
        int touched = 0;
        for (int r = 0; r < mpi.size; ++r) {
            if (slab(r, mpi.size).touches(local[i].position, local[i].radius)) {
                sumRanks += r + 1.0;
                ++touched;
            }
        }
        EXPECT_DOUBLE_EQ(back[i][0], sumRanks) << "particle " << local[i].tag;
        EXPECT_DOUBLE_EQ(back[i][1], touched * static_cast<double>(local[i].tag));
    }
}

TEST(ParticleExchange, ScatterDeliversToEveryCopyAndReachWidensRoutes)
{
    Mpi mpi;
    ParticleExchange ex(MPI_COMM_WORLD, slab(mpi.rank, mpi.size));
    const auto local = demParticles(mpi.rank, mpi.size);
    // reach 0.3: a particle at x touches every slab within 0.3 of it
    const auto received = ex.toCfd(local, 0.3);
    std::vector<double> perLocal;
    for (const auto& q : local) {
        perLocal.push_back(static_cast<double>(q.tag));
        perLocal.push_back(q.position[0]);
    }
    const auto got = ex.scatter(perLocal, 2);
    ASSERT_EQ(got.size(), 2 * received.size());
    int expected = 0;
    for (int r = 0; r < mpi.size; ++r) {
        for (const auto& q : demParticles(r, mpi.size)) {
            expected += slab(mpi.rank, mpi.size).touches(q.position, 0.3) ? 1 : 0;
        }
    }
    EXPECT_EQ(static_cast<int>(received.size()), expected);
    for (std::size_t k = 0; k < received.size(); ++k) {
        EXPECT_DOUBLE_EQ(got[2 * k], static_cast<double>(received[k].tag));
        EXPECT_DOUBLE_EQ(got[2 * k + 1], received[k].position[0]);
    }
    EXPECT_THROW(ex.scatter(std::vector<double>(perLocal.size() + 1), 2), std::invalid_argument);
}

TEST(ParticleExchange, ParticlesOutsideEveryBoxAreReported)
{
    Mpi mpi;
    ParticleExchange ex(MPI_COMM_WORLD, slab(mpi.rank, mpi.size));
    std::vector<ParticleRecord> local{{{2.0, 0.5, 0.5}, {0, 0, 0}, 0.01, 1000.0, 7},
                                      {{0.2, 0.5, 0.5}, {0, 0, 0}, 0.01, 1000.0, 8}};
    ex.toCfd(local);
    ASSERT_EQ(ex.outside().size(), 1u);
    EXPECT_EQ(ex.outside()[0], 0u);
}

TEST(ParticleExchange, WrongForceCountIsAnError)
{
    Mpi mpi;
    ParticleExchange ex(MPI_COMM_WORLD, slab(mpi.rank, mpi.size));
    const auto received = ex.toCfd(demParticles(mpi.rank, mpi.size));
    std::vector<std::array<double, 3>> forces(received.size() + 1);
    EXPECT_THROW(ex.toDem(forces), std::invalid_argument);
}

TEST(ParticleExchange, CountsBeyondMpiIntAreAnErrorNotAWrapRound)
{
    // MPI counts are int: 3.6e8 copies x 6 numbers would wrap to a
    // negative count. The limit is 2^31 - 1 numbers on one rank, in total
    const int big = std::numeric_limits<int>::max() / 6;   // 357,913,941
    std::vector<int> counts{big, 0}, scaled, displ;
    scaledCountsAndDisplacements(counts, 6, scaled, displ);   // at the limit: fine
    EXPECT_EQ(scaled[0], 6 * big);
    EXPECT_EQ(displ[1], 6 * big);
    counts = {big + 1, 0};
    EXPECT_THROW(scaledCountsAndDisplacements(counts, 6, scaled, displ), std::overflow_error);
    // each count fits, their sum does not
    counts = {big, big};
    try {
        scaledCountsAndDisplacements(counts, 6, scaled, displ);
        ADD_FAILURE() << "no error for a total of 2 x 6 x " << big;
    } catch (const std::overflow_error& e) {
        EXPECT_NE(std::string(e.what()).find("rank 1"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("more ranks"), std::string::npos) << e.what();
    }
}

TEST(ParticleExchange, ReusedBuffersFollowTheParticleCountAndTagsStayExact)
{
    // The coupling calls the filling forms every CFD step with the same
    // vectors: a step with fewer particles must not leave the last step's
    // records behind, and tags (sent as raw bytes) must survive above 2^53,
    // where a double would round them
    Mpi mpi;
    ParticleExchange ex(MPI_COMM_WORLD, slab(mpi.rank, mpi.size));
    std::vector<ParticleRecord> received;
    std::vector<double> perLocal, perReceived;
    std::vector<std::array<double, 3>> back;
    for (int n : {20, 7, 20}) {
        auto local = demParticles(mpi.rank, mpi.size);
        local.resize(n);
        const std::int64_t big = (std::int64_t{1} << 53) + 1;
        for (auto& q : local) q.tag += big;
        ex.toCfd(local, 0.0, received);
        ASSERT_EQ(received.size(), ex.nReceived());
        int expected = 0;
        for (int r = 0; r < mpi.size; ++r) {
            auto theirs = demParticles(r, mpi.size);
            theirs.resize(n);
            for (const auto& q : theirs) {
                expected += slab(mpi.rank, mpi.size).touches(q.position, q.radius) ? 1 : 0;
            }
        }
        EXPECT_EQ(static_cast<int>(received.size()), expected) << n << " particles per rank";
        for (const auto& q : received) {
            EXPECT_GE(q.tag, big);
            EXPECT_LT((q.tag - big) % 1000, n);
            EXPECT_DOUBLE_EQ(q.velocity[0], 0.1 * ((q.tag - big) % 1000));
        }
        // scatter then gather: each particle gets back its value times the
        // number of CFD ranks holding a copy
        perLocal.clear();
        for (const auto& q : local) perLocal.push_back(static_cast<double>(q.tag - big));
        ex.scatter(perLocal, 1, perReceived);
        ASSERT_EQ(perReceived.size(), received.size());
        for (std::size_t k = 0; k < received.size(); ++k) {
            EXPECT_EQ(perReceived[k], static_cast<double>(received[k].tag - big));
        }
        std::vector<double> summed;
        ex.gather(perReceived, 1, summed);
        std::vector<std::array<double, 3>> forces(received.size(), {1.0, 2.0, 3.0});
        ex.toDem(forces, back);
        ASSERT_EQ(summed.size(), local.size());
        ASSERT_EQ(back.size(), local.size());
        for (std::size_t i = 0; i < local.size(); ++i) {
            int copies = 0;
            for (int r = 0; r < mpi.size; ++r) {
                copies += slab(r, mpi.size).touches(local[i].position, local[i].radius) ? 1 : 0;
            }
            EXPECT_EQ(summed[i], copies * perLocal[i]);
            EXPECT_EQ(back[i][0], copies * 1.0);
            EXPECT_EQ(back[i][2], copies * 3.0);
        }
    }
}

int main(int argc, char** argv)
{
    MPI_Init(&argc, &argv);
    ::testing::InitGoogleTest(&argc, argv);
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    if (rank != 0) {
        // one report, from rank 0; the others still fail the run on error
        delete ::testing::UnitTest::GetInstance()->listeners().Release(
            ::testing::UnitTest::GetInstance()->listeners().default_result_printer());
    }
    const int rc = RUN_ALL_TESTS();
    int worst = rc;
    MPI_Allreduce(&rc, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    MPI_Finalize();
    return worst;
}

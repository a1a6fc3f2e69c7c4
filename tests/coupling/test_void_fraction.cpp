// Void-fraction sub-points: the shares must conserve the particle volume
// exactly, the points must lie inside the sphere, and their volume-weighted
// second moment must match the solid sphere's, <r^2> = 3/5 R^2 (the moment
// of inertia of a uniform ball; a point set that misses it would smear
// volume too far out or keep it too central). Tolerance on the moment 3 %:
// 2 shells resolve r^2 to that order.
#include "bedflow/coupling/voidFraction/SubPoints.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace bedflow::coupling;

TEST(VoidFraction, SharesSumToOneAndPointsInside)
{
    for (auto model : {VoidFractionModel::centre, VoidFractionModel::divided}) {
        double sum = 0.0, r2 = 0.0;
        std::array<double, 3> centroid{0, 0, 0};
        for (const auto& p : subPoints(model)) {
            const double rr = p.offset[0] * p.offset[0] + p.offset[1] * p.offset[1]
                            + p.offset[2] * p.offset[2];
            EXPECT_LT(rr, 1.0);
            sum += p.share;
            r2 += p.share * rr;
            for (int i = 0; i < 3; ++i) centroid[i] += p.share * p.offset[i];
        }
        EXPECT_NEAR(sum, 1.0, 1e-14);
        for (double c : centroid) EXPECT_NEAR(c, 0.0, 1e-14);
        if (model == VoidFractionModel::divided) {
            EXPECT_NEAR(r2 / 0.6, 1.0, 0.03);
        }
    }
}

TEST(VoidFraction, UnknownModelNamesValidOnes)
{
    EXPECT_THROW(voidFractionModelFromName("center"), std::invalid_argument);
    try {
        voidFractionModelFromName("center");
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "Unknown voidFraction type center. Valid types are: centre, divided");
    }
}

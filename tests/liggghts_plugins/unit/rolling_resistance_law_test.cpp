// Unit tests of the rolling-resistance law (liggghts_plugins/contact/rolling_resistance_law.h).
// References: sphere-sphere and sphere-plane intersection geometry worked by
// hand (Pythagoras on the lens), and M_r = 3/8 alpha r_c |F_n| of the spec (1.1).
#include "contact/rolling_resistance_law.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{

using namespace bedflow::contact;

TEST(RollingResistanceLaw, EqualSpheresMeetOnTheMidPlane)
{
    // r = 1, overlap 0.2: centres 1.8 apart, the circle 0.9 from each centre
    EXPECT_NEAR(contactCircleRadius(1.0, 1.0, 0.2), std::sqrt(1.0 - 0.81), 1e-14);
}

TEST(RollingResistanceLaw, UnequalSpheresAreSymmetricInOrder)
{
    const double a = contactCircleRadius(0.5, 2.0, 0.01);
    const double b = contactCircleRadius(2.0, 0.5, 0.01);
    EXPECT_NEAR(a, b, 1e-13);  // round-off of the two evaluation orders
    // small overlaps: r_c^2 ~ 2 R* delta with R* = r_i r_j / (r_i + r_j)
    EXPECT_NEAR(a * a / (2.0 * 0.4 * 0.01), 1.0, 0.01);
}

TEST(RollingResistanceLaw, PlaneWallIsTheLargeSphereLimit)
{
    EXPECT_NEAR(contactCircleRadius(1.0, 0.0, 0.1), std::sqrt(1.0 - 0.81), 1e-14);
    EXPECT_NEAR(contactCircleRadius(1.0, 1e6, 0.1), contactCircleRadius(1.0, 0.0, 0.1), 1e-6);
    EXPECT_EQ(contactCircleRadius(1.0, 0.0, 0.0), 0.0);
    EXPECT_EQ(contactCircleRadius(1.0, 1.0, -0.1), 0.0);
}

TEST(RollingResistanceLaw, TorqueIsThreeEighthsAlphaRcAbsFn)
{
    EXPECT_DOUBLE_EQ(rollingResistanceTorque(0.7, 2e-5, 3e-4), 0.375 * 0.7 * 2e-5 * 3e-4);
    EXPECT_DOUBLE_EQ(rollingResistanceTorque(0.7, 2e-5, -3e-4), rollingResistanceTorque(0.7, 2e-5, 3e-4));
    EXPECT_EQ(rollingResistanceTorque(0.0, 2e-5, 3e-4), 0.0);
}

}  // namespace

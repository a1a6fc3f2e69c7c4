// Unit tests of the sphere-slice volume used by the hold-up measurements
// (liggghts_plugins/measure/sphere_slice.h).  References: whole sphere
// 4/3 pi r^3, hemisphere, spherical cap pi h^2 (3r - h)/3.
#include "measure/sphere_slice.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{

using bedflow::measure::sphereSliceVolume;

TEST(SphereSlice, WholeHalfAndCap)
{
    const double r = 0.002, zc = 0.01;
    EXPECT_NEAR(sphereSliceVolume(zc, r, 0.0, 1.0), 4.0 / 3.0 * M_PI * r * r * r, 1e-22);
    EXPECT_NEAR(sphereSliceVolume(zc, r, zc, 1.0), 2.0 / 3.0 * M_PI * r * r * r, 1e-22);
    const double h = 0.0005;  // cap below zc - r + h
    EXPECT_NEAR(sphereSliceVolume(zc, r, -1.0, zc - r + h), M_PI * h * h * (3 * r - h) / 3.0, 1e-22);
    EXPECT_EQ(sphereSliceVolume(zc, r, zc + r, zc + 2 * r), 0.0);
}

TEST(SphereSlice, BandsAddUpToTheSphere)
{
    const double r = 0.001, zc = 0.0123;
    double sum = 0.0;
    for (int k = 0; k < 10; ++k) sum += sphereSliceVolume(zc, r, 0.0105 + 0.0004 * k, 0.0105 + 0.0004 * (k + 1));
    EXPECT_NEAR(sum, 4.0 / 3.0 * M_PI * r * r * r, 1e-21);
}

}  // namespace

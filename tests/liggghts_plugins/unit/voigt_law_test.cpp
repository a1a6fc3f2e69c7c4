// Unit tests of the pure voigt law (liggghts_plugins/contact/voigt_law.h).
//
// Reference: a direct numerical integration (RK4, 2e5 steps per contact) of
// m* u'' = -F_n(u, u') with the force function under test, from u = 0,
// u' = v0 until the force ends the contact.  Its own error is ~1e-10, so the
// closed forms (restitution, duration, peak overlap) must match it to 1e-7
// relative.  Spot values come from the spec (physics-and-cases.md 1.1).
#include "contact/voigt_law.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{

using namespace bedflow::contact;

struct Outcome
{
    double restitution;
    double duration;
    double peakOverlap;
};

Outcome integrateImpact(double K, double e, double meff, bool tension, double v0)
{
    const double eta = voigtDampingCoefficient(K, e, meff);
    const double dt = voigtContactDuration(K, e, meff) / 2.0e5;
    auto accel = [&](double u, double v) {
        return -voigtNormalForce(K, eta, u, v, tension).total / meff;
    };
    double u = 0.0, v = v0, t = 0.0, peak = 0.0;
    for (;;)
    {
        const double k1u = v, k1v = accel(u, v);
        const double k2u = v + 0.5 * dt * k1v, k2v = accel(u + 0.5 * dt * k1u, v + 0.5 * dt * k1v);
        const double k3u = v + 0.5 * dt * k2v, k3v = accel(u + 0.5 * dt * k2u, v + 0.5 * dt * k2v);
        const double k4u = v + dt * k3v, k4v = accel(u + dt * k3u, v + dt * k3v);
        const double uNew = u + dt / 6.0 * (k1u + 2 * k2u + 2 * k3u + k4u);
        const double vNew = v + dt / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
        peak = std::max(peak, uNew);
        const double forceNew = voigtNormalForce(K, eta, uNew, vNew, true).total;
        // contact ends at u = 0 (tension) or at F = 0 (no tension); locate
        // the crossing inside the step by linear interpolation
        const double gOld = tension ? u : voigtNormalForce(K, eta, u, v, true).total;
        const double gNew = tension ? uNew : forceNew;
        if (t > 0.0 && gNew <= 0.0)
        {
            const double s = gOld / (gOld - gNew);
            return {-(v + s * (vNew - v)) / v0, t + s * dt, peak};
        }
        u = uNew;
        v = vNew;
        t += dt;
    }
}

const double glassMass = 2450.0 * M_PI / 6.0 * std::pow(0.0025, 3);  // 2.5 mm glass sphere [kg]

TEST(VoigtLaw, DampingRatioOfKnownRestitutions)
{
    EXPECT_DOUBLE_EQ(voigtDampingRatio(1.0), 0.0);
    // zeta = ln 2 / sqrt(pi^2 + ln^2 2) = 0.215453...
    EXPECT_NEAR(voigtDampingRatio(0.5), std::log(2.0) / std::sqrt(M_PI * M_PI + std::log(2.0) * std::log(2.0)), 1e-15);
    EXPECT_NEAR(voigtDampingRatio(0.5), 0.2154537, 1e-7);
}

TEST(VoigtLaw, ForceSplitsIntoSpringAndDashpot)
{
    const VoigtNormalForce f = voigtNormalForce(4000.0, 0.3, 1e-5, -0.5, true);
    EXPECT_DOUBLE_EQ(f.elastic, 0.04);
    EXPECT_DOUBLE_EQ(f.damping, -0.15);
    EXPECT_DOUBLE_EQ(f.total, 0.04 - 0.15);
    const VoigtNormalForce clipped = voigtNormalForce(4000.0, 0.3, 1e-5, -0.5, false);
    EXPECT_DOUBLE_EQ(clipped.total, 0.0);
    EXPECT_DOUBLE_EQ(clipped.elastic, 0.04);
    const VoigtNormalForce repulsive = voigtNormalForce(4000.0, 0.3, 1e-5, 0.5, false);
    EXPECT_DOUBLE_EQ(repulsive.total, 0.04 + 0.15);
}

class VoigtImpact : public ::testing::TestWithParam<double>
{};

TEST_P(VoigtImpact, WithTensionGivesExactlyEAndPiOverOmegaD)
{
    const double e = GetParam();
    const Outcome o = integrateImpact(100.0, e, glassMass, true, 1.0);
    EXPECT_NEAR(o.restitution / e, 1.0, 1e-7);
    EXPECT_NEAR(o.duration / voigtContactDuration(100.0, e, glassMass), 1.0, 1e-7);
    EXPECT_NEAR(o.peakOverlap / voigtPeakOverlap(100.0, e, glassMass, 1.0), 1.0, 1e-7);
}

TEST_P(VoigtImpact, WithoutTensionMatchesItsClosedForm)
{
    const double e = GetParam();
    const Outcome o = integrateImpact(100.0, e, glassMass, false, 1.0);
    const NoTensionImpact exact = voigtNoTensionImpact(100.0, e, glassMass);
    EXPECT_NEAR(o.restitution / exact.restitution, 1.0, 1e-7);
    EXPECT_NEAR(o.duration / exact.duration, 1.0, 1e-7);
    EXPECT_GE(exact.restitution, e);
    EXPECT_LE(exact.duration, voigtContactDuration(100.0, e, glassMass));
    EXPECT_DOUBLE_EQ(voigtImpactDuration(100.0, e, glassMass, false), exact.duration);
}

INSTANTIATE_TEST_SUITE_P(StudyRestitutions, VoigtImpact, ::testing::Values(0.1, 0.5, 0.92, 0.95, 0.999));

TEST(VoigtLaw, NoTensionRaisesLowRestitutionAsTheSpecSays)
{
    // spec 1.1: "about 0.25 for a set e of 0.1"
    const double e = voigtNoTensionImpact(4000.0, 0.1, 1e-6).restitution;
    EXPECT_NEAR(e, 0.25, 0.02);
}

TEST(VoigtLaw, DurationIndependentOfImpactSpeedAndScalesWithMass)
{
    const double t1 = voigtContactDuration(4000.0, 0.5, 1e-6);
    const double t4 = voigtContactDuration(4000.0, 0.5, 4e-6);
    EXPECT_NEAR(t4 / t1, 2.0, 1e-12);
    // elastic limit: pi sqrt(m/K)
    EXPECT_NEAR(voigtContactDuration(4000.0, 1.0, 1e-6), M_PI * std::sqrt(1e-6 / 4000.0), 1e-18);
}

TEST(VoigtLaw, StudyFinesContactIsOneStepLong)
{
    // spec 5: 0.388 mm fine (rho 1369) against the fixed bed, K = 4000, e = 0.5:
    // "about 1.04e-5 s", i.e. one step of the study's dt = 1e-5.
    const double m = 1369.0 * M_PI / 6.0 * std::pow(0.000388, 3);
    EXPECT_NEAR(voigtContactDuration(4000.0, 0.5, m), 1.04e-5, 0.02e-5);
}

}  // namespace

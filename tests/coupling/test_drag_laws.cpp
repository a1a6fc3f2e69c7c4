// Drag laws against independent references:
//  - Stokes' law F = 3 pi mu d U (Stokes 1851) in the creeping, dilute limit;
//  - the single-sphere force (1/2) C_D rho (pi d^2/4) U^2 with C_D of
//    Schiller & Naumann evaluated by hand at Re = 100 (C_D = 1.0917);
//  - Ergun's pressure gradient dp/dz = 150 mu (1-eps)^2 U/(eps^3 d^2)
//    + 1.75 rho (1-eps) U^2/(eps^3 d) (Ergun 1952), summed over the
//    particles of a unit bed volume at superficial velocity U (interstitial
//    slip U/eps).
#include "bedflow/coupling/drag/DragLaw.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace bedflow::coupling;

namespace {
const DragLawRegistry& laws() { return DragLawRegistry::builtIn(); }
constexpr double mu = 1.8e-5, rho = 1.2;  // air, spec section 2
}

TEST(DragLaws, DiluteCreepingLimitIsStokes)
{
    // Re = 1.2 * 1e-4 * 1e-4 / 1.8e-5 = 6.7e-4: Schiller-Naumann's correction
    // 0.15 Re^0.687 is 1005e-6, so Stokes holds within 0.11 %; tolerance 0.2 %.
    const DragInput in{1.0, 1e-4, 1e-4, rho, mu};
    const double stokes = 3.0 * M_PI * mu * in.diameter * in.slipSpeed;
    for (const char* name : {"SchillerNaumann", "WenYu", "Gidaspow"}) {
        const double f = laws().create(name)->forceMagnitude(in);
        EXPECT_NEAR(f / stokes, 1.0, 2e-3) << name;
    }
}

TEST(DragLaws, SingleSphereAtRe100MatchesHandValue)
{
    // d = 1 mm, Re = 100 -> U = 100 mu / (rho d) = 1.5 m/s.
    // C_D = 24/100 (1 + 0.15 * 100^0.687) = 0.24 * (1 + 0.15 * 23.659) = 1.09173
    // (hand value, 5 digits; tolerance 1e-4 covers the rounding).
    const DragInput in{1.0, 1.5, 1e-3, rho, mu};
    ASSERT_NEAR(particleReynolds(in), 100.0, 1e-9);
    const double cd = 1.09173;
    const double expected = 0.5 * cd * rho * M_PI * 1e-6 / 4.0 * 1.5 * 1.5;
    const double f = laws().create("SchillerNaumann")->forceMagnitude(in);
    EXPECT_NEAR(f / expected, 1.0, 1e-4);
}

TEST(DragLaws, ErgunBedPressureGradient)
{
    // 4.48 mm beads, porosity 0.40, superficial 0.88 m/s (tutorial ergun).
    const double d = 4.48e-3, eps = 0.40, Us = 0.88;
    const DragInput in{eps, Us / eps, d, rho, mu};
    const double vp = M_PI * d * d * d / 6.0;
    const double particlesPerVolume = (1.0 - eps) / vp;
    const double dragPerVolume =
        laws().create("Ergun")->forceMagnitude(in) * particlesPerVolume;
    const double ergun =
        150.0 * mu * (1 - eps) * (1 - eps) * Us / (eps * eps * eps * d * d)
      + 1.75 * rho * (1 - eps) * Us * Us / (eps * eps * eps * d);
    // In the alpha_f grad p form the drag balances alpha_f dp/dz.
    EXPECT_NEAR(dragPerVolume / (eps * ergun), 1.0, 1e-12);
}

TEST(DragLaws, GidaspowSwitchesAtPoint8)
{
    const auto g = laws().create("Gidaspow");
    const DragInput dense{0.79, 0.5, 5e-4, rho, mu};
    const DragInput dilute{0.81, 0.5, 5e-4, rho, mu};
    EXPECT_DOUBLE_EQ(g->beta(dense), laws().create("Ergun")->beta(dense));
    EXPECT_DOUBLE_EQ(g->beta(dilute), laws().create("WenYu")->beta(dilute));
}

TEST(DragLaws, UnknownNameListsValidOnes)
{
    try {
        laws().create("Gidaspov");
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("Unknown drag law type Gidaspov"), std::string::npos) << msg;
        EXPECT_NE(msg.find("Ergun, Gidaspow, SchillerNaumann, WenYu"), std::string::npos) << msg;
    }
}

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
constexpr double mu = 1.8e-5, rho = 1.2;  // air, as in the study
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
        EXPECT_NE(msg.find("Beetstra, DiFelice, Ergun, Gidaspow, GidaspowBlended, KochHill, SchillerNaumann, WenYu"),
                  std::string::npos) << msg;
    }
}

// ---------------------------------------------------------------- dense laws
// References:
//  - creeping dilute limit: Stokes' law (every law must reduce to it);
//  - creeping dense limit: Carman-Kozeny, dp/dz = 180 mu phi^2 U/(eps^3 d^2)
//    (Carman 1937), which Koch-Hill reproduces exactly for phi >= 0.4 and
//    Beetstra within 1 % at phi = 0.6 (its Stokes-flow fit);
//  - Di Felice at alpha_f = 1: a single sphere with Dallavalle's
//    C_D = (0.63 + 4.8/sqrt(Re))^2, evaluated by hand at Re = 100
//    (C_D = 1.2321).

TEST(DenseDragLaws, CreepingDiluteLimitIsStokes)
{
    const DragInput in{1.0 - 1e-9, 1e-6, 1e-4, rho, mu};  // Re = 6.7e-6
    const double stokes = 3.0 * M_PI * mu * in.diameter * in.slipSpeed;
    for (const char* name : {"KochHill", "Beetstra"}) {
        const double f = laws().create(name)->forceMagnitude(in);
        EXPECT_NEAR(f / stokes, 1.0, 2e-3) << name;
    }
    // The arctan blend keeps a weight 1/2 - arctan(52.5)/pi = 0.6 % on Ergun
    // at alpha_f = 1, whose creeping beta vanishes there: 0.994 of Stokes.
    const double f = laws().create("GidaspowBlended")->forceMagnitude(in);
    EXPECT_NEAR(f / stokes, 1.0 - (0.5 - std::atan(52.5) / M_PI), 2e-3);
}

TEST(DenseDragLaws, CreepingDenseLimitIsCarmanKozeny)
{
    const double eps = 0.4, d = 1e-3, Us = 1e-6;  // Re_s ~ 7e-5
    const DragInput in{eps, Us / eps, d, rho, mu};
    const double vp = M_PI * d * d * d / 6.0;
    const double carman = 180.0 * mu * (1 - eps) * (1 - eps) * Us / (eps * eps * eps * d * d);
    for (const auto& [name, tol] : {std::pair{"KochHill", 1e-6}, std::pair{"Beetstra", 1e-2}}) {
        // drag per bed volume balances alpha_f dp/dz
        const double drag = laws().create(name)->forceMagnitude(in) * (1 - eps) / vp;
        EXPECT_NEAR(drag / (eps * carman), 1.0, tol) << name;
    }
}

TEST(DenseDragLaws, DiFeliceSingleSphereIsDallavalle)
{
    const DragInput in{1.0, 1.5, 1e-3, rho, mu};  // Re = 100
    const double cdDallavalle = 1.2321;  // (0.63 + 4.8/sqrt(100))^2 = 1.11^2
    const double expected = 0.5 * cdDallavalle * rho * M_PI * 1e-6 / 4.0 * 1.5 * 1.5;
    EXPECT_NEAR(laws().create("DiFelice")->forceMagnitude(in) / expected, 1.0, 1e-9);
}

TEST(DragLaws, BetaAtZeroSlipIsTheLimitOfVanishingSlip)
{
    // beta stays finite as the slip vanishes (the force beta V U goes to 0);
    // the advisor's response time m_p / C_p of particles at rest needs it
    for (const std::string& name : laws().names()) {
        const auto law = laws().create(name);
        for (double af : {0.4, 0.7, 0.9, 1.0}) {
            const double zero = law->beta(DragInput{af, 0.0, 5e-4, rho, mu});
            const double tiny = law->beta(DragInput{af, 1e-9, 5e-4, rho, mu});
            if (af < 1.0) {   // (Ergun's beta is 0 without particles)
                EXPECT_GT(zero, 0.0) << name << " at alpha_f " << af;
            }
            EXPECT_NEAR(zero, tiny, 1e-4 * tiny + 1e-3) << name << " at alpha_f " << af;  // beta ~ 1e2-1e5
        }
    }
}

TEST(DenseDragLaws, BlendedGidaspowIsContinuousAndMatchesEachSideAwayFromTheSwitch)
{
    const auto blended = laws().create("GidaspowBlended");
    const auto ergun = laws().create("Ergun");
    const auto wenYu = laws().create("WenYu");
    auto at = [](double af) { return DragInput{af, 0.5, 5e-4, rho, mu}; };
    // no jump across 0.8: neighbouring values within 1 % of each other
    EXPECT_NEAR(blended->beta(at(0.8001)) / blended->beta(at(0.7999)), 1.0, 1e-2);
    EXPECT_NEAR(blended->beta(at(0.4)) / ergun->beta(at(0.4)), 1.0, 1e-2);
    EXPECT_NEAR(blended->beta(at(0.99)) / wenYu->beta(at(0.99)), 1.0, 1e-2);
}

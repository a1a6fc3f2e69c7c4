// Unit tests of the time-step advisor's maths (liggghts_plugins/advisor/time_step_advice.h).
// References: the spec's derived numbers (physics-and-cases.md, sections 4
// and 5) and re-evaluation of the advice at the stiffness it proposes.
#include "advisor/time_step_advice.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{

using namespace bedflow::advisor;

const double fineMass = 1369.0 * M_PI / 6.0 * std::pow(0.000388, 3);  // study's 0.388 mm fine [kg]

TEST(TimeStepAdvice, RefusesTheStudysSetting)
{
    // fine against the frozen bed: m* = m_fine; spec 5: t_c about 1.04e-5 s
    const ContactPair pair{4000.0, 0.5, fineMass, 0.000388, true};
    const Advice a = advise(pair, Limits{1e-5, 3.5, 20.0, 0.05});
    EXPECT_NEAR(a.duration, 1.04e-5, 0.02e-5);
    EXPECT_NEAR(a.stepsPerContact, 1.04, 0.02);
    EXPECT_FALSE(a.stepsOk);
    // spec 4: "a step near 5e-7 for a 0.388 mm fine against the bed"
    EXPECT_NEAR(a.maxTimeStep, 5.2e-7, 0.1e-7);
    // spec 4: at K = 4000 a fine hitting at 3.5 m/s overlaps ~3 % (v sqrt(m/K), e -> 1);
    // with e = 0.5 the damping lowers the peak
    EXPECT_LT(a.overlapFraction, 0.03);
    EXPECT_GT(a.overlapFraction, 0.015);
    EXPECT_TRUE(a.overlapOk);
}

TEST(TimeStepAdvice, TwoFinesNeedAShorterStep)
{
    // spec 4: "3.7e-7 between two fines"
    const ContactPair pair{4000.0, 0.5, fineMass / 2.0, 0.000388, true};
    EXPECT_NEAR(advise(pair, Limits{1e-5, 3.5, 20.0, 0.05}).maxTimeStep, 3.7e-7, 0.05e-7);
}

TEST(TimeStepAdvice, ProposedStiffnessRangeIsExactlyAtTheLimits)
{
    const ContactPair pair{4000.0, 0.5, fineMass, 0.000388, true};
    const Limits limits{1e-6, 3.5, 20.0, 0.05};
    const Advice a = advise(pair, limits);
    ContactPair atMax = pair;
    atMax.stiffness = a.maxStiffness;
    EXPECT_NEAR(advise(atMax, limits).stepsPerContact, 20.0, 1e-9);
    ContactPair atMin = pair;
    atMin.stiffness = a.minStiffness;
    EXPECT_NEAR(advise(atMin, limits).overlapFraction, 0.05, 1e-12);
}

TEST(TimeStepAdvice, NoTensionCountsTheShorterContact)
{
    const ContactPair withTension{100.0, 0.1, 2e-5, 0.0025, true};
    ContactPair without = withTension;
    without.allowTension = false;
    const Limits limits{1e-5, 1.0, 20.0, 0.05};
    EXPECT_LT(advise(without, limits).duration, 0.7 * advise(withTension, limits).duration);
}

TEST(TimeStepAdvice, SoftSpringOverlapAsTheSpecSays)
{
    // spec 3: with K = 100 the impact overlap of the 2.5 mm glass drop
    // (from 60 mm: 1.085 m/s) is about 19 % of the fine's diameter
    const double m = 2450.0 * M_PI / 6.0 * std::pow(0.0025, 3);
    const ContactPair pair{100.0, 0.92, m, 0.0025, true};
    const Advice a = advise(pair, Limits{1e-6, std::sqrt(2 * 9.81 * 0.06), 20.0, 0.05});
    EXPECT_NEAR(a.overlapFraction, 0.19, 0.01);
    EXPECT_FALSE(a.overlapOk);
    EXPECT_TRUE(a.stepsOk);
}

}  // namespace

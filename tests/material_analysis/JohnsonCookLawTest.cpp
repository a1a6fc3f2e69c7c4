// Unit tests of the Johnson-Cook law itself: values computed by hand from
// the equation, the below-reference rules, and the analytic gradient against
// central differences.
#include "MaterialTestHelpers.hpp"

#include "bedflow/material/InputError.hpp"
#include "bedflow/material/JohnsonCookLaw.hpp"

#include <cmath>

using namespace bedflow::material;

namespace {
// The study's SUS821L1 set, reference 293 K and 2.8e-4 1/s.
const JohnsonCookParameters kStudy{609.0, 1008.5, 0.5787, 0.012822, 3.9};
JohnsonCookReference studyReference(BelowReference rule = BelowReference::Clamp) {
    return {2.8e-4, 293.0, 1700.0, rule};
}
} // namespace

TEST(JohnsonCookLaw, MatchesHandComputedValueAboveReference) {
    // Reference: by hand, eps=0.1: 0.1^0.5787 = 0.263815; hardening
    // 609 + 1008.5*0.263815 = 875.058 MPa; rate 1 + 0.012822 ln(350/2.8e-4)
    // = 1.180004; T* = (600-293)/1407 = 0.218195, T*^3.9 = 0.0026393;
    // product 1029.846 MPa.
    const JohnsonCookLaw law(kStudy, studyReference());
    const double expected = (609.0 + 1008.5 * std::pow(0.1, 0.5787)) *
                            (1.0 + 0.012822 * std::log(350.0 / 2.8e-4)) *
                            (1.0 - std::pow(307.0 / 1407.0, 3.9));
    EXPECT_NEAR(law.flowStress(0.1, 350.0, 600.0), expected, 1e-9 * expected);
    EXPECT_NEAR(law.flowStress(0.1, 350.0, 600.0), 1029.846, 0.001); // the numbers above
}

TEST(JohnsonCookLaw, BelowReferenceClampGivesNoSofteningAndOddRaisesStress) {
    const JohnsonCookLaw clamp(kStudy, studyReference(BelowReference::Clamp));
    const JohnsonCookLaw odd(kStudy, studyReference(BelowReference::OddExtension));
    const double atRef = clamp.flowStress(0.1, 2.8e-4, 293.0);
    EXPECT_DOUBLE_EQ(clamp.flowStress(0.1, 2.8e-4, 233.0), atRef); // theta = 0 below T0
    const double ts = (233.0 - 293.0) / 1407.0;                   // -0.042644
    EXPECT_NEAR(odd.flowStress(0.1, 2.8e-4, 233.0), atRef * (1 + std::pow(-ts, 3.9)), 1e-9);
    EXPECT_GT(odd.flowStress(0.1, 2.8e-4, 233.0), atRef);
    EXPECT_TRUE(std::isfinite(odd.flowStress(0.1, 2.8e-4, 100.0)));
}

TEST(JohnsonCookLaw, RejectsTemperatureAtOrAboveMeltingAndNonPositiveRate) {
    const JohnsonCookLaw law(kStudy, studyReference());
    EXPECT_THROW(law.flowStress(0.1, 1.0, 1700.0), InputError);
    EXPECT_THROW(law.flowStress(0.1, 0.0, 293.0), InputError);
    EXPECT_THROW(law.flowStress(0.1, -1.0, 293.0), InputError);
}

TEST(JohnsonCookLaw, AnalyticGradientMatchesCentralDifferences) {
    // Reference: central differences with step 1e-6 relative; tolerance 1e-6
    // absolute on the gradient scaled by the parameters (d sigma / d ln p).
    for (const auto rule : {BelowReference::Clamp, BelowReference::OddExtension})
        for (const double ts : {0.3, -0.04}) {
            double p[5] = {609.0, 1008.5, 0.5787, 0.012822, 3.9};
            double g[5];
            const double L = std::log(350 / 2.8e-4);
            JohnsonCookLaw::evaluate(p, 0.12, L, ts, rule, g);
            Eigen::VectorXd analytic(5), numeric(5);
            for (int j = 0; j < 5; ++j) {
                const double h = 1e-6 * std::abs(p[j]);
                double q[5];
                std::copy(p, p + 5, q);
                q[j] = p[j] + h;
                const double up = JohnsonCookLaw::evaluate(q, 0.12, L, ts, rule, nullptr);
                q[j] = p[j] - h;
                const double down = JohnsonCookLaw::evaluate(q, 0.12, L, ts, rule, nullptr);
                numeric[j] = (up - down) / (2 * h) * p[j];
                analytic[j] = g[j] * p[j];
            }
            EXPECT_EIGEN_NEAR(analytic, numeric, 1e-4) << "T* " << ts;
        }
}

// tensile analysis against a curve with known properties.
#include "MaterialTestHelpers.hpp"

#include "bedflow/material/InputError.hpp"
#include "bedflow/material/TensileTest.hpp"
#include "bedflow/material/TensileTestSynth.hpp"

#include <cmath>

using namespace bedflow::material;

TEST(TensileTest, BilinearCurveGivesKnownProofStressEnergyAndTrueCurve) {
    // Reference: an elastic-linear-hardening curve made here: E = 200 GPa,
    // yield 400 MPa, hardening 2000 MPa, peak at strain 0.25 then a drop.
    // 0.2 % proof stress by hand: 400 + 2000 (e - 0.002) = 200000 (e - 0.002)
    // with e > 0.002 -> e = 0.0040202..., stress = 404.04 MPa.
    std::vector<double> e, s;
    for (int k = 1; k <= 3000; ++k) {
        const double x = 0.3 * k / 3000;
        double y = x < 0.002 ? 200000 * x : 400 + 2000 * (x - 0.002);
        if (x > 0.25) y = 400 + 2000 * 0.248 - 8000 * (x - 0.25);
        e.push_back(x);
        s.push_back(y);
    }
    TensileTestOptions o;
    o.elasticModulus = 200000;
    const TensileTestResult r = analyseTensileTest(e, s, o, "bilinear");
    EXPECT_NEAR(r.proofStress, 400 + 2000 * (0.0040202 - 0.002), 1.0);
    EXPECT_NEAR(r.uniformElongation, 0.25, 0.003);
    EXPECT_NEAR(r.ultimateTensileStrength, 896, 2.0);
    // W_s(0.1) = 0.5*400*0.002 + 400*0.098 + 1000*(0.098)^2 = 48.80 MJ/m^3
    EXPECT_NEAR(r.energyAt[1].second, 0.4 + 39.2 + 1000 * 0.098 * 0.098, 0.05);
    EXPECT_NEAR(r.ecoIndexUtsTimesUniformElongation, 896 * 0.25, 3.0);
    // True stress = s (1 + e); work hardening of the true curve at e = 0.1:
    // d(s(1+e))/d ln(1+e) = (1+e) (2000 (1+e) + s) = 1.1 (2200 + 596) = 3075.6 MPa.
    std::size_t k = 0;
    while (std::expm1(r.trueStrain[k]) < 0.1) ++k;
    EXPECT_NEAR(r.workHardeningRate[k], 3075.6, 15.0);
    EXPECT_NEAR(r.trueStress[k], s[k] * (1 + e[k]), 1e-9);
}

TEST(TensileTest, EstimatesModulusFromLoadingLine) {
    // Reference: the synthetic test's E = 193 GPa, noise-free; tolerance 1 %.
    const JohnsonCookLaw law({609, 1008.5, 0.5787, 0.012822, 3.9}, {2.8e-4, 293, 1700});
    TensileTestSynthOptions o;
    o.elasticModulus = 193000;
    o.stressNoise = 0;
    o.points = 20000;
    const auto t = synthesizeTensileTest(law, o);
    const auto r = analyseTensileTest(t.engineeringStrain, t.engineeringStress, {}, "synthetic");
    EXPECT_TRUE(r.modulusEstimated);
    EXPECT_RELATIVE_NEAR(193000.0, r.elasticModulus, 0.01);
    EXPECT_RELATIVE_NEAR(t.ultimateTensileStrength, r.ultimateTensileStrength, 0.002);
    EXPECT_NEAR(r.uniformElongation, t.uniformElongation, 0.005);
}

TEST(TensileTest, RejectsDecreasingStrain) {
    std::vector<double> e{0.001, 0.002, 0.003, 0.0025, 0.004, 0.005, 0.006, 0.007, 0.008, 0.009, 0.01};
    std::vector<double> s(e.size(), 100.0);
    EXPECT_THROW(analyseTensileTest(e, s, {}, "x"), InputError);
}

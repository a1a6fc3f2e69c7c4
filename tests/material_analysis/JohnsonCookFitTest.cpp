// Recovery tests of jc-fit's library core on synthetic data.
//
// Data: synthesizeTensileTest (isothermal tensile test of a known law, 2000
// points, Gaussian stress noise 1 % relative, seeds listed) -> analyseTensileTest
// (engineering -> true -> plastic up to uniform elongation) -> fitJohnsonCook.
// References: published Johnson-Cook sets, G.R. Johnson & W.H. Cook (1983),
// Proc. 7th Int. Symp. on Ballistics, Table 1 (4340 steel, OFHC copper), and
// the study's SUS821L1 set. Tolerances are the required bars:
// A, B within 3 %, n within 5 %, C, m within 10 %.
#include "MaterialTestHelpers.hpp"

#include "bedflow/material/JohnsonCookFit.hpp"
#include "bedflow/material/ModifiedJohnsonCook.hpp"
#include "bedflow/material/TensileTest.hpp"
#include "bedflow/material/TensileTestSynth.hpp"

#include <algorithm>
#include <cmath>

using namespace bedflow::material;

namespace {

std::vector<FlowCurve> synthesizeCurves(const JohnsonCookLaw& law, const std::vector<double>& rates,
                                        const std::vector<double>& temperatures, double noise,
                                        double modulus = 200000.0) {
    std::vector<FlowCurve> curves;
    unsigned seed = 100;
    for (double T : temperatures)
        for (double rate : rates) {
            TensileTestSynthOptions o;
            o.strainRate = rate;
            o.temperature = T;
            o.stressNoise = noise;
            o.elasticModulus = modulus;
            o.points = 2000;
            o.seed = ++seed;
            const SyntheticTensileTest t = synthesizeTensileTest(law, o);
            TensileTestOptions a;
            a.elasticModulus = modulus;
            const TensileTestResult r = analyseTensileTest(t.engineeringStrain, t.engineeringStress, a, "synthetic");
            curves.push_back({"T" + std::to_string(T) + "_rate" + std::to_string(rate), rate, T,
                              r.plasticStrain, r.trueStress, {}});
        }
    return curves;
}

void expectRecovered(const JohnsonCookParameters& truth, const JohnsonCookFitResult& fit, bool mToo) {
    EXPECT_RELATIVE_NEAR(truth.A, fit.parameters.A, 0.03);
    EXPECT_RELATIVE_NEAR(truth.B, fit.parameters.B, 0.03);
    EXPECT_RELATIVE_NEAR(truth.n, fit.parameters.n, 0.05);
    EXPECT_RELATIVE_NEAR(truth.C, fit.parameters.C, 0.10);
    if (mToo) {
        EXPECT_RELATIVE_NEAR(truth.m, fit.parameters.m, 0.10);
    }
    EXPECT_EQ(fit.summary.status, FitStatus::Converged) << fit.summary.message;
}

} // namespace

TEST(JohnsonCookFit, Recovers4340SteelFromRatesAndTemperaturesAboveReference) {
    // 4340 steel: A=792 MPa, B=510 MPa, n=0.26, C=0.014, m=1.03, Tm=1793 K,
    // reference 294 K and 1 1/s (Johnson & Cook 1983).
    const JohnsonCookParameters truth{792.0, 510.0, 0.26, 0.014, 1.03};
    const JohnsonCookReference ref{1.0, 294.0, 1793.0, BelowReference::Clamp};
    const auto curves = synthesizeCurves(JohnsonCookLaw(truth, ref), {1.0, 100.0, 3000.0},
                                         {294.0, 500.0, 700.0, 900.0}, 0.01);
    const JohnsonCookFitResult fit = fitJohnsonCook(curves, ref);
    expectRecovered(truth, fit, true);
    EXPECT_TRUE(fit.unidentifiable.empty());
    for (const auto& c : fit.curves) EXPECT_LT(c.relativeError, 0.015) << c.name; // 1 % noise -> ~0.8 %
    // The true value lies inside the reported 95 % interval of m (a check that
    // the covariance is not absurdly small).
    EXPECT_LT(fit.estimates[4].lower95, truth.m * 1.1);
    EXPECT_GT(fit.estimates[4].upper95, truth.m * 0.9);
}

TEST(JohnsonCookFit, RecoversOfhcCopperWithOddExtensionAvailable) {
    // OFHC copper: A=90 MPa, B=292 MPa, n=0.31, C=0.025, m=1.09, Tm=1356 K,
    // reference 294 K and 1 1/s (Johnson & Cook 1983). One condition below
    // T0 (250 K) with the odd extension, to exercise T* < 0 in the fit.
    const JohnsonCookParameters truth{90.0, 292.0, 0.31, 0.025, 1.09};
    const JohnsonCookReference ref{1.0, 294.0, 1356.0, BelowReference::OddExtension};
    const auto curves = synthesizeCurves(JohnsonCookLaw(truth, ref), {1.0, 50.0, 2000.0},
                                         {250.0, 294.0, 500.0, 700.0}, 0.01, 124000.0);
    const JohnsonCookFitResult fit = fitJohnsonCook(curves, ref);
    expectRecovered(truth, fit, true);
}

TEST(JohnsonCookFit, StudyLawAtStudyConditionsRecoversABnCAndReportsMUnidentifiable) {
    // The study's SUS821L1 law (A=609, B=1008.5, n=0.5787, C=0.012822, m=3.9)
    // at its 8 conditions: 293/273/253/233 K x 2.8e-4 1/s (1 mm/min on the
    // 60 mm gauge length) and 350 1/s; reference rate 2.8e-4 1/s in both the
    // synthesis and the fit; Tm = 1700 K. All T <= T0, |T*| <= 0.043: m carries
    // no information and must come back as unidentifiable (held, not fitted).
    const JohnsonCookParameters truth{609.0, 1008.5, 0.5787, 0.012822, 3.9};
    const JohnsonCookReference ref{2.8e-4, 293.0, 1700.0, BelowReference::Clamp};
    const auto curves = synthesizeCurves(JohnsonCookLaw(truth, ref), {2.8e-4, 350.0},
                                         {293.0, 273.0, 253.0, 233.0}, 0.01);
    const JohnsonCookFitResult fit = fitJohnsonCook(curves, ref);
    expectRecovered(truth, fit, false);
    ASSERT_EQ(fit.unidentifiable.size(), 1u);
    EXPECT_EQ(fit.unidentifiable.front(), "m");
    EXPECT_TRUE(fit.estimates[4].held);
    EXPECT_FALSE(fit.estimates[4].identifiable);

    // Same data with the odd extension: m is still not determined (|T*|^m < 5e-6).
    JohnsonCookReference odd = ref;
    odd.belowReference = BelowReference::OddExtension;
    const JohnsonCookFitResult fitOdd = fitJohnsonCook(curves, odd);
    EXPECT_NE(std::find(fitOdd.unidentifiable.begin(), fitOdd.unidentifiable.end(), "m"),
              fitOdd.unidentifiable.end());
}

TEST(JohnsonCookFit, SingleRateLeavesCHeldAndSaysSo) {
    // 4340 steel (reference as above) at one rate, three temperatures: C has
    // no information (its Jacobian column is zero) and must be held and
    // named; m is still determined by the temperatures (10 %, the bar).
    const JohnsonCookParameters truth{792.0, 510.0, 0.26, 0.014, 1.03};
    const JohnsonCookReference ref{1.0, 294.0, 1793.0, BelowReference::Clamp};
    const auto curves = synthesizeCurves(JohnsonCookLaw(truth, ref), {1.0}, {294.0, 600.0, 900.0}, 0.01);
    const JohnsonCookFitResult fit = fitJohnsonCook(curves, ref);
    EXPECT_NE(std::find(fit.unidentifiable.begin(), fit.unidentifiable.end(), "C"), fit.unidentifiable.end());
    EXPECT_TRUE(fit.estimates[3].held);
    EXPECT_RELATIVE_NEAR(truth.m, fit.parameters.m, 0.10);
}

TEST(ModifiedJohnsonCookFit, ReproducesCurvesOfAnOriginalLawWithinNoise) {
    // An original J-C law is a modified one with X1 = X2 = X3 = 0 (after the
    // C, m factors); the modified fit must reproduce each curve to about the
    // noise level (1 % noise -> mean |relative error| ~ 0.8 %; bound 1.2 %)
    // and find A0, B0, n0 near A, B, n (3 %, 3 %, 5 %).
    const JohnsonCookParameters truth{609.0, 1008.5, 0.5787, 0.012822, 3.9};
    const JohnsonCookReference ref{2.8e-4, 293.0, 1700.0, BelowReference::Clamp};
    const auto curves = synthesizeCurves(JohnsonCookLaw(truth, ref), {2.8e-4, 350.0},
                                         {293.0, 273.0, 253.0, 233.0}, 0.01);
    const JohnsonCookFitResult original = fitJohnsonCook(curves, ref);
    const ModifiedJohnsonCookFitResult mod = fitModifiedJohnsonCook(curves, ref, original);
    for (const auto& c : mod.curves) EXPECT_LT(c.relativeError, 0.012) << c.name;
    EXPECT_RELATIVE_NEAR(truth.A, mod.parameters.A[0], 0.03);
    EXPECT_RELATIVE_NEAR(truth.B, mod.parameters.B[0], 0.03);
    EXPECT_RELATIVE_NEAR(truth.n, mod.parameters.n[0], 0.05);
    EXPECT_FALSE(mod.parameters.mIdentifiable);
}

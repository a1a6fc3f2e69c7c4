// Johnson-Cook intervals under specimen-to-specimen scatter: the cluster
// bootstrap against the truth over 20 seeds.
//
// Data: a known law (Johnson & Cook's 4340 steel, A = 792 MPa, B = 510 MPa,
// n = 0.26, C = 0.014, m = 1.03; epsdot0 = 1 1/s, T0 = 293 K, Tm = 1793 K),
// 3 specimens per condition, each specimen's curve scaled by (1 + 0.01 z)
// (1 % scatter) plus 0.2 % point noise, 40 points from plastic strain 0.01 to
// 0.2. Criteria (stated before the run, from the requirement): the 95 %
// intervals cover the truth at least 17 times in 20 for every parameter, and
// their mean relative width is below 30 % for C and m, on 3 rates x 4
// temperatures spanning 307 K; over a 60 K range, m is covered or reported
// unidentifiable at least 17 times in 20. The residual-based (asymptotic)
// intervals are printed beside them, not judged. The modified model's 12
// coefficients, fitted to the same (original-law) data, have true values
// A0 = A, B0 = B, n0 = n and 0 for the rest; the same 17-of-20 bar.
#include "bedflow/material/JohnsonCookFit.hpp"
#include "bedflow/material/ModifiedJohnsonCook.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

using namespace bedflow::material;

namespace {

const double truth[5] = {792.0, 510.0, 0.26, 0.014, 1.03};
const JohnsonCookReference reference{1.0, 293.0, 1793.0, BelowReference::Clamp};

std::vector<FlowCurve> specimens(unsigned seed, const std::vector<double>& temperatures) {
    std::mt19937 random(seed);
    std::normal_distribution<double> z(0.0, 1.0);
    std::vector<FlowCurve> curves;
    for (double T : temperatures)
        for (double rate : {1.0, 100.0, 1000.0})
            for (int s = 0; s < 3; ++s) {
                FlowCurve c;
                c.name = "T" + std::to_string(static_cast<int>(T)) + "_r" + std::to_string(static_cast<int>(rate)) +
                         "_s" + std::to_string(s);
                c.strainRate = rate;
                c.temperature = T;
                const double specimen = 1.0 + 0.01 * z(random);
                for (int k = 0; k < 40; ++k) {
                    const double e = 0.01 + 0.19 * k / 39.0;
                    const double sigma = JohnsonCookLaw::evaluate(truth, e, reference.logRate(rate),
                                                                  reference.homologous(T), reference.belowReference,
                                                                  nullptr);
                    c.plasticStrain.push_back(e);
                    c.trueStress.push_back(sigma * specimen * (1.0 + 0.002 * z(random)));
                }
                curves.push_back(std::move(c));
            }
    return curves;
}

struct Tally {
    int bootstrapCovered[5] = {}, asymptoticCovered[5] = {}, mCoveredOrUnidentifiable = 0;
    double width[5] = {};
};

Tally run(const std::vector<double>& temperatures) {
    Tally t;
    for (unsigned seed = 1; seed <= 20; ++seed) {
        const auto curves = specimens(seed, temperatures);
        JohnsonCookFitOptions o;
        o.minPlasticStrain = 0.005;
        const JohnsonCookFitResult fit = fitJohnsonCook(curves, reference, o);
        const JohnsonCookBootstrap b = bootstrapJohnsonCook(curves, reference, o, fit, {200, seed});
        EXPECT_TRUE(b.possible);
        for (int j = 0; j < 5; ++j) {
            const auto& iv = b.intervals[j];
            const auto& e = fit.estimates[j];
            if (!iv.held && iv.lower95 <= truth[j] && truth[j] <= iv.upper95) ++t.bootstrapCovered[j];
            if (!e.held && e.lower95 <= truth[j] && truth[j] <= e.upper95) ++t.asymptoticCovered[j];
            t.width[j] += (iv.upper95 - iv.lower95) / truth[j] / 20;
        }
        const auto& m = b.intervals[4];
        if (m.held || !m.identifiable || (m.lower95 <= truth[4] && truth[4] <= m.upper95)) ++t.mCoveredOrUnidentifiable;
    }
    for (int j = 0; j < 5; ++j)
        std::cout << JohnsonCookParameters::names[j] << ": bootstrap covers " << t.bootstrapCovered[j]
                  << "/20 (mean relative width " << t.width[j] << "), asymptotic covers " << t.asymptoticCovered[j]
                  << "/20\n";
    return t;
}

} // namespace

TEST(JohnsonCookBootstrap, IntervalsCoverTheTruthUnderSpecimenScatter) {
    const Tally t = run({293.0, 400.0, 500.0, 600.0});
    for (int j = 0; j < 5; ++j)
        EXPECT_GE(t.bootstrapCovered[j], 17) << JohnsonCookParameters::names[j];
    EXPECT_LT(t.width[3], 0.30) << "C";
    EXPECT_LT(t.width[4], 0.30) << "m";
}

TEST(JohnsonCookBootstrap, NarrowTemperatureRangeLeavesMCoveredOrUnidentifiable) {
    const Tally t = run({293.0, 313.0, 333.0, 353.0});
    EXPECT_GE(t.mCoveredOrUnidentifiable, 17);
}

TEST(JohnsonCookBootstrap, OneCurvePerConditionCannotEstimateScatter) {
    auto curves = specimens(1, {293.0, 400.0});
    std::vector<FlowCurve> single;
    for (std::size_t i = 0; i < curves.size(); i += 3) single.push_back(curves[i]);
    const JohnsonCookFitResult fit = fitJohnsonCook(single, reference);
    const JohnsonCookBootstrap b = bootstrapJohnsonCook(single, reference, {}, fit);
    EXPECT_FALSE(b.possible);
    EXPECT_NE(b.reason.find("one curve per test condition"), std::string::npos);
}

TEST(JohnsonCookBootstrap, ModifiedModelCoefficientIntervalsCoverTheTruth) {
    const double t[12] = {truth[0], 0, 0, 0, truth[1], 0, 0, 0, truth[2], 0, 0, 0};
    int covered[12] = {};
    for (unsigned seed = 1; seed <= 20; ++seed) {
        const auto curves = specimens(seed, {293.0, 400.0, 500.0, 600.0});
        JohnsonCookFitOptions o;
        o.minPlasticStrain = 0.005;
        const JohnsonCookFitResult fit = fitJohnsonCook(curves, reference, o);
        const ModifiedJohnsonCookFitResult mod = fitModifiedJohnsonCook(curves, reference, fit, o);
        auto coefficients = [](const ModifiedJohnsonCookParameters& p) {
            std::vector<double> v;
            for (const auto* a : {&p.A, &p.B, &p.n}) v.insert(v.end(), a->begin(), a->end());
            return v;
        };
        const JohnsonCookFitOptions held = resampleOptions(o, fit);
        const ClusterBootstrap b = clusterBootstrap(
            curves, coefficients(mod.parameters),
            [&](const std::vector<FlowCurve>& sample) -> std::optional<std::vector<double>> {
                const JohnsonCookFitResult orig = fitJohnsonCook(sample, reference, held);
                return coefficients(fitModifiedJohnsonCook(sample, reference, orig, held).parameters);
            },
            {200, seed}, o.maxRelativeStandardError);
        for (int j = 0; j < 12; ++j)
            if (b.intervals[j].lower95 <= t[j] && t[j] <= b.intervals[j].upper95) ++covered[j];
    }
    const char* names[12] = {"A0", "A1", "A2", "A3", "B0", "B1", "B2", "B3", "n0", "n1", "n2", "n3"};
    for (int j = 0; j < 12; ++j) {
        std::cout << names[j] << ": bootstrap covers " << covered[j] << "/20\n";
        EXPECT_GE(covered[j], 17) << names[j];
    }
}

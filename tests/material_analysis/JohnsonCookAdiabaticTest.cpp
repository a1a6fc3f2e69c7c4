// Taylor-Quinney heating before the Johnson-Cook fit. Data made independently
// of applyTaylorQuinney: the law integrated in steps of 1e-4 in plastic strain
// from zero, heating dT = beta sigma d eps_p / (rho c) (beta 0.9, rho 7830,
// c 477, Johnson & Cook's 4340 steel) at 100 and 1000 1/s, isothermal at
// 1 1/s; 293, 400, 500 and 600 K; no noise. Tolerances (set before the run):
// 2 % on A, B, n and 5 % on C and m - the fit's heating starts at the first
// point (plastic strain 0.01), about 2 K late.
#include "bedflow/material/JohnsonCookFit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace bedflow::material;

namespace {

const double truth[5] = {792.0, 510.0, 0.26, 0.014, 1.03};
const JohnsonCookReference reference{1.0, 293.0, 1793.0, BelowReference::Clamp};
const double beta = 0.9, rho = 7830.0, heatCapacity = 477.0;

FlowCurve curve(double rate, double T0, bool adiabatic) {
    FlowCurve c;
    c.name = std::to_string(static_cast<int>(rate)) + "_" + std::to_string(static_cast<int>(T0));
    c.strainRate = rate;
    c.temperature = T0;
    double T = T0, next = 0.01;
    for (int i = 0; i <= 2000; ++i) {
        const double e = 1e-4 * i;
        const double s = JohnsonCookLaw::evaluate(truth, e, reference.logRate(rate), reference.homologous(T),
                                                  reference.belowReference, nullptr);
        if (e >= next - 1e-12) {
            c.plasticStrain.push_back(e);
            c.trueStress.push_back(s);
            next += 0.19 / 39;
        }
        if (adiabatic) T += beta * s * 1e6 * 1e-4 / (rho * heatCapacity);
    }
    return c;
}

std::vector<FlowCurve> tests(bool heatInFit) {
    std::vector<FlowCurve> out;
    for (double T : {293.0, 400.0, 500.0, 600.0})
        for (double rate : {1.0, 100.0, 1000.0}) {
            FlowCurve c = curve(rate, T, rate >= 10);
            if (heatInFit && rate >= 10) applyTaylorQuinney(c, beta, rho, heatCapacity);
            out.push_back(std::move(c));
        }
    return out;
}

} // namespace

TEST(JohnsonCookAdiabatic, TaylorQuinneyHeatingRecoversTheLaw) {
    const auto withHeat = fitJohnsonCook(tests(true), reference).parameters.asArray();
    const auto without = fitJohnsonCook(tests(false), reference).parameters.asArray();
    for (int j = 0; j < 5; ++j) {
        std::cout << JohnsonCookParameters::names[j] << ": with heating " << 100 * (withHeat[j] / truth[j] - 1)
                  << " %, isothermal fit " << 100 * (without[j] / truth[j] - 1) << " %\n";
        EXPECT_NEAR(withHeat[j] / truth[j], 1.0, j < 3 ? 0.02 : 0.05) << JohnsonCookParameters::names[j];
    }
}

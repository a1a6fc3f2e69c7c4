// Johnson-Cook fracture strain: what the data identify, against a known set
// (Johnson & Cook 1985, 4340 steel: D1 = 0.05, D2 = 3.44, D3 = -2.12,
// D4 = 0.002, D5 = 0.61; here D4 = 0.02 so that three rates decide it),
// epsdot0 = 1 1/s, T0 = 293 K, Tm = 1793 K; 3 specimens per condition with
// 1 % scatter. Criterion: every identified value within 3 of its reported
// standard errors of the truth (so the errors are judged too), and, for the
// bracket, within 5 % (what a user reads off).
#include "bedflow/material/JohnsonCookFracture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace bedflow::material;

namespace {

const double D[5] = {0.05, 3.44, -2.12, 0.02, 0.61};
const JohnsonCookReference reference{1.0, 293.0, 1793.0, BelowReference::Clamp};

double law(double eta, double rate, double T) {
    return (D[0] + D[1] * std::exp(D[2] * eta)) * (1 + D[3] * std::log(rate)) *
           (1 + D[4] * std::max(0.0, reference.homologous(T)));
}

std::vector<FailurePoint> tests(const std::vector<double>& triaxialities) {
    std::mt19937 random(5);
    std::normal_distribution<double> z(0.0, 0.01);
    std::vector<FailurePoint> out;
    for (double eta : triaxialities)
        for (double rate : {1.0, 100.0, 1000.0})
            for (double T : {293.0, 500.0, 700.0})
                for (int s = 0; s < 3; ++s) out.push_back({eta, rate, T, law(eta, rate, T) * (1 + z(random))});
    return out;
}

} // namespace

TEST(JohnsonCookFracture, UniaxialTensionCannotSeparateD1D2D3) {
    const JohnsonCookFractureFit f = fitJohnsonCookFracture(tests({1.0 / 3.0}), reference);
    for (int j = 0; j < 3; ++j) {
        EXPECT_FALSE(f.D[j].identifiable) << "D" << j + 1;
        EXPECT_NE(f.D[j].note.find("need at least 3 triaxialities"), std::string::npos) << f.D[j].note;
    }
    ASSERT_EQ(f.levels.size(), 1u);
    const double bracket = D[0] + D[1] * std::exp(D[2] / 3.0);
    EXPECT_NEAR(f.levels[0].bracket.value / bracket, 1.0, 0.05);
    EXPECT_NEAR(f.levels[0].bracket.value, bracket, 3 * f.levels[0].bracket.standardError);
    for (int j : {3, 4}) {
        EXPECT_TRUE(f.D[j].identifiable) << "D" << j + 1;
        EXPECT_NEAR(f.D[j].value, D[j], 3 * f.D[j].standardError) << "D" << j + 1;
    }
}

TEST(JohnsonCookFracture, FourTriaxialitiesIdentifyAllFive) {
    const JohnsonCookFractureFit f = fitJohnsonCookFracture(tests({1.0 / 3.0, 0.5, 0.8, 1.2}), reference);
    EXPECT_TRUE(f.levels.empty());
    for (int j = 0; j < 5; ++j) {
        EXPECT_TRUE(f.D[j].identifiable) << "D" << j + 1 << ": " << f.D[j].note;
        EXPECT_NEAR(f.D[j].value, D[j], 3 * f.D[j].standardError) << "D" << j + 1;
    }
}

TEST(JohnsonCookFracture, OneRateAndOneTemperatureHoldD4AndD5) {
    std::vector<FailurePoint> p;
    for (int s = 0; s < 4; ++s) p.push_back({1.0 / 3.0, 1.0, 293.0, 0.8 + 0.01 * s});
    const JohnsonCookFractureFit f = fitJohnsonCookFracture(p, reference);
    EXPECT_FALSE(f.D[3].identifiable);
    EXPECT_FALSE(f.D[4].identifiable);
    EXPECT_NE(f.D[3].note.find("one strain rate"), std::string::npos);
    ASSERT_EQ(f.levels.size(), 1u);
    EXPECT_NEAR(f.levels[0].bracket.value, 0.815, 0.01);
}

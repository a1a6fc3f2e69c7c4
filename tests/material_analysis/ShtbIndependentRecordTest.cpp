// SHTB reduction judged on records from a second, independent generator
// (LumpedShtbGenerator.hpp: finite-difference bars, a lumped specimen, a
// stress pulse instead of a striker), with rig files that are slightly wrong
// the way real ones are.
//
// References, all from the generator (not from the reduction):
// - equilibrium: its own face forces, low-passed at the reduction's 10 kHz,
//   give mean |1 - front/back| below 0.01 (equilibrated cases) or above 0.08
//   (the non-equilibrated ones) while the back force is above half its peak;
//   the reduction's verdict uses its default threshold 0.05.
// - stress: its specimen stress at the same instants; tolerance 2 % rms over
//   the plastic range (strain 0.03 to 90 % of the largest), the bar the
//   reduction is held to on the library's own records.
// Rig errors: wave speed 0.5 % off (the study quotes 5020 m/s for a bar with
// sqrt(E/rho) = 5000) and a gauge 5 mm off (a tape-measure error). The record
// cannot tell a near-gauge error from a slow specimen (ShtbReduction.hpp):
// there the verdict may be "undecided", never "not equilibrated".
#include "LumpedShtbGenerator.hpp"

#include "bedflow/material/BarSignal.hpp"
#include "bedflow/material/InputError.hpp"
#include "bedflow/material/ShtbReduction.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <tuple>
#include <string>

using namespace bedflow::material;
using bedflow::material::test::generateLumpedShtb;
using bedflow::material::test::LumpedRecord;
using bedflow::material::test::LumpedShtb;

namespace {

ShtbRig rigFor(const LumpedShtb& p) {
    ShtbRig rig = ShtbRig::study();
    rig.modulus = p.modulus;
    rig.density = p.density;
    rig.diameter = p.diameter;
    rig.waveSpeed = std::sqrt(p.modulus / p.density);
    rig.waveSpeedGiven = true;
    rig.gaugeLength = p.gaugeLength;
    rig.specimenWidth = 0.007;
    rig.specimenThickness = p.area / 0.007;
    rig.gauges = {{"gauge_0", BarSide::Input, p.farGauge, {}},
                  {"gauge_1", BarSide::Input, p.nearGauge, {}},
                  {"gauge_2", BarSide::Output, p.outputGauge, {}}};
    return rig;
}

std::map<std::string, std::vector<double>> gauges(const LumpedRecord& r) {
    return {{"gauge_0", r.far}, {"gauge_1", r.near}, {"gauge_2", r.output}};
}

double truthDeviation(const LumpedRecord& r, double sampling) {
    const std::vector<double> front = zeroPhaseLowPass(r.forceFront, 10e3, 1.0 / sampling);
    const std::vector<double> back = zeroPhaseLowPass(r.forceBack, 10e3, 1.0 / sampling);
    const double peak = *std::max_element(back.begin(), back.end());
    double sum = 0, count = 0;
    for (std::size_t k = 0; k < back.size(); ++k)
        if (back[k] >= 0.5 * peak) {
            sum += std::abs(1 - front[k] / back[k]);
            count += 1;
        }
    return sum / count;
}

// rms relative difference of the reduced back-face stress from the
// generator's specimen stress at the same instants, plastic range.
double stressError(const ShtbReductionResult& r, const LumpedRecord& truth, double sampling) {
    const double top = *std::max_element(truth.strain.begin(), truth.strain.end());
    double sum = 0;
    std::size_t count = 0;
    for (std::size_t k = 0; k < r.time.size(); ++k) {
        const std::size_t j = static_cast<std::size_t>(std::lround((r.time[k] - truth.time.front()) / sampling));
        if (j >= truth.time.size()) continue;
        if (truth.strain[j] < 0.03 || truth.strain[j] > 0.9 * top) continue;
        if (j > 0 && truth.strain[j] <= truth.strain[j - 1]) continue;
        const double ref = truth.stressBack[j] / 1e6;
        const double d = (r.stressBack[k] - ref) / ref;
        sum += d * d;
        ++count;
    }
    return count > 100 ? std::sqrt(sum / count) : INFINITY;
}

struct RigError {
    std::string what;
    std::function<void(ShtbRig&)> apply;
};

// Errors the record resolves (the verdict must stay right) and the ones it
// cannot (near gauge: equilibrated or undecided, never the wrong verdict).
const std::vector<RigError>& rigErrors() {
    static const std::vector<RigError> e{
        {"exact rig", [](ShtbRig&) {}},
        {"wave speed +0.5 %", [](ShtbRig& r) { r.waveSpeed *= 1.005; }},
        {"wave speed -0.5 %", [](ShtbRig& r) { r.waveSpeed *= 0.995; }},
        {"far gauge +5 mm", [](ShtbRig& r) { r.gauges[0].distance += 0.005; }},
        {"far gauge -5 mm", [](ShtbRig& r) { r.gauges[0].distance -= 0.005; }},
        {"output gauge +5 mm", [](ShtbRig& r) { r.gauges[2].distance += 0.005; }},
        {"wave speed +0.5 % and far gauge +5 mm", [](ShtbRig& r) { r.waveSpeed *= 1.005; r.gauges[0].distance += 0.005; }},
    };
    return e;
}

const std::vector<RigError>& ambiguousRigErrors() {
    static const std::vector<RigError> e{
        {"near gauge +5 mm", [](ShtbRig& r) { r.gauges[1].distance += 0.005; }},
        {"near gauge -5 mm", [](ShtbRig& r) { r.gauges[1].distance -= 0.005; }},
    };
    return e;
}

LumpedShtb noisy() {
    LumpedShtb p;
    p.noise = 0.003;
    p.offset = 0.02;
    p.seed = 11;
    return p;
}

} // namespace

TEST(ShtbIndependent, EquilibratedTestIsEquilibratedDespiteRigErrors) {
    const LumpedShtb p = noisy();
    const LumpedRecord rec = generateLumpedShtb(p);
    ASSERT_LT(truthDeviation(rec, p.sampling), 0.01) << "the generator's own faces should agree";
    for (const RigError& e : rigErrors()) {
        ShtbRig rig = rigFor(p);
        e.apply(rig);
        const ShtbReductionResult r = reduceShtb(rig, rec.time, gauges(rec), {}, "lumped");
        EXPECT_EQ(r.equilibrium, "equilibrated") << e.what << ": mean |1 - front/back| " << r.equilibriumMeanDeviation
                                                 << " (reflection's arrival), " << r.equilibriumBarOnlyDeviation
                                                 << " (bar's travel)";
        EXPECT_LT(stressError(r, rec, p.sampling), 0.02) << e.what;
        EXPECT_EQ(r.alignment, "record");
    }
    for (const RigError& e : ambiguousRigErrors()) {
        ShtbRig rig = rigFor(p);
        e.apply(rig);
        const ShtbReductionResult r = reduceShtb(rig, rec.time, gauges(rec), {}, "lumped");
        EXPECT_NE(r.equilibrium, "not equilibrated") << e.what;
        EXPECT_LT(stressError(r, rec, p.sampling), 0.02) << e.what;
    }
}

TEST(ShtbIndependent, RigAlignmentAloneMisjudgesTheSameTest) {
    // Why the alignment from the record exists: aligned with the rig file's
    // 0.5 %-off wave speed, the same equilibrated test looks unequilibrated.
    const LumpedShtb p = noisy();
    const LumpedRecord rec = generateLumpedShtb(p);
    ShtbRig rig = rigFor(p);
    ShtbReductionOptions o;
    o.alignment = Alignment::Rig;
    const ShtbReductionResult exact = reduceShtb(rig, rec.time, gauges(rec), o, "lumped");
    EXPECT_TRUE(exact.equilibrated) << exact.equilibriumMeanDeviation;
    rig.waveSpeed *= 1.005;
    const ShtbReductionResult off = reduceShtb(rig, rec.time, gauges(rec), o, "lumped");
    EXPECT_FALSE(off.equilibrated) << off.equilibriumMeanDeviation;
}

TEST(ShtbIndependent, RigDisagreementIsNamedInAWarning) {
    const LumpedShtb p = noisy();
    const LumpedRecord rec = generateLumpedShtb(p);
    ShtbRig rig = rigFor(p);
    const ShtbReductionResult exact = reduceShtb(rig, rec.time, gauges(rec), {}, "lumped");
    for (const auto& w : exact.warnings) ADD_FAILURE() << "exact rig warned: " << w;
    EXPECT_NEAR(exact.recordWaveSpeed, 5000.0, 5.0); // within 0.1 %
    rig.waveSpeed *= 1.005;
    const ShtbReductionResult off = reduceShtb(rig, rec.time, gauges(rec), {}, "lumped");
    ASSERT_FALSE(off.warnings.empty());
    EXPECT_NE(off.warnings.front().find("c is 49"), std::string::npos) << off.warnings.front();
    EXPECT_NEAR(off.recordWaveSpeed, 5000.0, 5.0);
}

TEST(ShtbIndependent, UnequilibratedTestsAreStillFlagged) {
    // A 10 % front/back mismatch throughout: "not equilibrated" whatever the
    // rig error. Heavy grips (mass x 100, the faces disagree by 0.10 in the
    // generator): the reflection comes late, as it would with a far gauge
    // 16 mm off, so aligned on its arrival the faces agree; the verdict must
    // then be "undecided", never "equilibrated".
    LumpedShtb leak = noisy();
    leak.frontExcess = 0.10;
    LumpedShtb heavy = noisy();
    heavy.massFactor = 100.0;
    for (const auto& [what, p, allowed] :
         {std::tuple{"10 % front/back mismatch", leak, std::string("not equilibrated")},
          std::tuple{"heavy grips", heavy, std::string("undecided or not equilibrated")}}) {
        const LumpedRecord rec = generateLumpedShtb(p);
        ASSERT_GT(truthDeviation(rec, p.sampling), 0.08) << what << ": the generator's faces should disagree";
        std::vector<RigError> all = rigErrors();
        all.insert(all.end(), ambiguousRigErrors().begin(), ambiguousRigErrors().end());
        for (const RigError& e : all) {
            ShtbRig rig = rigFor(p);
            e.apply(rig);
            const ShtbReductionResult r = reduceShtb(rig, rec.time, gauges(rec), {}, "lumped");
            EXPECT_NE(allowed.find(r.equilibrium), std::string::npos)
                << what << ", " << e.what << ": " << r.equilibrium << ", mean |1 - front/back| "
                << r.equilibriumMeanDeviation << " (reflection's arrival), " << r.equilibriumBarOnlyDeviation
                << " (bar's travel)";
            EXPECT_FALSE(r.equilibrated);
        }
    }
}

TEST(ShtbIndependent, TwentyPercentOffsetIsRemoved) {
    LumpedShtb p = noisy();
    p.offset = 0.20;
    const LumpedRecord rec = generateLumpedShtb(p);
    const ShtbReductionResult r = reduceShtb(rigFor(p), rec.time, gauges(rec), {}, "lumped");
    EXPECT_LT(stressError(r, rec, p.sampling), 0.02);
    const double top = *std::max_element(rec.strain.begin(), rec.strain.end());
    const double reduced = *std::max_element(r.strain.begin(), r.strain.end());
    EXPECT_NEAR(reduced, top, 0.02 * top);
    EXPECT_NEAR(r.gaugeOffset.at("gauge_0") / (p.offset * 1e-3), 1.0, 0.05);
}

namespace {

std::string refusal(const std::vector<double>& time, const std::map<std::string, std::vector<double>>& g,
                    const ShtbReductionOptions& o = {}) {
    try {
        reduceShtb(rigFor(LumpedShtb{}), time, g, o, "lumped.csv");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

std::map<std::string, std::vector<double>> scaled(const LumpedRecord& r, double f, int only = -1) {
    auto g = gauges(r);
    int i = 0;
    for (auto& [name, x] : g) {
        if (only < 0 || only == i)
            for (double& v : x) v *= f;
        ++i;
    }
    return g;
}

} // namespace

TEST(ShtbIndependent, RecordsWithoutAUsableTensilePulseAreRefused) {
    const LumpedShtb p = noisy();
    const LumpedRecord rec = generateLumpedShtb(p);
    EXPECT_NE(refusal(rec.time, scaled(rec, 0.0)).find("constant record"), std::string::npos);
    EXPECT_NE(refusal(rec.time, scaled(rec, -1.0)).find("--compression-positive"), std::string::npos);
    ShtbReductionOptions flipped;
    flipped.compressionPositive = true;
    EXPECT_EQ(refusal(rec.time, scaled(rec, -1.0), flipped), "");
    const std::string one = refusal(rec.time, scaled(rec, -1.0, 2));
    EXPECT_NE(one.find("column gauge_2: a compressive first pulse"), std::string::npos) << one;
    auto noiseOnly = gauges(rec);
    std::mt19937 random(3);
    std::normal_distribution<double> gauss(0.0, 1e-5);
    for (auto& [name, x] : noiseOnly)
        for (double& v : x) v = gauss(random);
    EXPECT_NE(refusal(rec.time, noiseOnly).find("times the noise"), std::string::npos);
}

TEST(ShtbIndependent, UnitMistakesAreNamedAndExtremesAccepted) {
    const LumpedShtb p = noisy();
    const LumpedRecord rec = generateLumpedShtb(p);
    const std::string micro = refusal(rec.time, scaled(rec, 1e6));
    EXPECT_NE(micro.find("looks like microstrain"), std::string::npos) << micro;
    EXPECT_NE(refusal(rec.time, scaled(rec, 100.0)).find("looks like percent"), std::string::npos);
    std::vector<double> us = rec.time;
    for (double& t : us) t *= 1e6;
    const std::string time = refusal(us, gauges(rec));
    EXPECT_NE(time.find("looks like microseconds"), std::string::npos) << time;
    ShtbReductionOptions trusting;
    trusting.unitChecks = false;
    EXPECT_EQ(refusal(rec.time, scaled(rec, 100.0), trusting), "");
    // Legitimate extremes: a bar strain of 0.009 (a maraging-steel bar near
    // its limit), and a slow 10 us sampling step.
    EXPECT_EQ(refusal(rec.time, scaled(rec, 9.0)), "");
    LumpedShtb slow = noisy();
    slow.sampling = 1e-5;
    const LumpedRecord coarse = generateLumpedShtb(slow);
    EXPECT_EQ(refusal(coarse.time, gauges(coarse)), "");
}

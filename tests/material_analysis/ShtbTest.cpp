// SHTB: synth (forward model) -> reduceShtb, judged against the true law.
//
// Record: ShtbSynth with the study's rig (gauges at 1.5 m and
// 0.5 m on the input bar, 0.5 m on the output bar, so incident and reflected
// pulses overlap at both input gauges: pulse 0.8 ms = 4 m, reflected arrives
// 2 d/c = 0.6 ms and 0.2 ms after the incident), Rayleigh-Love dispersion,
// specimen inertia (ring-up), 2 % zero offsets, 0.3 % noise, seed 7. The
// reduction runs without and with its (Pochhammer-Chree) dispersion correction.
// Law: the study's Johnson-Cook set (A=609 MPa, B=1008.5 MPa, n=0.5787,
// C=0.012822, m=3.9; epsdot0 = 2.8e-4 1/s, T0 = 293 K, Tm = 1700 K), 293 K.
// Reference: the law's engineering stress at the reduced engineering strain
// and the (smoothed) reduced strain rate. Tolerance: 2 % (the required bar)
// in the plastic range, strain 0.03 to 0.02 below the largest strain.
#include "MaterialTestHelpers.hpp"

#include "bedflow/material/BarSignal.hpp"
#include "bedflow/material/PochhammerChree.hpp"
#include "bedflow/material/ShtbReduction.hpp"
#include "bedflow/material/ShtbSynth.hpp"

#include <algorithm>
#include <cmath>

using namespace bedflow::material;

namespace {

SpecimenLaw studyLaw() {
    SpecimenLaw s;
    s.parameters = {609.0, 1008.5, 0.5787, 0.012822, 3.9};
    s.reference = {2.8e-4, 293.0, 1700.0, BelowReference::Clamp};
    s.elasticModulus = 200000.0;
    s.density = 7800.0;
    return s;
}

struct CurveError {
    double max = 0, rms = 0;
    std::size_t points = 0;
};

CurveError compareWithLaw(const ShtbReductionResult& r, const SpecimenLaw& law, double T,
                          const std::vector<double>& stress) {
    const double dt = r.time[1] - r.time[0];
    const std::vector<double> rate = zeroPhaseLowPass(r.strainRate, 20e3, 1.0 / dt);
    const double top = *std::max_element(r.strain.begin(), r.strain.end());
    CurveError e;
    double sum = 0;
    for (std::size_t k = 0; k < r.time.size(); ++k) {
        if (r.strain[k] < 0.03 || r.strain[k] > top - 0.02 || rate[k] <= 0) continue;
        if (k > 0 && r.strain[k] <= r.strain[k - 1]) continue; // unloading tail
        const double ref = lawEngineeringStress(law, r.strain[k], rate[k], T);
        const double d = std::abs(stress[k] - ref) / ref;
        e.max = std::max(e.max, d);
        sum += d * d;
        ++e.points;
    }
    e.rms = std::sqrt(sum / std::max<std::size_t>(1, e.points));
    return e;
}

} // namespace

TEST(Shtb, ReductionOfSynthRecordReproducesLawWithinTwoPercent) {
    const ShtbRig rig = ShtbRig::study();
    const SpecimenLaw law = studyLaw();
    ShtbSynthOptions o;
    o.seed = 7;
    const SyntheticShtbRecord rec = synthesizeShtb(rig, law, o);
    for (const bool correction : {false, true}) {
        ShtbReductionOptions ro;
        ro.dispersionCorrection = correction;
        const ShtbReductionResult r = reduceShtb(rig, rec.time, rec.gauges, ro, "synthetic");
        const CurveError back = compareWithLaw(r, law, o.temperature, r.stressBack);
        EXPECT_GT(back.points, 200u);
        EXPECT_LT(back.max, 0.02) << "back-face stress, dispersion correction " << correction << ", rms " << back.rms;
        EXPECT_TRUE(r.equilibrated) << r.equilibriumMeanDeviation;
        EXPECT_GT(r.meanPlasticStrainRate, 200.0);
        EXPECT_LT(r.meanPlasticStrainRate, 700.0);
        // The front-face and mean stresses are not checked against 2 %: on this
        // rig the specimen force is ~9 % of the bar force, so eps_I + eps_R is
        // a small difference of two separated waves and carries their noise
        // and dispersion error ten-fold (docs/material-analysis.md).
    }
}

TEST(Shtb, HeavySpecimenIsFlaggedAsNotEquilibrated) {
    // Same rig and law; specimen mass x 400 (a heavy grip): the specimen's
    // ends carry different forces for much of the pulse. Threshold: the
    // default mean |1 - front/back| of 0.05 (normal records give ~0.02, this
    // one ~0.25). The normal record above passes the same check, so this
    // test can fail both ways.
    const ShtbRig rig = ShtbRig::study();
    ShtbSynthOptions o;
    o.seed = 8;
    o.specimenMassFactor = 400.0;
    const SyntheticShtbRecord rec = synthesizeShtb(rig, studyLaw(), o);
    const ShtbReductionResult r = reduceShtb(rig, rec.time, rec.gauges, {}, "synthetic");
    EXPECT_FALSE(r.equilibrated) << r.equilibriumMeanDeviation;
    EXPECT_FALSE(r.warnings.empty());
}

TEST(Shtb, BridgeVoltageRoundTrip) {
    // Reference: quarter bridge V/(G Vex) = GF e / (4 + 2 GF e); half = GF e / 2.
    for (const BridgeType t : {BridgeType::Quarter, BridgeType::Half, BridgeType::Full}) {
        const Bridge b{t, 110.0, 10.0, 2.0};
        EXPECT_NEAR(b.strain(b.volts(1.2e-3)), 1.2e-3, 1e-12);
    }
    EXPECT_NEAR((Bridge{BridgeType::Half, 110.0, 10.0, 2.0}.volts(1e-3)), 110 * 1e-3 / 2 * 20, 1e-12);
}

TEST(Shtb, StudyConventionReportsReflectedMagnitudeAndSameStresses) {
    // The study writes the reflected wave as a magnitude; with that flag the
    // reflected column changes sign and nothing else changes (exactly).
    const ShtbRig rig = ShtbRig::study();
    ShtbSynthOptions o;
    o.seed = 9;
    const SyntheticShtbRecord rec = synthesizeShtb(rig, studyLaw(), o);
    ShtbReductionOptions study;
    study.convention = SignConvention::StudyMagnitude;
    const ShtbReductionResult a = reduceShtb(rig, rec.time, rec.gauges, {}, "synthetic");
    const ShtbReductionResult b = reduceShtb(rig, rec.time, rec.gauges, study, "synthetic");
    ASSERT_EQ(a.time.size(), b.time.size());
    const std::size_t k = a.time.size() / 2; // mid-pulse: reflected strain < 0 when signed
    EXPECT_LT(a.reflected[k], 0.0);
    EXPECT_DOUBLE_EQ(b.reflected[k], -a.reflected[k]);
    EXPECT_DOUBLE_EQ(b.stressMean[k], a.stressMean[k]);
    EXPECT_DOUBLE_EQ(b.strain.back(), a.strain.back());
}

TEST(PochhammerChree, FirstModeHasRayleighLimitsAndInverts) {
    // References: long waves, Rayleigh's correction c/c0 = 1 - nu^2 (k a)^2 / 4
    // (Graff, Wave Motion in Elastic Solids, eq. 8.2.19), within 1e-4 for
    // k a <= 0.2; short waves, the Rayleigh surface wave speed, Viktorov's
    // c_R/c2 = (0.862 + 1.14 nu)/(1 + nu), c2/c0 = 1/sqrt(2 (1 + nu)), within 0.5 %.
    const double nu = 0.29;
    const PochhammerChree mode(1.0, nu, 1.0);
    for (double ka : {0.05, 0.1, 0.2}) EXPECT_NEAR(mode.phaseVelocity(ka), 1 - nu * nu * ka * ka / 4, 1e-4);
    const double rayleigh = (0.862 + 1.14 * nu) / (1 + nu) / std::sqrt(2 * (1 + nu));
    EXPECT_RELATIVE_NEAR(rayleigh, mode.phaseVelocity(19.0), 0.005);
    for (double ka : {0.3, 1.0, 2.5, 6.0}) EXPECT_RELATIVE_NEAR(ka, mode.wavenumber(ka * mode.phaseVelocity(ka)), 1e-3);
    EXPECT_DOUBLE_EQ(mode.wavenumber(-2.0), -mode.wavenumber(2.0));
}

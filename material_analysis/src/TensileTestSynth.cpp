#include "bedflow/material/TensileTestSynth.hpp"

#include "bedflow/material/Smoothing.hpp"

#include <fmt/format.h>

#include <cmath>
#include <random>

namespace bedflow::material {

double trueStressAtTrueStrain(const JohnsonCookLaw& law, double eps, double rate, double T,
                              double E) {
    const double yield = law.flowStress(0.0, rate, T);
    if (E * eps <= yield) return E * eps;
    double lo = yield, hi = E * eps;
    for (int it = 0; it < 80; ++it) {
        const double mid = 0.5 * (lo + hi);
        const double g = mid - law.flowStress(eps - mid / E, rate, T);
        (g > 0 ? hi : lo) = mid;
    }
    return 0.5 * (lo + hi);
}

SyntheticTensileTest synthesizeTensileTest(const JohnsonCookLaw& law,
                                           const TensileTestSynthOptions& o) {
    // Dense noise-free engineering curve up to the Considere point.
    const std::size_t dense = 20000;
    std::vector<double> e, s;
    double sMax = 0, eU = 0;
    for (std::size_t k = 0; k <= dense; ++k) {
        const double epsT = o.maxTrueStrain * k / dense;
        const double sigma = trueStressAtTrueStrain(law, epsT, o.strainRate, o.temperature,
                                                    o.elasticModulus);
        const double eng = std::expm1(epsT);
        const double engStress = sigma / (1.0 + eng);
        if (engStress < sMax && epsT > 0.01) break;
        e.push_back(eng);
        s.push_back(engStress);
        if (engStress >= sMax) {
            sMax = engStress;
            eU = eng;
        }
    }
    const double eF = eU + o.neckingStrain;
    SyntheticTensileTest out;
    out.uniformElongation = eU;
    out.ultimateTensileStrength = sMax;
    std::mt19937_64 rng(o.seed);
    std::normal_distribution<double> gauss(0.0, 1.0);
    for (std::size_t k = 0; k < o.points; ++k) {
        const double eng = eF * (k + 1) / o.points;
        double stress;
        if (eng <= eU) {
            stress = interpolate(e, s, eng);
        } else {
            const double x = (eng - eU) / o.neckingStrain;
            stress = sMax * (1.0 - (1.0 - o.fractureStressRatio) * x * x);
        }
        out.engineeringStrain.push_back(eng + o.strainNoise * gauss(rng));
        out.engineeringStress.push_back(stress * (1.0 + o.stressNoise * gauss(rng)));
    }
    const auto& p = law.parameters();
    const auto& r = law.reference();
    out.provenance = {
        "made by material-analysis synth quasi-static (bedflow TensileTestSynth)",
        fmt::format("law: Johnson-Cook A={} MPa B={} MPa n={} C={} m={} epsdot0={} 1/s T0={} K "
                    "Tm={} K below-reference={}",
                    p.A, p.B, p.n, p.C, p.m, r.strainRate, r.temperature, r.meltingTemperature,
                    toString(r.belowReference)),
        fmt::format("test: strain_rate={} 1/s temperature={} K isothermal E={} MPa points={}",
                    o.strainRate, o.temperature, o.elasticModulus, o.points),
        fmt::format("necking: quadratic drop to {} x UTS over engineering strain {}; law UTS={} "
                    "MPa at uniform elongation {}",
                    o.fractureStressRatio, o.neckingStrain, sMax, eU),
        fmt::format("noise: Gaussian, stress relative sd={}, strain absolute sd={}, "
                    "std::mt19937_64 seed={}",
                    o.stressNoise, o.strainNoise, o.seed)};
    return out;
}

} // namespace bedflow::material

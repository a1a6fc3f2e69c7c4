// A second SHTB record generator, independent of the library's ShtbSynth, so
// the reduction is not judged only on records made the way it reads them.
//
// Bars: the 1-D wave equation integrated on a staggered grid (velocity at
// nodes, stress at cell centres, leapfrog in time, Courant number 0.5), not
// superposed travelling waves. Loading: a tensile stress pulse applied at the
// input bar's far end (raised-cosine rise, flat top, raised-cosine fall), not
// a striker. Specimen: lumped, two end masses joined by one elastic -
// viscoplastic element (engineering strain, power-law hardening with a
// logarithmic rate term, radial return), not a chain of elements. Optional
// front-face extra load (the input face carries (1 + frontExcess) times the
// specimen force: a grip that leaks load, so the faces never agree).
// Gauges: bar strain at the true positions, plus offsets and Gaussian noise.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace bedflow::material::test {

struct LumpedShtb {
    // Bars (SUS304-like), c = sqrt(E / rho) = 5000 m/s exactly.
    double modulus = 194e9, density = 7760.0, diameter = 0.025;
    double inputLength = 4.0, outputLength = 4.0;
    // True gauge distances from the specimen faces [m].
    double farGauge = 1.5, nearGauge = 0.5, outputGauge = 0.5;
    // Incident pulse applied at the input bar's end.
    double amplitude = 1.0e-3, rise = 10e-6, duration = 800e-6;
    // Specimen.
    double gaugeLength = 0.020, area = 0.007 * 0.0012, specimenModulus = 200e9, specimenDensity = 7800.0;
    double massFactor = 1.0, frontExcess = 0.0;
    double yield = 609e6, hardening = 1008.5e6, exponent = 0.5787, rateCoefficient = 0.012822, referenceRate = 2.8e-4;
    // Discretisation and recording.
    double dx = 1e-3, courant = 0.5, sampling = 1e-6, pretrigger = 2e-4, recordEnd = 1.95e-3;
    double offset = 0.0, noise = 0.0; // relative to each gauge's peak
    unsigned seed = 1;
};

struct LumpedRecord {
    std::vector<double> time, far, near, output;
    std::vector<double> strain, stressBack, forceFront, forceBack; //- truth [-], [Pa], [N], [N]
};

inline double lumpedFlowStress(const LumpedShtb& p, double plastic, double rate) {
    const double r = std::max(rate / p.referenceRate, 1.0);
    return (p.yield + p.hardening * std::pow(std::max(plastic, 0.0), p.exponent)) * (1.0 + p.rateCoefficient * std::log(r));
}

inline LumpedRecord generateLumpedShtb(const LumpedShtb& p) {
    const double c = std::sqrt(p.modulus / p.density);
    const double A = M_PI * p.diameter * p.diameter / 4;
    const double dt = p.courant * p.dx / c;
    const std::size_t nIn = static_cast<std::size_t>(std::lround(p.inputLength / p.dx));
    const std::size_t nOut = static_cast<std::size_t>(std::lround(p.outputLength / p.dx));
    std::vector<double> vIn(nIn + 1, 0.0), sIn(nIn, 0.0), vOut(nOut + 1, 0.0), sOut(nOut, 0.0);
    const double halfCell = p.density * A * p.dx / 2;
    const double specimenMass = p.specimenDensity * p.area * p.gaugeLength * p.massFactor;
    const double mFront = halfCell + specimenMass / 2, mBack = halfCell + specimenMass / 2;
    double uFront = 0, uBack = 0, plastic = 0, force = 0;
    auto load = [&](double t) {
        if (t <= 0) return 0.0;
        if (t < p.rise) return 0.5 * (1 - std::cos(M_PI * t / p.rise));
        if (t <= p.duration) return 1.0;
        if (t < p.duration + p.rise) return 0.5 * (1 + std::cos(M_PI * (t - p.duration) / p.rise));
        return 0.0;
    };
    // Stress at a distance from a face: input bar cell centres at (i + 1/2) dx
    // from the loaded end; output bar cells from the specimen face.
    auto at = [&](const std::vector<double>& s, double x) {
        const double q = x / p.dx - 0.5;
        const std::size_t i = static_cast<std::size_t>(std::floor(q));
        const double w = q - i;
        return (1 - w) * s[i] + w * s[i + 1];
    };
    LumpedRecord rec;
    const std::size_t steps = static_cast<std::size_t>(p.recordEnd / dt) + 1;
    const std::size_t every = static_cast<std::size_t>(std::lround(p.sampling / dt));
    const double recordStart = (p.inputLength - p.farGauge) / c - p.pretrigger;
    for (std::size_t step = 0; step <= steps; ++step) {
        const double t = step * dt;
        // Velocities (nodes), forces from the neighbouring cells.
        vIn[0] += dt / halfCell * A * (sIn[0] - p.modulus * p.amplitude * load(t));
        for (std::size_t i = 1; i < nIn; ++i) vIn[i] += dt / (2 * halfCell) * A * (sIn[i] - sIn[i - 1]);
        vIn[nIn] += dt / mFront * ((1 + p.frontExcess) * force - A * sIn[nIn - 1]);
        vOut[0] += dt / mBack * (A * sOut[0] - force);
        for (std::size_t i = 1; i < nOut; ++i) vOut[i] += dt / (2 * halfCell) * A * (sOut[i] - sOut[i - 1]);
        vOut[nOut] += dt / halfCell * (-A * sOut[nOut - 1]);
        // Stresses (cells).
        for (std::size_t i = 0; i < nIn; ++i) sIn[i] += p.modulus * dt / p.dx * (vIn[i + 1] - vIn[i]);
        for (std::size_t i = 0; i < nOut; ++i) sOut[i] += p.modulus * dt / p.dx * (vOut[i + 1] - vOut[i]);
        // Specimen: the output face at +x from the input face.
        uFront += dt * vIn[nIn];
        uBack += dt * vOut[0];
        const double strain = (uBack - uFront) / p.gaugeLength;
        const double rate = (vOut[0] - vIn[nIn]) / p.gaugeLength;
        double stress = p.specimenModulus * (strain - plastic);
        if (stress > lumpedFlowStress(p, plastic, rate)) {
            double dp = 0;
            for (int it = 0; it < 50; ++it) { // Newton on E (e - ep - dp) = flow(ep + dp)
                const double h = 1e-9;
                const double f = p.specimenModulus * (strain - plastic - dp) - lumpedFlowStress(p, plastic + dp, rate);
                const double df = -p.specimenModulus - (lumpedFlowStress(p, plastic + dp + h, rate) -
                                                        lumpedFlowStress(p, plastic + dp, rate)) / h;
                const double step = f / df;
                dp -= step;
                if (std::abs(step) < 1e-14) break;
            }
            plastic += std::max(dp, 0.0);
            stress = p.specimenModulus * (strain - plastic);
        }
        force = p.area * stress;
        if (step % every == 0 && t >= recordStart) {
            rec.time.push_back(t);
            rec.far.push_back(at(sIn, p.inputLength - p.farGauge) / p.modulus);
            rec.near.push_back(at(sIn, p.inputLength - p.nearGauge) / p.modulus);
            rec.output.push_back(at(sOut, p.outputGauge) / p.modulus);
            rec.strain.push_back(strain);
            rec.stressBack.push_back(stress);
            rec.forceFront.push_back(A * sIn[nIn - 1]);
            rec.forceBack.push_back(A * sOut[0]);
        }
    }
    std::mt19937 random(p.seed);
    std::normal_distribution<double> gauss(0.0, 1.0);
    for (std::vector<double>* g : {&rec.far, &rec.near, &rec.output}) {
        double peak = 0;
        for (double v : *g) peak = std::max(peak, std::abs(v));
        for (double& v : *g) v += p.offset * peak + p.noise * peak * gauss(random);
    }
    return rec;
}

} // namespace bedflow::material::test

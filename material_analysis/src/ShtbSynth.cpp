#include "bedflow/material/ShtbSynth.hpp"

#include "bedflow/material/BarSignal.hpp"
#include "bedflow/material/InputError.hpp"
#include "bedflow/material/SpecimenChain.hpp"
#include "bedflow/material/TensileTestSynth.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace bedflow::material {
namespace {

// Incident force at the flange [N], sampled every dt from the impact.
std::vector<double> strikerPulse(const ShtbRig& rig, double v0, double dt, std::size_t steps) {
    const double c = rig.waveSpeed;
    const double Zb = rig.impedance();
    const double Zs = rig.modulus * rig.strikerArea() / c;
    const std::size_t cells = std::max<std::size_t>(2, static_cast<std::size_t>(std::lround(rig.strikerLength / (c * dt))));
    // Characteristic variables W+ = N - Z v (right-going), W- = N + Z v (left-going).
    std::vector<double> Wp(cells + 1, Zs * v0), Wm(cells + 1, -Zs * v0);
    std::vector<double> force(steps, 0.0);
    bool contact = true;
    for (std::size_t k = 0; k < steps; ++k) {
        for (std::size_t j = cells; j >= 1; --j) Wp[j] = Wp[j - 1];
        for (std::size_t j = 0; j < cells; ++j) Wm[j] = Wm[j + 1];
        Wm[cells] = -Wp[cells]; // free striker end: N = 0
        // Flange: common velocity v, bar force N_b = -Z_b v = -(striker force);
        // nothing arrives from the (long) bar. Contact opens when N_b <= 0.
        const double v = Wm[0] / (Zb + Zs);
        contact = contact && -Zb * v > 0;
        force[k] = contact ? -Zb * v : 0.0;
        Wp[0] = contact ? Zb * v - Zs * v : -Wm[0]; // striker end: N_s = Z_b v, or free (N_s = 0)
    }
    return force;
}

// Raised-cosine rise: convolution with a normalised Hann window of length rise.
std::vector<double> withRise(const std::vector<double>& x, double rise, double dt) {
    const std::size_t m = static_cast<std::size_t>(rise / dt);
    if (m < 2) return x;
    std::vector<double> w(m);
    double sum = 0;
    for (std::size_t i = 0; i < m; ++i) sum += w[i] = std::sin(M_PI * (i + 0.5) / m) * std::sin(M_PI * (i + 0.5) / m);
    std::vector<double> y(x.size(), 0.0);
    for (std::size_t k = 0; k < x.size(); ++k)
        for (std::size_t i = 0; i < m && i <= k; ++i) y[k] += w[i] / sum * x[k - i];
    return y;
}

double interpolateUniform(const std::vector<double>& x, double dt, double t) {
    const double s = t / dt;
    if (s <= 0) return x.front();
    const std::size_t k = static_cast<std::size_t>(s);
    if (k + 1 >= x.size()) return x.back();
    return x[k] + (s - k) * (x[k + 1] - x[k]);
}

} // namespace

double lawEngineeringStress(const SpecimenLaw& law, double e, double rate, double T) {
    const double epsT = std::log1p(e);
    return trueStressAtTrueStrain(law.law(), epsT, rate, T, law.elasticModulus) / (1.0 + e);
}

SyntheticShtbRecord synthesizeShtb(const ShtbRig& rig, const SpecimenLaw& law, const ShtbSynthOptions& o) {
    const auto st = rig.stations("synth shtb (rig)");
    if (o.voltages && !(rig.bridgeFor(*st.far) && rig.bridgeFor(*st.near) && rig.bridgeFor(*st.output)))
        throw InputError("synth shtb: --voltages needs a 'bridge' in the rig file; allowed: add "
                         "{\"type\", \"gauge_factor\", \"gain\", \"excitation_V\"}");
    if (o.specimenElements < 1 || o.specimenElements > 200)
        throw InputError::atKey("synth shtb", "specimen-elements", std::to_string(o.specimenElements), "1 to 200");
    const double c = rig.waveSpeed, dt = o.simulationStep;
    const double Lin = rig.inputLength, Lout = rig.outputLength;
    if (!(st.far->distance < Lin && st.output->distance < Lout))
        throw InputError("synth shtb (rig): a gauge distance exceeds its bar length; allowed: 0 < distance_m < bar length");
    // Record ends before the first wave this model does not follow arrives.
    const double recordEnd = std::min((3 * Lin + st.near->distance) / c, (Lin + 2 * Lout + st.output->distance) / c) - 5e-6;
    const double recordStart = (Lin - st.far->distance) / c - o.pretrigger;
    const std::size_t steps = static_cast<std::size_t>((recordEnd + 20e-6) / dt) + 1;

    const double EA = rig.modulus * rig.barArea();
    std::vector<double> flange = withRise(strikerPulse(rig, o.impactSpeed, dt, steps), o.riseTime, dt);
    for (double& f : flange) f /= EA; // incident strain at the flange
    const LoveDispersion bar{c, o.dispersion ? rig.poissonRatio : 0.0, 0.5 * rig.diameter};
    const std::vector<double> incidentAtFace = propagate(flange, dt, Lin, bar);

    SpecimenChain chain(rig, law, o.temperature, o.specimenElements, o.specimenMassFactor);
    std::vector<double> reflected(steps), transmitted(steps);
    SyntheticShtbRecord out;
    const std::size_t every = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(o.samplingInterval / dt)));
    for (std::size_t k = 0; k < steps; ++k) {
        chain.step(EA * incidentAtFace[k], dt);
        reflected[k] = chain.frontForce() / EA - incidentAtFace[k];
        transmitted[k] = chain.backForce() / EA;
        if (k % every == 0) {
            out.truthTime.push_back(k * dt);
            out.truthStrain.push_back(chain.strain());
            out.truthStressBack.push_back(chain.backForce() / rig.specimenArea() / 1e6);
            out.truthStrainRate.push_back(chain.strainRate());
        }
    }
    std::mt19937_64 rng(o.seed);
    std::normal_distribution<double> gauss(0.0, 1.0);
    for (const StrainGauge* g : {st.far, st.near, st.output}) {
        std::vector<double> fine;
        if (g->bar == BarSide::Input) {
            const auto inc = propagate(flange, dt, Lin - g->distance, bar);
            const auto ref = propagate(reflected, dt, g->distance, bar);
            const auto back = propagate(reflected, dt, 2 * Lin - g->distance, bar);
            fine.resize(steps);
            for (std::size_t k = 0; k < steps; ++k) fine[k] = inc[k] + ref[k] - back[k];
        } else {
            const auto tr = propagate(transmitted, dt, g->distance, bar);
            const auto back = propagate(transmitted, dt, 2 * Lout - g->distance, bar);
            fine.resize(steps);
            for (std::size_t k = 0; k < steps; ++k) fine[k] = tr[k] - back[k];
        }
        double peak = 0;
        for (double v : fine) peak = std::max(peak, std::abs(v));
        const double offset = (gauss(rng) > 0 ? 1.0 : -1.0) * o.offset * peak;
        std::vector<double> rec;
        for (double t = recordStart; t <= recordEnd; t += o.samplingInterval) {
            const double strain = interpolateUniform(fine, dt, t) + offset + o.noise * peak * gauss(rng);
            rec.push_back(o.voltages ? rig.bridgeFor(*g)->volts(strain) : strain);
        }
        out.gauges[g->name] = std::move(rec);
    }
    for (double t = recordStart; t <= recordEnd; t += o.samplingInterval) out.time.push_back(t);
    for (auto& [name, rec] : out.gauges) rec.resize(out.time.size());

    const auto& p = law.parameters;
    out.provenance = {
        "made by material-analysis synth shtb (bedflow ShtbSynth): 1-D elastic bars, tubular striker by "
        "characteristics, specimen as a mass-spring chain with Johnson-Cook viscoplastic flow",
        fmt::format("law: Johnson-Cook A={} MPa B={} MPa n={} C={} m={} epsdot0={} 1/s T0={} K Tm={} K E_s={} MPa "
                    "density={} kg/m3; test temperature {} K, isothermal",
                    p.A, p.B, p.n, p.C, p.m, law.reference.strainRate, law.reference.temperature,
                    law.reference.meltingTemperature, law.elasticModulus, law.density, o.temperature),
        fmt::format("rig: bars E={} Pa c={} m/s d={} m, input {} m, output {} m; striker {} x {} m wall, {} m long, "
                    "impact {} m/s, rise {} s; specimen {} x {} x {} m",
                    rig.modulus, c, rig.diameter, Lin, Lout, rig.strikerOuterDiameter, rig.strikerWall,
                    rig.strikerLength, o.impactSpeed, o.riseTime, rig.gaugeLength, rig.specimenWidth,
                    rig.specimenThickness),
        fmt::format("gauges: {} at {} m (input), {} at {} m (input), {} at {} m (output) from the specimen faces",
                    st.far->name, st.far->distance, st.near->name, st.near->distance, st.output->name,
                    st.output->distance),
        fmt::format("dispersion: {}; specimen: {} elements, mass factor {}; internal step {} s, sampling {} s",
                    o.dispersion ? "Rayleigh-Love, nu=" + std::to_string(rig.poissonRatio) : "none",
                    o.specimenElements, o.specimenMassFactor, dt, o.samplingInterval),
        fmt::format("noise: Gaussian sd {} x gauge peak, zero offset +-{} x peak, std::mt19937_64 seed {}; signal: {}",
                    o.noise, o.offset, o.seed, o.voltages ? "bridge volts" : "strain (tension positive)"),
        "time: seconds since impact"};
    return out;
}

} // namespace bedflow::material

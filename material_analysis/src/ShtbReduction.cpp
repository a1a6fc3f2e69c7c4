#include "bedflow/material/ShtbReduction.hpp"

#include "bedflow/material/BarSignal.hpp"
#include "bedflow/material/InputError.hpp"
#include "bedflow/material/PochhammerChree.hpp"
#include "bedflow/material/Smoothing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bedflow::material {
namespace {

// Two-point separation: reflected wave at the far gauge a, from records at a
// and at the near gauge b, tau = travel time a -> b in samples (> 1).
std::vector<double> reflectedAtFarGauge(const std::vector<double>& a, const std::vector<double>& b, double tau) {
    const std::size_t n = a.size();
    std::vector<double> R(n, 0.0);
    auto at = [](const std::vector<double>& x, double s) {
        if (s < 0) return 0.0; // before the record: the bar was at rest (offsets removed)
        const std::size_t k = static_cast<std::size_t>(s);
        if (k + 1 >= x.size()) return x.back();
        const double t = s - k;
        return (1 - t) * x[k] + t * x[k + 1];
    };
    for (std::size_t i = 0; i < n; ++i) {
        const double t = static_cast<double>(i);
        R[i] = at(b, t - tau) - at(a, t - 2 * tau) + at(R, t - 2 * tau);
    }
    return R;
}

double crossingTime(const std::vector<double>& t, const std::vector<double>& y, double level) {
    for (std::size_t k = 1; k < y.size(); ++k)
        if (y[k - 1] < level && y[k] >= level)
            return t[k - 1] + (level - y[k - 1]) / (y[k] - y[k - 1]) * (t[k] - t[k - 1]);
    return std::numeric_limits<double>::quiet_NaN();
}

} // namespace

ShtbReductionResult reduceShtb(const ShtbRig& rig, const std::vector<double>& time,
                               const std::map<std::string, std::vector<double>>& strains,
                               const ShtbReductionOptions& o, const std::string& name) {
    const auto st = rig.stations(name + " (rig)");
    const std::size_t n = time.size();
    if (n < 16)
        throw InputError::atLine(name, 0, "", std::to_string(n) + " rows", "at least 16 samples");
    const double dt = (time.back() - time.front()) / (n - 1);
    for (std::size_t k = 1; k < n; ++k)
        if (std::abs(time[k] - time[k - 1] - dt) > 1e-3 * dt)
            throw InputError(name + ": sampling is not uniform at row " + std::to_string(k + 1) + " (step " +
                             std::to_string(time[k] - time[k - 1]) + " s, mean " + std::to_string(dt) +
                             " s); allowed: a uniformly sampled record");
    for (const StrainGauge* g : {st.far, st.near, st.output})
        if (!strains.count(g->name))
            throw InputError(name + ": no column '" + g->name + "' for the rig's gauge; allowed: one column per rig gauge");

    ShtbReductionResult r;
    r.waveSpeed = rig.waveSpeed;
    r.waveSpeedSource = rig.waveSpeedSource();
    const double c = rig.waveSpeed;
    const double sampling = 1.0 / dt;

    // Offsets: mean before the pulse reaches the far gauge (it sees it first).
    const std::size_t startFar = pulseStart(strains.at(st.far->name));
    const std::size_t baseline = startFar > 20 ? startFar - 10 : 0;
    if (baseline < 10)
        r.warnings.push_back("fewer than 10 samples before the pulse: zero offsets not removed");
    std::map<std::string, std::vector<double>> sig;
    for (const StrainGauge* g : {st.far, st.near, st.output}) {
        const auto& raw = strains.at(g->name);
        const double offset = baseline >= 10 ? meanOf(raw, baseline) : 0.0;
        std::vector<double> x(raw.size());
        for (std::size_t k = 0; k < raw.size(); ++k) x[k] = raw[k] - offset;
        r.gaugeOffset[g->name] = offset;
        if (o.lowPassCutoff > 0) x = zeroPhaseLowPass(x, o.lowPassCutoff, sampling);
        r.gaugeArrival[g->name] = time[pulseStart(x)];
        sig[g->name] = std::move(x);
    }
    // Check the rig geometry against the detected arrivals (far -> near).
    const double spacing = st.far->distance - st.near->distance;
    const double expected = spacing / c;
    const double detected = r.gaugeArrival[st.near->name] - r.gaugeArrival[st.far->name];
    if (std::abs(detected - expected) > std::max(5e-6, 3 * dt))
        r.warnings.push_back("incident pulse travels between the input gauges in " + std::to_string(detected * 1e6) +
                             " us, the rig's distances and wave speed give " + std::to_string(expected * 1e6) +
                             " us: check distance_m and wave_speed_m_per_s");

    const double tau = expected / dt;
    if (tau < 1.0)
        throw InputError(name + " (rig): input gauges " + std::to_string(spacing) +
                         " m apart are less than one sample of travel; allowed: spacing > c dt = " +
                         std::to_string(c * dt) + " m");
    const std::vector<double>& a = sig[st.far->name];
    std::vector<double> Ra;
    if (o.dispersionCorrection) {
        // Dispersive two-point separation, D_x = first-mode propagation over x:
        // R_a = D_D[eps_b] - D_2D[eps_a] + D_2D[R_a]; D_2D delays by at least
        // 2 tau, so the fixed-point iteration is exact after record/(2 tau) passes.
        const PochhammerChree mode(c, rig.poissonRatio, 0.5 * rig.diameter);
        const auto k = [&mode](double omega) { return mode.wavenumber(omega); };
        const std::vector<double> Db = propagate(sig[st.near->name], dt, spacing, k);
        const BarPropagator twice(n, dt, 2 * spacing, k);
        const std::vector<double> Da = twice(a);
        Ra.assign(n, 0.0);
        const int passes = static_cast<int>(std::ceil(n / (2 * tau))) + 1;
        for (int pass = 0; pass < passes; ++pass) {
            const std::vector<double> DR = twice(Ra);
            for (std::size_t i = 0; i < n; ++i) Ra[i] = Db[i] - Da[i] + DR[i];
        }
    } else {
        Ra = reflectedAtFarGauge(a, sig[st.near->name], tau);
    }
    std::vector<double> Ia(n);
    for (std::size_t k = 0; k < n; ++k) Ia[k] = a[k] - Ra[k];

    const double da = st.far->distance, dOut = st.output->distance;
    std::vector<double> I, R, T;
    if (o.dispersionCorrection) {
        const PochhammerChree mode(c, rig.poissonRatio, 0.5 * rig.diameter);
        const auto k = [&mode](double omega) { return mode.wavenumber(omega); };
        I = propagate(Ia, dt, da, k);
        R = propagate(Ra, dt, -da, k);
        T = propagate(sig[st.output->name], dt, -dOut, k);
    } else {
        I = delayed(Ia, da / c / dt);
        R = delayed(Ra, -da / c / dt);
        T = delayed(sig[st.output->name], -dOut / c / dt);
    }
    r.gaugeShift[st.far->name + " (incident)"] = da / c;
    r.gaugeShift[st.far->name + " (reflected)"] = -da / c;
    r.gaugeShift[st.output->name] = -dOut / c;

    const std::size_t first = pulseStart(I);
    const std::size_t advance = static_cast<std::size_t>(std::ceil(std::max(da, dOut) / c / dt)) + 1;
    if (first + 4 + advance >= n)
        throw InputError(name + ": the record ends before the reflected and transmitted pulses reach the gauges; "
                         "allowed: a record covering the whole pulse at all gauges");
    const std::size_t last = n - advance;

    const double EA_A0 = rig.modulus * rig.barArea() / rig.specimenArea() / 1e6; // [MPa]
    const double cl = c / rig.gaugeLength;
    const double sign = o.convention == SignConvention::StudyMagnitude ? -1.0 : 1.0;
    double strain = 0, strain1 = 0;
    for (std::size_t k = first; k < last; ++k) {
        const double rate = cl * (I[k] - R[k] - T[k]);
        const double rate1 = -2 * cl * R[k];
        if (k > first) {
            strain += 0.5 * (rate + r.strainRate.back()) * dt;
            strain1 += 0.5 * (rate1 + r.strainRate1Wave.back()) * dt;
        }
        r.time.push_back(time[k]);
        r.incident.push_back(I[k]);
        r.reflected.push_back(sign * R[k]);
        r.transmitted.push_back(T[k]);
        r.strainRate.push_back(rate);
        r.strainRate1Wave.push_back(rate1);
        r.strain.push_back(strain);
        r.strain1Wave.push_back(strain1);
        r.stressBack.push_back(EA_A0 * T[k]);
        r.stressFront.push_back(EA_A0 * (I[k] + R[k]));
        r.stressMean.push_back(0.5 * EA_A0 * (I[k] + R[k] + T[k]));
    }

    // Force equilibrium on low-passed face forces.
    const std::vector<double> back = zeroPhaseLowPass(r.stressBack, o.equilibriumCutoff, sampling);
    r.stressFrontLowPass = zeroPhaseLowPass(r.stressFront, o.equilibriumCutoff, sampling);
    const std::vector<double>& front = r.stressFrontLowPass;
    const double peak = *std::max_element(back.begin(), back.end());
    std::size_t w0 = back.size(), w1 = 0;
    for (std::size_t k = 0; k < back.size(); ++k) {
        r.equilibriumRatio.push_back(back[k] > 0.1 * peak ? front[k] / back[k] : 0.0);
        if (back[k] >= 0.5 * peak) {
            w0 = std::min(w0, k);
            w1 = k;
        }
    }
    double sum = 0, count = 0;
    for (std::size_t k = w0; k <= w1 && k < back.size(); ++k) {
        const double d = std::abs(1.0 - front[k] / back[k]);
        sum += d;
        count += 1;
        r.equilibriumMaxDeviation = std::max(r.equilibriumMaxDeviation, d);
    }
    r.equilibriumMeanDeviation = count > 0 ? sum / count : std::numeric_limits<double>::infinity();
    r.equilibrated = r.equilibriumMeanDeviation <= o.equilibriumThreshold;
    if (!r.equilibrated)
        r.warnings.push_back("force equilibrium not reached: mean |1 - front/back| = " +
                             std::to_string(r.equilibriumMeanDeviation) + " > threshold " +
                             std::to_string(o.equilibriumThreshold) +
                             " while the back-face force is above half its peak; the stress-strain curve is not valid");

    const double t0 = crossingTime(r.time, r.strain, o.plasticRateFrom);
    const double t1 = crossingTime(r.time, r.strain, o.plasticRateTo);
    r.meanPlasticStrainRate = (o.plasticRateTo - o.plasticRateFrom) / (t1 - t0);
    if (!std::isfinite(r.meanPlasticStrainRate))
        r.warnings.push_back("the strain does not reach " + std::to_string(o.plasticRateTo) +
                             ": no mean plastic strain rate");
    return r;
}

} // namespace bedflow::material

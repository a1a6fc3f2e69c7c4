#include "bedflow/material/ShtbReduction.hpp"

#include "bedflow/material/BarSignal.hpp"
#include "bedflow/material/InputError.hpp"
#include "bedflow/material/PochhammerChree.hpp"
#include "bedflow/material/Smoothing.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>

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

std::string num(double v) { return fmt::format("{:.6g}", v); }

using Strains = std::map<std::string, std::vector<double>>;

// The record's sampling step, once the record is known usable: enough
// samples, in seconds, uniform, a column per gauge.
double checkedStep(const ShtbRig::Stations& st, const std::vector<double>& time, const Strains& strains,
                   const ShtbReductionOptions& o, const std::string& name) {
    const std::size_t n = time.size();
    if (n < 16)
        throw InputError::atLine(name, 0, "", std::to_string(n) + " rows", "at least 16 samples");
    const double dt = (time.back() - time.front()) / (n - 1);
    const std::string& skip = unitCheckOverride;
    if (o.unitChecks && dt > 1e-4)
        throw InputError(name + ", column time_s: a sampling step of " + num(dt) +
                         " s is not allowed; allowed: seconds, a step of at most 1e-4 s (a bar pulse lasts about a "
                         "millisecond): the time looks like microseconds or milliseconds" + skip);
    for (std::size_t k = 1; k < n; ++k)
        if (std::abs(time[k] - time[k - 1] - dt) > 1e-3 * dt)
            throw InputError(name + ", column time_s: a step of " + num(time[k] - time[k - 1]) + " s at t = " +
                             num(time[k]) + " s (data row " + std::to_string(k + 1) + ") against the mean step " +
                             num(dt) + " s is not allowed; allowed: a uniformly sampled record (steps within 0.1 %)");
    for (const StrainGauge* g : {st.far, st.near, st.output})
        if (!strains.count(g->name))
            throw InputError(name + ": no column '" + g->name + "' for the rig's gauge; allowed: one column per rig gauge");
    return dt;
}

// The gauge signals with their zero offsets removed (the pre-trigger window
// is found on the far gauge, which sees the pulse first), refused without a
// usable tensile pulse or in the wrong units, then low-passed; fills the
// offsets, arrivals and pre-trigger length of r.
Strains zeroedSignals(const ShtbRig::Stations& st, const std::vector<double>& time, const Strains& strains,
                      const ShtbReductionOptions& o, const std::string& name, double sampling,
                      ShtbReductionResult& r) {
    const std::string& skip = unitCheckOverride;
    std::map<std::string, std::vector<double>> raw;
    for (const StrainGauge* g : {st.far, st.near, st.output}) {
        raw[g->name] = strains.at(g->name);
        if (o.compressionPositive)
            for (double& v : raw[g->name]) v = -v;
    }
    const std::string sideNote = o.compressionPositive ? " (after --compression-positive)" : "";

    // Offsets: each gauge's mean over the quiet window before the pulse
    // reaches the far gauge (it sees it first), a window found on that gauge.
    const std::vector<double>& farRaw = raw[st.far->name];
    const Pretrigger pre = findPretrigger(farRaw);
    const auto [lowest, highest] = std::minmax_element(farRaw.begin(), farRaw.end());
    if (!(*highest > *lowest))
        throw InputError(name + ", column " + st.far->name + ": a constant record (" + num(*lowest) +
                         ") is not allowed; allowed: a record with a tensile incident pulse");
    if (!(pre.headPeak > 10 * pre.headNoise))
        throw InputError(name + ", column " + st.far->name + ": a largest excursion of " + num(pre.headPeak) +
                         " against a noise of " + num(pre.headNoise) +
                         " over the first 16 samples is not allowed; allowed: a pulse at least 10 times the noise "
                         "(a record with a tensile incident pulse)");
    if (pre.end < 10)
        throw InputError(name + ", column " + st.far->name + ": " + std::to_string(pre.end) +
                         " samples before the incident pulse (detected at " + num(time[pre.start]) +
                         " s) is not allowed; allowed: at least 10 quiet samples before it, to find the zero offsets");
    if (!(pre.peak > 10 * pre.noise))
        throw InputError(name + ", column " + st.far->name + ": a pulse of " + num(pre.peak) +
                         " against a pre-trigger noise of " + num(pre.noise) + " (first " + std::to_string(pre.end) +
                         " samples) is not allowed; allowed: a pulse at least 10 times the noise");
    r.pretriggerSamples = pre.end;
    std::map<std::string, std::vector<double>> sig;
    for (const StrainGauge* g : {st.far, st.near, st.output}) {
        const std::vector<double>& x0 = raw[g->name];
        const double offset = meanOf(x0, pre.end);
        std::vector<double> x(x0.size());
        double peak = 0;
        for (std::size_t k = 0; k < x0.size(); ++k) {
            x[k] = x0[k] - offset;
            peak = std::max(peak, std::abs(x[k]));
        }
        r.gaugeOffset[g->name] = offset;
        if (o.unitChecks && peak > 0.02)
            throw InputError(name + ", column " + g->name + ": a bar strain of " + num(peak) + sideNote +
                             " is not allowed; allowed: strain (an elastic bar stays below 0.02): it looks like " +
                             (peak > 10 ? "microstrain (divide by 1e6)" : "percent (divide by 100)") + skip);
        // The first pulse at every gauge of a tensile test is tensile.
        std::size_t k50 = 0;
        while (k50 + 1 < x.size() && std::abs(x[k50]) < 0.5 * peak) ++k50;
        if (peak > 0 && x[k50] < 0)
            throw InputError(name + ", column " + g->name + ": a compressive first pulse (" + num(x[k50]) + " at " +
                             num(time[k50]) + " s" + sideNote +
                             ") is not allowed; allowed: strains tension positive, with a tensile first pulse at every "
                             "gauge (add --compression-positive if the channels record compression as positive; "
                             "a single inverted channel is a wiring or sign error)");
        if (o.lowPassCutoff > 0) x = zeroPhaseLowPass(x, o.lowPassCutoff, sampling);
        r.gaugeArrival[g->name] = time[pulseStart(x)];
        sig[g->name] = std::move(x);
    }
    return sig;
}

// Force equilibrium on low-passed face forces (with Record alignment judged
// aligned both ways, see ShtbReduction.hpp); fills r's verdict and warnings.
void judgeEquilibrium(ShtbReductionResult& r, const ShtbReductionOptions& o, double sampling, const std::string& farName,
                      const std::function<std::vector<double>(const std::vector<double>&, double)>& carried,
                      const std::vector<double>& Ia, const std::vector<double>& Ra, double daBar, std::size_t first,
                      std::size_t last, double EA_A0) {
    const std::vector<double> back = zeroPhaseLowPass(r.stressBack, o.equilibriumCutoff, sampling);
    r.stressFrontLowPass = zeroPhaseLowPass(r.stressFront, o.equilibriumCutoff, sampling);
    const double peak = *std::max_element(back.begin(), back.end());
    for (std::size_t k = 0; k < back.size(); ++k)
        r.equilibriumRatio.push_back(back[k] > 0.1 * peak ? r.stressFrontLowPass[k] / back[k] : 0.0);
    // Mean and largest |1 - front/back| while the back force is above half its peak.
    auto deviation = [&](const std::vector<double>& front, double& largest) {
        double sum = 0, count = 0;
        largest = 0;
        for (std::size_t k = 0; k < back.size(); ++k)
            if (back[k] >= 0.5 * peak) {
                const double d = std::abs(1.0 - front[k] / back[k]);
                sum += d;
                count += 1;
                largest = std::max(largest, d);
            }
        return count > 0 ? sum / count : std::numeric_limits<double>::infinity();
    };
    r.equilibriumMeanDeviation = deviation(r.stressFrontLowPass, r.equilibriumMaxDeviation);
    r.equilibriumBarOnlyDeviation = r.equilibriumMeanDeviation;
    if (o.alignment == Alignment::Record) {
        const std::vector<double> Ib = carried(Ia, daBar), Rb = carried(Ra, -daBar);
        std::vector<double> front(last - first);
        for (std::size_t k = first; k < last; ++k) front[k - first] = EA_A0 * (Ib[k] + Rb[k]);
        double largest = 0;
        r.equilibriumBarOnlyDeviation = deviation(zeroPhaseLowPass(front, o.equilibriumCutoff, sampling), largest);
    }
    const bool onset = r.equilibriumMeanDeviation <= o.equilibriumThreshold;
    const bool bar = r.equilibriumBarOnlyDeviation <= o.equilibriumThreshold;
    r.equilibrated = onset && bar;
    r.equilibrium = onset && bar ? "equilibrated" : !onset && !bar ? "not equilibrated" : "undecided";
    const std::string both = o.alignment == Alignment::Record
                                 ? num(r.equilibriumMeanDeviation) + " aligned on the reflection's arrival, " +
                                       num(r.equilibriumBarOnlyDeviation) + " aligned on the bar's travel time"
                                 : num(r.equilibriumMeanDeviation);
    if (r.equilibrium == "not equilibrated")
        r.warnings.push_back("force equilibrium not reached: mean |1 - front/back| = " + both + " > threshold " +
                             num(o.equilibriumThreshold) +
                             " while the back-face force is above half its peak; the stress-strain curve is not valid");
    else if (r.equilibrium == "undecided")
        r.warnings.push_back("force equilibrium undecided: mean |1 - front/back| = " + both + ", threshold " +
                             num(o.equilibriumThreshold) + "; the two alignments differ by " +
                             num(std::abs(r.reflectionLag) * 1e6) + " us: measure " + farName +
                             "'s distance to the specimen face (it decides between a rig-file error and a slow specimen)");
}

} // namespace

ShtbReductionResult reduceShtb(const ShtbRig& rig, const std::vector<double>& time,
                               const std::map<std::string, std::vector<double>>& strains,
                               const ShtbReductionOptions& o, const std::string& name) {
    const auto st = rig.stations(name + " (rig)");
    const std::size_t n = time.size();
    const double dt = checkedStep(st, time, strains, o, name);

    ShtbReductionResult r;
    r.waveSpeed = rig.waveSpeed;
    r.waveSpeedSource = rig.waveSpeedSource();
    const double c = rig.waveSpeed;
    const double sampling = 1.0 / dt;
    Strains sig = zeroedSignals(st, time, strains, o, name, sampling, r);

    const double spacingRig = st.far->distance - st.near->distance;
    if (spacingRig / c / dt < 1.0)
        throw InputError(name + " (rig): input gauges " + std::to_string(spacingRig) +
                         " m apart are less than one sample of travel; allowed: spacing > c dt = " +
                         std::to_string(c * dt) + " m");
    std::unique_ptr<PochhammerChree> mode;
    if (o.dispersionCorrection) mode = std::make_unique<PochhammerChree>(c, rig.poissonRatio, 0.5 * rig.diameter);
    const std::function<double(double)> k = [&mode](double omega) { return mode->wavenumber(omega); };
    // A wave carried `distance` along the bar (< 0: back).
    auto carried = [&](const std::vector<double>& x, double distance) {
        return mode ? propagate(x, dt, distance, k) : delayed(x, distance / c / dt);
    };
    const std::vector<double>& a = sig[st.far->name];
    const std::vector<double>& b = sig[st.near->name];
    auto separate = [&](double spacing) {
        if (!mode) return reflectedAtFarGauge(a, b, spacing / c / dt);
        // Dispersive two-point separation, D_x = first-mode propagation over x:
        // R_a = D_D[eps_b] - D_2D[eps_a] + D_2D[R_a]; D_2D delays by at least
        // 2 tau, so the fixed-point iteration is exact after record/(2 tau) passes.
        const std::vector<double> Db = propagate(b, dt, spacing, k);
        const BarPropagator twice(n, dt, 2 * spacing, k);
        const std::vector<double> Da = twice(a);
        std::vector<double> Ra(n, 0.0);
        const int passes = static_cast<int>(std::ceil(n / (2 * spacing / c / dt))) + 1;
        for (int pass = 0; pass < passes; ++pass) {
            const std::vector<double> DR = twice(Ra);
            for (std::size_t i = 0; i < n; ++i) Ra[i] = Db[i] - Da[i] + DR[i];
        }
        return Ra;
    };

    // Travel times from the record: the extra delay d (samples) of the
    // measured wave behind the one carried over the rig's distance, timed in
    // the band the equilibrium is judged in (the rise's high frequencies
    // travel slower in a real, dispersive bar).
    auto band = [&](const std::vector<double>& x) { return zeroPhaseLowPass(x, o.equilibriumCutoff, sampling); };
    const double daRig = st.far->distance;
    double spacing = spacingRig;
    if (o.alignment != Alignment::Rig) {
        const std::vector<double> atNear = band(carried(a, spacingRig));
        const std::size_t rise = pulseStart(atNear);
        // Until the reflected wave reaches the near gauge.
        const std::size_t quietEnd = rise + static_cast<std::size_t>(1.6 * st.near->distance / c / dt);
        const double d1 = estimateDelay(atNear, band(b), rise, 0.0, 0.1 * spacingRig / c / dt + 3, quietEnd);
        if (std::isfinite(d1))
            spacing = spacingRig + c * d1 * dt;
        else
            r.warnings.push_back("the incident pulse's travel between the input gauges could not be timed from the "
                                 "record (no clear rise); the rig file's is used");
    }
    const std::vector<double> Ra = separate(spacing);
    std::vector<double> Ia(n);
    for (std::size_t i = 0; i < n; ++i) Ia[i] = a[i] - Ra[i];
    // Bar-only: the wave speed the incident's travel between the gauges gives
    // (the rig's distances trusted); needs nothing from the specimen.
    const double daBar = daRig * spacing / spacingRig;
    r.recordWaveSpeed = c * spacingRig / spacing;
    double daOnset = daBar;
    if (o.alignment == Alignment::Record) {
        // The reflection's arrival: the inverted reflected wave against the
        // incident carried to the face and back.
        std::vector<double> minusRa(n);
        for (std::size_t i = 0; i < n; ++i) minusRa[i] = -Ra[i];
        const std::vector<double> returned = band(carried(Ia, 2 * daRig));
        const double d2 = estimateDelay(returned, band(minusRa), pulseStart(returned), 0.0, 0.2 * daRig / c / dt + 3, n);
        if (std::isfinite(d2))
            daOnset = daRig + 0.5 * c * d2 * dt;
        else
            r.warnings.push_back("the reflected wave's arrival could not be timed from the record (no clear rise); "
                                 "the bar-only alignment is used");
        r.reflectionLag = 2 * (daOnset - daBar) / c;
    }
    const double da = o.alignment == Alignment::Record ? daOnset : o.alignment == Alignment::BarOnly ? daBar : daRig;
    const double dOut = st.output->distance * spacing / spacingRig;
    r.alignment = o.alignment == Alignment::Record ? "record" : o.alignment == Alignment::BarOnly ? "bar-only" : "rig";
    r.rigDistance = {{st.far->name, daRig}, {st.near->name, st.near->distance}, {st.output->name, st.output->distance}};
    r.alignedDistance = {{st.far->name, da}, {st.near->name, da - spacing}, {st.output->name, dOut}};
    if (std::abs(spacing - spacingRig) > o.alignmentTolerance)
        r.warnings.push_back("the incident pulse takes " + num(spacing / c * 1e6) + " us from " + st.far->name + " to " +
                             st.near->name + "; the rig file's distances and c = " + num(c) + " m/s give " +
                             num(spacingRig / c * 1e6) + " us: c is " + num(r.recordWaveSpeed) +
                             " m/s if the distances are right, or the gauges are " + num(spacing) + " m apart; the waves are "
                             "timed with the record's travel (check wave_speed_m_per_s and distance_m)");
    if (o.alignment == Alignment::Record && std::abs(daOnset - daBar) > o.alignmentTolerance)
        r.warnings.push_back("the reflection reaches " + st.far->name + " " + num(r.reflectionLag * 1e6) +
                             " us " + (r.reflectionLag > 0 ? "later" : "earlier") +
                             " than the bar's travel time predicts, as if " + st.far->name + " were " +
                             num(std::abs(daOnset - daBar) * 1e3) + " mm " + (r.reflectionLag > 0 ? "farther from" : "closer to") +
                             " the specimen than the rig file says: either its distance_m is off, or" +
                             " the specimen and grips respond slowly (inertia), and then the front-face force differs from the"
                             " back-face force while loading; the curves are aligned on the reflection's arrival, the"
                             " equilibrium verdict uses both alignments");

    const std::vector<double> I = carried(Ia, da);
    const std::vector<double> R = carried(Ra, -da);
    const std::vector<double> T = carried(sig[st.output->name], -dOut);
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

    judgeEquilibrium(r, o, sampling, st.far->name, carried, Ia, Ra, daBar, first, last, EA_A0);

    const double t0 = crossingTime(r.time, r.strain, o.plasticRateFrom);
    const double t1 = crossingTime(r.time, r.strain, o.plasticRateTo);
    r.meanPlasticStrainRate = (o.plasticRateTo - o.plasticRateFrom) / (t1 - t0);
    if (!std::isfinite(r.meanPlasticStrainRate))
        r.warnings.push_back("the strain does not reach " + std::to_string(o.plasticRateTo) +
                             ": no mean plastic strain rate");
    return r;
}

std::size_t cutAtUnloading(ShtbReductionResult& r) {
    if (r.strain.empty()) return 0;
    const std::size_t keep =
        static_cast<std::size_t>(std::max_element(r.strain.begin(), r.strain.end()) - r.strain.begin()) + 1;
    const std::size_t removed = r.strain.size() - keep;
    for (std::vector<double>* v : {&r.time, &r.incident, &r.reflected, &r.transmitted, &r.strainRate, &r.strainRate1Wave,
                                   &r.strain, &r.strain1Wave, &r.stressBack, &r.stressFront, &r.stressMean,
                                   &r.stressFrontLowPass, &r.equilibriumRatio})
        if (v->size() > keep) v->resize(keep);
    return removed;
}

} // namespace bedflow::material

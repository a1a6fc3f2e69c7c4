// material-analysis-bench: times the two operations the issue budgets, in
// one run, and says on what machine.
//   1. Johnson-Cook fit (original) of 8 curves x 2000 points (budget 0.5 s):
//      the study's law at its 8 conditions (293/273/253/233 K x 2.8e-4 and
//      350 1/s), plastic strain 0.002..0.25, 1 % Gaussian noise, seed 42.
//   2. SHTB reduction of a 100,000-sample record (budget 0.1 s): synth shtb
//      with the study's rig sampled every 20 ns (a 50 MS/s oscilloscope), first 100,000 samples.
// Only the fit and the reduction are timed (not the synthesis).
#include "bedflow/material/JohnsonCookFit.hpp"
#include "bedflow/material/ShtbReduction.hpp"
#include "bedflow/material/ShtbSynth.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <thread>

using namespace bedflow::material;

namespace {

std::string cpuModel() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
    return "unknown";
}

template <typename F>
double seconds(F&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace

int main() {
    std::printf("machine: %u hardware threads (nproc), CPU: %s\n", std::thread::hardware_concurrency(), cpuModel().c_str());
    const JohnsonCookParameters truth{609.0, 1008.5, 0.5787, 0.012822, 3.9};
    const JohnsonCookReference ref{2.8e-4, 293.0, 1700.0, BelowReference::Clamp};
    const JohnsonCookLaw law(truth, ref);
    std::mt19937_64 rng(42);
    std::normal_distribution<double> noise(0.0, 0.01);
    std::vector<FlowCurve> curves;
    for (double T : {293.0, 273.0, 253.0, 233.0})
        for (double rate : {2.8e-4, 350.0}) {
            FlowCurve c{"bench", rate, T, {}, {}};
            for (int k = 0; k < 2000; ++k) {
                const double e = 0.002 + (0.25 - 0.002) * k / 1999.0;
                c.plasticStrain.push_back(e);
                c.trueStress.push_back(law.flowStress(e, rate, T) * (1 + noise(rng)));
            }
            curves.push_back(std::move(c));
        }
    JohnsonCookFitResult fit;
    const double tFit = seconds([&] { fit = fitJohnsonCook(curves, ref); });
    std::printf("jc-fit original, 8 curves x 2000 points: %.4f s (budget 0.5 s: %s); A=%.1f B=%.1f n=%.4f C=%.5f, %zu unidentifiable\n",
                tFit, tFit < 0.5 ? "within" : "OVER", fit.parameters.A, fit.parameters.B, fit.parameters.n,
                fit.parameters.C, fit.unidentifiable.size());

    SpecimenLaw specimen;
    specimen.parameters = truth;
    specimen.reference = ref;
    ShtbSynthOptions o;
    o.samplingInterval = 2.0e-8;
    o.simulationStep = 2.0e-8;
    o.pretrigger = 2.0e-4;
    const ShtbRig rig = ShtbRig::study();
    const SyntheticShtbRecord rec = synthesizeShtb(rig, specimen, o);
    std::vector<double> time(rec.time.begin(), rec.time.begin() + std::min<std::size_t>(100000, rec.time.size()));
    std::map<std::string, std::vector<double>> gauges;
    for (const auto& [name, x] : rec.gauges) gauges[name].assign(x.begin(), x.begin() + time.size());
    ShtbReductionResult r;
    ShtbReductionOptions ro;
    const double tShtb = seconds([&] { r = reduceShtb(rig, time, gauges, ro, "bench"); });
    std::printf("shtb reduction, %zu samples: %.4f s (budget 0.1 s: %s); mean plastic strain rate %.1f 1/s\n",
                time.size(), tShtb, tShtb < 0.1 ? "within" : "OVER", r.meanPlasticStrainRate);
    ro.dispersionCorrection = true;
    const double tDisp = seconds([&] { r = reduceShtb(rig, time, gauges, ro, "bench"); });
    std::printf("shtb reduction with dispersion correction, %zu samples: %.4f s\n", time.size(), tDisp);
    return 0;
}

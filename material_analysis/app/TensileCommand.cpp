// tensile: engineering and true curves, proof stress, UTS, elongations,
// work-hardening rate, specific energy absorption, ECO-index.
#include "Commands.hpp"

#include "bedflow/material/CsvTable.hpp"
#include "bedflow/material/InputError.hpp"
#include "bedflow/material/TensileTest.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>

namespace bedflow::material::cli {
namespace {

struct TensileSettings {
    std::string curve, out, trueOut, plasticOut, plot;
    std::string strainColumn = "engineering_strain", stressColumn = "engineering_stress_MPa";
    double modulus = 0; //- [MPa], 0 = estimate
    double minStrain = -1; //- drop rows below this engineering strain (SHTB ring-up) [-]
    bool upToMaxStrain = false; //- drop rows after the largest strain (SHTB unloading)
    TensileTestOptions options;
};

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

void run(TensileSettings& s) {
    const CsvTable t = CsvTable::read(s.curve, {s.strainColumn, s.stressColumn});
    std::vector<double> e, sig;
    std::size_t end = t.rows();
    if (s.upToMaxStrain) {
        const auto& x = t.column(s.strainColumn);
        end = static_cast<std::size_t>(std::max_element(x.begin(), x.end()) - x.begin()) + 1;
    }
    for (std::size_t k = 0; k < end; ++k)
        if (t.column(s.strainColumn)[k] >= s.minStrain) {
            e.push_back(t.column(s.strainColumn)[k]);
            sig.push_back(t.column(s.stressColumn)[k]);
        }
    for (std::size_t k = 1; k < e.size(); ++k)
        if (!(e[k] > e[k - 1]))
            throw InputError::atLine(s.curve, t.lineOf(k), s.strainColumn, std::to_string(e[k]),
                                     "engineering strain increasing from row to row (previous " +
                                         std::to_string(e[k - 1]) + ")");
    for (double strain : s.options.energyStrains)
        if (!(strain > 0))
            throw InputError::atKey("tensile (command line)", "--energy-at", std::to_string(strain),
                                    "engineering strains > 0");
    if (s.modulus != 0) {
        if (!(s.modulus > 0))
            throw InputError::atKey("tensile (command line)", "--modulus", std::to_string(s.modulus),
                                    "a Young's modulus > 0 in MPa (or leave it out to estimate it)");
        s.options.elasticModulus = s.modulus;
    }
    const TensileTestResult r = analyseTensileTest(e, sig, s.options, s.curve);
    nlohmann::json j;
    j["file"] = s.curve;
    j["elastic_modulus_MPa"] = r.elasticModulus;
    j["elastic_modulus_source"] = r.modulusEstimated ? "estimated: slope between 10 % and 50 % of UTS" : "given (--modulus)";
    j["proof_stress_0.2_MPa"] = number(r.proofStress);
    j["ultimate_tensile_strength_MPa"] = r.ultimateTensileStrength;
    j["uniform_elongation"] = r.uniformElongation;
    j["total_elongation"] = r.totalElongation;
    j["total_elongation_note"] = "engineering strain at the last row, elastic part included";
    nlohmann::json energy = nlohmann::json::array();
    for (const auto& [strain, w] : r.energyAt) energy.push_back({{"engineering_strain", strain}, {"energy_MJ_per_m3", number(w)}});
    j["specific_energy_absorption"] = energy;
    j["energy_to_fracture_MJ_per_m3"] = r.energyToFracture;
    j["eco_index_energy_to_necking_MJ_per_m3"] = r.ecoIndexEnergyToNecking;
    j["eco_index_uts_times_uniform_elongation_MJ_per_m3"] = r.ecoIndexUtsTimesUniformElongation;
    if (!s.out.empty()) {
        std::ofstream out(staged(s.out, "--out"));
        if (!out) throw InputError(s.out + ": cannot open the file for writing (--out)");
        out << j.dump(2) << '\n';
    } else {
        std::cout << j.dump(2) << '\n';
    }
    const std::vector<std::string> comments{"made by material-analysis tensile from " + s.curve,
                                            "true curve to uniform elongation " + std::to_string(r.uniformElongation) +
                                                "; plastic_strain = true_strain - true_stress/E, E = " +
                                                std::to_string(r.elasticModulus) + " MPa"};
    if (!s.trueOut.empty())
        writeCsv(staged(s.trueOut, "--true-out"), comments, {"true_strain", "true_stress_MPa", "plastic_strain", "work_hardening_rate_MPa"},
                 {&r.trueStrain, &r.trueStress, &r.plasticStrain, &r.workHardeningRate});
    if (!s.plasticOut.empty())
        writeCsv(staged(s.plasticOut, "--plastic-out"), comments, {"plastic_strain", "true_stress_MPa"}, {&r.plasticStrain, &r.trueStress});
    if (!s.plot.empty())
        plotPng(s.plot, "tensile curve " + s.curve, "strain [-]", "stress [MPa]",
                {{"engineering", e, sig, true}, {"true (to uniform elongation)", r.trueStrain, r.trueStress, false}});
}

} // namespace

void addTensile(CLI::App& app) {
    auto s = std::make_shared<TensileSettings>();
    CLI::App* sub = app.add_subcommand("tensile", "Properties of an engineering stress-strain curve");
    sub->add_option("--curve", s->curve, "CSV with engineering strain and stress (MPa)")->required();
    sub->add_option("--strain-column", s->strainColumn, "column of engineering strain [-]");
    sub->add_option("--stress-column", s->stressColumn, "column of engineering stress [MPa]");
    sub->add_option("--modulus", s->modulus, "Young's modulus [MPa] (default: estimated)");
    sub->add_option("--min-strain", s->minStrain, "ignore rows below this engineering strain [-]");
    sub->add_flag("--up-to-max-strain", s->upToMaxStrain, "ignore rows after the largest strain (SHTB unloading)");
    sub->add_option("--energy-at", s->options.energyStrains, "engineering strains for W_s [-]")->delimiter(',');
    sub->add_option("--out", s->out, "properties JSON (default: standard output)");
    sub->add_option("--true-out", s->trueOut, "CSV true_strain,true_stress_MPa,plastic_strain,work_hardening_rate_MPa");
    sub->add_option("--plastic-out", s->plasticOut, "CSV plastic_strain,true_stress_MPa (for jc-fit)");
    sub->add_option("--plot", s->plot, "draw the curves into this PNG (needs gnuplot)");
    sub->callback([s]() { run(*s); });
}

} // namespace bedflow::material::cli

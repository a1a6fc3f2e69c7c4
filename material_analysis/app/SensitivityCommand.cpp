// sensitivity: rate_sensitivity and temperature_sensitivity at chosen true strains.
#include "Commands.hpp"

#include "bedflow/material/CsvTable.hpp"
#include "bedflow/material/InputError.hpp"
#include "bedflow/material/Sensitivity.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>

namespace bedflow::material::cli {
namespace {

struct SensitivitySettings {
    std::string manifest, out;
    std::vector<double> strains{0.05, 0.2};
};

void run(const SensitivitySettings& s) {
    for (double e : s.strains)
        if (!(e > 0 && std::isfinite(e)))
            throw InputError::atKey("sensitivity (command line)", "--strains", std::to_string(e), "true strains > 0");
    const TextTable manifest = TextTable::read(s.manifest, {"file", "strain_rate", "temperature"});
    std::vector<TrueCurve> curves;
    for (std::size_t r = 0; r < manifest.rows.size(); ++r) {
        const auto& row = manifest.rows[r];
        const std::size_t line = manifest.lines[r];
        TrueCurve c;
        c.name = row[manifest.index("file")];
        c.strainRate = parseFinite(row[manifest.index("strain_rate")], s.manifest, line, "strain_rate");
        if (!(c.strainRate > 0))
            throw InputError::atLine(s.manifest, line, "strain_rate", row[manifest.index("strain_rate")], "a strain rate > 0 (1/s)");
        c.temperature = parseFinite(row[manifest.index("temperature")], s.manifest, line, "temperature");
        if (!(c.temperature > 0))
            throw InputError::atLine(s.manifest, line, "temperature", row[manifest.index("temperature")], "an absolute temperature > 0 (K)");
        const std::string path = !c.name.empty() && c.name.front() == '/' ? c.name : directoryOf(s.manifest) + c.name;
        const CsvTable t = CsvTable::read(path, {"true_strain", "true_stress_MPa"});
        t.requireStrictlyIncreasing("true_strain");
        c.trueStrain = t.column("true_strain");
        c.trueStress = t.column("true_stress_MPa");
        curves.push_back(std::move(c));
    }
    const SensitivityResult r = computeSensitivities(curves, s.strains);
    nlohmann::json j;
    j["definitions"] = {{"rate_sensitivity", "d ln(sigma) / d ln(strain rate) at fixed temperature and true strain [-]"},
                        {"temperature_sensitivity", "d sigma / d T at fixed strain rate and true strain [MPa/K]"}};
    j["rate_sensitivity"] = nlohmann::json::array();
    for (const auto& v : r.rateSensitivity)
        j["rate_sensitivity"].push_back({{"temperature_K", v.groupValue}, {"true_strain", v.trueStrain}, {"value", v.value}, {"curves", v.curves}});
    j["temperature_sensitivity"] = nlohmann::json::array();
    for (const auto& v : r.temperatureSensitivity)
        j["temperature_sensitivity"].push_back({{"strain_rate_per_s", v.groupValue}, {"true_strain", v.trueStrain}, {"value_MPa_per_K", v.value}, {"curves", v.curves}});
    j["notes"] = r.notes;
    std::ofstream out(staged(s.out, "--out"));
    if (!out) throw InputError(s.out + ": cannot open the file for writing (--out)");
    out << j.dump(2) << '\n';
    std::cout << "sensitivity: wrote " << s.out << '\n';
}

} // namespace

void addSensitivity(CLI::App& app) {
    auto s = std::make_shared<SensitivitySettings>();
    CLI::App* sub = app.add_subcommand("sensitivity", "Strain-rate and temperature sensitivity at chosen true strains");
    sub->add_option("--curves", s->manifest, "manifest CSV file,strain_rate,temperature; curves true_strain,true_stress_MPa")->required();
    sub->add_option("--strains", s->strains, "true strains (default 0.05,0.2)")->delimiter(',');
    sub->add_option("--out", s->out, "result JSON")->required();
    sub->callback([s]() { run(*s); });
}

} // namespace bedflow::material::cli

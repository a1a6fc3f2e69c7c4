// jc-fracture: Johnson-Cook fracture strain D1-D5 from failure strains, with
// what the data cannot identify said (uniaxial tension: one triaxiality).
#include "Commands.hpp"

#include "bedflow/material/CsvTable.hpp"
#include "bedflow/material/InputError.hpp"
#include "bedflow/material/JohnsonCookFracture.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>

namespace bedflow::material::cli {
namespace {

struct FractureSettings {
    std::string failures, out;
    double referenceRate = 0, referenceTemperature = 0, meltingTemperature = 0;
    bool skipUnitChecks = false;
};

nlohmann::json estimateJson(const FractureEstimate& e) {
    return {{"value", e.identifiable ? nlohmann::json(e.value) : nlohmann::json()},
            {"standard_error", e.identifiable ? nlohmann::json(e.standardError) : nlohmann::json()},
            {"identifiable", e.identifiable},
            {"note", e.note}};
}

void run(const FractureSettings& s) {
    const JohnsonCookReference ref{s.referenceRate, s.referenceTemperature, s.meltingTemperature, BelowReference::Clamp};
    ref.validate("jc-fracture (command line)");
    const CsvTable t = CsvTable::read(s.failures, {"triaxiality", "strain_rate", "temperature", "failure_strain"});
    std::vector<FailurePoint> points;
    const std::string& skip = unitCheckOverride;
    for (std::size_t k = 0; k < t.rows(); ++k) {
        const FailurePoint q{t.column("triaxiality")[k], t.column("strain_rate")[k], t.column("temperature")[k],
                             t.column("failure_strain")[k]};
        const std::size_t line = t.lineOf(k);
        if (!(q.triaxiality > -1.0 / 3.0 && q.triaxiality < 5))
            throw InputError::atLine(s.failures, line, "triaxiality", fmt::format("{:g}", q.triaxiality),
                                     "a stress triaxiality above -1/3 (no fracture below it) and below 5");
        if (!(q.strainRate > 0))
            throw InputError::atLine(s.failures, line, "strain_rate", fmt::format("{:g}", q.strainRate), "a strain rate > 0 (1/s)");
        const bool celsius = q.temperature < 60;
        if (!(q.temperature > 0 && q.temperature < ref.meltingTemperature) || (celsius && !s.skipUnitChecks))
            throw InputError::atLine(s.failures, line, "temperature", fmt::format("{:g}", q.temperature),
                                     fmt::format("an absolute temperature in K below the melting temperature {:g} K",
                                                 ref.meltingTemperature) +
                                         (celsius ? std::string(": it looks like degrees Celsius") + (q.temperature > 0 ? skip : "") : ""));
        if (!(q.failureStrain > 0) || (q.failureStrain > 5 && !s.skipUnitChecks))
            throw InputError::atLine(s.failures, line, "failure_strain", fmt::format("{:g}", q.failureStrain),
                                     "an equivalent plastic strain at failure, 0 < eps_f <= 5" +
                                         std::string(q.failureStrain > 5 ? ": it looks like percent" + skip : ""));
        points.push_back(q);
    }
    const JohnsonCookFractureFit f = fitJohnsonCookFracture(points, ref);
    nlohmann::json j;
    j["equation"] = "eps_f = [D1 + D2 exp(D3 eta)] [1 + D4 ln(epsdot/epsdot0)] [1 + D5 T*], T* clamped at 0 below T0";
    j["reference"] = {{"strain_rate_per_s", ref.strainRate}, {"temperature_K", ref.temperature},
                      {"melting_temperature_K", ref.meltingTemperature}};
    for (int k = 0; k < 5; ++k) j["D" + std::to_string(k + 1)] = estimateJson(f.D[k]);
    j["levels"] = nlohmann::json::array();
    for (const auto& l : f.levels)
        j["levels"].push_back({{"triaxiality", l.triaxiality}, {"D1_plus_D2_exp_D3_eta", estimateJson(l.bracket)}});
    j["distinct_triaxialities"] = f.triaxialities;
    j["distinct_strain_rates"] = f.rates;
    j["distinct_temperatures"] = f.temperatures;
    j["residual_standard_deviation"] = f.residualStandardDeviation;
    j["converged"] = f.converged;
    j["points"] = points.size();
    std::ofstream out(staged(s.out, "--out"));
    out << j.dump(2) << '\n';
    if (!out) throw InputError(s.out + ": write failed (--out)");
    std::cout << "jc-fracture: " << points.size() << " failures, " << f.triaxialities << " triaxialities; wrote " << s.out << '\n';
    for (int k = 0; k < 5; ++k)
        std::cout << "  D" << k + 1 << ": "
                  << (f.D[k].identifiable ? fmt::format("{:.4g} +- {:.2g}", f.D[k].value, f.D[k].standardError)
                                          : "not identifiable: " + f.D[k].note)
                  << '\n';
    for (const auto& l : f.levels)
        std::cout << "  D1 + D2 exp(D3 * " << l.triaxiality << ") = " << fmt::format("{:.4g} +- {:.2g}", l.bracket.value, l.bracket.standardError) << '\n';
    if (!f.converged) {
        std::cerr << "material-analysis jc-fracture: warning: the fit did not converge\n";
        setExitCode(4);
    }
}

} // namespace

void addFracture(CLI::App& app) {
    auto s = std::make_shared<FractureSettings>();
    CLI::App* sub = app.add_subcommand("jc-fracture", "Johnson-Cook fracture strain D1-D5 from failure strains");
    sub->add_option("--failures", s->failures, "CSV triaxiality,strain_rate,temperature,failure_strain (-, 1/s, K, -)")->required();
    sub->add_option("--reference-rate", s->referenceRate, "reference strain rate epsdot0 [1/s]")->required();
    sub->add_option("--reference-temperature", s->referenceTemperature, "reference temperature T0 [K]")->required();
    sub->add_option("--melting-temperature", s->meltingTemperature, "melting temperature Tm [K]")->required();
    sub->add_option("--out", s->out, "result JSON")->required();
    sub->add_flag("--skip-unit-checks", s->skipUnitChecks, "accept failure strains that look like percent, temperatures like degrees C");
    sub->callback([s]() { run(*s); });
}

} // namespace bedflow::material::cli

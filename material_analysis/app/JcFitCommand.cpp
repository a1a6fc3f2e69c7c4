// jc-fit: Johnson-Cook (original or modified) from a manifest of flow curves.
//
//   material-analysis jc-fit --curves manifest.csv --reference-rate R
//     --reference-temperature T0 --melting-temperature Tm --model original --out fit.json
//
// manifest.csv: file,strain_rate,temperature (paths relative to the manifest,
// rate in 1/s, temperature in K); each curve: plastic_strain,true_stress_MPa
// (or true_strain,true_stress_MPa with --strain-measure total --modulus E).
#include "Commands.hpp"

#include "bedflow/material/CsvTable.hpp"
#include "bedflow/material/InputError.hpp"
#include "bedflow/material/ModifiedJohnsonCook.hpp"

#include <nlohmann/json.hpp>
#include <algorithm>
#include <map>
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

namespace bedflow::material::cli {
namespace {

struct JcFitSettings {
    std::string manifest, out, model = "original", strainMeasure = "plastic", belowReference = "clamp", plot;
    double referenceRate = 0, referenceTemperature = 0, meltingTemperature = 0;
    double modulus = 0; //- [MPa], for --strain-measure total
    bool skipUnitChecks = false;
    int bootstrap = 200;
    std::string lsDynaCard, abaqusCard, fracture;
    double taylorQuinney = 0, adiabaticRate = 10; //- beta [-] (0 = isothermal), from this rate on [1/s]
    double density = 0, cardModulus = 0, poissonRatio = 0.3, specificHeat = 0; //- kg/m^3, MPa, -, J/(kg K)
    unsigned bootstrapSeed = 1;
    JohnsonCookFitOptions options;
};

std::vector<FlowCurve> readCurves(const JcFitSettings& s, const JohnsonCookReference& ref) {
    const TextTable manifest = TextTable::read(s.manifest, {"file", "strain_rate", "temperature"});
    const std::size_t cFile = manifest.index("file"), cRate = manifest.index("strain_rate"),
                      cTemp = manifest.index("temperature");
    std::vector<FlowCurve> curves;
    std::map<std::string, std::size_t> seen; // file -> manifest line
    const std::string& skip = unitCheckOverride;
    for (std::size_t r = 0; r < manifest.rows.size(); ++r) {
        const auto& row = manifest.rows[r];
        const std::size_t line = manifest.lines[r];
        FlowCurve c;
        c.name = row[cFile];
        if (c.name.empty())
            throw InputError::atLine(s.manifest, line, "file", "", "a curve file path relative to the manifest");
        c.strainRate = parseFinite(row[cRate], s.manifest, line, "strain_rate");
        if (!(c.strainRate > 0))
            throw InputError::atLine(s.manifest, line, "strain_rate", row[cRate], "a strain rate > 0 (1/s)");
        c.temperature = parseFinite(row[cTemp], s.manifest, line, "temperature");
        const bool celsius = c.temperature > -273.15 && c.temperature < 60;
        if (!(c.temperature > 0 && c.temperature < ref.meltingTemperature) || (celsius && !s.skipUnitChecks))
            throw InputError::atLine(s.manifest, line, "temperature", row[cTemp],
                                     "an absolute temperature in K, 0 < T < melting temperature " +
                                         fmt::format("{:g}", ref.meltingTemperature) + " K" +
                                         (celsius ? fmt::format(": it looks like degrees Celsius ({:g} K?){}",
                                                                c.temperature + 273.15, c.temperature > 0 ? skip : "")
                                                  : ""));
        if (const auto [it, fresh] = seen.emplace(c.name, line); !fresh)
            throw InputError::atLine(s.manifest, line, "file", c.name,
                                     "each curve once (it is also on line " + std::to_string(it->second) + ")");
        const std::string path = c.name.front() == '/' ? c.name : directoryOf(s.manifest) + c.name;
        if (!std::ifstream(path))
            throw InputError::atLine(s.manifest, line, "file", c.name,
                                     "a readable curve file, path relative to the manifest (looked for " + path + ")");
        if (s.strainMeasure == "plastic") {
            const CsvTable t = CsvTable::read(path, {"plastic_strain", "true_stress_MPa"});
            c.plasticStrain = t.column("plastic_strain");
            c.trueStress = t.column("true_stress_MPa");
        } else {
            const CsvTable t = CsvTable::read(path, {"true_strain", "true_stress_MPa"});
            c.trueStress = t.column("true_stress_MPa");
            const auto& e = t.column("true_strain");
            for (std::size_t k = 0; k < e.size(); ++k) c.plasticStrain.push_back(e[k] - c.trueStress[k] / s.modulus);
        }
        if (!s.skipUnitChecks) {
            const double eMax = *std::max_element(c.plasticStrain.begin(), c.plasticStrain.end());
            const double sMax = *std::max_element(c.trueStress.begin(), c.trueStress.end());
            const std::string strainColumn = s.strainMeasure == "plastic" ? "plastic_strain" : "true_strain";
            if (eMax > 5)
                throw InputError::atLine(path, 0, strainColumn, fmt::format("{:g}", eMax),
                                         "a strain (at most 5): it looks like " +
                                             std::string(eMax > 1000 ? "microstrain (divide by 1e6)" : "percent (divide by 100)") + skip);
            if (sMax > 20000)
                throw InputError::atLine(path, 0, "true_stress_MPa", fmt::format("{:g}", sMax),
                                         "MPa, at most 20000: it looks like " +
                                             std::string(sMax > 2e7 ? "Pa (divide by 1e6)" : "kPa (divide by 1000)") + skip);
        }
        for (std::size_t k = 0; k < c.trueStress.size(); ++k)
            if (c.trueStress[k] < 0)
                throw InputError::atLine(path, 0, "true_stress_MPa", fmt::format("{:g} (data row {})", c.trueStress[k], k + 1),
                                         "a flow stress >= 0 (a tensile flow curve; a negative one is a sign error)");
        curves.push_back(std::move(c));
    }
    return curves;
}

nlohmann::json estimateJson(const ParameterEstimate& e) {
    nlohmann::json j;
    j["value"] = e.held ? nlohmann::json() : nlohmann::json(e.value);
    j["identifiable"] = e.identifiable;
    j["held"] = e.held;
    if (e.held) j["held_at"] = e.value;
    if (std::isfinite(e.standardError)) {
        j["standard_error"] = e.standardError;
        j["ci95"] = {e.lower95, e.upper95};
    } else {
        j["standard_error"] = nlohmann::json();
        j["ci95"] = nlohmann::json();
    }
    return j;
}

nlohmann::json curvesJson(const std::vector<CurveFitError>& curves, const std::vector<FlowCurve>& input) {
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t i = 0; i < curves.size(); ++i) {
        const auto& c = curves[i];
        const std::size_t rows = i < input.size() ? input[i].plasticStrain.size() : c.points;
        list.push_back({{"file", c.name}, {"strain_rate", c.strainRate}, {"temperature", c.temperature},
                        {"points", c.points}, {"rows_in_file", rows}, {"rows_left_out", rows - c.points},
                        {"relative_error", c.relativeError}});
    }
    return list;
}

// What the cards need besides the fit, checked before any fitting: the
// material constants, and the fracture constants of a jc-fracture result.
struct CardInputs {
    std::array<double, 5> D{0, 0, 0, 0, 0};
    std::string fractureNote;
};

CardInputs cardInputs(const JcFitSettings& s) {
    const std::string where = "jc-fit (command line)";
    if (!(s.density > 0 && s.density < 1e5))
        throw InputError::atKey(where, "--density", fmt::format("{:g}", s.density), "a density in kg/m^3, 0 < rho < 1e5");
    if (!(s.cardModulus > 1000 && s.cardModulus < 2e6))
        throw InputError::atKey(where, "--elastic-modulus", fmt::format("{:g}", s.cardModulus),
                                "a Young's modulus in MPa, 1000 < E < 2e6");
    if (!(s.poissonRatio > 0 && s.poissonRatio < 0.5))
        throw InputError::atKey(where, "--poisson-ratio", fmt::format("{:g}", s.poissonRatio), "0 < nu < 0.5");
    if (!(s.specificHeat >= 0))
        throw InputError::atKey(where, "--specific-heat", fmt::format("{:g}", s.specificHeat),
                                "a specific heat >= 0 in J/(kg K) (0: not written)");
    // Fracture constants from a jc-fracture result: identified ones as they
    // are; with one triaxiality only the bracket D1 + D2 exp(D3 eta) is
    // known, written as D1 with D2 = D3 = 0 (no triaxiality dependence: an
    // assumption, said in the card); unidentified D4, D5 as 0.
    CardInputs in{{0, 0, 0, 0, 0}, " no fracture constants (D1-D5 = 0: no failure);"};
    auto& D = in.D;
    auto& fractureNote = in.fractureNote;
    if (!s.fracture.empty()) {
        std::ifstream file(s.fracture);
        if (!file) throw InputError::atKey("jc-fit (command line)", "--fracture", s.fracture, "a readable jc-fracture result JSON");
        nlohmann::json f;
        try {
            file >> f;
        } catch (const nlohmann::json::exception& e) {
            throw InputError(s.fracture + ": not valid JSON (" + std::string(e.what()) + "); allowed: the --out of jc-fracture");
        }
        auto value = [&](const std::string& key) -> std::optional<double> {
            if (!f.contains(key) || !f[key].is_object() || !f[key].contains("value"))
                throw InputError(s.fracture + ": missing key '" + key + ".value'; allowed: the --out of jc-fracture");
            return f[key]["value"].is_number() ? std::optional<double>(f[key]["value"].get<double>()) : std::nullopt;
        };
        const auto d1 = value("D1"), d2 = value("D2"), d3 = value("D3"), d4 = value("D4"), d5 = value("D5");
        fractureNote = " fracture from " + s.fracture +
                       " (D3 for exp(D3 eta), eta = mean stress / equivalent stress, tension positive, as Johnson and Cook"
                       " 1985: check the solver's sign of the triaxiality):";
        if (d1 && d2 && d3) {
            D[0] = *d1, D[1] = *d2, D[2] = *d3;
        } else if (f.contains("levels") && f["levels"].size() == 1) {
            D[0] = f["levels"][0]["D1_plus_D2_exp_D3_eta"]["value"].get<double>();
            fractureNote += fmt::format(" one triaxiality ({:g}): D1 = the bracket {:g}, D2 = D3 = 0 (no triaxiality dependence"
                                        " assumed);", f["levels"][0]["triaxiality"].get<double>(), D[0]);
        } else {
            throw InputError(s.fracture + ": D1-D3 not identified and not one triaxiality level; allowed: a fit with D1-D3, "
                             "or with one triaxiality");
        }
        D[3] = d4.value_or(0.0);
        D[4] = d5.value_or(0.0);
        if (!d4) fractureNote += " D4 not identified, 0;";
        if (!d5) fractureNote += " D5 not identified, 0;";
    }
    return in;
}

// Material cards in the (tonne, mm, s, N, MPa, K) unit system: the law as
// fitted, held parameters at their held values with a comment saying so.
void writeCards(const JcFitSettings& s, const JohnsonCookFitResult& fit, const JohnsonCookReference& ref,
                const CardInputs& in) {
    const auto& D = in.D;
    const auto p = fit.parameters.asArray();
    std::string held;
    for (int k = 0; k < 5; ++k)
        if (fit.estimates[k].held)
            held += fmt::format(" {} not identified from the data, held at {:g};", JohnsonCookParameters::names[k], p[k]);
    const double rho = s.density * 1e-12;            // tonne/mm^3
    const double G = s.cardModulus / (2 * (1 + s.poissonRatio));
    const double cp = s.specificHeat * 1e6;          // mm^2/(s^2 K)
    const std::string& fractureNote = in.fractureNote;
    const std::string origin = "fitted by material-analysis jc-fit from " + s.manifest +
                               "; units tonne, mm, s, N, MPa, K; T* clamped below the reference;" + held + fractureNote;
    if (!s.lsDynaCard.empty()) {
        std::ofstream out(cli::staged(s.lsDynaCard, "--lsdyna-card"));
        auto row = [&out](std::initializer_list<double> v) {
            for (double x : v) { // fixed 10-character fields
                std::string f = fmt::format("{:.5g}", x);
                for (int digits = 4; f.size() > 10 && digits > 0; --digits) f = fmt::format("{:.{}g}", x, digits);
                out << fmt::format("{:>10}", f);
            }
            out << '\n';
        };
        out << "$ " << origin << "\n$ solid elements also need an equation of state (*EOS), not written here\n"
            << "*MAT_JOHNSON_COOK\n$      mid        ro         g         e        pr       dtf        vp    rateop\n";
        row({1, rho, G, s.cardModulus, s.poissonRatio, 0, 0, 0});
        out << "$        a         b         n         c         m        tm        tr      epso\n";
        row({p[0], p[1], p[2], p[3], p[4], ref.meltingTemperature, ref.temperature, ref.strainRate});
        out << "$       cp        pc     spall        it        d1        d2        d3        d4\n";
        row({cp, 0, 0, 0, D[0], D[1], D[2], D[3]});
        out << "$       d5\n";
        row({D[4]});
        out << "*END\n";
        if (!out) throw InputError(s.lsDynaCard + ": write failed (--lsdyna-card)");
    }
    if (!s.abaqusCard.empty()) {
        std::ofstream out(cli::staged(s.abaqusCard, "--abaqus-card"));
        out << "** " << origin << "\n*MATERIAL, NAME=JC_FIT\n*DENSITY\n" << fmt::format("{:g},\n", rho)
            << "*ELASTIC\n" << fmt::format("{:g}, {:g}\n", s.cardModulus, s.poissonRatio)
            << "*PLASTIC, HARDENING=JOHNSON COOK\n"
            << fmt::format("{:g}, {:g}, {:g}, {:g}, {:g}, {:g}\n", p[0], p[1], p[2], p[4], ref.meltingTemperature,
                           ref.temperature)
            << "*RATE DEPENDENT, TYPE=JOHNSON COOK\n" << fmt::format("{:g}, {:g}\n", p[3], ref.strainRate);
        if (s.specificHeat > 0) out << "*SPECIFIC HEAT\n" << fmt::format("{:g},\n", cp);
        if (!s.fracture.empty())
            out << "*DAMAGE INITIATION, CRITERION=JOHNSON COOK\n"
                << "** Abaqus writes d1 + d2 exp(-d3 eta): d3 = -D3\n"
                << fmt::format("{:g}, {:g}, {:g}, {:g}, {:g}, {:g}, {:g}, {:g}\n", D[0], D[1], -D[2], D[3], D[4],
                               ref.meltingTemperature, ref.temperature, ref.strainRate);
        if (!out) throw InputError(s.abaqusCard + ": write failed (--abaqus-card)");
    }
}

void run(const JcFitSettings& s) {
    JohnsonCookReference ref{s.referenceRate, s.referenceTemperature, s.meltingTemperature,
                             parseBelowReference(s.belowReference, "jc-fit --below-reference")};
    ref.validate("jc-fit (command line)");
    if (s.strainMeasure == "total" && !(s.modulus > 0 && std::isfinite(s.modulus)))
        throw InputError::atKey("jc-fit (command line)", "--modulus", std::to_string(s.modulus),
                                "a Young's modulus > 0 in MPa, required with --strain-measure total");
    if (!(s.options.maxPlasticStrain > s.options.minPlasticStrain))
        throw InputError::atKey("jc-fit (command line)", "--max-plastic-strain",
                                std::to_string(s.options.maxPlasticStrain),
                                "a value above --min-plastic-strain " + std::to_string(s.options.minPlasticStrain));
    if (s.taylorQuinney != 0) {
        const std::string where = "jc-fit (command line)";
        if (!(s.taylorQuinney > 0 && s.taylorQuinney <= 1))
            throw InputError::atKey(where, "--taylor-quinney", fmt::format("{:g}", s.taylorQuinney),
                                    "a fraction of plastic work turned into heat, 0 < beta <= 1 (typically 0.9)");
        if (s.model != "original")
            throw InputError::atKey(where, "--taylor-quinney", fmt::format("{:g}", s.taylorQuinney),
                                    "with --model original only (the modified model's coefficients take one temperature per curve)");
        if (!(s.density > 0 && s.density < 1e5) || !(s.specificHeat > 0))
            throw InputError::atKey(where, s.density > 0 ? "--specific-heat" : "--density",
                                    fmt::format("{:g}", s.density > 0 ? s.specificHeat : s.density),
                                    "--density (kg/m^3) and --specific-heat (J/(kg K)) > 0, needed by --taylor-quinney");
        if (!(s.adiabaticRate > 0))
            throw InputError::atKey(where, "--adiabatic-rate", fmt::format("{:g}", s.adiabaticRate), "a strain rate > 0 (1/s)");
    }
    std::vector<FlowCurve> curves = readCurves(s, ref);
    nlohmann::json heating = nlohmann::json::array();
    if (s.taylorQuinney > 0)
        for (auto& c : curves)
            if (c.strainRate >= s.adiabaticRate) {
                applyTaylorQuinney(c, s.taylorQuinney, s.density, s.specificHeat);
                const double rise = c.temperatureAlong.back() - c.temperature;
                if (c.temperatureAlong.back() >= ref.meltingTemperature)
                    throw InputError(c.name + ": the Taylor-Quinney temperature reaches " +
                                     fmt::format("{:g} K", c.temperatureAlong.back()) + ", the melting temperature " +
                                     fmt::format("{:g} K", ref.meltingTemperature) + "; allowed: a rise that stays below it (check --density and --specific-heat units)");
                heating.push_back({{"file", c.name}, {"temperature_rise_K", rise}});
            }
    if ((!s.lsDynaCard.empty() || !s.abaqusCard.empty()) && s.model != "original")
        throw InputError::atKey("jc-fit (command line)", s.lsDynaCard.empty() ? "--abaqus-card" : "--lsdyna-card",
                                "--model " + s.model, "--model original (the cards' Johnson-Cook is the original law)");
    const bool cards = !s.lsDynaCard.empty() || !s.abaqusCard.empty();
    const CardInputs cardIn = cards ? cardInputs(s) : CardInputs{};
    if (s.bootstrap < 0)
        throw InputError::atKey("jc-fit (command line)", "--bootstrap", std::to_string(s.bootstrap),
                                "a number of resamples >= 0 (0 = intervals from the residuals only)");
    JohnsonCookFitResult fit = fitJohnsonCook(curves, ref, s.options);
    // Intervals from the scatter between specimens, and identifiability judged
    // from them: a C or m the bootstrap cannot pin down is held and refitted.
    JohnsonCookBootstrap boot;
    if (s.bootstrap > 0) {
        boot = bootstrapJohnsonCook(curves, ref, s.options, fit, {s.bootstrap, s.bootstrapSeed});
        JohnsonCookFitOptions o = s.options;
        o.holdC = fit.estimates[3].held || (boot.possible && !boot.intervals[3].identifiable);
        o.holdM = fit.estimates[4].held || (boot.possible && !boot.intervals[4].identifiable);
        if (o.holdC != fit.estimates[3].held || o.holdM != fit.estimates[4].held) {
            fit = fitJohnsonCook(curves, ref, o);
            boot = bootstrapJohnsonCook(curves, ref, o, fit, {s.bootstrap, s.bootstrapSeed});
        }
    }

    nlohmann::json j;
    j["reference"] = {{"strain_rate_per_s", ref.strainRate}, {"temperature_K", ref.temperature},
                      {"melting_temperature_K", ref.meltingTemperature},
                      {"below_reference", toString(ref.belowReference)}};
    j["strain_window"] = {s.options.minPlasticStrain,
                          std::isfinite(s.options.maxPlasticStrain) ? nlohmann::json(s.options.maxPlasticStrain)
                                                                    : nlohmann::json()};
    j["unidentifiable"] = fit.unidentifiable;
    if (s.taylorQuinney > 0)
        j["adiabatic_heating"] = {{"taylor_quinney_beta", s.taylorQuinney}, {"density_kg_per_m3", s.density},
                                  {"specific_heat_J_per_kg_K", s.specificHeat},
                                  {"from_strain_rate_per_s", s.adiabaticRate},
                                  {"rule", "T = T_test + beta/(rho c) integral sigma d eps_p from the curve's first point"},
                                  {"curves", heating}};
    nlohmann::json original;
    std::vector<std::string> problems; // the fit is written, but not to be trusted
    for (int k = 0; k < 5; ++k) {
        const auto& e = fit.estimates[k];
        const std::string name = JohnsonCookParameters::names[k];
        original[name] = estimateJson(e);
        if (boot.possible && !e.held) {
            const auto& iv = boot.intervals[k];
            original[name]["ci95_residuals_only"] = original[name]["ci95"];
            original[name]["standard_error"] = iv.standardError;
            original[name]["ci95"] = {iv.lower95, iv.upper95};
            original[name]["identifiable"] = iv.identifiable;
        }
        const double lo = s.options.lower[k], hi = s.options.upper[k];
        const bool atBound = !e.held && (std::abs(e.value - lo) <= 1e-6 * std::max(1.0, std::abs(lo)) ||
                                         std::abs(e.value - hi) <= 1e-6 * std::max(1.0, std::abs(hi)));
        original[name]["at_bound"] = atBound;
        if (atBound)
            problems.push_back(name + " = " + fmt::format("{:g}", e.value) + " ends on its bound [" +
                               fmt::format("{:g}, {:g}", lo, hi) + "]: the data push it outside the allowed range");
    }
    if (boot.possible) {
        j["interval_method"] = fmt::format(
            "cluster bootstrap: curves resampled within {} test conditions ({} with replicates), {} resamples, "
            "percentile intervals widened by {:.3f}", boot.conditions, boot.replicatedConditions, boot.resamples,
            boot.widening);
        if (boot.failedResamples > s.bootstrap / 10)
            problems.push_back(fmt::format("{} of {} bootstrap resamples failed to fit", boot.failedResamples, s.bootstrap));
    } else {
        j["interval_method"] = "asymptotic, from the residuals only" +
                               std::string(s.bootstrap > 0 ? " (" + boot.reason + ")" : " (--bootstrap 0)") +
                               ": too narrow when specimens scatter; test replicates for honest intervals";
        if (s.bootstrap > 0)
            std::cerr << "material-analysis jc-fit: notice: " << boot.reason
                      << "; the intervals come from the residuals only and are too narrow if specimens scatter\n";
    }
    if (fit.summary.status != FitStatus::Converged)
        problems.push_back("the solver did not converge (" + toString(fit.summary.status) + ": " + fit.summary.message + ")");
    const auto staged = fit.staged.asArray();
    nlohmann::json stagedJson;
    for (int k = 0; k < 5; ++k) stagedJson[JohnsonCookParameters::names[k]] = staged[k];
    j["units"] = {{"A", "MPa"}, {"B", "MPa"}, {"n", "-"}, {"C", "-"}, {"m", "-"}};
    j["residual_definition"] = "(sigma_model - sigma) / sigma; relative_error = mean |residual| per curve";

    std::unique_ptr<ModifiedJohnsonCookFitResult> mod;
    if (s.model == "original") {
        j["model"] = "original";
        j["equation"] = "sigma = (A + B eps_p^n) (1 + C ln(epsdot/epsdot0)) (1 - T*^m)";
        for (int k = 0; k < 5; ++k) {
            const auto& e = fit.estimates[k];
            j[JohnsonCookParameters::names[k]] = e.held ? nlohmann::json() : nlohmann::json(e.value);
        }
        j["parameters"] = original;
        j["staged_estimate"] = stagedJson;
        j["status"] = toString(fit.summary.status);
        j["solver_message"] = fit.summary.message;
        j["iterations"] = fit.summary.iterations;
        j["residual_standard_deviation"] = fit.summary.residualStandardDeviation;
        j["points"] = fit.summary.points;
        j["curves"] = curvesJson(fit.curves, curves);
    } else {
        mod = std::make_unique<ModifiedJohnsonCookFitResult>(fitModifiedJohnsonCook(curves, ref, fit, s.options));
        const auto& p = mod->parameters;
        j["model"] = "modified";
        j["equation"] = "sigma = (A_i + B_i eps_p^n_i) (1 + C ln epsdot*) (1 - T*^m), "
                        "X_i = X0 + X1 ln epsdot* + X2 T* + X3 ln epsdot* T*";
        for (int k = 0; k < 4; ++k) {
            j["A" + std::to_string(k)] = p.A[k];
            j["B" + std::to_string(k)] = p.B[k];
            j["n" + std::to_string(k)] = p.n[k];
        }
        j["C"] = fit.estimates[3].held ? nlohmann::json() : nlohmann::json(p.C);
        j["m"] = p.mIdentifiable ? nlohmann::json(p.m) : nlohmann::json();
        j["C_and_m_from"] = "the original Johnson-Cook fit below (held during the modified fit)";
        j["original_fit"] = original;
        j["status"] = toString(mod->summary.status);
        j["solver_message"] = mod->summary.message;
        j["iterations"] = mod->summary.iterations;
        j["residual_standard_deviation"] = mod->summary.residualStandardDeviation;
        j["points"] = mod->summary.points;
        j["curves"] = curvesJson(mod->curves, curves);
        // The 12 coefficients' intervals from the same cluster bootstrap: the
        // original fit (its held set) and the modified fit on each resample.
        if (boot.possible) {
            std::vector<std::string> names;
            std::vector<double> best;
            for (const char* x : {"A", "B", "n"})
                for (int k = 0; k < 4; ++k) {
                    names.push_back(x + std::to_string(k));
                    const auto& arr = *x == 'A' ? p.A : *x == 'B' ? p.B : p.n;
                    best.push_back(arr[k]);
                }
            const JohnsonCookFitOptions o = resampleOptions(s.options, fit);
            const ClusterBootstrap mb = clusterBootstrap(
                curves, best,
                [&](const std::vector<FlowCurve>& sample) -> std::optional<std::vector<double>> {
                    const JohnsonCookFitResult orig = fitJohnsonCook(sample, ref, o);
                    const ModifiedJohnsonCookFitResult r = fitModifiedJohnsonCook(sample, ref, orig, o);
                    if (r.summary.status == FitStatus::Failed) return std::nullopt;
                    std::vector<double> v;
                    for (const auto* arr : {&r.parameters.A, &r.parameters.B, &r.parameters.n})
                        v.insert(v.end(), arr->begin(), arr->end());
                    return v;
                },
                {s.bootstrap, s.bootstrapSeed}, s.options.maxRelativeStandardError);
            nlohmann::json iv;
            for (std::size_t k = 0; k < names.size(); ++k)
                iv[names[k]] = {{"value", best[k]}, {"standard_error", mb.intervals[k].standardError},
                                {"ci95", {mb.intervals[k].lower95, mb.intervals[k].upper95}}};
            j["coefficient_intervals"] = iv;
            j["coefficient_intervals_method"] =
                fmt::format("cluster bootstrap, {} resamples ({} failed), widened by {:.3f}", mb.resamples,
                            mb.failedResamples, mb.widening);
            if (mb.failedResamples > s.bootstrap / 10)
                problems.push_back(fmt::format("{} of {} bootstrap resamples of the modified fit failed", mb.failedResamples,
                                               s.bootstrap));
        } else {
            j["coefficient_intervals"] = nullptr;
            j["coefficient_intervals_method"] = "none: " + (s.bootstrap > 0 ? boot.reason : std::string("--bootstrap 0"));
        }
    }
    if (mod && mod->summary.status != FitStatus::Converged)
        problems.push_back("the modified fit's solver did not converge (" + toString(mod->summary.status) + ": " +
                           mod->summary.message + ")");
    j["problems"] = problems;
    if (cards) writeCards(s, fit, ref, cardIn);
    std::ofstream out(cli::staged(s.out, "--out"));
    if (!out) throw InputError(s.out + ": cannot open the file for writing (--out)");
    out << j.dump(2) << '\n';
    for (const auto& p : problems) std::cerr << "material-analysis jc-fit: warning: " << p << '\n';
    if (!problems.empty()) setExitCode(4);

    std::cout << "jc-fit (" << s.model << "): " << toString(fit.summary.status) << ", "
              << curves.size() << " curves, " << fit.summary.points << " points; wrote " << s.out << '\n';
    std::size_t rows = 0, used = 0;
    for (std::size_t i = 0; i < curves.size(); ++i) {
        rows += curves[i].plasticStrain.size();
        used += fit.curves[i].points;
    }
    if (rows > used)
        std::cout << "jc-fit: " << rows - used << " of " << rows << " rows left out (outside the fit window: plastic strain in ["
                  << s.options.minPlasticStrain << ", " << s.options.maxPlasticStrain
                  << "] and > 0, stress > 0; per curve in " << s.out << ")\n";
    for (const auto& name : fit.unidentifiable)
        std::cout << "jc-fit: " << name
                  << " is unidentifiable from these data (covariance); it is held, not fitted\n";

    if (!s.plot.empty()) {
        std::vector<PlotSeries> series;
        const auto params = fit.parameters.asArray();
        for (const auto& c : curves) {
            const FlowCurve w = window(c, s.options.minPlasticStrain, s.options.maxPlasticStrain);
            const std::string label = std::to_string(static_cast<int>(c.temperature)) + " K, " +
                                      fmtRate(c.strainRate);
            series.push_back({label + " data", w.plasticStrain, w.trueStress, true});
            PlotSeries model{label + " fit", w.plasticStrain, {}, false};
            const double L = ref.logRate(c.strainRate);
            for (std::size_t k = 0; k < w.plasticStrain.size(); ++k) {
                const double e = w.plasticStrain[k], Ts = ref.homologous(w.temperatureAt(k));
                model.y.push_back(mod ? mod->parameters.flowStress(e, L, Ts, ref.belowReference)
                                      : JohnsonCookLaw::evaluate(params.data(), e, L, Ts, ref.belowReference, nullptr));
            }
            series.push_back(std::move(model));
        }
        plotPng(s.plot, "Johnson-Cook (" + s.model + ") fit", "equivalent plastic strain [-]",
                "true stress [MPa]", series);
    }
}

} // namespace

void addJcFit(CLI::App& app) {
    auto s = std::make_shared<JcFitSettings>();
    CLI::App* sub = app.add_subcommand("jc-fit", "Fit the original or modified Johnson-Cook law to flow curves");
    sub->add_option("--curves", s->manifest, "manifest CSV: file,strain_rate,temperature (1/s, K)")->required();
    sub->add_option("--reference-rate", s->referenceRate, "reference strain rate epsdot0 [1/s]")->required();
    sub->add_option("--reference-temperature", s->referenceTemperature, "reference temperature T0 [K]")->required();
    sub->add_option("--melting-temperature", s->meltingTemperature, "melting temperature Tm [K]")->required();
    sub->add_option("--model", s->model, "original or modified")->check(CLI::IsMember({"original", "modified"}));
    sub->add_option("--out", s->out, "result JSON")->required();
    sub->add_option("--strain-measure", s->strainMeasure,
                    "plastic (curves: plastic_strain,true_stress_MPa) or total (true_strain,true_stress_MPa; needs --modulus)")
        ->check(CLI::IsMember({"plastic", "total"}));
    sub->add_option("--modulus", s->modulus, "Young's modulus [MPa] for --strain-measure total");
    sub->add_option("--min-plastic-strain", s->options.minPlasticStrain, "fit window start [-]");
    sub->add_option("--max-plastic-strain", s->options.maxPlasticStrain, "fit window end [-]");
    sub->add_option("--below-reference", s->belowReference,
                    "T < T0: clamp (T* -> 0, default) or odd (theta = -|T*|^m)")
        ->check(CLI::IsMember({"clamp", "odd"}));
    sub->add_option("--bootstrap", s->bootstrap,
                    "cluster-bootstrap resamples for the intervals (curves resampled within test conditions; "
                    "default 200, 0 = from the residuals only)");
    sub->add_option("--bootstrap-seed", s->bootstrapSeed, "random seed of the bootstrap");
    sub->add_option("--lsdyna-card", s->lsDynaCard, "write the fitted law as LS-DYNA *MAT_JOHNSON_COOK (tonne, mm, s)");
    sub->add_option("--abaqus-card", s->abaqusCard, "write the fitted law as an Abaqus *MATERIAL (tonne, mm, s)");
    sub->add_option("--taylor-quinney", s->taylorQuinney,
                    "adiabatic heating: fraction beta of plastic work turned into heat (e.g. 0.9), applied to curves at "
                    "or above --adiabatic-rate before fitting; needs --density and --specific-heat");
    sub->add_option("--adiabatic-rate", s->adiabaticRate, "curves at or above this strain rate heat up [1/s] (default 10)");
    sub->add_option("--fracture", s->fracture, "for the cards: a jc-fracture result JSON (D1-D5)");
    sub->add_option("--density", s->density, "for the cards and --taylor-quinney: density [kg/m^3]");
    sub->add_option("--elastic-modulus", s->cardModulus, "for the cards: Young's modulus [MPa]");
    sub->add_option("--poisson-ratio", s->poissonRatio, "for the cards: Poisson's ratio (default 0.3)");
    sub->add_option("--specific-heat", s->specificHeat,
                    "for the cards and --taylor-quinney: specific heat [J/(kg K)]; cards: 0 = not written");
    sub->add_option("--max-relative-standard-error", s->options.maxRelativeStandardError,
                    "above this a parameter is reported unidentifiable [-]");
    sub->add_option("--plot", s->plot, "draw data and fit into this PNG (needs gnuplot)");
    sub->add_flag("--skip-unit-checks", s->skipUnitChecks,
                  "accept curves that look like percent, microstrain, Pa or degrees Celsius");
    sub->callback([s]() { run(*s); });
}

} // namespace bedflow::material::cli

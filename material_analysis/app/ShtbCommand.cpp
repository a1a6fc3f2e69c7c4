// shtb: reduce split Hopkinson tensile bar gauge records; synth shtb: make them.
#include "Commands.hpp"

#include "bedflow/material/CsvTable.hpp"
#include "bedflow/material/FlowCurve.hpp"
#include "bedflow/material/InputError.hpp"
#include "bedflow/material/ShtbReduction.hpp"
#include "bedflow/material/ShtbSynth.hpp"

#include <nlohmann/json.hpp>
#include <fmt/format.h>
#include <filesystem>

#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>

namespace bedflow::material::cli {
namespace {

struct ShtbSettings {
    std::string record, rig, out, summary, signal = "strain", convention = "signed", plot, plotWaves, alignment = "record";
    bool dispersionCorrection = false, compressionPositive = false, skipUnitChecks = false, cutAtUnloading = false;
    ShtbReductionOptions options;
};

// A record's gauge strains (tension positive), voltages converted with each
// channel's bridge.
std::map<std::string, std::vector<double>> readStrains(const ShtbRig& rig, const std::string& rigFile,
                                                       const std::string& record, const std::string& signal,
                                                       std::vector<double>& time) {
    const auto st = rig.stations(rigFile);
    if (signal == "voltage")
        for (const StrainGauge* g : {st.far, st.near, st.output})
            if (!rig.bridgeFor(*g))
                throw InputError(rigFile + ": missing key 'bridge' needed for --signal voltage; allowed: "
                                 "{\"type\": quarter|half|full, \"gauge_factor\", \"gain\", \"excitation_V\"}, for the rig "
                                 "or per gauge (" + g->name + " has none)");
    const CsvTable t = CsvTable::read(record, {"time_s", st.far->name, st.near->name, st.output->name});
    t.requireStrictlyIncreasing("time_s");
    std::map<std::string, std::vector<double>> strains;
    for (const StrainGauge* g : {st.far, st.near, st.output}) {
        std::vector<double> x = t.column(g->name);
        if (signal == "voltage")
            for (double& v : x) v = rig.bridgeFor(*g)->strain(v);
        strains[g->name] = std::move(x);
    }
    time = t.column("time_s");
    return strains;
}

void checkOptions(const ShtbReductionOptions& o) {
    if (!(o.lowPassCutoff >= 0))
        throw InputError::atKey("shtb (command line)", "--low-pass", std::to_string(o.lowPassCutoff),
                                "a cutoff frequency >= 0 in Hz (0 = no filter)");
    if (!(o.equilibriumThreshold > 0))
        throw InputError::atKey("shtb (command line)", "--equilibrium-threshold", std::to_string(o.equilibriumThreshold),
                                "a fraction > 0");
}

Alignment alignmentFrom(const std::string& a) {
    return a == "rig" ? Alignment::Rig : a == "bar-only" ? Alignment::BarOnly : Alignment::Record;
}

void runShtb(ShtbSettings& s) {
    const ShtbRig rig = ShtbRig::read(s.rig, !s.skipUnitChecks);
    const auto st = rig.stations(s.rig);
    checkOptions(s.options);
    std::vector<double> time;
    const auto strains = readStrains(rig, s.rig, s.record, s.signal, time);
    s.options.dispersionCorrection = s.dispersionCorrection;
    s.options.compressionPositive = s.compressionPositive;
    s.options.unitChecks = !s.skipUnitChecks;
    s.options.alignment = alignmentFrom(s.alignment);
    s.options.convention = s.convention == "study" ? SignConvention::StudyMagnitude : SignConvention::Signed;
    ShtbReductionResult r = reduceShtb(rig, time, strains, s.options, s.record);
    const std::size_t cut = s.cutAtUnloading ? cutAtUnloading(r) : 0;

    const bool study = s.options.convention == SignConvention::StudyMagnitude;
    std::vector<std::string> comments{
        "made by material-analysis shtb from " + s.record + " with rig " + s.rig,
        "convention: bar strains signed, tension positive" +
            std::string(study ? "; reflected_strain reported as a magnitude (the study's form, = -eps_R)" : ""),
        "c = " + std::to_string(r.waveSpeed) + " m/s (" + r.waveSpeedSource + ")",
        "engineering_strain = integral of strain_rate_per_s = (c/l)(eps_I - eps_R - eps_T)",
        "engineering_strain_1wave = integral of strain_rate_1wave_per_s = -(2c/l) eps_R",
        "stress_back_face_MPa = E A eps_T / A0; stress_front_face_MPa = E A (eps_I + eps_R) / A0; "
        "stress_mean_MPa = E A (eps_I + eps_R + eps_T) / (2 A0)",
        "stress_front_face_lowpass_MPa = stress_front_face_MPa low-passed (zero phase) at " +
            std::to_string(s.options.equilibriumCutoff) + " Hz, as used for the equilibrium check",
        "equilibrium_ratio = front/back face force (low-passed); 0 where the back-face force is below 10 % of its peak",
        "alignment: " + r.alignment + "; distances the waves were shifted by: " + st.far->name + " " +
            std::to_string(r.alignedDistance.at(st.far->name)) + " m, " + st.near->name + " " +
            std::to_string(r.alignedDistance.at(st.near->name)) + " m, " + st.output->name + " " +
            std::to_string(r.alignedDistance.at(st.output->name)) + " m at c above",
        s.cutAtUnloading ? "cut at unloading: " + std::to_string(cut) + " samples after the largest strain left out"
                         : "not cut: the rows after the largest strain are the specimen unloading",
        std::string("dispersion correction: ") + (s.dispersionCorrection ? "Pochhammer-Chree first mode" : "off") +
            "; low-pass " + std::to_string(s.options.lowPassCutoff) + " Hz (zero-phase)"};
    writeCsv(staged(s.out, "--out"), comments,
             {"time_s", "engineering_strain", "engineering_strain_1wave", "strain_rate_per_s", "strain_rate_1wave_per_s",
              "stress_back_face_MPa", "stress_front_face_MPa", "stress_mean_MPa", "stress_front_face_lowpass_MPa",
              "equilibrium_ratio",
              "incident_strain", "reflected_strain", "transmitted_strain"},
             {&r.time, &r.strain, &r.strain1Wave, &r.strainRate, &r.strainRate1Wave, &r.stressBack, &r.stressFront,
              &r.stressMean, &r.stressFrontLowPass, &r.equilibriumRatio, &r.incident, &r.reflected, &r.transmitted});

    nlohmann::json j;
    j["record"] = s.record;
    j["rig"] = s.rig;
    j["wave_speed_m_per_s"] = r.waveSpeed;
    j["wave_speed_source"] = r.waveSpeedSource;
    j["mean_plastic_strain_rate_per_s"] = std::isfinite(r.meanPlasticStrainRate) ? nlohmann::json(r.meanPlasticStrainRate) : nlohmann::json();
    j["mean_plastic_strain_rate_between"] = {s.options.plasticRateFrom, s.options.plasticRateTo};
    j["equilibrium_mean_deviation"] = r.equilibriumMeanDeviation;
    j["equilibrium_max_deviation"] = r.equilibriumMaxDeviation;
    j["equilibrium_threshold"] = s.options.equilibriumThreshold;
    j["equilibrated"] = r.equilibrated;
    j["equilibrium"] = r.equilibrium;
    j["equilibrium_mean_deviation_bar_only_alignment"] = r.equilibriumBarOnlyDeviation;
    j["alignment"] = r.alignment;
    j["rig_distances_m"] = r.rigDistance;
    j["aligned_distances_m"] = r.alignedDistance;
    j["wave_speed_from_input_gauges_m_per_s"] = r.recordWaveSpeed;
    j["reflection_lag_s"] = r.reflectionLag;
    j["pretrigger_samples"] = r.pretriggerSamples;
    j["cut_at_unloading_samples_removed"] = s.cutAtUnloading ? nlohmann::json(cut) : nlohmann::json();
    j["gauge_offsets"] = r.gaugeOffset;
    j["gauge_time_shifts_s"] = r.gaugeShift;
    j["gauge_detected_arrivals_s"] = r.gaugeArrival;
    j["max_engineering_strain"] = r.strain.empty() ? 0.0 : *std::max_element(r.strain.begin(), r.strain.end());
    j["warnings"] = r.warnings;
    if (!s.summary.empty()) {
        std::ofstream out(staged(s.summary, "--summary"));
        if (!out) throw InputError(s.summary + ": cannot open the file for writing (--summary)");
        out << j.dump(2) << '\n';
    }
    for (const auto& w : r.warnings) std::cerr << "material-analysis shtb: warning: " << w << '\n';
    std::cout << "shtb: wrote " << s.out << " (" << r.time.size() << " rows); mean plastic strain rate "
              << r.meanPlasticStrainRate << " 1/s; equilibrium mean |1 - front/back| " << r.equilibriumMeanDeviation
              << " (" << r.equilibrium << ")" << '\n';
    if (!s.plotWaves.empty()) {
        std::vector<double> us(r.time.size()), front(r.time.size());
        const double EA_A0 = rig.modulus * rig.barArea() / rig.specimenArea() / 1e6;
        for (std::size_t k = 0; k < r.time.size(); ++k) {
            us[k] = r.time[k] * 1e6;
            // The front-face force as a bar strain, on the waves' axis.
            front[k] = r.stressFrontLowPass[k] / EA_A0;
        }
        plotPng(s.plotWaves, "SHTB waves at the specimen faces, " + s.record + " (" + r.equilibrium + ")",
                "time [us]", "bar strain [-]",
                {{"incident eps_I", us, r.incident, false},
                 {std::string("reflected eps_R") + (study ? " (magnitude)" : ""), us, r.reflected, false},
                 {"transmitted eps_T (back face)", us, r.transmitted, false},
                 {"eps_I + eps_R (front face, low-passed)", us, front, false}});
    }
    if (!s.plot.empty())
        plotPng(s.plot, "SHTB " + s.record, "engineering strain [-]", "engineering stress [MPa]",
                {{"front face E A (eI+eR)/A0, raw", r.strain, r.stressFront, false},
                 {"front face, low-passed (equilibrium check)", r.strain, r.stressFrontLowPass, false},
                 {"back face E A eT/A0", r.strain, r.stressBack, false}});
}

struct ShtbSynthSettings {
    std::string law, rig, out, truth;
    bool noDispersion = false;
    ShtbSynthOptions options;
};

void runShtbSynth(ShtbSynthSettings& s) {
    const ShtbRig rig = ShtbRig::read(s.rig);
    const SpecimenLaw law = SpecimenLaw::read(s.law);
    law.reference.homologous(s.options.temperature);
    const std::string where = "synth shtb (command line)";
    if (!(s.options.impactSpeed > 0))
        throw InputError::atKey(where, "--impact-speed", std::to_string(s.options.impactSpeed), "a speed > 0 (m/s)");
    if (!(s.options.noise >= 0) || !(s.options.offset >= 0))
        throw InputError::atKey(where, "--noise/--offset", std::to_string(s.options.noise), "fractions >= 0");
    if (!(s.options.specimenMassFactor > 0))
        throw InputError::atKey(where, "--specimen-mass-factor", std::to_string(s.options.specimenMassFactor), "a factor > 0");
    s.options.dispersion = !s.noDispersion;
    const SyntheticShtbRecord rec = synthesizeShtb(rig, law, s.options);
    const auto st = rig.stations(s.rig);
    std::vector<std::string> comments = rec.provenance;
    comments.push_back("law file: " + s.law + "; rig file: " + s.rig);
    writeCsv(staged(s.out, "--out"), comments, {"time_s", st.far->name, st.near->name, st.output->name},
             {&rec.time, &rec.gauges.at(st.far->name), &rec.gauges.at(st.near->name), &rec.gauges.at(st.output->name)});
    if (!s.truth.empty())
        writeCsv(staged(s.truth, "--truth"), {"what the simulated specimen did (not a measurement): time since impact, strain between the faces, back-face stress"},
                 {"time_s", "engineering_strain", "stress_back_face_MPa", "strain_rate_per_s"},
                 {&rec.truthTime, &rec.truthStrain, &rec.truthStressBack, &rec.truthStrainRate});
    std::cout << "synth shtb: wrote " << s.out << " (" << rec.time.size() << " samples)\n";
}


struct ShtbBatchSettings {
    std::string manifest, rig, outDir, signal = "strain", alignment = "record";
    bool dispersionCorrection = false, compressionPositive = false, skipUnitChecks = false;
    int points = 200;
    ShtbReductionOptions options;
};

// Back-face stress at `strain` on the loading branch (strain kept where it
// exceeds every earlier value, so ring-up wiggles do not fold the curve).
double stressAt(const ShtbReductionResult& r, double strain) {
    double e0 = -INFINITY, s0 = 0; // the last point kept
    for (std::size_t k = 0; k < r.strain.size(); ++k) {
        if (!(r.strain[k] > e0)) continue;
        if (std::isfinite(e0) && r.strain[k] >= strain)
            return s0 + (strain - e0) / (r.strain[k] - e0) * (r.stressBack[k] - s0);
        e0 = r.strain[k];
        s0 = r.stressBack[k];
    }
    return NAN;
}

void runShtbBatch(ShtbBatchSettings& s) {
    const ShtbRig rig = ShtbRig::read(s.rig, !s.skipUnitChecks);
    checkOptions(s.options);
    if (s.points < 10)
        throw InputError::atKey("shtb-batch (command line)", "--points", std::to_string(s.points), "at least 10");
    s.options.dispersionCorrection = s.dispersionCorrection;
    s.options.compressionPositive = s.compressionPositive;
    s.options.unitChecks = !s.skipUnitChecks;
    s.options.alignment = alignmentFrom(s.alignment);
    std::error_code ec;
    std::filesystem::create_directories(s.outDir, ec);
    if (ec) throw InputError(s.outDir + ": cannot create the folder (--out-dir): " + ec.message());
    const TextTable m = TextTable::read(s.manifest, {"record", "temperature"});
    struct Item {
        std::string record, stem;
        double temperature;
        ShtbReductionResult r;
    };
    std::vector<Item> items;
    std::map<std::string, std::size_t> seen;
    for (std::size_t i = 0; i < m.rows.size(); ++i) {
        const std::size_t line = m.lines[i];
        const std::string name = m.rows[i][m.index("record")];
        if (name.empty()) throw InputError::atLine(s.manifest, line, "record", "", "a record file relative to the manifest");
        if (const auto [it, fresh] = seen.emplace(name, line); !fresh)
            throw InputError::atLine(s.manifest, line, "record", name,
                                     "each record once (it is also on line " + std::to_string(it->second) + ")");
        const double T = parseFinite(m.rows[i][m.index("temperature")], s.manifest, line, "temperature");
        if (!(T > 0) || (T < 60 && !s.skipUnitChecks))
            throw InputError::atLine(s.manifest, line, "temperature", m.rows[i][m.index("temperature")],
                                     std::string("an absolute temperature in K") +
                                         (T < 60 ? ": it looks like degrees Celsius" : ""));
        const std::string path = name.front() == '/' ? name : directoryOf(s.manifest) + name;
        std::vector<double> time;
        const auto strains = readStrains(rig, s.rig, path, s.signal, time);
        Item it{name, std::filesystem::path(name).stem().string(), T, reduceShtb(rig, time, strains, s.options, path)};
        cutAtUnloading(it.r);
        const std::string out = s.outDir + "/" + it.stem + "-curve.csv";
        writeCsv(staged(out, "--out-dir"),
                 {"made by material-analysis shtb-batch from " + path + " with rig " + s.rig + "; loading part only",
                  "equilibrium: " + it.r.equilibrium + "; alignment " + it.r.alignment},
                 {"time_s", "engineering_strain", "strain_rate_per_s", "stress_back_face_MPa", "stress_front_face_lowpass_MPa"},
                 {&it.r.time, &it.r.strain, &it.r.strainRate, &it.r.stressBack, &it.r.stressFrontLowPass});
        items.push_back(std::move(it));
    }
    // Conditions by temperature and measured mean plastic strain rate.
    std::vector<double> temperatures, rates;
    for (const auto& it : items) {
        temperatures.push_back(it.temperature);
        rates.push_back(it.r.meanPlasticStrainRate);
    }
    const auto groups = testConditions(temperatures, rates);
    nlohmann::json j;
    j["manifest"] = s.manifest;
    j["rig"] = s.rig;
    j["records"] = nlohmann::json::array();
    for (const auto& it : items)
        j["records"].push_back({{"record", it.record}, {"temperature_K", it.temperature},
                                {"mean_plastic_strain_rate_per_s", std::isfinite(it.r.meanPlasticStrainRate)
                                                                       ? nlohmann::json(it.r.meanPlasticStrainRate) : nlohmann::json()},
                                {"equilibrium", it.r.equilibrium},
                                {"equilibrium_mean_deviation", it.r.equilibriumMeanDeviation},
                                {"curve", it.stem + "-curve.csv"}, {"warnings", it.r.warnings}});
    j["conditions"] = nlohmann::json::array();
    for (const auto& g : groups) {
        std::vector<std::size_t> used;
        std::vector<std::string> leftOut;
        for (std::size_t i : g)
            (items[i].r.equilibrium == "equilibrated" ? (void)used.push_back(i) : (void)leftOut.push_back(items[i].record));
        const auto& first = items[g.front()];
        nlohmann::json c{{"temperature_K", first.temperature}, {"records", nlohmann::json::array()},
                         {"left_out_not_equilibrated", leftOut}};
        for (std::size_t i : g) c["records"].push_back(items[i].record);
        if (used.empty()) {
            c["mean_curve"] = nullptr;
            j["conditions"].push_back(c);
            continue;
        }
        double top = INFINITY, rate = 0;
        for (std::size_t i : used) {
            top = std::min(top, *std::max_element(items[i].r.strain.begin(), items[i].r.strain.end()));
            rate += items[i].r.meanPlasticStrainRate / used.size();
        }
        std::vector<double> e, mean, sd, count;
        for (int k = 0; k < s.points; ++k) {
            const double x = top * (k + 1) / s.points;
            double sum = 0, ss = 0, n = 0;
            for (std::size_t i : used) {
                const double v = stressAt(items[i].r, x);
                if (!std::isfinite(v)) continue;
                sum += v;
                ss += v * v;
                n += 1;
            }
            if (n == 0) continue;
            e.push_back(x);
            mean.push_back(sum / n);
            sd.push_back(n > 1 ? std::sqrt(std::max(0.0, (ss - sum * sum / n) / (n - 1))) : 0.0);
            count.push_back(n);
        }
        const std::string file = fmt::format("condition-{:g}K-{:.3g}per_s-mean.csv", first.temperature, rate);
        writeCsv(staged(s.outDir + "/" + file, "--out-dir"),
                 {fmt::format("mean of {} equilibrated replicate(s) at {:g} K, mean plastic strain rate {:.4g} 1/s; "
                              "back-face engineering stress at common engineering strains up to the smallest replicate's largest",
                              used.size(), first.temperature, rate)},
                 {"engineering_strain", "stress_back_face_mean_MPa", "stress_back_face_sd_MPa", "replicates"},
                 {&e, &mean, &sd, &count});
        c["mean_plastic_strain_rate_per_s"] = rate;
        c["replicates_used"] = used.size();
        c["mean_curve"] = file;
        j["conditions"].push_back(c);
    }
    std::ofstream out(staged(s.outDir + "/batch.json", "--out-dir"));
    out << j.dump(2) << '\n';
    if (!out) throw InputError(s.outDir + "/batch.json: write failed");
    std::size_t equilibrated = 0;
    for (const auto& it : items) equilibrated += it.r.equilibrium == "equilibrated";
    std::cout << "shtb-batch: " << items.size() << " records (" << equilibrated << " equilibrated), " << groups.size()
              << " conditions; wrote " << s.outDir << "/batch.json\n";
    for (const auto& it : items)
        for (const auto& w : it.r.warnings) std::cerr << "material-analysis shtb-batch: warning: " << it.record << ": " << w << '\n';
}

} // namespace

void addShtbBatch(CLI::App& app) {
    auto s = std::make_shared<ShtbBatchSettings>();
    CLI::App* sub = app.add_subcommand("shtb-batch", "Reduce many SHTB records and average replicates per test condition");
    sub->add_option("--manifest", s->manifest, "CSV record,temperature (paths relative to the manifest, K)")->required();
    sub->add_option("--rig", s->rig, "rig JSON")->required();
    sub->add_option("--out-dir", s->outDir, "folder for the curves, the mean curves and batch.json")->required();
    sub->add_option("--signal", s->signal, "strain or voltage")->check(CLI::IsMember({"strain", "voltage"}));
    sub->add_option("--alignment", s->alignment, "record, bar-only or rig")->check(CLI::IsMember({"record", "bar-only", "rig"}));
    sub->add_option("--low-pass", s->options.lowPassCutoff, "zero-phase low-pass cutoff [Hz], 0 = off");
    sub->add_option("--equilibrium-threshold", s->options.equilibriumThreshold, "mean |1 - front/back| allowed [-]");
    sub->add_option("--points", s->points, "points of each mean curve (default 200)");
    sub->add_flag("--dispersion-correction", s->dispersionCorrection, "Pochhammer-Chree first-mode dispersion correction");
    sub->add_flag("--compression-positive", s->compressionPositive, "the channels record compression as positive");
    sub->add_flag("--skip-unit-checks", s->skipUnitChecks, "accept records that look like microstrain, percent or microseconds");
    sub->callback([s]() { runShtbBatch(*s); });
}

void addShtb(CLI::App& app) {
    auto s = std::make_shared<ShtbSettings>();
    CLI::App* sub = app.add_subcommand("shtb", "Reduce split Hopkinson tensile bar gauge records");
    sub->add_option("--record", s->record, "CSV: time_s and one column per rig gauge")->required();
    sub->add_option("--rig", s->rig, "rig JSON (keys: docs/material-analysis.md; example: tutorials/material/sus821l1/inputs/rig.json)")->required();
    sub->add_option("--out", s->out, "CSV of strain, strain rate, stresses, equilibrium")->required();
    sub->add_option("--summary", s->summary, "JSON: mean plastic strain rate, equilibrium, offsets, warnings");
    sub->add_option("--signal", s->signal, "strain (signed, tension positive) or voltage (bridge in the rig file)")
        ->check(CLI::IsMember({"strain", "voltage"}));
    sub->add_option("--low-pass", s->options.lowPassCutoff, "zero-phase low-pass cutoff [Hz], 0 = off");
    sub->add_flag("--dispersion-correction", s->dispersionCorrection, "Pochhammer-Chree first-mode dispersion correction");
    sub->add_option("--convention", s->convention, "signed (default) or study (reflected wave as a magnitude)")
        ->check(CLI::IsMember({"signed", "study"}));
    sub->add_option("--equilibrium-threshold", s->options.equilibriumThreshold, "mean |1 - front/back| allowed [-]");
    sub->add_option("--plot", s->plot, "draw stress-strain into this PNG (needs gnuplot)");
    sub->add_option("--plot-waves", s->plotWaves,
                    "draw the waves at the specimen faces and the front-face force against time into this PNG (needs gnuplot)");
    sub->add_option("--alignment", s->alignment,
                    "record (default: travel times from the pulses), bar-only (from the incident pulse between the "
                    "input gauges only) or rig (the rig file's distances and c)")
        ->check(CLI::IsMember({"record", "bar-only", "rig"}));
    sub->add_flag("--cut-at-unloading", s->cutAtUnloading,
                  "write the loading part only: the rows up to the largest engineering strain");
    sub->add_flag("--compression-positive", s->compressionPositive, "the channels record compression as positive: negate them");
    sub->add_flag("--skip-unit-checks", s->skipUnitChecks,
                  "accept records that look like microstrain, percent or microseconds");
    sub->callback([s]() { runShtb(*s); });
}

void addShtbSynth(CLI::App& synth) {
    auto s = std::make_shared<ShtbSynthSettings>();
    CLI::App* sub = synth.add_subcommand("shtb", "Gauge records of a split Hopkinson tensile bar test");
    sub->add_option("--law", s->law, "law JSON")->required();
    sub->add_option("--rig", s->rig, "rig JSON (with striker and bar lengths; example: tutorials/material/sus821l1/inputs/rig.json)")->required();
    sub->add_option("--temperature", s->options.temperature, "test temperature [K]")->required();
    sub->add_option("--out", s->out, "record CSV")->required();
    sub->add_option("--truth", s->truth, "CSV of what the simulated specimen did");
    sub->add_option("--impact-speed", s->options.impactSpeed, "striker speed [m/s]");
    sub->add_option("--noise", s->options.noise, "Gaussian noise sd relative to each gauge's peak [-]");
    sub->add_option("--offset", s->options.offset, "zero offset relative to each gauge's peak [-]");
    sub->add_flag("--no-dispersion", s->noDispersion, "non-dispersive bars");
    sub->add_option("--specimen-mass-factor", s->options.specimenMassFactor, "multiply the specimen mass (unequilibrated tests)");
    sub->add_option("--seed", s->options.seed, "random seed");
    sub->add_flag("--voltages", s->options.voltages, "write bridge volts (rig needs a bridge)");
    sub->callback([s]() { runShtbSynth(*s); });
}

} // namespace bedflow::material::cli

// synth: synthetic test records from a known law (quasi-static tensile tests
// and split Hopkinson tensile bar gauge records). Every file records how it
// was made in its '#' header lines.
#include "Commands.hpp"

#include "bedflow/material/CsvTable.hpp"
#include "bedflow/material/InputError.hpp"
#include "bedflow/material/SpecimenLaw.hpp"
#include "bedflow/material/TensileTestSynth.hpp"

#include <iostream>
#include <memory>

namespace bedflow::material::cli {
namespace {

struct QuasiStaticSettings {
    std::string law, out;
    TensileTestSynthOptions options;
};

void runQuasiStatic(QuasiStaticSettings& s) {
    const SpecimenLaw law = SpecimenLaw::read(s.law);
    s.options.elasticModulus = law.elasticModulus;
    if (!(s.options.strainRate > 0))
        throw InputError::atKey("synth quasi-static (command line)", "--strain-rate",
                                std::to_string(s.options.strainRate), "a strain rate > 0 (1/s)");
    law.reference.homologous(s.options.temperature);
    if (s.options.points < 10)
        throw InputError::atKey("synth quasi-static (command line)", "--points", std::to_string(s.options.points),
                                "at least 10");
    if (!(s.options.stressNoise >= 0 && s.options.strainNoise >= 0))
        throw InputError::atKey("synth quasi-static (command line)", "--noise",
                                std::to_string(s.options.stressNoise), "a standard deviation >= 0");
    const SyntheticTensileTest t = synthesizeTensileTest(law.law(), s.options);
    std::vector<std::string> comments = t.provenance;
    comments.push_back("law file: " + s.law);
    writeCsv(staged(s.out, "--out"), comments, {"engineering_strain", "engineering_stress_MPa"},
             {&t.engineeringStrain, &t.engineeringStress});
    std::cout << "synth quasi-static: wrote " << s.out << " (" << t.engineeringStrain.size()
              << " points, law UTS " << t.ultimateTensileStrength << " MPa at uniform elongation "
              << t.uniformElongation << ")\n";
}

} // namespace

void addShtbSynth(CLI::App& synth);
void addDimpleSynth(CLI::App& synth);

void addSynth(CLI::App& app) {
    CLI::App* synth = app.add_subcommand("synth", "Synthetic records from a known law");
    synth->require_subcommand(1);
    auto s = std::make_shared<QuasiStaticSettings>();
    CLI::App* qs = synth->add_subcommand("quasi-static", "A quasi-static tensile test (engineering curve)");
    qs->add_option("--law", s->law, "law JSON (keys: docs/material-analysis.md; example: tutorials/material/sus821l1/inputs/law.json)")->required();
    qs->add_option("--strain-rate", s->options.strainRate, "true strain rate [1/s]")->required();
    qs->add_option("--temperature", s->options.temperature, "test temperature [K]")->required();
    qs->add_option("--out", s->out, "CSV engineering_strain,engineering_stress_MPa")->required();
    qs->add_option("--points", s->options.points, "number of samples");
    qs->add_option("--noise", s->options.stressNoise, "relative stress noise sd [-]");
    qs->add_option("--strain-noise", s->options.strainNoise, "absolute strain noise sd [-]");
    qs->add_option("--necking-strain", s->options.neckingStrain, "engineering strain from UTS to fracture [-]");
    qs->add_option("--seed", s->options.seed, "random seed");
    qs->callback([s]() { runQuasiStatic(*s); });
    addShtbSynth(*synth);
    addDimpleSynth(*synth);
}

} // namespace bedflow::material::cli

#include "bedflow/material/SpecimenLaw.hpp"

#include "JsonInput.hpp"

namespace bedflow::material {

SpecimenLaw SpecimenLaw::read(const std::string& file) {
    const nlohmann::json j = detail::JsonInput::load(file);
    const detail::JsonInput in(file, j);
    in.allowOnly({"model", "A_MPa", "B_MPa", "n", "C", "m", "reference_strain_rate_per_s",
                  "reference_temperature_K", "melting_temperature_K", "below_reference",
                  "elastic_modulus_MPa", "density_kg_per_m3", "comment"});
    in.text("model", {"johnson-cook"}, "johnson-cook");
    SpecimenLaw s;
    s.parameters.A = in.number("A_MPa", 0.0, "MPa");
    s.parameters.B = in.number("B_MPa", 0.0, "MPa");
    s.parameters.n = in.number("n", 0.0);
    s.parameters.C = in.number("C", -1.0);
    s.parameters.m = in.number("m", 0.0);
    s.reference.strainRate = in.number("reference_strain_rate_per_s", 0.0, "1/s");
    s.reference.temperature = in.number("reference_temperature_K", 0.0, "K");
    s.reference.meltingTemperature = in.number("melting_temperature_K", s.reference.temperature, "K");
    s.reference.belowReference =
        parseBelowReference(in.text("below_reference", {"clamp", "odd"}, "clamp"), file);
    s.elasticModulus = in.number("elastic_modulus_MPa", 200000.0, 0.0, "MPa");
    s.density = in.number("density_kg_per_m3", 7800.0, 0.0, "kg/m^3");
    return s;
}

} // namespace bedflow::material

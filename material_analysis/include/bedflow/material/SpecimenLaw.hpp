// SpecimenLaw: a known material law read from a JSON file, for `synth`.
//
// {
//   "model": "johnson-cook",
//   "A_MPa": 609, "B_MPa": 1008.5, "n": 0.5787, "C": 0.012822, "m": 3.9,
//   "reference_strain_rate_per_s": 2.8e-4, "reference_temperature_K": 293,
//   "melting_temperature_K": 1700, "below_reference": "clamp",
//   "elastic_modulus_MPa": 200000, "density_kg_per_m3": 7800
// }
#pragma once

#include "bedflow/material/JohnsonCookLaw.hpp"

#include <string>

namespace bedflow::material {

struct SpecimenLaw {
    JohnsonCookParameters parameters;
    JohnsonCookReference reference;
    double elasticModulus = 200000.0; //- [MPa]
    double density = 7800.0;          //- [kg/m^3]

    JohnsonCookLaw law() const { return JohnsonCookLaw(parameters, reference); }
    static SpecimenLaw read(const std::string& file);
};

} // namespace bedflow::material

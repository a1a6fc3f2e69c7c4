// Sensitivity: the study's strain-rate and temperature sensitivities at
// chosen true strains, from a set of true stress-strain curves.
//
//   rate_sensitivity        = d ln sigma / d ln epsdot   at fixed T and strain [-]
//   temperature_sensitivity = d sigma / d T              at fixed rate and strain [MPa/K]
//
// (The study calls them m and n; these names keep them apart from the
// Johnson-Cook exponents.) Each is the least-squares slope over all curves of
// a group (stress read from each curve after local quadratic smoothing over
// about 1 % of its points each side): same temperature (rate_sensitivity) or same rate
// (temperature_sensitivity), at least two distinct values in the group.
#pragma once

#include <string>
#include <vector>

namespace bedflow::material {

struct TrueCurve {
    std::string name;
    double strainRate = 0.0;   //- [1/s]
    double temperature = 0.0;  //- [K]
    std::vector<double> trueStrain;
    std::vector<double> trueStress; //- [MPa]
};

struct SensitivityValue {
    double groupValue = 0.0;  //- the fixed temperature [K] or rate [1/s]
    double trueStrain = 0.0;
    double value = 0.0;       //- rate_sensitivity [-] or temperature_sensitivity [MPa/K]
    std::size_t curves = 0;
};

struct SensitivityResult {
    std::vector<SensitivityValue> rateSensitivity;        //- per temperature and strain
    std::vector<SensitivityValue> temperatureSensitivity; //- per rate and strain
    std::vector<std::string> notes;                       //- curves that do not reach a strain
};

SensitivityResult computeSensitivities(const std::vector<TrueCurve>& curves, const std::vector<double>& trueStrains);

} // namespace bedflow::material

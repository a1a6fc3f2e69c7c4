// TensileTest: properties of one engineering stress-strain curve.
//
//   true stress  sigma_t = sigma_e (1 + eps_e)    (valid to uniform elongation)
//   true strain  eps_t   = ln(1 + eps_e)
//   plastic      eps_p   = eps_t - sigma_t / E
//   energy       W_s(e)  = integral_0^e sigma_e d eps_e   [MPa = MJ/m^3]
//   ECO-index    energy to necking W_s(eps_u) (the study's definition) and
//                UTS * eps_u (the other usual definition), both MJ/m^3
//                (the study prints GJ/m^3 values as "J/m3").
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace bedflow::material {

struct TensileTestOptions {
    std::optional<double> elasticModulus; //- [MPa]; estimated from the loading line if absent
    double proofOffset = 0.002;           //- offset for the proof stress [-]
    std::size_t smoothingHalfWidth = 0;   //- points each side; 0 = 1 % of the points (>= 3)
    std::vector<double> energyStrains{0.05, 0.10, 0.15, 0.20}; //- engineering strains [-]
};

struct TensileTestResult {
    double elasticModulus = 0.0;        //- [MPa]
    bool modulusEstimated = false;
    double proofStress = 0.0;           //- R_p0.2 [MPa]
    double ultimateTensileStrength = 0.0; //- [MPa]
    double uniformElongation = 0.0;     //- engineering strain at UTS [-]
    double totalElongation = 0.0;       //- last engineering strain (elastic part included) [-]
    std::vector<std::pair<double, double>> energyAt; //- (strain, W_s [MJ/m^3]); NaN if beyond data
    double energyToFracture = 0.0;      //- [MJ/m^3]
    double ecoIndexEnergyToNecking = 0.0; //- [MJ/m^3]
    double ecoIndexUtsTimesUniformElongation = 0.0; //- [MJ/m^3]
    // True curve to uniform elongation:
    std::vector<double> trueStrain;
    std::vector<double> trueStress;       //- [MPa]
    std::vector<double> plasticStrain;
    std::vector<double> workHardeningRate; //- d sigma_t / d eps_t [MPa]
};

//- `name` is used in error messages (the file name).
TensileTestResult analyseTensileTest(const std::vector<double>& engineeringStrain,
                                     const std::vector<double>& engineeringStress,
                                     const TensileTestOptions& options, const std::string& name);

} // namespace bedflow::material

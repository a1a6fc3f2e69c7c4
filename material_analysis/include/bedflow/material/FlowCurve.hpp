// FlowCurve: one test condition's true stress vs equivalent plastic strain.
#pragma once

#include <string>
#include <vector>

namespace bedflow::material {

struct FlowCurve {
    std::string name;                 //- where it came from (file name)
    double strainRate = 0.0;          //- nominal test strain rate [1/s]
    double temperature = 0.0;         //- test temperature [K]
    std::vector<double> plasticStrain; //- equivalent plastic strain [-]
    std::vector<double> trueStress;    //- true stress [MPa]
};

//- Points of `curve` with min <= plasticStrain <= max (the fit window).
FlowCurve window(const FlowCurve& curve, double minPlasticStrain, double maxPlasticStrain);

//- Least-squares A + B eps^n for one curve (variable projection on n, then
//- golden-section refinement); weights 1/stress^2 (relative residuals).
struct HardeningFit {
    double A = 0.0; //- [MPa]
    double B = 0.0; //- [MPa]
    double n = 0.0; //- [-]
    double relativeRms = 0.0;
};
HardeningFit fitHardening(const std::vector<double>& plasticStrain,
                          const std::vector<double>& trueStress, double minN = 0.02,
                          double maxN = 2.0);

} // namespace bedflow::material

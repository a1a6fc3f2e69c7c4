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
    //- Temperature at each point [K] when the test heated up (adiabatic);
    //- empty: isothermal at `temperature`.
    std::vector<double> temperatureAlong;

    double temperatureAt(std::size_t k) const { return temperatureAlong.empty() ? temperature : temperatureAlong[k]; }
};

//- Test conditions: indices grouped by temperature (within 0.5 K) and strain
//- rate (within a factor 1.25; a non-finite rate stays alone), in order of
//- first appearance.
std::vector<std::vector<std::size_t>> testConditions(const std::vector<double>& temperatures,
                                                     const std::vector<double>& strainRates);

//- Taylor-Quinney heating of an adiabatic test: T(eps_p) = T0 + beta/(rho c)
//- integral sigma d eps_p (trapezoidal, from the first point, sigma in MPa,
//- rho in kg/m^3, c in J/(kg K)); fills curve.temperatureAlong.
void applyTaylorQuinney(FlowCurve& curve, double beta, double density, double specificHeat);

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

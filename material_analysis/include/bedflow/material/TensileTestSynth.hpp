// TensileTestSynth: a quasi-static tensile test of a specimen obeying a known
// Johnson-Cook law, as a universal testing machine with an extensometer would
// record it (engineering strain, engineering stress).
//
// Isothermal, constant true strain rate; elastic line E until the flow stress
// is reached, then sigma_t = sigma_JC(eps_t - sigma_t/E); uniform deformation
// until the engineering stress peaks (Considere), then a phenomenological
// necking drop (quadratic, to `fractureStressRatio` x UTS over
// `neckingStrain`). Noise: Gaussian, relative to the stress (sd = stressNoise)
// plus extensometer noise (sd = strainNoise, absolute). All of it is recorded
// in `provenance`.
#pragma once

#include "bedflow/material/JohnsonCookLaw.hpp"

#include <string>
#include <vector>

namespace bedflow::material {

struct TensileTestSynthOptions {
    double strainRate = 2.8e-4;        //- [1/s]
    double temperature = 293.0;        //- [K]
    double elasticModulus = 200000.0;  //- specimen modulus [MPa]
    std::size_t points = 2000;
    double stressNoise = 0.01;         //- relative sd [-]
    double strainNoise = 0.0;          //- absolute sd [-]
    double neckingStrain = 0.08;       //- engineering strain from UTS to fracture [-]
    double fractureStressRatio = 0.7;  //- stress at fracture / UTS [-]
    double maxTrueStrain = 1.0;        //- search limit for the Considere point [-]
    unsigned seed = 1;
};

struct SyntheticTensileTest {
    std::vector<double> engineeringStrain;
    std::vector<double> engineeringStress; //- [MPa]
    double uniformElongation = 0.0;        //- true law's value, engineering [-]
    double ultimateTensileStrength = 0.0;  //- true law's value [MPa]
    std::vector<std::string> provenance;
};

SyntheticTensileTest synthesizeTensileTest(const JohnsonCookLaw& law,
                                           const TensileTestSynthOptions& options);

//- True stress of the law at a total true strain (solves eps_p = eps_t - sigma/E).
double trueStressAtTrueStrain(const JohnsonCookLaw& law, double trueStrain, double strainRate,
                              double temperature, double elasticModulus);

} // namespace bedflow::material

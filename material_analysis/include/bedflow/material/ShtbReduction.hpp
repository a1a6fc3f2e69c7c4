// ShtbReduction: split Hopkinson tensile bar records to specimen curves,
// one-dimensional wave theory.
//
// Convention: signed bar strains as recorded, tension positive. For a specimen
// weaker than the bars the reflected pulse is compressive (eps_R < 0). With E,
// A, c the bar modulus, area and wave speed, A0 and l the specimen area and
// gauge length, and eps_I, eps_R, eps_T the incident, reflected and
// transmitted strains at the specimen faces:
//
//   strain rate        (c/l) (eps_I - eps_R - eps_T)      (no equilibrium assumed)
//   1-wave strain rate -(2c/l) eps_R                      (equilibrium assumed)
//   back-face stress   E A eps_T / A0                     ("1-wave")
//   front-face stress  E A (eps_I + eps_R) / A0           ("2-wave")
//   mean stress        E A (eps_I + eps_R + eps_T)/(2 A0) ("3-wave")
//   engineering strain = time integral of the strain rate, from the
//                        incident pulse's arrival at the specimen face.
//
// The study writes the same relations with the reflected wave as a magnitude
// (sigma_R = -E eps_R); SignConvention::StudyMagnitude reports the reflected
// strain that way; all stresses and strains are the same numbers either way.
//
// Steps: offsets removed (mean before the pulse at the far input gauge),
// optional zero-phase low-pass, two-point wave separation on the input bar
// (time domain, exact for a non-dispersive bar: R_a(t) = eps_b(t - tau) -
// eps_a(t - 2 tau) + R_a(t - 2 tau), tau = gauge spacing / c; with
// dispersionCorrection the same recursion with first-mode propagation
// operators, iterated to its fixed point), shift of each
// wave to its specimen face by distance/c (or, with dispersionCorrection,
// the phase shift of the Pochhammer-Chree first mode over that distance),
// then the relations above.
#pragma once

#include "bedflow/material/ShtbRig.hpp"

#include <map>
#include <string>
#include <vector>

namespace bedflow::material {

enum class SignConvention { Signed, StudyMagnitude };

struct ShtbReductionOptions {
    double lowPassCutoff = 200e3;        //- zero-phase filter of the gauge signals [Hz]; 0 = off
    double equilibriumCutoff = 10e3;     //- low-pass of the face forces for the equilibrium check [Hz]
    double equilibriumThreshold = 0.05;  //- mean |1 - front/back| above this: not equilibrated
    bool dispersionCorrection = false;
    SignConvention convention = SignConvention::Signed;
    double plasticRateFrom = 0.10;       //- strains of the mean plastic strain rate [-]
    double plasticRateTo = 0.15;
};

struct ShtbReductionResult {
    std::vector<double> time;          //- record time at the specimen faces [s]
    std::vector<double> incident;      //- eps_I at the input face [-]
    std::vector<double> reflected;     //- eps_R at the input face (signed, or magnitude) [-]
    std::vector<double> transmitted;   //- eps_T at the output face [-]
    std::vector<double> strainRate;    //- (c/l)(eps_I - eps_R - eps_T) [1/s]
    std::vector<double> strainRate1Wave; //- -(2c/l) eps_R [1/s]
    std::vector<double> strain;        //- engineering strain from strainRate [-]
    std::vector<double> strain1Wave;   //- from strainRate1Wave [-]
    std::vector<double> stressBack;    //- E A eps_T / A0 [MPa]
    std::vector<double> stressFront;   //- E A (eps_I + eps_R) / A0 [MPa]
    std::vector<double> stressMean;    //- their mean [MPa]
    std::vector<double> stressFrontLowPass; //- stressFront low-passed at equilibriumCutoff [MPa]
    std::vector<double> equilibriumRatio; //- front/back (low-passed); 0 where back < 10 % of peak

    double waveSpeed = 0.0;            //- [m/s]
    std::string waveSpeedSource;
    std::map<std::string, double> gaugeOffset;  //- removed zero offset per gauge [-]
    std::map<std::string, double> gaugeShift;   //- time shift gauge -> face [s] (+ = later)
    std::map<std::string, double> gaugeArrival; //- detected pulse start per gauge [s]
    double meanPlasticStrainRate = 0.0; //- between plasticRateFrom/To [1/s]; NaN if not reached
    double equilibriumMeanDeviation = 0.0; //- mean |1 - front/back| while back >= 50 % of peak
    double equilibriumMaxDeviation = 0.0;
    bool equilibrated = true;
    std::vector<std::string> warnings;
};

//- `strains`: one signed strain record (tension positive) per rig gauge name,
//- sampled at `time` (uniform, increasing) [s]. `recordName` for messages.
ShtbReductionResult reduceShtb(const ShtbRig& rig, const std::vector<double>& time,
                               const std::map<std::string, std::vector<double>>& strains,
                               const ShtbReductionOptions& options, const std::string& recordName);

} // namespace bedflow::material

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
// Steps:
// 1. Checks: a bar record is in seconds (sampling step <= 1e-4 s) and in
//    strain (an elastic bar stays below 0.02), unless unitChecks is off.
// 2. Offsets: each gauge's mean over the pre-trigger window, found on the
//    far input gauge (it sees the pulse first; BarSignal's findPretrigger).
//    A record without 10 quiet samples before the pulse, without a pulse
//    above 10 times the window's noise, or whose first pulse at any gauge
//    is compressive, is refused (InputError).
// 3. Optional zero-phase low-pass.
// 4. Alignment (see Alignment): travel times by cross-correlation of the
//    pulses' rises, low-passed at equilibriumCutoff; the output gauge's
//    travel at the c the input gauges give. A disagreement with the rig file
//    above alignmentTolerance (as a distance) is a warning naming both.
//    Magnitudes (c eps, E eps) keep the rig's E and c.
// 5. Two-point wave separation on the input bar (time domain, exact for a
//    non-dispersive bar: R_a(t) = eps_b(t - tau) - eps_a(t - 2 tau) +
//    R_a(t - 2 tau), tau = gauge spacing / c; with dispersionCorrection the
//    same recursion with first-mode propagation operators, iterated to its
//    fixed point), shift of each wave to its specimen face (a delay, or the
//    phase shift of the Pochhammer-Chree first mode), then the relations above.
// 6. Equilibrium: with Record alignment judged aligned both ways
//    (reflection's arrival, bar's travel time): equilibrated if both pass,
//    not equilibrated if both fail, else undecided. The record alone cannot
//    tell an error in the rig's distances from a slow (heavy) specimen or
//    grip: both shift the reflection against the bar's travel time.
#pragma once

#include "bedflow/material/ShtbRig.hpp"

#include <map>
#include <string>
#include <vector>

namespace bedflow::material {

enum class SignConvention { Signed, StudyMagnitude };

//- Where the waves' travel times come from. Record: between the input
//- gauges from the incident pulse, and the face distance from the reflected
//- wave's arrival (assumes the face reflects at once; a slow, heavy specimen
//- or grip looks like a longer distance, hence the bar-only second opinion).
//- BarOnly: between the gauges from the incident pulse, which gives c; the
//- rig's distances. Rig: the rig file's distances and c.
enum class Alignment { Record, BarOnly, Rig };

struct ShtbReductionOptions {
    double lowPassCutoff = 200e3;        //- zero-phase filter of the gauge signals [Hz]; 0 = off
    double equilibriumCutoff = 10e3;     //- low-pass of the face forces for the equilibrium check [Hz]
    double equilibriumThreshold = 0.05;  //- mean |1 - front/back| above this: not equilibrated
    bool dispersionCorrection = false;
    SignConvention convention = SignConvention::Signed;
    double plasticRateFrom = 0.10;       //- strains of the mean plastic strain rate [-]
    double plasticRateTo = 0.15;
    Alignment alignment = Alignment::Record;
    double alignmentTolerance = 0.002;   //- record vs rig disagreement that warns, as a distance [m]
    bool compressionPositive = false;    //- the channels record compression as positive: negate them
    bool unitChecks = true;              //- refuse records that look like microstrain, % or microseconds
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
    std::size_t pretriggerSamples = 0;  //- quiet window the offsets come from
    std::string alignment;              //- "record", "bar-only" or "rig"
    //- Distances from the specimen face the waves were shifted by [m]: the
    //- rig's, or the ones the record's travel times give at the rig's c.
    std::map<std::string, double> rigDistance, alignedDistance;
    double recordWaveSpeed = 0.0;       //- c from the incident's travel between the gauges, rig distances [m/s]
    double reflectionLag = 0.0;         //- reflection arrival behind the bar-only prediction [s]
    double equilibriumBarOnlyDeviation = 0.0; //- the same check aligned on the bar's travel time
    std::string equilibrium;            //- "equilibrated", "not equilibrated" or "undecided"
    double meanPlasticStrainRate = 0.0; //- between plasticRateFrom/To [1/s]; NaN if not reached
    double equilibriumMeanDeviation = 0.0; //- mean |1 - front/back| while back >= 50 % of peak
    double equilibriumMaxDeviation = 0.0;
    bool equilibrated = true;
    std::vector<std::string> warnings;
};

//- `strains`: one signed strain record (tension positive) per rig gauge name,
//- sampled at `time` (uniform, increasing) [s]. `recordName` for messages.
//- Keep the loading part only: every per-sample series up to the largest
//- engineering strain (after it the specimen unloads as the pulse ends).
//- Returns the number of samples removed.
std::size_t cutAtUnloading(ShtbReductionResult& r);

ShtbReductionResult reduceShtb(const ShtbRig& rig, const std::vector<double>& time,
                               const std::map<std::string, std::vector<double>>& strains,
                               const ShtbReductionOptions& options, const std::string& recordName);

} // namespace bedflow::material

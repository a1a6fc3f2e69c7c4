// ShtbSynth: gauge records of a split Hopkinson tensile bar test of a specimen
// obeying a known law - a forward model, not the inverse of ShtbReduction.
//
// 1. Striker: a tubular striker (its own 1-D elastic bar, impedance E A_s / c)
//    hits the input bar's end flange at impactSpeed; method of characteristics
//    on the striker (dx = c dt) with a contact that opens when it would pull.
//    The pulse gets a raised-cosine rise of riseTime (impact-face flatness).
// 2. Bars: linear elastic, 1-D; each wave is carried from where it is made
//    to each gauge by Rayleigh-Love dispersive propagation (FFT), or a pure
//    delay without dispersion (the reduction's correction uses the exact
//    Pochhammer-Chree first mode instead, a different relation). Free far ends reflect waves with inverted
//    strain (the reflected wave's return from the flange, the transmitted
//    wave's return from the output bar's end).
// 3. Specimen: a chain of `specimenElements` elements with lumped masses
//    (density x specimenMassFactor), massless end nodes loaded by the bars
//    (input face: N = 2 N_I - Z v, output face: N = -Z v); per element true
//    strain ln(stretch), elastic modulus E_s, Johnson-Cook viscoplastic flow
//    (backward Euler: the J-C stress at the step's plastic strain rate), so
//    ring-up and non-equilibrium come out of the inertia; isothermal.
// 4. Gauges: the sum of the waves passing each gauge, sampled every
//    samplingInterval from `pretrigger` before the pulse reaches the far
//    gauge, until the next unmodelled wave (second loading) would arrive;
//    plus a zero offset (+-offset x peak, random sign) and Gaussian noise
//    (sd noise x peak) per gauge; optional bridge voltages.
#pragma once

#include "bedflow/material/ShtbRig.hpp"
#include "bedflow/material/SpecimenLaw.hpp"

#include <map>
#include <string>
#include <vector>

namespace bedflow::material {

struct ShtbSynthOptions {
    double temperature = 293.0;      //- [K]
    double impactSpeed = 10.85;      //- striker speed [m/s]
    double riseTime = 10e-6;         //- incident pulse rise [s]
    double samplingInterval = 1e-6;  //- oscilloscope [s]
    double simulationStep = 1e-7;    //- internal [s]
    double pretrigger = 2e-4;        //- [s]
    double noise = 0.003;            //- sd relative to each gauge's peak [-]
    double offset = 0.02;            //- zero offset relative to each gauge's peak [-]
    bool dispersion = true;
    int specimenElements = 8;
    double specimenMassFactor = 1.0; //- > 1: a heavier specimen/grip (slower equilibrium)
    unsigned seed = 1;
    bool voltages = false;           //- record bridge volts (rig needs a bridge)
};

struct SyntheticShtbRecord {
    std::vector<double> time;                         //- [s] since impact
    std::map<std::string, std::vector<double>> gauges; //- strain [-] or volts [V]
    // What the specimen did (for plots and diagnostics, at face time):
    std::vector<double> truthTime, truthStrain, truthStressBack, truthStrainRate; //- [s], [-], [MPa], [1/s]
    std::vector<std::string> provenance;
};

SyntheticShtbRecord synthesizeShtb(const ShtbRig& rig, const SpecimenLaw& law, const ShtbSynthOptions& options);

//- The law's engineering stress [MPa] at an engineering strain and strain
//- rate (uniform deformation, E_s from the law): the reference an SHTB
//- reduction is judged against.
double lawEngineeringStress(const SpecimenLaw& law, double engineeringStrain, double strainRate, double temperature);

} // namespace bedflow::material

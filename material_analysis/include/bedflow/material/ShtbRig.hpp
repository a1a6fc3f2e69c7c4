// ShtbRig: a split Hopkinson tensile bar rig, read from a JSON file.
//
// {
//   "bar": {"modulus_Pa": 194e9, "density_kg_per_m3": 7760, "diameter_m": 0.025,
//           "wave_speed_m_per_s": 5020, "poisson_ratio": 0.29,
//           "input_length_m": 4.0, "output_length_m": 4.0},
//   "striker": {"outer_diameter_m": 0.0427, "wall_m": 0.0035, "length_m": 2.0},
//   "specimen": {"gauge_length_m": 0.020, "width_m": 0.007, "thickness_m": 0.0012},
//   "gauges": [{"name": "gauge_0", "bar": "input", "distance_m": 1.5}, ...],
//   "bridge": {"type": "half", "gauge_factor": 110, "gain": 10, "excitation_V": 2}
// }
// A gauge may carry its own "bridge" (any of the same keys; the rest from
// the rig's): channels with different gauge factors or amplifier gains.
//
// distance_m is measured from the gauge to the specimen face of its bar.
// wave_speed_m_per_s is optional: without it c = sqrt(E/rho) (the study's
// 194 GPa, 7760 give 5000 m/s while it quotes 5020). Striker, bar lengths and
// poisson_ratio are used by `synth` and the dispersion correction; the bridge
// only for voltage records.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace bedflow::material {

enum class BarSide { Input, Output };

enum class BridgeType { Quarter, Half, Full };

struct Bridge {
    BridgeType type = BridgeType::Half;
    double gaugeFactor = 2.0;  //- [-]
    double gain = 1.0;         //- amplifier gain [-]
    double excitation = 1.0;   //- bridge excitation [V]

    //- Strain (tension positive) from an amplified bridge output [V].
    double strain(double volts) const;
    //- Inverse of strain() (used by synth).
    double volts(double strain) const;
};

struct StrainGauge {
    std::string name;   //- record column
    BarSide bar = BarSide::Input;
    double distance = 0.0; //- from the specimen face [m]
    std::optional<Bridge> bridge; //- this channel's calibration, if it has its own
};

struct ShtbRig {
    double modulus = 194e9;         //- bar Young's modulus E [Pa]
    double density = 7760.0;        //- bar density rho [kg/m^3]
    double diameter = 0.025;        //- bar diameter [m]
    double waveSpeed = 5000.0;      //- c [m/s]
    bool waveSpeedGiven = false;    //- true: from the rig file; false: sqrt(E/rho)
    double poissonRatio = 0.29;     //- bar [-]
    double inputLength = 4.0;       //- [m]
    double outputLength = 4.0;      //- [m]
    double strikerOuterDiameter = 0.0427; //- [m]
    double strikerWall = 0.0035;    //- [m]
    double strikerLength = 2.0;     //- [m]
    double gaugeLength = 0.020;     //- specimen [m]
    double specimenWidth = 0.007;   //- [m]
    double specimenThickness = 0.0012; //- [m]
    std::vector<StrainGauge> gauges;
    std::optional<Bridge> bridge;

    double barArea() const;       //- A [m^2]
    double specimenArea() const;  //- A0 [m^2]
    double strikerArea() const;   //- [m^2]
    double impedance() const;     //- E A / c [kg/s] (= rho c A if c = sqrt(E/rho))
    std::string waveSpeedSource() const;

    //- The two input-bar gauges (far, near) and the output-bar gauge; throws
    //- InputError naming `file` if the rig does not have them.
    struct Stations {
        const StrainGauge* far;
        const StrainGauge* near;
        const StrainGauge* output;
    };
    Stations stations(const std::string& file) const;

    //- The calibration of a gauge's channel: its own, else the rig's (null
    //- if neither).
    const Bridge* bridgeFor(const StrainGauge& g) const;

    //- unitChecks: refuse lengths that look like millimetres and a modulus
    //- that looks like GPa or MPa (InputError naming the key).
    static ShtbRig read(const std::string& file, bool unitChecks = true);
    void checkUnits(const std::string& file) const;
    //- The study's rig with the gauge distances this tool assumes:
    //- 1.5 m and 0.5 m on the input bar, 0.5 m on the output bar.
    static ShtbRig study();
};

} // namespace bedflow::material

// JohnsonCookLaw: the original Johnson-Cook flow stress.
//
//   sigma = (A + B eps_p^n) (1 + C ln(epsdot/epsdot0)) (1 - theta(T*, m))
//   T*    = (T - T0) / (Tm - T0)
//   theta = T*^m                      for T* >= 0
//         = 0          (Clamp)        for T* < 0   (default; the usual FE-code choice)
//         = -|T*|^m    (OddExtension) for T* < 0   (stress rises below T0)
//
// | symbol  | member                     | unit |
// |---------|----------------------------|------|
// | A       | A                          | MPa  |
// | B       | B                          | MPa  |
// | n       | n                          | -    |
// | C       | C                          | -    |
// | m       | m                          | -    |
// | epsdot0 | reference.strainRate       | 1/s  |
// | T0      | reference.temperature      | K    |
// | Tm      | reference.meltingTemperature | K  |
//
// eps_p is the equivalent plastic strain; sigma is the true (Cauchy) stress.
// For eps_p <= 0 the strain term is 0. The rate term is used as written for
// any epsdot > 0 (it is below 1 for epsdot < epsdot0).
#pragma once

#include <array>
#include <string>

namespace bedflow::material {

//- What theta(T*) is for temperatures below the reference (T* < 0).
enum class BelowReference { Clamp, OddExtension };

BelowReference parseBelowReference(const std::string& word, const std::string& where);
std::string toString(BelowReference b);

struct JohnsonCookReference {
    double strainRate = 1.0;            //- epsdot0 [1/s]
    double temperature = 293.0;         //- T0 [K]
    double meltingTemperature = 1700.0; //- Tm [K]
    BelowReference belowReference = BelowReference::Clamp;

    //- T* = (T - T0)/(Tm - T0); throws InputError if T >= Tm or Tm <= T0.
    double homologous(double temperature) const;
    //- ln(epsdot/epsdot0); throws InputError if epsdot <= 0.
    double logRate(double strainRate) const;
    //- Throws InputError naming `where` if the reference is not usable.
    void validate(const std::string& where) const;
};

struct JohnsonCookParameters {
    double A = 0.0; //- yield stress [MPa]
    double B = 0.0; //- hardening modulus [MPa]
    double n = 0.0; //- hardening exponent [-]
    double C = 0.0; //- strain-rate coefficient [-]
    double m = 1.0; //- thermal-softening exponent [-]

    std::array<double, 5> asArray() const { return {A, B, n, C, m}; }
    static JohnsonCookParameters fromArray(const double* p) { return {p[0], p[1], p[2], p[3], p[4]}; }
    static constexpr std::array<const char*, 5> names{"A", "B", "n", "C", "m"};
};

//- theta(T*, m) and d theta / d m with the chosen below-reference rule.
struct ThermalTerm {
    double theta;
    double dThetaDm;
};
ThermalTerm thermalSoftening(double homologousTemperature, double m, BelowReference rule);

class JohnsonCookLaw {
public:
    JohnsonCookLaw(const JohnsonCookParameters& parameters, const JohnsonCookReference& reference);

    //- True flow stress [MPa] at plastic strain [-], strain rate [1/s], temperature [K].
    double flowStress(double plasticStrain, double strainRate, double temperature) const;

    //- Stress and its derivatives with respect to A, B, n, C, m.
    static double evaluate(const double* parameters, double plasticStrain, double logRate,
                           double homologousTemperature, BelowReference rule,
                           double* gradient /* 5 or nullptr */);

    const JohnsonCookParameters& parameters() const { return parameters_; }
    const JohnsonCookReference& reference() const { return reference_; }

private:
    JohnsonCookParameters parameters_;
    JohnsonCookReference reference_;
};

} // namespace bedflow::material

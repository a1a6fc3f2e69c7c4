#include "bedflow/material/JohnsonCookLaw.hpp"

#include "bedflow/material/InputError.hpp"

#include <cmath>

namespace bedflow::material {

BelowReference parseBelowReference(const std::string& word, const std::string& where) {
    if (word == "clamp") return BelowReference::Clamp;
    if (word == "odd") return BelowReference::OddExtension;
    throw InputError::atKey(where, "below-reference", word, "clamp, odd");
}

std::string toString(BelowReference b) {
    return b == BelowReference::Clamp ? "clamp" : "odd";
}

void JohnsonCookReference::validate(const std::string& where) const {
    if (!(std::isfinite(strainRate) && strainRate > 0.0))
        throw InputError::atKey(where, "reference-rate", std::to_string(strainRate),
                                "a finite strain rate > 0 (1/s)");
    if (!(std::isfinite(temperature) && temperature > 0.0))
        throw InputError::atKey(where, "reference-temperature", std::to_string(temperature),
                                "a finite absolute temperature > 0 (K)");
    if (!(std::isfinite(meltingTemperature) && meltingTemperature > temperature))
        throw InputError::atKey(where, "melting-temperature", std::to_string(meltingTemperature),
                                "a finite temperature above the reference temperature " +
                                    std::to_string(temperature) + " K");
}

double JohnsonCookReference::homologous(double T) const {
    if (!(std::isfinite(T) && T > 0.0 && T < meltingTemperature))
        throw InputError("temperature " + std::to_string(T) +
                         " K is not allowed; allowed: 0 < T < melting temperature " +
                         std::to_string(meltingTemperature) + " K");
    return (T - temperature) / (meltingTemperature - temperature);
}

double JohnsonCookReference::logRate(double rate) const {
    if (!(std::isfinite(rate) && rate > 0.0))
        throw InputError("strain rate " + std::to_string(rate) +
                         " 1/s is not allowed; allowed: a finite rate > 0 (1/s)");
    return std::log(rate / strainRate);
}

ThermalTerm thermalSoftening(double Ts, double m, BelowReference rule) {
    if (Ts > 0.0) {
        const double p = std::pow(Ts, m);
        return {p, p * std::log(Ts)};
    }
    if (Ts == 0.0 || rule == BelowReference::Clamp) return {0.0, 0.0};
    const double p = std::pow(-Ts, m);
    return {-p, -p * std::log(-Ts)};
}

JohnsonCookLaw::JohnsonCookLaw(const JohnsonCookParameters& parameters,
                               const JohnsonCookReference& reference)
    : parameters_(parameters), reference_(reference) {
    reference_.validate("Johnson-Cook reference");
}

double JohnsonCookLaw::flowStress(double plasticStrain, double strainRate, double temperature) const {
    const auto p = parameters_.asArray();
    return evaluate(p.data(), plasticStrain, reference_.logRate(strainRate),
                    reference_.homologous(temperature), reference_.belowReference, nullptr);
}

double JohnsonCookLaw::evaluate(const double* p, double eps, double L, double Ts,
                                BelowReference rule, double* g) {
    const double A = p[0], B = p[1], n = p[2], C = p[3], m = p[4];
    const double epsN = eps > 0.0 ? std::pow(eps, n) : 0.0;
    const double hardening = A + B * epsN;
    const double rate = 1.0 + C * L;
    const ThermalTerm th = thermalSoftening(Ts, m, rule);
    const double thermal = 1.0 - th.theta;
    if (g) {
        g[0] = rate * thermal;
        g[1] = epsN * rate * thermal;
        g[2] = eps > 0.0 ? B * epsN * std::log(eps) * rate * thermal : 0.0;
        g[3] = hardening * L * thermal;
        g[4] = -hardening * rate * th.dThetaDm;
    }
    return hardening * rate * thermal;
}

} // namespace bedflow::material

#include "bedflow/material/SpecimenChain.hpp"

#include <cmath>

namespace bedflow::material {

SpecimenChain::SpecimenChain(const ShtbRig& rig, const SpecimenLaw& law, double temperature, int elements,
                             double massFactor)
    : law_(law.law()), E_(law.elasticModulus * 1e6), A0_(rig.specimenArea()), T_(temperature),
      elements_(elements), le_(rig.gaugeLength / elements),
      mass_(law.density * massFactor * rig.specimenArea() * rig.gaugeLength / elements), Z_(rig.impedance()),
      u_(elements + 1, 0.0), v_(elements + 1, 0.0), plastic_(elements, 0.0), force_(elements, 0.0),
      pendingPlastic_(elements, 0.0) {}

void SpecimenChain::step(double NI, double dt) {
    for (int e = 0; e < elements_; ++e) force_[e] = elementForce(e, dt);
    v_[0] = (force_[0] - 2.0 * NI) / Z_;
    v_[elements_] = -force_[elements_ - 1] / Z_;
    for (int j = 1; j < elements_; ++j) v_[j] += (force_[j] - force_[j - 1]) / mass_ * dt;
    for (int j = 0; j <= elements_; ++j) u_[j] += v_[j] * dt;
    plastic_ = pendingPlastic_;
}

double SpecimenChain::strain() const { return (u_[elements_] - u_[0]) / (le_ * elements_); }
double SpecimenChain::strainRate() const { return (v_[elements_] - v_[0]) / (le_ * elements_); }

double SpecimenChain::elementForce(int e, double dt) {
    const double stretch = 1.0 + (u_[e + 1] - u_[e]) / le_;
    const double epsT = std::log(stretch);
    const double ep = plastic_[e];
    const double trial = E_ * (epsT - ep);
    const double rate0 = law_.reference().strainRate;
    double dep = 0.0;
    // Below the reference-rate flow stress the plastic rate is < epsdot0
    // (negligible on the bar time scale): elastic.
    if (trial > 0 && trial > 1e6 * law_.flowStress(ep, rate0, T_)) {
        double lo = std::log(rate0 * dt * 1e-3), hi = std::log(trial / E_);
        for (int it = 0; it < 44; ++it) {
            const double mid = 0.5 * (lo + hi);
            const double d = std::exp(mid);
            const double g = E_ * (epsT - ep - d) - 1e6 * law_.flowStress(ep + d, d / dt, T_);
            (g > 0 ? lo : hi) = mid;
        }
        dep = std::exp(0.5 * (lo + hi));
    }
    pendingPlastic_[e] = ep + dep;
    return E_ * (epsT - ep - dep) * A0_ / stretch;
}

} // namespace bedflow::material

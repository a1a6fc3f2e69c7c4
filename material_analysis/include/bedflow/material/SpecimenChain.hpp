// SpecimenChain: the SHTB specimen between the bar faces as a chain of
// elements with lumped masses, for the forward model (ShtbSynth).
//
// Nodes 0..K; node 0 is the input-bar face, node K the output-bar face, both
// massless and loaded by the bars through their impedance Z = E A / c:
//   input face:  N = 2 N_I - Z v   (N_I the incident bar force)
//   output face: N = -Z v          (nothing arrives from the output bar)
// Interior nodes carry mass rho A0 l / K (x massFactor); symplectic Euler.
// Element e: stretch lambda, true strain ln(lambda), true stress
// E_s (ln lambda - eps_p), force sigma A0 / lambda (constant volume);
// viscoplastic flow by backward Euler: the Johnson-Cook stress at
// eps_p + d and the plastic rate d/dt, solved for d by bisection in ln d;
// isothermal at the test temperature.
#pragma once

#include "bedflow/material/ShtbRig.hpp"
#include "bedflow/material/SpecimenLaw.hpp"

#include <vector>

namespace bedflow::material {

class SpecimenChain {
public:
    SpecimenChain(const ShtbRig& rig, const SpecimenLaw& law, double temperature, int elements,
                  double massFactor);

    //- Advance by dt [s] under the incident bar force NI [N] at the input face.
    void step(double NI, double dt);
    double frontForce() const { return force_.front(); } //- [N], tension positive
    double backForce() const { return force_.back(); }   //- [N]
    double strain() const;     //- engineering strain between the faces [-]
    double strainRate() const; //- [1/s]

private:
    double elementForce(int e, double dt);

    JohnsonCookLaw law_;
    double E_;   //- specimen modulus [Pa]
    double A0_;  //- [m^2]
    double T_;   //- [K]
    int elements_;
    double le_;   //- element length [m]
    double mass_; //- interior node mass [kg]
    double Z_;    //- bar impedance [kg/s]
    std::vector<double> u_, v_, plastic_, force_, pendingPlastic_;
};

} // namespace bedflow::material

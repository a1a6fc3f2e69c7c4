// Drag laws for dense suspensions and beds, from particle-resolved
// simulations and correlations. beta as defined in DragLaw.hpp: a particle
// feels F = alpha_f beta V_p (U_f - U_p), the drag part of the fluid force
// in the alpha_f grad p form (the mean pressure-gradient part, -V_p grad p,
// is applied separately).
//
// phi = alpha_p = 1 - alpha_f; Re = rho_f |U_f - U_p| d_p / mu_f;
// Re_s = alpha_f Re (superficial-velocity Reynolds number).
#pragma once

#include "bedflow/coupling/drag/DragLaw.hpp"

namespace bedflow::coupling {

//- Gidaspow, blended (Huilin & Gidaspow 2003): a smooth switch between
//  Ergun and Wen-Yu, beta = w beta_Ergun + (1 - w) beta_WenYu,
//  w = 1/2 + arctan(262.5 (phi - 0.2))/pi; removes the jump at alpha_f 0.8.
class GidaspowBlendedDrag final : public DragLaw {
public:
    double beta(const DragInput& in) const override;
    std::string name() const override { return "GidaspowBlended"; }
};

//- Di Felice (1994): F = (pi/8) C_D rho_f d^2 alpha_f^(3 - chi) |U| U with
//  C_D = (0.63 + 4.8/sqrt(Re_s))^2 (Dallavalle), Re = Re_s and
//  chi = 3.7 - 0.65 exp(-(1.5 - log10 Re_s)^2 / 2):
//  beta = (3/4) C_D rho_f |U| alpha_f^(2 - chi) / d_p.
class DiFeliceDrag final : public DragLaw {
public:
    double beta(const DragInput& in) const override;
    std::string name() const override { return "DiFelice"; }
};

//- Koch & Hill (2001) (Hill, Koch & Ladd 2001, lattice-Boltzmann fits):
//  normalised total force per particle F = F0(phi) + (1/2) F3(phi) Re_s,
//    F0 = (1 + 3 sqrt(phi/2) + 135/64 phi ln(phi) + 16.14 phi)
//         / (1 + 0.681 phi - 8.48 phi^2 + 8.16 phi^3)        phi < 0.4
//    F0 = 10 phi / (1 - phi)^3                               phi >= 0.4
//    F3 = 0.0673 + 0.212 phi + 0.0232 / (1 - phi)^5,
//  total force 3 pi mu d alpha_f |U| F, drag part alpha_f times that:
//  beta = 18 mu_f alpha_f F / d_p^2.
class KochHillDrag final : public DragLaw {
public:
    double beta(const DragInput& in) const override;
    std::string name() const override { return "KochHill"; }
};

//- Beetstra, van der Hoef & Kuipers (2007): normalised drag
//    F = 10 phi/(1-phi)^2 + (1-phi)^2 (1 + 1.5 sqrt(phi))
//      + 0.413 Re_s / (24 (1-phi)^2)
//        * (1/(1-phi) + 3 phi (1-phi) + 8.4 Re_s^-0.343)
//        / (1 + 10^(3 phi) Re_s^(-(1 + 4 phi)/2)),
//  drag per particle 3 pi mu d alpha_f |U| F: beta = 18 mu_f F / d_p^2.
class BeetstraDrag final : public DragLaw {
public:
    double beta(const DragInput& in) const override;
    std::string name() const override { return "Beetstra"; }
};

}  // namespace bedflow::coupling

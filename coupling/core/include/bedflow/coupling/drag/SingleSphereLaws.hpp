// Drag laws of bedflow's coupling core. Each: the equation, its range, and
// its source; beta as defined in DragLaw.hpp.
#pragma once

#include "bedflow/coupling/drag/DragLaw.hpp"

namespace bedflow::coupling {

//- Schiller & Naumann (1933), a single sphere in unbounded fluid:
//  beta = (3/4) C_D rho_f |U| / d_p with C_D = schillerNaumannCd(Re);
//  no crowding correction (use it for isolated particles, alpha_f near 1).
class SchillerNaumannDrag final : public DragLaw {
public:
    double beta(const DragInput& in) const override;
    std::string name() const override { return "SchillerNaumann"; }
};

//- Ergun (1952), dense packed beds:
//  beta = 150 alpha_p mu_f / (alpha_f d_p)^2 + 1.75 rho_f |U| / (alpha_f d_p)
//  (the standard form, with rho_f and 150; the study's chapter 2 prints rho_p).
class ErgunDrag final : public DragLaw {
public:
    double beta(const DragInput& in) const override;
    std::string name() const override { return "Ergun"; }
};

//- Wen & Yu (1966), dilute to moderately dense suspensions:
//  beta = (3/4) C_D rho_f |U| / d_p * alpha_f^(-exponent),
//  C_D from Schiller-Naumann with Re = rho_f |U| d_p / mu_f.
//  exponent 2.65 is Wen & Yu's (so that K_sl carries alpha_f^-2.65 as in
//  Gidaspow 1994); the study prints 2.7.
class WenYuDrag final : public DragLaw {
public:
    explicit WenYuDrag(double exponent = 2.65) : exponent_(exponent) {}
    double beta(const DragInput& in) const override;
    std::string name() const override { return "WenYu"; }
private:
    double exponent_;  //!< power of 1/alpha_f in beta [-]
};

//- Gidaspow (1994): Ergun for alpha_f <= 0.8, Wen-Yu above (discontinuous
//  at 0.8, as published).
class GidaspowDrag final : public DragLaw {
public:
    double beta(const DragInput& in) const override;
    std::string name() const override { return "Gidaspow"; }
};

}  // namespace bedflow::coupling

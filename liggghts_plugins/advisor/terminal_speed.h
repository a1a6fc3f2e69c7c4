// Terminal settling speed of a sphere in a gas (pure maths), with the
// Schiller-Naumann drag coefficient:
//   C_D = 24/Re (1 + 0.15 Re^0.687)  (Re <= 1000),  0.44 above,
//   Re = rho_f v d / mu,   v = sqrt(4 g d (rho_p - rho_f) / (3 C_D rho_f)).
// Solved by bisection on the force balance (monotone in v).
#ifndef BEDFLOW_TERMINAL_SPEED_H
#define BEDFLOW_TERMINAL_SPEED_H

#include <cmath>

namespace bedflow
{
namespace advisor
{

inline double schillerNaumannDragCoefficient(double reynolds)
{
    return reynolds <= 1000.0 ? 24.0 / reynolds * (1.0 + 0.15 * std::pow(reynolds, 0.687)) : 0.44;
}

//- Terminal speed [m/s] of a sphere of diameter d [m] and density rhoP
//  [kg/m3] in a gas of density rhoF [kg/m3] and viscosity mu [Pa s].
inline double terminalSpeed(double d, double rhoP, double rhoF, double mu, double g = 9.81)
{
    const double weight = (rhoP - rhoF) * g * M_PI / 6.0 * d * d * d;  // net of buoyancy [N]
    auto excess = [&](double v) {
        const double re = rhoF * v * d / mu;
        return 0.5 * schillerNaumannDragCoefficient(re) * rhoF * v * v * M_PI / 4.0 * d * d - weight;
    };
    double lo = 0.0, hi = 1.0;
    while (excess(hi) < 0.0) hi *= 2.0;
    for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i)
    {
        const double mid = 0.5 * (lo + hi);
        (mid > 0.0 && excess(mid) < 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

}  // namespace advisor
}  // namespace bedflow

#endif

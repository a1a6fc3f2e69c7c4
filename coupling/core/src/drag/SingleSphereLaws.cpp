#include "bedflow/coupling/drag/SingleSphereLaws.hpp"

#include <cmath>

namespace bedflow::coupling {

namespace {
//- (3/4) C_D rho_f |U| / d_p, the dilute-limit beta; at zero slip its
//  Stokes limit 18 mu / d^2 (C_D Re -> 24): the force beta V U vanishes
//  there, beta does not, and the advisor's response time m_p / C_p needs it
double dilute(const DragInput& in)
{
    if (in.slipSpeed <= 0.0) {
        return 18.0 * in.gasViscosity / (in.diameter * in.diameter);
    }
    return 0.75 * schillerNaumannCd(particleReynolds(in)) * in.gasDensity
         * in.slipSpeed / in.diameter;
}
}  // namespace

double SchillerNaumannDrag::beta(const DragInput& in) const
{
    return dilute(in);
}

double ErgunDrag::beta(const DragInput& in) const
{
    const double af = in.voidFraction;
    const double ap = 1.0 - af;
    const double afd = af * in.diameter;
    return 150.0 * ap * in.gasViscosity / (afd * afd)
         + 1.75 * in.gasDensity * in.slipSpeed / afd;
}

double WenYuDrag::beta(const DragInput& in) const
{
    // C_D at the interstitial Re. Gidaspow (1994, eq. 5.79 with 5.81) takes
    // it at the superficial alpha_f Re; with that form the ergun case's
    // steady state oscillated with period 2 (2.6e-6 of its pressure drop,
    // phase set by round-off: 1 and 2 ranks differed by 1.9e-6), cause not
    // found yet, so the interstitial form stays until it is (docs/coupling.md)
    return dilute(in) * std::pow(in.voidFraction, -exponent_);
}

double GidaspowDrag::beta(const DragInput& in) const
{
    return in.voidFraction <= 0.8 ? ErgunDrag().beta(in) : WenYuDrag().beta(in);
}

}  // namespace bedflow::coupling

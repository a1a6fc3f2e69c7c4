#include "bedflow/coupling/drag/SingleSphereLaws.hpp"

#include <cmath>

namespace bedflow::coupling {

namespace {
//- (3/4) C_D rho_f |U| / d_p, the dilute-limit beta; 0 at zero slip, where
//  the Stokes limit of C_D |U| is finite and the product vanishes
double dilute(const DragInput& in)
{
    if (in.slipSpeed <= 0.0) {
        return 0.0;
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
    // Gidaspow (1994), eq. 5.79 with 5.81: C_D at the superficial slip
    // Reynolds number alpha_f Re (not at the interstitial Re)
    if (in.slipSpeed <= 0.0) {
        return 0.0;
    }
    const double af = in.voidFraction;
    return 0.75 * schillerNaumannCd(af * particleReynolds(in)) * in.gasDensity * in.slipSpeed
         / in.diameter * std::pow(af, -exponent_);
}

double GidaspowDrag::beta(const DragInput& in) const
{
    return in.voidFraction <= 0.8 ? ErgunDrag().beta(in) : WenYuDrag().beta(in);
}

}  // namespace bedflow::coupling

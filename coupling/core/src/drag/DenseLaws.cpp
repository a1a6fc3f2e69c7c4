#include "bedflow/coupling/drag/DenseLaws.hpp"
#include "bedflow/coupling/drag/SingleSphereLaws.hpp"

#include <algorithm>
#include <cmath>

namespace bedflow::coupling {

namespace {
//- Re_s bounded away from 0, where the Re-dependent terms vanish anyway
double superficialReynolds(const DragInput& in)
{
    return std::max(in.voidFraction * particleReynolds(in), 1e-12);
}
}  // namespace

double GidaspowBlendedDrag::beta(const DragInput& in) const
{
    const double phi = 1.0 - in.voidFraction;
    const double w = 0.5 + std::atan(262.5 * (phi - 0.2)) / M_PI;
    return w * ErgunDrag().beta(in) + (1.0 - w) * WenYuDrag().beta(in);
}

double DiFeliceDrag::beta(const DragInput& in) const
{
    if (in.slipSpeed <= 0.0) {
        // the creeping limit: C_D -> 4.8^2 / Re_s, chi -> 3.7
        return 0.75 * 4.8 * 4.8 * in.gasViscosity / (in.voidFraction * in.diameter * in.diameter)
             * std::pow(in.voidFraction, 2.0 - 3.7);
    }
    const double re = superficialReynolds(in);
    const double cd = std::pow(0.63 + 4.8 / std::sqrt(re), 2);
    const double chi = 3.7 - 0.65 * std::exp(-std::pow(1.5 - std::log10(re), 2) / 2.0);
    return 0.75 * cd * in.gasDensity * in.slipSpeed * std::pow(in.voidFraction, 2.0 - chi)
         / in.diameter;
}

double KochHillDrag::beta(const DragInput& in) const
{
    const double phi = 1.0 - in.voidFraction;
    double f0;
    if (phi < 0.4) {
        const double lnTerm = phi > 0.0 ? 135.0 / 64.0 * phi * std::log(phi) : 0.0;
        f0 = (1.0 + 3.0 * std::sqrt(phi / 2.0) + lnTerm + 16.14 * phi)
           / (1.0 + 0.681 * phi - 8.48 * phi * phi + 8.16 * phi * phi * phi);
    } else {
        f0 = 10.0 * phi / std::pow(1.0 - phi, 3);
    }
    const double f3 = 0.0673 + 0.212 * phi + 0.0232 / std::pow(1.0 - phi, 5);
    const double f = f0 + 0.5 * f3 * in.voidFraction * particleReynolds(in);
    return 18.0 * in.gasViscosity * in.voidFraction * f / (in.diameter * in.diameter);
}

double BeetstraDrag::beta(const DragInput& in) const
{
    const double phi = 1.0 - in.voidFraction;
    const double af = in.voidFraction;
    const double re = superficialReynolds(in);
    const double f0 = 10.0 * phi / (af * af) + af * af * (1.0 + 1.5 * std::sqrt(phi));
    const double f1 = 0.413 * re / (24.0 * af * af)
                    * (1.0 / af + 3.0 * phi * af + 8.4 * std::pow(re, -0.343))
                    / (1.0 + std::pow(10.0, 3.0 * phi) * std::pow(re, -(1.0 + 4.0 * phi) / 2.0));
    return 18.0 * in.gasViscosity * (f0 + f1) / (in.diameter * in.diameter);
}

}  // namespace bedflow::coupling

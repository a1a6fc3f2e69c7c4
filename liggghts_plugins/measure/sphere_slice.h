// Volume of a sphere between two horizontal planes (pure maths).
#ifndef BEDFLOW_SPHERE_SLICE_H
#define BEDFLOW_SPHERE_SLICE_H

#include <algorithm>
#include <cmath>

namespace bedflow
{
namespace measure
{

//- Volume [m3] of the part of the sphere (centre height zc, radius r) that
//  lies between z = lo and z = hi (lo < hi):
//  V = pi [ r^2 (b - a) - ((b - zc)^3 - (a - zc)^3) / 3 ], a, b clipped to zc -+ r.
inline double sphereSliceVolume(double zc, double r, double lo, double hi)
{
    const double a = std::max(lo, zc - r) - zc;
    const double b = std::min(hi, zc + r) - zc;
    if (b <= a) return 0.0;
    return M_PI * (r * r * (b - a) - (b * b * b - a * a * a) / 3.0);
}

}  // namespace measure
}  // namespace bedflow

#endif

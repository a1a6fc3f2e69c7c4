// Rolling resistance of the study (pure functions, no LIGGGHTS):
//   M_r = (3/8) alpha r_c |F_n|
// alpha the rolling friction coefficient (-), r_c the radius of the contact
// circle (m), F_n the normal contact force (N).  The torque opposes the
// relative rolling (tangential) angular velocity.
#ifndef BEDFLOW_CONTACT_ROLLING_RESISTANCE_LAW_H
#define BEDFLOW_CONTACT_ROLLING_RESISTANCE_LAW_H

#include <cmath>

namespace bedflow
{
namespace contact
{

//- Radius [m] of the circle where two overlapping spheres (radii ri, rj,
//  overlap delta = ri + rj - distance) intersect.  rj <= 0 means a plane wall.
inline double contactCircleRadius(double ri, double rj, double overlap)
{
    if (overlap <= 0.0) return 0.0;
    if (rj <= 0.0)
    {
        const double h = ri - overlap;  // centre to wall plane
        return std::sqrt(std::fmax(ri * ri - h * h, 0.0));
    }
    const double d = ri + rj - overlap;                        // centre distance
    const double x = (d * d + ri * ri - rj * rj) / (2.0 * d);  // centre i to the circle's plane
    return std::sqrt(std::fmax(ri * ri - x * x, 0.0));
}

//- Magnitude [N m] of the rolling resistance torque.
inline double rollingResistanceTorque(double alpha, double contactRadius, double normalForce)
{
    return 0.375 * alpha * contactRadius * std::fabs(normalForce);
}

}  // namespace contact
}  // namespace bedflow

#endif

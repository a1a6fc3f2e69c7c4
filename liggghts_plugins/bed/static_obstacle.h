// Something at rest that takes part in contacts though it is not made of
// atoms (bedflow/staticbed's beads): bedflow/inject does not place particles
// into it (asking every rank, agreeing on the answer), and bedflow/advisor
// checks the contacts with its spheres.
#ifndef BEDFLOW_STATIC_OBSTACLE_H
#define BEDFLOW_STATIC_OBSTACLE_H

#include <map>

namespace bedflow
{

class StaticObstacle
{
public:
    virtual ~StaticObstacle() = default;

    //- Whether a sphere of `radius` at x overlaps what this rank holds.
    virtual bool overlaps(const double x[3], double radius) const = 0;

    //- Its spheres' atom types and the smallest diameter of each [m], the
    //  same on every rank (the advisor checks their contacts as with a
    //  partner of infinite mass)
    virtual std::map<int, double> typeDiameters() const = 0;
};

}  // namespace bedflow

#endif

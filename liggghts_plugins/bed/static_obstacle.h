// Something at rest that new particles must not be placed into, though it
// is not made of atoms (bedflow/staticbed's beads): bedflow/inject asks every
// fix that is one, on every rank, and agrees on the answer with the ranks.
#ifndef BEDFLOW_STATIC_OBSTACLE_H
#define BEDFLOW_STATIC_OBSTACLE_H

namespace bedflow
{

class StaticObstacle
{
public:
    virtual ~StaticObstacle() = default;

    //- Whether a sphere of `radius` at x overlaps what this rank holds.
    virtual bool overlaps(const double x[3], double radius) const = 0;
};

}  // namespace bedflow

#endif

// fix ID GROUP bedflow/frozen [exclude_pairs yes|no]
//
// A restrained (frozen) bed: the atoms of GROUP are never integrated and stay
// bitwise still, yet take part in contacts as infinite-mass partners (the
// moving particle's mass is the effective mass).  It adds the stock
// `fix freeze` LIGGGHTS' granular pair looks for (that is what gives
// m* = m_other) and, with exclude_pairs yes (the default), removes
// frozen-frozen pairs from the neighbour lists (`neigh_modify exclude group
// GROUP GROUP`), which otherwise dominate the cost of a large bed, and
// the frozen atoms from the mesh walls' neighbour lists (their contacts with
// a wall would be resolved every step for nothing).
// It refuses any time integrator whose group holds frozen atoms.
#ifndef BEDFLOW_FIX_FROZEN_H
#define BEDFLOW_FIX_FROZEN_H

#include "fix.h"

#include <string>

namespace bedflow
{

class FixFrozen : public LAMMPS_NS::Fix
{
public:
    FixFrozen(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);

    int setmask() override;
    void post_create() override;
    void init() override;
    void setup(int) override;

private:
    void excludeFromMeshWalls();

    bool excludePairs_ = true;
    bool warned_ = false;
    std::string freezeId_;
};

}  // namespace bedflow

#endif

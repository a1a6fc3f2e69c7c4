// fix ID GROUP bedflow/frozen [exclude_pairs yes|no] [prune_list yes|no]
//                              [mesh_walls exclude|keep]
//
// A restrained (frozen) bed: the atoms of GROUP are never integrated and stay
// bitwise still, yet take part in contacts as infinite-mass partners (the
// moving particle's mass is the effective mass).  It adds the stock
// `fix freeze` LIGGGHTS' granular pair looks for (that is what gives
// m* = m_other) and, with exclude_pairs yes (the default), removes
// frozen-frozen pairs from the neighbour lists (`neigh_modify exclude group
// GROUP GROUP`), which otherwise dominate the cost of a large bed, and
// the frozen atoms from the mesh walls' neighbour lists (their contacts with
// a wall would be resolved every step for nothing; mesh_walls keep leaves
// the walls' lists alone, for a deck whose mesh walls must list every atom,
// e.g. a pour that freezes its lower layers as it goes). With prune_list yes
// (the default), after each neighbour build it drops from the pair's list
// the atoms that own no pair and are no one's partner (the frozen bed away
// from the mobile particles): LIGGGHTS' granular pair visits every listed
// atom each step, and a bed of 100,000 beads around 4,000 fines made that a
// third of the DEM's time. The forces are bitwise the same.
// Output: compute_vector 1 = atoms in the pair's list after the last
// pruning, 2 = before it (summed over ranks; both 0 with prune_list no or
// before the first run).
// It refuses any time integrator whose group holds frozen atoms.
#ifndef BEDFLOW_FIX_FROZEN_H
#define BEDFLOW_FIX_FROZEN_H

#include "fix.h"

#include <string>
#include <vector>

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
    void setup_pre_force(int) override;
    void pre_force(int) override;
    double compute_vector(int i) override;

private:
    void excludeFromMeshWalls();
    void compactPairList();

    bool excludePairs_ = true;
    bool pruneList_ = true;
    bool excludeMeshWalls_ = true;
    double listed_counts_[2] = {0.0, 0.0};
    bool warned_ = false;
    std::string freezeId_;
    std::vector<char> listed_;
};

}  // namespace bedflow

#endif

// LIGGGHTS fix bedflow/couplingForce: adds the gas-particle force that the
// coupling computed (drag + pressure-gradient force) to every particle of its
// group on every DEM step. The force lives in a per-atom property
// (`bedflowCouplingForce`, 3 components), so it migrates with its particle
// between DEM ranks. Created by DemSession; not meant for input scripts.
#ifndef BEDFLOW_FIX_COUPLING_FORCE_H
#define BEDFLOW_FIX_COUPLING_FORCE_H

#include "fix.h"

namespace LAMMPS_NS
{
class FixPropertyAtom;
}

namespace bedflow
{

class FixCouplingForce : public LAMMPS_NS::Fix
{
public:
    FixCouplingForce(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
    void post_create() override;
    int setmask() override;
    void post_force(int vflag) override;
    //- The forces of a run's setup include the coupling force, so that the
    //  first step integrates with it
    void setup(int vflag) override { post_force(vflag); }

    //- Per-atom force array [N], nlocal x 3
    double** force();

private:
    LAMMPS_NS::FixPropertyAtom* property_ = nullptr;
};

}  // namespace bedflow

#endif

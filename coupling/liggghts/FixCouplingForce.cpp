#include "FixCouplingForce.h"

#include "atom.h"
#include "error.h"
#include "fix_property_atom.h"
#include "modify.h"

namespace bedflow
{

FixCouplingForce::FixCouplingForce(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg)
:
    Fix(lmp, narg, arg)
{
    if (narg != 3)
    {
        error->all(FLERR, "fix bedflow/couplingForce takes no arguments beyond ID and group");
    }
}

void FixCouplingForce::post_create()
{
    const char* fixarg[] = {
        "bedflowCouplingForce", "all", "property/atom", "bedflowCouplingForce",
        "vector", "yes", "no", "no", "0.", "0.", "0."};
    property_ = modify->add_fix_property_atom(11, const_cast<char**>(fixarg), style);
}

int FixCouplingForce::setmask()
{
    return LAMMPS_NS::FixConst::POST_FORCE;
}

void FixCouplingForce::post_force(int)
{
    double** f = atom->f;
    double** fc = property_->array_atom;
    const int* mask = atom->mask;
    for (int i = 0; i < atom->nlocal; ++i)
    {
        if (mask[i] & groupbit)
        {
            f[i][0] += fc[i][0];
            f[i][1] += fc[i][1];
            f[i][2] += fc[i][2];
        }
    }
}

double** FixCouplingForce::force()
{
    return property_->array_atom;
}

}  // namespace bedflow

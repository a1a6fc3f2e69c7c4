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
    const int n = atom->nlocal;
    if (n == 0)
    {
        return;
    }
    // LAMMPS allocates per-atom n x 3 arrays as one block (row i at 3 i):
    // one flat pass the compiler vectorises. This pass runs on every DEM
    // step; with the group test per atom it cost about 2.7 ns per atom
    // (bench/coupling, 44k fines), about a tenth of the DEM's own step
    double* __restrict f = atom->f[0];
    const double* __restrict fc = property_->array_atom[0];
    if (groupbit == 1)   // group all
    {
        for (int j = 0; j < 3*n; ++j)
        {
            f[j] += fc[j];
        }
        return;
    }
    const int* mask = atom->mask;
    for (int i = 0; i < n; ++i)
    {
        if (mask[i] & groupbit)
        {
            f[3*i] += fc[3*i];
            f[3*i + 1] += fc[3*i + 1];
            f[3*i + 2] += fc[3*i + 2];
        }
    }
}

double** FixCouplingForce::force()
{
    return property_->array_atom;
}

}  // namespace bedflow

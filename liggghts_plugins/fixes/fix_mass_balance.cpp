#include "fixes/fix_mass_balance.h"

#include "advisor/injection_source.h"
#include "common/argument_reader.h"
#include "common/restart_state.h"
#include "common/resumed_run.h"
#include "common/shared_problem.h"

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "modify.h"
#include "region.h"
#include "update.h"

#include <mpi.h>

#include <cstdio>
#include <string>

namespace bedflow
{

using namespace LAMMPS_NS;
using namespace FixConst;

namespace
{
const char* const styleName = "fix bedflow/massbalance";
}

FixMassBalance::FixMassBalance(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg)
{
    ArgumentReader args(lmp, styleName, id, narg, arg, 3);
    nevery = 0;
    while (!args.done())
    {
        const std::string key = args.keyword();
        if (key == "every")
            nevery = static_cast<int>(args.integerAtLeast(key, 1));
        else if (key == "file")
            path_ = args.word(key);
        else if (key == "region")
        {
            const std::string name = args.word(key);
            const int r = domain->find_region(name.c_str());
            if (r < 0) args.fail(key, name, "the id of a defined region");
            region_ = domain->regions[r];
        }
        else if (key == "outlet")
        {
            outlet_ = args.choice(key, {"above", "below"}) == std::string("above") ? 1 : -1;
            outletZ_ = args.real("outlet (z)");
        }
        else
            args.unknown(key, "every, file, region, outlet");
    }
    if (nevery <= 0) args.failMessage("keyword 'every' is required (output interval in steps, >= 1)");
    if (path_.empty()) args.failMessage("keyword 'file' is required (CSV output path)");
    const std::string problem = bedflow::sharedProblem(csv_.prepare(comm->me, path_,
        "time[s],injected[kg],inBed[kg],escaped[kg],present[kg],injectedCount,inBedCount,escapedCount,presentCount"), world);
    if (!problem.empty()) args.fail("file", path_, "a writable path (" + problem + ")");
    if (outlet_) force_reneighbor = 1, next_reneighbor = -1;
    vector_flag = 1;
    size_vector = 4;
    global_freq = nevery;
    extvector = 1;
    restart_global = 1;  // the escaped totals, and the CSV file continued on a restart
}

void FixMassBalance::write_restart(FILE* fp)
{
    if (comm->me != 0) return;
    writeRestartDoubles(fp, {escapedMass_, static_cast<double>(escapedCount_)});
}

void FixMassBalance::restart(char* buf)
{
    restored_ = true;
    const double* state = reinterpret_cast<const double*>(buf);
    escapedMass_ = state[0];
    escapedCount_ = static_cast<long>(state[1]);
}

int FixMassBalance::setmask()
{
    return END_OF_STEP | (outlet_ ? PRE_EXCHANGE : 0);
}

void FixMassBalance::init()
{
    if (!atom->rmass_flag) error->all(FLERR, "fix bedflow/massbalance needs atom_style granular");
}

void FixMassBalance::setup(int)
{
    if (!csv_.begun())
    {
        // a resumed run keeps the earlier rows of its CSV file
        const std::string problem = bedflow::sharedProblem(csv_.begin(bedflow::continuesEarlierRun(restored_, *input), update->get_cur_time()), world);
        if (!problem.empty()) error->all(FLERR, (std::string(styleName) + " (id " + id + "): " + problem).c_str());
    }
    evaluate();
}

void FixMassBalance::pre_exchange()
{
    removeEscaped();
}

void FixMassBalance::removeEscaped()
{
    // delete FINES whose centre is beyond the outlet plane (only at
    // re-neighbouring, when atoms may be removed safely)
    double mass = 0.0;
    long count = 0;
    int i = 0;
    while (i < atom->nlocal)
    {
        const double z = atom->x[i][2];
        const bool beyond = outlet_ > 0 ? z > outletZ_ : z < outletZ_;
        if ((atom->mask[i] & groupbit) && beyond)
        {
            mass += atom->rmass[i];
            ++count;
            atom->avec->copy(atom->nlocal - 1, i, 1);
            --atom->nlocal;
        }
        else
            ++i;
    }
    double massAll = 0.0;
    long countAll = 0;
    MPI_Allreduce(&mass, &massAll, 1, MPI_DOUBLE, MPI_SUM, world);
    MPI_Allreduce(&count, &countAll, 1, MPI_LONG, MPI_SUM, world);
    if (countAll > 0)
    {
        escapedMass_ += massAll;
        escapedCount_ += countAll;
        // less the deleted ones only: recounting from nlocal would hide an
        // atom LIGGGHTS lost through a box face (its lost-atoms check)
        atom->natoms -= countAll;
        if (atom->map_style)
        {
            atom->nghost = 0;
            atom->map_init();
            atom->map_set();
        }
    }
}

void FixMassBalance::end_of_step()
{
    if (update->ntimestep % nevery == 0) evaluate();
}

void FixMassBalance::evaluate()
{
    if (update->ntimestep == lastStep_) return;
    lastStep_ = update->ntimestep;
    double local[4] = {0.0, 0.0, 0.0, 0.0}, total[4];  // inBed mass, present mass, inBed count, present count
    for (int i = 0; i < atom->nlocal; ++i)
    {
        if (!(atom->mask[i] & groupbit)) continue;
        local[1] += atom->rmass[i];
        local[3] += 1.0;
        if (!region_ || region_->match(atom->x[i]))
        {
            local[0] += atom->rmass[i];
            local[2] += 1.0;
        }
    }
    MPI_Allreduce(local, total, 4, MPI_DOUBLE, MPI_SUM, world);
    double injected = 0.0;
    long injectedCount = 0;
    for (int f = 0; f < modify->nfix; ++f)
        if (auto* source = dynamic_cast<InjectionSource*>(modify->fix[f]))
        {
            injected += source->injectedMass();
            injectedCount += source->injectedCount();
        }
    values_[0] = injected;
    values_[1] = total[0];
    values_[2] = escapedMass_;
    values_[3] = total[1];
    csv_.line(csvNumber(update->get_cur_time()) + "," + csvNumber(injected) + "," + csvNumber(total[0]) + "," +
              csvNumber(escapedMass_) + "," + csvNumber(total[1]) + "," + std::to_string(injectedCount) + "," +
              std::to_string(static_cast<long>(total[2])) + "," + std::to_string(escapedCount_) + "," +
              std::to_string(static_cast<long>(total[3])));
}

double FixMassBalance::compute_vector(int i)
{
    return values_[i];
}

}  // namespace bedflow

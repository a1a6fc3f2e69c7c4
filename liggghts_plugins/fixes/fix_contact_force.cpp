#include "fixes/fix_contact_force.h"

#include "common/argument_reader.h"
#include "common/restart_state.h"
#include "common/restart_clock.h"
#include "common/resumed_run.h"
#include "common/shared_problem.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "input.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"

#include <mpi.h>

#include <cmath>

namespace bedflow
{

using namespace LAMMPS_NS;
using namespace FixConst;

namespace
{
const char* const styleName = "fix bedflow/contactforce";
}

FixContactForce::FixContactForce(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg)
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
        else
            args.unknown(key, "every, file");
    }
    if (nevery <= 0) args.failMessage("keyword 'every' is required (output interval in steps, >= 1)");
    if (path_.empty()) args.failMessage("keyword 'file' is required (CSV output path)");
    const std::string problem = bedflow::sharedProblem(csv_.prepare(comm->me, path_, "time[s],Fx[N],Fy[N],Fz[N],F[N],contacts"), world);
    if (!problem.empty()) args.fail("file", path_, "a writable path (" + problem + ")");
    vector_flag = 1;
    size_vector = 5;
    global_freq = nevery;
    extvector = 1;
    restart_global = 1;  // the clock, and the CSV file continued on a restart
}

void FixContactForce::write_restart(FILE* fp)
{
    if (comm->me != 0) return;
    const SavedClock clock = clockNow(*update);
    writeRestartDoubles(fp, {clock.time, clock.step});
}

void FixContactForce::restart(char* buf)
{
    restored_ = true;
    const double* state = reinterpret_cast<const double*>(buf);
    restoreClock(*update, SavedClock{state[0], state[1]});
}

int FixContactForce::setmask()
{
    return POST_FORCE;
}

void FixContactForce::init()
{
    for (int i = 0; i < modify->nfix && modify->fix[i] != this; ++i)
    {
        // other contact-force fixes only read the forces
        if ((modify->fmask[i] & POST_FORCE) && !dynamic_cast<FixContactForce*>(modify->fix[i]))
        {
            const std::string msg = std::string(styleName) + " (id " + id + "): fix " + modify->fix[i]->style +
                                    " (id " + modify->fix[i]->id + ") acts on forces before it; define " +
                                    styleName + " before that fix, so that it reads the pair contact forces alone";
            error->all(FLERR, msg.c_str());
        }
    }
    const int request = neighbor->request(this);
    neighbor->requests[request]->pair = 0;
    neighbor->requests[request]->fix = 1;
    neighbor->requests[request]->half = 0;
    neighbor->requests[request]->gran = 1;
}

void FixContactForce::init_list(int, NeighList* list)
{
    list_ = list;
}

void FixContactForce::setup(int)
{
    if (!csv_.begun())
    {
        // a resumed run keeps the rows before its restart time
        const std::string problem = bedflow::sharedProblem(csv_.begin(bedflow::continuesEarlierRun(restored_, *input), update->get_cur_time()), world);
        if (!problem.empty()) error->all(FLERR, (std::string(styleName) + " (id " + id + "): " + problem).c_str());
    }
    measure();
}

void FixContactForce::post_force(int)
{
    if (update->ntimestep % nevery == 0) measure();
}

void FixContactForce::measure()
{
    if (update->ntimestep == lastStep_) return;
    lastStep_ = update->ntimestep;
    double local[4] = {0.0, 0.0, 0.0, 0.0}, total[4];
    for (int i = 0; i < atom->nlocal; ++i)
    {
        if (!(atom->mask[i] & groupbit)) continue;
        local[0] += atom->f[i][0];
        local[1] += atom->f[i][1];
        local[2] += atom->f[i][2];
    }
    // contacts: pairs in touch with at least one partner in GROUP; a pair
    // whose partner is a ghost is seen by two ranks and counted by one
    if (list_)
    {
        double** x = atom->x;
        double* radius = atom->radius;
        int* mask = atom->mask;
        int* tag = atom->tag;
        const int nlocal = atom->nlocal;
        for (int ii = 0; ii < list_->inum; ++ii)
        {
            const int i = list_->ilist[ii];
            const int* jlist = list_->firstneigh[i];
            for (int jj = 0; jj < list_->numneigh[i]; ++jj)
            {
                const int j = jlist[jj] & NEIGHMASK;
                if (!((mask[i] | mask[j]) & groupbit)) continue;
                if (j >= nlocal && tag[i] > tag[j]) continue;
                const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
                const double s = radius[i] + radius[j];
                if (dx * dx + dy * dy + dz * dz < s * s) local[3] += 1.0;
            }
        }
    }
    MPI_Allreduce(local, total, 4, MPI_DOUBLE, MPI_SUM, world);
    values_[0] = total[0];
    values_[1] = total[1];
    values_[2] = total[2];
    values_[3] = std::sqrt(total[0] * total[0] + total[1] * total[1] + total[2] * total[2]);
    values_[4] = total[3];
    csv_.line(csvNumber(update->get_cur_time()) + "," + csvNumber(values_[0]) + "," + csvNumber(values_[1]) + "," +
              csvNumber(values_[2]) + "," + csvNumber(values_[3]) + "," + std::to_string(static_cast<long>(total[3])));
}

double FixContactForce::compute_vector(int i)
{
    return values_[i];
}

}  // namespace bedflow

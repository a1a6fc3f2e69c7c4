#include "fixes/fix_holdup.h"

#include "common/argument_reader.h"
#include "common/restart_state.h"
#include "common/restart_clock.h"
#include "common/resumed_run.h"
#include "common/shared_problem.h"
#include "measure/sphere_slice.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "update.h"

#include <mpi.h>

#include <cstdio>
#include <string>

#include <cmath>
#include <sstream>

namespace bedflow
{

using namespace LAMMPS_NS;
using namespace FixConst;

namespace
{
const char* const styleName = "fix bedflow/holdup";
}

FixHoldup::FixHoldup(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg)
{
    ArgumentReader args(lmp, styleName, id, narg, arg, 3);
    std::string bedGroup;
    nevery = 0;
    while (!args.done())
    {
        const std::string key = args.keyword();
        if (key == "bands")
        {
            const long n = args.integerAtLeast("bands (count)", 1);
            edges_.clear();
            for (long i = 0; i <= n; ++i)
            {
                const double z = args.real("bands (edge)");
                if (!edges_.empty() && !(z > edges_.back()))
                {
                    std::ostringstream s;
                    s << z;
                    args.fail("bands (edge " + std::to_string(i) + ")", s.str(),
                              "band edges in increasing order (the previous edge is " + csvNumber(edges_.back()) + ")");
                }
                edges_.push_back(z);
            }
        }
        else if (key == "area")
            area_ = args.positive(key);
        else if (key == "diameter")
        {
            const double d = args.positive(key);
            area_ = M_PI / 4.0 * d * d;
        }
        else if (key == "box")
            area_ = -1.0;
        else if (key == "basis")
            voidBasis_ = args.choice(key, {"total", "void"}) == "void";
        else if (key == "bed")
        {
            bedGroup = args.word(key);
            const int g = group->find(bedGroup.c_str());
            if (g < 0) args.fail(key, bedGroup, "the name of a defined group");
            bedGroupBit_ = group->bitmask[g];
        }
        else if (key == "every")
            nevery = static_cast<int>(args.integerAtLeast(key, 1));
        else if (key == "file")
            path_ = args.word(key);
        else
            args.unknown(key, "bands, area, diameter, box, basis, bed, every, file");
    }
    if (edges_.empty()) args.failMessage("keyword 'bands' is required (n z0 ... zn)");
    if (nevery <= 0) args.failMessage("keyword 'every' is required (output interval in steps, >= 1)");
    if (path_.empty()) args.failMessage("keyword 'file' is required (CSV output path)");
    if (voidBasis_ && !bedGroupBit_) args.failMessage("basis void needs keyword 'bed' (the group of the bed's particles)");

    std::string header = "time[s]";
    for (std::size_t k = 1; k < edges_.size(); ++k)
        header += ",band" + std::to_string(k) + "_" + csvNumber(edges_[k - 1]) + "_" + csvNumber(edges_[k]) + "[vol%]";
    const std::string problem = bedflow::sharedProblem(csv_.prepare(comm->me, path_, header), world);
    if (!problem.empty()) args.fail("file", path_, "a writable path (" + problem + ")");

    holdUp_.assign(edges_.size() - 1, 0.0);
    vector_flag = 1;
    size_vector = static_cast<int>(holdUp_.size());
    global_freq = nevery;
    extvector = 0;
    restart_global = 1;  // the clock, and the CSV file continued on a restart
}

void FixHoldup::write_restart(FILE* fp)
{
    if (comm->me != 0) return;
    // a version (restart files written before the clock was kept hold 1.0 alone), then the clock
    const SavedClock clock = clockNow(*update);
    writeRestartDoubles(fp, {2.0, clock.time, clock.step});
}

void FixHoldup::restart(char* buf)
{
    restored_ = true;
    const double* state = reinterpret_cast<const double*>(buf);
    if (state[0] == 2.0) restoreClock(*update, SavedClock{state[1], state[2]});
}

int FixHoldup::setmask()
{
    return END_OF_STEP;
}

void FixHoldup::init()
{
    if (!atom->radius_flag) error->all(FLERR, "fix bedflow/holdup needs atom_style granular");
}

void FixHoldup::setup(int)
{
    if (!csv_.begun())
    {
        // a resumed run keeps the earlier rows of its CSV file
        const std::string problem = bedflow::sharedProblem(csv_.begin(bedflow::continuesEarlierRun(restored_, *input), update->get_cur_time()), world);
        if (!problem.empty()) error->all(FLERR, ("fix bedflow/holdup (id " + std::string(id) + "): " + problem).c_str());
    }
    evaluate();
}

void FixHoldup::end_of_step()
{
    evaluate();
}

void FixHoldup::evaluate()
{
    if (update->ntimestep == lastStep_) return;
    lastStep_ = update->ntimestep;
    const std::size_t nb = holdUp_.size();
    std::vector<double> local(2 * nb, 0.0), total(2 * nb, 0.0);  // fines volume, bed volume per band
    for (int i = 0; i < atom->nlocal; ++i)
    {
        const int mask = atom->mask[i];
        const bool fine = mask & groupbit;
        const bool bed = voidBasis_ && (mask & bedGroupBit_);
        if (!fine && !bed) continue;
        const double z = atom->x[i][2], r = atom->radius[i];
        for (std::size_t k = 0; k < nb; ++k)
        {
            const double v = measure::sphereSliceVolume(z, r, edges_[k], edges_[k + 1]);
            if (fine) local[k] += v;
            if (bed) local[nb + k] += v;
        }
    }
    MPI_Allreduce(local.data(), total.data(), static_cast<int>(2 * nb), MPI_DOUBLE, MPI_SUM, world);
    const double area = area_ > 0.0 ? area_ : domain->xprd * domain->yprd;
    std::string row = csvNumber(update->get_cur_time());
    for (std::size_t k = 0; k < nb; ++k)
    {
        double volume = area * (edges_[k + 1] - edges_[k]);
        if (voidBasis_) volume -= total[nb + k];
        holdUp_[k] = volume > 0.0 ? 100.0 * total[k] / volume : 0.0;
        row += "," + csvNumber(holdUp_[k]);
    }
    csv_.line(row);
}

double FixHoldup::compute_vector(int k)
{
    return holdUp_[k];
}

}  // namespace bedflow
